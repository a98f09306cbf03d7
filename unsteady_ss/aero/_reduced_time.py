"""Nondimensional time: wing half-chords travelled (Eq. 11).

This module documents the package's time variable; its one factor ``2U/c``
is :attr:`unsteady_ss.TimeBase.rate` (:func:`half_chord_rate` returns it).
Everywhere, ``s`` (or "half-chord
time") means

.. math:: s = \\frac{U t}{c_w / 2} = \\frac{2 U t}{c_w},

the distance the aircraft has travelled, in wing half-chords, since the start
of the motion (Wells & Queijo 1978, Eq. 11; the same "number of semichords
travelled" as Wagner's and R. T. Jones's). A rate ``p`` in half-chord time
(a Laplace variable or a reduced frequency ``omega = k``) becomes ``p * 2U/c``
per second.
"""

from __future__ import annotations

from .._timebase import half_chord_rate
from .._validation import as_float_array

__all__ = ["half_chord_rate", "reduced_time", "time_from_reduced"]


def reduced_time(t, airspeed, chord):
    """Return the wing half-chords travelled in time `t`, ``s = 2 U t / c`` (Eq. 11).

    Parameters
    ----------
    t : array_like
        Time [s] (any finite value: a time before the start is negative).
    airspeed : float
        True airspeed ``U`` [m/s], in ``AIRSPEED_RANGE`` (1e-3 to 1e4).
    chord : float
        Wing mean chord ``c`` [m], in ``CHORD_RANGE``.

    Returns
    -------
    ndarray
        ``s`` (dimensionless), same shape as `t`.

    Raises
    ------
    TypeError
        If `t` is not real numbers, or a scalar is not a real number.
    ValueError
        If `t` is not finite, or `airspeed` or `chord` is out of its range.

    See Also
    --------
    time_from_reduced : the inverse.
    unsteady_ss.half_chord_rate : the factor ``2 U / c`` [1/s].
    unsteady_ss.TimeBase.seconds : a model's time base in seconds.

    Examples
    --------
    At 50 m/s a 1.5 m chord is travelled 66.7 times a second:

    >>> import unsteady_ss as us
    >>> us.reduced_time([0.0, 0.15], airspeed=50.0, chord=1.5)
    array([ 0., 10.])
    """
    t = as_float_array(t, "t", allow_empty=True)
    return t * half_chord_rate(airspeed, chord)  # Eq. 11


def time_from_reduced(s, airspeed, chord):
    """Return the time [s] taken to travel `s` wing half-chords, ``t = s c / (2 U)`` (Eq. 11).

    Parameters
    ----------
    s : array_like
        Wing half-chords travelled (dimensionless).
    airspeed : float
        True airspeed ``U`` [m/s], in ``AIRSPEED_RANGE`` (1e-3 to 1e4).
    chord : float
        Wing mean chord ``c`` [m], in ``CHORD_RANGE``.

    Returns
    -------
    ndarray
        ``t`` [s], same shape as `s`.

    Raises
    ------
    TypeError
        If `s` is not real numbers, or a scalar is not a real number.
    ValueError
        If `s` is not finite, or `airspeed` or `chord` is out of its range.

    See Also
    --------
    reduced_time : the inverse.
    unsteady_ss.half_chord_rate : the factor ``2 U / c`` [1/s].

    Examples
    --------
    >>> import unsteady_ss as us
    >>> us.time_from_reduced([10.0, 20.0], airspeed=50.0, chord=1.5)
    array([0.15, 0.3 ])
    """
    s = as_float_array(s, "s", allow_empty=True)
    return s / half_chord_rate(airspeed, chord)  # Eq. 11
