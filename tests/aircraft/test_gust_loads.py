"""14 CFR Part 23 gust set-up and Pratt's formula, and the gust analyses' records.

Reference: the regulation's formula in its own English units, computed here
by hand (14 CFR 23.341(c)): ``Delta n = K_g U_de V a / (498 (W/S))`` with
``U_de`` in ft/s, ``V`` in knots EAS, ``W/S`` in lb/ft^2, ``mu_g = 2 (W/S) /
(rho C a g)`` in slugs and feet, ``K_g = 0.88 mu_g / (5.3 + mu_g)``; the 498
is ``2 / (rho_0 x 1.6878 ft/s per kt)`` with ``rho_0 = 0.0023769 slug/ft^3``.
"""

import math

import numpy as np
import pytest

import unsteady_ss as us

FT, LB, KT = 0.3048, 0.45359237, 1852.0 / 3600.0
SLUG_PER_FT3 = 14.59390294 / FT**3  # kg/m^3 per slug/ft^3
AC = us.navion()


def test_pratt_load_factor_against_the_regulations_english_unit_formula():
    f, c = AC.airframe, AC.condition
    slope = us.airplane_lift_slope(AC)
    w_over_s = (f.mass / LB) / (f.wing_area / FT**2)  # lb/ft^2 (mass in lb = weight in lbf)
    chord_ft = f.mean_geometric_chord / FT
    rho = c.density / SLUG_PER_FT3
    mu = 2.0 * w_over_s / (rho * chord_ft * slope * 32.174)  # g in ft/s^2
    k_g = 0.88 * mu / (5.3 + mu)
    v_eas_kt = c.equivalent_airspeed / KT
    pratt = us.pratt_load_factor(AC)
    assert pratt.mass_ratio == pytest.approx(mu, rel=1e-4)
    assert pratt.alleviation_factor == pytest.approx(k_g, rel=1e-4)
    # the regulation's 498 rounds 2 / (rho_0 1.68781) = 498.53: 1.1e-3 relative
    exact = 2.0 / (0.0023769 * 1.68781)
    assert pratt.load_factor == pytest.approx(
        k_g * 50.0 * v_eas_kt * slope / (exact * w_over_s), rel=1e-4)
    assert pratt.load_factor == pytest.approx(
        k_g * 50.0 * v_eas_kt * slope / (498.0 * w_over_s), rel=1.5e-3)
    assert pratt.lift_slope == slope and pratt.gust_velocity == 50.0 * FT


def test_the_airplanes_lift_slope_is_the_totals_cl_alpha():
    totals = AC.longitudinal.totals(AC.airframe)
    assert us.airplane_lift_slope(AC) == pytest.approx(totals.cl_alpha, rel=1e-15)


def test_part23_discrete_gust_is_25_chords_and_the_true_gust_velocity():
    gust = us.part23_discrete_gust(AC)
    assert gust.length == pytest.approx(25 * AC.airframe.wing_area / AC.airframe.wing_span)
    # 50 ft/s EAS in TAS: U sqrt(rho_0 / rho)
    assert gust.amplitude == pytest.approx(50 * FT * math.sqrt(1.225 / AC.condition.density))
    assert gust.equivalent_amplitude == 50 * FT
    assert gust.duration == pytest.approx(gust.length / AC.condition.airspeed)
    half = us.part23_discrete_gust(AC, gust_velocity=25 * FT)
    assert half.amplitude == pytest.approx(gust.amplitude / 2)
    with pytest.raises(ValueError, match="gust_velocity must be > 0"):
        us.pratt_load_factor(AC, gust_velocity=-1.0)
    with pytest.raises(TypeError, match="aircraft must be an Aircraft"):
        us.part23_discrete_gust(AC.airframe)


def test_gust_analyses_take_a_model_and_return_records():
    model = us.LongitudinalModel(AC, "quasisteady")
    sys = model.statespace(gust=True)
    rms = us.turbulence_rms(model, 2.0, 500.0, outputs=["q", "n_z"])
    assert dict(rms.rms) == dict(us.turbulence_rms(sys, 2.0, 500.0, outputs=["q", "n_z"]).rms)
    assert (rms.sigma, rms.length_scale, rms.airspeed) == (2.0, 500.0, AC.condition.airspeed)
    assert rms.to_pandas()["n_z"] == rms.rms["n_z"]
    psd = us.response_psd(model, [0.5, 2.0], 2.0, 500.0, outputs=["n_z"])
    np.testing.assert_array_equal(psd.input_psd, us.turbulence_psd(
        np.array([0.5, 2.0]), 2.0, 500.0, AC.condition.airspeed))
    assert psd.to_pandas()["n_z"].tolist() == psd.psd["n_z"].tolist()
    with pytest.raises(TypeError):
        psd.psd["n_z"] = 0  # read-only
    t = np.linspace(0.0, 3.0, 601)
    hit = us.discrete_gust_response(model, t, 5.0, 30.0, outputs=["n_z"])
    frame = hit.to_pandas()
    assert frame.index.name == "time" and frame["w_gust"].max() == pytest.approx(5.0, rel=1e-3)
    assert hit.peaks["n_z"] == frame["n_z"].iloc[np.argmax(np.abs(frame["n_z"]))]
