"""Gust loads as 14 CFR Part 23 sets them up: the discrete gust of 23.333(c) and Pratt's formula.

(G1) Derived gust velocity ``U_de`` at the design cruising speed ``V_C``:
     50 ft/s EAS up to 20 000 ft (14 CFR 23.333(c)(1)(i); the reduction
     above 20 000 ft and the ``V_D`` values are not modelled here).
(G2) Gust shape and length: ``U = (U_de / 2) (1 - cos(2 pi s / (25 C)))``
     over ``0 <= s <= 25 C``, ``C`` the mean geometric chord ``S/b`` [m]
     (14 CFR 23.333(c)(2)); a true gust velocity ``U_de sqrt(rho_0 / rho)``.
(G3) Pratt's formula (14 CFR 23.341(c)): ``Delta n = K_g rho_0 U_de V_e a /
     (2 W/S)`` with the gust alleviation factor ``K_g = 0.88 mu_g / (5.3 +
     mu_g)``, the mass ratio ``mu_g = 2 (W/S) / (rho C a g)``, ``V_e`` the
     equivalent airspeed and ``a`` the airplane's normal-force slope per
     radian; here the quasi-steady lift slope of wing and tail,
     ``C_La,w + (S_t/S) C_La,t (1 - d eps/d alpha)``.

References
----------
.. [1] 14 CFR 23.333(c) and 23.341 (gust load factors; Amdt. 23-48, 1996).
.. [2] H. A. Pratt and W. G. Walker, "A Revised Gust-Load Formula and a
   Re-Evaluation of V-G Data Taken on Civil Transport Airplanes from 1933
   to 1950", NACA Report 1206, 1954.
"""

from __future__ import annotations

import math

from .._record import Record
from .._units import FOOT
from .._validation import as_instance, as_positive_scalar
from ._aircraft import Aircraft
from ._atmosphere import SEA_LEVEL_DENSITY
from ._derivatives import tail_shares

__all__ = ["PART23_GUST_CHORDS", "PART23_GUST_VELOCITY", "DiscreteGust", "PrattLoadFactor",
           "airplane_lift_slope", "part23_discrete_gust", "pratt_load_factor"]

#: Derived gust velocity ``U_de`` [m/s EAS] at ``V_C`` (14 CFR 23.333(c): 50 ft/s), (G1).
PART23_GUST_VELOCITY = 50.0 * FOOT
#: Length of the discrete gust in mean geometric chords (14 CFR 23.333(c)), (G2).
PART23_GUST_CHORDS = 25.0


class DiscreteGust(Record):
    """A ``1 - cos`` discrete gust at an aircraft's condition (:func:`part23_discrete_gust`).

    Attributes
    ----------
    length : float
        Whole length ``L_g`` [m] (peak at ``L_g / 2``).
    amplitude : float
        Peak gust velocity [m/s TAS].
    equivalent_amplitude : float
        Peak gust velocity [m/s EAS].
    airspeed : float
        The aircraft's true airspeed [m/s].

    See Also
    --------
    part23_discrete_gust : the gust of 14 CFR 23.333(c).
    unsteady_ss.discrete_gust_response : a model's response to it.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> gust = us.part23_discrete_gust(us.navion())
    >>> round(gust.duration, 3)                  # seconds to cross it, L_g / U
    0.574
    """

    length: float
    amplitude: float
    equivalent_amplitude: float
    airspeed: float

    @property
    def duration(self):
        """Time [s] the aircraft takes to cross the gust, ``L_g / U``."""
        return self.length / self.airspeed


class PrattLoadFactor(Record):
    """The gust load factor of Pratt's formula (:func:`pratt_load_factor`), (G3).

    Attributes
    ----------
    load_factor : float
        ``Delta n`` [g], the load-factor increment.
    alleviation_factor : float
        ``K_g``.
    mass_ratio : float
        ``mu_g``.
    lift_slope : float
        The airplane's normal-force slope ``a`` [1/rad].
    gust_velocity : float
        ``U_de`` [m/s EAS].

    See Also
    --------
    pratt_load_factor : the formula.
    airplane_lift_slope : its lift slope ``a``.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> pratt = us.pratt_load_factor(us.navion())
    >>> round(pratt.alleviation_factor, 3), round(pratt.mass_ratio, 2)
    (0.672, 17.16)
    """

    load_factor: float
    alleviation_factor: float
    mass_ratio: float
    lift_slope: float
    gust_velocity: float


def _checked(aircraft, gust_velocity):
    """The checked `gust_velocity` [m/s EAS] of a checked `aircraft`."""
    as_instance(aircraft, "aircraft", Aircraft)
    return as_positive_scalar(gust_velocity, "gust_velocity")


def _lift_slope(aircraft):
    """:func:`airplane_lift_slope` of a checked `aircraft` (G3)."""
    data = aircraft.longitudinal
    return data.wing_lift_slope + tail_shares(data, aircraft.airframe).cl_alpha


def airplane_lift_slope(aircraft):
    """Return the airplane's quasi-steady normal-force slope [1/rad], wing and tail.

    Parameters
    ----------
    aircraft : Aircraft

    Returns
    -------
    float
        ``C_La,w + (S_t/S) C_La,t (1 - d eps/d alpha)`` (G3): the total
        ``C_La`` of :meth:`~unsteady_ss.LongitudinalDerivatives.totals`.

    Raises
    ------
    TypeError
        If `aircraft` is not an :class:`~unsteady_ss.Aircraft`.

    See Also
    --------
    pratt_load_factor : the formula that takes it.
    unsteady_ss.LongitudinalDerivatives.tail_share : the tail's share.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> round(us.airplane_lift_slope(us.navion()), 4)
    4.7987
    """
    return _lift_slope(as_instance(aircraft, "aircraft", Aircraft))


def part23_discrete_gust(aircraft, gust_velocity=PART23_GUST_VELOCITY):
    """Return the discrete gust of 14 CFR 23.333(c) for an aircraft at its condition.

    Parameters
    ----------
    aircraft : Aircraft
    gust_velocity : float, optional
        Derived gust velocity ``U_de`` [m/s EAS] (default 50 ft/s, at ``V_C``).

    Returns
    -------
    DiscreteGust
        Length ``25 S/b`` (G2), the peak velocity in TAS and EAS.

    See Also
    --------
    unsteady_ss.one_minus_cosine_gust, unsteady_ss.discrete_gust_response, pratt_load_factor

    Examples
    --------
    >>> import unsteady_ss as us
    >>> gust = us.part23_discrete_gust(us.navion())
    >>> round(gust.length, 1), round(gust.amplitude, 2)
    (42.0, 16.42)
    """
    gust_velocity = _checked(aircraft, gust_velocity)
    condition = aircraft.condition
    tas = gust_velocity * math.sqrt(SEA_LEVEL_DENSITY / condition.density)  # EAS -> TAS (G2)
    return DiscreteGust(PART23_GUST_CHORDS * aircraft.airframe.mean_geometric_chord, tas,
                        gust_velocity, condition.airspeed)


def pratt_load_factor(aircraft, gust_velocity=PART23_GUST_VELOCITY):
    """Return the gust load factor of Pratt's formula (14 CFR 23.341(c)).

    Parameters
    ----------
    aircraft : Aircraft
        Its wing loading, mean geometric chord, condition and quasi-steady
        lift slope (:func:`airplane_lift_slope`).
    gust_velocity : float, optional
        ``U_de`` [m/s EAS] (default 50 ft/s).

    Returns
    -------
    PrattLoadFactor

    See Also
    --------
    part23_discrete_gust, unsteady_ss.discrete_gust_response

    Examples
    --------
    >>> import unsteady_ss as us
    >>> round(us.pratt_load_factor(us.navion()).load_factor, 3)
    2.858
    """
    gust_velocity = _checked(aircraft, gust_velocity)
    frame, condition = aircraft.airframe, aircraft.condition
    slope = _lift_slope(aircraft)
    wing_loading = frame.mass * condition.gravity / frame.wing_area  # W/S [N/m^2]
    mu_g = 2.0 * wing_loading / (condition.density * frame.mean_geometric_chord * slope
                                 * condition.gravity)  # (G3)
    k_g = 0.88 * mu_g / (5.3 + mu_g)  # (G3)
    delta_n = (k_g * SEA_LEVEL_DENSITY * gust_velocity * condition.equivalent_airspeed * slope
               / (2.0 * wing_loading))  # (G3)
    return PrattLoadFactor(float(delta_n), float(k_g), float(mu_g), float(slope),
                           gust_velocity)
