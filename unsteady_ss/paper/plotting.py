"""Plots of the data computed in :mod:`unsteady_ss.paper.figures`.

Each function takes a record of that module (read by attribute) and an
optional ``ax`` (one Axes, or a sequence of them for several panels), and
returns a :class:`control.ControlPlot` as python-control's plot functions do
(python-control 0.10.2): ``.lines`` an array shaped like ``.axes`` whose
entries are the lists of ``Line2D`` drawn in each panel, ``.axes``,
``.figure`` and ``.legend``. Each line's ``gid`` (``line.get_gid()``) is its
key (e.g. ``"eq17_A"``); :func:`line_by_gid` finds it. None computes
anything of substance.
"""

from __future__ import annotations

import control
import matplotlib.pyplot as plt
import numpy as np

from .._axes import given_axes
from .._validation import as_choice, as_flag, as_pair, as_positive_scalar
from ..aircraft import OUTPUT_UNITS, ModelComparisonData
from ._plot_checks import check_data, in_band, phase_from_start
from .figures import (
    Fig3Data,
    Fig5Data,
    Fig6Data,
    JonesFehlnerIndicialData,
    VerificationData,
)

__all__ = ["plot_fig3", "plot_jones_fehlner_indicial", "plot_fig5", "plot_fig5_error_vs_order",
           "plot_bode_comparison", "plot_impulse_comparison", "plot_verification",
           "line_by_gid"]

# Units of the longitudinal models' signals (unsteady_ss.longitudinal_model):
# the outputs' (unsteady_ss.OUTPUT_UNITS), then the inputs ("elevator" and the
# gust angle in rad, the gust velocity in m/s).
_UNITS = {**OUTPUT_UNITS, "elevator": "rad", "alpha_g_w": "rad", "w_gust": "m/s"}


def _unit(signal, role):
    """The unit of a model's `signal` (its `role`: ``"output"``/``"input"``) for a label."""
    as_choice(signal, f"data.{role} (a signal of known unit)", sorted(_UNITS))
    return _UNITS[signal]

# Line styles of the models of Fig. 6, drawn in this order (then any other).
_MODEL_STYLES = {"quasisteady": "--", "unsteady": "-"}
_OTHER_MODEL_STYLES = (":", "-.", (0, (5, 1, 1, 1)))


def _new_axes(n=1, figsize=(6.4, 4.2)):
    fig, axes = plt.subplots(1, n, figsize=figsize, layout="constrained", squeeze=False)
    return axes[0] if n > 1 else axes[0, 0]


def _axes_array(ax, n):
    """`ax` as a flat object array of `n` Axes, checked."""
    return given_axes(ax, n)


def _control_plot(axes, shape=None):
    """A ControlPlot of what `axes` hold (lines drawn with a gid), shaped `shape`."""
    axes = np.asarray(axes, dtype=object).ravel()
    lines = np.empty(axes.size, dtype=object)
    legends = np.empty(axes.size, dtype=object)
    for i, ax in enumerate(axes):
        lines[i] = [line for line in ax.get_lines() if line.get_gid() is not None]
        legends[i] = ax.get_legend()
    shape = (1, axes.size) if shape is None else shape
    return control.ControlPlot(lines.reshape(shape), axes.reshape(shape), axes[0].figure,
                               legends.reshape(shape))


def line_by_gid(cplt, gid):
    """Return the line of a :class:`control.ControlPlot` of this module with this key.

    Parameters
    ----------
    cplt : control.ControlPlot
        Returned by a plot function of this module.
    gid : str
        The line's key (its ``gid``), e.g. ``"eq17_A"``.

    Returns
    -------
    matplotlib.lines.Line2D
        The first line whose ``gid`` is `gid`.

    Raises
    ------
    KeyError
        If no line of `cplt` has that key.

    See Also
    --------
    plot_fig3 : One of the plots whose lines carry keys.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from unsteady_ss.paper.figures import fig3_data
    >>> from unsteady_ss.paper.plotting import line_by_gid, plot_fig3
    >>> cplt = plot_fig3(fig3_data(n_points=11))
    >>> line_by_gid(cplt, "eq12_A6").get_label()
    'Eq. 12, A = 6'
    >>> plt.close(cplt.figure)
    """
    for group in np.asarray(cplt.lines, dtype=object).ravel():
        for line in group:
            if line.get_gid() == gid:
                return line
    raise KeyError(f"no line with gid {gid!r}")


def _plot(ax, gid, *args, **kwargs):
    """``ax.plot`` of one line, tagged with its key."""
    line = ax.plot(*args, **kwargs)[0]
    line.set_gid(gid)
    return line


def plot_fig3(data, ax=None):
    """Plot Fig. 3: indicial lift of elliptic wings, Eq. 12 against R. T. Jones.

    Parameters
    ----------
    data : Fig3Data
        From :func:`unsteady_ss.paper.figures.fig3_data`.
    ax : matplotlib.axes.Axes, optional
        Where to draw (a new figure if None).

    Returns
    -------
    control.ControlPlot
        Lines ``eq12_A<A>``, ``jones_root_A<A>``, ``jones_mean_A<A>``.

    Raises
    ------
    TypeError
        If `data` is not a Fig3Data or `ax` not Axes.
    ValueError
        If `ax` does not hold one Axes.

    See Also
    --------
    unsteady_ss.paper.figures.fig3_data : The data.
    line_by_gid : A line by its key.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from unsteady_ss.paper.figures import fig3_data
    >>> from unsteady_ss.paper.plotting import plot_fig3
    >>> cplt = plot_fig3(fig3_data(n_points=11))
    >>> sorted(line.get_gid() for line in cplt.lines[0, 0])[:3]
    ['eq12_A3', 'eq12_A6', 'jones_mean_A3']
    >>> plt.close(cplt.figure)
    """
    check_data(data, Fig3Data, "fig3_data")
    ax = _axes_array(_new_axes() if ax is None else ax, 1)[0]
    s = data.s
    colours = {"3": "C0", "6": "C3"}
    for key, curves in data.curves.items():
        c = colours.get(key)
        _plot(ax, f"eq12_A{key}", s, curves.eq12, color=c, lw=2, label=f"Eq. 12, A = {key}")
        _plot(ax, f"jones_root_A{key}", s, curves.jones_root_chord, color=c, ls="--",
              label=f"Jones, A = {key} (s per root half-chord)")
        _plot(ax, f"jones_mean_A{key}", s, curves.jones_mean_chord, color=c, ls=":",
              label=f"Jones, A = {key} (s per mean half-chord)")
    ax.set_xlabel("s, wing half-chords travelled (mean chord) [-]")
    ax.set_ylabel(r"$\Delta C_L / (C_{L\alpha})_\infty$ [-]")
    ax.set_title("Fig. 3: indicial lift of elliptic wings, Eq. 12 against R. T. Jones")
    ax.set_xlim(s[0], s[-1])
    ax.set_ylim(0.5, 1.0)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small", loc="lower right")
    return _control_plot([ax])


def plot_jones_fehlner_indicial(data, ax=None, downwash_ylim=(-1.5, 2.5)):
    """Plot wing lift, tail lift and tail downwash against their exponential fits.

    Parameters
    ----------
    data : JonesFehlnerIndicialData
        From :func:`unsteady_ss.paper.figures.jones_fehlner_indicial_data`.
    ax : sequence of 3 Axes, optional
        Where to draw (a new 1x3 figure if None).
    downwash_ylim : (float, float)
        Vertical limits (low < high) of the downwash panel (the function is
        infinite at its singularity).

    Returns
    -------
    control.ControlPlot
        Lines ``wing_exact``, ``wing_fit``, ``tail_exact``, ``tail_paper``,
        ``tail_fitted``, ``downwash_<exact|paper|fitted>`` (and the
        ``singularity`` marker).

    Raises
    ------
    TypeError
        If `data` is not a JonesFehlnerIndicialData or `ax` not Axes.
    ValueError
        If `ax` does not hold 3 Axes, or `downwash_ylim` is not (low, high).

    See Also
    --------
    unsteady_ss.paper.figures.jones_fehlner_indicial_data : The data.
    line_by_gid : A line by its key.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from unsteady_ss.paper.figures import jones_fehlner_indicial_data
    >>> from unsteady_ss.paper.plotting import line_by_gid, plot_jones_fehlner_indicial
    >>> cplt = plot_jones_fehlner_indicial(jones_fehlner_indicial_data(n_points=61))
    >>> cplt.lines.shape, line_by_gid(cplt, "singularity").get_label()
    ((1, 3), 'singularity s* = 5.29')
    >>> plt.close(cplt.figure)
    """
    check_data(data, JonesFehlnerIndicialData, "jones_fehlner_indicial_data")
    limits = as_pair(downwash_ylim, "downwash_ylim")  # reversed, the lines were masked away
    axes = _axes_array(_new_axes(3, figsize=(14, 4.2)) if ax is None else ax, 3)
    s = data.s
    geo = data.geometry
    wing = data.wing_lift
    ax = axes[0]
    _plot(ax, "wing_exact", s, wing.exact, lw=2, label="Eq. 12")
    _plot(ax, "wing_fit", s, wing.fit, "--",
          label=f"{wing.model.n_terms}-term fit (max err {wing.max_error:.1e})")
    ax.set_ylabel(r"$\Delta C_{L} / (C_{L\alpha})_\infty$ [-]")
    ax.set_title(f"Wing lift (A = {geo.aspect_ratio:g}):\nEq. 12 against its fit")
    ax = axes[1]
    _plot(ax, "tail_exact", s, data.tail_lift.exact, lw=2, label="Eq. 14")
    _plot(ax, "tail_paper", s, data.tail_lift.paper, "--", label="Eq. 15, paper a, b")
    _plot(ax, "tail_fitted", s, data.tail_lift.fitted, ":", lw=2, label="Eq. 15, fitted a, b")
    ax.set_ylabel(r"$\Delta C_{Lt} / (C_{L\alpha})_{\infty,t}$ [-]")
    ax.set_title(f"Tail lift (A_t = {geo.tail_aspect_ratio:g}, c_w/c_t = "
                 f"{geo.chord_ratio:g}, wake {geo.wake_speed_ratio:g} U):\nEq. 14 against Eq. 15")
    ax = axes[2]
    loc = data.singularity.location
    lo, hi = limits
    for key, style, label in (("exact", "-", "Eq. 13"), ("paper", "--", "Eq. 16, paper f, g, h"),
                              ("fitted", ":", "Eq. 16, fitted f, g, h")):
        values = getattr(data.downwash, key)
        y = np.where((values < lo - 1) | (values > hi + 1), np.nan, values)
        _plot(ax, f"downwash_{key}", s, y, style, lw=2 if key != "paper" else 1.5, label=label)
    ax.axvline(loc, color="k", lw=0.8, ls="-.",
               label=f"singularity s* = {loc:.2f}").set_gid("singularity")
    ax.set_ylim(lo, hi)
    ax.set_ylabel(r"$\Delta\epsilon / (d\epsilon/d\alpha)_\infty$ [-]")
    ax.set_title(f"Downwash at the tail (l_t/(c_w/2) = {geo.tail_arm:g}):\nEq. 13 against Eq. 16")
    for ax in axes:
        ax.set_xlabel("s, wing half-chords travelled [-]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small", loc="lower right")
        ax.set_xlim(s[0], s[-1])
    return _control_plot(axes)


_FIG5_STYLES = {
    "eq17": ("-", 2.2, "Eq. 17 (exact Ei term)"),
    "indicial": ("--", 1.6, "exact indicial Eq. 13-14 (Fourier)"),
    "statespace": (":", 2.4, "state-space model"),
    "delay": ("-.", 1.4, "downwash as pure delay l_t/U"),
    "delay_pade": ((0, (1, 3)), 1.4, "pure delay, Pade"),
}


def plot_fig5(data, ax=None):
    """Plot Fig. 5: ``A(omega)`` and ``B(omega)`` of the tail lift in plunge.

    Parameters
    ----------
    data : Fig5Data
        From :func:`unsteady_ss.paper.figures.fig5_data`.
    ax : sequence of 2 Axes, optional
        Where to draw A and B (a new 1x2 figure if None).

    Returns
    -------
    control.ControlPlot
        Lines ``<method>_A`` and ``<method>_B`` per method, ``quasisteady``.

    Raises
    ------
    TypeError
        If `data` is not a Fig5Data or `ax` not Axes.
    ValueError
        If `ax` does not hold 2 Axes.

    See Also
    --------
    unsteady_ss.paper.figures.fig5_data : The data.
    plot_fig5_error_vs_order : The error of the state-space model.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from unsteady_ss.paper.figures import fig5_data
    >>> from unsteady_ss.paper.plotting import line_by_gid, plot_fig5
    >>> cplt = plot_fig5(fig5_data(n_points=5, orders=()))
    >>> line_by_gid(cplt, "quasisteady").get_label()
    'quasi-steady 1.681'
    >>> plt.close(cplt.figure)
    """
    check_data(data, Fig5Data, "fig5_data")
    axes = _axes_array(_new_axes(2, figsize=(12, 4.5)) if ax is None else ax, 2)
    omega = data.omega
    for key, response in data.methods.items():
        style, width, label = _FIG5_STYLES[key]
        if key == "statespace":
            label = f"{label} ({data.statespace.order} states)"
        if key == "delay_pade":
            label = f"pure delay, Pade order {data.pade_order}"
        for ax, part in zip(axes, ("A", "B"), strict=True):
            _plot(ax, f"{key}_{part}", omega, getattr(response, part), ls=style, lw=width,
                  label=label)
    _plot(axes[0], "quasisteady", [0.0], [data.quasisteady], "ko", ms=6,
          label=f"quasi-steady {data.quasisteady:.4g}")
    for ax, part in zip(axes, ("A", "B"), strict=True):
        ax.set_xlabel(r"reduced frequency $\omega$ [rad per wing half-chord]")
        ax.set_ylabel(f"{part}($\\omega$) [per rad of $\\alpha$]")
        ax.grid(True, alpha=0.3)
        ax.set_xlim(omega[0], omega[-1])
    for ax, part in zip(axes, ("Re", "Im"), strict=True):
        ax.set_title(f"Tail lift in plunge, {part} " r"$C_{Lt}(i\omega)/\alpha$: "
                     "Eq. 17 against its models")
    for ax in axes:
        ax.legend(fontsize="small", loc="upper left")
    return _control_plot(axes)


def plot_fig5_error_vs_order(data, ax=None, tolerance=0.01):
    """Plot the state-space model's error against its Ei-term order (Fig. 5 study).

    Parameters
    ----------
    data : Fig5Data
        From :func:`unsteady_ss.paper.figures.fig5_data`.
    ax : matplotlib.axes.Axes, optional
        Where to draw (a new figure if None).
    tolerance : float
        Drawn as a horizontal line, > 0 (a fraction; default 0.01, 1 %).

    Returns
    -------
    control.ControlPlot
        Lines ``error`` and ``tolerance``.

    Raises
    ------
    TypeError
        If `data` is not a Fig5Data or `ax` not Axes.
    ValueError
        If `tolerance` is not positive or `ax` does not hold one Axes.

    See Also
    --------
    unsteady_ss.paper.figures.fig5_data : The data (its ``orders``).
    plot_fig5 : The responses.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from unsteady_ss.paper.figures import fig5_data
    >>> from unsteady_ss.paper.plotting import line_by_gid, plot_fig5_error_vs_order
    >>> cplt = plot_fig5_error_vs_order(fig5_data(n_points=5, orders=(1, 2)))
    >>> line_by_gid(cplt, "error").get_xdata().tolist()
    [1, 2]
    >>> plt.close(cplt.figure)
    """
    check_data(data, Fig5Data, "fig5_data")
    tolerance = as_positive_scalar(tolerance, "tolerance")
    ax = _axes_array(_new_axes() if ax is None else ax, 1)[0]
    study = data.error_vs_order
    line = ax.semilogy(study.ei_order, 100 * study.max_error, "o-",
                       label="max |model - Eq. 17| / max |Eq. 17|")[0]
    line.set_gid("error")
    ax.axhline(100 * tolerance, color="k", ls="--", lw=1,
               label=f"{100 * tolerance:g} % target").set_gid("tolerance")
    ax.set_xlabel("Ei-term model order [states]; the model adds 2 lag states")
    ax.set_ylabel("max error over the band [% of max |C_Lt|]")
    ax.set_title(f"State-space model against Eq. 17: its error\nfor reduced frequencies 0 "
                 f"to {data.omega[-1]:g} rad per half-chord")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="small")
    return _control_plot([ax])


def _model_order(models):
    """Model keys in drawing order: quasi-steady, unsteady, then the others."""
    first = [key for key in _MODEL_STYLES if key in models]
    return first + [key for key in models if key not in _MODEL_STYLES]


def _model_style(key, index):
    return _MODEL_STYLES.get(key, _OTHER_MODEL_STYLES[index % len(_OTHER_MODEL_STYLES)])


def plot_bode_comparison(data, ax=None, title=None, *, dB=False):
    """Plot the Bode diagram of one channel, every longitudinal model (Fig. 6).

    A :class:`~unsteady_ss.paper.figures.Fig6Data` is drawn within the
    models' valid band, its ``valid_band`` (reduced frequency ``k = omega c
    / (2 U) <= 0.5``, the band of the lag-state fits; 42 rad/s for the
    Navion), as the gust Bode plot is; other data on their whole grid. The
    phase is shifted by whole turns so that it starts in (-180, 180] deg at
    the lowest frequency drawn.

    Parameters
    ----------
    data : ModelComparisonData
        :func:`unsteady_ss.compare_models`, or
        :func:`unsteady_ss.paper.figures.fig6_data`.
    ax : sequence of 2 Axes, optional
        Magnitude and phase (a new 2x1 figure if None).
    title : str, optional
        Default "<output> per <input>: unsteady against quasi-steady".
    dB : bool
        Magnitude in decibels, ``20 log10 |G|`` (default: absolute, log scale),
        as python-control's ``bode_plot(dB=...)``.

    Returns
    -------
    control.ControlPlot
        Shape (2, 1); lines ``<model>_magnitude`` and ``<model>_phase``.

    Raises
    ------
    TypeError
        If `data` is not a ModelComparisonData, `ax` not Axes or `dB` not a bool.
    ValueError
        If `ax` does not hold 2 Axes, or a signal has no known unit.

    See Also
    --------
    unsteady_ss.compare_models : The data.
    unsteady_ss.paper.figures.fig6_data : Fig. 6's data.
    plot_impulse_comparison : The impulse responses.

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> import unsteady_ss as us
    >>> from unsteady_ss.paper.plotting import plot_bode_comparison
    >>> data = us.compare_models(us.navion(), omega=np.geomspace(0.1, 30.0, 40),
    ...                          aerodynamics=["quasisteady", "quasisteady_alpha_dot"])
    >>> cplt = plot_bode_comparison(data, dB=True)
    >>> cplt.axes.shape, cplt.axes[0, 0].get_ylabel()
    ((2, 1), '|q / elevator| [dB re 1 rad/s per rad]')
    >>> plt.close(cplt.figure)
    """
    check_data(data, ModelComparisonData, "unsteady_ss.compare_models or fig6_data")
    as_flag(dB, "dB")  # before a figure is made
    if ax is None:
        _, ax = plt.subplots(2, 1, figsize=(7, 6.5), sharex=True, layout="constrained")
    axes = _axes_array(ax, 2)
    band = data.valid_band if isinstance(data, Fig6Data) else None
    shown = in_band(data.omega, band)
    omega = data.omega[shown]
    unit, input_unit = _unit(data.output, "output"), _unit(data.input, "input")
    others = 0
    for key in _model_order(data.models):
        model = data.models[key]
        style = _model_style(key, others)
        others += key not in _MODEL_STYLES
        label = f"{key} ({model.nstates} states)"
        magnitude = model.magnitude[shown]
        if dB:
            line = axes[0].semilogx(omega, 20 * np.log10(magnitude), style, label=label)[0]
        else:
            line = axes[0].loglog(omega, magnitude, style, label=label)[0]
        line.set_gid(f"{key}_magnitude")
        axes[1].semilogx(omega, phase_from_start(model.phase_deg[shown]), style,
                         label=label)[0].set_gid(f"{key}_phase")
    per = f"{unit} per {input_unit}"
    axes[0].set_ylabel(f"|{data.output} / {data.input}| [dB re 1 {per}]" if dB
                       else f"|{data.output} / {data.input}| [{per}]")
    axes[1].set_ylabel("phase [deg]")
    within = ("" if band is None else
              f"; the models' band: up to {band[1]:.3g} (reduced frequency 0.5)")
    for ax in axes:
        ax.set_xlim(omega[0], omega[-1])
        ax.set_xlabel("frequency [rad/s]" + within)
    axes[0].set_title(title or f"{data.output} per {data.input}: unsteady against "
                      "quasi-steady")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize="small")
    return _control_plot(axes, (2, 1))


def plot_impulse_comparison(data, ax=None):
    """Plot the impulse responses of one channel, every longitudinal model.

    Parameters
    ----------
    data : ModelComparisonData
        As for :func:`plot_bode_comparison`.
    ax : matplotlib.axes.Axes, optional
        Where to draw (a new figure if None).

    Returns
    -------
    control.ControlPlot
        One line per model, keyed by its name (``quasisteady``, ``unsteady``, ...).

    Raises
    ------
    TypeError
        If `data` is not a ModelComparisonData or `ax` not Axes.
    ValueError
        If `ax` does not hold one Axes.

    See Also
    --------
    unsteady_ss.compare_models : The data.
    plot_bode_comparison : The frequency responses.

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> import unsteady_ss as us
    >>> from unsteady_ss.paper.plotting import plot_impulse_comparison
    >>> data = us.compare_models(us.navion(), omega=np.geomspace(0.1, 30.0, 40),
    ...                          aerodynamics=["quasisteady", "quasisteady_alpha_dot"])
    >>> cplt = plot_impulse_comparison(data)
    >>> sorted(line.get_gid() for line in cplt.lines[0, 0])
    ['quasisteady', 'quasisteady_alpha_dot']
    >>> plt.close(cplt.figure)
    """
    check_data(data, ModelComparisonData, "unsteady_ss.compare_models or fig6_data")
    ax = _axes_array(_new_axes() if ax is None else ax, 1)[0]
    unit, input_unit = _unit(data.output, "output"), _unit(data.input, "input")
    others = 0
    for key in _model_order(data.models):
        style = _model_style(key, others)
        others += key not in _MODEL_STYLES
        _plot(ax, key, data.time, data.models[key].impulse, style, label=key)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"{data.output} per unit {data.input} impulse [({unit}) per ({input_unit} s)]")
    ax.set_title(f"Impulse response {data.output} to {data.input}: unsteady against "
                 "quasi-steady")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    return _control_plot([ax])


def plot_verification(data, ax=None):
    """Plot the elevator-pulse check: state space against Duhamel integration.

    Parameters
    ----------
    data : VerificationData
        ``fig6_data(...).verification``.
    ax : matplotlib.axes.Axes, optional
        Where to draw (a new figure if None).

    Returns
    -------
    control.ControlPlot
        Lines ``exact``, ``fitted``, ``statespace``, ``quasisteady``.

    Raises
    ------
    TypeError
        If `data` is not a VerificationData or `ax` not Axes.
    ValueError
        If `ax` does not hold one Axes.

    See Also
    --------
    unsteady_ss.paper.figures.fig6_data : The data (its ``verification``).
    unsteady_ss.integrate_longitudinal : The Duhamel integration.

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from unsteady_ss.paper.figures import VerificationData
    >>> from unsteady_ss.paper.plotting import line_by_gid, plot_verification
    >>> t = np.linspace(0.0, 1.0, 11)
    >>> q = np.sin(t)  # a made-up response, for the picture
    >>> check = VerificationData(t, 0 * t, q, q, 1.01 * q, 1.1 * q, 3, 0.01, 0.001, 0.1)
    >>> cplt = plot_verification(check)
    >>> line_by_gid(cplt, "statespace").get_label()
    'state space (1.00 % of peak from exact)'
    >>> plt.close(cplt.figure)
    """
    check_data(data, VerificationData, "fig6_data(...).verification")
    ax = _axes_array(_new_axes() if ax is None else ax, 1)[0]
    t = data.time
    _plot(ax, "exact", t, data.q_duhamel_exact, lw=2.5, label="Duhamel, exact indicial Eq. 12-14")
    _plot(ax, "fitted", t, data.q_duhamel_fitted, "--", label="Duhamel, fitted kernels")
    _plot(ax, "statespace", t, data.q_statespace, ":", lw=2,
          label=f"state space ({100 * data.statespace_vs_exact:.2f} % of peak from exact)")
    _plot(ax, "quasisteady", t, data.q_quasisteady, "-.",
          label=f"quasi-steady ({100 * data.quasisteady_vs_exact:.1f} %)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("pitch rate q [rad/s]")
    ax.set_title("Elevator pulse: state-space model against Duhamel integration")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    return _control_plot([ax])
