"""results.json["lateral"]: the Navion's lateral modes against an independent computation.

References: the lateral 4x4 matrix written here from the textbook equations
(Nelson 1998, Ch. 5: Y_x = q S C_yx/m, L_x = q S b C_lx/I_x, N_x = q S b
C_nx/I_z, rate derivatives times b/(2U); I_xz = 0 for the Navion), its
eigenvalues by numpy; the approximations' closed forms written here (roll
lambda = L_p; Dutch roll lambda^2 - (Y_b + U N_r)/U lambda + (Y_b N_r - N_b Y_r
+ U N_b)/U = 0, Nelson Ch. 5; spiral -(g/U)(L_b N_r - L_r N_b)/(L_b N_p - L_p
N_b), Etkin & Reid 1996, Ch. 6); Nelson's printed roots (his Ch. 5); for
the unsteady columns the unsteady model's own eigenvalues by numpy, the two
models' responses by python-control, and the yaw damper's closed loops
augmented by hand.
"""

import control
import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.paper import results
from unsteady_ss.paper.lateral import (LATERAL_CHANNELS, LateralResults,
                                       UnsteadyChannelEffects, unsteady_channel_effects,
                                       yaw_damper_check)
from unsteady_ss.paper.reference_data import NELSON_NAVION_LATERAL_MODES

AC = us.navion("complete")


@pytest.fixture(scope="module")
def record(produced):
    """``lateral_results()``, as the main job's run (`produced`) computed it."""
    return produced[1].lateral


def _textbook():
    """Nelson's dimensional derivatives and his lateral matrix (states beta, p, r, phi)."""
    f, c, d = AC.airframe, AC.condition, AC.lateral
    q, u, m, g = 0.5 * c.density * c.airspeed**2, c.airspeed, f.mass, c.gravity
    s, b = f.wing_area, f.wing_span
    k = b / (2 * u)
    y_b, y_r = q * s / m * d.cy_beta, q * s / m * d.cy_r * k
    l_b, l_p, l_r = (q * s * b / f.roll_inertia * x for x in (d.cl_beta, d.cl_p * k, d.cl_r * k))
    n_b, n_p, n_r = (q * s * b / f.yaw_inertia * x for x in (d.cn_beta, d.cn_p * k, d.cn_r * k))
    a = np.array([[y_b / u, q * s / m * d.cy_p * k / u, y_r / u - 1.0, g / u],
                  [l_b, l_p, l_r, 0.0],
                  [n_b, n_p, n_r, 0.0],
                  [0.0, 1.0, 0.0, 0.0]])
    return a, dict(u=u, g=g, y_b=y_b, y_r=y_r, l_b=l_b, l_p=l_p, l_r=l_r, n_b=n_b, n_p=n_p,
                   n_r=n_r)


def test_the_model_modes_are_the_eigenvalues_of_the_textbook_matrix(record):
    a, _ = _textbook()
    lam = np.linalg.eigvals(a)
    reals = sorted(lam[np.abs(lam.imag) < 1e-12].real, key=abs)
    pair = lam[lam.imag > 1e-12][0]
    assert record.quasisteady["spiral"].eigenvalue == pytest.approx(reals[0], rel=1e-9)
    assert record.quasisteady["roll subsidence"].eigenvalue == pytest.approx(reals[1], rel=1e-9)
    assert record.quasisteady["Dutch roll"].eigenvalue == pytest.approx(pair, rel=1e-9)
    dutch = record.quasisteady["Dutch roll"]
    assert dutch.natural_frequency == pytest.approx(abs(pair), rel=1e-9)
    assert dutch.damping_ratio == pytest.approx(-pair.real / abs(pair), rel=1e-9)
    assert dutch.time_constant == pytest.approx(-1.0 / pair.real, rel=1e-9)
    assert record.quasisteady["spiral"].time_constant == pytest.approx(-1.0 / reals[0], rel=1e-9)
    assert (record.aircraft, record.altitude, record.airspeed) == (
        AC.name, AC.condition.altitude, AC.condition.airspeed)


def test_the_approximations_are_the_closed_forms(record):
    _, v = _textbook()
    u, g = v["u"], v["g"]
    approx = record.approximations
    assert approx["roll subsidence"].eigenvalue == pytest.approx(v["l_p"], rel=1e-12)
    spiral = -(g / u) * (v["l_b"] * v["n_r"] - v["l_r"] * v["n_b"]) / (
        v["l_b"] * v["n_p"] - v["l_p"] * v["n_b"])
    assert approx["spiral"].eigenvalue == pytest.approx(spiral, rel=1e-12)
    roots = np.roots([1.0, -(v["y_b"] + u * v["n_r"]) / u,
                      (v["y_b"] * v["n_r"] - v["n_b"] * v["y_r"] + u * v["n_b"]) / u])
    assert approx["Dutch roll"].eigenvalue == pytest.approx(roots[np.argmax(roots.imag)],
                                                            rel=1e-12)


def test_the_published_roots_are_nelsons_and_the_model_is_close_to_them(record):
    # Nelson (1998), Ch. 5: spiral -0.0087, roll -8.435, Dutch roll -0.487 +- 2.335i [1/s]
    printed = {"spiral": -0.0087, "roll subsidence": -8.435, "Dutch roll": -0.487 + 2.335j}
    assert NELSON_NAVION_LATERAL_MODES == printed
    assert {k: m.eigenvalue for k, m in record.published.items()} == printed
    assert "Nelson" in record.published_source
    # the preset keeps the printed C_nb = 0.071 where Nelson's N_b is 0.0701: the
    # spiral moves most (6 %), the roll and the Dutch roll within 0.5 %
    for name, tol in (("spiral", 0.07), ("roll subsidence", 0.001), ("Dutch roll", 0.006)):
        err = abs(record.quasisteady[name].eigenvalue - printed[name]) / abs(printed[name])
        assert record.relative_errors[name] == pytest.approx(err, rel=1e-12)
        assert err < tol, name


def test_the_record_reads_back_from_its_json_and_is_in_the_schema(record):
    assert LateralResults.from_dict(record.to_dict()) == record
    schema = results.RESULTS_SCHEMA["lateral?"]
    assert set(schema) == {"aircraft", "altitude", "airspeed", "quasisteady", "approximations",
                           "published", "published_source", "relative_errors", "unsteady?",
                           "dutch_roll_by_element?", "unsteady_effects?", "fin?", "yaw_damper?", "turbulence?"}


def test_the_unsteady_modes_and_each_lags_share(record):
    # reference: the unsteady model's own eigenvalues (numpy), and the quasi-steady record
    model = us.LateralModel(AC, "unsteady")
    lam = np.linalg.eigvals(model.statespace(outputs=["beta"]).A)
    for name, mode in record.unsteady.items():
        assert np.min(np.abs(lam - mode.eigenvalue)) < 1e-9, name
    by = record.dutch_roll_by_element
    assert by["both"] == record.unsteady["Dutch roll"]
    zeta_qs = record.quasisteady["Dutch roll"].damping_ratio
    # each lag lowers the Dutch-roll damping; the fin's lift lag most, together most of all
    assert by["both"].damping_ratio < by["fin lift lag"].damping_ratio < by[
        "sidewash lag"].damping_ratio < zeta_qs
    assert set(record.unsteady) == {"spiral", "Dutch roll", "roll subsidence"}
    assert record.fin["effective_aspect_ratio"] == pytest.approx(1.55 * record.fin["aspect_ratio"])


def test_the_bode_differences_are_those_of_the_two_models(record):
    # reference: python-control's frequency_response of the two models at the recorded frequency
    for channel, effect in record.unsteady_effects.items():
        out, inp = channel.split("/")
        resp = [control.frequency_response(
            us.LateralModel(AC, aero).statespace(outputs=[out], gust=True)[out, inp],
            [effect.gain_frequency]) for aero in ("quasisteady", "unsteady")]
        ratio = resp[1].magnitude[0] / resp[0].magnitude[0]
        assert abs(20 * np.log10(ratio)) == pytest.approx(effect.max_gain_difference_db, rel=1e-9)
    # the rudder's and the aileron's channels differ by a few per cent, near the Dutch roll
    for channel in ("beta/rudder", "r/rudder", "p/aileron"):
        effect = record.unsteady_effects[channel]
        assert 0.005 < effect.max_relative_difference < 0.2
        assert 1.5 < effect.relative_frequency < 3.5


def test_the_channel_effects_are_a_record_with_a_table():
    # reference: python-control's responses of the two models at the three frequencies, the
    # largest gain difference among those where the quasi-steady gain is a tenth of its peak
    omega = [1.0, 2.4, 5.0]
    effects = unsteady_channel_effects(AC, omega=omega)
    assert list(effects.channels) == [f"{o}/{i}" for o, i in LATERAL_CHANNELS]
    np.testing.assert_array_equal(effects.omega, omega)
    assert effects["beta/rudder"] is effects.channels["beta/rudder"]
    qs, un = (control.frequency_response(us.LateralModel(AC, aero).statespace(
        outputs=["beta"])["beta", "rudder"], omega).magnitude for aero in ("quasisteady",
                                                                          "unsteady"))
    band = qs >= 0.1 * qs.max()
    assert effects["beta/rudder"].max_gain_difference_db == pytest.approx(
        np.max(np.abs(20 * np.log10(un / qs))[band]), rel=1e-9)
    frame = effects.to_pandas()
    assert list(frame.index) == list(effects.channels) and frame.index.name == "channel"
    assert frame.loc["p/aileron", "gain_frequency"] == effects["p/aileron"].gain_frequency
    assert UnsteadyChannelEffects.from_dict(effects.to_dict()) == effects
    with pytest.raises(KeyError, match="the channels are"):
        effects["q/elevator"]


def test_the_yaw_damper_meets_its_design_and_the_unsteady_loop_is_built_by_hand(record):
    # reference: the closed loops' state matrices augmented by hand (washout state w,
    # w' = (r - w)/tau, rudder = K (r - w)), their eigenvalues by numpy
    check = record.yaw_damper
    assert check.quasisteady_closed.damping_ratio == pytest.approx(check.target_damping, abs=1e-7)
    for aero, closed in (("quasisteady", check.quasisteady_closed),
                         ("unsteady", check.unsteady_closed)):
        sys = us.LateralModel(AC, aero).statespace(outputs=["r"])
        a, b, c = np.asarray(sys.A), np.asarray(sys.B)[:, [1]], np.asarray(sys.C)
        k, tau = check.gain, check.washout_time_constant
        loop = np.block([[a + k * b @ c, -k * b], [c / tau, -np.ones((1, 1)) / tau]])
        lam = np.linalg.eigvals(loop)
        assert np.min(np.abs(lam - closed.eigenvalue)) < 1e-8, aero
    # designed on the quasi-steady model, the damper leaves the unsteady one less damped
    assert check.unsteady_closed.damping_ratio < check.quasisteady_closed.damping_ratio
    assert check.unsteady_open == record.unsteady["Dutch roll"]


@pytest.mark.parametrize("kwargs, match", [
    (dict(washout=0.0), r"washout must be > 0"),
    (dict(washout="1"), r"washout must be a real number"),
    (dict(damping=1.0), r"damping must be in \(0, 1\)"),
    (dict(damping=-0.1), r"damping must be in \(0, 1\)"),
])
def test_the_yaw_damper_design_refuses_a_bad_washout_or_damping(kwargs, match):
    # checked at the face, before any model is built (brentq would fail obscurely on them)
    with pytest.raises((TypeError, ValueError), match=match):
        yaw_damper_check(AC, **kwargs)


def test_turbulence_rms_with_and_without_the_rotary_gusts(record):
    # the side gust alone by the one-component analysis (a separate path: the
    # model without rotary inputs, turbulence_rms on v_gust); p_g independent
    # of v_g and r_g, so their variances add; Dryden: Lyapunov = quadrature
    rec = record.turbulence
    scales = us.turbulence_scales(1524.0, "moderate")
    assert (rec.sigma, rec.length_scale) == (scales.sigma, scales.length_scale)
    sys = us.LateralModel(AC).statespace(gust=True)
    one = us.turbulence_rms(sys, rec.sigma, rec.length_scale, outputs=list(rec.rms["v"]),
                            input="v_gust", method="filter")
    for k, v in rec.rms["v"].items():
        assert v == pytest.approx(one.rms[k], rel=1e-8), k
        assert rec.rms["v+p+r"][k] ** 2 == pytest.approx(
            rec.rms["v+r"][k] ** 2 + rec.rms["p"][k] ** 2, rel=1e-8), k
    assert rec.two_way_difference < 1e-8
    # the rotary gusts nearly double the roll rate; the bank angle is the
    # rolling gust's, through the slow spiral mode (no pilot)
    assert 1.5 < rec.rms["v+p+r"]["p"] / rec.rms["v"]["p"] < 2.5
    assert rec.rms["p"]["phi"] > 10 * rec.rms["v"]["phi"]
    assert all(-0.15 < e < 0 for e in rec.von_karman_filter_error.values())
