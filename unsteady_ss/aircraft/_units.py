"""Units: SI conversion factors and the unit names that TOML files may use.

Each factor converts one unit into SI (``value_SI = value * factor``); the
factors are defined once, in :mod:`unsteady_ss._units` (NIST SP 811, 2008,
App. B), and re-exported here.
"""

from __future__ import annotations

from .._units import DEGREE, FOOT, KNOT, POUND_FORCE, POUND_MASS, SLUG, STANDARD_GRAVITY

__all__ = [
    "FOOT",
    "KNOT",
    "POUND_FORCE",
    "POUND_MASS",
    "SI_UNIT",
    "SLUG",
    "STANDARD_GRAVITY",
    "UNITS",
]

#: Unit names accepted for each kind of quantity, with their SI factors.
UNITS = {
    "mass": {"kg": 1.0, "slug": SLUG, "lb": POUND_MASS},
    "inertia": {"kg m^2": 1.0, "slug ft^2": SLUG * FOOT**2},
    "length": {"m": 1.0, "ft": FOOT},
    "area": {"m^2": 1.0, "ft^2": FOOT**2},
    "speed": {"m/s": 1.0, "ft/s": FOOT, "kt": KNOT},
    "density": {"kg/m^3": 1.0, "slug/ft^3": SLUG / FOOT**3},
    "number": {"-": 1.0},
    "per_angle": {"1/rad": 1.0, "-": 1.0, "1/deg": 1.0 / DEGREE},
    "acceleration": {"m/s^2": 1.0, "ft/s^2": FOOT},
}

#: The SI unit of each kind (what :func:`unsteady_ss.write_aircraft` writes).
SI_UNIT = {"mass": "kg", "inertia": "kg m^2", "length": "m", "area": "m^2", "speed": "m/s",
           "density": "kg/m^3", "number": "-", "per_angle": "1/rad", "acceleration": "m/s^2"}
