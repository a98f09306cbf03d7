"""What continuous-turbulence loads imply: the exceedance curve and the equal-probability ellipse.

From the ``A-bar``, ``N0`` and correlations of
:func:`~unsteady_ss.continuous_turbulence_loads`:

(E1) The mission-analysis exceedance curve (14 CFR 25 Appendix G, G25.1(b),
     the form of its Eq. for ``N(y)``; Hoblit 1988, ch. 4): the expected
     number of crossings of the load level ``y`` with positive slope per
     unit time, for turbulence of two patch families with probabilities
     ``P1``, ``P2`` of being in turbulence and intensity scales ``b1``,
     ``b2`` [m/s TAS]::

         N(y) = N0 [P1 exp(-|y - y_1g| / (b1 A-bar))
                    + P2 exp(-|y - y_1g| / (b2 A-bar))]

(E2) The equal-probability ellipse of a load pair (Hoblit 1988, ch. 3;
     25.341(b)(1) with the correlated loads): the jointly Gaussian loads
     of standard deviations ``U_sigma A-bar_i`` and correlation ``rho``
     lie on the ellipse of the limit loads::

         y_1 = y_1,1g + U_sigma A-bar_1 cos(theta)
         y_2 = y_2,1g + U_sigma A-bar_2 (rho cos(theta) + sqrt(1 - rho^2) sin(theta))

     whose extremes in each load are the limit loads of Eq. C4, where the
     other load takes its correlated value ``rho U_sigma A-bar``.
"""

from __future__ import annotations

import warnings

import numpy as np

from .._record import Record
from .._validation import as_float_array, as_in_interval, as_instance, as_int, as_names
from ._continuous_loads import N0_MAX_BAND_SHARE, ContinuousTurbulenceLoads

__all__ = ["ELLIPSE_POINTS", "Exceedances", "LoadEllipse", "exceedance_curve", "load_ellipse"]

#: Points of an equal-probability ellipse (the first repeated at the end).
ELLIPSE_POINTS = 181


class Exceedances(Record):
    """The exceedance curve of one load (Eq. E1).

    Attributes
    ----------
    output : str
        The load.
    levels : ndarray
        Load levels ``y`` [the output's unit].
    per_second : ndarray
        ``N(y)`` [1/s]; times 3600 per hour.

    See Also
    --------
    exceedance_curve : computes it.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.aircraft import Exceedances
    >>> [f.name for f in dataclasses.fields(Exceedances)]
    ['output', 'levels', 'per_second']
    """

    output: str
    levels: np.ndarray
    per_second: np.ndarray


class LoadEllipse(Record):
    """The equal-probability ellipse of two loads (Eq. E2).

    Attributes
    ----------
    outputs : tuple of str
        The two loads.
    first, second : ndarray
        Their values round the ellipse [their units].
    correlation : float
        ``rho`` of the pair.

    See Also
    --------
    load_ellipse : computes it.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.aircraft import LoadEllipse
    >>> [f.name for f in dataclasses.fields(LoadEllipse)]
    ['outputs', 'first', 'second', 'correlation']
    """

    outputs: tuple[str, ...]
    first: np.ndarray
    second: np.ndarray
    correlation: float


def exceedance_curve(loads, output, levels, *, p1, b1, p2, b2, steady=None):
    """Return the expected exceedances per second of load levels in patchy turbulence (Eq. E1).

    Parameters
    ----------
    loads : ContinuousTurbulenceLoads
        ``A-bar`` and ``N0`` of the loads.
    output : str
        One of ``loads.outputs``, with a finite ``N0``.
    levels : array_like
        Load levels ``y`` [the output's unit].
    p1, p2 : float
        Probabilities of flight in each turbulence family, in [0, 1].
    b1, b2 : float
        Their intensity scales [m/s TAS], > 0.
    steady : float, optional
        The 1-g value ``y_1g`` of the load: default the one `loads` were
        computed with (``loads.steady``, as their limit loads and
        :func:`load_ellipse` are centred).

    Returns
    -------
    Exceedances

    Raises
    ------
    TypeError
        If `loads` is not a ContinuousTurbulenceLoads.
    ValueError
        For an output not in `loads`, one whose ``N0`` is infinite (the
        reason given), or probabilities or scales out of range.

    Warns
    -----
    UserWarning
        When more than :data:`N0_MAX_BAND_SHARE` of the output's ``m_2``
        lies above the model's band (``loads.n0_band_share``): ``N0``, and
        with it every exceedance, is then set by the model's response where
        its aerodynamics do not hold (the unsteady models' ``n_z``, 97 %
        for the Navion).

    See Also
    --------
    continuous_turbulence_loads : ``A-bar`` and ``N0``.
    load_ellipse : the correlated limit loads of a pair.

    Examples
    --------
    The Navion's pitch rate, by hand at ``y = y_1g``: ``N0 (P1 + P2)``:

    >>> import unsteady_ss as us
    >>> model = us.LongitudinalModel(us.navion(), "quasisteady")
    >>> loads = us.continuous_turbulence_loads(model, outputs=["n_z", "q"])
    >>> curve = us.exceedance_curve(loads, "q", [0.0, 0.1], p1=1.0, b1=3.0, p2=1e-3, b2=8.0)
    >>> bool(abs(curve.per_second[0] - loads.n0["q"] * 1.001) < 1e-12)
    True
    """
    as_instance(loads, "loads", ContinuousTurbulenceLoads)
    (output,) = as_names([output], "output", loads.outputs)
    if not loads.n0_success[output]:
        raise ValueError(f"output {output!r}: {loads.n0_reason[output]}; its exceedance "
                         "curve is not defined")
    levels = as_float_array(levels, "levels", ndim=1)
    p1, p2 = (as_in_interval(v, k, 0.0, 1.0) for k, v in (("p1", p1), ("p2", p2)))
    b1, b2 = (as_in_interval(v, k, 0.0, np.inf, closed=(False, False))
              for k, v in (("b1", b1), ("b2", b2)))
    steady = (loads.steady[output] if steady is None
              else as_in_interval(steady, "steady", -np.inf, np.inf))
    share = loads.n0_band_share[output]
    if share > N0_MAX_BAND_SHARE:
        warnings.warn(f"output {output!r}: {share:.0%} of its N0's second moment comes from above "
                      "the model's band (k = omega c / (2U) > 0.5), where its aerodynamics do not "
                      "hold: N0 and these exceedances are the model's beyond its band more than "
                      "the aircraft's", UserWarning, stacklevel=2)
    distance = np.abs(levels - steady) / loads.a_bar[output]
    rate = loads.n0[output] * (p1 * np.exp(-distance / b1) + p2 * np.exp(-distance / b2))  # (E1)
    return Exceedances(output=output, levels=levels, per_second=rate)


def load_ellipse(loads, first, second, *, points=ELLIPSE_POINTS):
    """Return the equal-probability ellipse of two correlated loads at the limit intensity (Eq. E2).

    Parameters
    ----------
    loads : ContinuousTurbulenceLoads
        Computed with an altitude (so with ``U_sigma`` and limit loads).
    first, second : str
        Two distinct outputs of `loads`.
    points : int
        Points round the ellipse (>= 8), the first repeated at the end.

    Returns
    -------
    LoadEllipse

    Raises
    ------
    TypeError
        If `loads` is not a ContinuousTurbulenceLoads.
    ValueError
        For outputs not in `loads` or the same twice, `loads` without
        ``U_sigma`` (no altitude), or fewer than 8 points.

    See Also
    --------
    continuous_turbulence_loads : ``A-bar``, ``rho`` and the limit loads.

    Examples
    --------
    The ellipse's extremes in ``n_z`` are the limit loads:

    >>> import numpy as np, unsteady_ss as us
    >>> model = us.LongitudinalModel(us.navion(), "quasisteady")
    >>> loads = us.continuous_turbulence_loads(model, outputs=["n_z", "q"], steady={"n_z": 1.0})
    >>> ellipse = us.load_ellipse(loads, "n_z", "q")
    >>> low, high = loads.limit_loads["n_z"]
    >>> bool(np.isclose(ellipse.first.max(), high) and np.isclose(ellipse.first.min(), low))
    True
    """
    as_instance(loads, "loads", ContinuousTurbulenceLoads)
    pair = as_names([first, second], "first, second", loads.outputs)
    if loads.u_sigma is None:
        raise ValueError("loads has no U_sigma: compute it with an altitude "
                         "(continuous_turbulence_loads(..., altitude=...))")
    points = as_int(points, "points", minimum=8)
    i, j = (loads.outputs.index(k) for k in pair)
    rho = float(np.asarray(loads.correlation)[i, j])
    centre = [0.5 * sum(loads.limit_loads[k]) for k in pair]  # P_1g of Eq. C4
    spread = [loads.u_sigma * loads.a_bar[k] for k in pair]
    theta = np.linspace(0.0, 2.0 * np.pi, points)
    one = centre[0] + spread[0] * np.cos(theta)  # (E2)
    two = centre[1] + spread[1] * (rho * np.cos(theta)
                                   + np.sqrt(max(1.0 - rho**2, 0.0)) * np.sin(theta))  # (E2)
    return LoadEllipse(outputs=tuple(pair), first=one, second=two, correlation=rho)
