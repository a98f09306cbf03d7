"""`fit_exponentials` does not report success on an ill-conditioned fit."""

import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.lti._exponential import AMPLITUDE_LIMIT, MAX_STARTS

S = np.linspace(0.0, 60.0, 301)


@pytest.mark.parametrize("seed", range(12))
def test_noisy_wagner_fits_with_too_many_terms_are_not_successes_with_huge_amplitudes(seed):
    # Regression: sigma 0.1 noise, 3 terms gave success=True with rates
    # [0.0608, 0.876, 0.876] and amplitudes [0.2, 31514.5, -31514.2].
    values = us.wagner(S) + np.random.default_rng(seed).normal(0.0, 0.1, S.size)
    fit = us.fit_exponentials(S, values, 3)
    amplitudes = fit.model.amplitudes
    if fit.success:
        assert np.sum(np.abs(amplitudes)) <= AMPLITUDE_LIMIT * np.ptp(values)
        rates = fit.model.rates
        assert np.all(np.diff(np.log(rates)) >= np.log1p(0.01))
        assert abs(fit.model.final_value) <= AMPLITUDE_LIMIT * np.max(np.abs(values))
    else:
        assert "fewer terms" in fit.message or "final_value" in fit.message


def test_cancelling_amplitudes_are_reported_with_the_advice():
    values = us.wagner(S) + np.random.default_rng(0).normal(0.0, 0.1, S.size)
    fit = us.fit_exponentials(S, values, 3)
    assert not fit.success and "fewer terms" in fit.message


def test_a_well_posed_fit_still_succeeds():
    # Reference: R. T. Jones's two-term approximation sampled exactly.
    fit = us.fit_exponentials(S, us.JONES_WAGNER(S), 2)
    assert fit.success
    assert fit.model.rates == pytest.approx([0.0455, 0.3], rel=1e-6)


def test_huge_fixed_values_and_start_counts_are_refused():
    with pytest.raises(ValueError, match="final_value must be at most 1e150 times"):
        us.fit_exponentials(S, us.wagner(S), 2, final_value=1e300)
    with pytest.raises(ValueError, match="initial_value must be at most 1e150 times"):
        us.fit_exponentials(S, us.wagner(S), 2, initial_value=-1e200)
    with pytest.raises(ValueError, match=f"n_starts must be <= {MAX_STARTS}"):
        us.fit_exponentials(S, us.wagner(S), 2, n_starts=10**7)


@pytest.mark.parametrize("magnitude", [1e-200, 1e-20, 1e20, 1e200])
def test_a_fit_does_not_depend_on_the_units_of_the_data(magnitude):
    # Regression (review): wagner * 1e-200 gave success=True at the starting
    # rates with an error of 63 % of the data; wagner * 1e200 overflowed in
    # scipy. Reference: the same fit of the unscaled data (a power-of-two
    # scaling is exact, other scalings change the rounding only).
    plain = us.fit_exponentials(S, us.wagner(S), 2)
    scaled = us.fit_exponentials(S, magnitude * us.wagner(S), 2)
    assert scaled.success == plain.success
    assert scaled.model.rates == pytest.approx(plain.model.rates, rel=1e-6)
    assert scaled.max_error == pytest.approx(magnitude * plain.max_error, rel=1e-5)
