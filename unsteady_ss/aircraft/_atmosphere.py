"""U.S. Standard Atmosphere 1976 (= ISA, ICAO Doc 7488) from -500 m to 47 km.

Below 86 km the standard (NOAA-S/T 76-1562, Part 1, Sec. 1.2-1.3) is a
perfect gas in hydrostatic equilibrium whose temperature is linear in
geopotential altitude ``H`` within each layer:

=================  ============  ==========  ===========
layer              base H [m]    base T [K]  dT/dH [K/m]
=================  ============  ==========  ===========
troposphere        0             288.15      -0.0065
tropopause         11 000        216.65       0
stratosphere 1     20 000        216.65      +0.001
stratosphere 2     32 000        228.65      +0.0028
(stratopause)      47 000        270.65
=================  ============  ==========  ===========

.. math::
   p = p_b \\Big(\\frac{T}{T_b}\\Big)^{-g_0/(R L)} \\;(L \\ne 0), \\quad
   p = p_b\\, e^{-g_0 (H - H_b)/(R T_b)} \\;(L = 0), \\quad
   \\rho = \\rho_0 \\frac{p/p_0}{T/T_0}, \\quad a = \\sqrt{\\gamma R T},

with ``T0 = 288.15 K``, ``p0 = 101325 Pa``, ``R = R*/M0 = 287.05287 J/(kg K)``,
``g0 = 9.80665 m/s^2``, ``gamma = 1.4`` and the tabulated sea-level density
``rho0 = 1.225 kg/m^3``. The ideal-gas value ``p0/(R T0) = 1.2249992``
differs from it by 6.6e-7 (relative), far below the tables' five or six
digits: ``rho0`` is kept, so that the sea-level density is the standards'
tabulated 1.225 exactly, and the densities above scale with it.

Written here rather than taken from a package: the closed form is a dozen
lines, and the one maintained candidate (``ambiance`` 1.3.1, 2022) takes
geometric altitude and computes its density from ``p/(R T)``, which would
change the results by 6.6e-7. :func:`standard_atmosphere` is tested against
the published tables (``tests/aircraft/test_atmosphere.py``).

At 5000 ft (1524 m) the density is 1.0555 kg/m^3 (0.0020481 slug/ft^3).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .._validation import as_in_interval
from ._units import STANDARD_GRAVITY

__all__ = ["Atmosphere", "CompressibilityWarning", "isa_density", "standard_atmosphere"]

#: Sea-level temperature [K] (USSA 1976 / ISA defining constant).
SEA_LEVEL_TEMPERATURE = 288.15
#: Sea-level pressure [Pa] (USSA 1976 / ISA defining constant).
SEA_LEVEL_PRESSURE = 101325.0
#: Sea-level density [kg/m^3] as tabulated (ISO 2533, ICAO Doc 7488, USSA 1976
#: Table I); ``p0/(R T0)`` is 6.6e-7 lower (see the module docstring).
SEA_LEVEL_DENSITY = 1.225
#: Specific gas constant of air [J/(kg K)], ``R* / M0 = 8314.32 / 28.9644``
#: (USSA 1976 Table 2 and Eq. 1-2).
AIR_GAS_CONSTANT = 287.05287
#: Ratio of specific heats of air (USSA 1976 Eq. 50, speed of sound).
HEAT_CAPACITY_RATIO = 1.4
#: Layers of the standard below the stratopause: ``(base geopotential
#: altitude [m], lapse rate dT/dH [K/m])`` (USSA 1976 Table 4).
LAYERS = ((0.0, -0.0065), (11000.0, 0.0), (20000.0, 0.001), (32000.0, 0.0028))
#: Geopotential altitudes [m] this module covers: from below the lowest
#: land (Dead Sea shore, -430 m) - lower is a typing mistake - to the
#: stratopause, the top of the last layer of :data:`LAYERS`.
ALTITUDE_RANGE = (-500.0, 47000.0)


class CompressibilityWarning(UserWarning):
    """A model built at a Mach number where the incompressible theory is doubtful.

    Wells & Queijo's indicial functions (Wagner, Jones) are those of an
    incompressible flow; :func:`~unsteady_ss.longitudinal_model` and
    :meth:`~unsteady_ss.LongitudinalModel.statespace` issue this warning
    above Mach 0.3, when the aircraft's condition has an altitude (so a
    speed of sound).

    See Also
    --------
    unsteady_ss.FlightCondition.at_altitude : a condition with its Mach number.
    unsteady_ss.FitQualityWarning : the other warning of the aircraft models.

    Examples
    --------
    >>> import warnings, unsteady_ss as us
    >>> fast = us.navion().at_altitude(3000.0, mach=0.5)
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     sys = us.longitudinal_model(fast, "quasisteady")
    >>> [w.category.__name__ for w in caught]
    ['CompressibilityWarning']
    """


@dataclass(frozen=True)
class Atmosphere:
    """The standard atmosphere at one altitude (from :func:`standard_atmosphere`).

    Attributes
    ----------
    altitude : float
        Geopotential altitude [m].
    temperature : float
        [K].
    pressure : float
        [Pa].
    density : float
        [kg/m^3].
    speed_of_sound : float
        [m/s].

    See Also
    --------
    standard_atmosphere : makes it.
    unsteady_ss.FlightCondition.atmosphere : a condition's.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> air = us.standard_atmosphere(1524.0)     # 5000 ft
    >>> round(air.temperature, 2), round(air.density, 4)
    (278.24, 1.0555)
    """

    altitude: float
    temperature: float
    pressure: float
    density: float
    speed_of_sound: float


def _layer_bases():
    """``(H_b, T_b, p_b, L)`` of each layer, integrated upwards from sea level."""
    bases = []
    temperature, pressure = SEA_LEVEL_TEMPERATURE, SEA_LEVEL_PRESSURE
    tops = [h for h, _ in LAYERS[1:]] + [ALTITUDE_RANGE[1]]
    for (base, lapse), top in zip(LAYERS, tops):
        bases.append((base, temperature, pressure, lapse))
        temperature, pressure = _temperature_pressure(top, bases[-1])
    return tuple(bases)


def _temperature_pressure(h, layer):
    """Temperature [K] and pressure [Pa] at geopotential `h` [m] within `layer`."""
    base, t_base, p_base, lapse = layer
    temperature = t_base + lapse * (h - base)
    if lapse == 0.0:
        exponent = -STANDARD_GRAVITY * (h - base) / (AIR_GAS_CONSTANT * t_base)
        return temperature, p_base * math.exp(exponent)
    ratio = temperature / t_base
    return temperature, p_base * ratio ** (-STANDARD_GRAVITY / (AIR_GAS_CONSTANT * lapse))


#: ``(H_b, T_b, p_b, L)`` of each layer of :data:`LAYERS`: base temperatures
#: and pressures follow from the lapse rates and the sea-level values.
LAYER_BASES = _layer_bases()


def standard_atmosphere(altitude):
    """Return the U.S. Standard Atmosphere 1976 (= ISA) at a geopotential altitude.

    Parameters
    ----------
    altitude : float
        Geopotential altitude [m], -500 to 47000 (troposphere, tropopause
        and the two stratosphere layers). From a geometric altitude ``Z``:
        ``H = r0 Z / (r0 + Z)``, ``r0 = 6356766 m``.

    Returns
    -------
    Atmosphere

    Raises
    ------
    ValueError, TypeError
        For an `altitude` that is not a finite number in the range.

    See Also
    --------
    isa_density : the density alone.
    unsteady_ss.FlightCondition.at_altitude : a flight condition there.

    Examples
    --------
    >>> air = standard_atmosphere(11000.0)
    >>> round(air.temperature, 2), round(air.pressure), round(air.speed_of_sound, 2)
    (216.65, 22632, 295.07)
    """
    h = as_in_interval(altitude, "altitude", *ALTITUDE_RANGE,
                       "m (geopotential; the U.S. Standard Atmosphere 1976 to the stratopause)")
    layer = [b for b in LAYER_BASES if b[0] <= h][-1] if h >= 0.0 else LAYER_BASES[0]
    temperature, pressure = _temperature_pressure(h, layer)
    density = (SEA_LEVEL_DENSITY * (pressure / SEA_LEVEL_PRESSURE)
               / (temperature / SEA_LEVEL_TEMPERATURE))
    speed = math.sqrt(HEAT_CAPACITY_RATIO * AIR_GAS_CONSTANT * temperature)
    return Atmosphere(h, temperature, pressure, density, speed)


def isa_density(altitude):
    """Return the air density of the standard atmosphere [kg/m^3].

    Parameters
    ----------
    altitude : float
        Geopotential altitude [m], -500 to 47000
        (``standard_atmosphere(altitude).density``).

    Returns
    -------
    float

    Raises
    ------
    ValueError, TypeError
        For an `altitude` that is not a finite number in the range.

    See Also
    --------
    standard_atmosphere : temperature, pressure and speed of sound too.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> us.isa_density(0.0), round(us.isa_density(1524.0), 4)
    (1.225, 1.0555)
    """
    return standard_atmosphere(altitude).density
