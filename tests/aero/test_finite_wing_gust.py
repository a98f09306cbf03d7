"""Tests of the gust's effective angle (Eq. G10) and the finite-wing gust function (Eq. G12).

Independent references:

* mpmath's Talbot inversion (``mpmath.invertlaplace``) of the Laplace
  transform ``e^{-p} / (p^2 K_1(p))`` with mpmath's Bessel K, 30 digits;
* the small- and large-``s`` expansions of ``alpha_g`` worked out by hand
  from the large- and small-``p`` expansions of that transform:
  ``K_1(p) ~ sqrt(pi/(2p)) e^{-p} (1 + 3/(8p) - 15/(128 p^2))`` gives
  ``alpha_g = (2 sqrt 2/pi) sqrt(s) (1 - s/4 + 11 s^2/160 + O(s^3))``;
  ``p K_1(p) = 1 + (p^2/2)(ln(p/2) + gamma) - p^2/4 + O(p^4 ln p)`` gives
  ``alpha_g = 1 - 1/(2 s^2) - 1/s^3 + O(ln s / s^4)``;
* Küssner's function (:func:`unsteady_ss.kussner`, tested in
  ``test_kussner.py`` against two Fourier inversions and mpmath): the
  convolution of Wagner's function with ``alpha_g`` must reproduce it,
  since ``S_0(p) = C(p) E(p)`` exactly;
* QUADPACK (``scipy.integrate.quad`` with the algebraic weight
  ``(s - t)^(1/2)``) for the convolution integral of Eq. G12;
* Sears's and Theodorsen's functions of the package: ``S_0 = C E`` with
  ``E`` from scipy's ``kve`` (the transform that is inverted);
* R. T. Jones's elliptic-wing gust functions (NACA Report 681, 1940) as
  quoted in the secondary literature (see ``JONES_GUST``): a comparison
  with a stated margin, not a value the code returns.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from scipy import integrate, special

from unsteady_ss import (
    finite_wing_kussner,
    fit_exponentials,
    gust_effective_angle,
    kussner,
    sears,
    theodorsen,
    wagner,
    wing_lift_indicial,
)
from unsteady_ss.aero._gust import gust_indicial_from_alpha

#: R. T. Jones's operational approximations of the lift growth of elliptic
#: wings entering a sharp-edged gust, ``1 - sum a_i exp(-b_i s)`` normalised
#: by the final lift, for aspect ratios 3 and 6 (NACA Report 681, 1940), as
#: quoted in the secondary literature (Bisplinghoff, Ashley & Halfman,
#: *Aeroelasticity*, 1955, sec. 5-7, table of finite-span indicial
#: functions). NOT verified against the primary source here (neither was
#: reachable); ``s`` is taken in half root chords, as for Jones's
#: alpha-step functions in ``unsteady_ss.paper.reference_data``, and
#: converted to mean-chord half-chords by ``s_root = s_mean pi/4``.
JONES_GUST = {
    3.0: ((0.679, 0.227), (0.558, 3.20)),
    6.0: ((0.448, 0.272, 0.193), (0.290, 0.725, 3.00)),
}
JONES_TIMES = np.array([0.5, 1.0, 2.0, 3.0, 5.0, 7.5, 10.0, 15.0, 20.0, 30.0])


def _jones_gust(aspect_ratio, s_mean):
    amplitudes, rates = JONES_GUST[aspect_ratio]
    s_root = np.asarray(s_mean) * math.pi / 4.0
    return 1.0 - np.exp(-np.outer(s_root, rates)) @ np.array(amplitudes)


def _alpha_g_mpmath(s):
    with mpmath.workdps(20):  # 20 digits: the floats of 30, at a sixth of the cost
        def transform(p):
            return mpmath.exp(-p) / (p**2 * mpmath.besselk(1, p))

        return float(mpmath.invertlaplace(transform, s, method="talbot"))


@pytest.mark.parametrize("s", [0.05, 2.0, 25.0])
def test_effective_angle_against_mpmath_talbot_inversion(s):
    assert float(gust_effective_angle(s)) == pytest.approx(_alpha_g_mpmath(s), abs=1e-10)


def test_effective_angle_small_and_large_s_expansions():
    s = np.array([1e-8, 1e-5, 1e-3])
    small = 2.0 * math.sqrt(2.0) / math.pi * np.sqrt(s) * (1.0 - s / 4.0 + 11.0 * s**2 / 160.0)
    np.testing.assert_allclose(gust_effective_angle(s), small, rtol=1e-8, atol=1e-10)
    big = np.array([50.0, 100.0, 200.0])
    large = 1.0 - 1.0 / (2.0 * big**2) - 1.0 / big**3
    assert np.all(np.abs(gust_effective_angle(big) - large) < 20.0 * np.log(big) / big**4)


def test_effective_angle_is_causal_and_rises_to_one():
    assert np.all(gust_effective_angle([-5.0, -1e-9, 0.0]) == 0.0)
    s = np.linspace(0.0, 100.0, 2001)
    a = gust_effective_angle(s)
    assert np.all(np.diff(a) > 0.0) and a[-1] < 1.0


def _wagner_derivative(t, h=1e-5):
    t = np.asarray(t, dtype=float)
    forward = (wagner(t + h) - wagner(t)) / h
    central = (wagner(t + h) - wagner(np.maximum(t - h, 0.0))) / (2.0 * h)
    return np.where(t > h, central, forward)


def test_wagner_driven_by_the_effective_angle_is_kussner():
    # S_0 = C E exactly (Eq. G10): the convolution must give Küssner's function.
    s = np.array([1e-3, 0.1, 0.7, 2.0, 6.0, 20.0, 80.0, 200.0])
    got = gust_indicial_from_alpha(s, wagner, _wagner_derivative)
    np.testing.assert_allclose(got, kussner(s), atol=1e-8)


@pytest.mark.parametrize("aspect_ratio", [3.0, 6.0, 20.0])
def test_finite_wing_gust_function_against_quadpack(aspect_ratio):
    def phi(t):
        return float(wing_lift_indicial(t, aspect_ratio))

    big_r = math.hypot(aspect_ratio, 1.0)

    def dphi(t):  # d/dt of Eq. 12, by hand
        z = 1.0 + 0.5 * t
        q = math.hypot(1.0, aspect_ratio / z)
        return 0.5 * (1.0 + big_r) * aspect_ratio**2 / (z**3 * q * (big_r + q) ** 2)

    for s in (0.3, 2.0, 9.0, 40.0):
        def integrand(t, s=s):
            v = s - t
            return dphi(t) * float(gust_effective_angle(v)) / math.sqrt(v) if v > 0 else 0.0

        conv = integrate.quad(integrand, 0.0, s, weight="alg", wvar=(0.0, 0.5),
                              epsabs=1e-12, epsrel=1e-11, limit=200)[0]
        reference = phi(0.0) * float(gust_effective_angle(s)) + conv
        assert float(finite_wing_kussner(s, aspect_ratio)) == pytest.approx(reference, abs=1e-9)


def test_finite_wing_gust_function_shape_and_limits():
    s = np.linspace(0.0, 200.0, 801)
    for aspect_ratio in (3.0, 6.0):
        psi = finite_wing_kussner(s, aspect_ratio)
        assert psi[0] == 0.0 and np.all(np.diff(psi) > 0.0) and 0.99 < psi[-1] < 1.0
        # small s: phi_A(0) alpha_g(s), phi_A(0) from Eq. 12
        phi0 = float(wing_lift_indicial(0.0, aspect_ratio))
        tiny = np.array([1e-6, 1e-4])
        np.testing.assert_allclose(finite_wing_kussner(tiny, aspect_ratio),
                                   phi0 * 2.0 * math.sqrt(2.0) / math.pi * np.sqrt(tiny),
                                   rtol=2e-2)
    assert np.all(finite_wing_kussner([-1.0, 0.0], 6.0) == 0.0)


def test_finite_wing_grows_faster_than_the_aerofoil_and_the_lower_aspect_ratio_fastest():
    # Jones (NACA Report 681): the finite wing reaches its (smaller) final
    # lift sooner than the aerofoil; the more so the lower its aspect ratio.
    s = np.array([0.5, 1.0, 3.0, 10.0, 30.0])
    psi3, psi6, psi2d = finite_wing_kussner(s, 3.0), finite_wing_kussner(s, 6.0), kussner(s)
    assert np.all(psi3 > psi6) and np.all(psi6 > psi2d)


@pytest.mark.parametrize("aspect_ratio, margin", [(3.0, 0.05), (6.0, 0.03)])
def test_comparison_with_jones_elliptic_wing_gust_functions(aspect_ratio, margin):
    ours = finite_wing_kussner(JONES_TIMES, aspect_ratio)
    jones = _jones_gust(aspect_ratio, JONES_TIMES)
    # measured: max |difference| 0.042 (A = 3) and 0.024 (A = 6) on 0.5 <= s <= 30,
    # largest near s = 5-10, where Eq. 12's one-vortex wake approaches its
    # final value algebraically and Jones's exponentials do not
    assert np.max(np.abs(ours - jones)) < margin


def test_exponential_fits_of_the_finite_wing_gust_function_improve_with_terms():
    s = np.linspace(0.0, 60.0, 1201)
    psi = finite_wing_kussner(s, 6.0)
    errors = []
    for n in (2, 3, 4):
        fit = fit_exponentials(s, psi, n, final_value=1.0, initial_value=0.0)
        assert fit.success
        errors.append(fit.max_error)
    # measured max errors 0.080, 0.043, 0.014 (sqrt(s) start, algebraic end)
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 0.02


def test_wake_speed_ratio_one_is_the_ring_at_full_speed():
    # Eq. 13's circulation factor W(x0 + s) is Eq. 12 at twice the time.
    s = np.array([0.5, 3.0, 12.0])

    def phi(t):
        return wing_lift_indicial(2.0 * np.asarray(t), 6.0)

    def dphi(t, h=1e-6):
        t = np.asarray(t, dtype=float)
        return (phi(t + h) - phi(np.maximum(t - h, 0.0))) / (t + h - np.maximum(t - h, 0.0))

    np.testing.assert_allclose(finite_wing_kussner(s, 6.0, wake_speed_ratio=1.0),
                               gust_indicial_from_alpha(s, phi, dphi), atol=1e-7)


def test_bad_arguments_name_themselves():
    with pytest.raises(ValueError, match="aspect_ratio"):
        finite_wing_kussner(1.0, -2.0)
    with pytest.raises(ValueError, match="wake_speed_ratio"):
        finite_wing_kussner(1.0, 6.0, wake_speed_ratio=0.0)
    with pytest.raises(ValueError, match="s"):
        gust_effective_angle([np.nan])
    # a derivative of one value for all nodes: "cannot reshape array of size 1";
    # a complex one (a transfer function) had its imaginary part dropped
    ones = np.ones_like
    for derivative in (lambda t: 0.0, lambda t: np.full(t.shape, np.nan)):
        with pytest.raises(ValueError, match="indicial_derivative must return"):
            gust_indicial_from_alpha([1.0], ones, derivative)
    # a complex result is a wrong type, as duhamel's indicial (TypeError) and the package's rule
    with pytest.raises(TypeError, match="indicial_derivative must return real numbers"):
        gust_indicial_from_alpha([1.0], ones, lambda t: 0j * t)
    # phi = 1 (phi' = 0): psi is the effective angle itself (Eq. G12 with phi' = 0)
    assert gust_indicial_from_alpha([1.0], ones, np.zeros_like) == pytest.approx(
        gust_effective_angle([1.0]), rel=1e-14)


def test_sears_is_theodorsen_times_the_effective_angle_transform():
    # E(p) = e^{-p}/(p K1(p)) (Eq. G10): S_0 = C E, with scipy's kve for K1
    # and the package's sears/theodorsen (tested against Sears's J/Y form)
    k = np.array([1e-3, 0.01, 0.1, 0.5, 2.0, 10.0, 100.0])
    e = 1.0 / (1j * k * special.kve(1, 1j * k))
    np.testing.assert_allclose(sears(k, reference="leading_edge"), theodorsen(k) * e,
                               rtol=1e-12)
