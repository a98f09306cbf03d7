"""Plots of the gust records of :mod:`unsteady_ss.paper.gust_figures`.

Each function takes a record (read by attribute) and optional axes, labels
every axis with its unit, and returns a ``control.ControlPlot`` (lines as an
array of lists shaped like the axes); none computes anything of substance.
"""

from __future__ import annotations

import control
import matplotlib.pyplot as plt
import numpy as np

from .._axes import given_axes
from .._validation import as_choice
from ..aircraft import OUTPUT_UNITS
from ._plot_checks import check_data, in_band, phase_from_start
from .gust_figures import (
    GUST_OUTPUTS,
    DiscreteGustData,
    GustBodeData,
    KussnerFigureData,
    TurbulenceFigureData,
)

__all__ = ["plot_discrete_gust", "plot_gust_bode", "plot_kussner", "plot_turbulence"]

_UNITS = OUTPUT_UNITS  # q [rad/s], n_z [g], ...
_MODELS = (("quasisteady", "--"), ("unsteady", "-"))


def _axes(axes, rows, cols, figsize):
    """`axes` as a 2-D array (a new figure if None)."""
    if axes is None:
        _, axes = plt.subplots(rows, cols, figsize=figsize, layout="constrained",
                               squeeze=False)
    return given_axes(axes, rows * cols, "ax", f"{rows} x {cols} Axes").reshape(rows, cols)


def _result(lines, axes):
    out = np.empty(axes.shape, dtype=object)
    for idx in np.ndindex(axes.shape):
        out[idx] = lines.get(idx, [])
    return control.ControlPlot(out, axes, axes.flat[0].figure)


def plot_kussner(data, ax=None):
    """Plot Küssner's function: exact, Sears-Sparks, Jones and the exponential fits.

    Parameters
    ----------
    data : KussnerFigureData
        From :func:`unsteady_ss.paper.gust_figures.kussner_figure_data`.
    ax : sequence of 2 Axes, optional
        The functions and their errors (a new 1x2 figure if None).

    Returns
    -------
    control.ControlPlot
        Shape (1, 2): the functions, and their errors against the exact one.

    Raises
    ------
    TypeError
        If `data` is not a KussnerFigureData or `ax` not Axes.
    ValueError
        If `ax` does not hold 2 Axes.

    See Also
    --------
    unsteady_ss.paper.gust_figures.kussner_figure_data : The data.
    unsteady_ss.kussner : Küssner's function.

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> import unsteady_ss as us
    >>> from unsteady_ss.paper.gust_figures import KussnerFigureData, KussnerFitRow
    >>> from unsteady_ss.paper.gust_plotting import plot_kussner
    >>> s = np.linspace(0.0, 20.0, 41)
    >>> exact, jones = us.kussner(s), us.kussner(s, method="jones")
    >>> data = KussnerFigureData(
    ...     s=s, exact=exact, sears_sparks=us.kussner(s, method="sears_sparks"), jones=jones,
    ...     approximation_max_error={"jones": float(np.max(np.abs(jones - exact)))},
    ...     fit_window=20.0, fits=(KussnerFitRow(2, [0.5, 0.5], [0.13, 1.0], 0.08, 0.02),))
    >>> cplt = plot_kussner(data)
    >>> cplt.lines.shape, [len(group) for group in cplt.lines.ravel()]
    ((1, 2), [4, 3])
    >>> plt.close(cplt.figure)
    """
    check_data(data, KussnerFigureData, "kussner_figure_data")
    axes = _axes(ax, 1, 2, (12, 4.5))
    s = data.s
    curves = {"Sears-Sparks": data.sears_sparks, "R. T. Jones": data.jones}
    for row in data.fits:
        curves[f"{row.n_terms}-term fit"] = 1.0 - np.exp(-np.outer(s, row.rates)) @ row.amplitudes
    left = [axes[0, 0].plot(s, data.exact, "k", lw=2, label="exact")[0]]
    right = []
    for label, values in curves.items():
        style = "--" if "fit" not in label else "-"
        left.append(axes[0, 0].plot(s, values, style, lw=1, label=label)[0])
        right.append(axes[0, 1].semilogy(s[1:], np.abs(values - data.exact)[1:], style, lw=1,
                                         label=label)[0])
    axes[0, 0].set_xlabel("s, half-chords since the gust front reached the leading edge [-]")
    axes[0, 0].set_ylabel(r"$\psi(s)$ [-]")
    axes[0, 0].set_title("Küssner's function: exact against its approximations")
    axes[0, 0].set_xlim(0.0, min(30.0, s[-1]))
    axes[0, 1].set_xlabel("s [half-chords]")
    axes[0, 1].set_ylabel(r"$|\psi_{approx} - \psi|$ [-]")
    axes[0, 1].set_title(f"error against the exact function\n(fits on 0 <= s <= "
                         f"{data.fit_window:g} half-chords)")
    for ax in axes.flat:
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize="small")
    return _result({(0, 0): left, (0, 1): right}, axes)


def plot_gust_bode(data, ax=None):
    """Plot the Bode diagrams of ``q`` and ``n_z`` per ``w_gust``, unsteady against quasi-steady.

    Drawn within the models' valid band, ``data.valid_band`` (the whole
    grid if None): the lag states are fitted for reduced frequencies
    ``k = omega c / (2 U) <= 0.5`` (the band of the tail's Ei-term fit,
    the paper's Fig. 5), 42 rad/s for the Navion
    (:func:`unsteady_ss.paper.gust_figures.valid_band`). The phase is the
    record's unwrapped phase shifted by whole turns so that it starts in
    (-180, 180] deg at the lowest frequency drawn.

    Parameters
    ----------
    data : GustBodeData
        From :func:`unsteady_ss.paper.gust_figures.gust_bode_data`.
    ax : 2x2 Axes, optional
        Rows magnitude and phase, a column per output.

    Returns
    -------
    control.ControlPlot
        Shape (2, outputs): magnitude and phase of each output, both models.

    Raises
    ------
    TypeError
        If `data` is not a GustBodeData or `ax` not Axes.
    ValueError
        If `ax` does not hold 2 x (number of outputs) Axes.

    See Also
    --------
    unsteady_ss.paper.gust_figures.gust_bode_data : The data.
    unsteady_ss.paper.plotting.plot_bode_comparison : Any channel of every model.

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from unsteady_ss.paper.gust_figures import GustBodeData, GustChannel
    >>> from unsteady_ss.paper.gust_plotting import plot_gust_bode
    >>> omega = np.geomspace(0.1, 100.0, 30)
    >>> lag = 1.0 / (1.0 + 1j * omega / 5.0)  # a first-order lag, for the picture
    >>> channel = GustChannel(np.abs(lag), np.degrees(np.angle(lag)))
    >>> data = GustBodeData(omega=omega, unsteady={"q": channel, "n_z": channel},
    ...                     quasisteady={"q": channel, "n_z": channel},
    ...                     nstates={"unsteady": 1, "quasisteady": 1},
    ...                     valid_band=np.array([0.0, 40.0]))
    >>> cplt = plot_gust_bode(data)
    >>> cplt.axes.shape, cplt.axes[0, 1].get_title()
    ((2, 2), 'n_z per vertical gust, unsteady against quasi-steady')
    >>> bool(cplt.axes[0, 0].get_xlim()[1] <= 40.0)  # drawn within the band
    True
    >>> plt.close(cplt.figure)
    """
    check_data(data, GustBodeData, "gust_bode_data")
    outputs = list(data.unsteady)
    axes = _axes(ax, 2, len(outputs), (12, 6.5))
    shown = in_band(data.omega, data.valid_band)
    omega = data.omega[shown]
    band = ("" if data.valid_band is None else
            f"; the models' band: up to {data.valid_band[1]:.3g} (reduced frequency 0.5)")
    lines = {}
    for j, out in enumerate(outputs):
        for key, style in _MODELS:
            ch = getattr(data, key)[out]
            label = f"{key} ({data.nstates[key]} states)"
            lines.setdefault((0, j), []).append(
                axes[0, j].loglog(omega, ch.magnitude[shown], style, label=label)[0])
            lines.setdefault((1, j), []).append(
                axes[1, j].semilogx(omega, phase_from_start(ch.phase_deg[shown]), style,
                                    label=label)[0])
        axes[0, j].set_ylabel(f"|{out} / w_gust| [{_UNITS.get(out, '-')} per m/s]")
        axes[1, j].set_ylabel("phase [deg]")
        axes[0, j].set_title(f"{out} per vertical gust, unsteady against quasi-steady")
        for i in range(2):
            axes[i, j].set_xlim(omega[0], omega[-1])
            axes[i, j].set_xlabel("frequency [rad/s]" + band)
            axes[i, j].grid(True, which="both", alpha=0.3)
            axes[i, j].legend(fontsize="small")
    return _result(lines, axes)


def plot_turbulence(data, ax=None, output="n_z"):
    """Plot the turbulence spectra, one output's PSD and the RMS values by severity.

    Parameters
    ----------
    data : TurbulenceFigureData
        From :func:`unsteady_ss.paper.gust_figures.turbulence_figure_data`.
    ax : sequence of 3 Axes, optional
        Gust PSDs, the output's PSD, RMS bars (a new 1x3 figure if None).
    output : str
        The output of the middle panel (``"n_z"`` or ``"q"``).

    Returns
    -------
    control.ControlPlot
        Shape (1, 3): the gust spectra, the output's PSD (shaded beyond
        ``data.valid_band``, the models' band, if given), the RMS bars.

    Raises
    ------
    TypeError
        If `data` is not a TurbulenceFigureData or `ax` not Axes.
    ValueError
        If `output` is not one of ``q``, ``n_z`` or `ax` does not hold 3 Axes.

    See Also
    --------
    unsteady_ss.paper.gust_figures.turbulence_figure_data : The data.
    unsteady_ss.turbulence_psd : The spectra.

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> import unsteady_ss as us
    >>> from unsteady_ss.paper.gust_figures import (TurbulenceCase, TurbulenceFigureData,
    ...                                           VonKarmanRMS)
    >>> from unsteady_ss.paper.gust_plotting import plot_turbulence
    >>> omega = np.geomspace(0.01, 100.0, 50)
    >>> psd = us.turbulence_psd(omega, 3.0, 533.0, 54.9)  # Dryden [(m/s)^2 per rad/s]
    >>> case = TurbulenceCase(3.0, 533.0, {"q": 0.01, "n_z": 0.1}, {"q": 0.012, "n_z": 0.11},
    ...                       {"q": 0.84, "n_z": 0.92}, 1e-12)
    >>> data = TurbulenceFigureData(
    ...     omega=omega, altitude=1524.0, airspeed=54.9,
    ...     input_psd={"dryden": psd, "von_karman": psd, "von_karman_handbook": psd},
    ...     response_psd={m: {"q": 1e-4 * psd, "n_z": 1e-2 * psd}
    ...                   for m in ("unsteady", "quasisteady")},
    ...     cases={"moderate": case}, von_karman_max_db={"handbook": 0.5},
    ...     von_karman_band=np.array([0.1, 10.0]),
    ...     von_karman=VonKarmanRMS(3.0, 762.0, {("unsteady", "q"): 0.012},
    ...                             {("handbook_3", "unsteady", "q"): -0.14}))
    >>> cplt = plot_turbulence(data, output="q")
    >>> cplt.axes.shape, cplt.axes[0, 2].get_ylabel()
    ((1, 3), 'RMS q [rad/s]')
    >>> plt.close(cplt.figure)
    """
    check_data(data, TurbulenceFigureData, "turbulence_figure_data")
    as_choice(output, "output", GUST_OUTPUTS)
    axes = _axes(ax, 1, 3, (16, 4.5))
    omega, unit = data.omega, _UNITS[output]
    labels = {"dryden": "Dryden", "von_karman": "von Kármán",
              "von_karman_handbook": "von Kármán, MIL-HDBK-1797 3rd-order filter"}
    first = [axes[0, 0].loglog(omega, data.input_psd[k], style, label=labels[k])[0]
             for k, style in (("dryden", "-"), ("von_karman", "-"), ("von_karman_handbook", ":"))]
    axes[0, 0].set_ylabel(r"$\Phi_w$ [(m/s)$^2$ per rad/s]")
    axes[0, 0].set_title(f"gust spectra, Dryden against von Kármán\n(moderate, "
                        f"{data.altitude:.0f} m, {data.airspeed:.1f} m/s)")
    second = [axes[0, 1].loglog(omega, data.response_psd[k][output], style, label=k)[0]
              for k, style in _MODELS]
    if data.valid_band is not None and data.valid_band[1] < omega[-1]:
        second.append(axes[0, 1].axvspan(data.valid_band[1], omega[-1], color="0.85",
                                         label="beyond the models' band (k > 0.5)"))
    axes[0, 1].set_ylabel(f"PSD of {output} [{unit}$^2$ per rad/s]")
    axes[0, 1].set_title(f"{output} PSD, moderate Dryden:\nunsteady against quasi-steady")
    for ax in axes[0, :2]:
        ax.set_xlabel("frequency [rad/s]")
    severities = list(data.cases)
    x = np.arange(len(severities))
    third = []
    for offset, (key, _) in zip((-0.2, 0.2), _MODELS, strict=True):
        values = [getattr(data.cases[s], f"rms_{key}")[output] for s in severities]
        third.extend(axes[0, 2].bar(x + offset, values, 0.4, label=key))
    axes[0, 2].set_xticks(x, [f"{s}\n(ratio {data.cases[s].rms_ratio[output]:.3f})"
                              for s in severities])
    axes[0, 2].set_xlabel("severity (MIL-F-8785C)")
    axes[0, 2].set_ylabel(f"RMS {output} [{unit}]")
    axes[0, 2].set_title(f"RMS {output} in Dryden turbulence:\nunsteady against quasi-steady")
    for ax in axes.flat:
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize="small")
    return _result({(0, 0): first, (0, 1): second, (0, 2): third}, axes)


def plot_discrete_gust(data, ax=None):
    """Plot the responses of both models to the discrete ``1 - cos`` gust.

    Parameters
    ----------
    data : DiscreteGustData
        From :func:`unsteady_ss.paper.gust_figures.discrete_gust_data`.
    ax : sequence of Axes, optional
        One per output (a new row if None).

    Returns
    -------
    control.ControlPlot
        Shape (1, outputs): each output of both models against time [s].

    Raises
    ------
    TypeError
        If `data` is not a DiscreteGustData or `ax` not Axes.
    ValueError
        If `ax` does not hold one Axes per output.

    See Also
    --------
    unsteady_ss.paper.gust_figures.discrete_gust_data : The data.
    unsteady_ss.discrete_gust_response : One model's response.

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from unsteady_ss.paper.gust_figures import DiscreteGustData
    >>> from unsteady_ss.paper.gust_plotting import plot_discrete_gust
    >>> t = np.linspace(0.0, 1.0, 101)
    >>> gust = 7.5 * (1.0 - np.cos(2.0 * np.pi * t))  # a 1 - cos gust of 1 s, for the picture
    >>> n_z = {"unsteady": 0.9 * gust / 7.5, "quasisteady": gust / 7.5}
    >>> data = DiscreteGustData(
    ...     gust_length=42.0, amplitude=15.0, time=t, gust=gust,
    ...     responses={k: {"n_z": v} for k, v in n_z.items()},
    ...     peaks={k: {"n_z": float(v.max())} for k, v in n_z.items()},
    ...     peak_times={k: {"n_z": 0.5} for k in n_z}, peak_ratio={"n_z": 0.9},
    ...     pratt_load_factor=1.9, wing_duhamel_error=0.01)
    >>> cplt = plot_discrete_gust(data)
    >>> [line.get_label() for line in cplt.lines[0, 0]]
    ['quasisteady (peak 2 g)', 'unsteady (peak 1.8 g)']
    >>> plt.close(cplt.figure)
    """
    check_data(data, DiscreteGustData, "discrete_gust_data")
    outputs = list(data.peaks["unsteady"])
    axes = _axes(ax, 1, len(outputs), (12, 4.2))
    lines = {}
    for j, out in enumerate(outputs):
        ax = axes[0, j]
        for key, style in _MODELS:
            lines.setdefault((0, j), []).append(ax.plot(
                data.time, data.responses[key][out], style,
                label=f"{key} (peak {data.peaks[key][out]:.3g} {_UNITS.get(out, '')})")[0])
        ax.set_xlabel("time [s]")
        ax.set_ylabel(f"{out} increment [{_UNITS.get(out, '-')}]")
        ax.set_title(f"{out} in a {data.amplitude:.1f} m/s, {data.gust_length:.1f} m "
                     "1 - cos gust:\nunsteady against quasi-steady")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small")
    return _result(lines, axes)
