"""The gust records, their JSON in results.json and their plots.

Independent references: the Pratt formula in the imperial form of 14 CFR
23.341(c) (``Delta n = K_g U_de V a / (498 W/S)``, V in knots EAS); the
documented errors of the Sears-Sparks and Jones approximations; Küssner's
exact function on a grid other than the fit's; the linearity of RMS values
in ``sigma_w`` (the scale length is the same for every severity above
2000 ft, MIL-F-8785C).
"""

import json

import control
import matplotlib.pyplot as plt
import numpy as np
import pytest

from unsteady_ss import kussner, navion
from unsteady_ss.aircraft._units import FOOT, KNOT, POUND_FORCE, SLUG
from unsteady_ss import _record as records
from unsteady_ss.paper import gust_figures, results
from unsteady_ss.paper.gust_plotting import (
    plot_discrete_gust,
    plot_gust_bode,
    plot_kussner,
    plot_turbulence,
)


@pytest.fixture(scope="module")
def gust(produced):
    """``gust_results()``, as the main job's run (`produced`) computed it."""
    return produced[1].gust


@pytest.fixture(scope="module")
def gust_document(produced):
    out, _, _ = produced
    return json.loads((out / "results.json").read_text())["gust"]


def test_the_gust_document_follows_the_schema_and_matches_the_records(gust, gust_document):
    assert records.validate(gust_document, results.RESULTS_SCHEMA["gust?"], "gust",
                            strict=True) == []
    doc = records.to_json(gust)
    assert set(doc) == set(gust_document) == {"kussner", "bode", "turbulence", "discrete_gust"}
    # the arrays and the responses stay out of the JSON
    assert "responses" not in doc["discrete_gust"] and "time" not in doc["discrete_gust"]
    for severity, case in doc["turbulence"]["cases"].items():
        assert case["rms_ratio"] == pytest.approx(gust_document["turbulence"]["cases"][
            severity]["rms_ratio"], rel=1e-9)


def test_rms_two_ways_agree_and_scale_with_sigma(gust):
    cases = gust.turbulence.cases
    assert list(cases) == ["light", "moderate", "severe"]
    for case in cases.values():
        assert case.two_way_difference < 1e-9
        assert case.length_scale == pytest.approx(1750 * FOOT)
        for out in gust_figures.GUST_OUTPUTS:
            assert 0.5 < case.rms_ratio[out] < 1.0  # the unsteady model is alleviated
            assert case.rms_ratio[out] == pytest.approx(case.rms_unsteady[out]
                                                        / case.rms_quasisteady[out], rel=1e-14)
    # linear in sigma at one scale length: RMS / sigma is the same in every severity
    per_sigma = [c.rms_unsteady["n_z"] / c.sigma for c in cases.values()]
    assert np.ptp(per_sigma) < 1e-9 * per_sigma[0]


def test_pratt_formula_in_the_regulation_units(gust):
    ac = navion()
    weight_lb = ac.airframe.mass * ac.condition.gravity / POUND_FORCE
    wing_loading = weight_lb / (ac.airframe.wing_area / FOOT**2)  # psf
    rho = ac.condition.density * FOOT**3 / SLUG  # slug/ft^3
    # C: the mean geometric chord S/b [ft]; a: the airplane's C_NA (wing + tail)
    chord = (ac.airframe.wing_area / ac.airframe.wing_span) / FOOT
    a = ac.longitudinal.wing_lift_slope + ac.airframe.tail_area / ac.airframe.wing_area * ac.longitudinal.tail_lift_slope * (
        1 - ac.longitudinal.downwash_gradient)
    mu = 2 * wing_loading / (rho * chord * a * 32.174)
    k_g = 0.88 * mu / (5.3 + mu)
    rho0 = 0.0023769  # slug/ft^3, ISA sea level
    v_e_knots = ac.condition.airspeed * np.sqrt(ac.condition.density / (rho0 * SLUG / FOOT**3)) / KNOT
    expected = k_g * 50.0 * v_e_knots * a / (498.0 * wing_loading)
    assert gust.discrete_gust.pratt_load_factor == pytest.approx(expected, rel=2e-3)


def test_discrete_gust_is_the_regulation_gust_and_the_unsteady_peak_is_lower(gust):
    ac = navion()
    g = gust.discrete_gust
    # 14 CFR 23.333(c): 25 mean geometric chords, S/b
    assert g.gust_length == pytest.approx(25 * ac.airframe.wing_area / ac.airframe.wing_span, rel=1e-14)
    rho0 = 1.225  # kg/m^3, ISA sea level
    assert g.amplitude == pytest.approx(50 * FOOT * np.sqrt(rho0 / ac.condition.density), rel=1e-4)
    assert np.max(g.gust) == pytest.approx(g.amplitude, rel=1e-4)
    assert 0 < g.peaks["unsteady"]["n_z"] < g.peaks["quasisteady"]["n_z"]
    assert g.peak_ratio["n_z"] == pytest.approx(g.peaks["unsteady"]["n_z"]
                                                / g.peaks["quasisteady"]["n_z"])
    # the peak comes after the gust front and before the gust's end
    assert 0 < g.peak_times["unsteady"]["n_z"] < g.gust_length / ac.condition.airspeed
    assert g.wing_duhamel_error < 5e-3


def test_kussner_figure_errors(gust):
    k = gust.kussner
    # kussner(): Sears-Sparks below 0.095; Jones jumps to 0.08 at s = 0
    assert 0.08 < k.approximation_max_error["sears_sparks"] < 0.095
    assert k.approximation_max_error["jones"] == pytest.approx(0.08, abs=1e-9)
    errors = [row.max_error for row in k.fits]
    assert [row.n_terms for row in k.fits] == [1, 2, 3, 4]
    assert all(b < a for a, b in zip(errors, errors[1:]))
    # each fit's stated error (on its samples, spacing 0.125) against the exact
    # function on another grid; from s = 0.25 on (before it psi rises like
    # sqrt(2 s)/pi, faster than between-sample errors of a sum of exponentials)
    s = np.linspace(0.25, k.fit_window, 997)
    exact = kussner(s)
    for row in k.fits:
        fitted = 1.0 - np.exp(-np.outer(s, row.rates)) @ row.amplitudes
        assert np.max(np.abs(fitted - exact)) <= row.max_error * 1.05 + 1e-12
        assert row.amplitudes.sum() == pytest.approx(1.0, abs=1e-12)  # psi(0) = 0


def test_gust_bode_unsteady_is_attenuated_at_high_frequency(gust):
    # at 1000 rad/s the wing's reduced frequency is k = omega c / (2 U) ~ 12,
    # where Sears's |S| ~ (2 pi k)^(-1/2) ~ 0.11: the unsteady n_z is far below
    # the quasi-steady one (whose lift follows the gust at once)
    b = gust.bode
    high = np.argmin(np.abs(b.omega - 1000.0))
    assert b.unsteady["n_z"].magnitude[high] < 0.5 * b.quasisteady["n_z"].magnitude[high]
    assert b.nstates["unsteady"] > b.nstates["quasisteady"]


def test_von_karman_errors_recorded(gust):
    e = gust.turbulence.von_karman_max_db
    assert set(e) == {"handbook"} | {f"fit_{n}" for n in range(1, 7)}
    assert e["fit_6"] < e["fit_3"] < e["handbook"] < e["fit_1"]


def test_von_karman_rms_is_exact_and_each_filters_error_is_its_ratio(gust):
    # The reference: the filter's own Lyapunov RMS (control.lyap here) over the exact RMS.
    vk = gust.turbulence.von_karman
    models = {k: gust_figures.longitudinal_model(navion(), k, gust=True)
              for k in ("unsteady", "quasisteady")}
    speed = navion().condition.airspeed
    shaping = gust_figures.von_karman_filter(vk.sigma, vk.length_scale, speed)
    for key, sys in models.items():
        j = sys.input_labels.index("w_gust")
        keep = [i for i, n in enumerate(sys.state_labels) if n not in ("u", "theta")]
        drop = [sys.state_labels.index("u"), sys.state_labels.index("theta")]
        assert not np.any(np.asarray(sys.A)[np.ix_(keep, drop)])  # u, theta feed nothing kept
        channel = control.ss(np.asarray(sys.A)[np.ix_(keep, keep)], np.asarray(sys.B)[keep][:, [j]],
                             np.asarray(sys.C)[:, keep], np.asarray(sys.D)[:, [j]])
        series = control.series(shaping, channel)
        a, b, c = (np.asarray(m) for m in (series.A, series.B, series.C))
        p = control.lyap(a, np.pi * b @ b.T)
        for output in ("q", "n_z"):
            i = sys.output_labels.index(output)
            lyap = np.sqrt((c[[i]] @ p @ c[[i]].T)[0, 0])
            assert vk.filter_error[("handbook_3", key, output)] == pytest.approx(
                lyap / vk.rms[(key, output)] - 1.0, abs=1e-9)
    # the handbook filter is low by 8-17 % on every channel
    assert all(-0.18 < vk.filter_error[("handbook_3", k, o)] < -0.08
               for k in models for o in ("q", "n_z"))


@pytest.mark.parametrize("plot, field", [(plot_kussner, "kussner"), (plot_gust_bode, "bode"),
                                         (plot_turbulence, "turbulence"),
                                         (plot_discrete_gust, "discrete_gust")])
def test_gust_plots_return_control_plots_with_labelled_axes(gust, plot, field):
    cplt = plot(getattr(gust, field))
    try:
        assert isinstance(cplt, control.ControlPlot)
        for ax in np.ravel(cplt.axes):
            assert ax.get_xlabel() and ax.get_ylabel()
            assert "[" in ax.get_ylabel()
        assert sum(len(lines) for lines in np.ravel(cplt.lines)) > 0
    finally:
        plt.close(cplt.figure)
