"""lateral_modes_table: the lateral modes of a model, a state space and a closed loop.

References: numpy's eigenvalues of the loop's own state matrix (the
quasi-steady lateral quartic of the complete Navion has one oscillatory
pair, so the loop's one complex pair is its Dutch roll); python-control's
frequency response of the lateral model's state space.
"""

import control
import numpy as np
import pytest

import unsteady_ss as us

AC = us.navion("complete")
MODEL = us.LateralModel(AC)
U, SPAN = AC.condition.airspeed, AC.airframe.wing_span


def _yaw_damper(gain, washout=None):
    plant = MODEL.statespace(outputs=["r"])
    if washout is None:
        law = control.ss([], [], [], [[gain]], inputs=["r"], outputs=["rudder"], name="damper")
    else:  # rudder = gain * tau s / (tau s + 1) r
        law = control.ss([[-1.0 / washout]], [[1.0]], [[-gain / washout]], [[gain]],
                         inputs=["r"], outputs=["rudder"], states=["washout"], name="damper")
    return control.interconnect([plant, law], inplist=["aileron"], outlist=["r"],
                                inputs=["aileron"], outputs=["r"])


@pytest.mark.parametrize("gain", [0.2, -0.2])
def test_the_modes_of_a_yaw_damper_loop_against_its_eigenvalues(gain):
    loop = _yaw_damper(gain)
    table = us.lateral_modes_table(loop, airspeed=U, span=SPAN)
    assert table.names() == ["spiral", "Dutch roll", "roll subsidence"]
    eig = np.linalg.eigvals(loop.A)
    pair = eig[eig.imag > 0]
    assert pair.size == 1  # the one oscillation: the Dutch roll
    dutch = table["Dutch roll"]
    assert dutch.eigenvalue == pytest.approx(complex(pair[0]), rel=1e-12)
    assert dutch.damping_ratio == pytest.approx(-pair[0].real / abs(pair[0]), rel=1e-12)
    # the sign: C_n,dr < 0, so rudder = +k r damps the Dutch roll (measured 0.389 and
    # 0.016 against the open loop's 0.203)
    open_loop = MODEL.modes()["Dutch roll"].damping_ratio
    assert (dutch.damping_ratio > open_loop) == (gain > 0)
    # the model itself, and its own state space, name the same modes
    assert us.lateral_modes_table(MODEL) == MODEL.modes()
    assert us.lateral_modes_table(MODEL.statespace(), span=SPAN) == MODEL.modes()


def test_a_loops_own_states_are_named_lags():
    table = us.lateral_modes_table(_yaw_damper(0.2, washout=1.0), airspeed=U, span=SPAN)
    assert sorted(table.names()) == sorted(["spiral", "Dutch roll", "roll subsidence",
                                            "aerodynamic lag"])
    lag = table["aerodynamic lag"]
    assert lag.rigid_body_share < 0.5 and lag.eigenvalue.imag == 0.0


def test_the_longitudinal_and_lateral_tables_refuse_each_others_states():
    six = us.six_dof_model(AC, "quasisteady")
    with pytest.raises(ValueError, match=r"sys holds the lateral-directional states \['beta', "
                                         r"'p', 'r', 'phi'\] besides the longitudinal ones \(a "
                                         r"six-DOF model\): modes_table names the longitudinal"):
        us.modes_table(six, airspeed=U, chord=AC.airframe.wing_chord)
    with pytest.raises(ValueError, match="modes_table names the longitudinal modes only; "
                                         "lateral_modes_table names the lateral ones"):
        us.modes_table(_yaw_damper(0.2), airspeed=U, chord=AC.airframe.wing_chord)
    with pytest.raises(ValueError, match=r"a six-DOF\s+model\): name each part's modes"):
        us.lateral_modes_table(six, airspeed=U, span=SPAN)
    with pytest.raises(ValueError, match=r"sys must have the states \['beta', 'p', 'r', 'phi'\]"):
        us.lateral_modes_table(us.longitudinal_model(AC, "quasisteady"), span=SPAN)
    with pytest.raises(ValueError, match="span must be given"):
        us.lateral_modes_table(_yaw_damper(0.2), airspeed=U)
    with pytest.raises(TypeError, match="a LateralModel brings its airspeed and span"):
        us.lateral_modes_table(MODEL, span=SPAN)


def test_the_analyses_take_a_lateral_model():
    # Regression: frequency_response_data(LateralModel(...), ...) was a TypeError
    omega = np.geomspace(0.1, 10.0, 7)
    got = us.frequency_response_data(MODEL, "r", "rudder", omega)
    sys = MODEL.statespace()
    ref = control.frequency_response(sys[sys.output_labels.index("r"),
                                         sys.input_labels.index("rudder")], omega)
    np.testing.assert_allclose(np.asarray(got.complex).ravel(), np.asarray(ref.complex).ravel(),
                               rtol=1e-12)



def test_an_overdamped_dutch_roll_leaves_one_roll_subsidence_the_fastest():
    # A reviewer's finding: at gain 1.0 the Dutch roll splits into two real roots, and all
    # three real modes but the spiral were named "roll subsidence" (the lookup gave the
    # slowest, 1.13 rad/s). Reference: numpy's eigenvalues of the loop (all real here).
    loop = _yaw_damper(1.0)
    table = us.lateral_modes_table(loop, airspeed=U, span=SPAN)
    eig = np.sort(np.abs(np.linalg.eigvals(loop.A)))
    assert np.all(np.abs(np.linalg.eigvals(loop.A).imag) < 1e-12)
    assert table.names() == ["spiral", "rigid-body", "rigid-body", "roll subsidence"]
    assert table["roll subsidence"].natural_frequency == pytest.approx(eig[-1], rel=1e-12)
    assert table["spiral"].natural_frequency == pytest.approx(eig[0], rel=1e-12)
    with pytest.raises(KeyError):
        table["Dutch roll"]
    # a washout loop (gain 0.5, 1 s): its washout mode is no roll subsidence either
    washed = us.lateral_modes_table(_yaw_damper(0.5, washout=1.0), airspeed=U, span=SPAN)
    assert washed.names().count("roll subsidence") == 1
    assert washed["roll subsidence"].natural_frequency > 8.0


def _with_actuator(gain, bandwidth=20.0):
    """The yaw damper ``rudder = gain r`` through a first-order actuator ``w/(s + w)``."""
    plant = MODEL.statespace(outputs=["r"])
    law = control.ss([], [], [], [[gain]], inputs=["r"], outputs=["command"], name="damper")
    actuator = control.ss([[-bandwidth]], [[bandwidth]], [[1.0]], [[0.0]], inputs=["command"],
                          outputs=["rudder"], states=["deflection"], name="actuator")
    return control.interconnect([plant, law, actuator], inplist=["aileron"], outlist=["r"],
                                inputs=["aileron"], outputs=["r"])


def _numpy_modes(sys):
    """Reference: numpy's eigen-analysis of the loop, written out here.

    Per upper-half-plane eigenvalue: the scaled eigenvector's share in beta, p b/2U,
    r b/2U, phi (2-norm), its beta-r share, and the participation (|w_ik v_ki|, W = V^-1)
    of the four states; rigid-body when the participation is > 1/2 and the share > 1/10
    (the documented rule, the constants' values written again).
    """
    labels = list(sys.state_labels)
    index = [next(k for k, lab in enumerate(labels) if lab.endswith("_" + s) or lab == s)
             for s in ("beta", "p", "r", "phi")]
    values, vectors = np.linalg.eig(np.asarray(sys.A))
    scale = np.ones(len(values))
    scale[index[1]] = scale[index[2]] = SPAN / (2.0 * U)
    part = np.abs(np.linalg.inv(vectors).T * vectors)
    rows = []
    for k, lam in enumerate(values):
        if lam.imag < -1e-9:
            continue
        v = np.abs(vectors[:, k] * scale) ** 2
        v /= v.sum()
        taking = part[index, k].sum() / part[:, k].sum()
        rigid = len(values) == 4 or (taking > 0.5 and v[index].sum() > 0.1)
        rows.append((lam, v[index].sum(), v[index[0]] + v[index[2]], rigid))
    return rows


def _check_dutch_roll(table, rows):
    """The table's Dutch roll is the rigid-body pair of most beta-r share, or absent."""
    pairs = [r for r in rows if r[3] and r[0].imag > 1e-9]
    if not pairs:
        assert "Dutch roll" not in table.names()
        return None
    lam, share, _, _ = max(pairs, key=lambda r: r[2])
    assert table["Dutch roll"].eigenvalue == pytest.approx(complex(lam), rel=1e-10)
    assert table["Dutch roll"].rigid_body_share == pytest.approx(share, rel=1e-10)
    return lam


@pytest.mark.parametrize("case", ["open", "damper", 0.5, 1.0, 2.0, 100.0])
def test_rigid_body_names_need_the_rigid_body_in_the_mode(case):
    # A review's finding: with a 20 rad/s rudder actuator at gain 1, a 7.83 rad/s pair with
    # a rigid-body share of 0.049 (participation 0.70: yaw rate and actuator) was named
    # "Dutch roll", the loop's own states tested by participation only and the first pair
    # always the Dutch roll. Reference: _numpy_modes, numpy's eigenvectors of each loop.
    sys = {"open": MODEL.statespace(), "damper": _yaw_damper(0.2)}.get(case)
    sys = _with_actuator(case) if sys is None else sys
    table = us.lateral_modes_table(sys, airspeed=U, span=SPAN)
    rows = _numpy_modes(sys)
    assert len(table) == len(rows)
    for lam, share, _, rigid in rows:
        mode = min(table, key=lambda m: abs(m.eigenvalue - lam))
        assert mode.eigenvalue == pytest.approx(complex(lam), rel=1e-10)
        assert mode.rigid_body_share == pytest.approx(share, rel=1e-10)
        assert (mode.name != "aerodynamic lag") == rigid, (case, lam, share, mode.name)
    dutch = _check_dutch_roll(table, rows)
    if case in ("open", "damper", 0.5):  # the Dutch roll of the root locus: 2.4 to 2.6 rad/s
        assert 2.3 < abs(dutch) < 2.7
    if case == 1.0:  # the reviewer's pair, now a loop's mode; the Dutch roll overdamped
        loop_pair = [m for m in table if m.eigenvalue.imag > 0]
        assert len(loop_pair) == 1 and loop_pair[0].name == "aerodynamic lag"
        assert loop_pair[0].natural_frequency == pytest.approx(7.83, abs=0.01)
        assert loop_pair[0].rigid_body_share < 0.06
    if case in (2.0, 100.0):  # yaw rate and actuator: a fast pair, the airplane still
        fast = max(table, key=lambda m: m.natural_frequency)
        assert fast.name == "aerodynamic lag" and fast.rigid_body_share < 0.01
        assert table.names().count("Dutch roll") == 1


def test_the_unsteady_dutch_roll_survives_its_lag_states():
    # The fin's lag and the sidewash delay's Pade states hold most of the Dutch roll's
    # eigenvector (share 0.35) but not its participation (0.98): it stays the Dutch roll.
    # Reference: the quasi-steady Dutch roll, which the fin's lags move by 2 % (0.051 of
    # 2.40 rad/s).
    unsteady = us.LateralModel(AC, "unsteady").modes()
    dutch = unsteady["Dutch roll"]
    assert 0.1 < dutch.rigid_body_share < 0.5
    assert dutch.eigenvalue == pytest.approx(MODEL.modes()["Dutch roll"].eigenvalue, rel=5e-2)
    assert unsteady.names().count("Dutch roll") == 1
