"""A read-only mapping for results that are cached and shared between callers."""

from __future__ import annotations

from collections.abc import Mapping

__all__ = ["ReadOnlyDict"]


class ReadOnlyDict(Mapping):
    """A mapping that no caller can change (it pickles, copies and compares as a dict).

    Cached results hand the same object to every caller; one caller's
    ``.clear()`` must not empty it for the others. It is not a ``dict``
    subclass, so that ``dict.update(it, ...)`` and ``it.__init__(...)`` cannot
    reach its storage either; ``dict(it)`` is the caller's own, editable copy.
    """

    __slots__ = ("_data",)

    def __init__(self, *args, **kwargs):
        if hasattr(self, "_data"):
            raise TypeError("ReadOnlyDict is read-only; it cannot be filled again")
        object.__setattr__(self, "_data", dict(*args, **kwargs))

    def __getitem__(self, key):
        return self._data[key]

    def __iter__(self):
        return iter(self._data)

    def __len__(self):
        return len(self._data)

    def _refuse(self, *args, **kwargs):
        raise TypeError("ReadOnlyDict is read-only; copy it with dict(...) to change it")

    __setattr__ = __setitem__ = __delitem__ = __ior__ = _refuse
    clear = pop = popitem = setdefault = update = _refuse

    def __or__(self, other):
        return dict(self._data) | dict(other)

    def __reduce__(self):
        return (type(self), (dict(self._data),))

    def __repr__(self):
        return f"{type(self).__name__}({self._data!r})"

    __hash__ = None
