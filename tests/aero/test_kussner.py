"""Tests of unsteady_ss.aero._gust: Sears's function and Küssner's function.

Every reference here is independent of what the module computes (the
modified-Bessel form of Sears's function and the branch-cut quadrature of
Küssner's function):

* Sears's (1941) own form ``S = [J0 - i J1] C + i J1`` (Bisplinghoff, Ashley
  & Halfman, *Aeroelasticity*, 1955, sec. 5-7), built here from scipy's J0,
  J1, Y0, Y1 (Theodorsen's ``C`` too), and mpmath's Bessel K at 30 digits;
* two Fourier-integral inversions of that frequency response (sine and
  cosine forms, QUADPACK's QAWF via ``scipy.integrate.quad(weight=...)``),
  whose agreement for ``s > 0`` is also the causality test (their
  difference is twice the response at ``-s``);
* mpmath's Talbot inversion (``mpmath.invertlaplace``) of the Laplace
  transform ``e^{-p} / (p^2 (K0 + K1))`` with mpmath's Bessel functions;
* the small- and large-``s`` expansions derived from the large- and small-
  ``p`` expansions of that transform (module docstring, Eq. G7, G8);
* the published coefficients of the Sears-Sparks and Jones approximations.
"""

from __future__ import annotations

import math
import warnings

import control
import mpmath
import numpy as np
import pytest
from scipy import integrate, special

from unsteady_ss.aero._gust import (
    JONES_KUSSNER,
    JONES_KUSSNER_AMPLITUDES,
    JONES_KUSSNER_RATES,
    KUSSNER_METHODS,
    SEARS_REFERENCES,
    SEARS_SPARKS_KUSSNER,
    SEARS_SPARKS_KUSSNER_AMPLITUDES,
    SEARS_SPARKS_KUSSNER_RATES,
    kussner,
    sears,
)
from unsteady_ss.lti._exponential import fit_exponentials

# ---------------------------------------------------------------- references


def _sears_jy(k, reference="leading_edge"):
    """Sears's S(k) = [J0 - i J1] C + i J1 (Sears 1941), C from J and Y; scalar k > 0.

    ``reference="leading_edge"`` multiplies by ``exp(-i k)``: the gust
    reaches mid-chord one half-chord after the leading edge.
    """
    j0, j1, y0, y1 = special.j0(k), special.j1(k), special.y0(k), special.y1(k)
    den = (j1 + y0) ** 2 + (y1 - j0) ** 2
    c = complex((j1 * (j1 + y0) + y1 * (y1 - j0)) / den, -(y1 * y0 + j1 * j0) / den)
    s = (j0 - 1j * j1) * c + 1j * j1
    return s * np.exp(-1j * k) if reference == "leading_edge" else s


def _sears_mpmath(k, reference):
    """S(p) = 1 / (p (K0 + K1)) at p = i k with mpmath's K (30 digits)."""
    with mpmath.workdps(30):
        p = mpmath.mpc(0, k)
        value = 1 / (p * (mpmath.besselk(0, p) + mpmath.besselk(1, p)))
        if reference == "leading_edge":
            value *= mpmath.exp(-p)
        return complex(value)


def _quad(func, a, b, **kwargs):
    """scipy.integrate.quad that fails loudly instead of warning."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", integrate.IntegrationWarning)
        value, _ = integrate.quad(func, a, b, epsabs=1e-13, epsrel=1e-12, limit=400, **kwargs)
    return value


def _kussner_fourier_sine(s, split=1.0):
    """psi(s) = (2/pi) int_0^inf Re S_0(k) sin(k s)/k dk, s > 0.

    The inversion of a causal response from the real part of its frequency
    response (Bisplinghoff, Ashley & Halfman, sec. 5-7, as for Wagner's
    function from F(k)). Re S_0 ~ (4 pi k)^(-1/2): the integrand decays like
    k^(-3/2). [0, split] by adaptive quadrature (``sin(ks)/k`` written as
    ``s sinc``), [split, inf) by QAWF.
    """
    head = _quad(lambda k: _sears_jy(k).real * s * np.sinc(k * s / np.pi) if k > 0 else s,
                 0.0, split)
    tail = _quad(lambda k: _sears_jy(k).real / k, split, np.inf, weight="sin", wvar=s)
    return 2.0 / np.pi * (head + tail)


def _kussner_fourier_cosine(s, split=1.0):
    """psi(s) = 1 + (2/pi) int_0^inf Im S_0(k) cos(k s)/k dk, s > 0 (Im S_0/k ~ ln k at 0)."""
    head = _quad(lambda k: _sears_jy(k).imag / k * np.cos(k * s), 0.0, split)
    tail = _quad(lambda k: _sears_jy(k).imag / k, split, np.inf, weight="cos", wvar=s)
    return 1.0 + 2.0 / np.pi * (head + tail)


def _kussner_talbot(s):
    """mpmath's Talbot inversion of e^{-p} / (p^2 (K0(p) + K1(p))) at 20 digits."""
    with mpmath.workdps(20):
        def transform(p):
            return mpmath.exp(-p) / (p**2 * (mpmath.besselk(0, p) + mpmath.besselk(1, p)))

        return float(mpmath.invertlaplace(transform, s, method="talbot"))


def _kussner_small_s(s):
    """psi(s) = sqrt(2 s)/pi (1 - s/12 + s^2/96 - 23 s^3/13440) + O(s^(9/2)).

    From S_0(p) = (2 pi p)^(-1/2) (1 - 1/(8p) + 5/(128 p^2) - 23/(1024 p^3)
    + ...) at large p (Hankel asymptotics of K0 + K1, worked out by hand),
    term by term: L^-1[p^(-n-3/2)] = s^(n+1/2) / Gamma(n + 3/2).
    """
    return math.sqrt(2.0) / math.pi * np.sqrt(s) * (
        1.0 - s / 12.0 + s**2 / 96.0 - 23.0 * s**3 / 13440.0
    )


def _kussner_large_s(s):
    """psi(s) = 1 - 1/s + (1/2 - 2 ln 2s)/s^2 + O(ln(s)^2/s^3).

    From psi_bar = e^{-p} S(p)/p, S(p) = 1 + pL + p^2 (L^2 - L/2 + 1/4)
    + ... (L = ln(p/2) + gamma), so psi_bar = 1/p + (L - 1)
    + p (L^2 - 3L/2 + 3/4) + ...; L^-1[ln p] = -1/s, L^-1[p ln p] = 1/s^2,
    L^-1[p ln^2 p] = 2 (1 - gamma - ln s)/s^2.
    """
    return 1.0 - 1.0 / s + (0.5 - 2.0 * np.log(2.0 * s)) / s**2


# ------------------------------------------------------------------- sears


@pytest.mark.parametrize("reference", SEARS_REFERENCES)
def test_kussner_sears_matches_the_bessel_j_form(reference):
    # Sears's own J/C form; measured max difference 1.2e-15 on [0.001, 100].
    k = np.geomspace(1e-3, 100.0, 60)
    ours = sears(k, reference=reference)
    ref = np.array([_sears_jy(kk, reference) for kk in k])
    np.testing.assert_allclose(ours, ref, rtol=0, atol=1e-13)


@pytest.mark.parametrize("k", [1e-12, 1e-9, 2e-9, 1e-6, 0.01, 0.5, 1.0, 3.0, 30.0, 9e3, 1.1e4,
                               1e6, 1e10, 1e15])
@pytest.mark.parametrize("reference", SEARS_REFERENCES)
def test_kussner_sears_matches_mpmath(k, reference):
    ref = _sears_mpmath(k, reference)
    # mid-chord at huge k: exp(i k) itself is only good to ~k * 1e-16 in phase
    tol = 1e-14 if reference == "leading_edge" else 1e-14 + 2e-16 * k * abs(ref)
    assert abs(complex(sears(k, reference)) - ref) < tol


def test_kussner_sears_limits_and_shapes():
    assert complex(sears(0.0)) == 1.0
    assert complex(sears(0, reference="leading_edge")) == 1.0
    k = np.array([1e-300, 1e-100, 1e17, 1e300])
    for reference in SEARS_REFERENCES:
        values = sears(k, reference)
        assert np.all(np.isfinite(values))
        np.testing.assert_allclose(values[:2], 1.0, atol=1e-95)
        # |S| -> (2 pi k)^(-1/2) (Eq. G3)
        np.testing.assert_allclose(np.abs(values[2:]), (2 * np.pi * k[2:]) ** -0.5, rtol=1e-15)
    # the phase of S_0 tends to -pi/4
    assert np.angle(complex(sears(1e17, "leading_edge"))) == pytest.approx(-np.pi / 4, abs=1e-15)
    assert sears(0.5).shape == ()
    assert sears(np.ones((2, 3)), "leading_edge").shape == (2, 3)
    assert sears([]).shape == (0,) and sears([]).dtype == complex


def test_kussner_sears_rejects_bad_input():
    with pytest.raises(ValueError, match=r"k must be >= 0; got (np\.float64\()?-1\.0"):
        sears(-1.0)
    with pytest.raises(ValueError, match="k must be finite"):
        sears([1.0, np.nan])
    with pytest.raises(TypeError, match="k must be real"):
        sears(1j)
    with pytest.raises(ValueError, match=r"reference must be one of 'midchord', 'leading_edge'"):
        sears(1.0, reference="trailing_edge")
    with pytest.raises(ValueError, match="reference must be one of"):
        sears(1.0, reference=None)


# ------------------------------------------------------- exact vs references


# Measured max |exact - Fourier| over these s: 1.8e-15 (sine form) and
# 2.3e-15 (cosine form).
@pytest.mark.parametrize("s", [0.05, 0.5, 1.0, 2.0, 5.0, 20.0, 100.0, 200.0])
def test_kussner_exact_matches_fourier_sine_integral(s):
    assert float(kussner(s)) == pytest.approx(_kussner_fourier_sine(s), abs=1e-12)


@pytest.mark.parametrize("s", [0.05, 0.7, 3.0, 30.0, 150.0])
def test_kussner_exact_matches_fourier_cosine_integral(s):
    assert float(kussner(s)) == pytest.approx(_kussner_fourier_cosine(s), abs=1e-12)


def test_kussner_response_is_causal():
    # The full Fourier inversion of S_0(k)/(ik) at -s is
    # (cosine form(s) - sine form(s)) / 2: zero before the gust arrives.
    for s in (0.1, 1.0, 10.0):
        before = 0.5 * (_kussner_fourier_cosine(s) - _kussner_fourier_sine(s))
        assert abs(before) < 1e-13
    assert np.all(kussner(np.array([-1e300, -5.0, -1e-300])) == 0.0)
    for method in KUSSNER_METHODS:
        assert float(kussner(-1e-12, method=method)) == 0.0


def test_kussner_midchord_reference_is_not_causal():
    # With the mid-chord reference the same two Fourier forms disagree: the
    # response at -s is psi(1 - s), nonzero for 0 < s < 1 (Eq. G4).
    def sine(s):
        tail_sin = _quad(lambda k: _sears_jy(k, "midchord").real / k, 1.0, np.inf,
                         weight="sin", wvar=s)
        head = _quad(lambda k: _sears_jy(k, "midchord").real * s * np.sinc(k * s / np.pi)
                     if k > 0 else s, 0.0, 1.0)
        return 2.0 / np.pi * (head + tail_sin)

    def cosine(s):
        head = _quad(lambda k: _sears_jy(k, "midchord").imag / k * np.cos(k * s), 0.0, 1.0)
        tail = _quad(lambda k: _sears_jy(k, "midchord").imag / k, 1.0, np.inf,
                     weight="cos", wvar=s)
        return 1.0 + 2.0 / np.pi * (head + tail)

    for s in (0.25, 0.5):
        before = 0.5 * (cosine(s) - sine(s))
        assert before == pytest.approx(float(kussner(1.0 - s)), abs=1e-7)
        assert before > 0.2


@pytest.mark.parametrize("s", [1e-4, 0.3, 2.0, 15.0, 120.0])
def test_kussner_exact_matches_mpmath_talbot(s):
    # Measured |difference| <= 1.7e-15 (1.9e-15 over 79 points on [1e-10, 1e9]).
    assert float(kussner(s)) == pytest.approx(_kussner_talbot(s), abs=1e-13)


def test_kussner_is_zero_at_zero_and_starts_like_a_square_root():
    assert float(kussner(0.0)) == 0.0
    # Residual ~ c s^(9/2); the series is checked to 1e-14 absolute.
    s = np.array([1e-12, 1e-8, 1e-4, 1e-3, 1e-2, 0.05])
    assert np.all(np.abs(kussner(s) - _kussner_small_s(s)) <= 1e-14 + 1e-3 * s**4.5)
    # the leading term: psi ~ sqrt(2 s)/pi, not (2/pi) sqrt(2 s)
    assert float(kussner(1e-8)) / math.sqrt(2e-8) == pytest.approx(1.0 / math.pi, rel=1e-8)


def test_kussner_large_s_asymptote():
    # Residual measured -5.4 .. -5.7 ln(s)^2 / s^3 on [200, 1e5].
    s = np.array([200.0, 500.0, 1e3, 1e4, 1e5])
    residual = kussner(s) - _kussner_large_s(s)
    assert np.all(np.abs(residual) <= 6.5 * np.log(s) ** 2 / s**3)
    # leading behaviour 1 - 1/s (1 - psi is only resolved to ~1e-16 / (1/s))
    big = np.array([1e7, 1e9, 1e12])
    np.testing.assert_allclose(big * (1.0 - kussner(big)), 1.0, rtol=1e-4)


def test_kussner_tends_to_one_monotonically_and_concavely():
    # psi' = int x e^{-xs} g > 0 and psi'' = -int x^2 e^{-xs} g < 0 (g > 0, Eq. G5)
    s = np.linspace(0.0, 500.0, 5001)
    psi = kussner(s)
    assert np.all(np.diff(psi) > 0)
    assert np.all(np.diff(psi, 2) < 1e-15)
    assert np.all((psi >= 0.0) & (psi < 1.0))
    huge = kussner(np.array([1e100, 1e308, np.finfo(float).max]))
    assert np.all(huge == 1.0)


def test_kussner_chunked_evaluation_matches_pointwise():
    # More points than one block of exp(-outer(s, x)), so several blocks.
    s = np.linspace(-10.0, 300.0, 4001)
    psi = kussner(s)
    for i in (0, 129, 130, 1500, 2999, 4000):
        assert psi[i] == pytest.approx(float(kussner(s[i])), abs=1e-15)


# ------------------------------------------------------------ approximations


def _exact_on_grid():
    s = np.linspace(0.0, 200.0, 20001)
    return s, kussner(s)


def test_kussner_approximations_use_the_published_coefficients():
    # Sears & Sparks (1941); R. T. Jones, as quoted by Bisplinghoff, Ashley &
    # Halfman (1955) sec. 5-7 and Leishman (2006) ch. 8.
    assert SEARS_SPARKS_KUSSNER_AMPLITUDES == (0.5, 0.5)
    assert SEARS_SPARKS_KUSSNER_RATES == (0.13, 1.0)
    assert JONES_KUSSNER_AMPLITUDES == (0.236, 0.513, 0.171)
    assert JONES_KUSSNER_RATES == (0.058, 0.364, 2.42)
    s = np.array([0.0, 0.4, 3.0, 40.0])
    np.testing.assert_allclose(
        kussner(s, "sears_sparks"), 1 - 0.5 * np.exp(-0.13 * s) - 0.5 * np.exp(-s), atol=1e-15)
    np.testing.assert_allclose(
        kussner(s, "jones"),
        1 - 0.236 * np.exp(-0.058 * s) - 0.513 * np.exp(-0.364 * s) - 0.171 * np.exp(-2.42 * s),
        atol=1e-15)
    for model in (SEARS_SPARKS_KUSSNER, JONES_KUSSNER):
        assert model.final_value == 1.0
    assert SEARS_SPARKS_KUSSNER.initial_value == 0.0
    assert JONES_KUSSNER.initial_value == pytest.approx(0.08, abs=1e-15)


def test_kussner_approximations_within_known_error():
    s, exact = _exact_on_grid()
    sears_sparks = np.abs(kussner(s, "sears_sparks") - exact)
    jones = np.abs(kussner(s, "jones") - exact)
    # Measured: Sears-Sparks 0.0946 at s = 0.21, 0.0340 for s >= 5 (s ~ 26);
    # Jones 0.08 at s = 0 (its jump), 0.0152 for s >= 0.2, 0.0124 for s >= 1
    # (s ~ 66).
    assert 0.094 < sears_sparks.max() < 0.095
    assert sears_sparks[s >= 5].max() < 0.035
    assert jones.max() == pytest.approx(0.08, abs=1e-12)
    assert jones[s >= 0.2].max() < 0.016
    assert jones[s >= 1].max() < 0.0125
    # Jones's three terms are the better fit away from s = 0 ...
    assert np.sqrt(np.mean(jones**2)) < np.sqrt(np.mean(sears_sparks**2)) / 1.9


@pytest.mark.parametrize("model", [JONES_KUSSNER, SEARS_SPARKS_KUSSNER],
                         ids=["jones", "sears_sparks"])
def test_kussner_approximations_as_lag_states(model):
    # python-control's step response of the lag-state realisation is the
    # closed-form sum of exponentials.
    s = np.linspace(0.0, 60.0, 601)
    sys = model.to_statespace(input_name="w_g", output_name="CL_gust", time_base="half_chords")
    response = control.step_response(sys, s).outputs.ravel()
    np.testing.assert_allclose(response, model(s), rtol=0, atol=1e-9)
    assert control.dcgain(sys) == pytest.approx(1.0, abs=1e-12)


# Fits of c0 - sum a_i exp(-b_i s) with c0 = 1, psi(0) = 0 to the exact
# function at s = 0, 0.1, ..., 200 (2001 samples), measured:
# terms  max error  rms error
#   1     0.1859     0.0322
#   2     0.1056     0.0120
#   3     0.0640     0.0042
#   4     0.0262     0.0014
FIT_ERRORS = {1: (0.1859, 0.0322), 2: (0.1056, 0.0120), 3: (0.0640, 0.0042),
              4: (0.0262, 0.0014)}


@pytest.mark.parametrize("n_terms", sorted(FIT_ERRORS))
def test_kussner_exponential_fit_errors_by_number_of_terms(n_terms):
    s = np.linspace(0.0, 200.0, 2001)
    exact = kussner(s)
    fit = fit_exponentials(s, exact, n_terms, final_value=1.0, initial_value=0.0)
    assert fit.success
    max_error, rms_error = FIT_ERRORS[n_terms]
    assert fit.max_error == pytest.approx(max_error, abs=5e-4)
    assert fit.rms_error == pytest.approx(rms_error, abs=5e-4)
    # the realised lag states reproduce the fitted model
    response = control.step_response(fit.model.to_statespace(time_base="half_chords"), s[:301]).outputs.ravel()
    np.testing.assert_allclose(response, fit.model(s[:301]), rtol=0, atol=1e-9)


# ----------------------------------------------------- shapes and validation


@pytest.mark.parametrize("method", KUSSNER_METHODS)
def test_kussner_preserves_shape(method):
    out = kussner(1.5, method=method)
    assert isinstance(out, np.ndarray) and out.shape == () and out.dtype == float
    out = kussner(np.full((3, 4), 2.0), method=method)
    assert out.shape == (3, 4)
    np.testing.assert_allclose(out, float(kussner(2.0, method=method)), rtol=1e-15)
    assert kussner([1, 2, 3], method=method).dtype == float
    assert kussner(np.zeros((2, 0)), method=method).shape == (2, 0)
    assert kussner([], method=method).shape == (0,)


@pytest.mark.parametrize(
    ("bad", "error", "match"),
    [
        (np.nan, ValueError, "s must be finite; got nan"),
        ([1.0, np.inf], ValueError, "s must be finite; got inf"),
        ("1.0", TypeError, "s must be real numbers; got a string"),
        (1.0 + 0j, TypeError, "s must be real numbers"),
        ([1.0, "a"], TypeError, "s must be real numbers"),
        (True, TypeError, "s must be real numbers"),
    ],
)
def test_kussner_rejects_bad_s(bad, error, match):
    with pytest.raises(error, match=match):
        kussner(bad)


@pytest.mark.parametrize("method", ["Exact", "wagner", "", None, 1])
def test_kussner_rejects_unknown_method(method):
    with pytest.raises(ValueError, match=r"method must be one of 'exact', 'sears_sparks', 'jones'"):
        kussner(1.0, method=method)


def test_kussner_no_warnings_at_extreme_s():
    # s * x overflows for the largest s; the result must still be clean
    # (pytest turns any warning into an error).
    s = np.array([-np.finfo(float).max, 0.0, 5e-324, 1e-300, 1e300, np.finfo(float).max])
    for method in KUSSNER_METHODS:
        psi = kussner(s, method=method)
        assert np.all(np.isfinite(psi))
        assert psi[0] == 0.0 and math.isclose(psi[-1], 1.0)
    assert float(kussner(5e-324)) < 2e-15
