"""Data behind ``results.json["frequency_domain"]``: the Navion in the frequency domain.

A logarithmic sweep and an optimised multisine (:data:`BAND`, each
:data:`AMPLITUDE`, :data:`ACTIVE` s, then :data:`REST` s at rest) drive the
unsteady Navion (``navion()``, the paper's model) with measurement noise
(:data:`NOISE_STD`, seed :data:`SEED`). From them:

* the measured frequency responses of ``q`` and ``n_z`` (composite windows,
  their least coherence in the band);
* the low-order equivalent systems (:func:`~unsteady_ss.fit_loes`) of the
  quasi-steady and the unsteady models and of the two measured responses,
  with their MIL-STD-1797A Levels;
* the estimates of :data:`ESTIMATED` by frequency-domain output error
  (:func:`~unsteady_ss.frequency_output_error`, at the record's harmonics
  in the band) and by time-domain output error
  (:func:`~unsteady_ss.output_error`), each with its Cramér-Rao bounds;
* the relative peak factors of the sweep, a Schroeder-phased and the
  optimised multisine;
* the Ds-optimal input for the lag constants ``b`` and ``h`` among
  multisines of several bands and 3-2-1-1 inputs (:func:`~unsteady_ss.design_input`).
"""

from __future__ import annotations

import control
import numpy as np

from .._frozen import ReadOnlyDict
from .._record import Record
from ..aircraft import EquivalentSystem, LongitudinalModel, fit_loes, navion
from ..identification import (
    FlightData,
    InputDesign,
    design_input,
    estimate_frequency_response,
    fourier_transform,
    frequency_output_error,
    frequency_sweep,
    multisine,
    multistep,
    output_error,
    relative_peak_factor,
)

__all__ = ["ACTIVE", "AMPLITUDE", "BAND", "DESIGN_FAMILY", "ESTIMATED", "FrequencyDomainResults",
           "MEASURED_OMEGA", "NOISE_STD", "REST", "SAMPLE_INTERVAL", "SEED",
           "frequency_domain_manoeuvres", "frequency_domain_results"]

#: The band of the inputs [rad/s].
BAND = (0.3, 12.0)
#: Elevator amplitude [rad] of every input (2 degrees).
AMPLITUDE = float(np.radians(2.0))
#: Seconds of input; the multisine is two periods of half this.
ACTIVE = 60.0
#: Seconds at rest after the input (the short period decays in about 1 s):
#: the transforms' relation ``Y = H U`` holds for a record that ends at rest.
REST = 5.0
#: Sample interval [s].
SAMPLE_INTERVAL = 0.02
#: Noise standard deviations of the measured outputs: ``q`` [rad/s], ``n_z`` [g].
NOISE_STD = {"q": 0.002, "n_z": 0.01}
#: Seed of the noise.
SEED = 11
#: The parameters estimated (the lag constants b and h of the unsteady model among them).
ESTIMATED = ("Cmq", "Cmde", "b", "h")
#: Frequencies of the measured responses [rad/s] (within the longest window's reach).
MEASURED_OMEGA = tuple(np.geomspace(0.5, 12.0, 50).tolist())
#: The family of the input design: multisine bands [rad/s] and 3-2-1-1 unit times [s].
DESIGN_FAMILY = {"multisine": ((0.3, 6.0), (1.0, 12.0), (4.0, 25.0)), "3211": (0.1, 0.3, 0.6)}


class FrequencyDomainResults(Record):
    """``results.json["frequency_domain"]``: responses, equivalent systems, estimates, inputs.

    Attributes
    ----------
    truth : dict of str -> float
        The unsteady model's values of :data:`ESTIMATED`.
    least_coherence : dict of str -> dict of str -> float
        ``{manoeuvre: {output: min coherence over MEASURED_OMEGA}}``.
    loes : dict of str -> EquivalentSystem
        ``"quasisteady"``, ``"unsteady"`` (the models over LOES_BAND) and
        ``"measured sweep"``, ``"measured multisine"`` (the measured
        responses, over their frequencies within the band).
    estimates : dict of str -> dict of str -> dict of str -> float
        ``{"<manoeuvre> <method>": {parameter: value}}`` for the methods
        ``frequency`` and ``time``.
    bounds : dict of str -> dict of str -> float
        Their Cramér-Rao bounds, keyed alike.
    relative_peak_factors : dict of str -> float
        ``"sweep"``, ``"multisine (Schroeder)"``, ``"multisine (optimised)"``.
    design : InputDesign
        The Ds-optimal choice for ``b`` and ``h`` (:data:`DESIGN_FAMILY`,
        the amplitude and noise above, 12 s each).

    See Also
    --------
    frequency_domain_results : computes it.
    unsteady_ss.paper.results.Results : the whole of results.json.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.frequency_domain import FrequencyDomainResults
    >>> [f.name for f in dataclasses.fields(FrequencyDomainResults)][:3]
    ['truth', 'least_coherence', 'loes']
    """

    truth: dict[str, float]
    least_coherence: dict[str, dict[str, float]]
    loes: dict[str, EquivalentSystem]
    estimates: dict[str, dict[str, float]]
    bounds: dict[str, dict[str, float]]
    relative_peak_factors: dict[str, float]
    design: InputDesign


def frequency_domain_manoeuvres(seed=SEED):
    """Simulate the sweep and the multisine through the unsteady Navion, with noise.

    Parameters
    ----------
    seed : int
        Seed of the measurement noise.

    Returns
    -------
    Mapping of str -> FlightData
        ``"sweep"`` and ``"multisine"``: input ``elevator`` [rad], outputs
        ``q`` [rad/s] and ``n_z`` [g] with the noise of :data:`NOISE_STD`.
        A read-only mapping (each record is one of its own; the names key
        the study's manoeuvres, as a record's dict fields do): ``dict(...)``
        for a copy to change.

    See Also
    --------
    frequency_domain_results : what is made of them.

    Examples
    --------
    >>> from unsteady_ss.paper.frequency_domain import frequency_domain_manoeuvres
    >>> data = frequency_domain_manoeuvres()
    >>> sorted(data), float(data["sweep"].time[-1])
    (['multisine', 'sweep'], 65.0)
    """
    model = LongitudinalModel(navion(), "unsteady")
    sys = model.statespace(list(NOISE_STD))
    t = np.arange(0.0, ACTIVE + REST + SAMPLE_INTERVAL / 2, SAMPLE_INTERVAL)
    active = t < ACTIVE - SAMPLE_INTERVAL / 2
    rest = np.zeros(t.size - active.sum())
    half = t[: active.sum() // 2]
    periodic = multisine(half, ["elevator"], BAND, AMPLITUDE).inputs["elevator"]
    inputs = {"sweep": np.r_[frequency_sweep(t[active], BAND, AMPLITUDE, "logarithmic"), rest],
              "multisine": np.r_[np.tile(periodic, 2), rest]}
    rng = np.random.default_rng(seed)
    data = {}
    for name, u in inputs.items():
        y = control.forced_response(sys, t, u).outputs
        data[name] = FlightData(t, {"elevator": u}, {
            k: y[i] + NOISE_STD[k] * rng.standard_normal(t.size) for i, k in
            enumerate(sys.output_labels)})
    return ReadOnlyDict(data)


def frequency_domain_results(seed=SEED):
    """Compute the frequency-domain study of the Navion (the module notes).

    Parameters
    ----------
    seed : int
        Seed of the measurement noise.

    Returns
    -------
    FrequencyDomainResults

    See Also
    --------
    frequency_domain_manoeuvres : the data.
    unsteady_ss.fit_loes, unsteady_ss.frequency_output_error, unsteady_ss.design_input

    Examples
    --------
    >>> from unsteady_ss.paper.frequency_domain import frequency_domain_results
    >>> record = frequency_domain_results()
    >>> {k: round(v.damping, 3) for k, v in record.loes.items()}  # doctest: +NORMALIZE_WHITESPACE
    {'quasisteady': 0.519, 'unsteady': 0.567, 'measured sweep': 0.577,
     'measured multisine': 0.582}
    >>> record.design.best
    'multisine 1-12 rad/s'
    """
    aircraft = navion()
    models = {a: LongitudinalModel(aircraft, a) for a in ("quasisteady", "unsteady")}
    builder = models["unsteady"].builder(list(ESTIMATED))
    truth = models["unsteady"].values(list(ESTIMATED))
    data = frequency_domain_manoeuvres(seed)
    loes = {a: fit_loes(m) for a, m in models.items()}
    coherence = {}
    for name, record in data.items():
        measured = estimate_frequency_response(record, "elevator", list(NOISE_STD),
                                               list(MEASURED_OMEGA))
        coherence[name] = {k: float(measured.coherence[i, 0].min())
                           for i, k in enumerate(NOISE_STD)}
        loes[f"measured {name}"] = fit_loes(measured, airspeed=aircraft.condition.airspeed)
    start = {k: 0.8 * v for k, v in truth.items()}
    estimates, bounds = {}, {}
    for name, record in data.items():
        duration = record.time[-1] - record.time[0] + record.dt
        harmonics = 2 * np.pi * np.arange(1, int(BAND[1] * duration / (2 * np.pi)) + 1) / duration
        transforms = fourier_transform(record, harmonics[harmonics >= BAND[0]])
        by_frequency = frequency_output_error(builder, start, transforms, outputs=list(NOISE_STD))
        by_time = output_error(builder, start, record, outputs=list(NOISE_STD))
        estimates[f"{name} frequency"], bounds[f"{name} frequency"] = (
            dict(by_frequency.params), dict(by_frequency.std))
        estimates[f"{name} time"], bounds[f"{name} time"] = dict(by_time.params), dict(by_time.std)
    half = data["multisine"].time[: int(round(ACTIVE / SAMPLE_INTERVAL)) // 2]
    factors = {"sweep": relative_peak_factor(data["sweep"].inputs["elevator"][:half.size * 2]),
               "multisine (Schroeder)": float(multisine(half, ["elevator"], BAND, AMPLITUDE,
                                                        phases="schroeder")
                                              .relative_peak_factor["elevator"]),
               "multisine (optimised)": relative_peak_factor(
                   data["multisine"].inputs["elevator"][:half.size])}
    return FrequencyDomainResults(dict(truth), coherence, loes, estimates, bounds,
                                  {k: float(v) for k, v in factors.items()},
                                  _design(builder, truth))


def _design(builder, truth):
    """The Ds-optimal input for b and h among :data:`DESIGN_FAMILY`, 12 s each."""
    t = np.arange(0.0, 12.0, SAMPLE_INTERVAL)
    inputs = {f"multisine {lo:g}-{hi:g} rad/s": multisine(t, ["elevator"], (lo, hi), AMPLITUDE)
              .inputs["elevator"] for lo, hi in DESIGN_FAMILY["multisine"]}
    inputs |= {f"3211 of {w:g} s": multistep(t, "3211", w, AMPLITUDE)
               for w in DESIGN_FAMILY["3211"]}
    family = {k: FlightData(t, {"elevator": u}, {"q": 0 * t}) for k, u in inputs.items()}
    return design_input(builder, truth, family, NOISE_STD, criterion="Ds", parameters=["b", "h"])

