"""Checks shared by the plot functions of the paper layer (plotting, gust_plotting)."""

from __future__ import annotations

__all__ = ["check_data"]


def check_data(data, cls, source):
    """Refuse a record of another figure (it would fail on a missing attribute, or draw it).

    Parameters
    ----------
    data : object
        The record handed to a plot function.
    cls : type
        The record the plot draws.
    source : str
        What makes such a record, for the message.

    Raises
    ------
    TypeError
        If `data` is not a `cls`.
    """
    if not isinstance(data, cls):
        raise TypeError(f"data must be a {cls.__name__} (from {source}); got "
                        f"{type(data).__name__}")
