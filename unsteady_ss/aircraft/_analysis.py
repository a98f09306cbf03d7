"""Bode and impulse analysis of the longitudinal models (Fig. 6).

Functions here compute and return python-control's own result objects
(:class:`control.FrequencyResponseData`, :class:`control.TimeResponseData`,
with named signals, ``.plot()`` and ``.to_pandas()``) or small frozen
dataclasses holding them; :mod:`unsteady_ss.paper.plotting` draws them.

Every function here works in seconds: it refuses a model whose
``time_base`` attribute (set by the package's factories, see
:func:`unsteady_ss.time_base_of`) says ``"half_chords"``.
"""

from __future__ import annotations

import dataclasses

import control
import numpy as np

from .._defaults import UNIFORM_SPACING_RTOL
from .._frozen import ReadOnlyDict
from .._timebase import require_seconds
from .._validation import as_choice, as_float_array, as_sorted_times, uniform_step
from ._aircraft import Aircraft
from ._longitudinal import AERODYNAMICS, Mode, fit_aerodynamics, longitudinal_model, modes_table

__all__ = ["SIGNAL_KINDS", "ChannelResponse", "ModelComparisonData", "check_analysis_model",
           "compare_models", "frequency_response_data", "impulse_response_data", "signal_index"]

#: The model that :func:`compare_models` names the others' modes against.
REFERENCE_AERODYNAMICS = "quasisteady"
#: Outputs whose DC gain :func:`compare_models` reports.
DC_GAIN_OUTPUTS = ("alpha", "q")
#: Options of :func:`unsteady_ss.longitudinal_model` that :func:`compare_models`
#: passes to every model (the others, the unsteady switches and fit options,
#: go to the unsteady model only).
COMMON_MODEL_OPTIONS = ("gust", "outputs")
#: The "zero" frequency [rad/s] of a DC gain: the models keep the integrators
#: of u and theta, so their gain at exactly 0 is infinite for those outputs.
_DC_OMEGA = 1e-9
#: The kinds of signal that :func:`signal_index` looks up.
SIGNAL_KINDS = ("input", "output")


def check_analysis_model(sys, name="sys"):
    """Refuse anything but a continuous-time ``control.StateSpace`` in seconds.

    The one check of a model that the analyses here and in
    :mod:`unsteady_ss.aircraft._gust_analysis` take.

    Parameters
    ----------
    sys : object
        The model.
    name : str
        Its argument name, for the messages.

    Returns
    -------
    control.StateSpace
        `sys` itself.

    Raises
    ------
    TypeError
        If `sys` is not a ``control.StateSpace``.
    ValueError
        If it is discrete-time, or recorded in half-chord time
        (:func:`unsteady_ss.require_seconds`).
    """
    if not isinstance(sys, control.StateSpace):
        raise TypeError(f"{name} must be a control.StateSpace; got {type(sys).__name__}")
    if not sys.isctime(strict=True):
        raise ValueError(f"{name} must be a continuous-time model; got dt = {sys.dt!r}")
    return require_seconds(sys, name)


def signal_index(sys, signal, kind, name=None):
    """Index of the input or output named `signal` of `sys`.

    Parameters
    ----------
    sys : control.StateSpace
        The model (checked by :func:`check_analysis_model`).
    signal : str
        A signal name of `sys`.
    kind : {"input", "output"}
        Which of its signals `signal` names.
    name : str, optional
        The argument name, for the messages (default `kind`).

    Returns
    -------
    int
        The row of ``sys.C`` (output) or column of ``sys.B`` (input).

    Raises
    ------
    TypeError
        If `signal` is not a str.
    ValueError
        If `sys` has no such signal (the message lists those it has).
    """
    labels = list(sys.input_labels if as_choice(kind, "kind", SIGNAL_KINDS) == "input"
                  else sys.output_labels)
    name = kind if name is None else name
    if not isinstance(signal, str):
        raise TypeError(f"{name} must be a signal name (str); got {type(signal).__name__}")
    if signal not in labels:
        raise ValueError(f"{name} must be one of {labels}; got {signal!r}")
    return labels.index(signal)


def _channel(sys, output, input):
    """Checked ``(output index, input index)`` of one channel of `sys`."""
    check_analysis_model(sys)
    return signal_index(sys, output, "output"), signal_index(sys, input, "input")


def frequency_response_data(sys, output, input, omega):
    """Frequency response of one output/input pair of `sys`.

    Parameters
    ----------
    sys : control.StateSpace
        Continuous, in seconds (a model whose ``time_base`` is
        ``"half_chords"`` is refused).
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
    omega = as_float_array(omega, "omega", ndim=1)
    if np.any(omega <= 0):
        raise ValueError("omega must be > 0")
    i, j = _channel(sys, output, input)
    response = np.asarray(sys[i, j](1j * omega, squeeze=False))[0, 0]  # that channel only
    return control.FrequencyResponseData(response, omega, inputs=[input], outputs=[output],
                                         name=sys.name)


def _phase_deg(frd):
    """Unwrapped phase [deg] of a SISO frequency response."""
    return np.degrees(np.unwrap(np.angle(np.asarray(frd.complex).ravel())))


def impulse_response_data(sys, output, input, timepts):
    """Response of one output to a unit impulse in one input.

    The impulse is exact (the initial state ``B e_j``), not a pulse.

    Parameters
    ----------
    sys : control.StateSpace
        Continuous, in seconds (a half-chord model is refused).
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

    Examples
    --------
    >>> import numpy as np, unsteady_ss as us
    >>> sys = us.longitudinal_model(us.navion(), "quasisteady")
    >>> imp = us.impulse_response_data(sys, "q", "elevator", np.linspace(0, 2, 201))
    >>> imp.output_labels, imp.outputs.shape
    (['q'], (201,))
    """
    t = as_sorted_times(timepts, "timepts")
    i, j = _channel(sys, output, input)
    _check_impulse_times(t)
    if np.asarray(sys.D)[i, j] != 0:
        raise ValueError(
            f"output {output!r} has a direct feedthrough from {input!r} (D = "
            f"{float(np.asarray(sys.D)[i, j]):.3g}): its impulse response holds a Dirac delta at "
            "t = 0 that no sampled response can show; use a step or a pulse instead")
    return _regular_impulse(sys, i, j, t)


def _check_impulse_times(t):
    """Refuse sorted times `t` [s] that do not start at 0 or are not uniformly spaced."""
    if t[0] != 0.0:
        raise ValueError(f"timepts must start at 0; got {float(t[0])!r}")
    if uniform_step(t) is None:
        h = np.diff(t)
        raise ValueError(f"timepts must be uniformly spaced (to {UNIFORM_SPACING_RTOL:g} of "
                         f"the spacing); got spacings from {float(h.min())!r} to "
                         f"{float(h.max())!r}")


def _regular_impulse(sys, i, j, t):
    """Impulse response of the channel ``(i, j)`` of `sys` without its feedthrough.

    Built on that channel alone (``B[:, j]``, ``C[i]``, ``D = 0``): the
    regular part ``C e^{At} B`` of its impulse response, named like `sys`.
    """
    channel = control.ss(sys.A, sys.B[:, [j]], sys.C[[i], :], np.zeros((1, 1)),
                         inputs=[sys.input_labels[j]], outputs=[sys.output_labels[i]],
                         states=sys.state_labels, name=sys.name)
    return control.impulse_response(channel, t)


@dataclasses.dataclass(frozen=True, eq=False)
class ChannelResponse:
    """One model's channel in :func:`compare_models`.

    Attributes
    ----------
    aerodynamics : str
        The model (an entry of :data:`unsteady_ss.aircraft.AERODYNAMICS`).
    sys : control.StateSpace
        The whole longitudinal model, in seconds.
    frequency_response : control.FrequencyResponseData
        Of the channel (:func:`frequency_response_data`), named after
        `aerodynamics` (legends of ``.plot()`` read it).
    impulse_response : control.TimeResponseData
        Of the channel (:func:`impulse_response_data`), named likewise.
    modes : tuple of Mode
        :func:`unsteady_ss.modes_table` of `sys` (built without the gust
        input when `sys` has one: the gust's delay states are the input's,
        not the aircraft's modes).
    dc_gain : Mapping[str, float]
        Gains at omega -> 0 of the outputs ``alpha`` and ``q`` per unit of
        the channel's input (``[rad per rad]``, ``[rad/s per rad]`` for
        ``elevator``; per m/s for ``w_gust``); NaN for one the model's
        `outputs` leave out.
    feedthrough : float
        ``D`` of the channel: its impulse response is ``D delta(t)`` plus
        `impulse_response`, the regular part (0 for ``q`` per
        ``elevator``; nonzero e.g. for ``n_z`` per ``w_gust``).
    """

    aerodynamics: str
    sys: control.StateSpace
    frequency_response: control.FrequencyResponseData
    impulse_response: control.TimeResponseData
    modes: tuple[Mode, ...]
    dc_gain: ReadOnlyDict
    feedthrough: float = 0.0

    @property
    def nstates(self):
        """Number of states of `sys` (int)."""
        return int(self.sys.nstates)

    @property
    def magnitude(self):
        """``|output/input|`` at ``frequency_response.omega`` (ndarray)."""
        return np.abs(np.asarray(self.frequency_response.complex).ravel())

    @property
    def phase_deg(self):
        """Unwrapped phase [deg] at ``frequency_response.omega`` (ndarray)."""
        return _phase_deg(self.frequency_response)

    @property
    def impulse(self):
        """Output per unit impulse of the input at ``impulse_response.time`` (ndarray)."""
        return np.asarray(self.impulse_response.outputs).ravel()


@dataclasses.dataclass(frozen=True, eq=False)
class ModelComparisonData:
    """Result of :func:`compare_models`: one :class:`ChannelResponse` per model.

    Attributes
    ----------
    models : Mapping[str, ChannelResponse]
        Keyed by aerodynamics, in the order of
        :data:`unsteady_ss.aircraft.AERODYNAMICS`.
    output, input : str
        The channel's signal names.
    """

    models: ReadOnlyDict
    output: str
    input: str

    def __getitem__(self, aerodynamics):
        return self.models[aerodynamics]

    @property
    def omega(self):
        """Frequencies [rad/s] of every frequency response (ndarray)."""
        return np.asarray(next(iter(self.models.values())).frequency_response.omega)

    @property
    def time(self):
        """Times [s] of every impulse response (ndarray)."""
        return np.asarray(next(iter(self.models.values())).impulse_response.time)

    def frequency_responses(self):
        """Every model's channel as a ``control.FrequencyResponseList`` (``.plot()``: Bode).

        Returns
        -------
        control.FrequencyResponseList
        """
        return control.FrequencyResponseList(
            [m.frequency_response for m in self.models.values()])

    def impulse_responses(self):
        """Every model's impulse response as a ``control.TimeResponseList``.

        Returns
        -------
        control.TimeResponseList
        """
        return control.TimeResponseList([m.impulse_response for m in self.models.values()])


def compare_models(aircraft, *, output="q", input="elevator", omega=None, timepts=None,
                   fits=None, **model_options):
    """Every longitudinal model of `aircraft` side by side (Fig. 6).

    One model per entry of :data:`unsteady_ss.aircraft.AERODYNAMICS`
    (the paper's unsteady and quasi-steady models, Eq. 25-28, and any
    further one defined there).

    Parameters
    ----------
    aircraft : Aircraft
        The aircraft; its models are built with :func:`unsteady_ss.longitudinal_model`.
    output : str
        Output signal name (default ``"q"``, pitch rate, as in Fig. 6).
    input : str
        Input signal name (default ``"elevator"``).
    omega : array_like, optional
        Frequencies [rad/s] (default 0.01 to 100, 400 points).
    timepts : array_like, optional
        Impulse-response times [s] (default 0 to 5 s, 1001 points).
    fits : AerodynamicFits, optional
        Reused by every model (default: :func:`unsteady_ss.fit_aerodynamics`).
    **model_options
        Passed to :func:`unsteady_ss.longitudinal_model`: those of
        :data:`COMMON_MODEL_OPTIONS` (``gust``, ``outputs``) to every model,
        the others to the ``"unsteady"`` model only (its switches, e.g.
        ``unsteady_wing=False``).

    Returns
    -------
    ModelComparisonData
        ``.models[aerodynamics]`` a :class:`ChannelResponse` (system,
        ``FrequencyResponseData``, ``TimeResponseData`` (the regular part
        where the channel has a feedthrough, ``.feedthrough`` its ``D``),
        modes named against the quasi-steady model's, DC gains of ``alpha``
        and ``q`` per unit `input`);
        ``.frequency_responses().plot()`` draws the Bode plot of them all.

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
    if not isinstance(aircraft, Aircraft):
        raise TypeError(f"aircraft must be an Aircraft; got {type(aircraft).__name__}")
    omega = np.geomspace(0.01, 100.0, 400) if omega is None else omega
    timepts = as_sorted_times(np.linspace(0.0, 5.0, 1001) if timepts is None else timepts,
                              "timepts")
    _check_impulse_times(timepts)
    fits = fit_aerodynamics(aircraft) if fits is None else fits
    systems = _systems(aircraft, fits, model_options)
    if model_options.get("gust"):  # the modes are the aircraft's, not the gust delay's
        still = _systems(aircraft, fits, {k: v for k, v in model_options.items() if k != "gust"})
    else:
        still = systems
    reference = still[REFERENCE_AERODYNAMICS]
    models = {}
    for key, sys in systems.items():
        i, j = _channel(sys, output, input)
        low = np.asarray(sys(_DC_OMEGA * 1j))
        feedthrough = float(np.asarray(sys.D)[i, j])
        models[key] = ChannelResponse(
            aerodynamics=key,
            sys=sys,
            frequency_response=frequency_response_data(sys, output, input, omega),
            impulse_response=_regular_impulse(sys, i, j, timepts),
            modes=tuple(modes_table(still[key], airspeed=aircraft.airspeed,
                                    chord=aircraft.wing_chord,
                                    reference=None if key == REFERENCE_AERODYNAMICS
                                    else reference)),
            dc_gain=ReadOnlyDict({name: float(low[sys.output_labels.index(name), j].real)
                                  if name in sys.output_labels else float("nan")
                                  for name in DC_GAIN_OUTPUTS}),
            feedthrough=feedthrough,
        )
    return ModelComparisonData(ReadOnlyDict(models), output, input)


def _systems(aircraft, fits, model_options):
    """``{aerodynamics: longitudinal_model}``; only the common options beyond the unsteady one."""
    common = {k: v for k, v in model_options.items() if k in COMMON_MODEL_OPTIONS}
    return {key: longitudinal_model(aircraft, key, fits=fits,
                                    **(model_options if key == "unsteady" else common))
            for key in AERODYNAMICS}

