"""The columns of a record: signal names, units to SI, header units, the time's uniform steps.

Shared by the readers of files (:func:`unsteady_ss.read_flight_data`) and
of frames (:meth:`unsteady_ss.FlightData.from_dataframe`), so that one
column, unit or time is checked one way whatever it comes from.
"""

from __future__ import annotations

import re
from collections.abc import Mapping

import numpy as np

from .._defaults import UNIFORM_SPACING_RTOL
from .._units import SIGNAL_UNITS, UNIT_DIMENSIONS
from .._validation import as_choice, as_instance, as_names, float_resolution

__all__ = ["HEADER_UNIT_ALIASES", "SIGNAL_DIMENSIONS", "check_dimension", "check_header_units",
           "checked_mapping", "checked_time", "header_unit", "unit_factors"]

#: Spellings of units in header names (``"AOA [degrees]"``, ``"TIME_MSEC"``),
#: lower case, to their keys of :data:`SIGNAL_UNITS`; ``"dps"``: degrees per
#: second. The one table of the bracketed, parenthesised and suffix forms.
HEADER_UNIT_ALIASES = {
    "sec": "s", "secs": "s", "second": "s", "seconds": "s",
    "msec": "ms", "msecs": "ms", "millisec": "ms", "millisecond": "ms", "milliseconds": "ms",
    "usec": "us", "usecs": "us", "microsec": "us", "microsecond": "us", "microseconds": "us",
    "\u00b5s": "us", "\u03bcs": "us", "mins": "min", "minute": "min", "minutes": "min",
    "hr": "h", "hrs": "h", "hour": "h", "hours": "h",
    "degrees": "deg", "degree": "deg", "radians": "rad", "dps": "deg/s",
    "deg/sec": "deg/s", "rad/sec": "rad/s", "ft/sec": "ft/s", "kts": "kt", "knots": "kt",
    "m/s2": "m/s^2", "ft/s2": "ft/s^2", "m/sec^2": "m/s^2", "ft/sec^2": "ft/s^2",
    "\u00b0": "deg", "\u00b0/s": "deg/s", "fps": "ft/s", "ktas": "kt", "kias": "kt",
    "kcas": "kt", "keas": "kt", "deg_s": "deg/s", "deg_sec": "deg/s", "rad_s": "rad/s",
    "rad_sec": "rad/s",
}

#: A header name's suffix naming an angle or rate unit, on every column.
_ANGLE_SUFFIX = re.compile(r"_((?:deg|rad)_s(?:ec)?|deg|dps|rad)$")

#: A header name's suffix naming a unit of time (``_s``, ``_msec``,
#: ``_minutes``: the time units of :data:`HEADER_UNIT_ALIASES` and
#: :data:`SIGNAL_UNITS`), on the time column.
_TIME_SUFFIX = re.compile(r"_({})$".format("|".join(sorted(
    (w for w, u in [*HEADER_UNIT_ALIASES.items(), *((u, u) for u in SIGNAL_UNITS)]
     if UNIT_DIMENSIONS.get(u) == "time" and w.isascii() and w.isalpha()),
    key=len, reverse=True))))

#: The dimension of each signal the longitudinal models output, as their
#: documentation gives the units (``unsteady_ss.longitudinal_model``: ``u``
#: [m/s], ``alpha``, ``theta`` [rad], ``q`` [rad/s], ``a_x``, ``a_z``
#: [m/s^2], ``n_z`` [g], input ``elevator`` [rad]); a unit of another
#: dimension is refused for them. ``n_z`` is a load factor already in g:
#: it takes no unit (or ``"-"``), never ``"g"``. Other signals take any unit.
SIGNAL_DIMENSIONS = {
    "u": "speed", "alpha": "angle", "theta": "angle", "q": "angular rate",
    "a_x": "acceleration", "a_z": "acceleration", "n_z": "dimensionless",
    "elevator": "angle",
}


def checked_mapping(columns, inputs, time):
    """Checked `columns`, `inputs` and `time`."""
    as_instance(columns, "columns", Mapping, "a nonempty dict {file column: model signal name}",
                nonempty=True)
    signals = list(as_names(columns.values(), "columns (its signal names)"))
    if not isinstance(time, str) or time not in signals:
        raise ValueError(f"columns must map one column to the time signal {time!r}; "
                         f"got signals {signals}")
    inputs = as_names(inputs, "inputs (signals read by columns, not the time)",
                      choices=[k for k in signals if k != time])
    if not inputs:
        raise ValueError("inputs must list at least one signal name (a value of columns) that "
                         "is a model input; got an empty list")
    if len(signals) - len(inputs) < 2:
        raise ValueError("columns must map at least one measured output (a signal not in inputs)")
    return dict(columns), inputs, time


def unit_factors(columns, units, time):
    """``{file column: SI factor}``."""
    units = {} if units is None else as_instance(units, "units", Mapping,
                                                  "a dict {file column: unit}")
    factors = dict.fromkeys(columns, 1.0)
    for col, unit in units.items():
        if col not in columns:
            raise ValueError(f"units names the column {col!r}, which columns does not read")
        as_choice(unit, f"units[{col!r}] (a unit)", tuple(SIGNAL_UNITS))
        check_dimension(col, columns[col], unit, "time" if columns[col] == time else None)
        factors[col] = SIGNAL_UNITS[unit]
    return factors


def check_dimension(column, signal, unit, wanted=None):
    """ValueError when `unit` does not measure what the signal is (`wanted`, SIGNAL_DIMENSIONS)."""
    wanted = wanted or SIGNAL_DIMENSIONS.get(signal)
    if wanted is None or UNIT_DIMENSIONS[unit] == wanted:
        return
    if signal == "n_z":
        raise ValueError(f"units[{column!r}] = {unit!r}: n_z is a load factor in g already "
                         "(n_z = -a_z/g); give it no unit, or map the column to 'a_z' with "
                         "'g' and the accelerometer's sign")
    fits = [u for u, d in UNIT_DIMENSIONS.items() if d == wanted]
    raise ValueError(f"units[{column!r}] = {unit!r} is a unit of {UNIT_DIMENSIONS[unit]}, not "
                     f"of {wanted} as the signal {signal!r} needs; choose from {fits}")


def header_unit(column, is_time):
    """The unit a header name declares: ``"AOA [deg]"``, ``"q (deg/s)"``, ``"DE_DEG"``.

    Parameters
    ----------
    column : str
        A header name.
    is_time : bool
        Whether the column is the time: suffixes of time units
        (``"TIME_MSEC"``) are read on it only.

    Returns
    -------
    (str, bool) or None
        The unit (a key of :data:`SIGNAL_UNITS`; for a bracketed word that
        is none, the word as written) and whether it is bracketed
        (explicit) rather than a ``_deg``-style suffix; None if the name
        declares none.
    """
    match = re.search(r"[\[(]\s*([^\[\]()]+?)\s*[\])]\s*$", column)
    if match:
        unit = re.sub(r"\s+", "", match.group(1).lower()).rstrip(".")  # "deg / s", "deg."
        unit = HEADER_UNIT_ALIASES.get(unit, unit)
        return (unit if unit in SIGNAL_UNITS else match.group(1)), True
    match = _ANGLE_SUFFIX.search(column.lower()) or (
        _TIME_SUFFIX.search(column.lower()) if is_time else None)
    if match:
        return HEADER_UNIT_ALIASES.get(match.group(1), match.group(1)), False
    return None


def check_header_units(columns, units, time):
    """Refuse a column whose header declares a unit that `units` does not convert.

    A ``_deg``-style suffix yields to an explicit `units` entry; a bracketed
    unit must agree with it (the same SI factor). A column of g mapped to a
    load factor (``n_z``, in g already) takes no unit or ``"-"``. The time
    column's header, if it declares anything, must declare a unit of time,
    or `units` must give one; other columns' bracketed words that are no
    unit (``"alpha (vane 1)"``) are names.
    """
    for col, signal in columns.items():
        if (declared := header_unit(col, signal == time)) is None:
            continue
        unit, explicit = declared
        given = units.get(col)
        if signal == time and given is None and UNIT_DIMENSIONS.get(unit) != "time":
            fits = [u for u, d in UNIT_DIMENSIONS.items() if d == "time"]
            raise ValueError(f"time column {col!r}: its header says {unit!r}, which is no unit "
                             f"of time the reader knows; give the column its unit of time in "
                             f"units ({{{col!r}: unit}}, unit one of {fits})")
        if unit not in SIGNAL_UNITS:  # a word of the name, or one units= has given a unit
            continue
        factor = SIGNAL_UNITS["-" if given is None else given]
        if factor == SIGNAL_UNITS[unit] or (given is not None and not explicit):
            continue
        if unit == "g" and SIGNAL_DIMENSIONS.get(signal) == "dimensionless" and factor == 1.0:
            continue  # a load factor in g, as n_z is
        if given is None:
            raise ValueError(f"column {col!r}: its header says {unit!r}, but units gives it no "
                             f"unit, so it would be read as SI; give units={{{col!r}: {unit!r}}} "
                             "(or the column's true unit)")
        raise ValueError(f"units[{col!r}] = {given!r} contradicts the column's header, which "
                         f"says {unit!r}")


def checked_time(t, column, places, resolution):
    """The time, strictly increasing and uniform (to `resolution` [s], > 0, if given), or raise.

    `places` names each sample in messages (``"line 12"`` of a file,
    ``"sample 3"`` of a MAT variable, ``"row 3"`` of a frame).

    Both tolerances take the float64 resolution of the stamps besides
    (:func:`~unsteady_ss._validation.float_resolution`: 2.4e-7 s steps at
    1.7e9 s, Unix time), as FlightData does.
    """
    h = np.diff(t)
    if np.any(h <= 0):
        k = int(np.argmax(h <= 0))
        raise ValueError(f"time column {column!r} must increase: {places[k + 1]} has "
                         f"{t[k + 1]!r} after {t[k]!r}")
    mean = float(h.mean())
    if (floor := float_resolution(t)) > mean / 2:
        raise ValueError(f"time column {column!r}: float64 holds its stamps (up to "
                         f"{float(np.max(np.abs(t))):g} s) to {floor:g} s only, more than half "
                         f"the sample interval ({mean:g} s); subtract a start time from the "
                         "column")
    if resolution is not None and resolution > mean / 2:  # the relative tolerance is far below
        raise ValueError(f"time_resolution {resolution:g} s is more than half the sample "
                         f"interval of time column {column!r} ({mean:g} s): it would hide a "
                         "missing sample")
    tol = (UNIFORM_SPACING_RTOL * mean if resolution is None else resolution) + floor
    what = (f"{UNIFORM_SPACING_RTOL:g} of the mean spacing" if resolution is None
            else f"time_resolution {resolution:g} s")
    off = np.abs(h - mean) > tol
    if np.any(off):
        k = int(np.argmax(off))
        raise ValueError(f"time column {column!r} must be uniformly spaced (to {what}; mean "
                         f"spacing {mean:g} s): the step to {places[k + 1]} is {h[k]:g} s "
                         "(a gap or a jitter in the record?)")
    if resolution is None:
        return t
    # the stamps as rounded in the file: t0 + k (t_end - t0) / (N - 1), within two
    # float64 resolutions of the exact grid for Unix time too (t_end - t0 is exact)
    uniform = t[0] + np.arange(t.size) * ((t[-1] - t[0]) / (t.size - 1))
    off = np.abs(uniform - t) > tol
    if np.any(off):
        k = int(np.argmax(off))
        raise ValueError(f"time column {column!r}: the stamp {t[k]!r} at {places[k]} is "
                         f"{abs(uniform[k] - t[k]):g} s from its uniform time {uniform[k]:g} s, "
                         f"more than time_resolution {resolution:g} s (a missing sample?)")
    return uniform
