"""Data behind ``results.json["lateral"]``: the Navion's lateral modes, unsteady beside quasi-steady.

The complete Navion (``navion("complete")``, Nelson's App. B data at his
condition, sea level and 176 ft/s) in the quasi-steady lateral-directional
model (:class:`~unsteady_ss.LateralModel`): its spiral, Dutch roll and
roll subsidence beside the roots Nelson published
(:data:`~unsteady_ss.paper.reference_data.NELSON_NAVION_LATERAL_MODES`) and
beside the closed-form approximations of each mode
(:func:`~unsteady_ss.lateral_approximations`).

The unsteady model (the fin's lift lag, the sidewash lag and the side
gust's penetration to the fin; the fin estimated by
:func:`~unsteady_ss.estimate_fin`) beside it: its modes, the Dutch roll
with each lag alone, and the largest differences of the Bode plots of
``beta/rudder``, ``r/rudder``, ``p/aileron`` and of the gust channels
``r/v_gust``, ``a_y/v_gust`` (:data:`LATERAL_CHANNELS`, on
:data:`COMPARISON_OMEGA`). Then the yaw damper of notebook 09 (``rudder
= K tau s/(tau s + 1) r``, designed on the quasi-steady model for a
Dutch-roll damping ratio of :data:`YAW_DAMPER_DAMPING` with
:data:`WASHOUT_TIME_CONSTANT`) with its loop closed on both models
(:func:`yaw_damper_check`).

``results.json["lateral"]["turbulence"]``: the RMS roll rate, yaw rate, bank
angle and side acceleration in MIL-F-8785C's lateral turbulence with and
without the rotary gusts ``p_g``, ``r_g``
(:func:`~unsteady_ss.lateral_turbulence_rms`), by the exact spectra and by
the shaping filters.
"""

from __future__ import annotations

import control
import numpy as np
from scipy.optimize import brentq

from .._optional import optional_module
from .._record import Record
from .._validation import as_in_interval, as_positive_scalar
from ..aircraft import (
    Aerodynamics,
    LateralModel,
    Mode,
    lateral_approximations,
    lateral_turbulence_rms,
    navion,
    turbulence_scales,
)
from .reference_data import NELSON_NAVION_LATERAL_MODES, NELSON_NAVION_LATERAL_SOURCE

__all__ = ["COMPARISON_OMEGA", "LATERAL_CHANNELS", "LATERAL_TURBULENCE_CASES", "LateralResults",
           "LateralTurbulenceResults", "UnsteadyChannelEffect", "UnsteadyChannelEffects",
           "WASHOUT_TIME_CONSTANT",
           "YAW_DAMPER_DAMPING", "YawDamperCheck", "lateral_results", "lateral_turbulence_results",
           "unsteady_channel_effects", "yaw_damper_check"]

#: The channels ``(output, input)`` compared unsteady against quasi-steady.
LATERAL_CHANNELS = (("beta", "rudder"), ("r", "rudder"), ("p", "aileron"), ("r", "v_gust"),
                    ("a_y", "v_gust"))
#: The frequencies of the comparison [rad/s]: the spiral to beyond the roll subsidence,
#: inside the band where the delays' Padé approximants hold (reduced frequency 0.5 per
#: wing half-chord, 31 rad/s for the Navion; :func:`unsteady_ss.fit_pade_delay`).
COMPARISON_OMEGA = np.geomspace(0.01, 30.0, 401)
#: The yaw damper's washout time constant [s] (notebook 09).
WASHOUT_TIME_CONSTANT = 1.0
#: The Dutch-roll damping ratio the yaw damper is designed for (notebook 09).
YAW_DAMPER_DAMPING = 0.4
#: The share of its peak where a channel's gain and phase are compared.
_BAND_SHARE = 0.1
#: The variants whose Dutch roll the record keeps, by the lag they hold.
_ELEMENTS = {"fin lift lag": Aerodynamics(wing=False, downwash=False),
             "sidewash lag": Aerodynamics(wing=False, tail=False),
             "both": Aerodynamics.UNSTEADY}


class UnsteadyChannelEffect(Record):
    """The largest difference of one channel's Bode plot, unsteady against quasi-steady.

    The gain and phase differences are taken where the channel matters,
    ``|G_qs| >= 0.1 max |G_qs|`` (``_BAND_SHARE``), not in a notch or
    at a zero of the quasi-steady response, where a ratio means nothing.

    Attributes
    ----------
    max_relative_difference : float
        ``max |G_u - G_qs| / max |G_qs|`` on every frequency compared.
    relative_frequency : float
        Where it is [rad/s].
    max_gain_difference_db : float
        ``max |20 log10 |G_u/G_qs||`` [dB].
    gain_frequency : float
        Where it is [rad/s].
    max_phase_difference_deg : float
        ``max |arg(G_u/G_qs)|`` [deg].
    phase_frequency : float
        Where it is [rad/s].

    See Also
    --------
    unsteady_channel_effects : computes them.

    Examples
    --------
    >>> from unsteady_ss.paper.lateral import UnsteadyChannelEffect
    >>> UnsteadyChannelEffect(0.1, 2.4, 0.9, 2.4, 5.0, 2.4).max_gain_difference_db
    0.9
    """

    max_relative_difference: float
    relative_frequency: float
    max_gain_difference_db: float
    gain_frequency: float
    max_phase_difference_deg: float
    phase_frequency: float


class UnsteadyChannelEffects(Record):
    """The unsteady model's Bode plots against the quasi-steady model's, for each channel.

    Attributes
    ----------
    channels : Mapping[str, UnsteadyChannelEffect]
        ``"<output>/<input>"`` of :data:`LATERAL_CHANNELS` -> its largest
        differences.
    omega : ndarray
        The frequencies compared [rad/s].

    See Also
    --------
    unsteady_channel_effects : computes them.
    LateralResults : keeps the channels (``unsteady_effects``).

    Examples
    --------
    >>> from unsteady_ss.paper.lateral import unsteady_channel_effects
    >>> effects = unsteady_channel_effects(omega=[1.0, 2.4, 5.0])
    >>> list(effects.channels)[:2], effects.omega.size
    (['beta/rudder', 'r/rudder'], 3)
    """

    channels: dict[str, UnsteadyChannelEffect]
    omega: np.ndarray

    def __getitem__(self, channel):
        """Return the effect on `channel`, ``"<output>/<input>"``."""
        if channel not in self.channels:
            raise KeyError(f"no channel {channel!r}; the channels are {list(self.channels)}")
        return self.channels[channel]

    def to_pandas(self):
        """Return the effects as a ``pandas.DataFrame``, one row per channel.

        Returns
        -------
        pandas.DataFrame
            Indexed by ``channel``; a column per field of
            :class:`UnsteadyChannelEffect`.

        See Also
        --------
        unsteady_channel_effects : computes them.

        Examples
        --------
        >>> from unsteady_ss.paper.lateral import unsteady_channel_effects
        >>> frame = unsteady_channel_effects(omega=[1.0, 2.4, 5.0]).to_pandas()
        >>> frame.loc["beta/rudder", ["max_gain_difference_db", "gain_frequency"]].round(2)
        max_gain_difference_db    0.95
        gain_frequency            2.40
        Name: beta/rudder, dtype: float64
        """
        pandas = optional_module("pandas")
        frame = pandas.DataFrame.from_dict({k: v.to_dict() for k, v in self.channels.items()},
                                           orient="index")
        return frame.rename_axis("channel")


class YawDamperCheck(Record):
    """The yaw damper designed on the quasi-steady model, its loop closed on both models.

    Attributes
    ----------
    gain : float
        ``K`` [rad of rudder per rad/s of washed-out yaw rate].
    washout_time_constant : float
        ``tau`` [s].
    target_damping : float
        The Dutch-roll damping ratio of the design.
    quasisteady_open, quasisteady_closed, unsteady_open, unsteady_closed : Mode
        The Dutch roll of each model, without and with the damper.

    See Also
    --------
    yaw_damper_check : computes it.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.lateral import YawDamperCheck
    >>> [f.name for f in dataclasses.fields(YawDamperCheck)][:3]
    ['gain', 'washout_time_constant', 'target_damping']
    """

    gain: float
    washout_time_constant: float
    target_damping: float
    quasisteady_open: Mode
    quasisteady_closed: Mode
    unsteady_open: Mode
    unsteady_closed: Mode


#: The gust components of each case of :func:`lateral_turbulence_results`:
#: label -> components of :func:`~unsteady_ss.lateral_turbulence_rms`.
LATERAL_TURBULENCE_CASES = {"v": ("v",), "v+r": ("v", "r"), "p": ("p",),
                            "v+p+r": ("v", "p", "r")}
#: Where the turbulence is taken: moderate, at 5000 ft (1524 m; isotropic,
#: sigma_v = sigma_w, L_v = L_w, MIL-F-8785C above 2000 ft).
LATERAL_TURBULENCE_ALTITUDE = 1524.0
LATERAL_TURBULENCE_SEVERITY = "moderate"
#: The outputs whose RMS values are recorded.
LATERAL_TURBULENCE_OUTPUTS = ("p", "r", "phi", "a_y")


class LateralTurbulenceResults(Record):
    """``results.json["lateral"]["turbulence"]``: RMS responses with and without the rotary gusts.

    Attributes
    ----------
    altitude : float
        Where the scales are taken [m] (:func:`unsteady_ss.turbulence_scales`).
    severity : str
    sigma, length_scale : float
        Dryden ``sigma`` [m/s] and ``L`` [m] (isotropic: the side and the
        rolling gust's).
    rms : Mapping[str, Mapping[str, float]]
        Case label of :data:`LATERAL_TURBULENCE_CASES` -> output -> RMS value
        (``p``, ``r`` [rad/s], ``phi`` [rad], ``a_y`` [m/s^2]), Dryden, the
        exact spectra.
    two_way_difference : float
        The largest ``|Lyapunov / quadrature - 1|`` of every case and output
        (Dryden: both exact).
    von_karman_length_scale : float
        The von Kármán ``L`` [m] at the same altitude.
    von_karman : Mapping[str, float]
        Output -> RMS value, every component, von Kármán exact spectra.
    von_karman_filter_error : Mapping[str, float]
        Output -> the handbook filter's RMS over the exact one, minus 1.

    See Also
    --------
    lateral_turbulence_results : computes it.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.lateral import LateralTurbulenceResults
    >>> [f.name for f in dataclasses.fields(LateralTurbulenceResults)][:3]
    ['altitude', 'severity', 'sigma']
    """

    altitude: float
    severity: str
    sigma: float
    length_scale: float
    rms: dict[str, dict[str, float]]
    two_way_difference: float
    von_karman_length_scale: float
    von_karman: dict[str, float]
    von_karman_filter_error: dict[str, float]


def lateral_turbulence_results(aircraft=None):
    """Compute the RMS responses of `aircraft` in lateral turbulence, with and without p_g, r_g.

    Parameters
    ----------
    aircraft : Aircraft, optional
        With lateral data; default :func:`unsteady_ss.navion` ``("complete")``.

    Returns
    -------
    LateralTurbulenceResults

    See Also
    --------
    unsteady_ss.lateral_turbulence_rms : each RMS value.

    Examples
    --------
    >>> from unsteady_ss.paper.lateral import lateral_turbulence_results
    >>> record = lateral_turbulence_results()
    >>> round(record.rms["v"]["p"], 4), round(record.rms["v+p+r"]["p"], 4)
    (0.0404, 0.0747)
    >>> record.two_way_difference < 1e-8
    True
    """
    model = LateralModel(navion("complete") if aircraft is None else aircraft)
    alt, severity, outputs = (LATERAL_TURBULENCE_ALTITUDE, LATERAL_TURBULENCE_SEVERITY,
                              list(LATERAL_TURBULENCE_OUTPUTS))
    scales = turbulence_scales(alt, severity)
    rms, difference = {}, 0.0
    for label, components in LATERAL_TURBULENCE_CASES.items():
        exact, lyap = (lateral_turbulence_rms(model, scales.sigma, scales.length_scale,
                                              outputs=outputs, components=components,
                                              method=m) for m in ("quadrature", "filter"))
        rms[label] = dict(exact.rms)
        difference = max(difference, *(abs(e) for e in lyap.filter_error.values()))
    vk = turbulence_scales(alt, severity, "von_karman")
    exact, lyap = (lateral_turbulence_rms(model, vk.sigma, vk.length_scale, outputs=outputs,
                                          model="von_karman", method=m)
                   for m in ("quadrature", "filter"))
    return LateralTurbulenceResults(alt, severity, scales.sigma, scales.length_scale, rms,
                                    difference, vk.length_scale, dict(exact.rms),
                                    dict(lyap.filter_error))


class LateralResults(Record):
    """``results.json["lateral"]``: the Navion's lateral modes, model beside published.

    Attributes
    ----------
    aircraft : str
    altitude, airspeed : float
        [m] and [m/s TAS].
    quasisteady : Mapping[str, Mode]
        Mode name -> the mode of the quasi-steady model
        (:meth:`unsteady_ss.LateralModel.modes`).
    approximations : Mapping[str, Mode]
        Mode name -> its closed-form approximation
        (:func:`unsteady_ss.lateral_approximations`).
    published : Mapping[str, Mode]
        Mode name -> Nelson's printed root (:meth:`unsteady_ss.Mode.of`).
    published_source : str
        Where ``published`` comes from.
    relative_errors : Mapping[str, float]
        Mode name -> ``|lambda_model - lambda_published| / |lambda_published|``.
    unsteady : Mapping[str, Mode] or None
        Mode name -> the mode of the unsteady model (its spiral, Dutch roll
        and roll subsidence; the lags' own modes left out).
    dutch_roll_by_element : Mapping[str, Mode] or None
        ``"fin lift lag"``, ``"sidewash lag"`` (each alone) and ``"both"``
        -> the Dutch roll of that variant.
    unsteady_effects : Mapping[str, UnsteadyChannelEffect] or None
        ``"<output>/<input>"`` of :data:`LATERAL_CHANNELS` -> the largest
        Bode difference.
    fin : Mapping[str, float] or None
        The estimated fin (:func:`unsteady_ss.estimate_fin`): ``area``
        [m^2], ``aspect_ratio``, ``effective_aspect_ratio``, ``arm``,
        ``height``, ``chord`` [m], ``lift_slope`` [1/rad],
        ``sidewash_gradient``, and its quasi-steady shares
        ``cn_beta_share``, ``cn_r_share``, ``cy_beta_share`` (fractions of
        the airplane's totals).
    yaw_damper : YawDamperCheck or None
        The damper of notebook 09 on both models.
    turbulence : LateralTurbulenceResults or None
        RMS responses in lateral turbulence with and without the rotary gusts.

    See Also
    --------
    lateral_results : computes it.
    unsteady_ss.paper.results.Results : the whole of results.json.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.lateral import LateralResults
    >>> [f.name for f in dataclasses.fields(LateralResults)][:4]
    ['aircraft', 'altitude', 'airspeed', 'quasisteady']
    """

    aircraft: str
    altitude: float
    airspeed: float
    quasisteady: dict[str, Mode]
    approximations: dict[str, Mode]
    published: dict[str, Mode]
    published_source: str
    relative_errors: dict[str, float]
    unsteady: dict[str, Mode] | None = None
    dutch_roll_by_element: dict[str, Mode] | None = None
    unsteady_effects: dict[str, UnsteadyChannelEffect] | None = None
    fin: dict[str, float] | None = None
    yaw_damper: YawDamperCheck | None = None
    turbulence: LateralTurbulenceResults | None = None


def lateral_results(aircraft=None):
    """Compute the lateral modes of `aircraft` (default the complete Navion) beside Nelson's.

    Parameters
    ----------
    aircraft : Aircraft, optional
        With lateral data; default :func:`unsteady_ss.navion` ``("complete")``,
        the aircraft the published roots belong to.

    Returns
    -------
    LateralResults
        The quasi-steady model's modes, their approximations and the
        published roots; the unsteady model beside the quasi-steady one;
        the yaw damper on both; the RMS responses in lateral turbulence.

    See Also
    --------
    unsteady_ss.LateralModel.modes : the model's modes.
    unsteady_ss.lateral_approximations : the closed forms.
    unsteady_ss.paper.reference_data.NELSON_NAVION_LATERAL_MODES : the published roots.

    Examples
    --------
    >>> from unsteady_ss.paper.lateral import lateral_results
    >>> record = lateral_results()
    >>> round(record.quasisteady["Dutch roll"].damping_ratio, 3)
    0.203
    >>> record.published["roll subsidence"].eigenvalue  # Nelson (1998)
    (-8.435+0j)
    >>> round(record.relative_errors["roll subsidence"], 4)
    0.0005
    """
    aircraft = navion("complete") if aircraft is None else aircraft
    model = {m.name: m for m in LateralModel(aircraft).modes()}
    approx = {m.name: m for m in lateral_approximations(aircraft)}
    published = {k: Mode.of(k, v) for k, v in NELSON_NAVION_LATERAL_MODES.items()}
    errors = {k: abs(model[k].eigenvalue - p.eigenvalue) / abs(p.eigenvalue)
              for k, p in published.items()}
    condition = aircraft.condition
    unsteady = LateralModel(aircraft, Aerodynamics.UNSTEADY)
    unsteady_modes = {m.name: m for m in unsteady.modes() if m.name in model}
    by_element = {k: LateralModel(aircraft, v, unsteady.fin).modes()["Dutch roll"]
                  for k, v in _ELEMENTS.items()}
    return LateralResults(aircraft.name, condition.altitude, condition.airspeed, model, approx,
                          published, NELSON_NAVION_LATERAL_SOURCE, errors, unsteady_modes,
                          by_element, unsteady_channel_effects(aircraft).channels,
                          _fin_record(unsteady), yaw_damper_check(aircraft),
                          lateral_turbulence_results(aircraft))


def _fin_record(model):
    """The fin of an unsteady model and its shares of the airplane's totals."""
    fin, lateral = model.fin, model.aircraft.lateral
    frame = model.aircraft.airframe
    gain = fin.efficiency * fin.lift_slope * fin.area / frame.wing_area  # -C_y per beta_v
    volume = fin.arm / frame.wing_span * gain
    shares = {"cn_beta_share": volume * (1.0 + fin.sidewash_gradient) / lateral.cn_beta,
              "cn_r_share": -2.0 * volume * fin.arm / frame.wing_span / lateral.cn_r,
              "cy_beta_share": -gain * (1.0 + fin.sidewash_gradient) / lateral.cy_beta}
    keys = ("area", "aspect_ratio", "effective_aspect_ratio", "arm", "height", "chord",
            "lift_slope", "sidewash_gradient")
    return {**{k: float(getattr(fin, k)) for k in keys}, **shares}


def unsteady_channel_effects(aircraft=None, omega=COMPARISON_OMEGA):
    """Compare the unsteady model's Bode plots with the quasi-steady model's, channel by channel.

    Parameters
    ----------
    aircraft : Aircraft, optional
        Default the complete Navion.
    omega : array_like, optional
        Frequencies [rad/s] (default :data:`COMPARISON_OMEGA`).

    Returns
    -------
    UnsteadyChannelEffects
        ``.channels``: ``"<output>/<input>"`` of :data:`LATERAL_CHANNELS`
        -> :class:`UnsteadyChannelEffect` (``effects["beta/rudder"]`` reads
        one); ``.to_pandas()`` the table.

    See Also
    --------
    lateral_results : the record that keeps them.

    Examples
    --------
    >>> from unsteady_ss.paper.lateral import unsteady_channel_effects
    >>> effects = unsteady_channel_effects(omega=[1.0, 2.4, 5.0])
    >>> round(effects["beta/rudder"].max_gain_difference_db, 2)
    0.95
    """
    aircraft = navion("complete") if aircraft is None else aircraft
    omega = np.asarray(omega, dtype=float)
    outputs = sorted({k for k, _ in LATERAL_CHANNELS})
    systems = [LateralModel(aircraft, aero).statespace(outputs=outputs, gust=True)
               for aero in (Aerodynamics.QUASISTEADY, Aerodynamics.UNSTEADY)]
    quasi, unsteady = (sys(1j * omega) for sys in systems)  # (outputs, inputs, omega)
    inputs = systems[0].input_labels
    effects = {}
    for out, inp in LATERAL_CHANNELS:
        i, j = outputs.index(out), inputs.index(inp)
        peak = np.max(np.abs(quasi[i, j]))
        difference = np.abs(unsteady[i, j] - quasi[i, j]) / peak
        band = np.abs(quasi[i, j]) >= _BAND_SHARE * peak  # where the channel matters
        ratio = np.where(band, unsteady[i, j] / np.where(band, quasi[i, j], 1.0), 1.0)
        gain, phase = np.abs(20.0 * np.log10(np.abs(ratio))), np.abs(np.degrees(np.angle(ratio)))
        n, k, m = int(np.argmax(difference)), int(np.argmax(gain)), int(np.argmax(phase))
        effects[f"{out}/{inp}"] = UnsteadyChannelEffect(
            float(difference[n]), float(omega[n]), float(gain[k]), float(omega[k]),
            float(phase[m]), float(omega[m]))
    return UnsteadyChannelEffects(effects, omega)


def yaw_damper_check(aircraft=None, *, washout=WASHOUT_TIME_CONSTANT,
                     damping=YAW_DAMPER_DAMPING):
    """Design the yaw damper on the quasi-steady model and close its loop on the unsteady one.

    The law of notebook 09: ``rudder = K tau s/(tau s + 1) r`` (positive
    rudder yaws the nose left, so ``K > 0`` opposes the yaw rate), ``K``
    the gain that gives the quasi-steady model's Dutch roll the damping
    ratio `damping` (``scipy.optimize.brentq`` on ``0 < K < 0.5``). Each
    closed loop's Dutch roll is followed from the open loop's along the
    root locus (the nearest root, 40 gain steps).

    Parameters
    ----------
    aircraft : Aircraft, optional
        Default the complete Navion.
    washout : float, optional
        ``tau`` [s] (default :data:`WASHOUT_TIME_CONSTANT`).
    damping : float, optional
        Default :data:`YAW_DAMPER_DAMPING`.

    Returns
    -------
    YawDamperCheck

    Raises
    ------
    ValueError
        If `washout` is not > 0 or `damping` not in (0, 1).

    See Also
    --------
    lateral_results : the record that keeps it.

    Examples
    --------
    >>> from unsteady_ss.paper.lateral import yaw_damper_check
    >>> check = yaw_damper_check()
    >>> round(check.gain, 3), round(check.unsteady_closed.damping_ratio, 3)
    (0.222, 0.377)
    """
    washout = as_positive_scalar(washout, "washout")
    damping = as_in_interval(damping, "damping", 0.0, 1.0, closed=(False, False),
                             detail="(a damping ratio of an oscillatory Dutch roll)")
    return _tuned_yaw_damper(navion("complete") if aircraft is None else aircraft, washout, damping)


def _tuned_yaw_damper(aircraft, washout, damping):
    """:func:`yaw_damper_check` of checked arguments: the gain, then both loops closed."""
    models = [LateralModel(aircraft, aero) for aero in (Aerodynamics.QUASISTEADY,
                                                        Aerodynamics.UNSTEADY)]
    plants = [m.statespace(outputs=["r"])[0, 1] for m in models]  # r per rudder
    opens = [m.modes()["Dutch roll"] for m in models]
    law = control.tf([washout, 0.0], [washout, 1.0])  # tau s/(tau s + 1)

    def dutch(k, which):
        lam = opens[which].eigenvalue
        for gain in np.linspace(0.0, k, 41)[1:]:  # follow the root along the locus
            roots = np.linalg.eigvals(control.feedback(plants[which], gain * law, sign=1).A)
            lam = roots[np.argmin(np.abs(roots - lam))]
        return Mode.of("Dutch roll", complex(lam))

    gain = brentq(lambda k: dutch(k, 0).damping_ratio - damping, 1e-6, 0.5, xtol=1e-8)
    return YawDamperCheck(float(gain), float(washout), float(damping), opens[0], dutch(gain, 0),
                          opens[1], dutch(gain, 1))
