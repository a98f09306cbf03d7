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

__all__ = ["GAPS", "GAP_REPAIR", "GAP_STEPS", "HEADER_UNIT_ALIASES", "MIN_PIECE_SAMPLES",
           "SIGNAL_DIMENSIONS", "SUFFIX_UNITS", "check_dimension", "checked_mapping",
           "checked_time", "column_factors", "given_units", "header_unit", "time_pieces"]

#: What the readers do with a record's gaps (a NaN or missing marker, a missing stamp):
#: ``"refuse"`` it, or ``"split"`` the record at them into gap-free pieces.
GAPS = ("refuse", "split")

#: How a record with NaN or a gap is made one the estimators take (the readers' messages).
GAP_REPAIR = ("NaN and gaps must be repaired before estimation: interpolate over them, or read "
              "the record with gaps='split', cut at them into manoeuvres estimated together")

#: With ``gaps="split"``, a step of the time of this many median steps or more is a gap
#: (missing stamps; 2 steps and more nominally); a shorter step off the interval is a jitter,
#: refused as without.
GAP_STEPS = 1.5

#: With ``gaps="split"``, the fewest samples of a piece kept: shorter ones (a sensor
#: flickering between dropouts) carry little beyond their own initial state, and are
#: dropped with a warning. Above FlightData's 3.
MIN_PIECE_SAMPLES = 10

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

#: Spellings of units in header-name suffixes (``"Q_DEG_S"``, ``"V_KT"``,
#: ``"NZ_G"``), lower case, to their keys of :data:`SIGNAL_UNITS`: the words
#: read as a suffix on every column. Time units (``_ms``, ``_min``, ``_h``)
#: are not among them: elsewhere they may mean m/s, a minimum or a height.
SUFFIX_UNITS = {
    "deg": "deg", "rad": "rad", "deg_s": "deg/s", "deg_sec": "deg/s", "dps": "deg/s",
    "rad_s": "rad/s", "rad_sec": "rad/s", "deg_per_s": "deg/s", "deg_per_sec": "deg/s",
    "rad_per_s": "rad/s", "rad_per_sec": "rad/s", "kt": "kt", "kts": "kt", "knots": "kt",
    "ktas": "kt", "kias": "kt", "kcas": "kt", "keas": "kt", "ft": "ft", "fps": "ft/s",
    "ft_s": "ft/s", "ft_sec": "ft/s", "ft_s2": "ft/s^2", "m_s2": "m/s^2", "g": "g",
}

#: A header name's suffix naming a unit of :data:`SUFFIX_UNITS`, on every column.
_SUFFIX = re.compile(r"_({})$".format("|".join(sorted(SUFFIX_UNITS, key=len, reverse=True))))

#: A header name's suffix that spells an angle or an angular rate in a way
#: :data:`SUFFIX_UNITS` does not (``"Q_DEGPS"``, ``"AOA_DEGREES"``,
#: ``"Q_RADS"``): a known spelling is read (``degrees``), another is an
#: ambiguous unit (refused unless `units` names it, whatever the signal),
#: never a name read in SI.
_ANGLE_SUFFIX = re.compile(r"_((?:deg|rad)(?:rees?|ians?)?(?:_?(?:p|per)_?(?:s|sec|second)|s)?)$")

#: A header name's suffix naming a unit of time (``_s``, ``_msec``,
#: ``_minutes``: the time units of :data:`HEADER_UNIT_ALIASES` and
#: :data:`SIGNAL_UNITS`), on the time column.
_TIME_SUFFIX = re.compile(r"_({})$".format("|".join(sorted(
    (w for w, u in [*HEADER_UNIT_ALIASES.items(), *((u, u) for u in SIGNAL_UNITS)]
     if UNIT_DIMENSIONS.get(u) == "time" and w.isascii() and w.isalpha()),
    key=len, reverse=True))))

#: The dimension of each signal the longitudinal models output, as their
#: documentation gives the units (``unsteady_ss.longitudinal_model``), of
#: the inputs ``elevator``, ``aileron``, ``rudder`` [rad], and of the
#: kinematic channels of a flight-path reconstruction (``V``, ``v``, ``w``
#: [m/s], ``beta``, ``phi``, ``psi`` [rad], ``h`` [m], ``p``, ``r`` [rad/s],
#: ``pdot``, ``qdot``, ``rdot`` [rad/s^2], ``a_y`` [m/s^2]); a unit of another dimension is refused
#: for them, and a header's unit is applied to them only if it measures
#: what they are. Other signals take any unit.
#:
#: **Records of the models' signals.** The signs and units of the models'
#: outputs are stated once, in ``unsteady_ss.OUTPUT_UNITS`` (``n_z`` the
#: load factor in g, positive up; ``a_z`` the specific force in m/s^2,
#: positive down; both perturbations from trim). How a record maps onto
#: them: ``n_z`` is dimensionless (it takes no unit, or ``"-"``; a header
#: ``"[g]"`` on it is read as the g it already is, never multiplied by
#: 9.80665); an accelerometer that reads positive down in g is ``a_z``
#: with ``units`` (or a header) ``"g"``; a record of the total load factor
#: (1 g in level flight) is ``n_z`` with the trim ``{"n_z": 1.0}``
#: (``FlightData(..., trim=...)``), and what the instruments read at trim
#: is ``unsteady_ss.LongitudinalModel.trim_outputs``.
SIGNAL_DIMENSIONS = {
    "u": "speed", "alpha": "angle", "theta": "angle", "q": "angular rate",
    "a_x": "acceleration", "a_z": "acceleration", "n_z": "dimensionless",
    "CL_w": "dimensionless", "CL_t": "dimensionless", "eps": "angle",
    "elevator": "angle", "aileron": "angle", "rudder": "angle",
    "V": "speed", "v": "speed", "w": "speed", "beta": "angle", "phi": "angle", "psi": "angle",
    "h": "length", "p": "angular rate", "r": "angular rate", "a_y": "acceleration",
    "pdot": "angular acceleration", "qdot": "angular acceleration",
    "rdot": "angular acceleration",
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
                      choices=[k for k in signals if k != time], nonempty=True)
    if len(signals) - len(inputs) < 2:
        raise ValueError("columns must map at least one measured output (a signal not in inputs)")
    return dict(columns), inputs, time


def given_units(columns, units, time):
    """``{file column: unit}`` of `units`, each a known unit of the signal's dimension."""
    units = {} if units is None else as_instance(units, "units", Mapping,
                                                  "a dict {file column: unit}")
    for col, unit in units.items():
        if col not in columns:
            raise ValueError(f"units names the column {col!r}, which columns does not read")
        as_choice(unit, f"units[{col!r}] (a unit)", tuple(SIGNAL_UNITS))
        check_dimension(col, columns[col], unit, "time" if columns[col] == time else None)
    return dict(units)


def check_dimension(column, signal, unit, wanted=None):
    """ValueError when `unit` does not measure what the signal is (`wanted`, SIGNAL_DIMENSIONS)."""
    wanted = wanted or SIGNAL_DIMENSIONS.get(signal)
    if wanted is None or UNIT_DIMENSIONS[unit] == wanted:
        return
    if signal == "n_z":
        raise ValueError(f"units[{column!r}] = {unit!r}: n_z is a load factor in g already "
                         "(n_z = -a_z/g); give it no unit, or map the column to 'a_z' with "
                         "'g' and the accelerometer's sign")
    raise ValueError(f"units[{column!r}] = {unit!r} is a unit of {UNIT_DIMENSIONS[unit]}, not "
                     f"of {wanted} as the signal {signal!r} needs; choose from {_fits(wanted)}")


def _fits(dimension):
    """The units of `dimension`."""
    return [u for u, d in UNIT_DIMENSIONS.items() if d == dimension]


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
    name = column.lower()
    if is_time and (match := _TIME_SUFFIX.search(name)):
        return HEADER_UNIT_ALIASES.get(match.group(1), match.group(1)), False
    if match := _SUFFIX.search(name):
        return SUFFIX_UNITS[match.group(1)], False
    if match := _ANGLE_SUFFIX.search(name):  # a unit, if not one the reader knows
        unit = HEADER_UNIT_ALIASES.get(match.group(1), match.group(1))
        return (unit if unit in SIGNAL_UNITS else match.group(1)), False
    return None


def column_factors(columns, units, time, header=True, named=None):
    """``{file column: SI factor}``: of the unit a header declares, else of `units`, else 1.

    `units` is :func:`given_units`' (checked). With `header`, each str
    column's header is read (:func:`header_unit`; or the text `named` gives
    it, ``"Q [deg/s]"`` of a units row) and resolved by
    :func:`_header_factor`: the unit it declares is applied, and `units`
    must agree with it; without (columns by index), `units` alone.
    """
    factors, named = {}, named or {}
    for col, signal in columns.items():
        text = named.get(col, col)
        declared = header_unit(text, signal == time) if header and isinstance(col, str) else None
        given = units.get(col)
        if declared is None:
            factors[col] = SIGNAL_UNITS["-" if given is None else given]
        else:
            factors[col] = _header_factor(col, signal, declared, given,
                                          "time" if signal == time else None,
                                          "units row" if col in named else "header")
    return factors


def _header_factor(col, signal, declared, given, wanted, source="header"):
    """The SI factor of a column whose header declares `declared` (``(unit, explicit)``).

    `source` names where the unit is written in the messages (``"units row"``).

    A known unit of the signal's dimension (`wanted`, else
    :data:`SIGNAL_DIMENSIONS`) is applied, and a `given` unit must have
    its factor; ``"g"`` on a load factor (``n_z``, in g) is 1. A bracketed
    unit of another dimension is refused, unless `given` has its factor (a
    loose header, ``"Q [deg]"`` for deg/s). A suffix of another dimension
    (``"Q_DEG"`` for a rate), any suffix on a signal of no known
    dimension, and a bracketed word that is no unit on a signal of a known
    dimension (or the time) are ambiguous: `given` decides, else refused.
    """
    unit, explicit = declared
    wanted = wanted or SIGNAL_DIMENSIONS.get(signal)
    what = f"its {source} says {unit!r}" if explicit else f"its suffix says {unit!r}"
    known = unit in SIGNAL_UNITS  # else a word the reader does not know (bracketed, or a suffix
    # spelling an angle: a unit, ambiguous whatever the signal)
    if not known and (given is not None or (wanted is None and explicit)):
        # given: its unit; none: a word of the name ("alpha (vane 1)"), the signal's units the user's
        return 1.0 if given is None else SIGNAL_UNITS[given]
    if known:
        load_factor = unit == "g" and wanted == "dimensionless"
        factor = 1.0 if load_factor else SIGNAL_UNITS[unit]
        fits = load_factor or wanted == UNIT_DIMENSIONS[unit] or (wanted is None and explicit)
        if given is not None and (fits or explicit) and SIGNAL_UNITS[given] != factor:
            raise ValueError(f"units[{col!r}] = {given!r} contradicts the column's {source}, "
                             f"which says {unit!r}")
        if fits or given is not None:  # a loose header or an ambiguous suffix: given its unit
            return factor if fits else SIGNAL_UNITS[given]
    if wanted == "time":
        raise ValueError(f"time column {col!r}: its {source} says {unit!r}, which is no unit of "
                         f"time{'' if known else ' the reader knows'}; give the column its unit "
                         f"of time in units ({{{col!r}: unit}}, unit one of {_fits('time')})")
    if not known:
        choices = _fits(wanted) if wanted else _fits("angle") + _fits("angular rate")
        raise ValueError(f"column {col!r}: {what}, which is no unit the reader knows, so the "
                         f"column's unit is ambiguous; give it in units ({{{col!r}: unit}}, unit "
                         f"one of {choices})")
    if wanted is None:
        raise ValueError(f"column {col!r}: {what}, but the signal {signal!r} has no dimension "
                         f"the reader knows, so a suffix is ambiguous; give its unit in units "
                         f"({{{col!r}: {unit!r}}}, or the column's true unit)")
    if signal == "n_z":
        raise ValueError(f"column {col!r}: {what}, a unit of {UNIT_DIMENSIONS[unit]}, but n_z "
                         "is a load factor in g (n_z = -a_z/g); map the column to 'a_z' (with "
                         "the accelerometer's sign), or give it in g")
    if explicit:
        raise ValueError(f"column {col!r}: {what}, a unit of {UNIT_DIMENSIONS[unit]}, not of "
                         f"{wanted} as the signal {signal!r} needs; if the header is loose, give "
                         f"the column's unit in units ({{{col!r}: unit}}, unit one of "
                         f"{_fits(wanted)}, of the same factor)")
    raise ValueError(f"column {col!r}: {what}, a unit of {UNIT_DIMENSIONS[unit]}, but the signal "
                     f"{signal!r} is of {wanted}, so the suffix is ambiguous; give the column's "
                     f"unit in units ({{{col!r}: unit}}, unit one of {_fits(wanted)})")


def _tolerance(mean, floor, resolution):
    """The largest deviation [s] of a step (and a stamp) from uniform, and what the messages
    call it: `resolution` if given, else a share of the `mean` step, plus the float64 `floor`."""
    if resolution is None:
        return UNIFORM_SPACING_RTOL * mean + floor, f"{UNIFORM_SPACING_RTOL:g} of the mean spacing"
    return resolution + floor, f"time_resolution {resolution:g} s"


def checked_time(t, column, places, resolution):
    """The time, strictly increasing and uniform (to `resolution` [s], > 0, if given), or raise.

    `column` says what the time is in messages (``"time column 't' of
    run.csv"``; ``"time column 't'"`` of a frame); `places` names each
    sample (``"line 12"`` of a file, ``"sample 3"`` of a MAT variable,
    ``"row 3"`` of a frame). The times are finite (checked by the caller).

    Both tolerances take the float64 resolution of the stamps besides
    (:func:`~unsteady_ss._validation.float_resolution`: 2.4e-7 s steps at
    1.7e9 s, Unix time), as FlightData does.
    """
    h = _steps(t, column, places.__getitem__)
    return _uniform(t, column, places.__getitem__, resolution, h, np.ones(h.size, bool),
                    [0, t.size], "a gap or a jitter in the record? gaps='split' cuts it at "
                    "missing stamps")[0]


def time_pieces(t, rows, column, places, resolution):
    """``[(start, stop)]`` of the gap-free stretches of `t` and their times, on one interval.

    `t` holds the finite stamps of the rows `rows` (indices into `places`,
    increasing) of a record. A stretch ends where a row is missing or the
    step is :data:`GAP_STEPS` times the median step or more (a missing
    stamp); every other step must be the record's interval, the mean of
    these steps, to the tolerance of :func:`checked_time`, which refuses
    as it does. With `resolution`, the times of every stretch are its first
    stamp plus multiples of that interval, each stamp within `resolution`.
    The stretches index `t`.
    """
    def place(k):  # the name of stamp k
        return places[rows[k]]

    h = _steps(t, column, place)
    regular = np.diff(rows) == 1
    if regular.any():
        regular &= h < GAP_STEPS * np.median(h[regular])
    bounds = [0, *(np.flatnonzero(~regular) + 1), t.size]
    if not regular.any():  # single stamps, each too short to be a piece: no interval to check
        return [((a, b), t[a:b]) for a, b in zip(bounds, bounds[1:])]
    times = _uniform(t, column, place, resolution, h, regular, bounds,
                     "a jitter in the record? a step shorter than the interval, or one of "
                     f"less than {GAP_STEPS:g} of them, is no gap")
    return [((a, b), times_ab) for a, b, times_ab in zip(bounds, bounds[1:], times)]


def _steps(t, column, place):
    """The steps of `t`, finite and > 0, or ValueError naming (``place(k)``) the first that is not."""
    with np.errstate(over="ignore", invalid="ignore"):
        h = np.diff(t)
    if not np.isfinite(h).all():  # steps beyond float64: from -1.7e308 to 1.7e308
        k = int(np.argmin(np.isfinite(h)))
        raise ValueError(f"{column}: the step to {place(k + 1)} is beyond float64's range")
    if np.any(h <= 0):
        k = int(np.argmax(h <= 0))
        raise ValueError(f"{column} must increase: {place(k + 1)} has "
                         f"{float(t[k + 1])!r} after {float(t[k])!r}")
    return h


def _uniform(t, column, place, resolution, h, regular, bounds, hint):
    """The times of each stretch ``t[a:b]`` of `bounds`, whose `regular` steps `h` must be one
    interval (their mean) to the tolerance; with `resolution`, t[a] plus multiples of it.
    `hint` ends the message of a step off the interval."""
    mean = float(h[regular].mean())
    if (floor := float_resolution(t)) > mean / 2:
        raise ValueError(f"{column}: float64 holds its stamps (up to "
                         f"{float(np.max(np.abs(t))):g} s) to {floor:g} s only, more than half "
                         f"the sample interval ({mean:g} s); subtract a start time from the "
                         "column")
    if resolution is not None and resolution > mean / 2:  # the relative tolerance is far below
        raise ValueError(f"time_resolution {resolution:g} s is more than half the sample "
                         f"interval of {column} ({mean:g} s): it would hide a "
                         "missing sample")
    tol, what = _tolerance(mean, floor, resolution)
    off = regular & (np.abs(h - mean) > tol)
    if np.any(off):
        k = int(np.argmax(off))
        raise ValueError(f"{column} must be uniformly spaced (to {what}; mean "
                         f"spacing {mean:g} s): the step to {place(k + 1)} is {h[k]:g} s "
                         f"({hint})")
    pieces = list(zip(bounds, bounds[1:]))
    if resolution is None:
        return [t[a:b] for a, b in pieces]
    # the stamps as rounded in the file: t0 + k (t_end - t0) / (N - 1), of several stretches
    # their spans and steps summed; within two float64 resolutions of the exact grid for
    # Unix time too (t_end - t0 is exact)
    step = sum(float(t[b - 1] - t[a]) for a, b in pieces) / sum(b - a - 1 for a, b in pieces)
    uniform = np.concatenate([t[a] + np.arange(b - a) * step for a, b in pieces])
    off = np.abs(uniform - t) > tol
    if np.any(off):
        k = int(np.argmax(off))
        raise ValueError(f"{column}: the stamp {float(t[k])!r} at {place(k)} is "
                         f"{abs(uniform[k] - t[k]):g} s from its uniform time {uniform[k]:g} s, "
                         f"more than time_resolution {resolution:g} s (a missing sample?)")
    return [uniform[a:b] for a, b in pieces]
