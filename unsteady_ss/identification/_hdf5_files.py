"""The datasets of an HDF5 file (``.h5``, ``.hdf5``, ``.he5``), as the columns of a record.

Read by h5py, the ``hdf5`` extra. A column is a dataset named by its path
in the file (``"alpha"``, ``"/flight/run1/alpha"``; a path without the
leading ``/`` is from the root). Each must be a real numeric vector
(``N``, ``N x 1`` or ``1 x N``: integers or floats, not bool, enumerations,
strings, complex or compound types), all of one length. Its ``units``
attribute (or ``unit``; bytes or text, a common HDF5 convention) is the
unit it declares, read by the caller as a bracketed header unit.

Nothing is read before it is checked: the datasets named only (the file's
others are listed in a message, never read), each one's type, shape and
storage from its metadata first. A dataset that declares more samples
than the file stores (never written, chunks missing: HDF5 would return
its fill value, and allocating a declared 10^12 samples would exhaust the
memory), a virtual dataset or one in external raw files is refused, so
that reading allocates no more than the dataset the file holds (a
compressed one: what its chunks decompress to). Every refusal names the
file and the dataset.
"""

from __future__ import annotations

import math

import numpy as np

from .._optional import optional_module

__all__ = ["HDF5_SUFFIXES", "REAL_DTYPE_KINDS", "UNIT_ATTRIBUTES", "read_hdf5_datasets",
           "check_equal_lengths", "stored_samples"]

#: numpy dtype kinds a signal may hold: signed and unsigned integers,
#: floats. Not bool, complex, text or objects (nor, of a MAT file, MATLAB's
#: logical, cells and structs).
REAL_DTYPE_KINDS = "iuf"

#: The suffixes (lower case) of the files read as HDF5.
HDF5_SUFFIXES = (".h5", ".hdf5", ".he5")

#: The attributes of a dataset that may declare its unit, in this order.
UNIT_ATTRIBUTES = ("units", "unit")

#: The most dataset paths a message lists (the number of the others is given).
LISTED_DATASETS = 30


def read_hdf5_datasets(path, names):
    """Return the datasets `names` of the HDF5 file `path` and the units they declare.

    Parameters
    ----------
    path : pathlib.Path
        The file (checked by the caller).
    names : list of str
        The datasets' paths in the file, all of one length.

    Returns
    -------
    values : dict of str -> numpy.ndarray
        ``{name: 1-D float array}``.
    units : dict of str -> str
        ``{name: unit}`` of the datasets whose ``units`` (or ``unit``)
        attribute names one (stripped, not empty).

    Raises
    ------
    ValueError
        Naming the file: one that is no HDF5 file; naming the dataset
        besides: a path the file lacks (its datasets listed), a group, a
        link to nowhere, a dataset that is no real numeric vector, of
        another length than the first, stored short of its declared shape,
        virtual or external, one that cannot be read, or a units attribute
        that is no text or contradicts the other.
    ImportError
        Without h5py, naming the file and the ``hdf5`` extra.
    """
    try:
        h5py = optional_module("h5py")
    except ImportError as exc:
        raise ImportError(f"{path.name} is an HDF5 file: reading it {exc}") from exc
    try:
        fh = h5py.File(path, "r")
    except (OSError, ValueError) as exc:
        raise ValueError(f"path {str(path)!r} cannot be read as an HDF5 file: {exc}") from exc
    with fh:
        datasets = {name: _dataset(fh, name, path.name, h5py) for name in names}
        check_equal_lengths({name: node.size for name, node in datasets.items()}, "dataset",
                             path.name)
        for name, node in datasets.items():
            _check_storage(node, name, path.name)
        units = {name: unit for name, node in datasets.items()
                 if (unit := _declared_unit(node, name, path.name, h5py)) is not None}
        values = {name: _samples(node, name, path.name).ravel()
                  for name, node in datasets.items()}
    return values, units


def check_equal_lengths(sizes, what, file_name):
    """Refuse a `what` (``"dataset"``, ``"variable"``) of `file_name` of another size than the
    first (`sizes`: ``{name: size}``), for the HDF5 and the MAT reader: the samples of one time."""
    first = next(iter(sizes))
    for name, size in sizes.items():
        if size != sizes[first]:
            raise ValueError(f"{what} {name!r} of {file_name} has {size} samples; {first!r} has "
                             f"{sizes[first]}")


def stored_samples(node, name, file_name):
    """Return the samples of the h5py dataset `node` as float64, of its shape, checked first.

    Parameters
    ----------
    node : h5py.Dataset
        A dataset of real numbers (a dtype kind of :data:`REAL_DTYPE_KINDS`)
        and a dataspace (not null).
    name, file_name : str
        The dataset and the file, for messages.

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    ValueError
        Naming the dataset and the file: one that the file stores short of
        its declared shape (never written, chunks missing), virtual or in
        external raw files (nothing is read, nothing allocated), or one
        that cannot be read.
    """
    _check_storage(node, name, file_name)
    return _samples(node, name, file_name)


def _dataset(fh, name, file_name, h5py):
    """The dataset at `name`, its type and shape checked (nothing read), or ValueError."""
    root = bool(name) and not name.strip("/")  # "/": the root group, which no link names
    link = h5py.HardLink() if root else fh.get(name, getlink=True)
    if link is None:
        raise ValueError(f"{file_name} has no dataset {name!r}; {_listing(fh, name, h5py)}")
    try:
        node = fh["/" if root else name]
    except (KeyError, OSError, ValueError) as exc:
        if isinstance(link, h5py.SoftLink):
            what = f"a soft link to {link.path!r}, which is not in the file"
        elif isinstance(link, h5py.ExternalLink):
            what = (f"an external link to {link.path!r} in the file {link.filename!r}, which "
                    "cannot be opened")
        else:
            what = "an object that cannot be opened"
        raise ValueError(f"dataset {name!r} of {file_name} is {what} ({exc})") from exc
    if isinstance(node, h5py.Group):
        members = sorted(node)
        raise ValueError(f"{name!r} of {file_name} is a group, not a dataset; it holds "
                         f"{_shortened(members)}")
    if not isinstance(node, h5py.Dataset):
        raise ValueError(f"{name!r} of {file_name} is a {type(node).__name__}, not a dataset")
    what = _type_fault(node.dtype, h5py)
    if what is not None:
        raise ValueError(f"dataset {name!r} of {file_name} must hold real numbers (integers or "
                         f"floats); it holds {what}")
    shape = node.shape
    if shape is None or shape == ():
        raise ValueError(f"dataset {name!r} of {file_name} must be a vector of samples; it is "
                         f"{'empty (a null dataspace)' if shape is None else 'a scalar'}")
    if len(shape) > 2 or sum(n > 1 for n in shape) > 1:
        raise ValueError(f"dataset {name!r} of {file_name} must be a vector (N, N x 1 or "
                         f"1 x N); it is {' x '.join(map(str, shape))}")
    return node


def _type_fault(dtype, h5py):
    """What a dataset of `dtype` holds if that is no real number, else None."""
    if dtype.names is not None:
        return f"a compound type of fields {list(dtype.names)}"
    if dtype.subdtype is not None:
        return f"arrays of {dtype.subdtype[1]} per element"
    if h5py.check_string_dtype(dtype) is not None:
        return "strings"
    if h5py.check_vlen_dtype(dtype) is not None:
        return "variable-length sequences"
    if h5py.check_enum_dtype(dtype) is not None:
        return f"an enumeration of {sorted(h5py.check_enum_dtype(dtype))}"
    if dtype.kind not in REAL_DTYPE_KINDS:
        return {"b": "bools", "c": f"complex numbers ({dtype})"}.get(dtype.kind, str(dtype))
    return None


def _check_storage(node, name, file_name):
    """ValueError if the file stores less of `node` than its shape declares (nothing read).

    A chunked dataset must have all its chunks written; any other must
    store at least its declared bytes (a compact one always does).
    """
    if node.is_virtual or node.external:
        where = "a virtual dataset" if node.is_virtual else "stored in external raw files"
        raise ValueError(f"dataset {name!r} of {file_name} is {where}: its samples are not in "
                         "the file; copy them into it")
    stored, needed, unit = _storage(node)
    if stored < needed:
        raise ValueError(f"dataset {name!r} of {file_name} declares {node.size} samples but the "
                         f"file stores {stored} of its {needed} {unit} (never written, or "
                         "written in part); it is not read")


def _storage(node):
    """``(stored, needed, unit)``: the chunks (``"chunks"``) of a chunked dataset that the file
    holds and its shape needs, else the bytes (``"bytes"``) stored and declared."""
    if node.chunks is not None:
        return (node.id.get_num_chunks(),
                math.prod(-(-n // c) for n, c in zip(node.shape, node.chunks)), "chunks")
    return node.id.get_storage_size(), node.size * node.dtype.itemsize, "bytes"


def _declared_unit(node, name, file_name, h5py):
    """The unit of `node`'s units attribute (:data:`UNIT_ATTRIBUTES`), or None."""
    found = {}
    for key in UNIT_ATTRIBUTES:
        if key not in node.attrs:
            continue
        attr = node.attrs.get_id(key)
        if (h5py.check_string_dtype(attr.dtype) is None or attr.shape not in ((), (1,))
                or attr.get_storage_size() > 1024):
            raise ValueError(f"the {key!r} attribute of dataset {name!r} of {file_name} must be "
                             f"one string (a unit); it is {attr.dtype} of shape {attr.shape}")
        value = np.ravel(node.attrs[key])[0]
        try:
            value = value.decode("utf-8") if isinstance(value, bytes) else str(value)
        except UnicodeDecodeError as exc:
            raise ValueError(f"the {key!r} attribute of dataset {name!r} of {file_name} is not "
                             f"UTF-8 text ({exc.reason})") from exc
        if value.strip("\0 \t"):
            found[key] = value.strip("\0 \t")
    if len(set(found.values())) > 1:
        raise ValueError(f"dataset {name!r} of {file_name} declares two units: "
                         + ", ".join(f"{k}={v!r}" for k, v in found.items()))
    return next(iter(found.values()), None)


def _samples(node, name, file_name):
    """The samples of the checked dataset `node`, read into one float64 array of its shape."""
    out = np.empty(node.shape, dtype=float)
    if out.size:
        try:  # HDF5 converts to float64 as it reads: no copy in the file's type
            node.read_direct(out)
        except (OSError, ValueError, TypeError) as exc:
            raise ValueError(f"dataset {name!r} of {file_name} cannot be read: {exc} (damaged, "
                             "or compressed by a filter h5py lacks?)") from exc
    return out


def _listing(fh, name, h5py):
    """The file's datasets, for a message about the missing `name`."""
    found = []
    fh.visititems(lambda key, obj: found.append("/" + key)
                  if isinstance(obj, h5py.Dataset) else None)
    leaf = name.rstrip("/").rsplit("/", 1)[-1]
    alike = [p for p in found if p.rsplit("/", 1)[-1] == leaf]
    hint = f" (a dataset {leaf!r} is at {_shortened(alike)})" if alike else ""
    return f"its datasets are {_shortened(sorted(found))}{hint}"


def _shortened(items):
    """`items` as a list, the first :data:`LISTED_DATASETS` and the number of the others."""
    if len(items) <= LISTED_DATASETS:
        return str(list(items))
    return f"{list(items[:LISTED_DATASETS])} and {len(items) - LISTED_DATASETS} more"
