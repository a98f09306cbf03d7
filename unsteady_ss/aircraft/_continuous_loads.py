"""Continuous-turbulence loads of 14 CFR / CS 25.341(b): A-bar, N0, U_sigma, limit loads.

The model is any ``control.StateSpace`` in seconds with the gust input
``w_gust`` (or a :class:`LongitudinalModel`, whose gust model is built).
Every integral is over the exact von Kármán spectrum (no rational filter),
by the quadrature of :mod:`unsteady_ss.aircraft._spectral_moments`.

Equations used below (numbered for the comments on the implementing lines):

(C1) ``A-bar`` of an output, the ratio of its RMS to the RMS gust velocity
     (25.341(b)(2)): ``A-bar^2 = int_0^inf |H(i omega)|^2 Phi_1(omega)
     d omega = m_0``, with ``Phi_1`` the von Kármán spectrum (Eq. T3) of
     unit ``sigma`` and ``L`` = 2500 ft (762 m).

(C2) ``N0``, the expected number of zero crossings with positive slope per
     second (Rice): ``N0 = sqrt(m_2 / m_0) / (2 pi)`` [Hz], ``m_2 =
     int omega^2 |H|^2 Phi_1 d omega``. For an output with feedthrough from
     the gust, ``omega^2 |H|^2 Phi_1 ~ D^2 omega^(1/3)`` under von Kármán
     (``D^2`` constant under Dryden): ``m_2`` and ``N0`` are infinite.

(C3) ``U_sigma = U_sigma_ref F_g`` (25.341(b)(3)): ``U_sigma_ref`` 90 ft/s
     TAS at sea level, linear to 79 ft/s at 24000 ft, then constant to
     60000 ft (at speeds from V_B to V_C; half of it at V_D).

(C4) Limit loads ``P_L = P_1g +- U_sigma A-bar`` (25.341(b)(1)).

(C5) Correlation coefficients ``rho_ij = m_0(i, j) / sqrt(m_0(i, i)
     m_0(j, j))``, ``m_0(i, j) = int Re[H_i conj(H_j)] Phi_1 d omega``.

References
----------
.. [1] 14 CFR 25.341(b) (Amdt. 25-141, 2014); CS-25 Amendment 27, CS 25.341(b).
.. [2] F. M. Hoblit, *Gust Loads on Aircraft: Concepts and Applications*,
   AIAA (1988), ch. 3-4 (A-bar, N0, load correlations).
"""

from __future__ import annotations

import numpy as np

from .._defaults import EI_BAND
from .._record import Matrix, Record
from .._timebase import model_airspeed, time_base_of
from .._validation import (
    as_choice,
    as_finite_scalar,
    as_in_interval,
    as_instance,
    as_names,
    as_positive_scalar,
)
from ..aero import checked_scalars, psd_kernel
from ._analysis import analysis_system
from ._certification import tabulated_speed
from ._gust_analysis import gust_channel, output_channels, require_stable
from ._model import LongitudinalModel
from ._spectral_moments import QUADRATURE_RTOL, moment
from ._units import FOOT

__all__ = [
    "CS25_LENGTH_SCALE",
    "N0_MAX_BAND_SHARE",
    "U_SIGMA_REF",
    "ContinuousTurbulenceLoads",
    "continuous_turbulence_loads",
]

#: The von Kármán scale length of 25.341(b)(2): 2500 ft [m].
CS25_LENGTH_SCALE = 2500.0 * FOOT
#: ``U_sigma_ref`` of 25.341(b)(3) (Eq. C3): altitudes [ft] and intensities [ft/s TAS].
U_SIGMA_REF = {"altitude_ft": (0.0, 24000.0, 60000.0), "u_sigma_ft_s": (90.0, 79.0, 79.0)}
#: Share of ``m_2`` (Eq. C2) above the model's band beyond which an ``N0``
#: is the model's response where its aerodynamics do not hold (the fits of
#: the unsteady models, the quasi-steady lift) more than the aircraft's:
#: :func:`exceedance_curve` warns. The unsteady Navion's ``n_z`` has 97 % of
#: its ``m_2`` above ``k = 0.5`` (the exact kernel's ``m_2`` is infinite
#: under von Kármán: Sears' function falls like ``k^-1/2``), its ``q`` 69 %,
#: the quasi-steady ``q`` 39 %.
N0_MAX_BAND_SHARE = 0.5
#: Design speeds of Eq. C3 and the factor on ``U_sigma`` at each.
SPEED_FACTORS = {"V_C": 1.0, "V_D": 0.5}
# The reason given for an infinite N0 (Eq. C2).
_FEEDTHROUGH = ("has direct feedthrough from the gust: its rate's spectrum grows like "
                "omega^(1/3) under von Karman, so N0 is infinite")


class ContinuousTurbulenceLoads(Record):
    """Continuous-turbulence loads of outputs of a model (:func:`continuous_turbulence_loads`).

    Attributes
    ----------
    a_bar : Mapping[str, float]
        Output name -> ``A-bar``, RMS per unit RMS gust velocity [output
        unit per m/s] (Eq. C1).
    n0 : Mapping[str, float]
        Output name -> ``N0`` [Hz] (Eq. C2); NaN where it is infinite.
    n0_success : Mapping[str, bool]
        Output name -> whether ``N0`` is finite.
    n0_reason : Mapping[str, str]
        Output name -> why ``N0`` is infinite, or ``""``.
    correlation : ndarray
        ``rho_ij`` (Eq. C5), rows and columns in the order of `outputs`.
    outputs : tuple of str
        The outputs, in order.
    length_scale, airspeed : float
        ``L`` [m] and the true airspeed [m/s].
    u_sigma : float or None
        ``U_sigma`` [m/s TAS] (Eq. C3), None without an altitude.
    limit_loads : Mapping[str, tuple of float] or None
        Output name -> ``(P_1g - U_sigma A-bar, P_1g + U_sigma A-bar)``
        (Eq. C4), None without an altitude.
    quadrature_error : Mapping[str, float]
        Output name -> the estimated relative error of ``A-bar``.
    steady : Mapping[str, float]
        Output name -> ``P_1g``, the steady 1-g load the limit loads are
        centred on (0 where none was given): the exceedance curves' default.
    n0_band_share : Mapping[str, float]
        Output name -> the share of ``m_2`` (Eq. C2) from frequencies above
        the band of the model's aerodynamics, the reduced frequency
        ``k = omega c / (2U) = 0.5`` (``EI_BAND``): above
        :data:`N0_MAX_BAND_SHARE`, ``N0`` says more of the model beyond its
        band than of the aircraft. NaN where ``N0`` is infinite, or the
        model's chord and airspeed are not known (a state space of one's own).

    See Also
    --------
    continuous_turbulence_loads : computes them.
    turbulence_rms : RMS values in any turbulence.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> loads = us.continuous_turbulence_loads(us.LongitudinalModel(us.navion(), "quasisteady"),
    ...                                        outputs=["n_z", "q"])
    >>> round(loads.a_bar["n_z"], 4), loads.n0_success["n_z"], round(loads.n0["q"], 3)
    (0.0809, False, 2.132)
    """

    a_bar: dict[str, float]
    n0: dict[str, float]
    n0_success: dict[str, bool]
    n0_reason: dict[str, str]
    correlation: Matrix
    outputs: tuple[str, ...]
    length_scale: float
    airspeed: float
    u_sigma: float | None
    limit_loads: dict[str, tuple[float, ...]] | None
    quadrature_error: dict[str, float]
    steady: dict[str, float]
    n0_band_share: dict[str, float]


def turbulence_intensity(altitude, flight_profile_factor, speed):
    """``U_sigma`` [m/s TAS] of Eq. C3 at a checked altitude [m]."""
    ref = tabulated_speed(U_SIGMA_REF, "u_sigma_ft_s", altitude)
    return ref * flight_profile_factor * SPEED_FACTORS[speed]  # (C3)


def _moments(gust, names, tau, edge):
    """``m_0``, ``m_2`` and their errors per output, the ``m_0`` cross matrix (C1, C2, C5),
    and each output's share of ``m_2`` above `edge` [rad/s] (NaN: no edge, or ``m_2``)."""
    a, b, c, d = (np.asarray(m) for m in (gust.A, gust.B, gust.C, gust.D))
    psd = lambda w: psd_kernel(w, 1.0, tau, "von_karman")  # noqa: E731 (T3, sigma = 1)
    args = (psd, 1.0 / tau, 5.0 / 3.0)
    m0 = [moment(a, b, c, d, (j, j), *args, 0) for j in range(len(names))]  # (C1)
    m2 = [moment(a, b, c, d, (j, j), *args, 2)[0] for j in range(len(names))]  # (C2)
    share = [float("nan") if edge is None or not np.isfinite(v) or v <= 0.0 else
             min(1.0, max(0.0, 1.0 - moment(a, b, c, d, (j, j), *args, 2, upper=edge)[0] / v))
             for j, v in enumerate(m2)]
    cross = np.diag([v for v, _ in m0])
    for i in range(len(names)):
        for j in range(i + 1, len(names)):
            tol = QUADRATURE_RTOL * np.sqrt(cross[i, i] * cross[j, j])
            cross[i, j] = cross[j, i] = moment(a, b, c, d, (i, j), *args, 0, tol)[0]  # (C5)
    return m0, m2, cross, share


def _band_edge(sys):
    """[rad/s] ``k = EI_BAND[1]`` of a model whose chord and airspeed are recorded, else None."""
    base = time_base_of(sys)
    if base is None or base.airspeed is None:
        return None
    return EI_BAND[1] * base.rate


def continuous_turbulence_loads(sys, *, outputs, airspeed=None, length_scale=CS25_LENGTH_SCALE,
                                altitude=None, flight_profile_factor=1.0, speed="V_C",
                                steady=None, input="w_gust"):
    """Return A-bar, N0, U_sigma and the limit loads of 25.341(b) for outputs of a model.

    Parameters
    ----------
    sys : LongitudinalModel or control.StateSpace
        A model (its gust model is built), or a continuous-time state space
        in seconds with the input `input`.
    outputs : str or list of str
        The load outputs.
    airspeed : float, optional
        True airspeed [m/s]: the one `sys` records, which None takes.
    length_scale : float
        ``L`` [m] of the von Kármán spectrum (default 2500 ft, 762 m).
    altitude : float, optional
        Pressure altitude [m], 0 to 60000 ft, for ``U_sigma``: default a
        model's own; None for a state space gives no ``U_sigma`` and no
        limit loads.
    flight_profile_factor : float
        ``F_g`` of 25.341(a)(6), in (0, 1] (from the flight profile: ``Z_mo``,
        ``R_1``, ``R_2``).
    speed : {"V_C", "V_D"}
        ``U_sigma`` at V_B to V_C, or half of it at V_D (25.341(b)(3)); it
        chooses the gust only: the loads are those at the aircraft's (the
        model's) own airspeed, so for ``"V_D"`` give one at ``V_D``
        (``aircraft.replace(airspeed=...)``).
    steady : Mapping[str, float], optional
        Output name -> ``P_1g``, the steady 1-g load (default 0: the
        limit loads are increments); recorded, for :func:`exceedance_curve`.
    input : str
        The gust input (default ``"w_gust"`` [m/s]).

    Returns
    -------
    ContinuousTurbulenceLoads
        ``.a_bar``, ``.n0`` [Hz] (NaN with ``.n0_success`` False and the
        reason in ``.n0_reason`` for an output with feedthrough from the
        gust; ``.n0_band_share``, how much of it the model's response
        beyond its band makes), ``.correlation``, ``.u_sigma`` [m/s TAS],
        ``.limit_loads``, ``.steady``.
        ``A-bar`` to the accuracy :data:`RMS_RTOL` (1e-8).

    Raises
    ------
    ValueError, TypeError
        For bad arguments, or an output that sees a mode the gust excites
        and that is not asymptotically stable (its RMS is infinite).

    See Also
    --------
    turbulence_rms : RMS values in Dryden or von Kármán turbulence.
    unsteady_ss.turbulence : time histories of the same turbulence.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> model = us.LongitudinalModel(us.navion(), "unsteady")
    >>> loads = us.continuous_turbulence_loads(model, outputs=["n_z", "q"], altitude=0.0,
    ...                                        steady={"n_z": 1.0})
    >>> round(loads.u_sigma, 3), [round(x, 2) for x in loads.limit_loads["n_z"]]
    (27.432, [-0.95, 2.95])
    >>> round(loads.n0["n_z"], 2), round(float(loads.correlation[0, 1]), 3)
    (7.84, -0.311)
    """
    sys_model = sys
    sys = analysis_system(sys, gust=True)
    rows, names, col = output_channels(sys, outputs, input)
    airspeed = model_airspeed(sys, airspeed)
    _, tau = checked_scalars(1.0, length_scale, airspeed)
    factor = as_in_interval(as_positive_scalar(flight_profile_factor, "flight_profile_factor"),
                            "flight_profile_factor", 0.0, 1.0)
    as_choice(speed, "speed", tuple(SPEED_FACTORS))
    if altitude is None and isinstance(sys_model, LongitudinalModel):
        altitude = sys_model.aircraft.condition.altitude
    if altitude is not None:
        altitude = as_in_interval(altitude, "altitude", 0.0, U_SIGMA_REF["altitude_ft"][-1] * FOOT,
                                  "m (60000 ft, the top of 25.341(b)(3))")
    steady = {} if steady is None else dict(as_instance(steady, "steady", dict))
    as_names(steady, "steady", names)  # keys among the outputs
    p1g = {k: as_finite_scalar(steady.get(k, 0.0), f"steady[{k!r}]") for k in names}
    gust = gust_channel(sys, rows, col)
    require_stable(gust, names)
    m0, m2, cross, share = _moments(gust, names, tau, _band_edge(sys))
    a_bar = {k: float(np.sqrt(m0[j][0])) for j, k in enumerate(names)}  # (C1)
    finite = {k: bool(np.isfinite(m2[j]) and m0[j][0] > 0.0) for j, k in enumerate(names)}
    n0 = {k: float(np.sqrt(m2[j] / m0[j][0]) / (2.0 * np.pi)) if finite[k] else float("nan")
          for j, k in enumerate(names)}  # (C2)
    scale = np.sqrt(np.diag(cross))
    with np.errstate(invalid="ignore", divide="ignore"):
        rho = np.where(np.outer(scale, scale) > 0.0, cross / np.outer(scale, scale), 0.0)
    u_sigma = None if altitude is None else turbulence_intensity(altitude, factor, speed)
    limits = None if u_sigma is None else {
        k: (p1g[k] - u_sigma * a_bar[k], p1g[k] + u_sigma * a_bar[k]) for k in names}  # (C4)
    return ContinuousTurbulenceLoads(
        a_bar=a_bar, n0=n0, n0_success=finite,
        n0_reason={k: "" if finite[k] else f"{k} {_FEEDTHROUGH}" for k in names},
        correlation=rho, outputs=tuple(names), length_scale=float(length_scale),
        airspeed=float(airspeed), u_sigma=u_sigma, limit_loads=limits,
        quadrature_error={k: float(m0[j][1] / (2.0 * m0[j][0])) if m0[j][0] else 0.0
                          for j, k in enumerate(names)},
        steady=p1g,
        n0_band_share=dict(zip(names, share)))
