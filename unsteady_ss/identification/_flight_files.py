"""Reading flight-test records: CSV and whitespace-separated ASCII files.

:func:`read_flight_data` maps a file's columns to the model's signal names,
converts their units to SI (:data:`unsteady_ss._units.SIGNAL_UNITS`: deg,
deg/s, ft, ft/s, kt, g, ...), checks the record (numbers throughout, no NaN,
every row complete, at least three samples, uniform sampling) and returns a
:class:`~unsteady_ss.FlightData`. Every error
names the column (and the line) at fault.

Units
-----
A column in g mapped to the models' ``n_z``, itself in g, takes no unit; to
``a_z`` [m/s^2, positive down] it takes ``"g"`` and the accelerometer's
sign. A unit of the wrong dimension for a model signal of
:data:`SIGNAL_DIMENSIONS` (``"deg"`` for ``q``, ``"g"`` for ``n_z``) is
refused. A unit that a header name declares (``"AOA [deg]"``, ``"AOA
(deg)"``, ``"AOA_DEG"``, ``"delay [ms]"``; spellings of
:data:`HEADER_UNIT_ALIASES`) must be given in ``units`` unless it is SI: a
bracketed one must agree with the unit given, a ``_DEG``-style suffix
yields to it.

The time column is in seconds, or converted from the unit of time that
``units`` gives it (``"ms"``, ``"us"``, ``"min"``, ``"h"``): a header
``"TIME_MSEC"``, ``"Time [millisec]"``, ``"time_us"``, ``"t (min)"`` needs
``units={column: "ms"}`` (or ``"us"``, ``"min"``) as any other header
unit, and a time header in a word that is no unit of time (``"Time
[ticks]"``, ``"time (UTC)"``) is refused unless ``units`` gives the
column's unit. Suffixes of time units (``_ms``, ``_min``, ``_h``) are read
on the time column only: elsewhere they may mean m/s, a minimum or a
height; bracketed ones are read on every column.
"""

from __future__ import annotations

import csv
import operator
import re
from collections.abc import Mapping

import numpy as np

from .._defaults import UNIFORM_SPACING_RTOL
from .._units import SIGNAL_UNITS, UNIT_DIMENSIONS
from .._validation import (
    as_choice,
    as_flag,
    as_instance,
    as_names,
    as_path,
    as_positive_scalar,
    float_resolution,
)
from ._flight_data import FlightData

__all__ = ["DELIMITERS", "HEADER_UNIT_ALIASES", "SIGNAL_DIMENSIONS", "read_flight_data"]

#: Field separators: a character, or "whitespace" (any run of blanks and tabs).
DELIMITERS = (",", ";", "\t", "whitespace")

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


def read_flight_data(path, columns, *, inputs, units=None, time="time", delimiter=None,
                     header=True, time_resolution=None, initial_state=None, input_delays=None):
    """Read one manoeuvre from a CSV or whitespace-separated ASCII file.

    Parameters
    ----------
    path : path-like
        The file. Lines starting with ``#`` and blank lines are skipped.
    columns : dict
        ``{file column: model signal name}`` for every column to read; the
        file column is its header name (an int, its 0-based index, when
        ``header=False``). One of them maps to `time`.
    inputs : sequence of str
        The signal names (values of `columns`) that are model inputs; the
        others (but `time`) are measured outputs.
    units : dict, optional
        ``{file column: unit}``, a unit of
        :data:`unsteady_ss._units.SIGNAL_UNITS` (``"deg"``, ``"deg/s"``,
        ``"ft"``, ``"ft/s"``, ``"kt"``, ``"g"``, ``"rad"``, ``"m/s"``,
        ``"m/s^2"``, ``"ms"``, ``"us"``, ``"min"``, ``"h"``, ...); converted
        to SI (rad, rad/s, m, m/s, m/s^2, s). Columns not named are SI
        already. A unit of the wrong dimension for the model signal, or a
        header's unit (``"AOA [deg]"``, ``"TIME_MSEC"``) left out, is
        refused (the module's notes on units: load factors in g, header
        names, the time column).
    time : str
        The signal name of the time column (default ``"time"``): in s, or
        in the unit of time `units` gives it (a header in a word that is
        no unit of time, ``"Time [ticks]"``, needs one).
    delimiter : {",", ";", "\\t", "whitespace"}, optional
        Field separator; default ``","`` for a ``.csv`` file, else
        ``"whitespace"``.
    header : bool
        Whether the first line read names the columns (default True).
    time_resolution : float, optional
        The resolution [s] of the time stamps as written (e.g. 0.001 for
        three decimals of a 30 Hz record), at most half the sample interval:
        every step may then differ from the mean step by up to this, and the
        time is taken as uniform, ``t0 + k (t_end - t0) / (N - 1)``, provided
        every stamp lies within this of its uniform time (a missing sample is
        refused). Default: the steps must agree to 1e-9 relative. Both
        allow the float64 resolution of the stamps besides, so that Unix
        time stamps (1.7e9 s, held to 2.4e-7 s) are uniform; times may be
        negative (before a trigger). In s, after conversion by `units`.
    initial_state, input_delays : optional
        Passed to :class:`~unsteady_ss.FlightData`.

    Returns
    -------
    FlightData
        The signals by their model names, in SI units; the outputs are the
        signals read that are neither `time` nor `inputs`.

    Raises
    ------
    ValueError
        For a file that cannot be read; naming the line, one that csv
        cannot split (an unclosed quote, a field over csv's size limit);
        naming the column (and line): a
        column the file lacks or names twice, an unknown unit or one of the
        wrong dimension, a unit in a header name not converted (or a time
        header in a word that is no unit of time), a field
        that is not a number, a NaN or empty field, a row of another
        length, fewer than three samples, time not uniformly spaced; or an
        input not among the signals read.
    TypeError
        For arguments of the wrong type.

    See Also
    --------
    FlightData : the record returned (and its lossless JSON file).
    output_error : estimates a model's parameters from the manoeuvres read.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import unsteady_ss as us
    >>> folder = tempfile.TemporaryDirectory()
    >>> path = pathlib.Path(folder.name) / "run.csv"
    >>> _ = path.write_text("t,AOA [deg],DE [deg]\\n0.00,1.0,0.0\\n0.05,1.2,1.0\\n0.10,1.5,1.0\\n")
    >>> data = us.read_flight_data(
    ...     path, {"t": "time", "AOA [deg]": "alpha", "DE [deg]": "elevator"},
    ...     inputs=["elevator"], units={"AOA [deg]": "deg", "DE [deg]": "deg"})
    >>> data.dt, list(data.outputs), round(float(data.outputs["alpha"][1]), 6)  # 1.2 deg in rad
    (0.05, ['alpha'], 0.020944)
    >>> folder.cleanup()
    """
    path = as_path(path, "path")
    columns, inputs, time = _mapping(columns, inputs, time)
    factors = _factors(columns, units, time)
    if time_resolution is not None:  # its bound, half the sample interval, once the time is read
        time_resolution = as_positive_scalar(time_resolution, "time_resolution")
    delimiter = _delimiter(delimiter, path)
    plain = _plain_lines(path, delimiter, as_flag(header, "header"))  # None: read line by line
    names, rows = _rows(path, delimiter, header) if plain is None else plain[:2]
    index = _column_index(columns, names, header)
    if header:
        _check_header_units(columns, units or {}, time)
    table = None if plain is None else _plain_table(path, *plain[1:], delimiter, columns, index,
                                                    names)
    if table is None:  # the line-by-line path names the file, line and column at fault
        if plain is not None:
            names, rows = _rows(path, delimiter, header)
        table = _table(path, rows, columns, index, len(names) if header else None)
        if len(rows) < 3:
            raise ValueError(f"{path.name} has {len(rows)} samples; a manoeuvre needs at least 3")
        lines = [line for line, _ in rows]
    else:  # no blank or comment line among the rows: they are consecutive lines of the file
        lines = np.arange(plain[2], plain[2] + len(table))
    signals = {}
    for c, (col, signal) in enumerate(columns.items()):
        signals[signal] = table[:, c] * factors[col]
    time_col = next(col for col, s in columns.items() if s == time)
    signals[time] = _check_time(signals[time], time_col, lines, time_resolution)
    return FlightData(signals[time], {k: signals[k] for k in inputs},
                      {k: v for k, v in signals.items() if k != time and k not in inputs},
                      initial_state=initial_state, input_delays=input_delays)


#: The characters of rows numpy parses as the line-by-line path does:
#: printable ASCII and the tab but quotes, comments and digit separators.
_PLAIN = np.isin(np.arange(256), [c for c in [9, 10, *range(0x20, 0x7f)] if chr(c) not in '"#_'])


def _plain_lines(path, delimiter, header):
    """``(names, rows' bytes, first row's line number)`` of a file numpy may parse, else None.

    The rows (from the header, or the file's first line read, to the last
    line read) must be of :data:`_PLAIN` characters only, so without
    comment lines; anything else (a file that cannot be read included) is
    left to :func:`_rows`. The header is split as :func:`_rows` splits it.
    """
    try:  # universal newlines: the lines are those of _rows
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError):
        return None
    start, number = 0, 1
    while start < len(text):  # to the first line read
        stop = text.find("\n", start) % (len(text) + 1)  # -1: the end
        line = text[start:stop]
        if line.strip() and not line.lstrip().startswith("#"):
            break
        start, number = stop + 1, number + 1
    else:
        return None
    names = None
    if header:
        try:
            names = [f.strip() for f in (line.split() if delimiter == "whitespace"
                                         else _csv_splitter(path, delimiter)(number, line))]
        except ValueError:  # named by _rows
            return None
        if len(set(names)) < len(names):
            return None
        start, number = stop + 1, number + 1
    end = len(text)
    while end > start:  # trailing blank lines cut
        last = text.rfind("\n", start, end)
        if text[last + 1 if last >= 0 else start:end].strip():
            break
        end = max(last, start)
    data = text.encode("utf-8")  # the rows as a view of it, text dropped: one copy in memory
    start, end = len(text[:start].encode("utf-8")), len(data) - len(text[end:].encode("utf-8"))
    del text
    raw = np.frombuffer(data, np.uint8, end - start, start)
    return (names, raw, number) if _PLAIN[raw].all() else None


def _plain_table(path, raw, first, delimiter, columns, index, names):
    """The numbers of `columns` in the plain rows by numpy, or None for any fault.

    `raw` holds the rows' bytes, from line `first` of the file at `path`.

    Every line must hold as many fields as the header (the first line
    without one), more than the columns' largest index, be shorter than
    csv's field size limit, and every field read must be a finite number;
    a blank line, of one field or none, fails (the columns are three at
    least).
    """
    newline = np.append(np.flatnonzero(raw == 10), raw.size)  # where each line ends
    if delimiter == "whitespace":  # a field starts where a blank is followed by another
        filled = (raw != 32) & (raw != 9) & (raw != 10)
        marks, extra = np.flatnonzero(filled & ~np.concatenate(([False], filled[:-1]))), 0
    else:
        marks, extra = np.flatnonzero(raw == ord(delimiter)), 1
    counts = np.diff(np.searchsorted(marks, newline), prepend=0) + extra  # fields of each line
    width = len(names) if names is not None else int(counts[0])
    if (len(counts) < 3 or np.any(counts != width) or width <= max(index.values())
            or np.diff(newline, prepend=-1).max() > csv.field_size_limit()):
        return None
    del marks, newline
    try:  # from the file: numpy reads it in chunks, with universal newlines as _rows
        table = np.loadtxt(path, usecols=[index[c] for c in columns], ndmin=2,
                           delimiter=None if delimiter == "whitespace" else delimiter,
                           comments=None, skiprows=first - 1, max_rows=len(counts),
                           encoding="utf-8-sig")
    except (ValueError, OSError):
        return None
    return table if np.isfinite(table).all() else None


def _table(path, rows, columns, index, width):
    """The numbers of `columns` in every row; `width`: the header's fields (None: no header)."""
    header = width is not None
    width = width if header else len(rows[0][1]) if rows else 0
    table = np.empty((len(rows), len(columns)))
    for r, (line, fields) in enumerate(rows):
        if len(fields) != width or len(fields) <= max(index.values()):
            raise ValueError(f"{path.name} line {line} has {len(fields)} fields; the "
                             f"{'header has' if header else 'first row has'} {width} and the "
                             f"columns need {max(index.values()) + 1}")
        for c, col in enumerate(columns):
            table[r, c] = _number(fields[index[col]], col, line, path.name)
    return table


def _mapping(columns, inputs, time):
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


def _factors(columns, units, time):
    """``{file column: SI factor}``."""
    units = {} if units is None else as_instance(units, "units", Mapping,
                                                  "a dict {file column: unit}")
    factors = dict.fromkeys(columns, 1.0)
    for col, unit in units.items():
        if col not in columns:
            raise ValueError(f"units names the column {col!r}, which columns does not read")
        as_choice(unit, f"units[{col!r}] (a unit)", tuple(SIGNAL_UNITS))
        _check_dimension(col, columns[col], unit, "time" if columns[col] == time else None)
        factors[col] = SIGNAL_UNITS[unit]
    return factors


def _check_dimension(column, signal, unit, wanted=None):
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


def _header_unit(column, is_time):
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


def _check_header_units(columns, units, time):
    """Refuse a column whose header declares a unit that `units` does not convert.

    A ``_deg``-style suffix yields to an explicit `units` entry; a bracketed
    unit must agree with it (the same SI factor). A column of g mapped to a
    load factor (``n_z``, in g already) takes no unit or ``"-"``. The time
    column's header, if it declares anything, must declare a unit of time,
    or `units` must give one; other columns' bracketed words that are no
    unit (``"alpha (vane 1)"``) are names.
    """
    for col, signal in columns.items():
        if (declared := _header_unit(col, signal == time)) is None:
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


def _delimiter(delimiter, path):
    """The field separator (default by the file's suffix)."""
    if delimiter is None:
        return "," if path.suffix.lower() == ".csv" else "whitespace"
    return as_choice(delimiter, "delimiter", DELIMITERS)


def _rows(path, delimiter, header):
    """The header's names (None without) and the ``(line number, fields)`` of the data rows."""
    try:
        with open(path, encoding="utf-8-sig", newline="") as fh:  # a BOM is dropped
            text = [(n, line) for n, line in enumerate(fh, start=1)
                    if line.strip() and not line.lstrip().startswith("#")]
    except OSError as exc:
        raise ValueError(f"path {str(path)!r} cannot be read: {exc.strerror or exc}") from exc
    except UnicodeDecodeError as exc:
        raise ValueError(f"path {str(path)!r}: not UTF-8 text ({exc.reason} at byte "
                         f"{exc.start}); save the file as UTF-8") from exc
    split = ((lambda _, line: line.split()) if delimiter == "whitespace"
             else _csv_splitter(path, delimiter))
    rows = [(n, split(n, line)) for n, line in text]
    if not header:
        return None, rows
    if not rows:
        raise ValueError(f"{path.name} is empty: no header line")
    names = [f.strip() for f in rows[0][1]]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise ValueError(f"{path.name} line {rows[0][0]}: the header names the column "
                         f"{twice[0]!r} more than once; columns must have unique names")
    return names, rows[1:]


def _csv_splitter(path, delimiter):
    """``split(line number, line)``: the fields of one line, or ValueError naming the line.

    Each line is one row (a quote left open at its end is an error, not a
    field running on into the next line); a quote followed by other than
    the delimiter, a field longer than ``csv.field_size_limit()``, and the
    like (csv's strict mode) are refused.
    """
    def split(number, line):
        try:
            return next(csv.reader((line,), delimiter=delimiter, strict=True))
        except csv.Error as exc:
            raise ValueError(f"{path.name} line {number}: not a row of {delimiter!r}-separated "
                             f"fields ({exc}; an unclosed quote, text after a closing quote or "
                             "an oversized field?)") from exc
    return split


def _column_index(columns, names, header):
    """``{file column: field index}``; the file's columns named when one is missing."""
    if header:
        missing = [c for c in columns if c not in names]
        if missing:
            raise ValueError(f"the file has no column {missing[0]!r}; its columns are {names}")
        return {c: names.index(c) for c in columns}
    bad = [c for c in columns if isinstance(c, bool) or not isinstance(c, int) or c < 0]
    if bad:
        raise TypeError(f"without a header, columns must be keyed by 0-based column index; "
                        f"got {bad[0]!r}")
    return {c: c for c in columns}


def _number(field, column, line, name):
    """A field as a finite float, or ValueError naming the column and line."""
    try:  # float() also reads "1_0" as 10: a digit separator is no number of a record
        value = None if "_" in field else float(field)
    except ValueError:
        value = None
    if value is None or not np.isfinite(value):
        what = "is empty" if not field.strip() else f"is {field.strip()!r}, not a finite number"
        raise ValueError(f"column {column!r} of {name} line {line} {what} (NaN and gaps must be "
                         "repaired before estimation)")
    return value


def _check_time(t, column, lines, resolution):
    """The time, strictly increasing and uniform (to `resolution` [s], > 0, if given), or raise.

    Both tolerances take the float64 resolution of the stamps besides
    (:func:`~unsteady_ss._validation.float_resolution`: 2.4e-7 s steps at
    1.7e9 s, Unix time), as FlightData does.
    """
    h = np.diff(t)
    if np.any(h <= 0):
        k = int(np.argmax(h <= 0))
        raise ValueError(f"time column {column!r} must increase: line {lines[k + 1]} has "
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
                         f"spacing {mean:g} s): the step to line {lines[k + 1]} is {h[k]:g} s "
                         "(a gap or a jitter in the record?)")
    if resolution is None:
        return t
    # the stamps as rounded in the file: t0 + k (t_end - t0) / (N - 1), within two
    # float64 resolutions of the exact grid for Unix time too (t_end - t0 is exact)
    uniform = t[0] + np.arange(t.size) * ((t[-1] - t[0]) / (t.size - 1))
    off = np.abs(uniform - t) > tol
    if np.any(off):
        k = int(np.argmax(off))
        raise ValueError(f"time column {column!r}: the stamp {t[k]!r} at line {lines[k]} is "
                         f"{abs(uniform[k] - t[k]):g} s from its uniform time {uniform[k]:g} s, "
                         f"more than time_resolution {resolution:g} s (a missing sample?)")
    return uniform
