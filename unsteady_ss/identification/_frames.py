"""The signals of a pandas DataFrame, checked as the columns of a file are.

:meth:`unsteady_ss.FlightData.from_dataframe` reads a frame through the
checks of the file readers (:mod:`._signals`: signal names, units to SI,
the units that column labels declare applied as a file header's, uniform
time); pandas (the ``pandas`` extra) is imported when a frame is read,
never with the package.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from .._optional import optional_module
from .._validation import as_choice, as_instance, as_positive_scalar, require_distinct
from ._signals import GAP_REPAIR, GAPS, checked_mapping, column_factors, given_units

__all__ = ["FRAME_KINDS", "UNNAMED_INDEX", "frame_signals"]

#: The first level of the two-level columns of ``FlightData.to_pandas()``.
FRAME_KINDS = ("input", "output")

#: The label of an unnamed index (the time) in ``units`` and messages.
UNNAMED_INDEX = "index"

#: The name of the time signal among the frame's signals.
_TIME = "time"


def frame_signals(frame, *, time, inputs, units, columns, time_resolution, gaps):
    """Return ``({signal: samples in SI}, inputs, time signal, (column, places), resolution)``.

    The arguments are those of :meth:`unsteady_ss.FlightData.from_dataframe`;
    the time signal is its column of the frame's time, `column` names it in
    messages, `places` its rows. A non-finite value is refused unless
    `gaps` is ``"split"`` (then NaN, cut out by :func:`flight_record`).
    """
    pandas = optional_module("pandas")
    as_instance(frame, "frame", pandas.DataFrame, "a pandas.DataFrame")
    if time_resolution is not None:
        time_resolution = as_positive_scalar(time_resolution, "time_resolution")
    split = as_choice(gaps, "gaps", GAPS) == "split"
    labels = _flat_labels(frame, inputs)
    # by pandas' equality, NaN labels too (two-level labels: _flat_labels refused repeats)
    repeated = frame.columns[frame.columns.duplicated()].tolist()
    if repeated:
        raise ValueError(f"frame has the column {repeated[0]!r} more than once; columns must be "
                         "unique")
    data = dict(zip(labels, (frame.iloc[:, k] for k in range(frame.shape[1]))))
    if time is None and isinstance(frame.index, pandas.RangeIndex):
        raise ValueError("frame's index is a RangeIndex (row numbers, not times): give time= "
                         "the column that is the time, or make the time the index "
                         "(frame.set_index(column))")
    if time is None:  # the index is the time
        time_label = UNNAMED_INDEX if frame.index.name is None else frame.index.name
        if time_label in data:
            raise ValueError(f"frame has a column {time_label!r} besides its index of that "
                             "name; give time= the column that is the time")
        data = {time_label: frame.index, **data}
    elif time not in data:
        raise ValueError(f"time={time!r} is no column of frame; its columns are {labels}")
    else:
        time_label = time
    if columns is None:
        columns = {k: k for k in data if k != time_label}
    as_instance(columns, "columns", Mapping, "a dict {frame column: model signal name}")
    missing = [k for k in columns if k not in data]
    if missing:
        raise ValueError(f"frame has no column {missing[0]!r}; its columns are {labels}")
    mapping, inputs, _ = checked_mapping({time_label: _TIME, **columns}, inputs, _TIME)
    factors = column_factors(mapping, given_units(mapping, units, _TIME), _TIME)
    if frame.shape[0] < 3:
        raise ValueError(f"frame has {frame.shape[0]} rows; a manoeuvre needs at least 3")
    signals = {s: _numbers(data[k], k, frame.index, split) * factors[k]
               for k, s in mapping.items()}
    return (signals, inputs, _TIME, (f"time column {time_label!r}", _Rows()), time_resolution)


def _flat_labels(frame, inputs):
    """The column labels; of ``to_pandas``'s two-level columns, the signal names (checked)."""
    if frame.columns.nlevels == 1:
        return list(frame.columns)
    kinds = frame.columns.get_level_values(0)
    if frame.columns.nlevels != 2 or not set(kinds) <= set(FRAME_KINDS):
        raise ValueError(f"frame's columns must be labels, or the pairs (kind, signal) of "
                         f"FlightData.to_pandas (kind one of {FRAME_KINDS}); got "
                         f"{list(frame.columns)[:3]}")
    names = list(frame.columns.get_level_values(1))
    require_distinct(names, "frame's signals", " (an input and an output of one name?)")
    chosen = set(inputs) if isinstance(inputs, (list, tuple, set, frozenset)) else set()
    for kind, name in zip(kinds, names):
        if (kind == "input") != (name in chosen):
            raise ValueError(f"frame's column ({kind!r}, {name!r}) says {name!r} is an {kind}, "
                             f"but inputs is {sorted(chosen)}")
    return names


class _Rows:
    """``"row k"`` of each row of a frame, written only when a message names one."""

    def __getitem__(self, k):
        return f"row {k}"


def _numbers(values, label, index, split=False):
    """A column (or the index) as floats, or ValueError naming it and the row at fault (a
    non-finite value too, unless `split`)."""
    array = np.asarray(values)
    if array.dtype.kind not in "iuf":
        what = ("times of day: subtract the start and give seconds" if array.dtype.kind in "mM"
                else f"dtype {array.dtype}")
        raise ValueError(f"frame column {label!r} must hold real numbers; it holds {what}")
    array = array.astype(float)
    bad = ~np.isfinite(array)
    if bad.any() and not split:
        k = int(np.argmax(bad))
        at = getattr(index[k], "item", lambda: index[k])()  # a numpy scalar as a plain number
        raise ValueError(f"frame column {label!r} row {k} (index {at!r}) is "
                         f"{float(array[k])!r}, not a finite number ({GAP_REPAIR})")
    return array
