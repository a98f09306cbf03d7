"""Reading flight-test records: CSV, whitespace-separated ASCII, MATLAB .mat and HDF5 files.

:func:`read_flight_data` maps a file's columns to the model's signal names,
converts their units to SI (:data:`unsteady_ss._units.SIGNAL_UNITS`: deg,
deg/s, ft, ft/s, kt, g, ...), checks the record (numbers throughout, no NaN,
every row complete, at least three samples, uniform sampling) and returns a
:class:`~unsteady_ss.FlightData`. Every error names the file and
the column (and the line or sample) at fault. With ``gaps="split"`` a
record with missing values or time stamps is cut into its gap-free pieces
instead, a list of FlightData (:func:`read_flight_data`'s notes).

Units
-----
Signs and the trim: every signal is a perturbation from the trim, with
the signs of ``unsteady_ss.OUTPUT_UNITS`` (the one statement: ``n_z``
[g] positive up, ``a_z`` [m/s^2] positive down; how a record maps onto
them: the notes of :data:`SIGNAL_DIMENSIONS`; a total load factor is
``n_z`` with ``trim={"n_z": 1.0}``). ``trim`` gives the
recorded value of a signal at the trim, in the model's (SI) units, and is
subtracted after the conversion.

A column in g mapped to the models' ``n_z``, itself in g, is not
converted; mapped to ``a_z`` [m/s^2, positive down] it is converted by
9.80665 and keeps the accelerometer's sign. A unit of the wrong dimension
for a model signal of :data:`SIGNAL_DIMENSIONS` (``"deg"`` for ``q``,
``"g"`` for ``n_z`` in ``units``) is refused.

A unit that a header name declares is applied: bracketed or
parenthesised (``"AOA [deg]"``, ``"Q (deg/s)"``, ``"delay [ms]"``; the
spellings of :data:`HEADER_UNIT_ALIASES`) on every column, a suffix
(``"AOA_DEG"``, ``"Q_DEG_S"``, ``"V_KT"``, ``"NZ_G"``; those of
:data:`SUFFIX_UNITS`) on a signal of :data:`SIGNAL_DIMENSIONS` whose
dimension it measures. ``units`` then only confirms it (the same SI
factor, or it is refused) or gives the unit of a column whose header
names none. A header is ambiguous, and needs ``units``, when its suffix
measures another dimension (``"Q_DEG"`` on the rate ``q``: deg or
deg/s?) or is on a signal of no known dimension (``"FLAP_DEG"``), or
when a bracketed word is no unit (``"alpha (vane 1)"``) on a signal of
known dimension; a bracketed unit of the wrong dimension (``"Q [deg]"``)
is refused, naming the column, unless ``units`` gives the column a unit
of the signal's dimension and the same factor (``"deg/s"``). A bracketed
word on another signal is a word of its name.

The time column is in seconds, or converted from the unit of time its
header (``"TIME_MSEC"``, ``"Time [millisec]"``, ``"time_us"``, ``"t
(min)"``) or ``units`` gives it (``"ms"``, ``"us"``, ``"min"``, ``"h"``);
a time header in a word that is no unit of time (``"Time [ticks]"``,
``"time (UTC)"``) is refused unless ``units`` gives the column's unit.
Suffixes of time units (``_ms``, ``_min``, ``_h``) are read on the time
column only: elsewhere they may mean m/s, a minimum or a height (a
column ``"delay_ms"`` is read as named, in SI); bracketed ones are read
on every column. MAT variable names, HDF5 dataset paths and DataFrame
column labels are read as header names. An HDF5 dataset's ``units`` (or
``unit``) attribute is read as a bracketed header unit (``"q"`` with
``units="deg/s"`` as ``"q [deg/s]"``); a unit its name declares besides
(``"q_deg_s"``) must have the same factor.
"""

from __future__ import annotations

import csv
import io
import re

import numpy as np

from .._files import read_text
from .._units import SIGNAL_UNITS
from .._validation import (as_choice, as_flag, as_positive_scalar, as_readable_file,
                           require_distinct)
from ._flight_data import flight_record
from ._hdf5_files import HDF5_SUFFIXES, read_hdf5_datasets
from ._mat_files import read_mat_variables
from ._signals import (
    GAP_REPAIR,
    GAPS,
    HEADER_UNIT_ALIASES,
    SIGNAL_DIMENSIONS,
    SUFFIX_UNITS,
    checked_mapping,
    column_factors,
    given_units,
    header_unit,
)

__all__ = ["DELIMITERS", "HEADER_UNIT_ALIASES", "SIGNAL_DIMENSIONS", "SUFFIX_UNITS",
           "read_flight_data"]

#: Field separators: a character, or "whitespace" (any run of blanks and tabs).
DELIMITERS = (",", ";", "\t", "whitespace")
#: Markers of a missing value that data systems and spreadsheets write (lower case): gaps.
_MISSING = frozenset({"na", "n/a", "#n/a", "null", "none", "--", "-", "?", "missing"})


def read_flight_data(path, columns, *, inputs, units=None, time="time", delimiter=None,
                     header=True, units_row=False, time_resolution=None, initial_state=None,
                     input_delays=None, trim=None, gaps="refuse"):
    """Read one manoeuvre from a CSV, whitespace-separated ASCII, MATLAB ``.mat`` or HDF5 file.

    Parameters
    ----------
    path : path-like
        The file. Of a text file, lines starting with ``#`` and blank lines
        are skipped. A ``.mat`` file (by its suffix) is MATLAB's: v4 / v5
        (``save -v7``) read by :func:`scipy.io.loadmat`, v7.3 (HDF5) by
        h5py, the ``hdf5`` extra; its columns are real numeric vector
        variables (``N``, ``1 x N`` or ``N x 1``) of one length. A
        ``.h5``, ``.hdf5`` or ``.he5`` file is HDF5, read by h5py (the
        ``hdf5`` extra): its columns are datasets, real numeric vectors
        of one length, each read only once its type, shape and storage
        are checked (one that declares more samples than the file stores
        is refused), its ``units`` or ``unit`` attribute read as a
        header's unit.
    columns : dict
        ``{file column: model signal name}`` for every column to read; the
        file column is its header name (an int, its 0-based index, when
        ``header=False``), of a MAT file the variable's name, of an HDF5
        file the dataset's path (``"alpha"``, ``"/flight/run1/alpha"``;
        both read as header names). One of them maps to `time`.
    inputs : sequence of str
        The signal names (values of `columns`) that are model inputs; the
        others (but `time`) are measured outputs.
    units : dict, optional
        ``{file column: unit}``, a unit of
        :data:`unsteady_ss._units.SIGNAL_UNITS` (``"deg"``, ``"deg/s"``,
        ``"ft"``, ``"ft/s"``, ``"kt"``, ``"g"``, ``"rad"``, ``"m/s"``,
        ``"m/s^2"``, ``"ms"``, ``"us"``, ``"min"``, ``"h"``, ...); converted
        to SI (rad, rad/s, m, m/s, m/s^2, s). A unit the header names
        (``"AOA [deg]"``, ``"TIME_MSEC"``, ``"V_KT"``), or an HDF5
        dataset's ``units`` attribute, is applied without it: `units`
        must then agree with it, and gives the unit of an
        ambiguous header (``"Q_DEG"`` for a rate). Columns named by
        neither are SI already. A unit of the wrong dimension for the
        model signal is refused (the module's notes on units: load
        factors in g, header names, the time column).
    time : str
        The signal name of the time column (default ``"time"``): in s, or
        in the unit of time its header or `units` gives it (a header in
        a word that is no unit of time, ``"Time [ticks]"``, needs one in
        `units`).
    delimiter : {",", ";", "\\t", "whitespace"}, optional
        Field separator of a text file; default ``","`` for a ``.csv``
        file, else ``"whitespace"``. Not for a ``.mat`` or HDF5 file.
    header : bool
        Whether the first line read names the columns (default True); a
        ``.mat`` file's variables and an HDF5 file's datasets are always
        named.
    units_row : bool
        Whether the line after the header gives each column's unit (``s,
        deg, deg/s, g``, as many data systems export them; a blank field:
        none), read as the header's bracket (``"Q [deg/s]"``) would be:
        applied, and `units` must agree with it. A header name that
        brackets a unit of its own must agree with the row. Text files
        with a header only (default False).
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
    trim : dict of str -> float, optional
        ``{model signal name: recorded value at trim}``, in the model's
        (SI) units, after the conversion by the header or `units` (a
        column in deg trimmed at 2 deg: ``math.radians(2.0)``); subtracted
        from the signal's samples (:class:`~unsteady_ss.FlightData`'s
        `trim`; the signs are those of the module's notes on units). E.g.
        ``{"n_z": 1.0}`` for a total load factor.
    gaps : {"refuse", "split"}
        What a gap does: a row with a value missing in a column read (NaN
        or inf, an empty field, a data system's marker: ``NA``, ``#N/A``,
        ``null``, ``--``, ...; a non-finite sample of a MAT or HDF5 file)
        or a missing time stamp (a step of ``GAP_STEPS`` = 1.5 median
        steps or more). ``"refuse"`` (default): refused, naming the column
        and line. ``"split"``: such rows are dropped and the record is cut
        there into its gap-free pieces, returned as a list of FlightData
        (the notes below).

    Returns
    -------
    FlightData or list of FlightData
        The signals by their model names, in SI units, less the trim; the
        outputs are the signals read that are neither `time` nor `inputs`.
        With ``gaps="split"``, one FlightData per gap-free piece, in order.

    Warns
    -----
    UserWarning
        With ``gaps="split"``, naming the time spans of the pieces dropped
        as shorter than ``MIN_PIECE_SAMPLES`` (10) samples.

    Raises
    ------
    ValueError
        A refusal of the file names it. For a path that cannot be read or is
        no regular file (a folder, device, named pipe or socket); naming the
        line, one that csv cannot split (an unclosed quote, a field over csv's
        size limit); naming the column (and line): a column the file lacks or
        names twice (a header read as one column: the delimiter it needs), an
        unknown unit or one of the wrong dimension (in `units` or a header), a
        unit that contradicts the header's, an ambiguous header without one
        (or a time header in a word that is no unit of time), a field that is
        not a number, a NaN or empty field, a row of another length, fewer
        than three samples, time not uniformly spaced, a value beyond float64
        once in SI; an input not among the signals read, or a trim of a signal
        not read. Of a ``.mat`` file: one that is no MAT file, a variable it
        lacks, a non-finite sample (named), one that is no real numeric vector
        or of another length than the others, a v7.3 one stored short of its
        declared shape, `delimiter` or ``header=False`` given. Of an HDF5
        file, naming the file and the dataset: one
        that is no HDF5 file, a path it lacks (its datasets listed), a
        group, a soft or external link to nowhere, a dataset that is no
        real numeric vector (bool, enumerated, string, complex, compound,
        2-D) or of another length, one stored short of its declared
        shape (never written), virtual or in external raw files, a units
        attribute that is no string or that contradicts the name's. With
        ``gaps="split"``: no piece of 10 samples or more left, or an
        `initial_state` given when the record's first row is not in the
        first piece.
    TypeError
        For arguments of the wrong type.
    ImportError
        For a MATLAB v7.3 or an HDF5 file without h5py, naming the file
        and the ``hdf5`` extra.

    See Also
    --------
    FlightData : the record returned (and its lossless JSON file).
    FlightData.from_dataframe : the same record from a pandas DataFrame.
    output_error : estimates a model's parameters from the manoeuvres read.

    Notes
    -----
    With ``gaps="split"`` the pieces are the stretches between the rows
    dropped and the missing stamps. They keep the columns, units, trim and
    `input_delays` of the record, and share its one sample interval: the
    mean of the steps within the pieces, every step within the tolerance
    that ``"refuse"`` applies to a whole record (`time_resolution`, or
    1e-9 relative), so that a jitter or a short step is refused as it is
    without; with `time_resolution`, each piece's times are its first
    stamp plus multiples of that interval. A record without gaps gives
    ``[read_flight_data(...)]``. An `initial_state` is the state at the
    record's first row: it goes to the first piece, and is refused when
    that row was dropped (or its piece was too short), since it would be
    the state at another time. The other pieces start mid-manoeuvre, not
    at rest: estimate their initial states
    (``output_error(..., estimate=Nuisance(initial_state=True))``) unless
    they do start at rest. Each piece must be longer than the input
    delays (FlightData refuses one that is not, naming the delay).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import unsteady_ss as us
    >>> folder = tempfile.TemporaryDirectory()
    >>> path = pathlib.Path(folder.name) / "run.csv"
    >>> _ = path.write_text("t,AOA [deg],DE [deg]\\n0.00,1.0,0.0\\n0.05,1.2,1.0\\n0.10,1.5,1.0\\n")
    >>> data = us.read_flight_data(  # the headers' units applied
    ...     path, {"t": "time", "AOA [deg]": "alpha", "DE [deg]": "elevator"},
    ...     inputs=["elevator"])
    >>> data.dt, list(data.outputs), round(float(data.outputs["alpha"][1]), 6)  # 1.2 deg in rad
    (0.05, ['alpha'], 0.020944)

    A MATLAB file's variables, by name:

    >>> import numpy as np, scipy.io
    >>> mat = pathlib.Path(folder.name) / "run.mat"
    >>> scipy.io.savemat(mat, {"t": np.arange(4) * 0.02, "q_deg_s": [0.0, 1.0, 2.0, 1.0],
    ...                        "de": np.zeros((4, 1))})
    >>> data = us.read_flight_data(mat, {"t": "time", "q_deg_s": "q", "de": "elevator"},
    ...                            inputs=["elevator"])  # the name's suffix: deg/s
    >>> data.dt, round(float(data.outputs["q"][1]), 6)  # 1 deg/s in rad/s
    (0.02, 0.017453)

    An HDF5 file's datasets, by path, a ``units`` attribute read as a
    header's unit (with the ``hdf5`` extra, whose h5py writes the file):

    >>> import importlib.util
    >>> if importlib.util.find_spec("h5py"):  # the hdf5 extra
    ...     import h5py
    ...     with h5py.File(pathlib.Path(folder.name) / "run.h5", "w") as fh:
    ...         fh["flight/t"] = np.arange(4) * 0.02
    ...         fh["flight/q"] = [0.0, 1.0, 2.0, 1.0]
    ...         fh["flight/q"].attrs["units"] = "deg/s"
    ...         fh["flight/de"] = np.zeros(4)
    ...     data = us.read_flight_data(
    ...         pathlib.Path(folder.name) / "run.h5",
    ...         {"flight/t": "time", "flight/q": "q", "/flight/de": "elevator"},
    ...         inputs=["elevator"])
    ...     assert round(float(data.outputs["q"][1]), 6) == 0.017453  # 1 deg/s in rad/s

    An accelerometer's total load factor, 1 g at trim (the model's ``n_z``
    is its perturbation):

    >>> _ = path.write_text("t,DE [deg],NZ [g]\\n0.00,0.0,1.00\\n0.05,1.0,1.00\\n0.10,1.0,1.25\\n")
    >>> data = us.read_flight_data(path, {"t": "time", "DE [deg]": "elevator", "NZ [g]": "n_z"},
    ...                            inputs=["elevator"], trim={"n_z": 1.0})
    >>> data.outputs["n_z"].tolist(), dict(data.trim)
    ([0.0, 0.0, 0.25], {'n_z': 1.0})

    A record with a dropout (``NA``) and a missing time stamp, cut into
    its three gap-free pieces, to be estimated together:

    >>> lines = [f"{x:.2f},{np.sin(x):.4f},{0.1 * x:.4f}" for x in np.arange(40) * 0.05]
    >>> lines[12] = "0.60,NA,0.0600"  # the elevator's sample dropped out
    >>> del lines[26]                 # the data system missed a sample
    >>> _ = path.write_text("t,de,q\\n" + "\\n".join(lines) + "\\n")
    >>> pieces = us.read_flight_data(path, {"t": "time", "de": "elevator", "q": "q"},
    ...                              inputs=["elevator"], gaps="split")
    >>> [(float(p.time[0]), float(p.time[-1]), p.time.size) for p in pieces]
    [(0.0, 0.55, 12), (0.65, 1.25, 13), (1.35, 1.95, 13)]
    >>> folder.cleanup()
    """
    path = as_readable_file(path, "path")
    columns, inputs, time = checked_mapping(columns, inputs, time)
    units = given_units(columns, units, time)
    if time_resolution is not None:  # its bound, half the sample interval, once the time is read
        time_resolution = as_positive_scalar(time_resolution, "time_resolution")
    header = as_flag(header, "header")
    units_row = as_flag(units_row, "units_row")
    split = as_choice(gaps, "gaps", GAPS) == "split"
    declared, named = {}, {}  # the units an HDF5 file's attributes declare; a units row's
    if units_row and (not header or path.suffix.lower() in (".mat", *HDF5_SUFFIXES)):
        raise ValueError("units_row applies to a text file with a header (its line after the "
                         f"header); got {'header=False' if not header else path.name}")
    if path.suffix.lower() in (".mat", *HDF5_SUFFIXES):
        table, places, declared = _named_table(path, columns, delimiter, header,
                                               path.suffix.lower() != ".mat", split)
    else:
        table, places, row = _text_table(path, columns, delimiter, header, units_row, split)
        named = _with_row_units(columns, row, path.name, time)
    plain = {col: signal for col, signal in columns.items() if col not in declared}
    factors = column_factors(plain, {c: u for c, u in units.items() if c in plain}, time, header,
                             named)
    factors.update({col: _attribute_factor(path.name, col, columns[col], unit, units.get(col),
                                           time) for col, unit in declared.items()})
    if len(places) < 3:
        raise ValueError(f"{path.name} has {len(places)} samples; a manoeuvre needs at least 3")
    kind = {".mat": "variable", **dict.fromkeys(HDF5_SUFFIXES, "dataset")}.get(
        path.suffix.lower(), "column")
    signals = _si_signals(f"of {path.name}", kind, table, columns, factors, places)
    time_col = next(col for col, s in columns.items() if s == time)
    return flight_record(signals, inputs, time, (f"time column {time_col!r} of {path.name}",
                                                 places), time_resolution, gaps, stacklevel=3,
                         initial_state=initial_state, input_delays=input_delays, trim=trim)


def _si_signals(of_file, kind, table, columns, factors, places):
    """``{signal: column in SI}``; a value the conversion takes beyond float64 named.

    Messages name the `kind` of column (``"variable"`` of a MAT file), the
    file (`of_file`, ``"of run.mat"``) and the place of the value.
    """""
    with np.errstate(over="ignore"):
        signals = {signal: table[:, c] * factors[col]
                   for c, (col, signal) in enumerate(columns.items())}
    for c, (col, signal) in enumerate(columns.items()):
        overflow = np.isfinite(table[:, c]) & ~np.isfinite(signals[signal])  # the factor's doing
        if overflow.any():
            k = int(np.argmax(overflow))
            raise ValueError(f"{kind} {col!r} {of_file} {places[k]} is "
                             f"{float(table[k, c]):g}, beyond float64's range once converted "
                             f"to SI (times {factors[col]:g})")
    return signals


def _text_table(path, columns, delimiter, header, units_row=False, split=False):
    """The numbers of `columns` of a text file, the places (``"line 12"``) of its rows, and
    ``{header name: unit}`` of a units row (empty without one); with `split`, a missing
    value is NaN (:func:`_number`).

    A plain file (:func:`_plain_lines`) is parsed by numpy; any other, or
    any fault numpy's path meets, is read line by line (:func:`_rows`),
    whose messages name the file, line and column at fault.
    """
    delimiter = _delimiter(delimiter, path)
    plain = _plain_lines(path, delimiter, header, units_row)  # None: read line by line
    if plain is not None:
        names, raw, first, row = plain
        index = _column_index(columns, names, header, path.name, delimiter)
        table = _plain_table(path, raw, first, delimiter, columns, index, names, split)
        if table is not None:  # no blank or comment line among the rows: consecutive lines
            return table, _Lines(range(first, first + len(table))), _row_units(names, row,
                                                                               path.name)
    names, rows = _rows(path, delimiter, header)
    row = None
    if units_row:
        if not rows:
            raise ValueError(f"{path.name} has no line after its header for units_row")
        row, rows = rows[0], rows[1:]
    index = _column_index(columns, names, header, path.name, delimiter)
    table = _table(path, rows, columns, index, len(names) if header else None, split)
    return table, _Lines([line for line, _ in rows]), _row_units(names, row, path.name)


def _row_units(names, row, file_name):
    """``{header name: unit}`` of a units row ``(line, fields)`` (None: no row), blanks left out."""
    if row is None:
        return {}
    line, fields = row
    if len(fields) != len(names):
        raise ValueError(f"{file_name} line {line}: the units row has {len(fields)} fields; the "
                         f"header has {len(names)}")
    words = [f.strip() for f in fields if f.strip()]
    if words and all(_is_number(w) for w in words):  # a data row taken for the units
        raise ValueError(f"{file_name} line {line}: the units row holds numbers, a data row? "
                         "units_row reads the first line after the header that is no comment "
                         "or blank")
    return {name: unit.strip() for name, unit in zip(names, fields) if unit.strip()}


def _is_number(text):
    """Whether `text` reads as a float."""
    try:
        float(text)
    except ValueError:
        return False
    return True


def _with_row_units(columns, row, file_name, time):
    """``{column: header text}`` that declares a units row's unit, as a bracket would.

    A row unit may be bracketed itself (``[deg]``); one the reader cannot
    read as a unit is refused, and a header that declares a known unit of
    its own (a bracket or a suffix) must name the same one.
    """
    named = {}
    for col, signal in columns.items():
        if not isinstance(col, str) or col not in row:
            continue
        unit = re.sub(r"^\s*[\[(]\s*(.*?)\s*[\])]\s*$", r"\1", row[col])  # "[deg]": deg
        text = f"{col} [{unit}]"
        read = header_unit(text, signal == time)
        if read is None:
            raise ValueError(f"column {col!r} of {file_name}: the units row says {row[col]!r}, "
                             "which the reader cannot read as one unit; give the column's unit "
                             "in units=")
        own = header_unit(col, signal == time)
        if own is not None and own[0] in SIGNAL_UNITS and own[0] != read[0]:
            raise ValueError(f"column {col!r} of {file_name}: its header says {own[0]!r} and "
                             f"the units row {row[col]!r}")
        named[col] = text
    return named


class _Lines:
    """``"line N"`` of each row, written only when a message names one."""

    def __init__(self, numbers):
        self.numbers = numbers

    def __len__(self):
        return len(self.numbers)

    def __getitem__(self, k):
        return f"line {self.numbers[k]}"


def _named_table(path, columns, delimiter, header, hdf5, split=False):
    """The `columns` of a MAT or (`hdf5`) HDF5 file: the table, the places, the declared units.

    A non-finite sample is refused, unless `split` (a gap, cut out by the caller).

    The places name the samples (``"sample 3"``); the units are those an
    HDF5 file's attributes declare (``{dataset: unit}``; none of a MAT file).
    """
    kind, what = ("an HDF5 file", "dataset") if hdf5 else ("a MAT file", "variable")
    if delimiter is not None or not header:
        raise ValueError(f"{path.name} is {kind}: its columns are its {what}s, by name; "
                         "delimiter and header=False apply to text files only")
    bad = [c for c in columns if not isinstance(c, str)]
    if bad:
        raise TypeError(f"columns of {kind} must be keyed by {what} "
                        f"{'path' if hdf5 else 'name'} (str); got {bad[0]!r}")
    values, declared = (read_hdf5_datasets(path, list(columns)) if hdf5
                        else (read_mat_variables(path, list(columns)), {}))
    table = np.column_stack([values[c] for c in columns])
    if not split and not np.isfinite(table).all():  # as a text file's fields (_number)
        k, c = np.argwhere(~np.isfinite(table))[0]
        raise ValueError(f"{what} {list(columns)[c]!r} of {path.name} sample {k + 1} is "
                         f"{float(table[k, c])}, not a finite number ({GAP_REPAIR})")
    return table, [f"sample {k}" for k in range(1, table.shape[0] + 1)], declared


def _attribute_factor(file_name, col, signal, unit, given, time):
    """The SI factor of the dataset `col` whose units attribute says `unit`.

    The unit is read as a bracketed header unit (``"col [unit]"``:
    :func:`column_factors`; brackets in it read as blanks), so that
    `given` (its entry of ``units``) must agree with it. A unit that the
    dataset's name declares besides (a suffix, ``"q_deg_s"``) must have
    its factor. Errors name the file, the dataset and the attribute.
    """
    head = f"{col} [{unit.translate(_BRACKETS)}]"
    said, named = header_unit(head, signal == time)[0], header_unit(col, signal == time)
    if (named is not None and {said, named[0]} <= set(SIGNAL_UNITS)
            and SIGNAL_UNITS[said] != SIGNAL_UNITS[named[0]]):
        raise ValueError(f"dataset {col!r} of {file_name}: its units attribute says {unit!r}, "
                         f"its name {named[0]!r}; correct the one that is wrong")
    try:
        factor = column_factors({head: signal}, {} if given is None else {head: given},
                                time)[head]
    except ValueError as exc:
        raise ValueError(f"dataset {col!r} of {file_name}, whose units attribute says "
                         f"{unit!r}: {str(exc).replace(repr(head), repr(col))}") from None
    return factor


#: Brackets in a units attribute, read as blanks (``"m/(s^2)"``: ``"m/s^2"``).
_BRACKETS = str.maketrans("[]()", "    ")


#: The characters of rows numpy parses as the line-by-line path does:
#: printable ASCII and the tab but quotes, comments and digit separators.
_PLAIN = np.isin(np.arange(256), [c for c in [9, 10, *range(0x20, 0x7f)] if chr(c) not in '"#_'])


def _plain_lines(path, delimiter, header, units_row=False):
    """``(names, rows' bytes, first row's line number, units row)`` of a file numpy may parse,
    else None; the units row ``(line, fields)`` with `units_row` (the line after the header),
    else None.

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
    row = None
    if units_row:  # the line right after the header
        stop = text.find("\n", start) % (len(text) + 1)
        if start >= len(text):
            return None  # named by _rows
        line = text[start:stop]
        if not line.strip() or line.lstrip().startswith("#"):
            return None  # the line-by-line reader takes the next line read
        try:
            row = (number, line.split() if delimiter == "whitespace"
                   else _csv_splitter(path, delimiter)(number, line))
        except ValueError:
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
    return (names, raw, number, row) if _PLAIN[raw].all() else None


def _plain_table(path, raw, first, delimiter, columns, index, names, split=False):
    """The numbers of `columns` in the plain rows by numpy, or None for any fault.

    `raw` holds the rows' bytes, from line `first` of the file at `path`.

    Every line must hold as many fields as the header (the first line
    without one), more than the columns' largest index, be shorter than
    csv's field size limit, and every field read must be a finite number (a
    number, with `split`);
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
    return table if split or np.isfinite(table).all() else None


def _table(path, rows, columns, index, width, split=False):
    """The numbers of `columns` in every row; `width`: the header's fields (None: no header);
    a missing value NaN with `split` (:func:`_number`)."""
    header = width is not None
    width = width if header else len(rows[0][1]) if rows else 0
    table = np.empty((len(rows), len(columns)))
    for r, (line, fields) in enumerate(rows):
        if len(fields) != width or len(fields) <= max(index.values()):
            raise ValueError(f"{path.name} line {line} has {len(fields)} fields; the "
                             f"{'header has' if header else 'first row has'} {width} and the "
                             f"columns need {max(index.values()) + 1}")
        for c, col in enumerate(columns):
            table[r, c] = _number(fields[index[col]], col, line, path.name, split)
    return table


def _delimiter(delimiter, path):
    """The field separator (default by the file's suffix)."""
    if delimiter is None:
        return "," if path.suffix.lower() == ".csv" else "whitespace"
    return as_choice(delimiter, "delimiter", DELIMITERS)


def _rows(path, delimiter, header):
    """The header's names (None without) and the ``(line number, fields)`` of the data rows."""
    lines = io.StringIO(read_text(path), newline="")  # split as a file's lines are
    text = [(n, line) for n, line in enumerate(lines, start=1)
            if line.strip() and not line.lstrip().startswith("#")]
    split = ((lambda _, line: line.split()) if delimiter == "whitespace"
             else _csv_splitter(path, delimiter))
    rows = [(n, split(n, line)) for n, line in text]
    if not header:
        return None, rows
    if not rows:
        raise ValueError(f"{path.name} is empty: no header line")
    names = require_distinct([f.strip() for f in rows[0][1]], f"the header of {path.name} "
                             f"(line {rows[0][0]})", " (columns must have unique names)")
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


def _column_index(columns, names, header, file_name, delimiter):
    """``{file column: field index}``; the file's columns named when one is missing.

    A header read as one column that another of :data:`DELIMITERS` would
    split (``"t;a;e"`` read with ``","``) is said to be so.
    """
    if header:
        missing = [c for c in columns if c not in names]
        if missing:
            others = [d for d in DELIMITERS if d != delimiter
                      and len(names[0].split(None if d == "whitespace" else d)) > 1]
            if len(names) == 1 and others:
                raise ValueError(f"{file_name} has no column {missing[0]!r}: its header is one "
                                 f"column {names[0]!r} split by delimiter {delimiter!r}; is "
                                 f"the delimiter {others[0]!r}?")
            raise ValueError(f"{file_name} has no column {missing[0]!r}; its columns are {names}")
        return {c: names.index(c) for c in columns}
    bad = [c for c in columns if isinstance(c, bool) or not isinstance(c, int) or c < 0]
    if bad:
        raise TypeError(f"without a header, columns must be keyed by 0-based column index; "
                        f"got {bad[0]!r}")
    return {c: c for c in columns}


def _number(field, column, line, name, split=False):
    """A field as a finite float, or ValueError naming the column and line; with `split`, a
    missing value (empty, a marker of :data:`_MISSING`, NaN or inf) is NaN."""
    try:  # float() also reads "1_0" as 10: a digit separator is no number of a record
        value = None if "_" in field else float(field)
    except ValueError:
        value = None
    if value is None and field.strip() and field.strip().lower() not in _MISSING:  # a word
        raise ValueError(f"column {column!r} of {name} line {line} is {field.strip()!r}, not a "
                         "number (a row of units? read it with units_row=True)")
    if split and (value is None or not np.isfinite(value)):
        return np.nan
    if value is None or not np.isfinite(value):
        marker = field.strip()
        what = ("is empty" if not marker else f"is {marker!r}, a missing value" if value is None
                else f"is {marker!r}, not a finite number")
        raise ValueError(f"column {column!r} of {name} line {line} {what} ({GAP_REPAIR})")
    return value

