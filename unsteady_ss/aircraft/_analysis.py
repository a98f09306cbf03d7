"""Bode, impulse and modal analysis of longitudinal models (Fig. 6).

Functions here take a :class:`~unsteady_ss.LongitudinalModel` or a bare
``control.StateSpace`` (a closed loop included) and compute python-control's
own result objects (:class:`control.FrequencyResponseData`,
:class:`control.TimeResponseData`, with named signals, ``.plot()`` and
``.to_pandas()``) or frozen records holding them (:class:`ChannelResponse`,
whose JSON holds the arrays derived from them);
:mod:`unsteady_ss.paper.plotting` draws them.

Every function here works in seconds: it refuses a model whose
``time_base`` attribute (set by the package's factories, see
:func:`unsteady_ss.time_base_of`) says ``"half_chords"``.
"""

from __future__ import annotations

import dataclasses

import control
import numpy as np

from .._record import Record, not_written
from .._validation import as_frequencies, as_instance, as_uniform_times, require_distinct
from ._aerodynamics import AERODYNAMICS, Aerodynamics
from ._aircraft import Aircraft
from ._longitudinal import fit_aerodynamics
from ._lateral_model import LateralModel
from ._lateral_modes import lateral_modes_of
from ._model import LongitudinalModel
from ._modes import (ModeTable, modes_of, resolve_lateral_mode_arguments,
                     resolve_mode_arguments)
from ._responses import (
    channel_frequency_response,
    channel_impulse_response,
    checked_system,
    impulse_without_feedthrough,
    signal_index,
)

__all__ = ["ChannelResponse", "ModelComparisonData", "analysis_system", "compare_models",
           "frequency_response_data", "impulse_response_data", "modes_table"]

#: Outputs whose DC gain :func:`compare_models` reports.
DC_GAIN_OUTPUTS = ("alpha", "q")
#: The "zero" frequency [rad/s] of a DC gain: the models keep the integrators
#: of u and theta, so their gain at exactly 0 is infinite for those outputs.
_DC_OMEGA = 1e-9


def analysis_system(sys, name="sys", *, gust=False):
    """The ``control.StateSpace`` an analysis works on: a model's, or `sys` checked.

    Parameters
    ----------
    sys : LongitudinalModel, LateralModel or control.StateSpace
        A model (its state space is built, with the gust inputs if `gust`),
        or a continuous-time state space in seconds.
    name : str
        Its argument name, for the messages.
    gust : bool
        Build a model's state space with the input ``w_gust``.

    Returns
    -------
    control.StateSpace

    Raises
    ------
    TypeError
        If `sys` is neither.
    ValueError
        If it is discrete-time, or recorded in half-chord time.
    """
    if isinstance(sys, (LongitudinalModel, LateralModel)):
        return sys.statespace(gust=gust)
    return checked_system(sys, name)


def frequency_response_data(sys, output, input, omega):
    """Return the frequency response of one output/input pair of a model.

    Parameters
    ----------
    sys : LongitudinalModel, LateralModel or control.StateSpace
        A model (a gust input, ``"w_gust"`` or a lateral model's
        ``"v_gust"``, builds the model with its gust inputs), or a
        continuous-time state space in seconds (a model whose ``time_base``
        is ``"half_chords"`` is refused).
    output : str
        Output signal name (e.g. ``"q"``).
    input : str
        Input signal name (e.g. ``"elevator"``).
    omega : array_like
        Frequencies [rad/s], > 0, shape ``(n,)``.

    Returns
    -------
    control.FrequencyResponseData
        SISO, named like `sys` with its `input` and `output` labels;
        ``.complex``, ``.magnitude``, ``.phase`` [rad, wrapped], ``.omega``
        [rad/s], ``.plot()`` (a Bode plot) and ``.to_pandas()``.

    See Also
    --------
    LongitudinalModel.frequency_response, impulse_response_data, compare_models

    Examples
    --------
    >>> import numpy as np, unsteady_ss as us
    >>> sys = us.longitudinal_model(us.navion(), "quasisteady")
    >>> fr = us.frequency_response_data(sys, "q", "elevator", np.geomspace(0.1, 10, 5))
    >>> fr.output_labels, fr.input_labels
    (['q'], ['elevator'])
    >>> fr.magnitude.shape
    (5,)
    """
    if isinstance(sys, LongitudinalModel):
        return sys.frequency_response(output, input, omega)
    omega = as_frequencies(omega)
    sys = analysis_system(sys, gust=_lateral_gust(sys, input))
    i, j = signal_index(sys, output, "output"), signal_index(sys, input, "input")
    return channel_frequency_response(sys, i, j, omega)


def _lateral_gust(sys, input):
    """Whether a LateralModel `sys` is to be built with its gust inputs: `input` is one of
    them (as a LongitudinalModel builds its gust model for ``w_gust``)."""
    return isinstance(sys, LateralModel) and isinstance(input, str) and input.endswith("_gust")


def _phase_deg(frd):
    """Unwrapped phase [deg] of a SISO frequency response."""
    return np.degrees(np.unwrap(np.angle(np.asarray(frd.complex).ravel())))


def impulse_response_data(sys, output, input, timepts):
    """Return the response of one output to a unit impulse in one input.

    The impulse is exact (the initial state ``B e_j``), not a pulse.

    Parameters
    ----------
    sys : LongitudinalModel, LateralModel or control.StateSpace
        A model, or a continuous-time state space in seconds (a half-chord
        model is refused).
    output : str
        Output signal name; it must have no direct feedthrough from `input`.
    input : str
        Input signal name.
    timepts : array_like
        Times [s] from 0, increasing, uniformly spaced, shape ``(n,)``.

    Returns
    -------
    control.TimeResponseData
        SISO, named like `sys`: ``.time`` [s], ``.outputs`` (output per unit
        impulse of input, shape ``(n,)``), ``.states`` (named like the
        states of `sys`), ``.plot()`` and ``.to_pandas()``.

    See Also
    --------
    LongitudinalModel.impulse_response, frequency_response_data

    Examples
    --------
    >>> import numpy as np, unsteady_ss as us
    >>> sys = us.longitudinal_model(us.navion(), "quasisteady")
    >>> imp = us.impulse_response_data(sys, "q", "elevator", np.linspace(0, 2, 201))
    >>> imp.output_labels, imp.outputs.shape
    (['q'], (201,))
    """
    if isinstance(sys, LongitudinalModel):
        return sys.impulse_response(output, input, timepts)
    t = as_uniform_times(timepts, "timepts", from_zero=True)
    sys = analysis_system(sys, gust=_lateral_gust(sys, input))
    i, j = signal_index(sys, output, "output"), signal_index(sys, input, "input")
    return impulse_without_feedthrough(sys, i, j, t)


def modes_table(sys, *, airspeed=None, chord=None, reference=None):
    """Classify the eigenvalues of a longitudinal model into modes.

    Eigenvectors are scaled so that states are comparable (``u/U``,
    ``q c/(2U)``, angles and lag states in radians); a mode is "rigid-body"
    when most of its eigenvector lies in ``u, alpha, q, theta``. Of the
    oscillatory rigid-body modes the one with the largest ``alpha``-``q``
    share is the short period, the other the phugoid.

    In an unsteady model the lag states follow alpha, so the short period's
    eigenvector also lies largely in them: each named mode of the
    quasi-steady twin (`reference`) is matched to the nearest eigenvalue of
    `sys` instead. A :class:`LongitudinalModel` brings its airspeed, chord
    and twin. In a closed loop (``control.interconnect``), the rigid-body
    states are found by their names' ending (``..._alpha``).

    Parameters
    ----------
    sys : LongitudinalModel or control.StateSpace
        A model, or a continuous-time state space in seconds with the
        states ``u, alpha, q, theta`` (or names ending so).
    airspeed : float, optional
        [m/s]: for a state space, the one it records if None (another is
        refused); taken from `reference` for a closed loop that records none.
    chord : float, optional
        Wing chord [m]: needed for a state space unless `reference` is a
        LongitudinalModel.
    reference : LongitudinalModel or control.StateSpace, optional
        The quasi-steady model of the same aircraft (needed when `sys` has
        states besides the rigid body's).

    Returns
    -------
    ModeTable
        One :class:`Mode` per real eigenvalue and per complex pair, sorted by
        frequency; ``table["short period"]`` looks one up by name.

    Raises
    ------
    ValueError
        For a discrete-time or half-chord-time model, an `airspeed` other
        than the recorded one, missing rigid-body states, lag states
        without a `reference`, or lateral-directional states (a lateral or
        six-DOF model: :func:`lateral_modes_table`).

    See Also
    --------
    LongitudinalModel.modes, short_period_model, lateral_modes_table

    Examples
    --------
    >>> import unsteady_ss as us
    >>> model = us.LongitudinalModel(us.navion("complete"), "quasisteady")
    >>> [m.name for m in us.modes_table(model)]
    ['phugoid', 'short period']
    """
    if isinstance(sys, LongitudinalModel):
        if airspeed is not None or chord is not None or reference is not None:
            raise TypeError("a LongitudinalModel brings its airspeed, chord and reference: "
                            "give none of them")
        return sys.modes()
    if isinstance(reference, LongitudinalModel):
        chord = reference.aircraft.airframe.wing_chord if chord is None else chord
        reference = reference.quasisteady.statespace()
    airspeed, chord = resolve_mode_arguments(sys, airspeed, chord, reference)
    return modes_of(sys, airspeed, chord, reference)


def lateral_modes_table(sys, *, airspeed=None, span=None):
    """Classify the eigenvalues of a lateral-directional model into modes.

    Spiral, roll subsidence and Dutch roll (and a roll-spiral oscillation),
    named as :meth:`LateralModel.modes` names them (the module notes of
    :mod:`unsteady_ss.aircraft._lateral_modes`), for a state space of one's
    own too: a closed loop of a lateral model (a yaw damper,
    ``control.interconnect``), whose states ``beta, p, r, phi`` are found by
    their names' ending (``..._beta``; ``psi`` too, if present). A mode the
    rigid states take part in by half or less of its participation
    (``|w_ik v_ki|``, which no scaling of the states changes;
    :data:`~unsteady_ss.aircraft._modes.RIGID_BODY_SHARE`) is an
    ``"aerodynamic lag"`` (the fin's lags, a delay's Padé states, a loop's
    washout or actuator), the spiral excepted. The others are named by the
    rigid state that takes most part in them, not by speed: the spiral
    (``phi``, the slowest real such), the roll subsidence (``p``, real), the
    Dutch roll (the pair most in ``beta``), ``"heading"`` (``psi``'s zero
    root); a rigid mode of none of these characters is ``"rigid-body"`` (a
    Dutch roll that a damper overdamps into two real roots: the table then
    has no ``"Dutch roll"``). The rules and the measurements behind them:
    :mod:`unsteady_ss.aircraft._lateral_modes`.

    Parameters
    ----------
    sys : LateralModel or control.StateSpace
        A model, or a continuous-time state space in seconds with the states
        ``beta, p, r, phi`` (or names ending so), and not the longitudinal ones.
    airspeed : float, optional
        [m/s]: for a state space, the one it records if None (another is
        refused); required for a loop, which records none.
    span : float, optional
        Wing span [m], which scales the rates (``p b/(2U)``): required for a
        state space.

    Returns
    -------
    ModeTable
        One :class:`Mode` per real eigenvalue and per complex pair, sorted by
        frequency; ``table["Dutch roll"]`` looks one up by name.

    Raises
    ------
    TypeError
        For a `sys` of another type, or `airspeed` or `span` with a LateralModel.
    ValueError
        For a discrete-time or half-chord-time model, missing lateral states,
        longitudinal ones besides (a six-DOF model), a missing span or airspeed.

    See Also
    --------
    LateralModel.modes, lateral_approximations, modes_table

    Examples
    --------
    A yaw damper closed round the complete Navion, ``rudder = 0.2 r`` (its
    ``C_n,dr < 0``: a positive rudder yaws the nose left, against a positive
    ``r``; the Dutch roll's damping rises from 0.20):

    >>> import control, unsteady_ss as us
    >>> ac = us.navion("complete")
    >>> plant = us.LateralModel(ac).statespace(outputs=["r"])
    >>> damper = control.ss([], [], [], [[0.2]], inputs=["r"], outputs=["rudder"])
    >>> loop = control.interconnect([plant, damper], inplist=["aileron"], outlist=["r"],
    ...                             inputs=["aileron"], outputs=["r"])
    >>> dutch = us.lateral_modes_table(loop, airspeed=ac.condition.airspeed,
    ...                                span=ac.airframe.wing_span)["Dutch roll"]
    >>> round(us.LateralModel(ac).modes()["Dutch roll"].damping_ratio, 3), round(dutch.damping_ratio, 3)
    (0.203, 0.389)
    """
    if isinstance(sys, LateralModel):
        if airspeed is not None or span is not None:
            raise TypeError("a LateralModel brings its airspeed and span: give neither")
        return sys.modes()
    index, airspeed, span = resolve_lateral_mode_arguments(sys, airspeed, span)
    return lateral_modes_of(np.asarray(sys.A), index, airspeed, span)


class ChannelResponse(Record):
    """One model's channel in :func:`compare_models`: responses, modes, DC gains.

    The python-control objects are held as they are and not written to
    JSON; what the JSON of the record holds of them is derived from them
    (``nstates``, ``magnitude``, ``phase_deg``, ``impulse``).

    Attributes
    ----------
    aerodynamics : str
        The model's :attr:`Aerodynamics.name` (e.g. ``"unsteady"``).
    sys : control.StateSpace
        The whole longitudinal model, in seconds (not written to JSON).
    frequency_response : control.FrequencyResponseData
        Of the channel (:func:`frequency_response_data`), named after
        `aerodynamics` (legends of ``.plot()`` read it); not written.
    impulse_response : control.TimeResponseData
        Of the channel (:func:`impulse_response_data`), named likewise;
        not written.
    modes : ModeTable
        :meth:`LongitudinalModel.modes` of the model (without the gust
        input: the gust's delay states are the input's, not the aircraft's
        modes).
    dc_gain : Mapping[str, float]
        Gains at omega -> 0 of the outputs ``alpha`` and ``q`` per unit of
        the channel's input (``[rad per rad]``, ``[rad/s per rad]`` for
        ``elevator``; per m/s for ``w_gust``); NaN for one the model's
        `outputs` leave out.
    feedthrough : float
        ``D`` of the channel: its impulse response is ``D delta(t)`` plus
        `impulse_response`, the regular part (0 for ``q`` per
        ``elevator``; nonzero e.g. for ``n_z`` per ``w_gust``).
    nstates : int
        Number of states of `sys` (derived).
    magnitude : ndarray
        ``|output/input|`` at ``frequency_response.omega`` (derived).
    phase_deg : ndarray
        Unwrapped phase [deg] at ``frequency_response.omega`` (derived).
    impulse : ndarray
        Output per unit impulse of the input at ``impulse_response.time``,
        the regular part (derived).

    See Also
    --------
    compare_models : Make one per model of an aircraft.
    frequency_response_data, impulse_response_data : One channel of one model.

    Examples
    --------
    >>> import numpy as np, unsteady_ss as us
    >>> data = us.compare_models(us.navion(), omega=np.geomspace(0.1, 30, 50),
    ...                          aerodynamics=["quasisteady"])
    >>> channel = data["quasisteady"]
    >>> channel.nstates, channel.magnitude.shape, round(channel.dc_gain["q"], 3)
    (4, (50,), -1.659)
    """

    aerodynamics: str
    sys: object = not_written()
    frequency_response: object = not_written()
    impulse_response: object = not_written()
    modes: ModeTable
    dc_gain: dict[str, float]
    feedthrough: float = 0.0
    nstates: int = dataclasses.field(init=False)
    magnitude: np.ndarray = dataclasses.field(init=False)
    phase_deg: np.ndarray = dataclasses.field(init=False)
    impulse: np.ndarray = dataclasses.field(init=False)

    def __post_init__(self):
        derived = {"nstates": int(self.sys.nstates),
                   "magnitude": np.abs(np.asarray(self.frequency_response.complex).ravel()),
                   "phase_deg": _phase_deg(self.frequency_response),
                   "impulse": np.asarray(self.impulse_response.outputs).ravel()}
        for name, value in derived.items():
            object.__setattr__(self, name, value)


class ModelComparisonData(Record):
    """Result of :func:`compare_models`: one :class:`ChannelResponse` per model.

    Attributes
    ----------
    models : Mapping[str, ChannelResponse]
        Keyed by the models' :attr:`Aerodynamics.name`, in the order given
        to :func:`compare_models`.
    output, input : str
        The channel's signal names.
    omega : ndarray
        Frequencies [rad/s] of every frequency response (derived).
    time : ndarray
        Times [s] of every impulse response (derived).

    See Also
    --------
    compare_models : Make it.
    unsteady_ss.paper.plotting.plot_bode_comparison : Draw it.

    Examples
    --------
    >>> import numpy as np, unsteady_ss as us
    >>> data = us.compare_models(us.navion(), omega=np.geomspace(0.1, 30, 50),
    ...                          aerodynamics=["quasisteady", "quasisteady_alpha_dot"])
    >>> list(data.models), data.omega.shape, float(data.time[-1])
    (['quasisteady', 'quasisteady_alpha_dot'], (50,), 5.0)
    """

    models: dict[str, ChannelResponse]
    output: str
    input: str
    omega: np.ndarray = dataclasses.field(init=False)
    time: np.ndarray = dataclasses.field(init=False)

    def __post_init__(self):
        first = next(iter(self.models.values()))
        object.__setattr__(self, "omega", np.asarray(first.frequency_response.omega))
        object.__setattr__(self, "time", np.asarray(first.impulse_response.time))

    def __getitem__(self, aerodynamics):
        return self.models[aerodynamics]

    def frequency_responses(self):
        """Return every model's channel as a ``control.FrequencyResponseList``.

        Returns
        -------
        control.FrequencyResponseList
            Its ``.plot()`` draws python-control's Bode plot of them all.

        See Also
        --------
        impulse_responses : The impulse responses likewise.

        Examples
        --------
        >>> import numpy as np, unsteady_ss as us
        >>> data = us.compare_models(us.navion(), omega=np.geomspace(0.1, 30, 50),
        ...                          aerodynamics=["quasisteady", "quasisteady_alpha_dot"])
        >>> [r.sysname for r in data.frequency_responses()]
        ['Navion quasisteady', 'Navion quasisteady_alpha_dot']
        """
        return control.FrequencyResponseList(
            [m.frequency_response for m in self.models.values()])

    def impulse_responses(self):
        """Return every model's impulse response as a ``control.TimeResponseList``.

        Returns
        -------
        control.TimeResponseList
            Its ``.plot()`` draws them.

        See Also
        --------
        frequency_responses : The frequency responses likewise.

        Examples
        --------
        >>> import numpy as np, unsteady_ss as us
        >>> data = us.compare_models(us.navion(), omega=np.geomspace(0.1, 30, 50),
        ...                          aerodynamics=["quasisteady", "quasisteady_alpha_dot"])
        >>> len(data.impulse_responses())
        2
        """
        return control.TimeResponseList([m.impulse_response for m in self.models.values()])


def compare_models(aircraft, *, output="q", input="elevator", omega=None, timepts=None,
                   fits=None, gust=False, outputs=None, aerodynamics=AERODYNAMICS):
    """Compare the longitudinal models of an aircraft side by side (Fig. 6).

    Parameters
    ----------
    aircraft : Aircraft
        The aircraft; its models are :class:`LongitudinalModel`.
    output : str
        Output signal name (default ``"q"``, pitch rate, as in Fig. 6).
    input : str
        Input signal name (default ``"elevator"``).
    omega : array_like, optional
        Frequencies [rad/s] (default 0.01 to 100, 400 points).
    timepts : array_like, optional
        Impulse-response times [s] (default 0 to 5 s, 1001 points).
    fits : AerodynamicFits, optional
        Reused by every model with an unsteady element (default:
        :func:`unsteady_ss.fit_aerodynamics`).
    gust : bool, optional
        Build every model with the gust input ``w_gust``.
    outputs : sequence of str, optional
        Outputs every model keeps (default all).
    aerodynamics : sequence of Aerodynamics or str
        The variants, each once (default the three presets, in the order of
        :data:`unsteady_ss.aircraft.AERODYNAMICS`).

    Returns
    -------
    ModelComparisonData
        ``.models[name]`` a :class:`ChannelResponse` (system,
        ``FrequencyResponseData``, ``TimeResponseData`` (the regular part
        where the channel has a feedthrough, ``.feedthrough`` its ``D``),
        modes named against the quasi-steady model's, DC gains of ``alpha``
        and ``q`` per unit `input`); ``.frequency_responses().plot()`` draws
        the Bode plot of them all.

    See Also
    --------
    LongitudinalModel, frequency_response_data, modes_table

    Examples
    --------
    >>> import numpy as np, unsteady_ss as us
    >>> data = us.compare_models(us.navion(), omega=np.geomspace(0.1, 30, 50))
    >>> list(data.models) == list(us.aircraft.AERODYNAMICS)
    True
    >>> data["quasisteady"].nstates
    4
    >>> frame = data["unsteady"].impulse_response.to_pandas()
    """
    as_instance(aircraft, "aircraft", Aircraft)
    omega = as_frequencies(np.geomspace(0.01, 100.0, 400) if omega is None else omega)
    timepts = as_uniform_times(np.linspace(0.0, 5.0, 1001) if timepts is None else timepts,
                               "timepts", from_zero=True)
    variants = _variants(aerodynamics)
    fits = fit_aerodynamics(aircraft) if fits is None and not all(
        v.is_quasisteady for v in variants) else fits
    models = [LongitudinalModel(aircraft, v, fits) for v in variants]
    built = [m.statespace(outputs, gust=gust) for m in models]  # checks outputs and gust once
    first = built[0]
    i, j = signal_index(first, output, "output"), signal_index(first, input, "input")
    entries = {m.aerodynamics.name: _channel_response(m, sys, i, j, omega, timepts)
               for m, sys in zip(models, built, strict=True)}
    return ModelComparisonData(entries, output, input)


def _variants(aerodynamics):
    """`aerodynamics` as a nonempty tuple of distinct :class:`Aerodynamics`."""
    as_instance(aerodynamics, "aerodynamics", (list, tuple),
                "a list or tuple of Aerodynamics or preset names", nonempty=True)
    variants = tuple(Aerodynamics.of(v) for v in aerodynamics)
    require_distinct([v.name for v in variants], "aerodynamics (their names)")
    return variants


def _channel_response(model, sys, i, j, omega, timepts):
    """The :class:`ChannelResponse` of channel ``(i, j)`` of `model`'s state space `sys`."""
    low = np.asarray(sys(_DC_OMEGA * 1j))
    labels = list(sys.output_labels)
    name = model.aerodynamics.name
    return ChannelResponse(
        aerodynamics=name, sys=sys,
        frequency_response=channel_frequency_response(sys, i, j, omega),
        impulse_response=channel_impulse_response(sys, i, j, timepts),
        modes=model.modes(),
        dc_gain={k: float(low[labels.index(k), j].real) if k in labels else float("nan")
                 for k in DC_GAIN_OUTPUTS},
        feedthrough=float(np.asarray(sys.D)[i, j]))
