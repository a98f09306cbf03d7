"""The discrete tuned gust of CS-25 / 14 CFR 25.341(a) and the sweep that finds each load's critical one.

Equations used below (numbered for the comments on the implementing lines):

(C1) Reference gust velocity ``U_ref`` [EAS] at speeds between ``V_B`` and
     ``V_C`` (25.341(a)(5)(i)): 56 ft/s at sea level, reduced linearly to
     44 ft/s at 15 000 ft and further to 20.86 ft/s at 60 000 ft; at ``V_D``
     half of it (25.341(a)(5)(ii)).
(C2) Flight profile alleviation factor at sea level (25.341(a)(6)):
     ``F_g = (F_gz + F_gm) / 2`` with ``F_gz = 1 - Z_mo / 250 000 ft``
     (CS 25.341(a)(6) in SI: ``1 - Z_mo / 76 200 m``, the same number),
     ``F_gm = sqrt(R2 tan(pi R1 / 4))``, ``R1`` the maximum landing weight
     and ``R2`` the maximum zero-fuel weight over the maximum take-off
     weight, ``Z_mo`` the maximum operating altitude (25.1527);
     ``F_g`` increases linearly from the sea-level value to 1 at ``Z_mo``.
(C3) Design gust velocity (25.341(a)(4)): ``U_ds = U_ref F_g (H / 350 ft)^(1/6)``
     [EAS], with the gust gradient ``H`` (the distance to the gust's peak)
     from 30 to 350 ft (25.341(a)(3)).
(C4) The gust (25.341(a)(2)): ``U = (U_ds / 2) (1 - cos(pi s / H))`` for
     ``0 <= s <= 2 H``: the ``1 - cos`` gust of length ``2 H`` of
     :func:`~unsteady_ss.one_minus_cosine_gust`, in true airspeed
     ``U_ds sqrt(rho_0 / rho)`` (standard atmosphere at the altitude).
(C5) The sweep: for each ``H`` the response ``y(t)`` from rest to the up
     gust (:func:`~unsteady_ss.discrete_gust_response`); the down gust's is
     ``-y(t)`` (a linear model), so the peak over both signs is
     ``max_t |y(t)|``. An output's critical ``H`` maximises it: the best of
     the grid, then a bounded scalar search (Brent) between the grid
     neighbours of the best.

References
----------
.. [1] 14 CFR 25.341(a) (Amdt. 25-86, 1996; ``U_ref`` above 15 000 ft as
   amended by Amdt. 25-141, 2014) and EASA CS-25 (Amdt. 27), CS 25.341(a).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy import optimize

from .._optional import optional_module
from .._record import Record
from .._timebase import model_airspeed
from .._units import FOOT
from .._validation import (
    as_choice,
    as_finite_scalar,
    as_float_array,
    as_in_interval,
    as_uniform_times,
)
from ._analysis import analysis_system
from ._atmosphere import SEA_LEVEL_DENSITY, isa_density
from ._gust_analysis import discrete_gust_response
from ._model import LongitudinalModel

__all__ = [
    "CS25_REFERENCE_GUST",
    "DESIGN_SPEEDS",
    "DISCRETE_GUST_SAMPLES",
    "DISCRETE_GUST_WINDOW",
    "GUST_GRADIENT_RANGE",
    "TUNED_GUST_GRADIENTS",
    "TunedGustSweep",
    "design_gust_velocity",
    "flight_profile_factor",
    "reference_gust_velocity",
    "tabulated_speed",
    "true_airspeed",
    "tuned_gust_sweep",
]

#: ``U_ref`` [ft/s EAS] at altitudes [ft] between ``V_B`` and ``V_C``, linear
#: between the points (14 CFR 25.341(a)(5)(i)), (C1). In the rule's units;
#: converted with ``FOOT`` where used.
CS25_REFERENCE_GUST = {"altitude_ft": (0.0, 15000.0, 60000.0),
                       "velocity_ft_s": (56.0, 44.0, 20.86)}
#: The design speeds of the gust rules: ``"V_C"`` (design cruising) and
#: ``"V_D"`` (design dive), whose gust velocity is half (C1).
DESIGN_SPEEDS = ("V_C", "V_D")
# The factor of U_ref (and of the Part 23 U_de) at each design speed (C1).
SPEED_FACTOR = {"V_C": 1.0, "V_D": 0.5}
#: The gust gradients ``H`` [m] the rule asks for: 30 to 350 ft (25.341(a)(3)).
GUST_GRADIENT_RANGE = (30.0 * FOOT, 350.0 * FOOT)
# 250 000 ft [m] of F_gz (C2): CS-25 writes it 76 200 m.
_ZMO_SCALE = 250000.0 * FOOT
#: Gust gradients of :func:`tuned_gust_sweep`'s grid by default: 30 to
#: 350 ft every 10 ft, refined near each output's best (C5).
TUNED_GUST_GRADIENTS = 33
#: Samples per gust duration (of the shortest gust) in the default times of
#: the discrete-gust analyses (:func:`tuned_gust_sweep`,
#: :func:`~unsteady_ss.part23_gust_loads`): the first-order hold's error
#: in the sampled peak is then about ``(pi / 100)^2 / 12``, 1e-4 of it, and
#: more where the response peaks sharper than the gust (between two
#: samples): measured against 20001 samples, 1e-4 for the Navion, 3.6e-4
#: and 4.8e-4 (quasi-steady, unsteady) for a Cessna 172.
DISCRETE_GUST_SAMPLES = 100
#: Length of their default record in durations of the (longest) gust: the
#: gust, then as long again for the peak that follows it.
DISCRETE_GUST_WINDOW = 2.0
# The refinement's tolerance on H [m] (C5): 1 mm, far below any load's sensitivity.
_H_TOLERANCE = 1e-3
# The tables of the sweep's to_pandas.
_TABLES = ("summary", "sweep")


def tabulated_speed(table, column, altitude):
    """A regulation's speed [m/s] at a checked altitude [m]: linear in its table of feet."""
    return float(np.interp(altitude / FOOT, table["altitude_ft"], table[column])) * FOOT


def _reference_velocity(altitude, speed):
    """``U_ref`` [m/s EAS] of checked arguments (C1)."""
    return tabulated_speed(CS25_REFERENCE_GUST, "velocity_ft_s", altitude) * SPEED_FACTOR[speed]


def reference_gust_velocity(altitude, speed="V_C"):
    """Return the reference gust velocity ``U_ref`` of 14 CFR 25.341(a)(5) at an altitude.

    Parameters
    ----------
    altitude : float
        Altitude [m], 0 to 60 000 ft (18 288 m).
    speed : {"V_C", "V_D"}
        ``"V_C"``: speeds between ``V_B`` and ``V_C``; ``"V_D"``: the
        design dive speed (half the value).

    Returns
    -------
    float
        ``U_ref`` [m/s EAS] (C1).

    Raises
    ------
    ValueError, TypeError
        For an altitude that is not a number in range, or another `speed`.

    See Also
    --------
    design_gust_velocity : ``U_ds`` from it.
    unsteady_ss.derived_gust_velocity : the gust velocity of the small-airplane rule.

    Examples
    --------
    56 ft/s at sea level, 44 ft/s at 15 000 ft:

    >>> import unsteady_ss as us
    >>> [round(us.reference_gust_velocity(h * 0.3048) / 0.3048, 2) for h in (0, 15000, 60000)]
    [56.0, 44.0, 20.86]
    """
    top_ft = CS25_REFERENCE_GUST["altitude_ft"][-1]
    altitude = as_in_interval(altitude, "altitude", 0.0, top_ft * FOOT, detail=f"m (sea level "
                              f"to {top_ft:,.0f} ft, the altitudes of 14 CFR 25.341(a)(5))")
    as_choice(speed, "speed", DESIGN_SPEEDS)
    return _reference_velocity(altitude, speed)


def flight_profile_factor(zmo, r1, r2, *, altitude=0.0):
    """Return the flight profile alleviation factor ``F_g`` of 14 CFR 25.341(a)(6).

    Parameters
    ----------
    zmo : float
        Maximum operating altitude ``Z_mo`` [m] (25.1527), > 0 and below
        250 000 ft (76 200 m), where ``F_gz`` reaches 0.
    r1 : float
        Maximum landing weight / maximum take-off weight, in (0, 1].
    r2 : float
        Maximum zero-fuel weight / maximum take-off weight, in (0, 1].
    altitude : float, optional
        Altitude [m] from 0 to `zmo` (default sea level): ``F_g`` rises
        linearly from its sea-level value to 1 at ``Z_mo``.

    Returns
    -------
    float
        ``F_g`` (C2).

    Raises
    ------
    ValueError, TypeError
        For values that are not numbers in these ranges.

    See Also
    --------
    design_gust_velocity : takes it.

    Examples
    --------
    ``Z_mo`` = 41 000 ft, ``R1`` = 0.8, ``R2`` = 0.7: ``F_gz`` = 0.836,
    ``F_gm`` = 0.7131, so 0.7746 at sea level, and 1 at ``Z_mo``:

    >>> import unsteady_ss as us
    >>> zmo = 41000 * 0.3048
    >>> round(us.flight_profile_factor(zmo, 0.8, 0.7), 4), us.flight_profile_factor(
    ...     zmo, 0.8, 0.7, altitude=zmo)
    (0.7746, 1.0)
    """
    zmo = as_in_interval(zmo, "zmo", 0.0, _ZMO_SCALE, closed=(False, False),
                         detail="m (250 000 ft, where F_gz = 1 - Z_mo / 250 000 ft reaches 0)")
    r1 = as_in_interval(r1, "r1", 0.0, 1.0, closed=(False, True),
                        detail="(maximum landing over maximum take-off weight)")
    r2 = as_in_interval(r2, "r2", 0.0, 1.0, closed=(False, True),
                        detail="(maximum zero-fuel over maximum take-off weight)")
    altitude = as_in_interval(altitude, "altitude", 0.0, zmo, detail="m (sea level to zmo)")
    f_gz = 1.0 - zmo / _ZMO_SCALE  # (C2)
    f_gm = math.sqrt(r2 * math.tan(math.pi * r1 / 4.0))  # (C2)
    sea_level = 0.5 * (f_gz + f_gm)  # (C2)
    return sea_level + (1.0 - sea_level) * altitude / zmo  # linear to 1 at Z_mo (C2)


def _checked_factor(value):
    """A checked flight profile alleviation factor, in (0, 1] (C2)."""
    return as_in_interval(value, "flight_profile_factor", 0.0, 1.0, closed=(False, True),
                          detail="(F_g of 14 CFR 25.341(a)(6))")


def design_gust_velocity(altitude, gust_gradient, *, flight_profile_factor=1.0, speed="V_C"):
    """Return the design gust velocity ``U_ds`` of 14 CFR 25.341(a)(4).

    Parameters
    ----------
    altitude : float
        Altitude [m], 0 to 60 000 ft (18 288 m).
    gust_gradient : float
        Gust gradient ``H`` [m], 30 to 350 ft (9.144 to 106.68 m).
    flight_profile_factor : float, optional
        ``F_g`` at `altitude`, in (0, 1] (default 1;
        :func:`flight_profile_factor` computes it).
    speed : {"V_C", "V_D"}
        The design speed of ``U_ref`` (:func:`reference_gust_velocity`).

    Returns
    -------
    float
        ``U_ds = U_ref F_g (H / 350 ft)^(1/6)`` [m/s EAS] (C3).

    Raises
    ------
    ValueError, TypeError
        For values that are not numbers in these ranges, or another `speed`.

    See Also
    --------
    tuned_gust_sweep : the sweep over ``H`` of a model's response.
    true_airspeed : the gust's true velocity.

    Examples
    --------
    At sea level and ``H`` = 350 ft, ``U_ds = U_ref F_g``:

    >>> import unsteady_ss as us
    >>> round(us.design_gust_velocity(0.0, 350 * 0.3048, flight_profile_factor=0.8) / 0.3048, 2)
    44.8
    """
    u_ref = reference_gust_velocity(altitude, speed)
    gust_gradient = as_in_interval(gust_gradient, "gust_gradient", *GUST_GRADIENT_RANGE,
                                   detail="m (30 to 350 ft, 14 CFR 25.341(a)(3))")
    factor = _checked_factor(flight_profile_factor)
    return float(_design_velocity(u_ref, factor, gust_gradient))


def _design_velocity(u_ref, factor, gust_gradient):
    """``U_ds`` [m/s EAS] of checked arguments; `gust_gradient` [m] may be an array (C3)."""
    return u_ref * factor * (gust_gradient / GUST_GRADIENT_RANGE[1]) ** (1.0 / 6.0)  # (C3)


def true_airspeed(equivalent_airspeed, altitude):
    """Return the true airspeed of an equivalent airspeed at an altitude of the standard atmosphere.

    Parameters
    ----------
    equivalent_airspeed : float
        Speed [m/s EAS] (of the aircraft or of a gust; any sign).
    altitude : float
        Geopotential altitude [m], -500 to 47 000.

    Returns
    -------
    float
        ``U_EAS sqrt(rho_0 / rho)`` [m/s TAS], ``rho`` of
        :func:`~unsteady_ss.isa_density`.

    Raises
    ------
    ValueError, TypeError
        For values that are not numbers in range.

    See Also
    --------
    unsteady_ss.FlightCondition.equivalent_airspeed : the other way.
    unsteady_ss.isa_density

    Examples
    --------
    50 ft/s EAS at 5000 ft:

    >>> import unsteady_ss as us
    >>> round(us.true_airspeed(50 * 0.3048, 1524.0), 3)
    16.418
    """
    u_eas = as_finite_scalar(equivalent_airspeed, "equivalent_airspeed")
    return u_eas * math.sqrt(SEA_LEVEL_DENSITY / isa_density(altitude))


class TunedGustSweep(Record):
    """Peaks of a model's outputs in the tuned discrete gusts of 14 CFR 25.341(a) (:func:`tuned_gust_sweep`).

    Attributes
    ----------
    gust_gradients : ndarray
        The grid of gust gradients ``H`` [m].
    design_velocities : ndarray
        ``U_ds`` [m/s EAS] at each (C3).
    maxima, minima : Mapping[str, ndarray]
        Output name -> the largest and the smallest value over time of its
        response to the up gust of each ``H`` (the down gust's are
        ``-minima`` and ``-maxima``, C5).
    peaks : Mapping[str, float]
        Output name -> its peak over both signs and all ``H``,
        ``max_t |y(t)|`` at its critical ``H`` [unit of the output].
    critical_gradients : Mapping[str, float]
        Output name -> the ``H`` [m] of that peak (refined between the
        grid's points, C5).
    time : ndarray
        Times [s] of the responses.
    gusts, responses : Mapping[str, ndarray]
        Output name -> ``w_gust(t)`` [m/s TAS] of the up gust at its
        critical ``H``, and the output's response to it (from rest).
    truncated : Mapping[str, bool]
        Output name -> True when its largest ``|y|`` falls on the last
        sample: the response was still growing when the record ended (a
        slow mode; pass longer `timepts`), so its peak is not reached.
    altitude, airspeed, flight_profile_factor : float
        Altitude [m], true airspeed [m/s] and ``F_g``.
    speed : str
        ``"V_C"`` or ``"V_D"``.
    at_range_end : Mapping[str, bool]
        Output name -> True when its critical ``H`` is an end of the grid
        (the rule's 30 or 350 ft by default): the peak is the largest the
        rule asks for, but the response would still grow beyond the range.
    envelope : Mapping[str, ndarray]
        Output name -> ``max_t |y(t)|`` over both signs at each grid ``H``,
        ``max(maxima, -minima)`` (C5; derived, read-only).

    See Also
    --------
    tuned_gust_sweep : computes it.
    unsteady_ss.plot_tuned_gust_sweep : its peaks against ``H``.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> sweep = us.tuned_gust_sweep(us.LongitudinalModel(us.navion(), "quasisteady"),
    ...                             outputs=["n_z"])
    >>> round(sweep.peaks["n_z"], 3), round(sweep.critical_gradients["n_z"] / 0.3048, 1)
    (2.577, 97.6)
    """

    gust_gradients: np.ndarray
    design_velocities: np.ndarray
    maxima: dict[str, np.ndarray]
    minima: dict[str, np.ndarray]
    peaks: dict[str, float]
    critical_gradients: dict[str, float]
    time: np.ndarray
    gusts: dict[str, np.ndarray]
    responses: dict[str, np.ndarray]
    truncated: dict[str, bool]
    altitude: float
    airspeed: float
    flight_profile_factor: float
    speed: str
    at_range_end: dict[str, bool] | None = None
    envelope: dict[str, np.ndarray] = dataclasses.field(init=False)

    def __post_init__(self):
        object.__setattr__(self, "envelope", {k: np.maximum(self.maxima[k], -np.asarray(
            self.minima[k], dtype=float)) for k in self.maxima})  # C5

    def to_pandas(self, table="summary"):
        """Return the sweep as a ``pandas.DataFrame``.

        Parameters
        ----------
        table : {"summary", "sweep"}
            ``"summary"``: one row per output, its ``peak``, its
            ``critical_gradient`` [m] (and ``critical_gradient_ft``), the
            ``design_velocity`` [m/s EAS] there and ``truncated``.
            ``"sweep"``: one row per grid ``H`` [m], ``design_velocity``
            and each output's peak over both signs.

        Returns
        -------
        pandas.DataFrame

        Raises
        ------
        ValueError
            For another `table`.

        See Also
        --------
        unsteady_ss.DiscreteGustResponse.to_pandas : one gust's time histories.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> sweep = us.tuned_gust_sweep(us.LongitudinalModel(us.navion(), "quasisteady"),
        ...                             outputs=["n_z", "q"])
        >>> sweep.to_pandas()[["peak", "critical_gradient_ft"]].round(3)
                 peak  critical_gradient_ft
        output
        n_z     2.577                97.582
        q       0.406                54.539
        """
        as_choice(table, "table", _TABLES)
        pandas = optional_module("pandas")
        if table == "sweep":
            return pandas.DataFrame({"design_velocity": self.design_velocities, **self.envelope},
                                    index=pandas.Index(self.gust_gradients, name="gust_gradient"))
        h = dict(self.critical_gradients)
        u_ref = _reference_velocity(self.altitude, self.speed)
        frame = pandas.DataFrame({
            "peak": dict(self.peaks), "critical_gradient": h,
            "critical_gradient_ft": {k: v / FOOT for k, v in h.items()},
            "design_velocity": {k: float(_design_velocity(u_ref, self.flight_profile_factor, v))
                                for k, v in h.items()},
            "truncated": dict(self.truncated)})
        return frame.rename_axis("output")


def _sweep_altitude(sys, altitude):
    """The sweep's altitude [m]: `altitude`, or the one a model's flight condition records."""
    recorded = sys.aircraft.condition.altitude if isinstance(sys, LongitudinalModel) else None
    if altitude is None:
        if recorded is None:
            raise ValueError("altitude must be given: sys records none (a state space, or a "
                             "model whose flight condition has a density but no altitude)")
        return recorded
    altitude = as_finite_scalar(altitude, "altitude")
    if recorded is not None and abs(altitude - recorded) > _H_TOLERANCE:
        raise ValueError(f"altitude must be the model's own, {recorded:g} m (its density is "
                         f"that of its altitude); got {altitude!r}")
    return altitude


def _gradients(gust_gradients):
    """The sweep's grid of ``H`` [m]: checked, sorted, distinct (C3)."""
    low, high = GUST_GRADIENT_RANGE
    if gust_gradients is None:
        return np.linspace(low, high, TUNED_GUST_GRADIENTS)
    h = np.unique(as_float_array(gust_gradients, "gust_gradients", ndim=1))
    if h[0] < low or h[-1] > high:
        raise ValueError(f"gust_gradients must lie in [{low:g}, {high:g}] m (30 to 350 ft, 14 "
                         f"CFR 25.341(a)(3)); got {h[0]:g} to {h[-1]:g}")
    return h


def _sweep_times(timepts, gradients, airspeed):
    """The checked `timepts`, or the default: fine for the shortest gust, twice the longest."""
    if timepts is not None:
        return as_uniform_times(timepts, "timepts", from_zero=True)
    step = 2.0 * gradients[0] / airspeed / DISCRETE_GUST_SAMPLES
    end = DISCRETE_GUST_WINDOW * 2.0 * gradients[-1] / airspeed
    return np.arange(math.ceil(end / step) + 1) * step


def _critical(run, name, gradients, envelope):
    """``(H, response)`` of the largest ``max_t |y|`` of output `name` (C5).

    The grid's best, then Brent's bounded search between its neighbours;
    the better of the two (the search never evaluates the interval's ends).
    """
    i = int(np.argmax(envelope))
    best, peak = float(gradients[i]), float(envelope[i])
    low, high = gradients[max(i - 1, 0)], gradients[min(i + 1, gradients.size - 1)]
    if high > low:
        search = optimize.minimize_scalar(lambda h: -np.max(np.abs(run(h).outputs[name])),
                                          bounds=(low, high), method="bounded",
                                          options={"xatol": _H_TOLERANCE})
        if -search.fun > peak:
            best = float(search.x)
    return best, run(best)


def tuned_gust_sweep(sys, altitude=None, airspeed=None, *, flight_profile_factor=1.0,
                     speed="V_C", gust_gradients=None, outputs=None, input="w_gust",
                     timepts=None):
    """Return the peaks of outputs of `sys` in the tuned discrete gusts of 14 CFR 25.341(a).

    For each gust gradient ``H`` the model meets the ``1 - cos`` gust of
    length ``2 H`` and design velocity ``U_ds(H)`` (C3, C4) from rest; each
    output's peak over both signs and all ``H``, and its critical ``H``
    (C5).

    Parameters
    ----------
    sys : LongitudinalModel or control.StateSpace
        A model (its gust model is built), or a continuous-time state space
        in seconds with the input `input` (others held at 0).
    altitude : float, optional
        Altitude [m], 0 to 60 000 ft: that of a model's flight condition
        (None takes it; another is refused); required for a state space.
        It sets ``U_ref`` and the gust's true velocity (standard atmosphere).
    airspeed : float, optional
        True airspeed [m/s]: the one `sys` records (None takes it);
        required for a state space that records none.
    flight_profile_factor : float, optional
        ``F_g`` at `altitude`, in (0, 1] (default 1;
        :func:`flight_profile_factor`).
    speed : {"V_C", "V_D"}
        The design speed (``U_ref`` halved at ``V_D``); it chooses the gust
        only: the loads are those at the aircraft's (the model's) own airspeed,
        so for ``"V_D"`` give one at ``V_D``
        (``aircraft.replace(airspeed=...)``).
    gust_gradients : array_like, optional
        The grid of ``H`` [m], within 30 to 350 ft (default
        :data:`TUNED_GUST_GRADIENTS` = 33 gradients, every 10 ft); each
        output's critical ``H`` is refined between the grid's neighbours of
        its best, to 1 mm.
    outputs : str or list of str, optional
        Output names (default: every output).
    input : str
        The gust input (default ``"w_gust"`` [m/s]).
    timepts : array_like, optional
        Uniform times [s] from 0, with at least 10 samples over the
        shortest gust (default: :data:`DISCRETE_GUST_SAMPLES` per shortest
        gust, for :data:`DISCRETE_GUST_WINDOW` times the longest gust).

    Returns
    -------
    TunedGustSweep
        ``.peaks``, ``.critical_gradients``, the grid's ``.maxima`` and
        ``.minima``, and the time responses at each critical ``H``.

    Raises
    ------
    ValueError, TypeError
        For bad arguments (an `altitude` or `airspeed` other than a
        model's, gust gradients outside 30 to 350 ft, `timepts` too coarse
        for the shortest gust).

    See Also
    --------
    design_gust_velocity : ``U_ds``.
    unsteady_ss.discrete_gust_response : the response to one gust.
    unsteady_ss.plot_tuned_gust_sweep : the peaks against ``H``.

    Notes
    -----
    An output whose response still grows at the record's end (the phugoid
    in ``u`` and ``theta``) is flagged in ``.truncated``: its peak is that of
    the window, not of the response.

    The refinement searches next to the grid's best only. A peak-against-``H``
    curve with two maxima of nearly the same height (the rigid aircraft's
    ``n_z``: one for the wing's gust, one where the tail's delayed gust adds)
    may have its true critical ``H`` at the other: ``.envelope`` shows the
    grid; pass a finer `gust_gradients` near both to settle it.

    Examples
    --------
    The quasi-steady Navion at 5000 ft: its load factor peaks in the gust
    of ``H`` = 98 ft, its angle of attack in the longest:

    >>> import unsteady_ss as us
    >>> model = us.LongitudinalModel(us.navion(), "quasisteady")
    >>> sweep = us.tuned_gust_sweep(model, outputs=["n_z", "alpha"])
    >>> {k: round(v / 0.3048) for k, v in sweep.critical_gradients.items()}
    {'n_z': 98, 'alpha': 350}
    """
    altitude = _sweep_altitude(sys, altitude)
    u_ref = reference_gust_velocity(altitude, speed)
    factor = _checked_factor(flight_profile_factor)
    gradients = _gradients(gust_gradients)
    state_space = analysis_system(sys, gust=True)
    airspeed = model_airspeed(state_space, airspeed)
    to_true = math.sqrt(SEA_LEVEL_DENSITY / isa_density(altitude))  # EAS -> TAS (C4)
    timepts = _sweep_times(timepts, gradients, airspeed)

    simulated = {}  # by H: the grid's and the searches' responses, each simulated once

    def run(h):
        h = float(h)
        if h not in simulated:
            amplitude = to_true * _design_velocity(u_ref, factor, h)  # (C3, C4)
            simulated[h] = discrete_gust_response(state_space, timepts, amplitude, 2.0 * h,
                                                  airspeed, outputs=outputs, input=input)  # (C4, C5)
        return simulated[h]

    grid = [run(h) for h in gradients]
    names = list(grid[0].outputs)
    maxima = {k: np.array([float(np.max(r.outputs[k])) for r in grid]) for k in names}
    minima = {k: np.array([float(np.min(r.outputs[k])) for r in grid]) for k in names}
    critical, peaks, gusts, responses, truncated = {}, {}, {}, {}, {}
    for k in names:
        critical[k], best = _critical(run, k, gradients, np.maximum(maxima[k], -minima[k]))
        y = best.outputs[k]
        peaks[k] = float(np.max(np.abs(y)))
        gusts[k], responses[k] = best.gust, y
        truncated[k] = bool(np.argmax(np.abs(y)) == y.size - 1)
    ends = (gradients[0], gradients[-1])
    return TunedGustSweep(gradients, _design_velocity(u_ref, factor, gradients), maxima,
                          minima, peaks, critical, timepts, gusts, responses, truncated,
                          float(altitude), airspeed, factor, speed,
                          {k: bool(np.isclose(h, ends).any()) for k, h in critical.items()})
