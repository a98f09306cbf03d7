"""``unsteady-ss identify CONFIG.toml --out DIR``: output error on a user's flight data.

The configuration (:mod:`unsteady_ss.commands._identify_config`) names the
data file, the aircraft and its model, the parameters and their start
values; :func:`~unsteady_ss.output_error` runs with the builder's bounds.
Written through the package's output folder (whole or not at all):

* ``estimates.csv``: each parameter's estimate, Cramer-Rao standard
  deviation, its percentage of the estimate, the t-ratio and the
  colored-residual standard deviation (:meth:`~unsteady_ss.OutputErrorResult.fit_statistics`);
* ``diagnostics.json``: success, message, the fit of each output
  (``result.diagnostics``) and the estimator's diagnostics (``result.extra``);
* ``fit.png``: measured against fitted outputs, their residuals, the input;
* ``residual_acf.png``: :func:`~unsteady_ss.plot_residual_acf`;
* ``result.json``: the result, :meth:`~unsteady_ss.OutputErrorResult.save`.
"""

from __future__ import annotations

import csv
import io
import warnings
from collections.abc import Callable

import matplotlib
import matplotlib.pyplot as plt

from .._files import write_atomic
from .._record import Record
from .._validation import as_flag, as_instance
from ..aircraft import DISPLAY_UNITS, LongitudinalModel, SensorPositions, navion, read_aircraft
from ..identification import (FitDiagnostics, FlightData, Nuisance, OutputErrorDiagnostics,
                              output_error, plot_residual_acf, read_flight_data)
from ._identify_config import NAVION, read_identify_config
from .._output_folder import staged_output

__all__ = ["IDENTIFY_FILES", "IdentifyDiagnostics", "RecordPiece", "identify_report"]

#: The files the ``identify`` command writes (and replaces with ``--force``).
IDENTIFY_FILES = ("diagnostics.json", "estimates.csv", "fit.png", "residual_acf.png",
                  "result.json")
#: Where output_error's arguments come from, for its refusals (a start out of bounds, ...).
_ESTIMATOR_KEYS = ("the estimator refused it (its initial = [parameters], outputs = [model] "
                   "outputs, estimate = [nuisance])")


class RecordPiece(Record):
    """One gap-free piece of a record read with ``gaps = "split"``: a manoeuvre of the fit.

    Attributes
    ----------
    manoeuvre : int
        Its index among the manoeuvres estimated.
    start_s, end_s : float
        Its first and last sample time [s], on the record's clock.
    samples : int
        Its number of samples.
    """

    manoeuvre: int
    start_s: float
    end_s: float
    samples: int


class IdentifyDiagnostics(Record):
    """What ``unsteady-ss identify`` says of its fit: ``diagnostics.json``.

    Attributes
    ----------
    success : bool
        Whether the estimate succeeded (the exit status 0, else 1).
    message : str
        The estimator's message: why it stopped, or why it failed.
    iterations : int
        Its Gauss-Newton iterations.
    fit : FitDiagnostics or None
        Each output's fit (the estimate's ``diagnostics``).
    estimator : OutputErrorDiagnostics or None
        The estimator's own checks (the estimate's ``extra``).
    pieces : tuple of RecordPiece or None
        The pieces of a record read with ``gaps = "split"`` (None, and left
        out of the file, otherwise).
    reader_warnings : tuple of str or None
        The reader's warnings with ``gaps = "split"``: the pieces dropped.

    See Also
    --------
    identify_report : writes it beside the estimate (``result.json``).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from unsteady_ss.commands import IdentifyDiagnostics, identify_report
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "fit"
    >>> result = identify_report("examples/identify_navion.toml", out)
    >>> doc = IdentifyDiagnostics.load(out / "diagnostics.json")
    >>> doc.success, doc.iterations == result.iterations, doc.pieces is None
    (True, True, True)
    """

    success: bool
    message: str
    iterations: int
    fit: FitDiagnostics | None
    estimator: OutputErrorDiagnostics | None
    pieces: tuple[RecordPiece, ...] | None = None
    reader_warnings: tuple[str, ...] | None = None


def identify_report(config, out, *, force=False, log=print):
    """Estimate the parameters a configuration file names and write the fit into `out`.

    Parameters
    ----------
    config : path-like
        The configuration file (:func:`~unsteady_ss.commands.read_identify_config`).
    out : path-like
        The output folder: absent or empty, or (with `force`) a folder with
        an earlier output; written whole or not at all (also for a fit that
        did not succeed: its files show why).
    force : bool
        Replace the files of :data:`IDENTIFY_FILES` in a non-empty folder.
    log : callable
        Called with one line of text: with ``gaps = "split"``, the pieces
        read (default the builtin ``print``).

    Returns
    -------
    OutputErrorResult
        The estimate (``success`` False for a fit the estimator refused).

    Warns
    -----
    UserWarning
        The reader's, with ``gaps = "split"``: the pieces dropped as too
        short (also in ``diagnostics.json``).

    Raises
    ------
    ValueError, TypeError
        For a configuration, data or aircraft file that is refused (naming
        the key or file), start values the model refuses, or an `out` that
        cannot take the output; `out` is then left as it was.

    See Also
    --------
    unsteady_ss.output_error : the estimator.
    unsteady_ss.read_flight_data : reads the data file.

    Notes
    -----
    With ``gaps = "split"`` in ``[data]`` the record's gap-free pieces are
    the manoeuvres, estimated together: ``estimates.csv`` has the output
    biases and initial states of each, labelled with its time span,
    ``fit.png`` draws them on the record's time axis (the gaps shaded),
    ``residual_acf.png`` one column per piece.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from unsteady_ss.commands import identify_report
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "fit"
    >>> result = identify_report("examples/identify_navion.toml", out)
    >>> result.success, sorted(p.name for p in out.iterdir())
    (True, ['diagnostics.json', 'estimates.csv', 'fit.png', 'residual_acf.png', 'result.json'])
    """
    force = as_flag(force, "force")
    as_instance(log, "log", Callable, "callable (one line of text)")
    cfg = read_identify_config(config)
    data, notes = _read_data(cfg)
    pieces = data if isinstance(data, list) else [data]  # a list: read with gaps = "split"
    builder, nuisance = _model(cfg)
    if isinstance(data, list):
        log(_pieces_line(cfg, pieces, notes, nuisance))
    matplotlib.use("Agg")
    with staged_output(out, force=force, owned=IDENTIFY_FILES) as stage:
        result = _section(_ESTIMATOR_KEYS, output_error, builder, cfg.parameters, data,
                          outputs=cfg.outputs, estimate=nuisance)
        _write_estimates(stage / "estimates.csv", result, pieces)
        split = isinstance(data, list)
        IdentifyDiagnostics(
            success=result.success, message=result.message, iterations=result.iterations,
            fit=result.diagnostics, estimator=result.extra,
            pieces=tuple(RecordPiece(manoeuvre=j, start_s=float(p.time[0]),
                                     end_s=float(p.time[-1]), samples=int(p.time.size))
                         for j, p in enumerate(pieces)) if split else None,
            reader_warnings=tuple(notes) if split else None).save(stage / "diagnostics.json")
        _plot_fit(stage / "fit.png", pieces, result, cfg)
        _plot_acf(stage / "residual_acf.png", pieces, result, cfg)
        result.save(stage / "result.json")
    return result


def _read_data(cfg):
    """The record of ``[data]`` (a list of its pieces with ``gaps = "split"``), and the texts of
    the reader's warnings, each warned again to the caller of :func:`identify_report`."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        data = _section("data", read_flight_data, cfg.data["file"], cfg.data["columns"],
                        **{k: v for k, v in cfg.data.items() if k not in ("file", "columns")})
    for w in caught:
        warnings.warn(str(w.message), w.category, stacklevel=3)
    return data, [str(w.message) for w in caught]


def _pieces_line(cfg, pieces, notes, nuisance):
    """The line :func:`identify_report` logs of a record read with ``gaps = "split"``."""
    name = cfg.data["file"].name
    spans = ", ".join(f"{j}: {_span(p)}" for j, p in enumerate(pieces))
    line = (f"read 1 piece of {name} between its gaps: {_span(pieces[0])}" if len(pieces) == 1
            else f"read {len(pieces)} pieces of {name} between its gaps, estimated together as "
                 f"manoeuvres {spans}")
    if notes:  # the pieces dropped as too short, in the reader's words
        line += f"; the reader warned: {'; '.join(notes)}"
    if len(pieces) > 1 and not (nuisance is not None and nuisance.initial_state):
        line += ("; each piece starts from the trim (set [nuisance] initial_state = true "
                 "unless the aircraft is at rest where the record is cut)")
    return line


def _span(data):
    """The time span of a manoeuvre, ``"2.625 to 12.475 s"``."""
    return f"{data.time[0]:g} to {data.time[-1]:g} s"


def _section(where, function, *args, **kwargs):
    """``function(*args, **kwargs)``; a refusal named by the configuration's table `where`
    (or, not a table's name, followed by that text)."""
    try:
        return function(*args, **kwargs)
    except (ValueError, TypeError) as exc:
        if where == _ESTIMATOR_KEYS:
            raise ValueError(f"identify config: {exc}; {where}") from None
        raise ValueError(f"identify config: [{where}] {exc}") from None


def _model(cfg):
    """The builder of the configuration's parameters, and its Nuisance (or None)."""
    if cfg.aircraft == NAVION:
        aircraft = navion()
    else:
        aircraft = _section("model", read_aircraft, cfg.aircraft)
    sensors = (None if cfg.sensors is None else
               _section("model.sensors", SensorPositions, **cfg.sensors))
    model = _section("model", LongitudinalModel, aircraft, cfg.aerodynamics, sensors=sensors)
    builder = _section("parameters", model.builder, list(cfg.parameters))
    nuisance = _section("nuisance", Nuisance, **cfg.nuisance) if cfg.nuisance else None
    return builder, nuisance


def nuisance_estimates(result, data=None):
    """Return the estimated output biases and initial states of every manoeuvre, with bounds.

    Parameters
    ----------
    result : OutputErrorResult
        A fit of one manoeuvre or several (the identify command's; the
        pieces of a record read with ``gaps = "split"``).
    data : FlightData or sequence of FlightData, optional
        The manoeuvres fitted, as given to the estimator: of several, each
        row's name then says its manoeuvre's time span.

    Returns
    -------
    list of (str, float, float)
        ``(name, estimate, std)``, manoeuvre by manoeuvre, its biases
        first: named ``bias[<output>]`` and ``x0[<state>]`` (the labels of
        ``result.history``) for a fit of one manoeuvre, ``bias[<output>]
        of manoeuvre <j>`` of several, with `data` followed by its span,
        ``(<start> to <end> s)``; empty if none were estimated.

    Raises
    ------
    TypeError, ValueError
        For `data` that is no FlightData, or not one per manoeuvre.

    See Also
    --------
    identify_report : writes them to ``estimates.csv`` after the parameters.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> from unsteady_ss.commands import nuisance_estimates
    >>> fit = us.OutputErrorResult(params={"k": 1.0}, std={"k": 0.1}, std_corrected=None,
    ...     corr=[[1.0]], cov=[[0.01]], names=["k"], noise_cov={"y": 1.0}, residuals=[{}],
    ...     fitted=[{}], initial_states=None, biases=[{"y": 0.5}], cost_history=[0.0],
    ...     iterations=0, simulations=1, success=True, message="", biases_std=[{"y": 0.02}])
    >>> nuisance_estimates(fit)
    [('bias[y]', 0.5, 0.02)]

    Of two manoeuvres, the pieces of a record cut at a gap at 1 s:

    >>> import numpy as np
    >>> pieces = [us.FlightData(t, {"e": np.zeros(t.size)}, {"y": np.zeros(t.size)})
    ...           for t in (np.arange(0.0, 1.0, 0.1), np.arange(2.0, 3.0, 0.1))]
    >>> two = us.OutputErrorResult(params={"k": 1.0}, std={"k": 0.1}, std_corrected=None,
    ...     corr=[[1.0]], cov=[[0.01]], names=["k"], noise_cov={"y": 1.0}, residuals=[{}, {}],
    ...     fitted=[{}, {}], initial_states=None, biases=[{"y": 0.5}, {"y": -0.5}],
    ...     cost_history=[0.0], iterations=0, simulations=1, success=True, message="",
    ...     biases_std=[{"y": 0.02}, {"y": 0.03}])
    >>> nuisance_estimates(two, pieces)[1]
    ('bias[y] of manoeuvre 1 (2 to 2.9 s)', -0.5, 0.03)
    """
    count = len(result.fitted)
    if data is not None:
        data = [data] if isinstance(data, FlightData) else list(
            as_instance(data, "data", (list, tuple), "a FlightData or a list of them"))
        for j, d in enumerate(data):
            as_instance(d, f"data[{j}]", FlightData, "a FlightData")
        if len(data) != count:
            raise ValueError(f"data must be the {count} manoeuvre(s) of the fit; got "
                             f"{len(data)}")
    first = result.history[0].params if result.history else {}
    rows = []
    for j in range(count):
        suffix = "" if count == 1 else f" of manoeuvre {j}" + (
            "" if data is None else f" ({_span(data[j])})")
        if result.biases is not None and result.biases_std is not None:
            rows += [(f"bias[{k}]{suffix}", float(v), float(result.biases_std[j][k]))
                     for k, v in result.biases[j].items()]
        if result.initial_states is not None and result.initial_states_std is not None:
            labels = [k.split(" of ")[0] for k in first  # the manoeuvre's (or the one's)
                      if k.startswith("x0[") and (k.endswith(f" of manoeuvre {j}")
                                                  or (" of " not in k and count == 1))]
            labels = labels or [f"x0[{i}]" for i in range(len(result.initial_states[j]))]
            rows += [(f"{name}{suffix}", float(v), float(s)) for name, v, s in
                     zip(labels, result.initial_states[j], result.initial_states_std[j],
                         strict=True)]
    return rows


def _write_estimates(path, result, pieces):
    """``estimates.csv``: one row per parameter (the columns of :meth:`fit_statistics`), then
    the output biases and initial states estimated, manoeuvre by manoeuvre
    (:func:`nuisance_estimates` of the `pieces` fitted)."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(["parameter", "estimate", "std", "std_percent", "t_ratio",
                     "std_corrected"])
    corrected = result.std_corrected or {}
    rows = [(name, result.params[name], result.std[name]) for name in result.names]
    for name, value, std in rows + nuisance_estimates(result, pieces):
        writer.writerow([name, repr(value), repr(std),
                         repr(100.0 * std / abs(value)) if value else "inf",
                         repr(value / std) if std else "inf",
                         repr(corrected[name]) if name in corrected else ""])
    write_atomic(path, buf.getvalue())


def _plot_fit(path, pieces, result, cfg):
    """``fit.png``: each output measured and fitted, its residual below, the input last; the
    manoeuvres (a record's pieces) on one time axis, the gaps between them shaded."""
    names = list(result.fitted[0])
    ratios = [3, 1.4] * len(names) + [2]
    fig, axes = plt.subplots(len(ratios), 1, sharex=True, figsize=(8, 1.3 * sum(ratios) / 1.5),
                             gridspec_kw={"height_ratios": ratios}, layout="constrained")
    inputs = list(pieces[0].inputs)
    try:
        for i, name in enumerate(names):
            k, unit = DISPLAY_UNITS.get(name, (1.0, "model units"))
            ax, res = axes[2 * i], axes[2 * i + 1]
            for j, data in enumerate(pieces):  # one label each, of the first
                ax.plot(data.time, k * data.outputs[name], ".", ms=2, color="0.45",
                        label=None if j else "measured")
                ax.plot(data.time, k * result.fitted[j][name], "-", lw=1.2, color="C0",
                        label=None if j else "fitted")
                res.plot(data.time, k * result.residuals[j][name], "-", lw=0.8, color="C3")
            ax.set_ylabel(f"{name} [{unit}]")
            ax.legend(fontsize="small", loc="upper right", ncols=2)
            res.axhline(0.0, color="0.6", lw=0.6)
            res.set_ylabel(f"residual\n[{unit}]", fontsize="small")
        for n, name in enumerate(inputs):
            k, unit = DISPLAY_UNITS.get(name, (1.0, "model units"))
            for j, data in enumerate(pieces):
                axes[-1].plot(data.time, k * data.inputs[name], "-", lw=1.2, color=f"C{n}",
                              label=None if j else name)
            axes[-1].set_ylabel(f"input [{unit}]" if len(inputs) > 1 else f"{name} [{unit}]")
        if len(inputs) > 1:
            axes[-1].legend(fontsize="small")
        axes[-1].set_xlabel("time [s]")
        for ax in axes:
            ax.grid(True, alpha=0.3)
        _mark_pieces(axes, pieces)
        cut = f"; {len(pieces)} pieces between gaps (shaded)" if len(pieces) > 1 else ""
        fig.suptitle(f"{cfg.data['file'].name}: measured against fitted ({cfg.aerodynamics} "
                     f"model{'' if result.success else ', fit failed'}){cut}")
        _save(fig, path)
    finally:
        plt.close(fig)


def _mark_pieces(axes, pieces):
    """Shade the gaps between `pieces` on every one of `axes`, number the pieces on the first."""
    if len(pieces) < 2:
        return
    for before, after in zip(pieces, pieces[1:]):
        for ax in axes:
            ax.axvspan(before.time[-1], after.time[0], color="0.88", lw=0, zorder=0)
    for j, data in enumerate(pieces):
        axes[0].text(0.5 * (data.time[0] + data.time[-1]), 1.0, f"manoeuvre {j}",
                     transform=axes[0].get_xaxis_transform(), ha="center", va="bottom",
                     fontsize="small")


def _plot_acf(path, pieces, result, cfg):
    """``residual_acf.png``: :func:`plot_residual_acf`, a column per manoeuvre of several."""
    title = f"{cfg.path.name}: residual autocorrelation (white noise: inside the band)"
    if len(pieces) == 1:
        acf = plot_residual_acf(result)
        acf.figure.suptitle(title)
        _save(acf.figure, path)
        return
    outputs = list(result.diagnostics.outputs)
    fig, axes = plt.subplots(len(outputs), len(pieces), squeeze=False, layout="constrained",
                             figsize=(3.2 * len(pieces) + 1.5, 1.6 * len(outputs) + 1.0))
    try:
        for j, data in enumerate(pieces):
            plot_residual_acf(result, ax=list(axes[:, j]), manoeuvre=j)
            top = axes[0, j]
            top.set_title(f"manoeuvre {j}, {_span(data)}\n{top.get_title()}", fontsize="medium")
        fig.suptitle(title)
        _save(fig, path)
    finally:
        plt.close(fig)


def _save(fig, path):
    """Save `fig` as PNG (whole) and close it."""
    try:
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=110)
        write_atomic(path, buf.getvalue(), mode="wb")
    finally:
        plt.close(fig)
