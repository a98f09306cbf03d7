"""Tests of unsteady_ss.wagner_function.

Every reference here is independent of the branch-cut quadrature that
``wagner(..., method="exact")`` uses:

* the Fourier-integral inversion of Theodorsen's function (Bisplinghoff,
  Ashley & Halfman, *Aeroelasticity*, 1955),
  ``phi(s) = (2/pi) int_0^inf F(k)/k sin(k s) dk``
  ``      = 1 + (2/pi) int_0^inf G(k)/k cos(k s) dk``,
  with ``F + iG`` built here from scipy's J0, J1, Y0, Y1 (not from
  ``theodorsen``, which uses the Hankel functions) and integrated with
  QUADPACK's QAWF (``scipy.integrate.quad(weight="sin" / "cos")``);
* the small- and large-``s`` expansions of ``phi`` derived from the large-
  and small-``p`` expansions of its Laplace transform ``C(p)/p``;
* mpmath's Bessel functions for Theodorsen's function, and the 4-digit
  table values of F and G found in standard texts.
"""

from __future__ import annotations

import math
import warnings

import mpmath
import numpy as np
import pytest
from scipy import integrate, special

import unsteady_ss as us
from unsteady_ss.aero._wagner_function import (
    JONES_WAGNER_AMPLITUDES,
    JONES_WAGNER_RATES,
    WAGNER_METHODS,
    theodorsen,
    wagner,
)

# ---------------------------------------------------------------- references


def _theodorsen_fg(k):
    """F(k), G(k) from J and Y (Theodorsen 1935), for a scalar k > 0."""
    j0, j1, y0, y1 = special.j0(k), special.j1(k), special.y0(k), special.y1(k)
    den = (j1 + y0) ** 2 + (y1 - j0) ** 2
    return (j1 * (j1 + y0) + y1 * (y1 - j0)) / den, -(y1 * y0 + j1 * j0) / den


def _quad(func, a, b, **kwargs):
    """scipy.integrate.quad that fails loudly instead of warning."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", integrate.IntegrationWarning)
        value, _ = integrate.quad(func, a, b, epsabs=1e-13, epsrel=1e-12, limit=200, **kwargs)
    return value


def _wagner_fourier_sine(s, split=1.0):
    """phi(s) = 1/2 + (2/pi) int_0^inf (F(k) - 1/2)/k sin(k s) dk.

    The constant 1/2 of F is taken out analytically
    (``int_0^inf sin(k s)/k dk = pi/2``) so that the remaining integrand
    decays like k^-3. [0, split] by plain adaptive quadrature (``sin(ks)/k``
    written as ``s sinc``), [split, inf) by QAWF.
    """
    head = _quad(
        lambda k: (_theodorsen_fg(k)[0] - 0.5) * s * np.sinc(k * s / np.pi) if k > 0 else 0.5 * s,
        0.0,
        split,
    )
    tail = _quad(lambda k: (_theodorsen_fg(k)[0] - 0.5) / k, split, np.inf, weight="sin", wvar=s)
    return 0.5 + 2.0 / np.pi * (head + tail)


def _wagner_fourier_cosine(s, split=1.0):
    """phi(s) = 1 + (2/pi) int_0^inf G(k)/k cos(k s) dk (G/k ~ ln k at 0)."""
    head = _quad(lambda k: _theodorsen_fg(k)[1] / k * np.cos(k * s), 0.0, split)
    tail = _quad(lambda k: _theodorsen_fg(k)[1] / k, split, np.inf, weight="cos", wvar=s)
    return 1.0 + 2.0 / np.pi * (head + tail)


def _wagner_small_s(s):
    """phi(s) = 1/2 + s/8 - s^2/32 + 7 s^3/768 + O(s^4).

    From C(p) = 1/2 + 1/(8p) - 1/(16p^2) + 7/(128p^3) + ... at large p (the
    Hankel asymptotics of C(k) at p = ik), term by term inverted:
    L^-1[p^-(n+1)] = s^n / n!.
    """
    return 0.5 + s / 8.0 - s**2 / 32.0 + 7.0 * s**3 / 768.0


def _wagner_large_s(s):
    """phi(s) = 1 - 1/s + 2 (1 - ln 2s)/s^2 + O(ln(s)^2/s^3).

    From the small-p expansion C(p) = 1 + pL + p^2 L^2 + ..., with
    L = ln(p/2) + gamma (K0 ~ -L, K1 ~ 1/p), so
    C(p)/p = 1/p + L + p L^2 + ..., and L^-1[ln p] = -1/s,
    L^-1[p ln p] = 1/s^2, L^-1[p ln^2 p] = 2 (1 - gamma - ln s)/s^2
    (constants and powers of p alone only give terms at s = 0).
    """
    return 1.0 - 1.0 / s + 2.0 * (1.0 - np.log(2.0 * s)) / s**2


# ------------------------------------------------------- exact vs references


# Measured max |exact - Fourier| over these s: 1.1e-14 (sine form) and
# 1.1e-14 (cosine form), i.e. the quadratures agree to rounding.
@pytest.mark.parametrize("s", [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0])
def test_wagner_exact_matches_fourier_sine_integral(s):
    assert float(wagner(s)) == pytest.approx(_wagner_fourier_sine(s), abs=1e-9)


@pytest.mark.parametrize("s", [0.5, 3.0, 30.0, 150.0])
def test_wagner_exact_matches_fourier_cosine_integral(s):
    assert float(wagner(s)) == pytest.approx(_wagner_fourier_cosine(s), abs=1e-9)


def test_wagner_fourier_references_agree_with_each_other():
    # A check of the references themselves (and of the sign of both forms).
    for s in (0.7, 7.0, 70.0):
        assert _wagner_fourier_sine(s) == pytest.approx(_wagner_fourier_cosine(s), abs=1e-10)


def test_wagner_is_one_half_at_zero():
    assert float(wagner(0.0)) == pytest.approx(0.5, abs=1e-12)


def test_wagner_small_s_expansion():
    # Residual ~ c4 s^4 with c4 measured -0.0031 (-0.0029 at s = 0.2).
    s = np.array([1e-6, 1e-3, 1e-2, 0.05, 0.1, 0.2])
    assert np.all(np.abs(wagner(s) - _wagner_small_s(s)) <= 1e-13 + 4e-3 * s**4)
    # The initial slope is 1/8 per half-chord.
    h = 1e-4
    assert (float(wagner(h)) - 0.5) / h == pytest.approx(0.125, abs=1e-5)


def test_wagner_large_s_asymptote():
    # Residual measured -4.2 .. -5.0 ln(s)^2 / s^3 on [200, 1e4].
    s = np.array([200.0, 500.0, 1e3, 1e4])
    residual = wagner(s) - _wagner_large_s(s)
    assert np.all(np.abs(residual) <= 6.0 * np.log(s) ** 2 / s**3)
    # Leading behaviour 1 - 1/s (not Garrick's 1 - 2/s).
    big = np.array([1e5, 1e7, 1e9])
    np.testing.assert_allclose(big * (1.0 - wagner(big)), 1.0, rtol=3e-4)


def test_wagner_tends_to_one():
    s = np.array([1e3, 1e6, 1e12, 1e100, 1e308])
    phi = wagner(s)
    assert np.all(phi <= 1.0)
    assert np.all(1.0 - phi <= 1.02 / s)
    assert float(wagner(1e308)) == 1.0


def test_wagner_monotonic_increase_and_concave():
    s = np.linspace(0.0, 500.0, 5001)
    phi = wagner(s)
    assert np.all(np.diff(phi) > 0)
    # phi'' = -int x^2 exp(-xs) f(x) dx < 0: concave everywhere.
    assert np.all(np.diff(phi, 2) < 1e-15)
    assert np.all((phi >= 0.5 - 1e-12) & (phi < 1.0))


def test_wagner_chunked_evaluation_matches_pointwise():
    # Larger than one block of exp(-outer(s, x)), so several blocks are used.
    s = np.linspace(0.0, 300.0, 4001)
    phi = wagner(s)
    for i in (0, 1, 1500, 2999, 4000):
        assert phi[i] == pytest.approx(float(wagner(s[i])), abs=1e-14)


# ------------------------------------------------------------ approximations


def _exact_on_grid():
    s = np.linspace(0.0, 400.0, 8001)
    return s, wagner(s)


def test_wagner_jones_within_known_error():
    s, exact = _exact_on_grid()
    error = wagner(s, method="jones") - exact
    # Measured max |error| 0.00959 (at s ~ 82); 0.0066 on s <= 20.
    assert np.max(np.abs(error)) < 0.01
    assert float(wagner(0.0, method="jones")) == pytest.approx(0.5, abs=1e-15)


def test_wagner_jones_uses_module_coefficients():
    s = np.array([0.0, 3.0, 40.0])
    expected = 1.0 - sum(
        a * np.exp(-b * s) for a, b in zip(JONES_WAGNER_AMPLITUDES, JONES_WAGNER_RATES, strict=True)
    )
    np.testing.assert_allclose(wagner(s, method="jones"), expected, rtol=0, atol=1e-15)
    assert JONES_WAGNER_AMPLITUDES == (0.165, 0.335)
    assert JONES_WAGNER_RATES == (0.0455, 0.3)


def test_wagner_garrick_within_known_error():
    s, exact = _exact_on_grid()
    garrick = wagner(s, method="garrick")
    np.testing.assert_allclose(garrick, (s + 2.0) / (s + 4.0), rtol=1e-15)
    # Measured max |error| 0.0202 (at s ~ 17); Garrick's is the [1/1] Pade
    # approximant of the small-s series, which it matches to O(s^3).
    assert np.max(np.abs(garrick - exact)) < 0.021
    small = np.array([1e-3, 1e-2])
    garrick_small = wagner(small, "garrick")
    assert np.all(np.abs(garrick_small - _wagner_small_s(small)) <= 2e-3 * small**3)


# ----------------------------------------------------------------- theodorsen


@pytest.mark.parametrize(
    ("k", "f", "g"),
    [(0.1, 0.8319, -0.1723), (0.5, 0.5979, -0.1507), (1.0, 0.5394, -0.1003)],
)
def test_wagner_theodorsen_table_values(k, f, g):
    c = complex(theodorsen(k))
    assert c.real == pytest.approx(f, abs=6e-5)
    assert c.imag == pytest.approx(g, abs=6e-5)


@pytest.mark.parametrize("k", [1e-6, 0.01, 0.1, 0.5, 1.0, 3.0, 20.0, 9e3, 1.1e4, 1e6])
def test_wagner_theodorsen_matches_mpmath(k):
    mpmath.mp.dps = 30
    h1 = mpmath.besselj(1, k) - 1j * mpmath.bessely(1, k)
    h0 = mpmath.besselj(0, k) - 1j * mpmath.bessely(0, k)
    ref = complex(h1 / (h1 + 1j * h0))
    assert abs(complex(theodorsen(k)) - ref) < 1e-13


def test_wagner_theodorsen_limits():
    assert complex(theodorsen(0)) == 1.0
    assert complex(theodorsen(0.0)) == 1.0
    c = theodorsen(np.array([1e-300, 1e-100, 1e17, 1e300]))
    assert np.all(np.isfinite(c))
    np.testing.assert_allclose(c[:2], 1.0, atol=1e-95)
    np.testing.assert_allclose(c[2:], 0.5, atol=1e-16)
    k = np.linspace(0.01, 50.0, 500)
    c = theodorsen(k)
    assert np.all(c.imag < 0) and np.all(np.diff(c.real) < 0)
    np.testing.assert_allclose(
        c, [complex(*_theodorsen_fg(kk)) for kk in k], rtol=0, atol=1e-12
    )


def test_wagner_theodorsen_shapes_and_validation():
    assert theodorsen(0.5).shape == ()
    assert theodorsen(np.ones((2, 3))).shape == (2, 3)
    assert theodorsen([]).shape == (0,)
    assert theodorsen([]).dtype == complex
    with pytest.raises(ValueError, match=r"k must be >= 0; got (np\.float64\()?-1\.0"):
        theodorsen(-1.0)
    with pytest.raises(ValueError, match="k must be finite"):
        theodorsen([1.0, np.nan])
    with pytest.raises(TypeError, match="k must be real"):
        theodorsen(1j)


# ----------------------------------------------------- shapes and validation


@pytest.mark.parametrize("method", WAGNER_METHODS)
def test_wagner_preserves_shape(method):
    out = wagner(1.5, method=method)
    assert isinstance(out, np.ndarray) and out.shape == () and out.dtype == float
    out = wagner(np.full((3, 4), 2.0), method=method)
    assert out.shape == (3, 4)
    np.testing.assert_allclose(out, float(wagner(2.0, method=method)), rtol=1e-15)
    assert wagner([1, 2, 3], method=method).dtype == float
    assert wagner(np.zeros((2, 0)), method=method).shape == (2, 0)


@pytest.mark.parametrize("method", WAGNER_METHODS)
def test_wagner_empty_in_empty_out(method):
    out = wagner([], method=method)
    assert out.shape == (0,) and out.dtype == float


@pytest.mark.parametrize("method", WAGNER_METHODS)
def test_wagner_is_zero_before_the_step_as_kussner_is_before_the_gust(method):
    # a step at s = 0: nothing before it (causality), phi(0) = 1/2 after it; the same
    # convention as kussner's psi(s <= 0) = 0, so shifted kernels need no clipping
    s = np.array([-5.0, -1e-9, 0.0, 1.0, 7.0])
    phi = wagner(s, method=method)
    np.testing.assert_array_equal(phi[:2], 0.0)
    np.testing.assert_array_equal(phi[2:], wagner(s[2:], method=method))
    assert float(wagner(-1.0, method=method)) == 0.0 and wagner(-1.0).shape == ()
    np.testing.assert_array_equal(us.kussner(s[:2]), 0.0)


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
def test_wagner_rejects_bad_s(bad, error, match):
    with pytest.raises(error, match=match):
        wagner(bad)


@pytest.mark.parametrize("method", ["Exact", "wagner", "", None, 1])
def test_wagner_rejects_unknown_method(method):
    with pytest.raises(ValueError, match=r"method must be one of 'exact', 'garrick', 'jones'"):
        wagner(1.0, method=method)


def test_wagner_no_warnings_at_extreme_s():
    # s * x overflows for the largest s; the result must still be clean.
    s = np.array([0.0, 5e-324, 1e-300, 1e300, np.finfo(float).max])
    for method in WAGNER_METHODS:
        phi = wagner(s, method=method)
        assert np.all(np.isfinite(phi))
        assert math.isclose(phi[-1], 1.0)
