"""The package's two time bases: seconds and wing half-chords travelled (Eq. 11).

Every model of the package runs either in seconds or in the nondimensional
time ``s = 2 U t / c_w``, the number of wing half-chords travelled
(Wells & Queijo 1978, Eq. 11; :mod:`unsteady_ss.aero._reduced_time` gives the
conversions of sampled times). A rate in half-chord time times
``2 U / c_w`` is a rate per second; this module is the one place where that
factor is written.
"""

from __future__ import annotations

from ._validation import as_choice, as_in_range, as_positive_scalar

__all__ = ["AIRSPEED_ATTRIBUTE", "AIRSPEED_RANGE", "AIRSPEED_RTOL", "CHORD_RANGE", "TIME_BASES",
           "TIME_BASE_ATTRIBUTE", "airspeed_of", "half_chord_rate", "mark_airspeed",
           "mark_time_base", "model_airspeed", "require_seconds", "resolve_time_base",
           "time_base_of", "time_scale_factor"]

#: The two time bases of a model: seconds, or wing half-chords travelled (Eq. 11).
TIME_BASES = ("seconds", "half_chords")
#: Attribute of every ``control.StateSpace`` built by the package's factories
#: that says its time base (one of :data:`TIME_BASES`); see :func:`time_base_of`.
TIME_BASE_ATTRIBUTE = "time_base"
#: Attribute of the aircraft models (``longitudinal_model``) that records the
#: true airspeed [m/s] they were built at; see :func:`airspeed_of`.
AIRSPEED_ATTRIBUTE = "airspeed"
#: Relative difference beyond which an airspeed given with a model is not
#: the one the model records (:func:`model_airspeed`): only rounding passes.
AIRSPEED_RTOL = 1e-9

#: Airspeeds [m/s] that a time scale may be built from (to orbital speed):
#: beyond, 2U/c over- or underflows what a model in seconds can represent.
AIRSPEED_RANGE = (1e-3, 1e4)
#: Chords [m] that a time scale may be built from (a millimetre to 1 km).
CHORD_RANGE = (1e-3, 1e3)


def half_chord_rate(airspeed, chord):
    """Half-chords travelled per second, ``2 U / c`` [1/s] (Eq. 11).

    Parameters
    ----------
    airspeed : float
        True airspeed ``U`` [m/s], > 0.
    chord : float
        Wing mean chord ``c_w`` [m], > 0.

    Returns
    -------
    float
        ``ds/dt`` [1/s]. A rate in half-chord time times this is a rate
        per second.
    """
    airspeed = as_in_range(as_positive_scalar(airspeed, "airspeed"), "airspeed",
                           *AIRSPEED_RANGE, "m/s")
    chord = as_in_range(as_positive_scalar(chord, "chord"), "chord", *CHORD_RANGE, "m")
    return 2.0 * airspeed / chord  # Eq. 11


def time_scale_factor(airspeed, chord):
    """Factor from half-chord time to seconds: ``2U/c``, or 1 if both are None.

    Parameters
    ----------
    airspeed : float or None
        Airspeed [m/s].
    chord : float or None
        Wing mean chord [m].

    Returns
    -------
    float
        What rates of a half-chord-time model are multiplied by to run in
        seconds (1: stay in half-chord time).
    """
    if airspeed is None and chord is None:
        return 1.0
    if airspeed is None or chord is None:
        missing = "airspeed" if airspeed is None else "chord"
        raise ValueError(f"{missing} must be given with the other to work in seconds; got None")
    return half_chord_rate(airspeed, chord)


def resolve_time_base(time_base, airspeed, chord):
    """A factory's time base, checked against its airspeed and chord.

    Parameters
    ----------
    time_base : {"seconds", "half_chords"} or None
        None means ``"seconds"`` when both `airspeed` and `chord` are given
        (the form callers used before the option existed); with neither it
        is refused, since both time bases are then possible.
    airspeed : float or None
        Airspeed [m/s]; needed by, and only by, ``"seconds"``.
    chord : float or None
        Wing mean chord [m]; likewise.

    Returns
    -------
    (str, float)
        The time base and the factor ``2U/c`` of Eq. 11 that multiplies the
        rates of a half-chord model (1 for ``"half_chords"``).
    """
    if time_base is None:
        if airspeed is None and chord is None:
            raise ValueError(
                "time_base must be 'seconds' (with airspeed and chord) or 'half_chords'; got "
                "None: a model can be built in either, so say which")
        time_base = "seconds"
    as_choice(time_base, "time_base", TIME_BASES)
    if time_base == "half_chords":
        if airspeed is not None or chord is not None:
            given = "airspeed" if airspeed is not None else "chord"
            raise ValueError(f"{given} must be None with time_base='half_chords' (it sets "
                             f"seconds); got {airspeed if airspeed is not None else chord!r}")
        return time_base, 1.0
    if airspeed is None or chord is None:
        missing = "airspeed" if airspeed is None else "chord"
        raise ValueError(f"{missing} must be given with time_base='seconds'; got None")
    return time_base, half_chord_rate(airspeed, chord)


def mark_time_base(sys, time_base):
    """Record `time_base` on `sys` (attribute :data:`TIME_BASE_ATTRIBUTE`) and return it.

    Parameters
    ----------
    sys : control.StateSpace
        A model built by one of the package's factories.
    time_base : {"seconds", "half_chords"}
        Its time base.

    Returns
    -------
    control.StateSpace
        `sys` itself.
    """
    setattr(sys, TIME_BASE_ATTRIBUTE, as_choice(time_base, "time_base", TIME_BASES))
    return sys


def time_base_of(sys):
    """The time base of a model: ``"seconds"``, ``"half_chords"`` or None (not recorded).

    The package's factories record it on every model they build (an
    attribute ``time_base``, kept by ``copy`` and ``pickle``); the results of
    python-control's operations (``feedback``, ``interconnect``, ``sys[i, j]``)
    and systems made by hand do not carry it (None).

    Parameters
    ----------
    sys : object
        Usually a ``control.StateSpace``.

    Returns
    -------
    str or None

    Examples
    --------
    >>> import unsteady_ss as us
    >>> us.time_base_of(us.JONES_WAGNER.to_statespace(time_base="half_chords"))
    'half_chords'
    >>> us.time_base_of(us.JONES_WAGNER.to_statespace(airspeed=70.0, chord=1.7))
    'seconds'
    """
    value = getattr(sys, TIME_BASE_ATTRIBUTE, None)
    return value if value in TIME_BASES else None


def mark_airspeed(sys, airspeed):
    """Record the true airspeed [m/s] `sys` was built at (:data:`AIRSPEED_ATTRIBUTE`).

    Parameters
    ----------
    sys : control.StateSpace
        A model built by one of the package's factories.
    airspeed : float
        Its true airspeed [m/s], > 0.

    Returns
    -------
    control.StateSpace
        `sys` itself.
    """
    setattr(sys, AIRSPEED_ATTRIBUTE, as_positive_scalar(airspeed, "airspeed"))
    return sys


def airspeed_of(sys):
    """The true airspeed [m/s] a model records, or None (not recorded).

    Like the time base (:func:`time_base_of`), kept by ``copy`` and
    ``pickle`` but not by python-control's operations.

    Parameters
    ----------
    sys : object
        Usually a ``control.StateSpace``.

    Returns
    -------
    float or None
    """
    value = getattr(sys, AIRSPEED_ATTRIBUTE, None)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0:
        return None
    return float(value)


def model_airspeed(sys, airspeed, name="airspeed"):
    """`airspeed` checked against the one `sys` records; None means the recorded one.

    Parameters
    ----------
    sys : object
        The model.
    airspeed : float or None
        True airspeed [m/s] given with it.
    name : str
        Its argument name, for the messages.

    Returns
    -------
    float
        The airspeed [m/s].

    Raises
    ------
    ValueError
        If `airspeed` differs from the recorded one by more than
        :data:`AIRSPEED_RTOL` (relative), or is None for a model that
        records none.
    """
    recorded = airspeed_of(sys)
    if airspeed is None:
        if recorded is None:
            raise ValueError(f"{name} must be given: the model records no airspeed (a "
                             "python-control combination or a hand-made system)")
        return recorded
    airspeed = as_positive_scalar(airspeed, name)
    if recorded is not None and abs(airspeed - recorded) > AIRSPEED_RTOL * recorded:
        raise ValueError(f"{name} = {airspeed!r} m/s is not the airspeed the model was built "
                         f"at ({recorded!r} m/s): give {name}=None or build the model at "
                         f"that airspeed")
    return airspeed


def require_seconds(sys, name="sys"):
    """Refuse a model recorded as in half-chord time, where seconds are needed.

    Parameters
    ----------
    sys : object
        The model.
    name : str
        Its argument name, for the message.

    Returns
    -------
    object
        `sys` (models in seconds and models without a recorded time base pass).
    """
    if time_base_of(sys) == "half_chords":
        raise ValueError(
            f"{name} runs in half-chord time (time_base='half_chords'), but times here are "
            "seconds and frequencies rad/s: build it with time_base='seconds', airspeed=... "
            "and chord=...")
    return sys
