"""The variables of a MATLAB ``.mat`` file, as the columns of a flight-test record.

Version 4 and 5 files (MATLAB's ``save`` up to ``-v7``, compressed or
not) are read by :func:`scipy.io.loadmat`; version 7.3 files (HDF5,
``save -v7.3``) need h5py, the ``hdf5`` extra. Each variable read must be
a real numeric vector (``N``, ``1 x N`` or ``N x 1``); MATLAB's logical,
char, cell, struct and complex variables are refused, naming the
variable.

A file is not trusted: before scipy reads a v4 / v5 file its layout is
checked (:func:`_check_v4`, :func:`_check_v5`; the formats of MathWorks'
"MAT-File Format", R2024a, Ch. 1), because scipy allocates the byte count
that a damaged size field declares and reads past a variable's end (a
variable flagged complex but holding one part crashes the interpreter).
Every element must lie within its variable and the file, and a variable
to be read must hold exactly its dimensions' elements, of a numeric type.
A v7.3 variable may not declare more data than its stored bytes could
expand to (:data:`MAX_EXPANSION`), so that a small file cannot make the
reader allocate gigabytes. Any other fault of the file that the readers
meet is a ValueError naming the file.
A v7.3 variable is read only once its storage is checked, as an HDF5
file's dataset is (one declaring more than the file stores is refused
before anything is allocated).
"""

from __future__ import annotations

import math
import struct
import zlib

import numpy as np
import scipy.io
import scipy.io.matlab

from .._optional import optional_module
from ._hdf5_files import REAL_DTYPE_KINDS, check_equal_lengths, stored_samples

__all__ = ["MAT_NUMERIC_CLASSES", "read_mat_variables"]

#: MATLAB classes of a v7.3 variable that hold numbers (its ``MATLAB_class``).
MAT_NUMERIC_CLASSES = ("double", "single", "int8", "uint8", "int16", "uint16", "int32",
                       "uint32", "int64", "uint64")


#: The most a deflate stream expands (zlib's bound, 1032:1), and the bytes of a
#: v7.3 variable allowed beyond that: a v7.3 variable of more elements than
#: its stored bytes times this (plus this slack) is refused before reading.
MAX_EXPANSION, EXPANSION_SLACK = 1032, 2**16

#: MAT v5 data types (miINT8 ... miUINT64, miSINGLE, miDOUBLE) a numeric
#: variable's real or imaginary part may be stored in, with their sizes.
_V5_NUMERIC = {1: 1, 2: 1, 3: 2, 4: 2, 5: 4, 6: 4, 7: 4, 9: 8, 12: 8, 13: 8}
_V5_MATRIX, _V5_COMPRESSED = 14, 15
#: MAT v5 array classes that hold numbers (mxDOUBLE_CLASS ... mxUINT64_CLASS).
_V5_NUMERIC_CLASSES = range(6, 16)
#: MAT v4 precisions (the P of the type code MOPT) and their sizes.
_V4_SIZES = {0: 8, 1: 4, 2: 4, 3: 2, 4: 2, 5: 1}


class _Damaged(ValueError):
    """A MAT file whose layout is not what its fields declare."""


def read_mat_variables(path, names):
    """Return ``{name: 1-D float array}`` of the variables `names` of the MAT file `path`.

    Parameters
    ----------
    path : pathlib.Path
        The file (checked by the caller).
    names : list of str
        The variables to read, all of one length.

    Returns
    -------
    dict of str -> numpy.ndarray

    Raises
    ------
    ValueError
        Naming the file: one that cannot be read as a MAT file; naming the
        variable: one the file lacks, one that is no real numeric vector,
        or one of another length than the first.
    ImportError
        For a v7.3 (HDF5) file without h5py, naming the file and the extra.
    """
    try:
        major, _ = scipy.io.matlab.matfile_version(str(path))
    except Exception as exc:  # of a text or damaged file: OSError, ValueError, IndexError...
        raise ValueError(f"path {str(path)!r} cannot be read as a MAT file: {exc}") from exc
    raw = _hdf5_variables(path, names) if major == 2 else _v5_variables(path, names, major)
    values = {}
    for name in names:
        if name not in raw:
            raise ValueError(f"{path.name} has no variable {name!r}; its variables are "
                             f"{sorted(raw)}")
        values[name] = _vector(raw[name], name, path.name)
    check_equal_lengths({name: v.size for name, v in values.items()}, "variable", path.name)
    return values


def _v5_variables(path, names, major):
    """The variables of a v4/v5 file (all of them listed, those of `names` loaded).

    The layout is checked first; scipy's readers then meet only files whose
    sizes hold, and any other fault they raise is a ValueError naming the file.
    """
    try:
        raw = path.read_bytes()
        (_check_v4 if major == 0 else _check_v5)(raw, set(names))
        listed = [entry[0] for entry in scipy.io.whosmat(str(path))]
        loaded = scipy.io.loadmat(str(path), variable_names=list(names), squeeze_me=False)
    except _Damaged as exc:
        raise ValueError(f"path {str(path)!r} is a damaged MAT file: {exc}") from None
    except Exception as exc:  # scipy's readers raise what they meet: zlib, struct, index...
        raise ValueError(f"path {str(path)!r} cannot be read as a MAT file: "
                         f"{type(exc).__name__}: {exc}") from exc
    return {name: loaded.get(name) for name in listed}


def _check_v4(raw, names):
    """Every v4 variable's header, name and data within the file, of a known type code."""
    at = 0
    while at < len(raw):
        if at + 20 > len(raw):
            raise _Damaged(f"a variable header at byte {at} is cut short")
        code, rows, cols, imag, size = _v4_header(raw, at)
        precision = code % 100 // 10
        if not 0 <= code < 5000 or precision not in _V4_SIZES or min(rows, cols, size) < 0 \
                or imag not in (0, 1):
            raise _Damaged(f"the variable header at byte {at} is no v4 header")
        data = rows * cols * _V4_SIZES[precision] * (1 + imag)
        at += 20 + size + data
        if at > len(raw):
            raise _Damaged(f"a variable declares {data} bytes of data beyond the file's end")


def _v4_header(raw, at):
    """The five int32 of the v4 variable header at byte `at` (type code, rows, columns,
    imaginary flag, name length), little-endian if its type code read so is below 5000
    (scipy's own test of the byte order), else big-endian."""
    order = "<" if struct.unpack_from("<i", raw, at)[0] in range(0, 5000) else ">"
    return struct.unpack_from(f"{order}5i", raw, at)


def _check_v5(raw, names):
    """Every v5 variable within the file; a variable of `names`, its parts as declared."""
    for kind, body, at in _v5_elements(raw):
        if kind == _V5_MATRIX:
            _check_matrix(body, names, at)


def _v5_elements(raw):
    """The v5 file's top-level elements ``(type, data, byte offset)``, compressed ones inflated.

    Each element's tag is read by :func:`_tag` (its data within the file).
    """
    at = 128
    while at < len(raw):
        kind, size, start = _tag(raw, at, len(raw))
        after = start + size if kind == _V5_COMPRESSED else _aligned(start + size)
        body = raw[start:start + size]
        if kind == _V5_COMPRESSED:  # a whole element, deflated (not padded)
            body = _inflated(body, at)
            kind, size, inner = _tag(body, 0, len(body))
            body = body[inner:inner + size]
        yield kind, body, at
        at = after


def _aligned(end):
    """The byte offset of the element after data ending at `end`: v5 pads to 8 bytes."""
    return end + (-end % 8)


def _inflated(data, at):
    try:
        return zlib.decompress(data)
    except zlib.error as exc:
        raise _Damaged(f"the compressed variable at byte {at} cannot be inflated ({exc})") from None


def _tag(raw, at, end):
    """``(type, bytes, data start)`` of the element at `at` (its data within `end`)."""
    if at + 8 > end:
        raise _Damaged(f"an element at byte {at} is cut short")
    kind, size = struct.unpack_from("<II", raw, at)
    if kind >> 16:  # the small data element: bytes in the upper half, data in the tag
        kind, size, start = kind & 0xFFFF, kind >> 16, at + 4
        if size > 4:
            raise _Damaged(f"the small element at byte {at} declares {size} bytes")
        return kind, size, start
    if at + 8 + size > end:
        raise _Damaged(f"the element at byte {at} declares {size} bytes beyond its end")
    return kind, size, at + 8


def _check_matrix(body, names, at):
    """A v5 matrix's flags, dimensions and name; if it is to be read, its numeric parts."""
    parts, offset = _matrix_header(body)
    if len(parts) < 3 or parts[0][0] != 6 or len(parts[0][1]) < 8 or parts[1][0] != 5 \
            or parts[2][0] not in (1, 2):
        raise _Damaged(f"the variable at byte {at} has no flags, dimensions and name")
    name, klass, flags, dims = _matrix_fields(parts)
    if name not in names or klass not in _V5_NUMERIC_CLASSES:
        return  # read by its header only, or refused by its class when read
    count = math.prod(dims) if all(n >= 0 for n in dims) else -1
    for part in ("real", "imaginary")[:1 + bool(flags & 0x08)]:
        if offset >= len(body):
            raise _Damaged(f"variable {name!r} has no {part} part")
        kind, size, start = _tag(body, offset, len(body))
        if kind not in _V5_NUMERIC or size != count * _V5_NUMERIC[kind]:
            raise _Damaged(f"the {part} part of variable {name!r} is not its {dims} numbers")
        offset = _aligned(start + size)


def _matrix_fields(parts):
    """A whole v5 matrix header's name, class, flags and dimensions (of :func:`_matrix_header`)."""
    klass, flags = parts[0][1][0], parts[0][1][1]
    dims = struct.unpack_from(f"<{len(parts[1][1]) // 4}i", parts[1][1])
    return parts[2][1].decode("latin-1"), klass, flags, dims


def _matrix_header(body):
    """The first three sub-elements of a v5 matrix, ``[(type, data)]`` (its flags, dimensions
    and name if it is whole), and the byte offset after them."""
    parts, offset = [], 0
    while offset < len(body) and len(parts) < 3:
        kind, size, start = _tag(body, offset, len(body))
        parts.append((kind, body[start:start + size]))
        offset = _aligned(start + size)
    return parts, offset


def _hdf5_variables(path, names):
    """The variables of a v7.3 (HDF5) file, by h5py."""
    try:
        h5py = optional_module("h5py")
    except ImportError as exc:
        raise ImportError(f"{path.name} is a MATLAB v7.3 (HDF5) file: reading it {exc}; or save "
                          "it with save -v7 in MATLAB") from exc
    try:
        with h5py.File(path, "r") as fh:
            return {key: _hdf5_value(fh[key], key in names, h5py, path.name)
                    for key in fh if not key.startswith("#")}
    except _Damaged as exc:
        raise ValueError(f"path {str(path)!r} is a damaged MAT file: {exc}") from None
    except Exception as exc:  # h5py raises what HDF5 meets: OSError, KeyError, RuntimeError...
        raise ValueError(f"path {str(path)!r} cannot be read as a MAT v7.3 file: "
                         f"{type(exc).__name__}: {exc}") from exc


def _hdf5_value(node, wanted, h5py, file_name):
    """A v7.3 variable's samples if `wanted` and numeric; else what it is (a class name).

    MATLAB stores char as uint16 and logical as uint8: its ``MATLAB_class``
    attribute, not the dtype, says whether a variable holds numbers; a
    complex variable is a compound of its real and imaginary parts, an
    empty one (``MATLAB_empty``) holds its dimensions.
    """
    matlab_class = node.attrs.get("MATLAB_class", b"") if isinstance(node, h5py.Dataset) else b""
    matlab_class = matlab_class.decode() if isinstance(matlab_class, bytes) else str(matlab_class)
    if not wanted or matlab_class not in MAT_NUMERIC_CLASSES:
        return f"MATLAB class {matlab_class or type(node).__name__}"
    if node.dtype.kind not in REAL_DTYPE_KINDS or node.shape is None:
        return f"MATLAB class {matlab_class}, {'complex' if node.dtype.names else node.dtype}"
    if node.attrs.get("MATLAB_empty", 0):
        return f"MATLAB class {matlab_class}, an empty array"
    stored = node.id.get_storage_size()
    if node.size * node.dtype.itemsize > MAX_EXPANSION * stored + EXPANSION_SLACK:
        raise _Damaged(f"variable {node.name.lstrip('/')!r} declares {node.size} elements in "
                       f"{stored} stored bytes")
    try:
        return stored_samples(node, node.name.lstrip("/"), file_name)
    except ValueError as exc:  # its message names the variable and the file
        raise _Damaged(str(exc)) from None


def _vector(value, name, file_name):
    """`value` as a 1-D float array, or ValueError naming the variable."""
    if not isinstance(value, np.ndarray) or value.dtype.kind not in REAL_DTYPE_KINDS:
        kind = (value.dtype if isinstance(value, np.ndarray)
                else value if isinstance(value, str) else type(value).__name__)
        raise ValueError(f"variable {name!r} of {file_name} must be a real numeric vector; "
                         f"it holds {kind} (logical, char, cell, struct and complex variables "
                         "are not signals)")
    if sum(n > 1 for n in value.shape) > 1:
        raise ValueError(f"variable {name!r} of {file_name} must be a vector (N, 1 x N or "
                         f"N x 1); it is {' x '.join(map(str, value.shape))}")
    return value.astype(float).ravel()
