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
