"""Argument validators shared by the public functions.

One validator per kind of check; each is told the argument's name so that
its message reads ``ValueError("aspect_ratio must be > 0; got -1")``.
"""

from __future__ import annotations

import numbers
import os
from collections.abc import Iterable
from pathlib import Path

import control
import numpy as np

from ._defaults import UNIFORM_SPACING_RTOL

__all__ = [
    "as_complex_array",
    "as_float_array",
    "as_positive_scalar",
    "as_finite_scalar",
    "as_int",
    "as_sorted_times",
    "as_choice",
    "as_flag",
    "as_in_range",
    "as_names",
    "as_path",
    "as_statespace",
    "uniform_step",
]


def _describe(value):
    """Short text of a value for an error message."""
    arr = np.asarray(value)
    if arr.ndim == 0:
        return repr(arr.item()) if arr.dtype.kind in "biufc" else repr(value)
    return f"an array of shape {arr.shape}"


def _numbers(value, name, what, number, kinds):
    """`value` as an array of numbers of the dtype kinds `kinds`, or a TypeError naming `name`.

    `what` names them in the messages (``"real numbers"``); an object array
    must hold instances of `number` (``numbers.Real``), bools refused.
    """
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be {what}; got a string")
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError) as exc:  # ragged lists and the like
        raise TypeError(f"{name} must be an array of {what}; got {type(value).__name__}") from exc
    if arr.dtype.kind == "O":
        bad = [v for v in arr.ravel() if isinstance(v, bool) or not isinstance(v, number)]
        if bad:
            raise TypeError(f"{name} must be {what}; got {type(bad[0]).__name__}")
    elif arr.dtype.kind not in kinds:
        raise TypeError(f"{name} must be {what}; got dtype {arr.dtype}")
    return arr


def as_float_array(value, name, *, allow_empty=False, nonnegative=False, ndim=None):
    """Return `value` as a finite float array, or raise naming `name`.

    Parameters
    ----------
    value : array_like
        Real numbers (bool and complex are refused).
    name : str
        Argument name used in error messages.
    allow_empty : bool
        Whether an empty array is acceptable.
    nonnegative : bool
        Require every element to be >= 0.
    ndim : int, optional
        Required number of dimensions (scalars count as 0).
    """
    arr = _numbers(value, name, "real numbers", numbers.Real, "iuf")
    if isinstance(value, np.ma.MaskedArray) and np.ma.is_masked(value):
        raise ValueError(f"{name} must not have masked values; fill or drop them first")
    arr = arr.astype(float, copy=False)
    if ndim is not None and arr.ndim != ndim:
        raise ValueError(f"{name} must have {ndim} dimension(s); got shape {arr.shape}")
    if arr.size == 0 and not allow_empty:
        raise ValueError(f"{name} must not be empty")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite; got {_describe(arr[~np.isfinite(arr)].ravel()[0])}")
    if nonnegative and np.any(arr < 0):
        raise ValueError(f"{name} must be >= 0; got {float(arr[arr < 0].ravel()[0])!r}")
    return arr


def as_finite_scalar(value, name):
    """Return `value` as a finite Python float, or raise naming `name`."""
    if isinstance(value, bool) or not isinstance(value, (numbers.Real, np.ndarray, np.generic)):
        raise TypeError(f"{name} must be a real number; got {type(value).__name__}")
    arr = np.asarray(value)
    if arr.ndim != 0:
        raise ValueError(f"{name} must be a scalar; got shape {arr.shape}")
    if arr.dtype.kind not in "iuf":
        raise TypeError(f"{name} must be a real number; got dtype {arr.dtype}")
    x = float(arr)
    if not np.isfinite(x):
        raise ValueError(f"{name} must be finite; got {x!r}")
    return x


def as_positive_scalar(value, name, *, allow_zero=False):
    """Return `value` as a finite float > 0 (or >= 0), or raise naming `name`."""
    x = as_finite_scalar(value, name)
    if allow_zero:
        if x < 0:
            raise ValueError(f"{name} must be >= 0; got {x!r}")
    elif x <= 0:
        raise ValueError(f"{name} must be > 0; got {x!r}")
    return x


def as_int(value, name, *, minimum=None, maximum=None):
    """Return `value` as an int within [minimum, maximum], or raise naming `name`."""
    if isinstance(value, bool) or not isinstance(value, (numbers.Integral, np.integer)):
        raise TypeError(f"{name} must be an integer; got {type(value).__name__}")
    n = int(value)
    if minimum is not None and n < minimum:
        raise ValueError(f"{name} must be >= {minimum}; got {n}")
    if maximum is not None and n > maximum:
        raise ValueError(f"{name} must be <= {maximum}; got {n}")
    return n


def as_sorted_times(value, name, *, min_length=2):
    """Return a 1-D, finite, nonnegative, strictly increasing time array."""
    arr = as_float_array(value, name, nonnegative=True, ndim=1)
    if arr.size < min_length:
        raise ValueError(f"{name} must hold at least {min_length} samples; got {arr.size}")
    if np.any(np.diff(arr) <= 0):
        i = int(np.argmax(np.diff(arr) <= 0))
        raise ValueError(
            f"{name} must be strictly increasing; got {name}[{i}] = {float(arr[i])!r} "
            f"followed by {float(arr[i + 1])!r}"
        )
    return arr


def as_complex_array(value, name):
    """Return `value` as a finite complex array, or raise naming `name`."""
    arr = _numbers(value, name, "complex numbers", numbers.Number, "iufc").astype(complex)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite")
    return arr


def as_choice(value, name, choices):
    """Return `value` if it is one of `choices` (exactly), or raise naming `name`.

    Parameters
    ----------
    value : object
        The option given.
    name : str
        Argument name used in the message.
    choices : sequence of str
        The accepted options.
    """
    if not isinstance(value, str) or value not in choices:
        allowed = ", ".join(repr(c) for c in choices)
        raise ValueError(f"{name} must be one of {allowed}; got {value!r}")
    return value


def as_flag(value, name):
    """Return `value` as a Python bool if it is one (numpy bool included), or raise.

    A switch given as ``"False"``, ``"no"``, ``None`` or ``2`` is a mistake
    that ``bool()`` would turn into a silent ``True`` or ``False``.
    """
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise TypeError(f"{name} must be True or False; got {value!r} ({type(value).__name__})")


def as_in_range(value, name, low, high, detail=""):
    """Return the float `value` if ``low <= value <= high``, or raise naming `name`.

    Parameters
    ----------
    value : float
        Already a validated finite float.
    name : str
        Argument name used in the message.
    low, high : float
        The accepted range (both ends included).
    detail : str, optional
        Unit or reason, written after the range (e.g. ``"m/s"``).
    """
    if not low <= value <= high:
        suffix = f" {detail}" if detail else ""
        raise ValueError(f"{name} must be in [{low:g}, {high:g}]{suffix}; got {value!r}")
    return value


def as_names(value, name, choices=None, distinct=True):
    """Return `value` as a tuple of nonempty names, or raise naming `name`.

    Parameters
    ----------
    value : sequence of str
        The names (any iterable of str but a str itself: ``list("ab")``
        would be the names ``"a"`` and ``"b"``). May be empty.
    name : str
        Argument name used in the messages.
    choices : sequence of str, optional
        The names accepted (default any nonempty str).
    distinct : bool
        Refuse a name given twice (default True).

    Returns
    -------
    tuple of str
        The names, in the order given.

    Raises
    ------
    TypeError
        If `value` is a str or not iterable, or holds something that is not
        a nonempty str.
    ValueError
        For a name not among `choices` (the message lists them), or, with
        `distinct`, a name given twice (the message lists the repeated ones).
    """
    if isinstance(value, (str, bytes)) or not isinstance(value, Iterable):
        raise TypeError(f"{name} must be a list of names (a sequence of str, not one str); "
                        f"got {value!r}")
    names = tuple(value)
    for i, item in enumerate(names):
        if not isinstance(item, str) or not item:
            raise TypeError(f"{name} must be a nonempty string at every position; got "
                            f"{item!r} at position {i}")
        if choices is not None and item not in choices:
            allowed = ", ".join(repr(c) for c in choices)
            raise ValueError(f"{name} must be one of {allowed}; got {item!r}")
    if distinct and len(set(names)) != len(names):
        repeated = sorted({item for item in names if names.count(item) > 1})
        raise ValueError(f"{name} must be distinct: {name} names {repeated} more than once; "
                         f"got {list(names)}")
    return names


def as_statespace(sys, name="sys", continuous=True):
    """Return `sys` if it is a ``control.StateSpace`` (continuous-time if asked), or raise.

    Parameters
    ----------
    sys : object
        The model.
    name : str
        Argument name used in the messages.
    continuous : bool
        Refuse a discrete-time model (python-control's ``sys.isctime()``:
        ``dt`` 0, or None, which python-control leaves unspecified).

    Returns
    -------
    control.StateSpace
        `sys` itself.

    Raises
    ------
    TypeError
        If `sys` is not a ``control.StateSpace``.
    ValueError
        If `continuous` and `sys` is discrete-time.
    """
    if not isinstance(sys, control.StateSpace):
        raise TypeError(f"{name} must be a control.StateSpace; got {type(sys).__name__}")
    if continuous and not sys.isctime():
        raise ValueError(f"{name} must be continuous-time (a continuous-time model, dt = 0); "
                         f"got dt = {sys.dt!r}")
    return sys


def as_path(value, name):
    """Return `value` as a ``pathlib.Path`` if it is a nonempty str or os.PathLike."""
    if isinstance(value, bytes) or not isinstance(value, (str, os.PathLike)):
        raise TypeError(f"{name} must be a path (str or os.PathLike); got {type(value).__name__}")
    if not str(value).strip():
        raise ValueError(f"{name} must name a file or folder; got {str(value)!r}")
    return Path(value)


def uniform_step(times, rtol=UNIFORM_SPACING_RTOL):
    """The spacing of `times` if uniform to `rtol` relative, else None.

    Parameters
    ----------
    times : ndarray
        Strictly increasing sample times (validated by the caller).
    rtol : float
        Largest relative deviation of a spacing from the mean spacing
        (default :data:`unsteady_ss._defaults.UNIFORM_SPACING_RTOL`).
    """
    if times.size < 2:
        return None
    h = np.diff(times)
    mean = float(h.mean())
    return mean if np.all(np.abs(h - mean) <= rtol * mean) else None
