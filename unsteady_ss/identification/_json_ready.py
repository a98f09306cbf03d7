"""A strict-JSON form of nested results: arrays and non-finite floats tagged.

:func:`to_json_ready` turns nested dicts, lists, ndarrays and NumPy scalars
into what ``json.dumps(..., allow_nan=False)`` writes; :func:`from_json_ready`
inverts it exactly (arrays with their dtype and shape, NaN and inf floats,
every value with its type). The estimator's records
(:class:`~unsteady_ss.OutputErrorResult`,
:class:`~unsteady_ss.FlightData`) and any
summary built of them (a Monte-Carlo study) are saved through it.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping

import numpy as np

from .._files import write_atomic
from .._validation import as_path

__all__ = ["check_format", "from_json_ready", "load_json", "save_json", "to_json_ready"]

#: Tags of the JSON form: an array, a non-finite float.
_ARRAY, _FLOAT = "__ndarray__", "__float__"


def to_json_ready(value):
    """`value` with arrays, NumPy scalars and non-finite floats in a strict-JSON form.

    Parameters
    ----------
    value : object
        Nested dicts (str keys), lists, tuples (become lists), ndarrays,
        floats, ints, bools, str and None.

    Returns
    -------
    object
        What :func:`json.dumps` writes with ``allow_nan=False``;
        :func:`from_json_ready` inverts it.
    """
    if isinstance(value, np.ndarray):
        return {_ARRAY: to_json_ready(value.tolist()), "dtype": value.dtype.str,
                "shape": list(value.shape)}
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else {_FLOAT: repr(float(value))}
    if isinstance(value, dict):
        bad = [k for k in value if not isinstance(k, str)]
        if bad:
            raise TypeError(f"only str keys can be saved; got {bad[0]!r}")
        if _ARRAY in value or _FLOAT in value:  # it would read back as an array or a float
            raise ValueError(f"the keys {_ARRAY!r} and {_FLOAT!r} are reserved for the tags of "
                             f"the JSON form and cannot be saved; got {sorted(value)}")
        return {k: to_json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [to_json_ready(v) for v in value]
    if value is None or isinstance(value, str):
        return value
    raise TypeError(f"cannot save a {type(value).__name__} as JSON")


def from_json_ready(value):
    """The inverse of :func:`to_json_ready`."""
    if isinstance(value, dict):
        if _ARRAY in value:
            if set(value) != {_ARRAY, "dtype", "shape"}:
                raise ValueError(f"a tagged array must have the keys {_ARRAY!r}, 'dtype' and "
                                 f"'shape'; got {sorted(value)} (a damaged file?)")
            data = from_json_ready(value[_ARRAY])
            return np.array(data, dtype=np.dtype(value["dtype"])).reshape(value["shape"])
        if _FLOAT in value:
            return float(value[_FLOAT])
        return {k: from_json_ready(v) for k, v in value.items()}
    if isinstance(value, list):
        return [from_json_ready(v) for v in value]
    return value


def check_format(data, tag, what):
    """Refuse `data` unless it is a mapping with ``data["format"] == tag``.

    Parameters
    ----------
    data : object
        A document read back (``to_dict``'s form).
    tag : str
        The format tag its writer puts in it.
    what : str
        The record's class name, for the message.
    """
    found = data.get("format") if isinstance(data, Mapping) else type(data).__name__
    if not isinstance(data, Mapping) or found != tag:
        raise ValueError(f"data must be a dict of format {tag!r} (from {what}.to_dict); "
                         f"got {found!r}")


def save_json(path, document):
    """Write `document` (strict JSON, no NaN) to `path`, whole or not at all.

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    document : dict
        A :func:`to_json_ready` form.

    Raises
    ------
    ValueError
        If `path` is a folder or its folder does not exist.
    """
    write_atomic(as_path(path, "path"), json.dumps(document, allow_nan=False))


def load_json(path):
    """The JSON document in `path`; a ValueError naming it if unreadable or not JSON.

    Parameters
    ----------
    path : str or os.PathLike
        The file.

    Returns
    -------
    object
    """
    path = as_path(path, "path")
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ValueError(f"path {str(path)!r} cannot be read: "
                         f"{getattr(exc, 'strerror', None) or exc}") from exc
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise ValueError(f"path {str(path)!r} is not JSON: {exc}") from exc
