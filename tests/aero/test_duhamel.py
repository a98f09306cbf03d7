"""Tests of the Duhamel quadrature (Eq. 8-10).

References: closed forms (step, ramp of a pure pole), scipy quadrature
(including QAWC for Cauchy principal values) of the convolution written out
from the raw Eq. 13, and observed convergence orders.
"""

import numpy as np
import pytest
from scipy import integrate

from unsteady_ss import (
    JONES_WAGNER,
    PAPER_CONSTANTS,
    ExponentialModel,
    RationalModel,
    SingularIndicial,
    duhamel,
    tail_downwash_indicial,
    tail_downwash_kernel,
    theodorsen,
    wagner,
)


def test_duhamel_of_step_is_the_indicial_function():
    s = np.linspace(0, 30, 61)
    alpha = np.ones_like(s)
    assert np.allclose(duhamel(wagner, s, alpha), wagner(s), rtol=0, atol=1e-15)
    k = tail_downwash_kernel(6.0, 7.29)
    s2 = np.linspace(0, 30, 64)  # no sample on the pole
    assert np.allclose(duhamel(k, s2, np.ones_like(s2)), k(s2), rtol=1e-12)


def test_duhamel_of_step_on_the_pole_is_not_finite():
    k = tail_downwash_kernel(6.0, 7.29)
    s = np.linspace(0, 10.58, 3)  # s[1] = 5.29 = s*
    out = duhamel(k, s, np.ones(3))
    assert np.isnan(out[1]) and np.isfinite(out[[0, 2]]).all()


def test_duhamel_ramp_of_wagner_is_second_order():
    # alpha = s: C(t) = int_0^t phi(u) du (scipy quad reference).
    t_end = 12.0
    ref = integrate.quad(lambda u: float(wagner(u)), 0, t_end, epsabs=1e-12)[0]
    errs = []
    for n in (25, 50, 100, 200):
        s = np.linspace(0, t_end, n + 1)
        errs.append(abs(duhamel(wagner, s, s)[-1] - ref))
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(orders > 1.9), orders


def test_duhamel_sine_of_wagner_against_quadrature():
    omega = 0.4
    s = np.linspace(0, 25, 1001)
    alpha = np.sin(omega * s)
    got = duhamel(wagner, s, alpha)
    for t in (3.0, 11.0, 25.0):
        ref = integrate.quad(lambda x: float(wagner(t - x)) * omega * np.cos(omega * x), 0, t,
                             epsabs=1e-12, limit=200)[0]
        i = int(np.argmin(np.abs(s - t)))
        assert got[i] == pytest.approx(ref, abs=2e-5)


def test_duhamel_exponential_model_is_exact_for_piecewise_linear_alpha():
    model = ExponentialModel(1.0, [0.4, 0.2], [0.3, 2.0])
    s = np.array([0.0, 0.5, 1.7, 2.0, 4.5, 9.0])  # nonuniform
    alpha = np.array([0.0, 1.0, -0.5, 0.2, 0.2, 3.0])
    got = duhamel(model, s, alpha)
    for n in range(1, s.size):
        ref = 0.0
        for j in range(n):
            slope = (alpha[j + 1] - alpha[j]) / (s[j + 1] - s[j])
            ref += slope * integrate.quad(lambda x: float(model(s[n] - x)), s[j], s[j + 1],
                                          epsabs=1e-14)[0]
        assert got[n] == pytest.approx(ref, abs=1e-12)


def test_duhamel_nonzero_first_sample_is_a_step():
    s = np.linspace(0, 10, 101)
    got = duhamel(wagner, s, np.full_like(s, 0.3))
    assert np.allclose(got, 0.3 * wagner(s), atol=1e-15)


def test_duhamel_pole_ramp_matches_closed_form():
    # phi = 1/(x - x*), alpha = s: PV int_0^t du/(u - x*) = ln|t - x*| - ln x*.
    pole = SingularIndicial(lambda x: np.zeros_like(x), 5.29, 1.0)
    s = np.linspace(0, 20, 401)
    ref = np.log(np.abs(s - 5.29)) - np.log(5.29)
    assert np.max(np.abs(duhamel(pole, s, s) - ref)) < 1e-12


def _delayed_bump(s, omega, start):
    """alpha = 1 - cos(omega (s - start)) after `start`, 0 before: alpha' continuous."""
    return np.where(s > start, 1 - np.cos(omega * (s - start)), 0.0)


def test_duhamel_pole_sine_against_qawc_and_grid_on_pole():
    omega, x_star, start = 0.7, 5.0, 1.0
    pole = SingularIndicial(lambda x: np.zeros_like(x), x_star, 1.0)
    for n in (200, 400):  # the pole falls on grid points (h = 0.1, 0.05)
        s = np.linspace(0, 20, n + 1)
        got = duhamel(pole, s, _delayed_bump(s, omega, start))
        assert np.isfinite(got).all()
        for t in (3.0, 6.0, 9.0, 17.5):
            c = t - x_star  # alpha'(tau)/(t - tau - x*) = -alpha'(tau)/(tau - c)
            slope = lambda x: omega * np.sin(omega * (x - start))  # noqa: E731
            if c > start:
                ref = -integrate.quad(slope, start, t, weight="cauchy", wvar=c, epsabs=1e-12)[0]
            else:
                ref = integrate.quad(lambda x: slope(x) / (t - x - x_star), start, t,
                                     epsabs=1e-12)[0]
            i = int(np.argmin(np.abs(s - t)))
            assert got[i] == pytest.approx(ref, abs=2e-3 * (200 / n) ** 2)


def test_duhamel_pole_log_divergence_is_the_cell_average_on_a_sample():
    # alpha = s (alpha'(0) = 1): the PV is ln|t - x*| - ln x*, log-divergent
    # at t = x*. Off the pole the closed form; on the sample that hits it,
    # the mean of ln|v| over the half-cell 0 < v <= h/2, ln(h/2) - 1.
    pole = SingularIndicial(lambda x: np.zeros_like(x), 5.0, 1.0)
    s = np.linspace(0, 10, 101)
    out = duhamel(pole, s, s.copy())
    off = np.arange(s.size) != 50
    assert np.allclose(out[off], np.log(np.abs(s[off] - 5.0)) - np.log(5.0), atol=1e-12)
    assert out[50] == pytest.approx(np.log(0.05) - 1 - np.log(5.0), abs=1e-12)


def test_duhamel_smooth_start_sampled_on_the_pole_stays_finite():
    # Review reproducer: sin^2 has alpha'(0) = 0, but its sampled slope is
    # ~1e-6; a sample on s* must not turn into -inf.
    k = tail_downwash_kernel(6.0, 7.29)
    s = np.linspace(0, 10.58, 201)
    out = duhamel(k, s, np.sin(0.3 * s) ** 2)
    assert np.isfinite(out).all()
    assert abs(out[100] - 0.5 * (out[99] + out[101])) < 0.05


def test_duhamel_pole_on_graded_grid_against_qawc():
    omega, x_star, start = 0.7, 5.0, 1.0
    pole = SingularIndicial(lambda x: np.zeros_like(x), x_star, 1.0)
    errs = []
    for n in (200, 400, 800):
        s = 20.0 * np.linspace(0, 1, n + 1) ** 1.3  # smoothly graded, nonuniform
        got = duhamel(pole, s, _delayed_bump(s, omega, start))
        t = s[int(0.8 * n)]
        c = t - x_star
        slope = lambda x: omega * np.sin(omega * (x - start))  # noqa: E731
        ref = -integrate.quad(slope, start, t, weight="cauchy", wvar=c, epsabs=1e-13)[0]
        errs.append(abs(got[int(0.8 * n)] - ref))
    # Measured orders close to 2 on this grid.
    assert np.all(np.log2(np.array(errs[:-1]) / np.array(errs[1:])) > 1.6), errs


def test_duhamel_eq13_against_principal_value_quadrature():
    # Eq. 9 with the full Eq. 13 kernel, reference by QAWC on
    # phi(t - tau) (t - tau - s*) alpha'(tau) / (t - tau - s*), the smooth
    # numerator built from the raw printed formula (not the package's split).
    a_w, arm = 6.0, 7.29
    s_star = arm - 2.0
    omega = 0.3
    s = np.linspace(0, 20, 2001)
    alpha = np.sin(omega * s) ** 2
    got = duhamel(tail_downwash_kernel(a_w, arm), s, alpha)

    def numerator(tau, t):
        u = t - tau
        x = u - s_star
        if abs(x) < 1e-9:
            x = 1e-9
        return float(tail_downwash_indicial(u, a_w, arm)) * x

    for t in (4.0, 8.0, 15.0):
        c = t - s_star
        slope = lambda tau: omega * np.sin(2 * omega * tau)  # noqa: E731
        if c > 0:
            # 1/(t - tau - s*) = -1/(tau - c)
            ref = -integrate.quad(lambda tau: numerator(tau, t) * slope(tau), 0, t,
                                  weight="cauchy", wvar=c, epsabs=1e-11, limit=200)[0]
        else:
            ref = integrate.quad(lambda tau: float(tail_downwash_indicial(t - tau, a_w, arm))
                                 * slope(tau), 0, t, epsabs=1e-11, limit=200)[0]
        i = int(np.argmin(np.abs(s - t)))
        assert got[i] == pytest.approx(ref, abs=2e-5)


def test_duhamel_eq16_paper_kernel_has_finite_response_to_smooth_input():
    k = PAPER_CONSTANTS.downwash_model(7.29)
    for grid in (np.linspace(0, 30, 601), np.linspace(0, 10.58, 201)):  # the second hits s*
        out = duhamel(k, grid, _delayed_bump(grid, 0.4, 0.5))
        assert np.isfinite(out).all()


@pytest.mark.parametrize(
    ("s", "alpha", "error", "match"),
    [([0.0, 1.0, 1.0], [0, 1, 2], ValueError, r"s must be strictly increasing; got s\[1\] = 1.0"),
     ([0.0, 1.0], [0, 1, 2], ValueError, r"alpha must have the shape \(2,\) of s; got \(3,\)"),
     ([-1.0, 1.0], [0, 1], ValueError, r"s must be >= 0"),
     ([0.0, 1.0], [0, np.nan], ValueError, r"alpha must be finite"),
     ([[0.0, 1.0]], [[0, 1]], ValueError, r"s must have 1 dimension")],
)
def test_duhamel_rejects_bad_samples(s, alpha, error, match):
    with pytest.raises(error, match=match):
        duhamel(wagner, s, alpha)


def test_duhamel_rejects_bad_indicial():
    with pytest.raises(TypeError, match="indicial must be callable"):
        duhamel(3.0, [0.0, 1.0], [0.0, 1.0])
    s = np.linspace(0, 10.58, 21)  # a sample on s* = 5.29
    with pytest.raises(ValueError, match="non-finite value at s = 5.29.*SingularIndicial"):
        duhamel(lambda x: tail_downwash_indicial(x, 6.0, 7.29), s, s)
    with pytest.raises(ValueError, match="indicial must return an array of the shape"):
        duhamel(lambda x: np.zeros(3), [0.0, 1.0], [1.0, 1.0])


def test_duhamel_refuses_frequency_responses_given_as_the_indicial_function():
    # RationalModel, control.StateSpace and theodorsen are callables of the
    # Laplace variable p: their values at real s were taken as phi(s) (a
    # ComplexWarning at most) and gave plausible lift histories
    s = np.linspace(0.0, 10.0, 11)
    rational = RationalModel(0.5, [-1.0], [0.5], [], [])
    lag = JONES_WAGNER.to_statespace(time_base="half_chords")
    for indicial in (rational, lag):
        with pytest.raises(TypeError, match="indicial must be a function of half-chord time"):
            duhamel(indicial, s, np.ones_like(s))
    for indicial in (theodorsen, JONES_WAGNER.transfer_function):
        with pytest.raises(TypeError, match="indicial must return real numbers"):
            duhamel(indicial, s, np.ones_like(s))
    # the step response of that rational model is the indicial function it means:
    # a unit step in alpha returns it (exact: Duhamel of a step, Eq. 8)
    assert np.allclose(duhamel(rational.step_response, s, np.ones_like(s)),
                       rational.step_response(s), rtol=1e-14)


@pytest.mark.parametrize("which", ["wagner", "exponential", "eq13"])
def test_duhamel_uniform_fast_path_equals_general_path(which, monkeypatch):
    # The uniform-grid convolution and the per-sample loop are two codings of
    # the same quadrature: they must agree to rounding.
    import unsteady_ss.aero._duhamel_integral as module

    indicial = {"wagner": wagner, "exponential": ExponentialModel(1.0, [0.4, 0.2], [0.3, 2.0]),
                "eq13": tail_downwash_kernel(6.0, 7.29)}[which]
    s = np.linspace(0, 10.58, 213)  # h = 0.05: s* = 5.29 on the grid
    alpha = np.where(s > 0.5, 1 - np.cos(0.4 * (s - 0.5)), 0.0) + 0.02 * s
    fast = duhamel(indicial, s, alpha)
    monkeypatch.setattr(module, "_uniform_step", lambda s: None)
    slow = duhamel(indicial, s, alpha)
    assert np.allclose(fast, slow, rtol=0, atol=1e-12)


@pytest.mark.parametrize("which", ["wagner", "eq13"])
def test_duhamel_fft_equals_direct(which):
    indicial = {"wagner": wagner, "eq13": tail_downwash_kernel(6.0, 7.29)}[which]
    s = np.linspace(0, 40, 1601)
    alpha = np.where(s > 0.5, 1 - np.cos(0.4 * (s - 0.5)), 0.0)
    direct = duhamel(indicial, s, alpha, method="direct")
    fft = duhamel(indicial, s, alpha, method="fft")
    assert np.max(np.abs(fft - direct)) < 1e-10 * np.max(np.abs(direct))
    with pytest.raises(ValueError, match="method must be one of 'direct', 'fft'"):
        duhamel(indicial, s, alpha, method="spectral")


def test_duhamel_of_a_singular_indicial_at_one_sample_is_its_step_value():
    # one sample: no interval to integrate, only the step alpha_0 phi(0) of the regular
    # part plus the pole's alpha_0 strength / (0 - location) (Eq. 13 at s = s_0)
    kernel = SingularIndicial(wagner, 2.0, 0.5)
    expected = 3.0 * float(wagner(0.0)) + 3.0 * 0.5 / (0.0 - 2.0)
    got = duhamel(kernel, [1.0], [3.0])
    assert got.shape == (1,) and got[0] == pytest.approx(expected, rel=1e-14)
