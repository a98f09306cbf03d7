"""The lateral-directional model against the textbook: Nelson's Navion roots, hand-built matrices, closed forms."""

import pickle

import control

import numpy as np
import pytest
import scipy.linalg
from scipy.integrate import quad

import unsteady_ss as us
from unsteady_ss.aircraft import PLAUSIBLE_RANGES
from unsteady_ss.aircraft._lateral_model import LATERAL_OUTPUTS, LATERAL_PARAMETERS

AC = us.navion("complete")
MODEL = us.LateralModel(AC, us.Aerodynamics.QUASISTEADY)
FT = 0.3048


def _nelson_matrix(ac, ixz=0.0):
    """Nelson's (1998, Ch. 5) lateral state matrix in his dimensional derivatives, written here.

    Y_x = Q S C_yx/m, L_x = Q S b C_lx/I_x, N_x = Q S b C_nx/I_z (rates times
    b/(2U)); with I_xz the primed derivatives of Etkin & Reid (1996, Ch. 4):
    L' = (L + (I_xz/I_x) N) G, N' = (N + (I_xz/I_z) L) G, G = 1/(1 -
    I_xz^2/(I_x I_z)).
    """
    f, c, d = ac.airframe, ac.condition, ac.lateral
    q, u, m, g = 0.5 * c.density * c.airspeed**2, c.airspeed, f.mass, c.gravity
    s, b, ix, iz = f.wing_area, f.wing_span, f.roll_inertia, f.yaw_inertia
    k = b / (2 * u)
    y = q * s / m * np.array([d.cy_beta, d.cy_p * k, d.cy_r * k, d.cy_delta_a, d.cy_delta_r])
    el = q * s * b / ix * np.array([d.cl_beta, d.cl_p * k, d.cl_r * k, d.cl_delta_a,
                                    d.cl_delta_r])
    en = q * s * b / iz * np.array([d.cn_beta, d.cn_p * k, d.cn_r * k, d.cn_delta_a,
                                    d.cn_delta_r])
    gain = 1.0 / (1.0 - ixz**2 / (ix * iz))
    lp, np_ = (el + ixz / ix * en) * gain, (en + ixz / iz * el) * gain
    a = np.array([[y[0] / u, y[1] / u, y[2] / u - 1.0, g / u],
                  [lp[0], lp[1], lp[2], 0.0],
                  [np_[0], np_[1], np_[2], 0.0],
                  [0.0, 1.0, 0.0, 0.0]])
    bb = np.array([[y[3] / u, y[4] / u], [lp[3], lp[4]], [np_[3], np_[4]], [0.0, 0.0]])
    return a, bb


def test_navion_roots_against_nelsons_published_values():
    # Nelson (1998), Ch. 5, the Navion's lateral roots from his App. B data
    # (sea level, 176 ft/s): spiral -0.0087, roll -8.435, Dutch roll
    # -0.487 +- 2.335i [1/s]. His dimensional N_beta = 4.49 is C_nb = 0.0701,
    # the preset keeps the printed 0.071: the spiral moves most (7 %).
    modes = MODEL.modes()
    assert modes.names() == ["spiral", "Dutch roll", "roll subsidence"]
    assert modes["roll subsidence"].eigenvalue.real == pytest.approx(-8.435, rel=0.005)
    dutch = modes["Dutch roll"].eigenvalue
    assert dutch.real == pytest.approx(-0.487, rel=0.02)
    assert dutch.imag == pytest.approx(2.335, rel=0.01)
    assert modes["spiral"].eigenvalue.real == pytest.approx(-0.0087, rel=0.10)
    assert all(m.rigid_body_share == pytest.approx(1.0) for m in modes)


def test_navion_roots_with_nelsons_own_dimensional_set():
    # the dimensional set printed with N98 (also LaRCsim's navion_aero.c):
    # Y_v = -0.2543 1/s, L_b = -15.982, L_p = -8.402, L_r = 2.193, N_b = 4.495,
    # N_p = -0.3498, N_r = -0.7605; its matrix, written here, has N98's roots
    a = np.array([[-0.2543, 0.0, -1.0, 32.174 / 176], [-15.982, -8.402, 2.193, 0.0],
                  [4.495, -0.3498, -0.7605, 0.0], [0.0, 1.0, 0.0, 0.0]])
    lam = np.sort_complex(np.linalg.eigvals(a))
    assert lam[0].real == pytest.approx(-8.435, abs=1e-3)
    assert lam[1].real == pytest.approx(-0.487, abs=1e-3) and abs(lam[1].imag) == \
        pytest.approx(2.335, abs=1e-3)
    assert lam[3].real == pytest.approx(-0.0087, abs=1e-4)
    # and the preset's matrix is within 1.3 % of it entry by entry (C_nb, rounding)
    ours = np.asarray(MODEL.statespace().A)
    assert np.allclose(ours, a, rtol=0.013, atol=1e-3)


def test_state_matrix_is_the_hand_built_textbook_matrix():
    sys = MODEL.statespace()
    a, b = _nelson_matrix(AC)
    assert np.allclose(sys.A, a, rtol=1e-12, atol=1e-14)
    assert np.allclose(sys.B, b, rtol=1e-12, atol=1e-14)
    assert sys.input_labels == ["aileron", "rudder"]
    assert sys.output_labels == list(LATERAL_OUTPUTS)


def test_product_of_inertia_enters_through_the_primed_derivatives():
    ixz = 300.0  # kg m^2, an I_xz of either sign is allowed
    for value in (ixz, -ixz):
        ac = AC.replace(product_of_inertia=value)
        a, b = _nelson_matrix(ac, value)
        sys = us.LateralModel(ac).statespace()
        assert np.allclose(sys.A, a, rtol=1e-12, atol=1e-14)
        assert np.allclose(sys.B, b, rtol=1e-12, atol=1e-14)
    assert not np.allclose(us.LateralModel(AC.replace(product_of_inertia=ixz)).statespace().A,
                           MODEL.statespace().A)


def test_accelerometer_and_rate_outputs_follow_the_kinematics():
    # a_y = U (beta' + r) - g phi (the side-force equation); n_y = a_y/g; pdot, rdot = x'
    sys = MODEL.statespace(gust=True)
    a, b, c, d = (np.asarray(getattr(sys, m)) for m in "ABCD")
    rng = np.random.default_rng(3)
    u_, g = AC.condition.airspeed, AC.condition.gravity
    out = sys.output_labels
    for _ in range(5):
        x, w = rng.normal(size=4), rng.normal(size=3)
        xdot, y = a @ x + b @ w, c @ x + d @ w
        assert y[out.index("a_y")] == pytest.approx(u_ * (xdot[0] + x[2]) - g * x[3])
        assert y[out.index("n_y")] == pytest.approx(y[out.index("a_y")] / g)
        assert y[out.index("pdot")] == pytest.approx(xdot[1])
        assert y[out.index("rdot")] == pytest.approx(xdot[2])


def test_gust_cancels_a_sideslip_carried_with_the_air():
    # beta = v_gust/U: the airplane drifts with the air, no aerodynamic force or
    # moment; only the kinematic terms of beta' remain (beta_a = beta - v_gust/U)
    sys = MODEL.statespace(gust=True)
    v = 2.0
    x = np.array([v / AC.condition.airspeed, 0.0, 0.0, 0.0])
    xdot = np.asarray(sys.A) @ x + np.asarray(sys.B) @ [0.0, 0.0, v]
    assert np.allclose(xdot, 0.0, atol=1e-14)
    out = np.asarray(sys.C) @ x + np.asarray(sys.D) @ [0.0, 0.0, v]
    assert out[sys.output_labels.index("a_y")] == pytest.approx(0.0, abs=1e-12)


def test_heading_state_and_half_chord_time():
    sys = MODEL.statespace(heading=True, outputs=["psi", "r"])
    assert sys.state_labels == ["beta", "p", "r", "phi", "psi"]
    assert np.asarray(sys.A)[4].tolist() == [0.0, 0.0, 1.0, 0.0, 0.0]  # psi' = r
    modes = us.LateralModel(AC).modes()
    assert "integrator (psi)" not in modes.names()
    half = MODEL.statespace(time_base="half_chords")
    rate = 2 * AC.condition.airspeed / AC.airframe.wing_chord  # Eq. 11
    assert np.allclose(np.asarray(half.A) * rate, MODEL.statespace().A)
    assert us.time_base_of(half).kind == "half_chords"


def test_approximations_are_the_textbook_closed_forms():
    # Nelson (1998) Ch. 5 in his dimensional derivatives, written here:
    # roll lambda = L_p; Dutch roll omega^2 = (Y_b N_r - N_b Y_r + U N_b)/U,
    # zeta = -(Y_b + U N_r)/(2 omega U); spiral (Etkin & Reid 1996, Ch. 6)
    # lambda = -(g/U)(L_b N_r - L_r N_b)/(L_b N_p - L_p N_b)
    a, _ = _nelson_matrix(AC)
    u, g = AC.condition.airspeed, AC.condition.gravity
    (yb, _, yr, _), (lb, lp, lr, _), (nb, np_, nr, _) = a[0] * u, a[1], a[2]
    yr = yr + u  # a[0, 2] = Y_r/U - 1
    approx = us.lateral_approximations(AC)
    assert approx["roll subsidence"].eigenvalue == pytest.approx(lp)
    omega = np.sqrt((yb * nr - nb * yr + u * nb) / u)
    assert approx["Dutch roll"].natural_frequency == pytest.approx(omega)
    assert approx["Dutch roll"].damping_ratio == pytest.approx(-(yb + u * nr) / (2 * omega * u))
    spiral = -(g / u) * (lb * nr - lr * nb) / (lb * np_ - lp * nb)
    assert approx["spiral"].eigenvalue == pytest.approx(spiral)
    # beside the full model: roll to 0.5 %, Dutch roll frequency to 10 %, spiral to 15 %
    full = MODEL.modes()
    assert approx["roll subsidence"].eigenvalue.real == pytest.approx(
        full["roll subsidence"].eigenvalue.real, rel=0.005)
    assert approx["Dutch roll"].natural_frequency == pytest.approx(
        full["Dutch roll"].natural_frequency, rel=0.10)
    assert approx["spiral"].eigenvalue.real == pytest.approx(
        full["spiral"].eigenvalue.real, rel=0.15)


def test_spiral_divergence_is_still_the_spiral():
    # less yaw damping and more dihedral-free roll: the spiral root crosses to
    # the right half plane (its constant term L_b N_r - L_r N_b changes sign)
    ac = AC.replace(cl_beta=-0.01)
    modes = us.LateralModel(ac).modes()
    a, _ = _nelson_matrix(ac)
    lb, lr, nb, nr = a[1, 0], a[1, 2], a[2, 0], a[2, 2]
    assert lb * nr - lr * nb < 0
    assert modes["spiral"].eigenvalue.real > 0
    assert modes["spiral"].eigenvalue.real == pytest.approx(
        max(np.linalg.eigvals(a).real), rel=1e-9)


def test_neutral_spiral_is_named_and_zero():
    # C_lb C_nr = C_lr C_nb (I_xz = 0): the quartic's constant term, hence the
    # spiral root, vanishes (closed form (S) of the module notes: its numerator)
    d = AC.lateral
    modes = us.LateralModel(AC.replace(cl_beta=d.cl_r * d.cn_beta / d.cn_r)).modes()
    assert modes.names() == ["spiral", "Dutch roll", "roll subsidence"]
    assert modes["spiral"].eigenvalue == 0 and modes["spiral"].time_constant == np.inf
    assert np.isnan(modes["spiral"].damping_ratio)


def test_builder_and_with_values_are_the_aircraft_with_that_field():
    builder = MODEL.builder()
    assert builder.names == LATERAL_PARAMETERS
    for name in ("cn_beta", "cl_p", "cl_delta_a", "yaw_inertia"):
        new = 1.2 * AC.value(name)
        direct = us.LateralModel(AC.replace(**{name: new})).statespace()
        for built in (builder({name: new}), MODEL.with_values(**{name: new}).statespace()):
            assert all(np.array_equal(np.asarray(getattr(built, m)),
                                      np.asarray(getattr(direct, m))) for m in "ABCD")
    assert builder.bounds["cn_beta"] == PLAUSIBLE_RANGES["cn_beta"]
    again = pickle.loads(pickle.dumps(MODEL.builder(["cn_r"])))
    assert np.array_equal(again({"cn_r": -0.2}).A, MODEL.builder(["cn_r"])({"cn_r": -0.2}).A)
    assert MODEL.values(["product_of_inertia"]) == {"product_of_inertia": 0.0}


@pytest.mark.parametrize("call, error, match", [
    (lambda: us.LateralModel(us.navion()), ValueError, r"lacks \['lateral', 'roll_inertia'"),
    (lambda: us.LateralModel(AC, "quasisteady_alpha_dot"), ValueError, "alpha-dot"),
    (lambda: us.LateralModel(AC, "unsteady", fin="fin"), TypeError, "fin must be"),
    (lambda: us.LateralModel(AC, "unsteady").statespace(structure="roll_yaw"), ValueError,
     "quasi-steady only"),
    (lambda: us.LateralModel("Navion"), TypeError, "aircraft must be"),
    (lambda: MODEL.builder(["cm_q"]), ValueError, "names"),
    (lambda: MODEL.builder(["cl_p", "cl_p"]), ValueError, "names"),
    (lambda: MODEL.builder(["cl_p"])({"cn_r": 1.0}), ValueError, r"unknown parameters \['cn_r'\]"),
    (lambda: MODEL.builder(["cl_p"])({"cl_p": 1e4}), ValueError, "cl_p must be"),
    (lambda: MODEL.statespace(outputs=["q"]), ValueError, "outputs"),
    (lambda: MODEL.statespace(outputs=["psi"]), ValueError, "outputs"),
    (lambda: MODEL.statespace(gust=1), TypeError, "gust"),
    (lambda: MODEL.statespace(time_base="minutes"), ValueError, "time_base"),
    (lambda: us.navion().replace(cn_beta=0.1), ValueError, "no lateral data"),
    (lambda: AC.airframe.replace(yaw_inertia=None), ValueError, "together"),
    (lambda: AC.airframe.replace(product_of_inertia=2e4), ValueError, "I_xz\\^2 < I_x I_z"),
    (lambda: us.Aircraft(AC.airframe, AC.condition, AC.longitudinal, lateral=object()),
     TypeError, "lateral must be"),
])
def test_refusals_name_the_argument(call, error, match):
    with pytest.raises(error, match=match):
        call()


@pytest.mark.parametrize("edit, match", [
    (lambda t: t.replace("cl_p = ", "cl_pp = "), r"unknown keys \['cl_pp'\] in \[lateral\]"),
    (lambda t: t.replace("cn_r = {", "# cn_r = {"), r"missing keys \['cn_r'\] in \[lateral\]"),
    (lambda t: t.replace('cn_beta = { value = 0.071, unit = "1/rad"',
                         'cn_beta = { value = 0.071'), "cn_beta: a dimensional value needs"),
    (lambda t: t.replace("yaw_inertia = {", "# yaw_inertia = {"), "together"),
])
def test_lateral_file_mistakes_are_named(tmp_path, edit, match):
    path = tmp_path / "bad.toml"
    path.write_text(edit(us.NAVION_COMPLETE_FILE.read_text()))
    with pytest.raises(ValueError, match=match):
        us.read_aircraft(path)


def test_lateral_data_round_trips_through_a_file(tmp_path):
    path = tmp_path / "navion.toml"
    ac = AC.replace(product_of_inertia=120.0, cn_r=-0.15)
    us.write_aircraft(ac, path)
    back = us.read_aircraft(path)
    assert back == ac and back.lateral == ac.lateral
    assert back.source("cn_beta") == AC.source("cn_beta")
    assert back.airframe.product_of_inertia == 120.0
    assert us.read_aircraft(us.NAVION_FILE).lateral is None  # the paper's file: no lateral data
    # the inertias are N98 App. B's in slug ft^2
    assert AC.airframe.roll_inertia == pytest.approx(1048 * 14.593903 * FT**2)
    assert AC.airframe.yaw_inertia == pytest.approx(3530 * 14.593903 * FT**2)
    for key in LATERAL_PARAMETERS:
        assert AC.source(key), f"{key} has no source"


def test_output_error_recovers_the_lateral_derivatives_within_their_bounds():
    # simulated aileron and rudder doublets with noise; the truth is the preset,
    # the start 20-30 % off; each estimate within 4 Cramer-Rao standard errors
    t = np.arange(0.0, 12.0, 0.02)
    aileron = us.multistep(t, "doublet", 1.0, np.radians(2.0), start=1.0)
    rudder = us.multistep(t, "doublet", 1.5, np.radians(3.0), start=5.0)
    sys = MODEL.statespace()
    y = us.simulate(np.asarray(sys.A), np.asarray(sys.B), np.asarray(sys.C),
                    np.asarray(sys.D), np.column_stack([aileron, rudder]), 0.02)
    kept = ["beta", "p", "r", "phi", "a_y"]
    sigma = {"beta": 2e-4, "p": 5e-4, "r": 5e-4, "phi": 2e-4, "a_y": 0.02}
    rng = np.random.default_rng(7)
    outputs = {k: y[:, LATERAL_OUTPUTS.index(k)] + rng.normal(0.0, sigma[k], t.size)
               for k in kept}
    data = us.FlightData(t, {"aileron": aileron, "rudder": rudder}, outputs)
    names = ["cy_beta", "cl_beta", "cn_beta", "cl_p", "cn_r", "cl_delta_a", "cn_delta_r"]
    truth = MODEL.values(names)
    start = {k: v * (1.3 if i % 2 else 0.8) for i, (k, v) in enumerate(truth.items())}
    res = us.output_error(MODEL.builder(names), start, data, outputs=kept)
    assert res.success
    for k in names:
        assert res.params[k] == pytest.approx(truth[k], abs=4 * res.std[k]), k
        assert res.std[k] < 0.05 * abs(truth[k])  # the data do determine each one


def test_frequency_output_error_recovers_the_lateral_derivatives_within_their_bounds():
    # orthogonal multisines on aileron and rudder, one 20 s period recorded after
    # 29 periods (the spiral's 120 s transient gone: the response is periodic, so
    # its transform at the harmonics is H(i w) U(i w) exactly, the estimator's
    # model); noise on beta, p, r, a_y; each estimate within 4 of its bounds
    dt, period = 0.02, 20.0
    one = np.arange(0.0, period, dt)
    ms = us.multisine(one, ["aileron", "rudder"], (0.3, 12.0), np.radians(2.0))
    repeats = 30
    u = np.vstack([np.tile(ms.inputs[k], repeats) for k in ("aileron", "rudder")])
    sys = MODEL.statespace()
    y = control.forced_response(sys, np.arange(u.shape[1]) * dt, u).outputs
    last = slice((repeats - 1) * one.size, None)
    sigma = {"beta": 2e-4, "p": 5e-4, "r": 5e-4, "a_y": 0.02}
    rng = np.random.default_rng(3)
    outputs = {k: y[sys.output_labels.index(k), last] + rng.normal(0.0, s, one.size)
               for k, s in sigma.items()}
    data = us.FlightData(one, {"aileron": u[0, last], "rudder": u[1, last]}, outputs)
    fd = us.fourier_transform(data, np.arange(1, 40) * 2 * np.pi / period)
    names = ["cy_beta", "cl_beta", "cn_beta", "cl_p", "cn_r", "cl_delta_a", "cn_delta_r"]
    truth = MODEL.values(names)
    start = {k: v * (1.3 if i % 2 else 0.8) for i, (k, v) in enumerate(truth.items())}
    res = us.frequency_output_error(MODEL.builder(names), start, fd, outputs=list(sigma))
    assert res.success, res.message
    for k in names:
        assert res.params[k] == pytest.approx(truth[k], abs=4 * res.std[k]), k
        assert res.std[k] < 0.01 * abs(truth[k])


def test_roll_yaw_structure_is_the_full_models_rows():
    # p' and r' rows of the full model with beta moved to the inputs (level flight: no phi)
    full = MODEL.statespace()
    part = MODEL.statespace(structure="roll_yaw")
    a, b = np.asarray(full.A), np.asarray(full.B)
    assert np.array_equal(part.A, a[1:3, 1:3])
    assert np.array_equal(part.B, np.column_stack([b[1:3], a[1:3, 0]]))
    rng = np.random.default_rng(5)
    x, u = rng.normal(size=4), rng.normal(size=2)
    x[3] = 0.0  # no bank: the roll-yaw outputs do not see phi, the full a_y does
    y_full = np.asarray(full.C) @ x + np.asarray(full.D) @ u
    y_part = np.asarray(part.C) @ x[1:3] + np.asarray(part.D) @ np.append(u, x[0])
    for k in part.output_labels:
        assert y_part[part.output_labels.index(k)] == pytest.approx(
            y_full[full.output_labels.index(k)])
    with pytest.raises(ValueError, match="roll_yaw"):
        MODEL.statespace(structure="roll_yaw", gust=True)


def test_output_error_on_the_roll_yaw_structure_with_biases():
    # The structure of practice (Klein & Morelli 2006, Ch. 9): measured beta as an
    # input, outputs p, r, pdot, rdot, a_y; the data carry output biases on the
    # accelerometer and the angular accelerations and a constant in each state
    # equation (a trim moment). Truth: the full model with those constants.
    dt = 0.02
    t = np.arange(0.0, 15.0, dt)
    aileron = us.multistep(t, "3211", 0.5, np.radians(2.0), start=1.0)
    rudder = us.multistep(t, "doublet", 1.5, np.radians(3.0), start=7.0)
    sys = MODEL.statespace()
    trim = np.array([0.0, 0.02, -0.01, 0.0])  # p', r' constants [rad/s^2]
    b = np.column_stack([np.asarray(sys.B), trim])
    d = np.column_stack([np.asarray(sys.D), np.zeros(len(sys.output_labels))])
    d[sys.output_labels.index("pdot"), -1], d[sys.output_labels.index("rdot"), -1] = trim[1:3]
    y = us.simulate(np.asarray(sys.A), b, np.asarray(sys.C), d,
                    np.column_stack([aileron, rudder, np.ones_like(t)]), dt)
    rng = np.random.default_rng(11)
    col = {k: y[:, LATERAL_OUTPUTS.index(k)] for k in LATERAL_OUTPUTS}
    bias = {"a_y": 0.05, "pdot": 0.01, "rdot": -0.005}
    sigma = {"p": 5e-4, "r": 5e-4, "a_y": 0.02, "pdot": 5e-3, "rdot": 2e-3}
    outputs = {k: col[k] + bias.get(k, 0.0) + rng.normal(0.0, sigma[k], t.size) for k in sigma}
    beta = col["beta"] + rng.normal(0.0, 1e-4, t.size)  # a good vane: small input noise
    data = us.FlightData(t, {"aileron": aileron, "rudder": rudder, "beta": beta}, outputs)
    names = ["cl_beta", "cl_p", "cl_r", "cl_delta_a", "cn_beta", "cn_r", "cn_delta_r",
             "cy_beta"]
    truth = MODEL.values(names)
    start = {k: v * (1.25 if i % 2 else 0.8) for i, (k, v) in enumerate(truth.items())}
    res = us.output_error(MODEL.builder(names, structure="roll_yaw"), start, data,
                          outputs=list(sigma),
                          estimate=us.Nuisance(output_bias=list(bias), state_bias=True))
    assert res.success
    for k in names:
        assert res.params[k] == pytest.approx(truth[k], abs=4 * res.std[k]), k
    for state, value in (("p", trim[1]), ("r", trim[2])):
        key = f"state_bias[{state}]"
        assert res.params[key] == pytest.approx(value, abs=4 * res.std[key]), key
    # the model's pdot, rdot outputs are C x + D u: their biases absorb the state constants
    fitted = res.biases[0]
    assert fitted["a_y"] == pytest.approx(bias["a_y"], abs=0.005)
    assert fitted["pdot"] == pytest.approx(bias["pdot"] + trim[1], abs=0.002)
    assert fitted["rdot"] == pytest.approx(bias["rdot"] + trim[2], abs=0.001)


def test_lateral_turbulence_rms_two_ways_and_against_the_written_spectrum():
    # MIL-F-8785C's Dryden lateral gust has the vertical one's form (one-sided, in
    # time): Phi_v(w) = sigma^2 L/(pi U) (1 + 3 (L w/U)^2)/(1 + (L w/U)^2)^2, written
    # here; the RMS of a_y, r, phi is the integral of |H(i w)|^2 Phi_v over w > 0
    sys = MODEL.statespace(gust=True)
    u, sigma, length = AC.condition.airspeed, 1.5, 533.0
    outputs = ["a_y", "r", "phi"]
    lyap = us.turbulence_rms(sys, sigma, length, outputs=outputs, input="v_gust",
                             method="filter")
    quadrature = us.turbulence_rms(sys, sigma, length, outputs=outputs, input="v_gust",
                                   method="quadrature")
    col = sys.input_labels.index("v_gust")
    a, b = np.asarray(sys.A), np.asarray(sys.B)[:, col]
    for k in outputs:
        row = sys.output_labels.index(k)
        c, d = np.asarray(sys.C)[row], np.asarray(sys.D)[row, col]

        def power(w, c=c, d=d):
            h = c @ np.linalg.solve(1j * w * np.eye(4) - a, b) + d
            x = length * w / u
            return abs(h) ** 2 * sigma**2 * length / (np.pi * u) * (1 + 3 * x**2) / (1 + x**2) ** 2

        edges = [0.0, 0.01, 0.1, 1.0, 2.0, 3.0, 10.0, 100.0, np.inf]
        var = sum(quad(power, lo, hi, limit=200)[0] for lo, hi in zip(edges, edges[1:]))
        assert lyap.rms[k] == pytest.approx(np.sqrt(var), rel=1e-6), k
        assert quadrature.rms[k] == pytest.approx(lyap.rms[k], rel=1e-8), k


def test_six_dof_model_is_the_two_blocks_side_by_side():
    # the small-perturbation equations about level flight separate (Etkin & Reid
    # 1996, Ch. 4): the joined model's A is block diagonal with each model's own
    lon = us.LongitudinalModel(AC, "unsteady").statespace(gust=True)
    lat = MODEL.statespace(gust=True)
    sys = us.six_dof_model(AC, "unsteady", gust=True)
    n = lon.nstates
    a = np.asarray(sys.A)
    # (interconnect adds its zero feedback term: equal to rounding)
    assert np.allclose(a[:n, :n], lon.A, rtol=1e-12, atol=1e-12)
    assert np.allclose(a[n:, n:], lat.A, rtol=1e-12, atol=1e-12)
    assert not a[:n, n:].any() and not a[n:, :n].any()
    assert sys.input_labels == [*lon.input_labels, *lat.input_labels]
    assert sys.output_labels == [*lon.output_labels, *lat.output_labels]
    b = np.asarray(sys.B)
    assert not b[n:, :2].any() and not b[:n, 2:].any()  # elevator, w_gust: longitudinal only
    assert sys.state_labels[n:][0].endswith("_beta")


def test_six_dof_model_refuses_an_alpha_dot_lateral_block_naming_lateral():
    # checked before the lateral model is built, so the message names lateral
    # (LateralModel's own refusal would name aerodynamics)
    with pytest.raises(ValueError, match="^lateral 'quasisteady_alpha_dot' has the alpha-dot lag"):
        us.six_dof_model(AC, "quasisteady", lateral="quasisteady_alpha_dot")


def _yaw_damper_roots(gain, tau):
    """Closed-loop roots of rudder = gain * washout(r), the loop joined by signal names."""
    lat = MODEL.statespace(outputs=["beta", "p", "r", "phi"])
    if tau is None:  # no washout: rudder = gain r
        law = control.ss([], [], [], [[gain]], inputs=["r"], outputs=["rudder"], name="damper")
        parts = [lat, law]
    else:  # tau s/(tau s + 1) = 1 - 1/(tau s + 1)
        washout = control.ss([[-1 / tau]], [[1 / tau]], [[-1.0]], [[1.0]], inputs=["r"],
                             outputs=["r_washout"], states=["washout"], name="washout")
        law = control.ss([], [], [], [[gain]], inputs=["r_washout"], outputs=["rudder"],
                         name="damper")
        parts = [lat, washout, law]
    loop = control.interconnect(parts, inplist=["aileron"], inputs=["aileron"],
                                outlist=["beta", "p", "r", "phi"],
                                outputs=["beta", "p", "r", "phi"])
    return np.sort_complex(np.linalg.eigvals(loop.A))


def test_yaw_damper_with_washout_damps_the_dutch_roll_and_keeps_the_spiral():
    # a washed-out yaw damper, rudder = K tau s/(tau s + 1) r (positive rudder yaws
    # the nose left, so K > 0 opposes r), closed by signal names; the reference is
    # the augmented matrix written here: x_w' = (r - x_w)/tau, rudder = K (r - x_w)
    gain, tau = 0.5, 1.0
    a = np.asarray(MODEL.statespace().A)
    b_r = np.asarray(MODEL.statespace().B)[:, 1]
    e_r = np.array([0.0, 0.0, 1.0, 0.0])
    augmented = np.block([[a + gain * np.outer(b_r, e_r), -gain * b_r[:, None]],
                          [e_r[None, :] / tau, -np.ones((1, 1)) / tau]])
    roots = _yaw_damper_roots(gain, tau)
    assert np.allclose(roots, np.sort_complex(np.linalg.eigvals(augmented)), rtol=1e-10)
    dutch = max(roots, key=lambda z: z.imag)
    open_loop = MODEL.modes()
    assert -dutch.real / abs(dutch) > 0.5 > open_loop["Dutch roll"].damping_ratio  # 0.20 -> 0.56
    spiral = max(roots.real)
    assert spiral == pytest.approx(open_loop["spiral"].eigenvalue.real, rel=0.15)
    # without the washout the damper also opposes the steady turn: the spiral moves more
    plain = max(_yaw_damper_roots(gain, None).real)
    assert abs(plain - open_loop["spiral"].eigenvalue.real) > \
        2 * abs(spiral - open_loop["spiral"].eigenvalue.real)


def test_the_model_is_shown_by_its_names_and_accepts_each_of_its_parameter_names():
    assert repr(MODEL) == f"LateralModel({AC.name!r}, 'quasisteady')"
    assert MODEL.parameter_names == LATERAL_PARAMETERS
    assert list(MODEL.values()) == list(LATERAL_PARAMETERS)  # the default: every name
    assert list(MODEL.values(MODEL.parameter_names[::-1])) == list(LATERAL_PARAMETERS[::-1])


def test_the_analyses_build_a_lateral_model_with_its_gust_inputs_when_asked_for_one():
    # frequency_response_data(LateralModel, ..., "v_gust") was refused ("built without
    # gust=True") where a LongitudinalModel builds its gust model for "w_gust". Reference:
    # C (j omega I - A)^-1 B + D of the gust-built state space, by numpy.
    sys = MODEL.statespace(gust=True)
    omega = np.array([0.3, 1.0, 3.0])
    i, j = sys.output_labels.index("r"), sys.input_labels.index("v_gust")
    ref = [(sys.C[i] @ np.linalg.solve(1j * w * np.eye(sys.nstates) - sys.A, sys.B[:, j])
            + sys.D[i, j]) for w in omega]
    got = us.frequency_response_data(MODEL, "r", "v_gust", omega)
    np.testing.assert_allclose(np.ravel(got.complex), ref, rtol=1e-12)
    t = np.linspace(0.0, 2.0, 5)
    impulse = us.impulse_response_data(MODEL, "r", "v_gust", t)
    # the exact impulse (no feedthrough from the gust to r): C e^{A t} B
    expected = [sys.C[i] @ scipy.linalg.expm(sys.A * tk) @ sys.B[:, j] for tk in t]
    np.testing.assert_allclose(impulse.outputs, expected, rtol=1e-9, atol=1e-12)


def test_the_roll_yaw_structure_refuses_the_inputs_it_lacks_by_name():
    # its sideslip is a measured input: no gust, no heading (one check for the model and its
    # builder, which name what they were given)
    with pytest.raises(ValueError, match=r"give gust=False, heading=False, rotary_gust=False$"):
        MODEL.statespace(structure="roll_yaw", heading=True)
    with pytest.raises(ValueError, match=r"has neither gust nor heading .* give gust=False$"):
        MODEL.builder(structure="roll_yaw", gust=True)
    assert MODEL.builder(structure="roll_yaw")({}).input_labels == ["aileron", "rudder", "beta"]
