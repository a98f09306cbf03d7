"""Frozen records of the paper's data, and their JSON form derived from their fields.

A *record* is a frozen dataclass made with :func:`record`. Its type
annotations are the one description of its data: the JSON writer
(:func:`to_json`), the JSON schema (:func:`json_schema`) and the validator
(:func:`validate`) all read them, so the three cannot drift apart.

Annotation -> JSON (and schema)
-------------------------------
``float``
    a number; non-finite values (and ``None``) are written as ``null``
    (schema ``"number"``: a number or null).
``int``, ``str``
    an integer, a string (``"int"``, ``"str"``).
``numpy.ndarray``
    a 1-D array of floats: a list of numbers (``["number"]``).
``tuple[X, ...]``, ``list[X]``
    a list of ``X`` (``[X]``).
``dict[str, X]``
    an object whose every value is an ``X`` (``{"*": X}``, nonempty).
a record (or any dataclass, or a ``NamedTuple``)
    an object with one key per field (``{"field": X, ...}``).
``X | None`` (a field's annotation)
    the field is optional: left out of the JSON when ``None``; its schema
    key is marked ``"field?"``.

A field made with :func:`not_written` is kept in memory but not written
(and not in the schema): objects the JSON does not describe (a fit's
constants object, a nested table written elsewhere) or numbers that were
never part of ``results.json``.

Records store 1-D float arrays as read-only copies, ``dict[str, X]`` fields
as :class:`~unsteady_ss._frozen.ReadOnlyDict` and ``tuple[X, ...]`` fields
as tuples (their items likewise), so that a record is frozen all the way
down its own fields (objects of other classes are stored as given).
"""

from __future__ import annotations

import dataclasses
import functools
import math
import types
import typing

import numpy as np

from .._frozen import ReadOnlyDict
from .._validation import as_flag

__all__ = ["ANY", "INT", "NUMBER", "STR", "WRITTEN", "json_schema", "not_written", "record",
           "to_json", "validate", "written_fields"]

#: Schema of a JSON number or null (a non-finite float).
NUMBER = "number"
#: Schema of a JSON integer.
INT = "int"
#: Schema of a JSON string.
STR = "str"
#: Schema that accepts anything (kept for hand-written schemas).
ANY = "any"

#: Field-metadata key: ``False`` keeps a field out of the JSON and its schema.
WRITTEN = "written"

# Report at most this many violations per list (a wrong array is one mistake).
_MAX_LIST_ERRORS = 20


def record(cls=None, /, **options):
    """Make `cls` a record: a frozen dataclass whose fields describe its JSON.

    Parameters
    ----------
    cls : type
        The class (use as ``@record`` or ``@record(kw_only=True)``).
    **options
        Passed to :func:`dataclasses.dataclass` (``frozen=True`` and
        ``eq=False`` are fixed: arrays have no single truth value).

    Returns
    -------
    type
        The dataclass; its ``__post_init__`` stores every field in its frozen
        form (see the module docstring) before any ``__post_init__`` of `cls`.
    """
    def wrap(cls):
        own = cls.__dict__.get("__post_init__")

        def __post_init__(self):
            for name, hint in _field_types(type(self)).items():
                object.__setattr__(self, name, _freeze(getattr(self, name), hint, name))
            if own is not None:
                own(self)

        cls.__post_init__ = __post_init__
        return dataclasses.dataclass(cls, frozen=True, eq=False, **options)

    return wrap if cls is None else wrap(cls)


def not_written(**options):
    """A record field that is kept in memory but not written to JSON.

    Parameters
    ----------
    **options
        Passed to :func:`dataclasses.field` (e.g. ``default=None``).

    Returns
    -------
    dataclasses.Field
    """
    metadata = {**options.pop("metadata", {}), WRITTEN: False}
    return dataclasses.field(metadata=metadata, **options)


def _is_record(tp):
    """A dataclass or a NamedTuple class."""
    return isinstance(tp, type) and (dataclasses.is_dataclass(tp)
                                     or (issubclass(tp, tuple) and hasattr(tp, "_fields")))


@functools.cache
def _field_types(cls):
    """``{name: annotation}`` of every field of a record class, in order."""
    hints = typing.get_type_hints(cls)
    names = cls._fields if issubclass(cls, tuple) else [f.name for f in dataclasses.fields(cls)]
    return {name: hints[name] for name in names}


@functools.cache
def written_fields(cls):
    """``((name, annotation, optional), ...)`` of the fields written to JSON.

    Parameters
    ----------
    cls : type
        A record class (or any dataclass or NamedTuple class).

    Returns
    -------
    tuple
        ``optional`` is True for an ``X | None`` field (whose annotation is
        then returned as ``X``).
    """
    hidden = set()
    if dataclasses.is_dataclass(cls):
        hidden = {f.name for f in dataclasses.fields(cls) if not f.metadata.get(WRITTEN, True)}
    out = []
    for name, hint in _field_types(cls).items():
        if name not in hidden:
            inner = _optional_of(hint)
            out.append((name, hint if inner is None else inner, inner is not None))
    return tuple(out)


def _optional_of(hint):
    """``X`` of an ``X | None`` annotation, else None."""
    if typing.get_origin(hint) in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(hint) if a is not type(None)]
        if len(args) == 1 and len(typing.get_args(hint)) == 2:
            return args[0]
    return None


def _item_type(hint):
    """``X`` of ``tuple[X, ...]`` or ``list[X]``, else None."""
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin is list and len(args) == 1:
        return args[0]
    if origin is tuple and len(args) == 2 and args[1] is Ellipsis:
        return args[0]
    return None


def _value_type(hint):
    """``X`` of ``dict[str, X]``, else None."""
    if typing.get_origin(hint) is dict and typing.get_args(hint)[0] is str:
        return typing.get_args(hint)[1]
    return None


def _freeze(value, hint, name):
    """`value` of a field annotated `hint`, in its frozen form."""
    inner = _optional_of(hint)
    if inner is not None:
        return None if value is None else _freeze(value, inner, name)
    if hint is np.ndarray:
        if np.iscomplexobj(value):  # a float copy would drop the imaginary part
            raise TypeError(f"{name} must be real numbers; got complex values")
        array = np.array(value, dtype=float)
        if array.ndim != 1:
            raise ValueError(f"{name} must be a 1-D array; got the shape {array.shape}")
        array.flags.writeable = False
        return array
    if _value_type(hint) is not None:
        return ReadOnlyDict({k: _freeze(v, _value_type(hint), f"{name}[{k!r}]")
                             for k, v in value.items()})
    if _item_type(hint) is not None and isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be a sequence; got the string {value!r}")  # not its letters
    if _item_type(hint) is not None and typing.get_origin(hint) is tuple:
        return tuple(_freeze(v, _item_type(hint), f"{name}[{i}]") for i, v in enumerate(value))
    return value


def json_schema(hint):
    """The JSON schema of an annotation (see the module docstring).

    Parameters
    ----------
    hint : type
        ``float``, ``int``, ``str``, ``numpy.ndarray``, ``tuple[X, ...]``,
        ``list[X]``, ``dict[str, X]`` or a record class.

    Returns
    -------
    str, list or dict
        ``"number"``, ``"int"``, ``"str"``; ``[X]`` a list of X; a dict of
        required keys (``"key?"``: optional), or ``{"*": X}``.
    """
    scalar = {float: NUMBER, int: INT, str: STR}
    if hint in scalar:
        return scalar[hint]
    if hint is np.ndarray:
        return [NUMBER]
    if _item_type(hint) is not None:
        return [json_schema(_item_type(hint))]
    if _value_type(hint) is not None:
        return {"*": json_schema(_value_type(hint))}
    if _is_record(hint):
        return {name + ("?" if optional else ""): json_schema(sub)
                for name, sub, optional in written_fields(hint)}
    raise TypeError(f"no JSON form for the annotation {hint!r}")


def to_json(value, hint=None):
    """`value` as plain JSON data (dicts, lists, numbers, strings, None).

    Parameters
    ----------
    value : object
        Of the annotation `hint`.
    hint : type, optional
        Default: the type of `value`, which must then be a record.

    Returns
    -------
    object
        Ready for ``json.dumps(..., allow_nan=False)``.
    """
    hint = type(value) if hint is None else hint
    if hint is float:
        if value is None:
            return None
        if isinstance(value, (bool, str, bytes)):  # float() would take True as 1.0, "2" as 2.0
            raise TypeError(f"expected a number; got {type(value).__name__}")
        x = float(value)
        return x if math.isfinite(x) else None
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise TypeError(f"expected an integer; got {type(value).__name__}")
        return int(value)
    if hint is str:
        if not isinstance(value, str):
            raise TypeError(f"expected a string; got {type(value).__name__}")
        return value
    if hint is np.ndarray:
        array = np.asarray(value, dtype=float)
        if array.ndim != 1:
            raise ValueError(f"expected a 1-D array; got the shape {array.shape}")
        return [to_json(x, float) for x in array.tolist()]
    if _item_type(hint) is not None:
        return [to_json(v, _item_type(hint)) for v in value]
    if _value_type(hint) is not None:
        out = {str(k): to_json(v, _value_type(hint)) for k, v in value.items()}
        if len(out) != len(value):  # e.g. 1 and "1": one would silently replace the other
            raise ValueError(f"keys {list(value)} are not distinct as strings")
        return out
    if _is_record(hint):
        if not isinstance(value, hint):
            raise TypeError(f"expected {hint.__name__}; got {type(value).__name__}")
        return {name: to_json(getattr(value, name), sub)
                for name, sub, optional in written_fields(hint)
                if not (optional and getattr(value, name) is None)}
    raise TypeError(f"no JSON form for the annotation {hint!r}")


def validate(data, schema, path="", *, strict=False):
    """Check JSON data against a schema of :func:`json_schema`'s form.

    Parameters
    ----------
    data : object
        Parsed JSON.
    schema : str, list or dict
        ``"number"`` (a finite number or null), ``"int"``, ``"str"``, ``"any"``;
        ``[X]``; ``{"*": X}`` (nonempty, every value an X); a dict of
        required keys, ``"key?"`` for an optional one.
    path : str
        Name of `data` in the messages.
    strict : bool
        Also report keys that an object's schema does not name (default:
        extra keys are allowed).

    Returns
    -------
    list of str
        One message per violation (empty: valid).
    """
    strict = as_flag(strict, "strict")  # "no" would be a True
    if isinstance(schema, str):
        return _validate_scalar(data, schema, path)
    if isinstance(schema, list):
        if not isinstance(data, list):
            return [f"{path}: expected a list; got {type(data).__name__}"]
        errors = []
        for i, item in enumerate(data):
            errors += validate(item, schema[0], f"{path}[{i}]", strict=strict)
            if len(errors) > _MAX_LIST_ERRORS:
                break
        return errors
    if not isinstance(data, dict):
        return [f"{path}: expected an object; got {type(data).__name__}"]
    if "*" in schema:
        errors = [] if data else [f"{path}: expected a nonempty object"]
        for key, value in data.items():
            errors += validate(value, schema["*"], f"{path}.{key}", strict=strict)
        return errors
    return _validate_object(data, schema, path, strict)


def _validate_scalar(data, schema, path):
    if schema == ANY:
        return []
    if schema == NUMBER:
        if isinstance(data, float) and not math.isfinite(data):  # written null: JSON has none
            return [f"{path}: expected a number or null (JSON has no NaN or Infinity); "
                    f"got {data!r}"]
        ok = data is None or (isinstance(data, (int, float)) and not isinstance(data, bool))
        expected = "a number"
    elif schema == INT:
        ok = isinstance(data, int) and not isinstance(data, bool)
        expected = "an integer"
    elif schema == STR:
        ok, expected = isinstance(data, str), "a string"
    else:
        raise ValueError(f"unknown schema {schema!r}")
    return [] if ok else [f"{path}: expected {expected}; got {type(data).__name__}"]


def _validate_object(data, schema, path, strict):
    errors, named = [], set()
    for key, sub in schema.items():
        name = key[:-1] if key.endswith("?") else key
        named.add(name)
        if name in data:
            errors += validate(data[name], sub, f"{path}.{name}", strict=strict)
        elif name == key:
            errors.append(f"{path}: missing key {name!r}")
    if strict:
        errors += [f"{path}: unexpected key {key!r}" for key in data if key not in named]
    return errors
