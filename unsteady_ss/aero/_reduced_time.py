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
    """Half-chords travelled in time `t` (Eq. 11).

    Parameters
    ----------
    t : array_like
        Time [s].
    airspeed : float
        True airspeed [m/s].
    chord : float
        Wing mean chord [m].

    Returns
    -------
    ndarray
        ``s = 2 U t / c`` (dimensionless), same shape as `t`.
    """
    t = as_float_array(t, "t", allow_empty=True)
    return t * half_chord_rate(airspeed, chord)  # Eq. 11


def time_from_reduced(s, airspeed, chord):
    """Time [s] taken to travel `s` wing half-chords (inverse of Eq. 11).

    Parameters
    ----------
    s : array_like
        Half-chords travelled.
    airspeed : float
        True airspeed [m/s].
    chord : float
        Wing mean chord [m].

    Returns
    -------
    ndarray
        ``t = s c / (2 U)`` [s].
    """
    s = as_float_array(s, "s", allow_empty=True)
    return s / half_chord_rate(airspeed, chord)  # Eq. 11
