"""Values some aircraft can have: the plausibility ranges of every field, defined once.

Each value class of the aircraft (:class:`~unsteady_ss.Airframe`,
:class:`~unsteady_ss.FlightCondition`, :class:`~unsteady_ss.LongitudinalDerivatives`,
:class:`~unsteady_ss.LateralDerivatives`)
checks its own fields against :data:`PLAUSIBLE_RANGES` when it is made, and
nowhere else: a value outside is a typing or unit mistake.
"""

from __future__ import annotations

import dataclasses
import math

from .._validation import as_choice, as_finite_scalar, as_instance
from ._units import SI_UNIT

__all__ = ["FIELD_KINDS", "PLAUSIBLE_RANGES", "check_fields", "check_text", "plausible",
           "replaced_fields"]

#: Quantity kind of each numeric field (for the units of aircraft files).
FIELD_KINDS = {
    "mass": "mass", "pitch_inertia": "inertia", "wing_area": "area", "wing_span": "length",
    "wing_chord": "length", "tail_area": "area", "tail_aspect_ratio": "number",
    "tail_arm": "length", "x0": "number", "wake_speed_ratio": "number",
    "airspeed": "speed", "density": "density", "altitude": "length", "gravity": "acceleration",
    "wing_lift_slope": "per_angle", "tail_lift_slope": "per_angle",
    "downwash_gradient": "number", "cx_alpha": "per_angle", "cm_q": "number",
    "cz_delta_e": "per_angle", "cm_delta_e": "per_angle", "cx_u": "number", "cz_u": "number",
    "cm_u": "number", "cm_alpha": "per_angle", "cz_q": "number",
    "lift_coefficient": "number", "drag_coefficient": "number",
    "thrust_speed_exponent": "number",
    "roll_inertia": "inertia", "yaw_inertia": "inertia", "product_of_inertia": "inertia",
    "cy_beta": "per_angle", "cl_beta": "per_angle", "cn_beta": "per_angle", "cy_p": "number",
    "cl_p": "number", "cn_p": "number", "cy_r": "number", "cl_r": "number", "cn_r": "number",
    "cy_delta_a": "per_angle", "cl_delta_a": "per_angle", "cn_delta_a": "per_angle",
    "cy_delta_r": "per_angle", "cl_delta_r": "per_angle", "cn_delta_r": "per_angle",
}

#: Values that some aircraft can have, per field, in SI units (derivatives per
#: radian): beyond them a value is a typing or unit mistake. From model
#: aircraft (~1 kg, 0.1 m span) to the largest transports (A380: 575 t,
#: 80 m span, 845 m^2, I_y ~ 5e7 kg m^2; the roll and yaw inertias alike, the
#: product of inertia I_xz of either sign); airspeeds to 1000 m/s; densities
#: from the ISA at 47 km to twice sea level; lift slopes to 3 pi per rad
#: (above the thin-aerofoil 2 pi); nondimensional derivatives to 1000.
PLAUSIBLE_RANGES = {
    "mass": (0.1, 2e6), "pitch_inertia": (1e-4, 1e9), "wing_area": (1e-3, 5e3),
    "wing_span": (0.05, 500.0), "wing_chord": (0.005, 100.0), "tail_area": (1e-4, 5e3),
    "tail_aspect_ratio": (0.1, 50.0), "tail_arm": (0.005, 500.0), "airspeed": (0.5, 1000.0),
    "density": (1e-3, 2.5), "wing_lift_slope": (0.0, 3 * math.pi),
    "tail_lift_slope": (0.0, 3 * math.pi), "downwash_gradient": (0.0, 1.0),
    "cx_alpha": (-1e3, 1e3), "cm_q": (-1e3, 1e3), "cz_delta_e": (-1e3, 1e3),
    "cm_delta_e": (-1e3, 1e3), "cx_u": (-1e3, 1e3), "cz_u": (-1e3, 1e3), "cm_u": (-1e3, 1e3),
    "cm_alpha": (-1e3, 1e3), "cz_q": (-1e3, 1e3), "x0": (1e-3, 1e3),
    "wake_speed_ratio": (0.01, 10.0), "gravity": (0.1, 100.0),
    "lift_coefficient": (0.0, 5.0), "drag_coefficient": (0.0, 2.0),
    "thrust_speed_exponent": (-3.0, 3.0),
    "roll_inertia": (1e-4, 1e9), "yaw_inertia": (1e-4, 1e9), "product_of_inertia": (-1e9, 1e9),
    **{k: (-1e3, 1e3) for k in ("cy_beta", "cl_beta", "cn_beta", "cy_p", "cl_p", "cn_p",
                                 "cy_r", "cl_r", "cn_r", "cy_delta_a", "cl_delta_a",
                                 "cn_delta_a", "cy_delta_r", "cl_delta_r", "cn_delta_r")},
}
#: The fields :func:`plausible` knows.
_KEYS = tuple(PLAUSIBLE_RANGES)
#: Fields that must be > 0 (the others of :data:`PLAUSIBLE_RANGES` may be 0).
_POSITIVE = ("wing_lift_slope", "tail_lift_slope")
#: Fields whose upper end is open (``downwash_gradient`` < 1).
_OPEN_ABOVE = ("downwash_gradient",)


def _range_text(key):
    low, high = PLAUSIBLE_RANGES[key]
    unit = SI_UNIT[FIELD_KINDS[key]]
    left = "(" if key in _POSITIVE else "["
    right = ")" if key in _OPEN_ABOVE else "]"
    suffix = "" if unit == "-" else f" {unit}"
    return f"{left}{low:g}, {high:g}{right}{suffix}"


def _in_range(key, x):
    low, high = PLAUSIBLE_RANGES[key]
    return (low <= x <= high and not (x == 0.0 and key in _POSITIVE)
            and not (x == high and key in _OPEN_ABOVE))


def plausible(value, key, name=None):
    """Return `value` as a float if some aircraft can have it as the field `key`.

    Parameters
    ----------
    value : float
        In SI units (derivatives per radian).
    key : str
        A numeric field of the aircraft's values (e.g. ``"airspeed"``): a key
        of :data:`PLAUSIBLE_RANGES`.
    name : str, optional
        The argument's name in the message (default `key`).

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If `value` lies outside ``PLAUSIBLE_RANGES[key]`` (no aircraft is
        outside), or `key` is no field.

    See Also
    --------
    unsteady_ss.Airframe, unsteady_ss.FlightCondition, unsteady_ss.LongitudinalDerivatives

    Examples
    --------
    >>> from unsteady_ss.aircraft import plausible
    >>> plausible(73.152, "airspeed")
    73.152
    """
    key = as_choice(key, "key", _KEYS)
    return _plausible(value, key, key if name is None else name)


def _plausible(value, key, name):
    """:func:`plausible` for a known field `key` (the kernel)."""
    x = as_finite_scalar(value, name)
    if not _in_range(key, x):
        raise ValueError(f"{name} must be in {_range_text(key)} (no aircraft is outside); "
                         f"got {x!r}")
    return x


def check_fields(obj, keys):
    """Store each numeric field `keys` of the frozen `obj` as a plausible float, or raise.

    The one check of a value class's numbers, made when it is built.
    """
    for key in keys:
        object.__setattr__(obj, key, _plausible(getattr(obj, key), key, key))


def replaced_fields(obj, changes, keys):
    """A copy of the frozen dataclass `obj` with `changes`, checked as its ``__post_init__`` would.

    For a value class whose ``__post_init__`` checks each numeric field
    `keys` on its own (:func:`check_fields`) and nothing across fields:
    only the changed fields are checked (the others stand), in the order
    of `keys`, so a value is refused with the message the full check gives.
    Changes of other names (``sources``, a name that is no field) take
    ``dataclasses.replace``: every check, or its TypeError.
    """
    if not changes.keys() <= set(keys):
        return dataclasses.replace(obj, **changes)
    new = object.__new__(type(obj))
    new.__dict__.update(obj.__dict__, **changes)
    check_fields(new, [key for key in keys if key in changes])
    return new


def check_text(text, name):
    """Refuse a `text` that is not a str a UTF-8 file can hold (no lone surrogates)."""
    as_instance(text, name, str, "a string")
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as exc:
        raise ValueError(f"{name} must be text that UTF-8 can encode; got {text!r}") from exc
