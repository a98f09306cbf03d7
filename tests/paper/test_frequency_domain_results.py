"""results.json["frequency_domain"]: the Navion's frequency-domain study, against references.

References: the truth the data were simulated with (estimates within their bounds);
the two estimators against each other (frequency-domain output error on the
transforms, time-domain output error on the samples: the same likelihood of the
same data, so the same estimate to a fraction of a bound); a constant-amplitude
sine's relative peak factor, 1 by its definition (peak / (sqrt(2) rms)); the
equivalent systems of the models (fit_loes on exact responses) for the measured ones.
"""

import numpy as np
import pytest

from unsteady_ss.paper import results
from unsteady_ss.paper.frequency_domain import (ESTIMATED, NOISE_STD, FrequencyDomainResults,
                                               frequency_domain_manoeuvres)


@pytest.fixture(scope="module")
def record(produced):
    """``frequency_domain_results()``, as the main job's run (`produced`) computed it."""
    return produced[1].frequency_domain


def test_the_estimates_are_within_their_bounds_of_the_truth(record):
    for key, estimate in record.estimates.items():
        for name in ESTIMATED:
            error = abs(estimate[name] - record.truth[name])
            assert error < 3.5 * record.bounds[key][name], (key, name)


def test_frequency_and_time_domain_estimates_agree(record):
    for manoeuvre in ("sweep", "multisine"):
        freq, time = record.estimates[f"{manoeuvre} frequency"], record.estimates[f"{manoeuvre} time"]
        for name in ESTIMATED:
            bound = record.bounds[f"{manoeuvre} time"][name]
            assert abs(freq[name] - time[name]) < 0.5 * bound, (manoeuvre, name)
            # and the bounds agree to 25 %: the same information, counted twice ways
            ratio = record.bounds[f"{manoeuvre} frequency"][name] / bound
            assert 0.8 < ratio < 1.25, (manoeuvre, name, ratio)


def test_the_measured_equivalent_systems_are_the_models(record):
    model = record.loes["unsteady"]  # the data come from the unsteady model
    for name in ("measured sweep", "measured multisine"):
        loes = record.loes[name]
        assert loes.frequency == pytest.approx(model.frequency, rel=0.02)
        assert loes.damping == pytest.approx(model.damping, rel=0.05)
        assert loes.levels == model.levels
    assert min(min(c.values()) for c in record.least_coherence.values()) > 0.95


def test_the_relative_peak_factors(record):
    factors = record.relative_peak_factors
    assert factors["sweep"] == pytest.approx(1.0, abs=0.01)  # a sine of constant amplitude
    assert factors["multisine (optimised)"] < factors["multisine (Schroeder)"]
    assert factors["multisine (optimised)"] < 1.1


def test_the_design_prefers_the_multisine_of_the_short_period_band(record):
    design = record.design
    assert design.parameters == ("b", "h") and design.best == "multisine 1-12 rad/s"
    # Ds is the criterion of the bounds of b and h together: the best has the smallest
    # determinant of their covariance block (a second computation, by the inverse)
    dets = {k: np.linalg.det(np.linalg.inv(m)[2:, 2:]) for k, m in design.information.items()}
    assert min(dets, key=dets.get) == design.best


def test_the_record_reads_back_and_fits_the_schema(record):
    assert FrequencyDomainResults.from_dict(record.to_dict()) == record
    schema = results.RESULTS_SCHEMA["frequency_domain?"]
    assert results.validate_results(record.to_dict(), schema, "frequency_domain",
                                    strict=True) == []


def test_the_manoeuvres_are_a_read_only_mapping_of_their_records():
    # reference: the noise that was added, by its seed: two calls with one seed give the same
    # records, another seed other noise; the mapping cannot be changed in place
    data = frequency_domain_manoeuvres()
    assert list(data) == ["sweep", "multisine"] and data == frequency_domain_manoeuvres()
    assert data["sweep"] != frequency_domain_manoeuvres(seed=12)["sweep"]
    assert set(data["sweep"].outputs) == set(NOISE_STD)
    with pytest.raises(TypeError, match="read-only"):
        data["sweep"] = data["multisine"]
