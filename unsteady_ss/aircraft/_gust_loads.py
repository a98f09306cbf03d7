"""Gust loads as 14 CFR Part 23 sets them up: the discrete gust of 23.333(c) and Pratt's formula.

(G1) Derived gust velocity ``U_de`` [EAS] (14 CFR 23.333(c)(1)(i)-(ii)):
     at the design cruising speed ``V_C`` 50 ft/s from sea level to
     20 000 ft, reduced linearly to 25 ft/s at 50 000 ft; at the design
     dive speed ``V_D`` half of these, 25 and 12.5 ft/s.
(G2) Gust shape and length: ``U = (U_de / 2) (1 - cos(2 pi s / (25 C)))``
     over ``0 <= s <= 25 C``, ``C`` the mean geometric chord ``S/b`` [m]
     (14 CFR 23.333(c)(2)); the true gust velocity is ``U_de sqrt(rho_0 / rho)``
     (EAS to TAS).
(G3) Pratt's formula (14 CFR 23.341(c)): ``Delta n = K_g rho_0 U_de V_e a /
     (2 W/S)`` with the gust alleviation factor ``K_g = 0.88 mu_g / (5.3 +
     mu_g)``, the mass ratio ``mu_g = 2 (W/S) / (rho C a g)``, ``V_e`` the
     equivalent airspeed and ``a`` the airplane's normal-force slope per
     radian; here the quasi-steady lift slope of wing and tail,
     ``C_La,w + (S_t/S) C_La,t (1 - d eps/d alpha)``.
(G4) Beside it, the dynamic answer: the peak ``n_z`` of the model's
     response from rest to the gust of (G2) (:func:`part23_gust_loads`).

References
----------
.. [1] 14 CFR 23.333(c) and 23.341 (gust load factors; Amdt. 23-48, 1996;
   the same in CS-23 up to Amdt. 4, CS 23.333(c) and 23.341, before the
   rules moved to consensus standards in 2017).
.. [2] H. A. Pratt and W. G. Walker, "A Revised Gust-Load Formula and a
   Re-Evaluation of V-G Data Taken on Civil Transport Airplanes from 1933
   to 1950", NACA Report 1206, 1954.
"""

from __future__ import annotations

import math

import numpy as np

from .._record import Record
from .._units import FOOT
from .._validation import (
    as_choice,
    as_in_interval,
    as_instance,
    as_positive_scalar,
)
from ._aircraft import Aircraft
from ._atmosphere import SEA_LEVEL_DENSITY, isa_density
from ._certification import (
    DESIGN_SPEEDS,
    DISCRETE_GUST_SAMPLES,
    DISCRETE_GUST_WINDOW,
    SPEED_FACTOR,
    tabulated_speed,
)
from ._derivatives import tail_shares
from ._gust_analysis import discrete_gust_response
from ._model import LongitudinalModel

__all__ = ["PART23_GUST_CHORDS", "PART23_GUST_TABLE", "PART23_GUST_VELOCITY", "DiscreteGust",
           "Part23GustLoads", "PrattLoadFactor", "airplane_lift_slope", "derived_gust_velocity",
           "part23_discrete_gust", "part23_gust_loads", "pratt_load_factor"]

#: ``U_de`` [ft/s EAS] at ``V_C`` against altitude [ft]: constant to
#: 20 000 ft, linear to 50 000 ft (G1); halved at ``V_D``. In the rule's units.
PART23_GUST_TABLE = {"altitude_ft": (20000.0, 50000.0), "velocity_ft_s": (50.0, 25.0)}
#: Derived gust velocity ``U_de`` [m/s EAS] at ``V_C`` up to 20 000 ft
#: (14 CFR 23.333(c)(1)(i): 50 ft/s), (G1).
PART23_GUST_VELOCITY = PART23_GUST_TABLE["velocity_ft_s"][0] * FOOT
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


def _derived_velocity(altitude, speed):
    """``U_de`` [m/s EAS] of checked arguments (G1)."""
    return tabulated_speed(PART23_GUST_TABLE, "velocity_ft_s", altitude) * SPEED_FACTOR[speed]  # (G1)


def derived_gust_velocity(altitude, speed="V_C"):
    """Return the derived gust velocity ``U_de`` of 14 CFR 23.333(c)(1) at an altitude.

    Parameters
    ----------
    altitude : float
        Altitude [m], 0 to 50 000 ft (15 240 m).
    speed : {"V_C", "V_D"}
        The design cruising or the design dive speed; it chooses the gust only:
        the loads are those at the aircraft's (the model's) own airspeed, so
        for ``"V_D"`` give one at ``V_D`` (``aircraft.replace(airspeed=...)``).

    Returns
    -------
    float
        ``U_de`` [m/s EAS] (G1): at ``V_C`` 50 ft/s to 20 000 ft, then
        linear to 25 ft/s at 50 000 ft; at ``V_D`` half.

    Raises
    ------
    ValueError, TypeError
        For an altitude that is not a number in range, or another `speed`.

    See Also
    --------
    part23_discrete_gust, pratt_load_factor : take it.
    unsteady_ss.reference_gust_velocity : the transport-category rule's.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> [round(us.derived_gust_velocity(h * 0.3048, s) / 0.3048, 2)
    ...  for h, s in ((5000, "V_C"), (35000, "V_C"), (50000, "V_D"))]
    [50.0, 37.5, 12.5]
    """
    altitude = as_in_interval(altitude, "altitude", 0.0, PART23_GUST_TABLE["altitude_ft"][-1]
                              * FOOT, detail="m (sea level to 50,000 ft, 14 CFR 23.333(c))")
    as_choice(speed, "speed", DESIGN_SPEEDS)
    return _derived_velocity(altitude, speed)


def _checked(aircraft, gust_velocity, speed):
    """``U_de`` [m/s EAS]: `gust_velocity` checked, or (None) the rule's at the condition (G1)."""
    as_instance(aircraft, "aircraft", Aircraft)
    as_choice(speed, "speed", DESIGN_SPEEDS)
    if gust_velocity is not None:
        return as_positive_scalar(gust_velocity, "gust_velocity")
    return _condition_velocity(aircraft, speed)


def _condition_velocity(aircraft, speed):
    """The rule's ``U_de`` [m/s EAS] at a checked aircraft's flight condition (G1).

    A condition without an altitude takes the value below 20 000 ft when
    its density is at least the standard atmosphere's there (the rule's
    value does not depend on the altitude below it), and is refused else.
    """
    condition, (floor, top) = aircraft.condition, PART23_GUST_TABLE["altitude_ft"]
    altitude = condition.altitude
    if altitude is None and condition.density >= isa_density(floor * FOOT):
        altitude = 0.0
    if altitude is None or altitude > top * FOOT:
        raise ValueError("gust_velocity must be given: the aircraft's flight condition is "
                         "above 20,000 ft or has no altitude, and 14 CFR 23.333(c) sets U_de "
                         "only to 50,000 ft, by altitude")
    return _derived_velocity(max(altitude, 0.0), speed)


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


def part23_discrete_gust(aircraft, gust_velocity=None, *, speed="V_C"):
    """Return the discrete gust of 14 CFR 23.333(c) for an aircraft at its condition.

    Parameters
    ----------
    aircraft : Aircraft
    gust_velocity : float, optional
        Derived gust velocity ``U_de`` [m/s EAS] (default: the rule's at
        `speed` and the condition's altitude, :func:`derived_gust_velocity`;
        below 20 000 ft for a condition without an altitude).
    speed : {"V_C", "V_D"}
        The design speed of the default `gust_velocity`; it chooses the gust
        only: the loads are those at the aircraft's (the model's) own airspeed,
        so for ``"V_D"`` give one at ``V_D``
        (``aircraft.replace(airspeed=...)``).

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
    return _discrete_gust(aircraft, _checked(aircraft, gust_velocity, speed))


def _discrete_gust(aircraft, gust_velocity):
    """:func:`part23_discrete_gust` of checked arguments (G2)."""
    condition = aircraft.condition
    tas = gust_velocity * math.sqrt(SEA_LEVEL_DENSITY / condition.density)  # EAS -> TAS (G2)
    return DiscreteGust(PART23_GUST_CHORDS * aircraft.airframe.mean_geometric_chord, tas,
                        gust_velocity, condition.airspeed)


def pratt_load_factor(aircraft, gust_velocity=None, *, speed="V_C"):
    """Return the gust load factor of Pratt's formula (14 CFR 23.341(c)).

    Parameters
    ----------
    aircraft : Aircraft
        Its wing loading, mean geometric chord, condition and quasi-steady
        lift slope (:func:`airplane_lift_slope`).
    gust_velocity : float, optional
        ``U_de`` [m/s EAS] (default: the rule's, as for
        :func:`part23_discrete_gust`).
    speed : {"V_C", "V_D"}
        The design speed of the default `gust_velocity`; it chooses the gust
        only: the loads are those at the aircraft's (the model's) own airspeed,
        so for ``"V_D"`` give one at ``V_D``
        (``aircraft.replace(airspeed=...)``).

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
    return _pratt(aircraft, _checked(aircraft, gust_velocity, speed))


def _pratt(aircraft, gust_velocity):
    """:func:`pratt_load_factor` of checked arguments (G3)."""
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


class Part23GustLoads(Record):
    """The gust load factor of 14 CFR 23.341 beside a model's dynamic answer (:func:`part23_gust_loads`).

    Attributes
    ----------
    gust_velocity, gust_amplitude : float
        ``U_de`` [m/s EAS] and its true velocity [m/s TAS] (G1, G2).
    gust_length, mean_geometric_chord : float
        ``25 C`` and ``C = S/b`` [m] (G2).
    mass_ratio, alleviation_factor : float
        ``mu_g`` and ``K_g`` (G3).
    pratt_load_factor : float
        ``Delta n`` [g] of Pratt's formula (G3).
    dynamic_load_factor, peak_time : float
        The largest ``n_z`` [g] of the model's response from rest to the
        up gust (signed; the down gust's is its negative) and its time [s] (G4).
    time, gust, n_z : ndarray
        Times [s], ``w_gust(t)`` [m/s TAS] and the response ``n_z(t)`` [g].
    speed, aerodynamics : str
        The design speed and the model's aerodynamics.

    See Also
    --------
    part23_gust_loads : computes it.
    PrattLoadFactor : the formula's parts alone.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> loads = us.part23_gust_loads(us.LongitudinalModel(us.navion(), "quasisteady"))
    >>> round(loads.pratt_load_factor, 3), round(loads.dynamic_load_factor, 3)
    (2.858, 3.183)
    """

    gust_velocity: float
    gust_amplitude: float
    gust_length: float
    mean_geometric_chord: float
    mass_ratio: float
    alleviation_factor: float
    pratt_load_factor: float
    dynamic_load_factor: float
    peak_time: float
    time: np.ndarray
    gust: np.ndarray
    n_z: np.ndarray
    speed: str
    aerodynamics: str

    @property
    def ratio(self):
        """``dynamic_load_factor / pratt_load_factor``: the model's answer over the formula's."""
        return self.dynamic_load_factor / self.pratt_load_factor


def part23_gust_loads(model, *, speed="V_C", gust_velocity=None, timepts=None):
    """Return Pratt's gust load factor of 14 CFR 23.341 beside the model's response to the 23.333(c) gust.

    Parameters
    ----------
    model : LongitudinalModel
        The aircraft (its condition, airframe and lift slope) and the
        aerodynamics of its gust model.
    speed : {"V_C", "V_D"}
        The design speed of the default `gust_velocity`; it chooses the gust
        only: the loads are those at the aircraft's (the model's) own airspeed,
        so for ``"V_D"`` give one at ``V_D``
        (``aircraft.replace(airspeed=...)``).
    gust_velocity : float, optional
        ``U_de`` [m/s EAS] (default: the rule's at the condition's
        altitude, :func:`derived_gust_velocity`).
    timepts : array_like, optional
        Uniform times [s] from 0, at least 10 samples over the gust
        (default: :data:`~unsteady_ss.aircraft.DISCRETE_GUST_SAMPLES` = 100
        over it, for :data:`~unsteady_ss.aircraft.DISCRETE_GUST_WINDOW` = 2
        gust durations).

    Returns
    -------
    Part23GustLoads

    Raises
    ------
    ValueError, TypeError
        For a `model` that is not a LongitudinalModel, another `speed`, a
        `gust_velocity` <= 0 or none the rule sets at the condition, or
        `timepts` too coarse for the gust.

    See Also
    --------
    pratt_load_factor, part23_discrete_gust : the parts.
    unsteady_ss.discrete_gust_response : the response.
    unsteady_ss.tuned_gust_sweep : the transport-category rule's sweep.

    Examples
    --------
    The unsteady Navion at ``V_C``, 5000 ft: its peak load factor against Pratt's:

    >>> import unsteady_ss as us
    >>> loads = us.part23_gust_loads(us.LongitudinalModel(us.navion(), "unsteady"))
    >>> round(loads.gust_length, 2), round(loads.alleviation_factor, 3), round(loads.ratio, 3)
    (41.98, 0.672, 1.004)
    """
    as_instance(model, "model", LongitudinalModel)
    aircraft = model.aircraft
    gust = _discrete_gust(aircraft, _checked(aircraft, gust_velocity, speed))
    if timepts is None:
        step = gust.duration / DISCRETE_GUST_SAMPLES
        timepts = np.arange(round(DISCRETE_GUST_WINDOW * DISCRETE_GUST_SAMPLES) + 1) * step
    response = discrete_gust_response(model, timepts, gust.amplitude, gust.length,
                                      outputs=["n_z"])  # (G4), which checks timepts
    pratt = _pratt(aircraft, gust.equivalent_amplitude)
    return Part23GustLoads(
        gust.equivalent_amplitude, gust.amplitude, gust.length,
        aircraft.airframe.mean_geometric_chord, pratt.mass_ratio, pratt.alleviation_factor,
        pratt.load_factor, response.peaks["n_z"], response.peak_times["n_z"], response.time,
        response.gust, response.outputs["n_z"], speed, model.aerodynamics.name)
