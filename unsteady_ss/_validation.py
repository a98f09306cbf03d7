"""Argument validators shared by the public functions.

One validator per kind of check; each is told the argument's name so that
its message reads ``ValueError("aspect_ratio must be > 0; got -1")``.
"""

from __future__ import annotations

import collections
import numbers
import os
import stat
from collections.abc import Iterable, Mapping, Set
from pathlib import Path

import control
import numpy as np

from ._defaults import UNIFORM_SPACING_EPS, UNIFORM_SPACING_RTOL

__all__ = [
    "as_complex_array",
    "as_float_array",
    "as_positive_scalar",
    "as_finite_scalar",
    "as_int",
    "as_sorted_times",
    "as_choice",
    "as_flag",
    "as_names",
    "as_path",
    "as_readable_file",
    "as_statespace",
    "float_resolution",
    "uniform_step",
]


def _describe(value):
    """Short text of a value for an error message."""
    arr = np.asarray(value)  # 0-d: its callers pass one number, string or 0-d array
    return repr(arr.item()) if arr.dtype.kind in "biufc" else repr(value)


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


def as_float_array(value, name, *, allow_empty=False, nonnegative=False, ndim=None, shape=None,
                   shape_of="", positive=False):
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
    shape : tuple of int, optional
        Required shape (that of another argument, named by `shape_of` in
        the message: ``"elevator must have the shape (201,) of timepts"``).
    shape_of : str
        What `shape` is the shape of.
    positive : bool
        Require every element to be > 0.
    """
    arr = _numbers(value, name, "real numbers", numbers.Real, "iuf")
    if isinstance(value, np.ma.MaskedArray) and np.ma.is_masked(value):
        raise ValueError(f"{name} must not have masked values; fill or drop them first")
    try:
        arr = arr.astype(float, copy=False)
    except OverflowError:  # an int of more digits than a float holds
        raise ValueError(f"{name} must be finite; got an integer beyond the range of a float"
                         ) from None
    if ndim is not None and arr.ndim != ndim:
        raise ValueError(f"{name} must have {ndim} dimension(s); got shape {arr.shape}")
    if shape is not None and arr.shape != tuple(shape):
        raise ValueError(f"{name} must have the shape {tuple(shape)}{' of ' * bool(shape_of)}"
                         f"{shape_of}; got {arr.shape}")
    if arr.size == 0 and not allow_empty:
        raise ValueError(f"{name} must not be empty")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite; got {_describe(arr[~np.isfinite(arr)].ravel()[0])}")
    bad = (arr <= 0) if positive else (arr < 0) if nonnegative else None
    if bad is not None and bad.any():
        raise ValueError(f"{name} must be {'>' if positive else '>='} 0; got "
                         f"{float(arr[bad][0])!r}")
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
    if x < 0 or (x == 0 and not allow_zero):
        raise ValueError(f"{name} must be {'>=' if allow_zero else '>'} 0; got {x!r}")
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


def as_sorted_times(value, name, *, min_length=2, nonnegative=True):
    """Return a 1-D, finite, strictly increasing time array (nonnegative, unless told not)."""
    arr = as_float_array(value, name, nonnegative=nonnegative, ndim=1)
    if arr.size < min_length:
        raise ValueError(f"{name} must hold at least {min_length} samples; got {arr.size}")
    if np.any(np.diff(arr) <= 0):
        i = int(np.argmax(np.diff(arr) <= 0))
        raise ValueError(f"{name} must be strictly increasing; got {name}[{i}] = "
                         f"{float(arr[i])!r} followed by {float(arr[i + 1])!r}")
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


def as_names(value, name, choices=None, distinct=True, *, nonempty=False):
    """Return `value` as a tuple of nonempty names, or raise naming `name`.

    Parameters
    ----------
    value : sequence of str
        The names (any iterable of str but a str itself: ``list("ab")``
        would be the names ``"a"`` and ``"b"``). May be empty unless `nonempty`.
    name : str
        Argument name used in the messages.
    choices : sequence of str, optional
        The names accepted (default any nonempty str).
    distinct : bool
        Refuse a name given twice (default True).
    nonempty : bool
        Refuse an empty `value` (default False: no names is a valid choice).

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
        With `nonempty`, for no names.
    """
    names = as_sequence(value, name, "a list of names (a sequence of str, not one str)")
    for i, item in enumerate(names):
        if not isinstance(item, str) or not item:
            raise TypeError(f"{name} must be a nonempty string at every position; got "
                            f"{item!r} at position {i}")
        if choices is not None:
            as_choice(item, name, choices)  # the message lists them
    if nonempty and not names:
        among = f" of {list(choices)}" if choices is not None else ""
        raise ValueError(f"{name} must name at least one{among}; got none")
    if distinct:
        require_distinct(names, name)
    return names


def require_distinct(items, name, why=""):
    """Return `items` if none is given twice, or raise naming `name` and the repeated ones.

    The one check of "each once" (names, seeds, a file's column names):
    `why` says, after ``"must be distinct"``, what a repeat would do.

    Parameters
    ----------
    items : sequence
        Hashable items (of any types: they are listed, not sorted).
    name : str
        What they are, as the message says it.
    why : str, optional
        A reason or hint, e.g. ``" (a repeated seed repeats its noise)"``.

    Returns
    -------
    sequence
        `items` itself.

    Raises
    ------
    ValueError
        ``"<name> must be distinct<why>: <name> names [repeated] more than
        once; got [items]"``, the repeated items in their first order.

    See Also
    --------
    as_names : A sequence of names, distinct by default.

    Examples
    --------
    >>> require_distinct([3, 1, 2], "seeds")
    [3, 1, 2]
    >>> require_distinct([3, 1, 3], "seeds")
    Traceback (most recent call last):
    ...
    ValueError: seeds must be distinct: seeds names [3] more than once; got [3, 1, 3]
    """
    repeated = [item for item, n in collections.Counter(items).items() if n > 1]
    if repeated:
        raise ValueError(f"{name} must be distinct{why}: {name} names {repeated} more than once; "
                         f"got {list(items)}")
    return items


__all__ += ["require_distinct"]


def as_statespace(sys, name="sys", continuous=True, *, types=control.StateSpace,
                  what="a control.StateSpace", strict=False):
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
    types : type or tuple of type
        The accepted model classes (a transfer function as well:
        ``(control.StateSpace, control.TransferFunction)``).
    what : str
        What is expected, as the TypeError says it.
    strict : bool
        Refuse ``dt = None`` as well (``sys.isctime(strict=True)``): where
        eigenvalues are read as rates, not as those of ``e^{A T}``.

    Returns
    -------
    control.StateSpace
        `sys` itself.

    Raises
    ------
    TypeError
        If `sys` is not of `types` (``"<name> must be <what>; got <its type>"``).
    ValueError
        If `continuous` and `sys` is discrete-time.
    """
    as_instance(sys, name, types, what)
    if continuous and not sys.isctime(strict=strict):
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


#: What a path that is not a regular file is, by ``stat`` (the test of each kind).
_NOT_REGULAR = ((stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a named pipe (FIFO)"),
                (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                (stat.S_ISSOCK, "a socket"))


def as_readable_file(value, name):
    """Return `value` as a ``pathlib.Path`` of a regular file that exists (a link: its target).

    The one check of the readers' paths, before any of them opens one: a
    character device (``/dev/zero``) would be read until memory runs out,
    a named pipe without a writer would block ``open`` for ever, and one
    with a writer could not be read twice (the text reader reads a file
    twice, MAT and HDF5 files seek); a folder, block device or socket is
    no record either. Write a stream to a file first
    (``zcat run.csv.gz > run.csv``).

    Raises
    ------
    TypeError
        If `value` is not a path (:func:`as_path`).
    ValueError
        Naming the path: if it does not exist or cannot be looked up
        (the system's reason), or is not a regular file (what it is).
    """
    path = as_path(value, name)
    try:
        mode = os.stat(path).st_mode  # follows links: /dev/fd/63 is the pipe it links to
    except (OSError, ValueError) as exc:  # ValueError: a NUL byte in the path
        raise ValueError(f"{name} {str(path)!r} cannot be read: "
                         f"{getattr(exc, 'strerror', None) or exc}") from None
    if not stat.S_ISREG(mode):
        raise ValueError(f"{name} {str(path)!r} is {_kind_of_file(mode)}")
    return path


def _kind_of_file(mode):
    """What a path of the ``st_mode`` `mode` that is not a regular file is, and what to do."""
    what = next((kind for test, kind in _NOT_REGULAR if test(mode)), "not a file")
    hint = "" if stat.S_ISDIR(mode) else "; write what it streams to a file first"
    return f"{what}, not a regular file{hint}"


def float_resolution(times):
    """The float64 resolution of sample times [s] that a spacing may differ by besides.

    :data:`~unsteady_ss._defaults.UNIFORM_SPACING_EPS` machine epsilons of
    the largest ``|time|``: 1.5e-6 s for Unix time stamps (1.7e9 s).

    Parameters
    ----------
    times : ndarray
        Finite sample times, at least one.
    """
    return UNIFORM_SPACING_EPS * np.finfo(float).eps * float(np.max(np.abs(times)))


def uniform_step(times, rtol=UNIFORM_SPACING_RTOL):
    """The spacing of `times` if uniform to `rtol` relative, else None.

    A spacing may differ from the mean by `rtol` of it plus the float64
    resolution of the times (:func:`float_resolution`): Unix time stamps
    are uniform to 2.4e-7 s only. Times that float64 holds to more than
    half the mean spacing are not uniform.

    Parameters
    ----------
    times : ndarray
        Strictly increasing sample times, at least two (validated by the
        caller).
    rtol : float
        Largest relative deviation of a spacing from the mean spacing
        (default :data:`unsteady_ss._defaults.UNIFORM_SPACING_RTOL`).
    """
    h = np.diff(times)
    mean = float(h.mean())
    resolution = float_resolution(times)
    if resolution > mean / 2:
        return None
    return mean if np.all(np.abs(h - mean) <= rtol * mean + resolution) else None


def _with_articles(types):
    """The names of `types` (a type or a tuple), each with its article, joined by ``" or "``."""
    classes = types if isinstance(types, tuple) else (types,)
    return " or ".join(("an " if c.__name__[0] in "aeiouAEIOU" else "a ") + c.__name__
                       for c in classes)


def as_instance(value, name, types, what=None, *, nonempty=False):
    """Return `value` if it is an instance of `types` (and not empty, if asked), or raise.

    One check for the many ``if not isinstance(x, T): raise TypeError(...)``
    of the faces: an argument of a given class, a mapping, a callable
    (``collections.abc.Callable``).

    Parameters
    ----------
    value : object
        The argument.
    name : str
        Argument name used in the message.
    types : type or tuple of type
        The accepted types (abstract base classes such as
        ``collections.abc.Mapping`` included).
    what : str, optional
        What is expected, as the message says it (e.g. ``"a nonempty dict
        {name: value}"``); default each type's name with its article,
        joined by ``" or "`` (``"an int or a float"``).
    nonempty : bool
        Also refuse an empty `value` (``len(value) == 0``).

    Returns
    -------
    object
        `value` itself.

    Raises
    ------
    TypeError
        ``"<name> must be <what>; got <its type>"`` (``"got an empty
        <type>"`` for an empty value with `nonempty`).

    See Also
    --------
    as_statespace : The same for a python-control model, with its time domain.

    Examples
    --------
    >>> as_instance(2.5, "gain", float)
    2.5
    >>> as_instance("2.5", "gain", (int, float))
    Traceback (most recent call last):
    ...
    TypeError: gain must be an int or a float; got str
    """
    if isinstance(value, types) and not (nonempty and len(value) == 0):
        return value
    what = _with_articles(types) if what is None else what
    got = f"an empty {type(value).__name__}" if isinstance(value, types) else type(value).__name__
    raise TypeError(f"{name} must be {what}; got {got}")


__all__ += ["as_instance"]


def as_sequence(value, name, what, *, length=None, refused=(), ordered=False, nonempty=False):
    """Return the items of `value`, an iterable other than a string, as a tuple, or raise.

    One check for the many "a sequence, not one str" arguments (whose
    letters would otherwise be taken for its items) and the pairs
    ``(low, high)``; the items themselves are the caller's to check.

    Parameters
    ----------
    value : object
        The argument.
    name : str
        Argument name used in the message.
    what : str
        What is expected, as the message says it (``"a pair (low, high)"``).
    length : int, optional
        The number of items required.
    refused : tuple of type
        Iterable types refused as well (a mapping, a single model).
    ordered : bool
        Also refuse a set and a mapping, whose order is not the one
        written (a pair, coordinates).
    nonempty : bool
        Refuse no items (ValueError ``"<name> must not be empty"``).

    Returns
    -------
    tuple
        The items, in their order.

    Raises
    ------
    TypeError
        ``"<name> must be <what>; got <it>"`` for a str, bytes, a
        non-iterable (a 0-d array too), a `refused` type or, with
        `ordered`, an unordered one (`it` is the value for a string or a
        number, else its type); ``"...; got N items"`` for the wrong
        number of items.

    See Also
    --------
    as_names : A sequence of names.
    as_instance : An argument of a given class.

    Examples
    --------
    >>> as_sequence([0.1, 2.0], "band", "a pair (low, high)", length=2)
    (0.1, 2.0)
    >>> as_sequence("ab", "seeds", "a sequence of integers")
    Traceback (most recent call last):
    ...
    TypeError: seeds must be a sequence of integers; got 'ab'
    """
    unordered = (Set, Mapping) if ordered else ()
    if isinstance(value, (str, bytes, *refused, *unordered)) or not isinstance(value, Iterable) \
            or getattr(value, "shape", None) == ():  # a 0-d array is one number
        got = (_describe(value) if isinstance(value, (str, bytes, numbers.Number, np.ndarray))
               else type(value).__name__)
        raise TypeError(f"{name} must be {what}; got {got}")
    items = tuple(value)
    if length is not None and len(items) != length:
        raise TypeError(f"{name} must be {what}; got {len(items)} items")
    if nonempty and not items:
        raise ValueError(f"{name} must not be empty")
    return items


__all__ += ["as_sequence"]


def as_in_interval(value, name, low, high, detail="", *, closed=(True, True)):
    """Return `value` as a finite float between `low` and `high`, or raise naming `name`.

    Parameters
    ----------
    value : float
        The argument (checked by :func:`as_finite_scalar` first).
    name : str
        Argument name used in the messages.
    low, high : float
        The ends of the interval.
    detail : str, optional
        Unit or reason, written after the interval (e.g. ``"m/s"`` or
        ``"(a relative change)"``).
    closed : (bool, bool)
        Whether the low and the high end belong to it (default both:
        ``[low, high]``; ``(False, False)`` is ``(low, high)``).

    Returns
    -------
    float

    Raises
    ------
    TypeError
        If `value` is not a real number.
    ValueError
        If it is not finite, or outside the interval (the message writes
        the interval as ``[low, high)`` and so on).
    """
    x = as_finite_scalar(value, name)
    left, right = closed
    if (low <= x if left else low < x) and (x <= high if right else x < high):
        return x
    interval = f"{'[' if left else '('}{low:g}, {high:g}{']' if right else ')'}"
    raise ValueError(f"{name} must be in {interval}{' ' + detail if detail else ''}; got {x!r}")


__all__ += ["as_in_interval"]


def as_pair(value, name, labels=("low", "high"), *, minimum=None, strict=False):
    """Return `value` as an increasing pair of finite floats ``(low, high)``, or raise.

    The one check of the bounds, bands, limits and windows given as two
    numbers in order.

    Parameters
    ----------
    value : sequence of two real numbers
        The argument (a list, tuple or array; not a set, whose order is not
        the one written).
    name : str
        Argument name used in the messages.
    labels : (str, str)
        What the two numbers are, as the message says them (``("start",
        "end")``).
    minimum : float, optional
        A bound on the first number: ``minimum <= low`` (``<`` if `strict`).
    strict : bool
        Whether `minimum` itself is refused.

    Returns
    -------
    (float, float)

    Raises
    ------
    TypeError
        If `value` is not two real numbers.
    ValueError
        If a number is not finite, or they are not in order
        (``"rate_bounds must satisfy 0 < low < high; got (2, 1)"``).

    Examples
    --------
    >>> as_pair([0.0, 0.5], "band", ("omega_min", "omega_max"), minimum=0.0)
    (0.0, 0.5)
    >>> as_pair((2.0, 1.0), "rate_bounds", minimum=0.0, strict=True)
    Traceback (most recent call last):
    ...
    ValueError: rate_bounds must satisfy 0 < low < high; got (2.0, 1.0)
    """
    lo, hi = labels
    low, high = (as_finite_scalar(v, name) for v in as_sequence(
        value, name, f"a pair ({lo}, {hi})", length=2, ordered=True))
    floor = "" if minimum is None else f"{minimum:g} {'<' if strict else '<='} "
    if not low < high or (minimum is not None and (low <= minimum if strict else low < minimum)):
        raise ValueError(f"{name} must satisfy {floor}{lo} < {hi}; got {value!r}")
    return low, high


__all__ += ["as_pair"]


def as_uniform_times(value, name, *, min_length=2, from_zero=False, detail="",
                     nonnegative=True):
    """Return sorted times (:func:`as_sorted_times`) that are uniformly spaced, or raise.

    Parameters
    ----------
    value : array_like, shape (N,)
        The times [s].
    name : str
        Argument name used in the messages.
    min_length : int
        Fewest samples accepted.
    from_zero : bool
        Also require the first time to be 0 (a response's `timepts`).
    detail : str, optional
        A hint written after the tolerance in the message (e.g. ``"a gap
        in the data?"``).
    nonnegative : bool
        Whether the times must be >= 0 (default; False: a record's times
        from before a trigger).

    Returns
    -------
    ndarray, shape (N,)
        The times, every spacing within
        :data:`~unsteady_ss._defaults.UNIFORM_SPACING_RTOL` of the mean
        (and the float64 resolution of the times, :func:`uniform_step`).

    Raises
    ------
    TypeError, ValueError
        As :func:`as_sorted_times`; ValueError for a first time other than
        0 (with `from_zero`), or naming the smallest and the largest
        spacing if they are not uniform.
    """
    t = as_sorted_times(value, name, min_length=min_length, nonnegative=nonnegative)
    if from_zero and t[0] != 0.0:
        raise ValueError(f"{name} must start at 0; got {float(t[0])!r}")
    if uniform_step(t) is None:
        h = np.diff(t)
        hint = f"; {detail}" if detail else ""
        raise ValueError(f"{name} must be uniformly spaced (to {UNIFORM_SPACING_RTOL:g} of the "
                         f"mean spacing{hint}); got spacings from {float(h.min())!r} to "
                         f"{float(h.max())!r}")
    return t


__all__ += ["as_uniform_times"]


def as_frequencies(value, name="omega", *, increasing=False):
    """Return a 1-D array of frequencies > 0 [rad/s], or raise.

    Parameters
    ----------
    value : array_like, shape (N,)
        The frequencies [rad/s].
    name : str
        Argument name used in the messages.
    increasing : bool
        Also require them strictly increasing (:func:`as_sorted_times`), as
        a phase unwrapped along them needs.

    Returns
    -------
    ndarray, shape (N,)

    Raises
    ------
    TypeError, ValueError
        As :func:`as_float_array` (or :func:`as_sorted_times`); ValueError
        naming the first frequency <= 0.
    """
    omega = as_sorted_times(value, name, min_length=1, nonnegative=False) if increasing \
        else as_float_array(value, name, ndim=1)
    if np.any(omega <= 0):
        raise ValueError(f"{name} must be > 0 [rad/s]; got {float(omega[omega <= 0][0])!r}")
    return omega


__all__ += ["as_frequencies"]


def as_builder_params(params, names, what="parameter"):
    """Return a builder call's `params` as ``{name: float}``, or raise naming what is wrong.

    The one check of ``builder(params)`` of the model builders: a mapping,
    every name among the builder's `names`, every value a finite number.

    Parameters
    ----------
    params : Mapping
        ``{name: value}``.
    names : sequence of str
        The names the builder takes.
    what : str
        What a name names, as the message says it (``"parameter"``,
        ``"coefficient"``).

    Returns
    -------
    dict
        ``{name: float}`` in the order of `params`.

    Raises
    ------
    TypeError
        If `params` is not a mapping, or a value is not a real number.
    ValueError
        For a name not among `names`, or a value that is not finite.

    See Also
    --------
    as_instance, as_finite_scalar : the checks of the mapping and of each value.

    Examples
    --------
    >>> as_builder_params({"Cmq": -20}, ("Cmq", "CLa_t"))
    {'Cmq': -20.0}
    >>> as_builder_params({"Cmx": 1.0}, ("Cmq",))
    Traceback (most recent call last):
    ...
    ValueError: unknown parameters ['Cmx']: this builder takes ['Cmq']
    """
    as_instance(params, "params", Mapping, f"a dict of {what} name -> value")
    unknown = [k for k in params if k not in names]
    if unknown:
        raise ValueError(f"unknown parameters {unknown}: this builder takes {list(names)}")
    return {k: as_finite_scalar(v, k) for k, v in params.items()}


__all__ += ["as_builder_params"]


def as_keys(value, name, allowed, required=()):
    """Return the mapping `value` if its keys are among `allowed` and hold `required`, or raise.

    Parameters
    ----------
    value : Mapping
        A table (a parsed TOML or JSON object).
    name : str
        Where the table is, as the messages say it (``"[lateral]"``); empty
        for a whole document (the messages then name no place).
    allowed : sequence of str
        The keys the table may have.
    required : sequence of str or tuple of str
        The keys it must have; a tuple is alternatives, one of which it
        must have (``("density", "altitude")``).

    Returns
    -------
    Mapping
        `value` itself.

    Raises
    ------
    TypeError
        If `value` is not a mapping.
    ValueError
        Listing the unknown keys (and the allowed ones), or the missing ones
        (alternatives joined by ``or``).

    See Also
    --------
    as_table : A table read by a schema of its keys.

    Examples
    --------
    >>> as_keys({"mass": 1.0}, "[airframe]", ("mass", "span"), ("mass",))
    {'mass': 1.0}
    >>> as_keys({"density": 1.2}, "[condition]", ("density", "altitude", "airspeed"),
    ...         (("density", "altitude"), "airspeed"))
    Traceback (most recent call last):
    ...
    ValueError: missing keys ['airspeed'] in [condition]
    """
    as_instance(value, name or "the document", Mapping, "a table")
    where = f" in {name}" if name else ""
    unknown = sorted(set(value) - set(allowed))
    if unknown:
        raise ValueError(f"unknown keys {unknown}{where}; allowed are {', '.join(allowed)}")
    missing = _missing_keys(value, required)
    if missing:
        raise ValueError(f"missing keys {missing}{where}")
    return value


def _missing_keys(value, required):
    """The `required` keys (:func:`as_keys`) that `value` lacks, alternatives joined by ``or``."""
    return [" or ".join(keys) for keys in ((k,) if isinstance(k, str) else k for k in required)
            if not set(keys) & set(value)]


def as_table(value, name, schema):
    """Return the table `value` read by `schema`, each entry by its validator, or raise.

    The one reader of configuration tables: what each key holds is a row of
    `schema`, and every refusal names the key at fault by its path
    (``data.columns``, ``parameters['Cmq']``).

    Parameters
    ----------
    value : Mapping
        The table (a parsed TOML or JSON object).
    name : str
        Its path in the messages (empty for a whole document).
    schema : dict
        ``{key: reader}``, ``"key?"`` for an optional key; or ``{"*":
        reader}``, a nonempty table of any keys each read by `reader`. A
        reader is a validator called as ``reader(entry, path)`` (such as
        :func:`as_finite_scalar` or :func:`as_flag`), or a dict: a
        sub-table read by this function.

    Returns
    -------
    dict
        ``{key: what its reader returned}`` in the order of `value`.

    Raises
    ------
    TypeError, ValueError
        For a table that is not a table, unknown or missing keys
        (:func:`as_keys`), or what a reader refuses, naming the key's path.

    See Also
    --------
    as_keys : The check of a table's keys.

    Examples
    --------
    >>> schema = {"gain": as_finite_scalar, "limits?": {"*": as_finite_scalar}}
    >>> as_table({"gain": 2, "limits": {"low": -1}}, "", schema)
    {'gain': 2.0, 'limits': {'low': -1.0}}
    >>> as_table({"gain": 2, "limits": {"low": "-1"}}, "", schema)
    Traceback (most recent call last):
    ...
    TypeError: limits['low'] must be a real number; got str
    """
    if "*" in schema:
        as_instance(value, name, Mapping, "a nonempty table", nonempty=True)
        return {k: _entry(v, f"{name}[{k!r}]", schema["*"]) for k, v in value.items()}
    keys = {key.removesuffix("?"): key for key in schema}
    as_keys(value, name, tuple(keys), [k for k, key in keys.items() if k == key])
    return {k: _entry(v, f"{name}.{k}" if name else k, schema[keys[k]]) for k, v in value.items()}


def _entry(value, name, reader):
    """One entry of :func:`as_table`: a sub-table, or what its validator returns."""
    return as_table(value, name, reader) if isinstance(reader, dict) else reader(value, name)


__all__ += ["as_keys", "as_table"]
