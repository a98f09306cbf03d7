"""Checks shared by the plot functions of the paper layer (plotting, gust_plotting)."""

from __future__ import annotations

from .._validation import as_instance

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

    See Also
    --------
    unsteady_ss.paper.plotting : The plots that use it.

    Examples
    --------
    >>> from unsteady_ss.paper._plot_checks import check_data
    >>> from unsteady_ss.paper.figures import Fig3Data
    >>> try:
    ...     check_data({"s": []}, Fig3Data, "fig3_data")
    ... except TypeError as exc:
    ...     print(exc)
    data must be a Fig3Data (from fig3_data); got dict
    """
    as_instance(data, "data", cls, f"a {cls.__name__} (from {source})")
