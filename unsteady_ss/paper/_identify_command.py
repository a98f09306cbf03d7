"""``unsteady-ss identify CONFIG.toml --out DIR``: output error on a user's flight data.

The configuration (:mod:`unsteady_ss.paper._identify_config`) names the
data file, the aircraft and its model, the parameters and their start
values; :func:`~unsteady_ss.output_error` runs with the builder's bounds.
Written through the main job's output folder (whole or not at all):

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
import json

import matplotlib
import matplotlib.pyplot as plt

from .._files import write_atomic
from .._record import to_json
from .._validation import as_flag
from ..aircraft import LongitudinalModel, SensorPositions, navion, read_aircraft
from ..identification import Nuisance, output_error, plot_residual_acf, read_flight_data
from ._identify_config import NAVION, read_identify_config
from ._output_folder import staged_output
from .estimation_plotting import DISPLAY_UNITS

__all__ = ["IDENTIFY_FILES", "identify_report"]

#: The files the ``identify`` command writes (and replaces with ``--force``).
IDENTIFY_FILES = ("diagnostics.json", "estimates.csv", "fit.png", "residual_acf.png",
                  "result.json")
#: Where output_error's arguments come from, for its refusals (a start out of bounds, ...).
_ESTIMATOR_KEYS = ("the estimator refused it (its initial = [parameters], outputs = [model] "
                   "outputs, estimate = [nuisance])")


def identify_report(config, out, *, force=False):
    """Estimate the parameters a configuration file names and write the fit into `out`.

    Parameters
    ----------
    config : path-like
        The configuration file (:func:`~unsteady_ss.paper.commands.read_identify_config`).
    out : path-like
        The output folder: absent or empty, or (with `force`) a folder with
        an earlier output; written whole or not at all (also for a fit that
        did not succeed: its files show why).
    force : bool
        Replace the files of :data:`IDENTIFY_FILES` in a non-empty folder.

    Returns
    -------
    OutputErrorResult
        The estimate (``success`` False for a fit the estimator refused).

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

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from unsteady_ss.paper.commands import identify_report
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "fit"
    >>> result = identify_report("examples/identify_navion.toml", out)
    >>> result.success, sorted(p.name for p in out.iterdir())
    (True, ['diagnostics.json', 'estimates.csv', 'fit.png', 'residual_acf.png', 'result.json'])
    """
    force = as_flag(force, "force")
    cfg = read_identify_config(config)
    data = _section("data", read_flight_data, cfg.data["file"], cfg.data["columns"],
                    **{k: v for k, v in cfg.data.items() if k not in ("file", "columns")})
    builder, nuisance = _model(cfg)
    matplotlib.use("Agg")
    with staged_output(out, force=force, owned=IDENTIFY_FILES) as stage:
        result = _section(_ESTIMATOR_KEYS, output_error, builder, cfg.parameters, data,
                          outputs=cfg.outputs, estimate=nuisance)
        _write_estimates(stage / "estimates.csv", result)
        document = {"success": result.success, "message": result.message,
                    "iterations": result.iterations, "fit": to_json(result.diagnostics),
                    "estimator": to_json(result.extra)}
        write_atomic(stage / "diagnostics.json",
                     json.dumps(document, indent=2, allow_nan=False) + "\n")
        _plot_fit(stage / "fit.png", data, result, cfg)
        acf = plot_residual_acf(result)
        acf.figure.suptitle(f"{cfg.path.name}: residual autocorrelation (white noise: inside "
                            "the band)")
        _save(acf.figure, stage / "residual_acf.png")
        result.save(stage / "result.json")
    return result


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


def nuisance_estimates(result):
    """Return the estimated output biases and initial states of a fit of one record, with bounds.

    Parameters
    ----------
    result : OutputErrorResult
        A fit of one manoeuvre (the identify command's).

    Returns
    -------
    list of (str, float, float)
        ``(name, estimate, std)``, named ``bias[<output>]`` and ``x0[<state>]``
        (the labels of ``result.history``), biases first; empty if none
        were estimated.

    See Also
    --------
    identify_report : writes them to ``estimates.csv`` after the parameters.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> from unsteady_ss.paper.commands import nuisance_estimates
    >>> fit = us.OutputErrorResult(params={"k": 1.0}, std={"k": 0.1}, std_corrected=None,
    ...     corr=[[1.0]], cov=[[0.01]], names=["k"], noise_cov={"y": 1.0}, residuals=[{}],
    ...     fitted=[{}], initial_states=None, biases=[{"y": 0.5}], cost_history=[0.0],
    ...     iterations=0, simulations=1, success=True, message="", biases_std=[{"y": 0.02}])
    >>> nuisance_estimates(fit)
    [('bias[y]', 0.5, 0.02)]
    """
    rows = []
    if result.biases is not None and result.biases_std is not None:
        rows += [(f"bias[{k}]", float(v), float(result.biases_std[0][k]))
                 for k, v in result.biases[0].items()]
    if result.initial_states is not None and result.initial_states_std is not None:
        first = result.history[0].params if result.history else {}
        labels = [k.split(" of ")[0] for k in first  # the first manoeuvre's, or the one's
                  if k.startswith("x0[") and (" of " not in k or k.endswith(" of manoeuvre 0"))]
        labels = labels or [f"x0[{i}]" for i in range(len(result.initial_states[0]))]
        rows += [(name, float(v), float(s)) for name, v, s in
                 zip(labels, result.initial_states[0], result.initial_states_std[0], strict=True)]
    return rows


def _write_estimates(path, result):
    """``estimates.csv``: one row per parameter (the columns of :meth:`fit_statistics`), then
    the output biases and initial states estimated (:func:`nuisance_estimates`)."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(["parameter", "estimate", "std", "std_percent", "t_ratio",
                     "std_corrected"])
    corrected = result.std_corrected or {}
    rows = [(name, result.params[name], result.std[name]) for name in result.names]
    for name, value, std in rows + nuisance_estimates(result):
        writer.writerow([name, repr(value), repr(std),
                         repr(100.0 * std / abs(value)) if value else "inf",
                         repr(value / std) if std else "inf",
                         repr(corrected[name]) if name in corrected else ""])
    write_atomic(path, buf.getvalue())


def _plot_fit(path, data, result, cfg):
    """``fit.png``: each output measured and fitted, its residual below, the input last."""
    names = list(result.fitted[0])
    ratios = [3, 1.4] * len(names) + [2]
    fig, axes = plt.subplots(len(ratios), 1, sharex=True, figsize=(8, 1.3 * sum(ratios) / 1.5),
                             gridspec_kw={"height_ratios": ratios}, layout="constrained")
    try:
        for i, name in enumerate(names):
            k, unit = DISPLAY_UNITS.get(name, (1.0, "model units"))
            ax, res = axes[2 * i], axes[2 * i + 1]
            ax.plot(data.time, k * data.outputs[name], ".", ms=2, color="0.45", label="measured")
            ax.plot(data.time, k * result.fitted[0][name], "-", lw=1.2, color="C0",
                    label="fitted")
            ax.set_ylabel(f"{name} [{unit}]")
            ax.legend(fontsize="small", loc="upper right", ncols=2)
            res.plot(data.time, k * result.residuals[0][name], "-", lw=0.8, color="C3")
            res.axhline(0.0, color="0.6", lw=0.6)
            res.set_ylabel(f"residual\n[{unit}]", fontsize="small")
        for name, values in data.inputs.items():
            k, unit = DISPLAY_UNITS.get(name, (1.0, "model units"))
            axes[-1].plot(data.time, k * values, "-", lw=1.2, label=name)
            axes[-1].set_ylabel(f"input [{unit}]" if len(data.inputs) > 1
                                else f"{name} [{unit}]")
        if len(data.inputs) > 1:
            axes[-1].legend(fontsize="small")
        axes[-1].set_xlabel("time [s]")
        for ax in axes:
            ax.grid(True, alpha=0.3)
        fig.suptitle(f"{cfg.data['file'].name}: measured against fitted ({cfg.aerodynamics} "
                     f"model{'' if result.success else ', fit failed'})")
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
