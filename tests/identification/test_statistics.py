"""Tests of the statistics of an estimate and the checks of the result.

References: the Morelli-Klein middle matrix against its double sum written
out, O(N^2); for a model linear in the parameters the Cramér-Rao
covariance against the least-squares covariance ``(A^T A)^-1`` of the
weighted design ``A``, by ``numpy.linalg.pinv`` (an SVD); the
signal-to-noise ratio of sinusoids in closed form (RMS of ``A sin`` over
whole periods is ``A / sqrt 2``); planted outliers; a null direction built
into the information matrix.
"""

import numpy as np
import pytest

from unsteady_ss.identification._gauss_newton import measure, normal_equations
from unsteady_ss.identification._statistics import (
    colored_middle,
    correlation,
    covariance,
    estimate_statistics,
    not_identified,
    outlier_counts,
    signal_to_noise,
    verdict,
    weakest_direction_names,
)

RNG = np.random.default_rng(7)


@pytest.mark.parametrize("n", [60, 61, 64])  # padded to 120 = 2N, 125 (odd), 128 = 2N
def test_colored_middle_matrix_against_brute_force_double_sum(n):
    # sum_i sum_j S_i^T R^-1 R_vv(i - j) R^-1 S_j written out, O(N^2), with
    # correlated outputs: the FFT form must equal it.
    rng = np.random.default_rng(0)
    n_out, n_par = 3, 2
    v = rng.normal(size=(n, n_out))
    v[:, 1] += 0.5 * v[:, 0]
    s = rng.normal(size=(n, n_out, n_par))
    r = np.array([1.0, 2.0, 0.5])

    def rvv(k):
        return np.array([[sum(v[t + k, a] * v[t, b] for t in range(max(0, -k), min(n, n - k))) / n
                          for b in range(n_out)] for a in range(n_out)])

    brute = sum((s[i] / r[:, None]).T @ rvv(i - j) @ (s[j] / r[:, None])
                for i in range(n) for j in range(n))
    assert np.allclose(colored_middle(v, s, r), 0.5 * (brute + brute.T), atol=1e-10)


def test_cramer_rao_bounds_of_a_linear_model_are_the_least_squares_covariance():
    n, n_out, p = 300, 2, 3
    x = RNG.normal(size=(n, n_out, p))
    z = x @ np.array([1.0, -1.0, 2.0]) + RNG.normal(size=(n, n_out)) * [0.2, 0.5]
    w = 1 / np.sqrt(np.var(z, axis=0))  # any weights: fit at them, then use the point's R
    theta = np.linalg.lstsq((x * w[None, :, None]).reshape(-1, p), (z * w).reshape(-1),
                            rcond=None)[0]
    point = measure(theta, [(x @ theta, x)], [z])
    stats = estimate_statistics(point, ["a", "b"], np.ones(2), colored=True)
    scaled = (x / np.sqrt(point.noise)[None, :, None]).reshape(-1, p)  # R^-1/2 X
    want = np.linalg.pinv(scaled) @ np.linalg.pinv(scaled).T  # (A^T A)^-1 by SVD
    assert np.allclose(stats.cov, want, rtol=1e-10)
    assert np.allclose(stats.std, np.sqrt(np.diag(want)), rtol=1e-10)
    assert np.allclose(stats.corr, want / np.outer(stats.std, stats.std), rtol=1e-10)
    assert np.allclose(np.diag(stats.corr), 1.0) and np.allclose(stats.corr, stats.corr.T)
    assert not stats.singular and stats.std_corrected.shape == (p,)
    assert estimate_statistics(point, ["a", "b"], np.ones(2), colored=False).std_corrected is None


def test_a_singular_information_matrix_gives_nan_covariance():
    inverse = covariance(np.zeros((2, 2)))
    assert inverse.singular and np.all(np.isnan(inverse.cov))
    std, corr = correlation(inverse.cov)
    assert np.all(np.isnan(std)) and np.all(np.isnan(corr))


def test_covariance_is_the_inverse_as_a_frozen_record_and_refuses_a_non_square_matrix():
    info = np.array([[4.0, 1.0], [1.0, 2.0]])
    inverse = covariance(info)
    # reference: the inverse of a 2 x 2 matrix, [[d, -b], [-c, a]] / (ad - bc)
    assert np.allclose(inverse.cov, np.array([[2.0, -1.0], [-1.0, 4.0]]) / 7.0, rtol=1e-14)
    assert inverse.singular is False and not inverse.cov.flags.writeable
    with pytest.raises(ValueError, match=r"info must be a square matrix; got shape \(2, 3\)"):
        covariance(np.ones((2, 3)))  # np.linalg.inv's refusal was taken as "singular"
    with pytest.raises(ValueError, match="info must have 2 dimension"):
        covariance(np.ones(3))
    with pytest.raises(ValueError, match="info must be finite"):
        covariance([[1.0, np.nan], [0.0, 1.0]])


def test_correlation_of_a_known_covariance():
    std = np.array([2.0, 0.5])
    cov = np.array([[4.0, -0.6], [-0.6, 0.25]])  # correlation -0.6 by construction
    got_std, corr = correlation(cov)
    assert np.allclose(got_std, std) and np.allclose(corr, [[1.0, -0.6], [-0.6, 1.0]])


def test_signal_to_noise_of_sinusoids_in_closed_form():
    t = np.linspace(0, 2 * np.pi, 400, endpoint=False)  # whole periods
    fitted = [np.column_stack([3.0 * np.sin(t) + 7.0, 0.1 * np.sin(2 * t)]),
              np.column_stack([1.0 * np.sin(t), 0.3 * np.sin(3 * t)])]
    noise = np.array([0.25, 0.01])  # std 0.5 and 0.1
    snr = signal_to_noise(fitted, noise, ["a", "b"])
    # the mean square about the mean, averaged over the two manoeuvres
    assert snr["a"] == pytest.approx(np.sqrt((9.0 / 2 + 1.0 / 2) / 2) / 0.5, rel=1e-12)
    assert snr["b"] == pytest.approx(np.sqrt((0.01 / 2 + 0.09 / 2) / 2) / 0.1, rel=1e-12)


def test_planted_outliers_are_counted():
    v = [RNG.normal(size=(1000, 2)) * 0.1 * [1, 1e-12], RNG.normal(size=(500, 2)) * 0.1]
    v[0][[10, 20], 0] = 1.0  # 10 sigma
    v[1][5, 0] = -0.7  # 7 sigma
    v[1][7, 1] = 1.0  # on the second output, but it is fitted to rounding
    counts = outlier_counts(v, np.array([0.01, 0.01]), np.array([False, True]), ["a", "b"])
    assert counts == {"a": 3, "b": 0}


def test_the_null_direction_is_named():
    x = RNG.normal(size=(50, 3))
    x[:, 1] = x[:, 0]  # "a" and "b" enter only through their sum
    info = x.T @ x
    names = weakest_direction_names(info, ["a", "b", "c"])
    assert sorted(names) == ["a", "b"]
    assert not_identified(info, ["a", "b", "c"]).startswith(
        "the information matrix is singular: the data do not identify ")


class _Stats:
    def __init__(self, singular=False, outliers=None, snr=None, n_residuals=100):
        self.singular = singular
        self.outliers = outliers or {"q": 0}
        self.signal_to_noise = snr or {"q": 10.0}
        self.n_residuals = n_residuals


@pytest.mark.parametrize(("success", "stats", "vector", "expected"), [
    (True, _Stats(), [1.0], (True, "ok")),
    (True, _Stats(singular=True), [1.0], (False, "information matrix is singular at the estimate")),
    (False, _Stats(singular=True), [1.0], (False, "ok")),  # keeps the first reason
    (False, _Stats(), [np.inf], (False, "the estimate is not finite")),  # always reported
    (True, _Stats(outliers={"q": 2}), [1.0], (False, "outliers")),
    (False, _Stats(outliers={"q": 2}), [1.0], (False, "ok")),
    (True, _Stats(snr={"q": 2.0}), [1.0], (False, "too little excitation")),
    (True, _Stats(outliers={"q": 1}, snr={"q": 2.0}), [1.0], (False, "outliers")),
    # a few outliers (1 in 1000 samples, below the default fraction 0.5 %): a warning
    (True, _Stats(outliers={"q": 1}, n_residuals=1000), [1.0], (True, "a few outliers")),
])
def test_verdict_order(success, stats, vector, expected):
    got = verdict(success, "ok", stats, np.array(vector), 3.0, 0.005)
    assert got[0] == expected[0] and expected[1] in got[1]


def test_the_outlier_and_excitation_messages():
    _, msg, _ = verdict(True, "ok", _Stats(outliers={"q": 2, "a": 0}), np.ones(1), 3.0)
    assert msg.startswith("the residuals contain outliers (samples beyond 6 sigma: q 2, more "
                          "than 0.00% of the samples)")
    ok, msg, warnings = verdict(True, "ok", _Stats(outliers={"q": 2}, n_residuals=1000),
                                np.ones(1), 3.0, 0.005)
    assert ok and warnings == ["a few outliers in the residuals (samples beyond 6 sigma: q 2); "
                               "check those samples"] and msg == "ok; " + warnings[0]
    _, msg, _ = verdict(True, "ok", _Stats(snr={"q": 2.0, "a": 1.25}), np.ones(1), 3.0)
    # the "noise" is the residuals' RMS, which holds any process noise too: the message
    # says so, and names the estimator that models it (a new user read it as "fly bigger")
    assert msg == ("too little excitation: the fitted response is below 3 times the noise on "
                   "every output (q 2, a 1.2); the noise is the residuals' RMS: a larger input "
                   "raises the ratio, and if the residuals hold process noise (turbulence, "
                   "coloured residuals) filter_error models it")


def test_statistics_reuse_the_loops_normal_equations():
    # the information matrix of the statistics is the loop's, bit for bit
    x = RNG.normal(size=(40, 2, 2))
    z = RNG.normal(size=(40, 2))
    point = measure(np.zeros(2), [(np.zeros((40, 2)), x)], [z])
    info, _ = normal_equations(point.residuals, point.sensitivities, point.noise)
    stats = estimate_statistics(point, ["a", "b"], np.ones(2))
    assert np.array_equal(stats.cov, np.linalg.inv(info))
