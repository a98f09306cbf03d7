"""Dryden and von Kármán spectra and filters against closed forms and quadrature.

References: MIL-F-8785C (1980) sec. 3.7 (the spectra, Eq. T2-T3 of
:mod:`unsteady_ss.aero._turbulence`); MIL-HDBK-1797 (the third-order von
Kármán filter); Beta-function integrals for the normalisation.
"""

import math

import control
import numpy as np
import pytest
from scipy import integrate, linalg, special

import unsteady_ss as us
from unsteady_ss.lti import connect_blocks

from unsteady_ss.aero._turbulence import (
    NOISE_INTENSITY,
    VON_KARMAN_BAND,
    VON_KARMAN_CONSTANT,
    dryden_filter,
    turbulence_psd,
    von_karman_error,
    von_karman_filter,
)

SIGMA, LENGTH, AIRSPEED = 2.3, 533.4, 73.2  # moderate turbulence, 1750 ft, the Navion's speed
TAU = LENGTH / AIRSPEED


def test_von_karman_constant_is_the_handbook_value_and_normalises():
    # MIL-F-8785C prints a = 1.339; the exact value makes the integral sigma^2:
    # int_0^inf (1 + 8/3 x^2)(1 + x^2)^(-11/6) dx = B(1/2, 4/3)/2 + (4/3) B(3/2, 1/3)
    beta = special.beta
    integral = 0.5 * beta(0.5, 4.0 / 3.0) + 4.0 / 3.0 * beta(1.5, 1.0 / 3.0)
    assert round(VON_KARMAN_CONSTANT, 3) == 1.339
    assert integral / (np.pi * VON_KARMAN_CONSTANT) == pytest.approx(1.0, abs=1e-14)


@pytest.mark.parametrize("model", ["dryden", "von_karman"])
def test_psd_integrates_to_the_variance(model):
    value, err = integrate.quad(turbulence_psd, 0.0, np.inf,
                                args=(SIGMA, LENGTH, AIRSPEED, model), limit=400)
    assert value == pytest.approx(SIGMA**2, rel=1e-7)


def test_dryden_psd_closed_form_and_its_antiderivative():
    # Phi_D = s^2 tau/pi (1 + 3 x^2)/(1 + x^2)^2, x = tau omega, has the
    # antiderivative (s^2/pi) [2 atan x - x/(1 + x^2)] in omega (differentiate:
    # 2/(1+x^2) - (1-x^2)/(1+x^2)^2 = (1+3x^2)/(1+x^2)^2), which tends to s^2.
    omega = np.array([0.0, 0.01, 0.1, 1.0, 10.0])
    x = TAU * omega
    expected = SIGMA**2 * TAU / np.pi * (1 + 3 * x**2) / (1 + x**2) ** 2
    np.testing.assert_allclose(turbulence_psd(omega, SIGMA, LENGTH, AIRSPEED), expected,
                               rtol=1e-14)
    w = 0.37
    part, _ = integrate.quad(turbulence_psd, 0.0, w, args=(SIGMA, LENGTH, AIRSPEED))
    xw = TAU * w
    assert part == pytest.approx(SIGMA**2 / np.pi * (2 * np.arctan(xw) - xw / (1 + xw**2)),
                                 rel=1e-12)


def test_von_karman_psd_limits():
    # Phi(0) = s^2 tau / pi; Phi ~ s^2 tau/pi (8/3) (a x)^(-5/3) at large x (Eq. T3)
    assert float(turbulence_psd(0.0, SIGMA, LENGTH, AIRSPEED, "von_karman")) == pytest.approx(
        SIGMA**2 * TAU / np.pi, rel=1e-15)
    omega = 1e7 / TAU
    asymptote = SIGMA**2 * TAU / np.pi * 8.0 / 3.0 * (VON_KARMAN_CONSTANT * 1e7) ** (-5.0 / 3.0)
    assert float(turbulence_psd(omega, SIGMA, LENGTH, AIRSPEED, "von_karman")) == pytest.approx(
        asymptote, rel=1e-6)


def test_dryden_filter_reproduces_the_psd_exactly():
    sys = dryden_filter(SIGMA, LENGTH, AIRSPEED)
    assert sys.input_labels == ["noise"] and sys.output_labels == ["w_gust"]
    assert sys.state_labels == ["w_gust_lag1", "w_gust_lag2"]
    omega = np.geomspace(1e-4, 1e3, 200)
    h2 = np.abs(np.asarray(sys(1j * omega)).ravel()) ** 2
    np.testing.assert_allclose(h2, turbulence_psd(omega, SIGMA, LENGTH, AIRSPEED), rtol=1e-12)
    assert np.all(np.asarray(sys.D) == 0.0)


def test_dryden_filter_lyapunov_variance_is_sigma_squared():
    # Eq. T4: noise autocorrelation pi delta -> A P + P A^T + pi B B^T = 0
    sys = dryden_filter(SIGMA, LENGTH, AIRSPEED)
    a, b, c = (np.asarray(m) for m in (sys.A, sys.B, sys.C))
    p = linalg.solve_continuous_lyapunov(a, -NOISE_INTENSITY * b @ b.T)
    assert (c @ p @ c.T)[0, 0] == pytest.approx(SIGMA**2, rel=1e-13)


def test_dryden_filter_sampled_noise_has_the_variance():
    # A sampled unit-intensity noise has samples of variance pi/dt (Eq. T4):
    # the simulated output's variance approaches sigma^2 (Monte-Carlo, 2 %).
    sys = dryden_filter(1.0, 100.0, 50.0)
    dt, n = 0.02, 400_000
    rng = np.random.default_rng(12)
    noise = rng.standard_normal(n) * math.sqrt(NOISE_INTENSITY / dt)
    d = control.c2d(sys, dt, method="zoh")
    y = control.forced_response(d, U=noise).outputs
    assert np.var(y[5000:]) == pytest.approx(1.0, rel=0.03)


def test_von_karman_handbook_filter_coefficients_and_error():
    sys = von_karman_filter(SIGMA, LENGTH, AIRSPEED)
    # DC: |H(0)|^2 = Phi_K(0)
    assert abs(complex(np.asarray(sys(0.0)).ravel()[0])) ** 2 == pytest.approx(
        SIGMA**2 * TAU / np.pi, rel=1e-12)
    # Its poles: roots of 1 + 2.9958 x + 1.9754 x^2 + 0.1539 x^3 in x = tau s
    poles = np.sort(np.linalg.eigvals(np.asarray(sys.A)).real)
    expected = np.sort(np.roots([0.1539, 1.9754, 2.9958, 1.0]).real / TAU)
    np.testing.assert_allclose(poles, expected, rtol=1e-10)
    err = von_karman_error()
    # independent check of the stated error on the band: direct evaluation
    x = np.geomspace(*VON_KARMAN_BAND, 2000)
    h2 = np.abs(np.asarray(sys(1j * x / TAU)).ravel()) ** 2
    db = np.max(np.abs(10 * np.log10(h2 / turbulence_psd(x / TAU, SIGMA, LENGTH, AIRSPEED,
                                                          "von_karman"))))
    assert err.max_db == pytest.approx(db, abs=2e-3)
    assert 0.3 < err.max_db < 0.6
    # variance of the filter's output by quadrature of |H|^2 against the Lyapunov value
    var, _ = integrate.quad(lambda w: abs(complex(np.asarray(sys(1j * w)).ravel()[0])) ** 2,
                            0.0, np.inf, limit=400)
    assert var / SIGMA**2 == pytest.approx(err.variance_ratio, rel=1e-6)


def test_von_karman_fits_improve_with_order():
    errors = [von_karman_error(order=n, method="fit").max_db for n in range(1, 7)]
    assert all(b < a for a, b in zip(errors[2:], errors[3:]))
    assert errors[2] < von_karman_error().max_db  # the 3rd-order fit beats the handbook's
    assert errors[5] < 1e-3
    sys = von_karman_filter(SIGMA, LENGTH, AIRSPEED, order=5, method="fit")
    assert sys.nstates == 5 and np.all(np.linalg.eigvals(np.asarray(sys.A)).real < 0)
    zeros = control.zeros(control.ss2tf(sys))
    assert np.all(zeros.real < 0)  # minimum phase
    assert von_karman_error(order=6, method="fit").variance_ratio == pytest.approx(1.0,
                                                                                   abs=0.1)


def test_filters_scale_with_sigma_and_time_constant():
    # H(s; sigma, L, U) = sigma sqrt(tau/pi) G(tau s): doubling L and U keeps tau
    a = dryden_filter(1.0, 100.0, 10.0)
    b = dryden_filter(3.0, 200.0, 20.0)
    w = np.array([0.05, 0.5, 5.0])
    np.testing.assert_allclose(np.abs(np.asarray(b(1j * w)).ravel()),
                               3.0 * np.abs(np.asarray(a(1j * w)).ravel()), rtol=1e-13)


@pytest.mark.parametrize("kwargs, match", [
    ({"omega": -1.0}, "omega"), ({"sigma": -1e-3}, "sigma"), ({"length_scale": -5.0}, "length"),
    ({"airspeed": np.nan}, "airspeed"), ({"model": "kaimal"}, "model"),
])
def test_psd_refuses_bad_arguments(kwargs, match):
    args = {"omega": 1.0, "sigma": 1.0, "length_scale": 1.0, "airspeed": 1.0, **kwargs}
    with pytest.raises(ValueError, match=match):
        turbulence_psd(**args)


def test_von_karman_filter_refuses_bad_orders():
    with pytest.raises(ValueError, match="order"):
        von_karman_filter(1.0, 1.0, 1.0, order=2)  # the handbook filter is 3rd order
    with pytest.raises(ValueError, match="order"):
        von_karman_filter(1.0, 1.0, 1.0, order=9, method="fit")
    with pytest.raises(ValueError, match="method"):
        von_karman_filter(1.0, 1.0, 1.0, method="pade")
    with pytest.raises(ValueError, match="band"):
        von_karman_error(band=(1.0, 0.5))


def test_sigma_zero_is_still_air_for_the_psd_and_both_filters():
    # MIL-F-8785C Fig. 7 gives sigma_w = 0 (light turbulence above 45000 ft): Phi = sigma^2 (...)
    # = 0 (Eq. T2/T3) and the filters' gain sigma sqrt(tau/pi) = 0 (Eq. T5/T6)
    omega = np.array([0.0, 0.1, 1.0, 10.0])
    for model in ("dryden", "von_karman"):
        np.testing.assert_array_equal(turbulence_psd(omega, 0.0, LENGTH, AIRSPEED, model=model),
                                      0.0)
    for shaping in (dryden_filter(0.0, LENGTH, AIRSPEED), von_karman_filter(0.0, LENGTH, AIRSPEED)):
        np.testing.assert_array_equal(np.abs(np.asarray(shaping(1j * omega)).ravel()), 0.0)


@pytest.mark.parametrize("make", [dryden_filter, von_karman_filter])
def test_filters_record_that_they_run_in_seconds(make):
    # tau = L / U [s]: the filter's rates are per second. Unrecorded, it could
    # be connected to half-chord models (rates 2U/c off) without a word.
    sys = make(2.0, 533.0, 73.2)
    assert us.time_base_of(sys).kind == "seconds"
    assert us.time_base_of(sys) == us.TimeBase("seconds")  # made in seconds: no 2U/c of its own
    wing = us.JONES_WAGNER.to_statespace(input_name="w_gust", output_name="CL",
                                         time_base="half_chords", name="wing")
    with pytest.raises(ValueError, match="blocks must share one time base"):
        connect_blocks([sys, wing], ["noise"], ["CL"], "mixed")
    with pytest.raises(TypeError, match="name must be a nonempty string"):
        make(2.0, 533.0, 73.2, name=3)


@pytest.mark.parametrize("length_scale, airspeed, name", [
    (1e-300, 1e300, "length_scale"),  # tau underflowed to 0: a zero PSD, a 1/0 filter
    (1e300, 1e-300, "length_scale"),  # tau overflowed: nan PSD, a filter of zero rates
    (533.0, 1e-300, "airspeed"),
    (533.0, 1e6, "airspeed"),
])
def test_scale_length_and_airspeed_outside_their_ranges_are_refused(length_scale, airspeed, name):
    for call in (lambda: turbulence_psd([0.0, 1.0], 1.0, length_scale, airspeed),
                 lambda: dryden_filter(1.0, length_scale, airspeed),
                 lambda: von_karman_filter(1.0, length_scale, airspeed)):
        with pytest.raises(ValueError, match=f"{name} must be in"):
            call()


def test_psd_at_the_ends_of_the_ranges_is_the_closed_form():
    # Phi(0) = sigma^2 tau / pi (Eq. T2 at omega = 0), tau = L / U at both extremes
    for length_scale, airspeed in ((1e-3, 1e4), (1e6, 1e-3)):
        tau = length_scale / airspeed
        assert turbulence_psd(0.0, 2.0, length_scale, airspeed) == pytest.approx(
            4.0 * tau / np.pi, rel=1e-14)
