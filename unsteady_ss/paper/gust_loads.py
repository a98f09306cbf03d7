"""Data behind ``results.json["gust_loads"]`` and the tuned-gust figure (computing only).

The Navion at its condition (5000 ft, 73.2 m/s, taken as ``V_C``) under
the gust rules, for the quasi-steady and the unsteady gust model:

* CS-23 / 14 CFR 23.333(c), 23.341: ``U_de``, the ``25 C`` gust, Pratt's
  ``mu_g``, ``K_g`` and ``Delta n`` beside the peak ``n_z`` of the model's
  response (:func:`~unsteady_ss.part23_gust_loads`);
* the tuned discrete gust of CS-25 / 14 CFR 25.341(a), applied to the
  Navion as an example of the sweep (a small airplane is not certified
  under it; ``F_g`` = 1, the rule's largest): each load's peak over up
  and down gusts and its critical gust gradient
  (:func:`~unsteady_ss.tuned_gust_sweep`);
* a transport-size airplane under CS-25 (:func:`transport_loads`): the
  Boeing 747-100 preset (:func:`~unsteady_ss.boeing747`) in the tuned
  discrete gusts of 25.341(a), with the flight profile alleviation factor
  of its weights and ceiling, and in the continuous turbulence of
  25.341(b) (``A-bar``, ``N0``, ``U_sigma``, limit loads);
* the baseline question (:func:`gust_baselines`): the unsteady model's
  gust responses against two quasi-steady baselines, the paper's (the
  downwash of the gust at the tail at once) and the textbook one (the
  downwash travelling to the tail in ``l_t/U``, the alpha-dot model), with
  the lift lags alone beside them to show which element does what, and the
  unsteady model with the gust's downwash superposed from Eq. 13
  (docs/guide/gusts-and-turbulence.md, "The baseline question").
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from .._record import Record, not_written
from .._units import FOOT
from .._validation import as_instance, as_keys
from ..aircraft import (
    Aerodynamics,
    Aircraft,
    LongitudinalModel,
    TunedGustSweep,
    boeing747,
    continuous_turbulence_loads,
    discrete_gust_response,
    flight_profile_factor,
    navion,
    part23_gust_loads,
    tuned_gust_sweep,
    turbulence_rms,
    turbulence_scales,
)

__all__ = ["BASELINE_MODELS", "BASELINE_OUTPUTS", "BOEING747_FLIGHT_PROFILE", "BaselineRow",
           "ContinuousLoadsRow", "GustBaselines", "GustLoadsResults", "Part23Row",
           "TRANSPORT_OUTPUTS", "TUNED_GUST_OUTPUTS", "TransportLoads", "TunedGustRow",
           "gust_baselines", "gust_loads_results", "transport_loads"]

#: The loads of the tuned-gust sweep: load factor [g], pitch rate [rad/s],
#: angle of attack [rad] and the wing's and the tail's lift coefficients
#: (``u`` and ``theta`` follow the phugoid, beyond the gust's time scale).
TUNED_GUST_OUTPUTS = ("n_z", "q", "alpha", "CL_w", "CL_t")
# The gust models compared.
_MODELS = ("quasisteady", "unsteady")
#: The gust models of the baseline question: the two quasi-steady baselines,
#: the unsteady model, the wing's and tail's lift lags alone (the downwash
#: quasi-steady, at once or delayed by ``l_t/U``), and the unsteady model with
#: Eq. 13 superposed over the gust's effective angle for the gust's downwash
#: (``gust_downwash="superposed"``, instead of the one-vortex ring).
BASELINE_MODELS = {
    "quasisteady": Aerodynamics.QUASISTEADY,
    "quasisteady_alpha_dot": Aerodynamics.QUASISTEADY_ALPHA_DOT,
    "unsteady": Aerodynamics.UNSTEADY,
    "lift_lags": Aerodynamics(downwash=False),
    "lift_lags_alpha_dot": Aerodynamics(downwash=False, alpha_dot=True),
    "unsteady_superposed": Aerodynamics(gust_downwash="superposed"),
}
#: The outputs of the baseline question: pitch rate [rad/s] and load factor [g].
BASELINE_OUTPUTS = ("q", "n_z")
#: The 747-100's flight profile for ``F_g`` (25.341(a)(6)): ``Z_mo`` 45,100 ft
#: (type certificate data sheet A20WE), ``R1`` = MLW/MTOW = 564,000/735,000
#: lb and ``R2`` = MZFW/MTOW = 526,500/735,000 lb (Boeing D6-58326, 747-100).
BOEING747_FLIGHT_PROFILE = {"zmo": 45100.0 * FOOT, "r1": 564000.0 / 735000.0,
                            "r2": 526500.0 / 735000.0}
#: The loads of the transport's CS-25 cases: load factor [g], pitch rate
#: [rad/s] and the tail's lift coefficient.
TRANSPORT_OUTPUTS = ("n_z", "q", "CL_t")
# The two baselines the others are divided by.
_BASELINES = ("quasisteady", "quasisteady_alpha_dot")


class Part23Row(Record):
    """One gust model under 14 CFR 23.333(c) and 23.341 (:func:`~unsteady_ss.part23_gust_loads`).

    Attributes
    ----------
    gust_velocity, gust_length : float
        ``U_de`` [m/s EAS] and ``25 C`` [m].
    mass_ratio, alleviation_factor, pratt_load_factor : float
        Pratt's ``mu_g``, ``K_g`` and ``Delta n`` [g].
    dynamic_load_factor, ratio : float
        The model's peak ``n_z`` [g] and its ratio to Pratt's.

    See Also
    --------
    gust_loads_results : makes them.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.gust_loads import Part23Row
    >>> [f.name for f in dataclasses.fields(Part23Row)][:3]
    ['gust_velocity', 'gust_length', 'mass_ratio']
    """

    gust_velocity: float
    gust_length: float
    mass_ratio: float
    alleviation_factor: float
    pratt_load_factor: float
    dynamic_load_factor: float
    ratio: float


class TunedGustRow(Record):
    """One gust model's tuned-gust sweep, summed up (:func:`~unsteady_ss.tuned_gust_sweep`).

    Attributes
    ----------
    peaks : Mapping[str, float]
        Output -> its peak over both signs and all ``H`` [unit of the output].
    critical_gradients : Mapping[str, float]
        Output -> its critical gust gradient ``H`` [m].
    truncated : Mapping[str, bool]
        Output -> whether its response still grew at the record's end.
    at_range_end : Mapping[str, bool]
        Output -> whether its critical ``H`` is the rule's 30 or 350 ft.

    See Also
    --------
    gust_loads_results : makes them.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.gust_loads import TunedGustRow
    >>> [f.name for f in dataclasses.fields(TunedGustRow)]
    ['peaks', 'critical_gradients', 'truncated', 'at_range_end']
    """

    peaks: dict[str, float]
    critical_gradients: dict[str, float]
    truncated: dict[str, bool]
    at_range_end: dict[str, bool]


def _tuned_row(sweep):
    """The summary of a :class:`~unsteady_ss.TunedGustSweep` that results.json keeps."""
    return TunedGustRow(sweep.peaks, sweep.critical_gradients, sweep.truncated,
                        sweep.at_range_end)


class BaselineRow(Record):
    """One gust model's responses in the baseline question (:func:`gust_baselines`).

    Attributes
    ----------
    rms_dryden, rms_von_karman : Mapping[str, float]
        Output -> its RMS per unit ``sigma_w`` [unit of the output per m/s]
        in Dryden and von Karman turbulence (exact spectra, quadrature).
    peak_part23 : Mapping[str, float]
        Output -> the largest ``|y|`` in the CS-23 ``1 - cos`` gust of
        :func:`~unsteady_ss.part23_gust_loads` (``U_de``, ``25 C``).
    ratios : Mapping[str, Mapping[str, float]]
        ``"<measure>/<baseline>"`` (measure ``rms_dryden``,
        ``rms_von_karman`` or ``peak_part23``; baseline ``quasisteady`` or
        ``quasisteady_alpha_dot``) -> output -> this model's value over the
        baseline's.

    See Also
    --------
    gust_baselines : makes them.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.gust_loads import BaselineRow
    >>> [f.name for f in dataclasses.fields(BaselineRow)]
    ['rms_dryden', 'rms_von_karman', 'peak_part23', 'ratios']
    """

    rms_dryden: dict[str, float]
    rms_von_karman: dict[str, float]
    peak_part23: dict[str, float]
    ratios: dict[str, dict[str, float]]


class GustBaselines(Record):
    """The unsteady gust model against two quasi-steady baselines (:func:`gust_baselines`).

    Attributes
    ----------
    length_scale_dryden, length_scale_von_karman : float
        The turbulence scale lengths [m] (MIL-F-8785C at the altitude).
    gust_velocity, gust_length : float
        The CS-23 gust's ``U_de`` [m/s EAS] and length [m].
    models : Mapping[str, BaselineRow]
        Model (:data:`BASELINE_MODELS`) -> its responses and ratios.

    See Also
    --------
    gust_baselines : computes it.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.gust_loads import GustBaselines
    >>> [f.name for f in dataclasses.fields(GustBaselines)][-1]
    'models'
    """

    length_scale_dryden: float
    length_scale_von_karman: float
    gust_velocity: float
    gust_length: float
    models: dict[str, BaselineRow]


def _baseline_measures(model, scales, part23):
    """RMS per unit sigma (Dryden, von Karman) and the CS-23 gust peaks of one model."""
    outputs = list(BASELINE_OUTPUTS)
    rms = {name: turbulence_rms(model, 1.0, scales[name].length_scale, outputs=outputs,
                                model=name).rms for name in ("dryden", "von_karman")}
    response = discrete_gust_response(model, part23.time, part23.gust_amplitude,
                                      part23.gust_length, outputs=outputs)
    peaks = {name: float(np.max(np.abs(response.outputs[name]))) for name in outputs}
    return {"rms_dryden": {n: float(rms["dryden"][n]) for n in outputs},
            "rms_von_karman": {n: float(rms["von_karman"][n]) for n in outputs},
            "peak_part23": peaks}


def gust_baselines(aircraft=None):
    """Compare the unsteady gust model with the paper's and the textbook quasi-steady baselines.

    The paper's quasi-steady model applies the downwash of the gust at the
    tail at once; the textbook one (:attr:`~unsteady_ss.Aerodynamics.QUASISTEADY_ALPHA_DOT`)
    lets it travel to the tail in ``l_t/U`` with the gust. Every model of
    :data:`BASELINE_MODELS` is measured three ways (RMS in Dryden and von
    Karman turbulence per unit ``sigma_w``, the peak in the CS-23 gust) and
    divided by both baselines.

    Parameters
    ----------
    aircraft : Aircraft, optional
        With an altitude (default the Navion at 5000 ft).

    Returns
    -------
    GustBaselines

    See Also
    --------
    gust_loads_results : results.json["gust_loads"], which holds it.
    unsteady_ss.turbulence_rms, unsteady_ss.discrete_gust_response : the measures.

    Examples
    --------
    >>> from unsteady_ss.paper.gust_loads import gust_baselines
    >>> baselines = gust_baselines()
    >>> row = baselines.models["unsteady"]
    >>> round(row.ratios["rms_dryden/quasisteady"]["n_z"], 3)
    0.916
    >>> superposed = baselines.models["unsteady_superposed"]
    >>> round(superposed.ratios["rms_dryden/quasisteady_alpha_dot"]["n_z"], 3)
    0.976
    """
    aircraft = navion() if aircraft is None else aircraft
    return _gust_baselines(aircraft, part23_gust_loads(LongitudinalModel(aircraft, "quasisteady")))


def _gust_baselines(aircraft, part23):
    """:func:`gust_baselines` with the CS-23 gust (`part23`, any model's) already set up."""
    altitude = aircraft.condition.altitude
    scales = {name: turbulence_scales(altitude, "light", name) for name in ("dryden", "von_karman")}
    measures = {name: _baseline_measures(LongitudinalModel(aircraft, aero), scales, part23)
                for name, aero in BASELINE_MODELS.items()}
    models = {}
    for name, values in measures.items():
        ratios = {f"{measure}/{base}": {n: values[measure][n] / measures[base][measure][n]
                                        for n in BASELINE_OUTPUTS}
                  for measure in ("rms_dryden", "rms_von_karman", "peak_part23")
                  for base in _BASELINES}
        models[name] = BaselineRow(**values, ratios=ratios)
    return GustBaselines(scales["dryden"].length_scale, scales["von_karman"].length_scale,
                         part23.gust_velocity, part23.gust_length, models)


class ContinuousLoadsRow(Record):
    """One gust model in the continuous turbulence of 25.341(b) (:func:`~unsteady_ss.continuous_turbulence_loads`).

    Attributes
    ----------
    a_bar : Mapping[str, float]
        Output -> ``A-bar`` [output unit per m/s].
    n0 : Mapping[str, float]
        Output -> ``N0`` [Hz], for the outputs whose ``N0`` is finite (the
        others are in `n0_reason`).
    n0_reason : Mapping[str, str]
        Output -> why ``N0`` is infinite, or ``""``.
    u_sigma : float
        ``U_sigma`` [m/s TAS] at the condition's altitude, with ``F_g``.
    limit_loads : Mapping[str, tuple of float]
        Output -> ``(-U_sigma A-bar, +U_sigma A-bar)``, increments from 1 g.

    See Also
    --------
    transport_loads : makes them.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.gust_loads import ContinuousLoadsRow
    >>> [f.name for f in dataclasses.fields(ContinuousLoadsRow)][:2]
    ['a_bar', 'n0']
    """

    a_bar: dict[str, float]
    n0: dict[str, float]
    n0_reason: dict[str, str]
    u_sigma: float
    limit_loads: dict[str, tuple[float, ...]]


class TransportLoads(Record):
    """A transport-size airplane under the CS-25 gust rules (:func:`transport_loads`).

    Attributes
    ----------
    aircraft : str
    altitude, airspeed : float
        [m] and [m/s TAS].
    flight_profile_factor : float
        ``F_g`` at the condition's altitude (:data:`BOEING747_FLIGHT_PROFILE`).
    tuned_gust : Mapping[str, TunedGustRow]
        Gust model -> its tuned-gust sweep (25.341(a), at ``V_C``).
    continuous : Mapping[str, ContinuousLoadsRow]
        Gust model -> its continuous-turbulence loads (25.341(b), ``V_C``).

    See Also
    --------
    transport_loads : computes it.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.gust_loads import TransportLoads
    >>> [f.name for f in dataclasses.fields(TransportLoads)][-2:]
    ['tuned_gust', 'continuous']
    """

    aircraft: str
    altitude: float
    airspeed: float
    flight_profile_factor: float
    tuned_gust: dict[str, TunedGustRow]
    continuous: dict[str, ContinuousLoadsRow]


def transport_loads(aircraft=None, flight_profile=None):
    """Compute the CS-25 gust loads of a transport (default the Boeing 747-100 preset).

    Parameters
    ----------
    aircraft : Aircraft, optional
        With an altitude; default :func:`~unsteady_ss.boeing747`.
    flight_profile : Mapping, optional
        ``{"zmo": Z_mo [m], "r1": R1, "r2": R2}`` of
        :func:`~unsteady_ss.flight_profile_factor`; default the 747-100's
        (:data:`BOEING747_FLIGHT_PROFILE`).

    Returns
    -------
    TransportLoads

    See Also
    --------
    unsteady_ss.tuned_gust_sweep, unsteady_ss.continuous_turbulence_loads : the analyses.
    gust_loads_results : results.json["gust_loads"], which holds it.

    Examples
    --------
    >>> from unsteady_ss.paper.gust_loads import transport_loads
    >>> loads = transport_loads()
    >>> round(loads.flight_profile_factor, 3), round(loads.continuous["unsteady"].u_sigma, 2)
    (0.761, 20.87)
    """
    aircraft = boeing747() if aircraft is None else as_instance(aircraft, "aircraft", Aircraft)
    altitude = aircraft.condition.altitude
    keys = tuple(BOEING747_FLIGHT_PROFILE)
    if flight_profile is not None:
        as_keys(as_instance(flight_profile, "flight_profile", Mapping), "flight_profile", keys, keys)
    profile = dict(BOEING747_FLIGHT_PROFILE if flight_profile is None else flight_profile)
    factor = flight_profile_factor(**profile, altitude=altitude)
    outputs = list(TRANSPORT_OUTPUTS)
    tuned, continuous = {}, {}
    for name in _MODELS:
        model = LongitudinalModel(aircraft, name)
        sweep = tuned_gust_sweep(model, flight_profile_factor=factor, outputs=outputs)
        tuned[name] = _tuned_row(sweep)
        loads = continuous_turbulence_loads(model, outputs=outputs, flight_profile_factor=factor)
        continuous[name] = ContinuousLoadsRow(
            a_bar=dict(loads.a_bar),
            n0={k: float(v) for k, v in loads.n0.items() if loads.n0_success[k]},
            n0_reason=dict(loads.n0_reason), u_sigma=float(loads.u_sigma),
            limit_loads={k: tuple(float(x) for x in v) for k, v in loads.limit_loads.items()})
    condition = aircraft.condition
    return TransportLoads(aircraft.name, condition.altitude, condition.airspeed, factor, tuned,
                          continuous)


class GustLoadsResults(Record):
    """``results.json["gust_loads"]``: the Navion under the gust rules.

    Attributes
    ----------
    aircraft : str
    altitude, airspeed : float
        [m] and [m/s TAS].
    part23 : Mapping[str, Part23Row]
        Gust model -> its CS-23 numbers at ``V_C``.
    tuned_gust : Mapping[str, TunedGustRow]
        Gust model -> its tuned-gust sweep (``F_g`` = 1, ``V_C``).
    baselines : GustBaselines
        The baseline question: the unsteady model against the paper's and
        the textbook quasi-steady baselines.
    transport : TransportLoads
        The Boeing 747-100 preset under the CS-25 gust rules.
    sweeps : Mapping[str, TunedGustSweep] or None
        Gust model -> the tuned-gust sweep itself, for the figure (not
        written to JSON; None in a record read back).

    See Also
    --------
    gust_loads_results : computes it.
    unsteady_ss.paper.results.Results : the whole of results.json.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.gust_loads import GustLoadsResults
    >>> [f.name for f in dataclasses.fields(GustLoadsResults)]  # all but sweeps written
    ['aircraft', 'altitude', 'airspeed', 'part23', 'tuned_gust', 'baselines', 'transport',
     'sweeps']
    """

    aircraft: str
    altitude: float
    airspeed: float
    part23: dict[str, Part23Row]
    tuned_gust: dict[str, TunedGustRow]
    baselines: GustBaselines
    transport: TransportLoads
    sweeps: dict[str, TunedGustSweep] | None = not_written(default=None)


def gust_loads_results(aircraft=None):
    """Compute the gust-rule numbers and the tuned-gust sweeps of `aircraft` (default the Navion).

    Parameters
    ----------
    aircraft : Aircraft, optional
        With an altitude (the rules' gust velocities depend on it).

    Returns
    -------
    GustLoadsResults
        The record of results.json; its ``sweeps`` hold the sweeps
        themselves (per gust model) for the figure.

    See Also
    --------
    unsteady_ss.part23_gust_loads, unsteady_ss.tuned_gust_sweep : the analyses.
    unsteady_ss.plot_tuned_gust_sweep : the figure.

    Examples
    --------
    >>> from unsteady_ss.paper.gust_loads import gust_loads_results
    >>> record = gust_loads_results()
    >>> row = record.part23["unsteady"]
    >>> round(row.alleviation_factor, 3), round(row.pratt_load_factor, 3)
    (0.672, 2.858)
    >>> round(record.tuned_gust["unsteady"].critical_gradients["n_z"] / 0.3048)
    105
    >>> sorted(record.sweeps), "sweeps" in record.to_dict()
    (['quasisteady', 'unsteady'], False)
    """
    aircraft = navion() if aircraft is None else aircraft
    part23, tuned, sweeps, setups = {}, {}, {}, {}
    for name in _MODELS:
        model = LongitudinalModel(aircraft, name)
        loads = setups[name] = part23_gust_loads(model)
        part23[name] = Part23Row(loads.gust_velocity, loads.gust_length, loads.mass_ratio,
                                 loads.alleviation_factor, loads.pratt_load_factor,
                                 loads.dynamic_load_factor, loads.ratio)
        sweeps[name] = tuned_gust_sweep(model, outputs=list(TUNED_GUST_OUTPUTS))
        tuned[name] = _tuned_row(sweeps[name])
    condition = aircraft.condition
    return GustLoadsResults(aircraft.name, condition.altitude, condition.airspeed, part23,
                            tuned, _gust_baselines(aircraft, setups["quasisteady"]),
                            transport_loads(), sweeps)
