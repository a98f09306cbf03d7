"""Plots of output-error estimates: the fit of every manoeuvre and the convergence.

:func:`plot_estimation_fit` draws measured against fitted outputs, one
column per manoeuvre, with the residuals below each output;
:func:`plot_estimation_convergence` draws the cost and each parameter's
distance from the estimate over the iterations (``result.history``). Both
take ``ax`` and return a ``control.ControlPlot``; neither computes
anything beyond unit conversion for display.
"""

from __future__ import annotations

from typing import NamedTuple

import control
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import MaxNLocator

from .._axes import given_axes
from .._validation import as_choice, as_flag, as_instance, as_names, as_pair
from ..aircraft import DISPLAY_UNITS
from ..identification import FlightData, OutputErrorResult

__all__ = ["MANOEUVRE_PAD", "manoeuvre_window", "plot_estimation_convergence",
           "plot_estimation_fit"]

#: Seconds before a manoeuvre's input leaves its initial value and after it
#: last differs from it that :func:`manoeuvre_window` shows: the short
#: period of a light aircraft (about 1 s) has died out 3 s after the input.
MANOEUVRE_PAD = (1.0, 3.0)

# Differences below this many float64 epsilons of the final value are
# rounding, left out of the log axes of plot_estimation_convergence.
_ROUNDING_EPS = 8.0


def _grid(axes, rows, cols, sharex):
    """A (rows, cols) array of Axes: new ones if `axes` is None, else `axes` reshaped."""
    if axes is None:
        fig, grid = plt.subplots(rows, cols, figsize=(4.5 * cols + 2, 1.9 * rows + 0.6),
                                 sharex=sharex, squeeze=False, layout="constrained")
        return fig, grid
    grid = given_axes(axes, rows * cols, "ax",
                      f"{rows} x {cols} Axes (rows x manoeuvres)").reshape(rows, cols)
    return grid[0, 0].figure, grid


def _is_manoeuvres(value):
    """Whether `value` is a FlightData or a non-empty list or tuple of them."""
    if isinstance(value, FlightData):
        return True
    return (isinstance(value, (list, tuple)) and len(value) > 0
            and all(isinstance(m, FlightData) for m in value))


def _fit_arguments(result, data):
    """`result` checked and the manoeuvres of `data` as a list of FlightData."""
    as_instance(result, "result", OutputErrorResult, "an OutputErrorResult")
    if not _is_manoeuvres(data):
        raise TypeError("data must be a FlightData or a list of FlightData; got "
                        f"{type(data).__name__}")
    manoeuvres = [data] if isinstance(data, FlightData) else list(data)
    if len(manoeuvres) != len(result.fitted):
        raise ValueError(f"data has {len(manoeuvres)} manoeuvres but the result "
                         f"{len(result.fitted)}")
    return result, manoeuvres


def manoeuvre_window(data):
    """Find the time window around the manoeuvre of a record: the input and its response.

    From :data:`MANOEUVRE_PAD` ``[0]`` seconds before the first sample at
    which any input leaves its initial value to ``[1]`` seconds after the
    last sample at which one differs from it, clipped to the record.

    Parameters
    ----------
    data : FlightData

    Returns
    -------
    tuple of float
        ``(start, end)`` [s]; the whole record if no input moves.

    Raises
    ------
    TypeError
        If `data` is not a FlightData.

    See Also
    --------
    plot_estimation_fit : Draws a record in this window with ``window="manoeuvre"``.

    Examples
    --------
    >>> import numpy as np
    >>> from unsteady_ss import FlightData
    >>> from unsteady_ss.paper.estimation_plotting import manoeuvre_window
    >>> t = np.arange(0.0, 30.0, 0.5)
    >>> de = np.where((t >= 1.0) & (t < 3.0), 0.02, 0.0)  # a 2 s pulse from 1 s
    >>> manoeuvre_window(FlightData(t, {"elevator": de}, {"q": 0 * t}))
    (0.0, 5.5)
    """
    as_instance(data, "data", FlightData, "a FlightData")
    moved = np.zeros(data.time.size, dtype=bool)
    for values in data.inputs.values():
        moved |= values != values[0]
    if not moved.any():
        return float(data.time[0]), float(data.time[-1])
    index = np.flatnonzero(moved)
    start = max(float(data.time[0]), float(data.time[index[0]]) - MANOEUVRE_PAD[0])
    end = min(float(data.time[-1]), float(data.time[index[-1]]) + MANOEUVRE_PAD[1])
    return start, end


def _window(window, manoeuvre):
    """The x limits [s] of one manoeuvre's panels: `window` read, or None (the whole)."""
    if window is None:
        return None
    if isinstance(window, str):
        as_choice(window, "window", ("manoeuvre",))
        return manoeuvre_window(manoeuvre)
    return as_pair(window, "window", ("start", "end"))


def _draw_fit(grid, j, m, fitted, residuals, rows):
    """Draw manoeuvre `j`: its inputs, then each output (and residual); the lines."""
    lines = {}
    for i, name in enumerate(rows.inputs):
        k, unit = DISPLAY_UNITS.get(name, (1.0, "model units"))
        lines[i] = grid[i, j].plot(m.time, k * m.inputs[name], "-", lw=1.2, color="C2",
                                   label=f"{name} (input)")
        grid[i, j].set_ylabel(f"{name} [{unit}]")
    first = len(rows.inputs)
    for i, name in enumerate(rows.outputs):
        k, unit = DISPLAY_UNITS.get(name, (1.0, "model units"))
        row = first + rows.per * i
        ax = grid[row, j]
        lines[row] = [
            ax.plot(m.time, k * m.outputs[name], ".", ms=2, color="0.5", label="measured")[0],
            ax.plot(m.time, k * fitted.fitted[j][name], "-", lw=1.2, label="fitted")[0]]
        ax.set_ylabel(f"{name} [{unit}]")
        if residuals:
            res_ax = grid[row + 1, j]
            lines[row + 1] = res_ax.plot(m.time, k * fitted.residuals[j][name], "-", lw=0.8,
                                         color="C3", label="residual")
            res_ax.axhline(0.0, color="0.6", lw=0.6)
            res_ax.set_ylabel(f"{name} residual [{unit}]")
    return lines


def _zoom(ax, start, end):
    """Show `ax` on ``start <= t <= end`` [s], its y axis fitted to the lines drawn there."""
    ax.set_xlim(start, end)
    shown = [np.asarray(line.get_ydata(), dtype=float)[
        (np.asarray(line.get_xdata()) >= start) & (np.asarray(line.get_xdata()) <= end)]
        for line in ax.get_lines() if np.size(line.get_xdata()) > 2]
    shown = np.concatenate(shown) if shown else np.empty(0)
    shown = shown[np.isfinite(shown)]
    if shown.size and shown.max() > shown.min():
        pad = 0.05 * (shown.max() - shown.min())
        ax.set_ylim(shown.min() - pad, shown.max() + pad)


class _Rows(NamedTuple):
    """The panels of one manoeuvre's column: input names, output names, rows per output."""

    inputs: list
    outputs: list
    per: int

    @property
    def count(self):
        """Rows of the column."""
        return len(self.inputs) + self.per * len(self.outputs)


def plot_estimation_fit(result, data, ax=None, title=None, *, residuals=True, inputs=True,
                        window=None):
    """Plot measured against fitted outputs of every manoeuvre of one estimation.

    Parameters
    ----------
    result : OutputErrorResult
        The estimate (``run.result`` of
        :func:`unsteady_ss.paper.experiment.estimate_case`).
    data : FlightData or list of FlightData
        The manoeuvres it was estimated from, in the order they were
        estimated (``run.data``).
    ax : array_like of Axes, optional
        ``(rows, manoeuvres)``: one row per input with `inputs`, then per
        output two rows (fit, residual) with `residuals`, else one (a 1-D
        sequence for one manoeuvre); a new figure if None.
    title : str, optional
        Figure title.
    residuals : bool
        Draw each output's residual (measured - fitted) below it.
    inputs : bool
        Draw each input of the manoeuvre (e.g. the elevator) above the outputs.
    window : None, "manoeuvre" or (float, float)
        The time axis [s]: the whole record (None), the window of
        :func:`manoeuvre_window` around each manoeuvre's input, or
        ``(start, end)``. The lines hold every sample either way.

    Returns
    -------
    control.ControlPlot
        ``lines[row, manoeuvre]`` the lines of each panel.

    Raises
    ------
    ValueError, TypeError
        If `result` is not an OutputErrorResult, `data` no FlightData or
        list of them, `data` and `result` have different numbers of
        manoeuvres, `window` is none of the above, or `ax` does not hold
        the panels.

    See Also
    --------
    plot_estimation_convergence : The iterations of the estimate.
    manoeuvre_window : The window of ``window="manoeuvre"``.
    unsteady_ss.output_error : The estimate.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from unsteady_ss.paper.experiment import estimate_case
    >>> from unsteady_ss.paper.estimation_plotting import plot_estimation_fit
    >>> run = estimate_case("quasisteady_on_quasisteady", duration=10.0)
    >>> cplt = plot_estimation_fit(run.result, run.data, window="manoeuvre")
    >>> cplt.lines.shape  # elevator; u, alpha, q, theta: fit, residual
    (9, 1)
    >>> [line.get_label() for line in cplt.lines[1, 0]], cplt.axes[0, 0].get_ylabel()
    (['measured', 'fitted'], 'elevator [deg]')
    >>> plt.close(cplt.figure)
    """
    result, manoeuvres = _fit_arguments(result, data)
    residuals, inputs = as_flag(residuals, "residuals"), as_flag(inputs, "inputs")
    limits = [_window(window, m) for m in manoeuvres]
    rows = _Rows(list(manoeuvres[0].inputs) if inputs else [], list(result.fitted[0]),
                 2 if residuals else 1)
    fig, grid = _grid(ax, rows.count, len(manoeuvres), "col")
    lines = np.empty(grid.shape, dtype=object)
    for j, m in enumerate(manoeuvres):
        for row, drawn in _draw_fit(grid, j, m, result, residuals, rows).items():
            lines[row, j] = drawn
        grid[0, j].set_title(f"manoeuvre {j}" if len(manoeuvres) > 1 else "")
        grid[-1, j].set_xlabel("time [s]")
        for ax in grid[:, j] if limits[j] is not None else ():
            _zoom(ax, *limits[j])
    for ax in grid.flat:
        ax.grid(True, alpha=0.3)
    grid[len(rows.inputs), 0].legend(fontsize="small", loc="upper right")
    if title:
        fig.suptitle(title)
    return control.ControlPlot(lines, grid, fig)


def _above_rounding(values, final):
    """`values` with NaN (not drawn) where they are within rounding of `final`: 0 on a log axis."""
    values = np.asarray(values, dtype=float)
    return np.where(values > _ROUNDING_EPS * np.finfo(float).eps * abs(final), values, np.nan)


def plot_estimation_convergence(result, names=None, ax=None, title=None):
    """Plot the cost and the parameters over the iterations of an estimate.

    Parameters
    ----------
    result : OutputErrorResult
        With its ``history``.
    names : sequence of str, optional
        The parameters to draw (default ``result.names``).
    ax : sequence of two Axes, optional
        Cost, then parameters (a new figure if None).
    title : str, optional
        Figure title.

    Returns
    -------
    control.ControlPlot
        ``lines[0]`` the cost, ``lines[1]`` one line per parameter, each over
        the iterations ``0 ... iterations - 1``.

    Notes
    -----
    Top: the cost (negative log-likelihood) minus its final value, on a log
    scale. Bottom: each parameter's distance from its estimate in
    Cramér-Rao standard deviations, ``|theta_k - theta_hat| / sigma``, on a
    log scale: the quadratic convergence of Gauss-Newton shows as a
    steepening fall, and the estimate has converged once every line is
    far below 1 (the dashed line). The last iterate, the estimate itself,
    is not drawn (its differences are 0, off a log axis), nor any
    difference within rounding (8 float64 epsilons) of the final value:
    the axes span the iterations' progress, not the float64 range.

    Raises
    ------
    ValueError, TypeError
        If `result` has no history, `names` is not a list of distinct
        parameters of `result`, or `ax` does not hold 2 Axes.

    See Also
    --------
    plot_estimation_fit : The fit of the estimate.
    unsteady_ss.OutputErrorResult : Its ``history``: the iterations drawn.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from unsteady_ss.paper.experiment import estimate_case
    >>> from unsteady_ss.paper.estimation_plotting import plot_estimation_convergence
    >>> run = estimate_case("quasisteady_on_quasisteady", duration=10.0)
    >>> cplt = plot_estimation_convergence(run.result, names=["Cmq", "Cmde"])
    >>> [line.get_label() for line in cplt.lines[1, 0]]
    ['Cmq', 'Cmde']
    >>> plt.close(cplt.figure)
    """
    history = result.history
    if not history:
        raise ValueError("result has no history to plot")
    # a str would be read letter by letter, a repeated name drawn twice, one line over the other
    names = list(result.names) if names is None else as_names(names, "names", result.names)
    fig, grid = _grid(ax, 2, 1, True)
    it = np.arange(len(history) - 1)  # the last iterate is the estimate: its distance is 0
    cost = np.array([h.cost for h in history])
    lines = np.empty((2, 1), dtype=object)
    lines[0, 0] = grid[0, 0].semilogy(it, _above_rounding(cost[:-1] - cost[-1], cost[-1]),
                                      "o-", ms=3, label="cost")
    grid[0, 0].set_ylabel("cost - final cost [-]")
    grid[0, 0].set_title("negative log-likelihood above its final value")
    lines[1, 0] = []
    for k in names:
        path = np.array([h.params[k] for h in history[:-1]])
        dist = np.abs(path - result.params[k]) / result.std[k]
        lines[1, 0] += grid[1, 0].semilogy(
            it, _above_rounding(dist, result.params[k] / result.std[k]), "o-", ms=3, label=k)
    grid[1, 0].axhline(1.0, color="0.4", lw=0.8, ls="--", label="1 std")
    grid[1, 0].set_ylabel("|theta - estimate| / std [-]")
    grid[1, 0].set_title("distance of each parameter from its estimate, in Cramér-Rao stds")
    grid[1, 0].set_xlabel("iteration [-]")
    grid[1, 0].legend(fontsize="small", ncol=2)
    for ax in grid.flat:
        ax.grid(True, alpha=0.3)
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    if title:
        fig.suptitle(title)
    return control.ControlPlot(lines, grid, fig)
