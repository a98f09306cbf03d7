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
    """Reference: numpy's eigen-analysis of the loop and the documented naming rules, written
    out here apart from the module.

    Per upper-half-plane eigenvalue: the scaled eigenvector's share in the rigid states
    (beta, p b/2U, r b/2U, phi, psi if present; 2-norm), the rigid sub-vector (normalised over
    the rigid states alone, which no realisation of the loop's states changes) and the
    participation (|w_ik v_ki|, W = V^-1, over its sum) of each rigid state. The name:
    rigid when the participation is > 1/2; by its lead (the rigid state of most
    participation): the slowest phi-led real mode the spiral (rigid or not), the rigid
    p-led real the roll subsidence, the rigid pair of most beta with beta > p the Dutch roll,
    the psi-led real the heading, another rigid mode "rigid-body".
    """
    labels = list(sys.state_labels)
    states = [s for s in ("beta", "p", "r", "phi", "psi")
              if any(lab == s or lab.endswith("_" + s) for lab in labels)]
    index = [next(k for k, lab in enumerate(labels) if lab.endswith("_" + s) or lab == s)
             for s in states]
    values, vectors = np.linalg.eig(np.asarray(sys.A))
    scale = np.ones(len(values))
    scale[index[1]] = scale[index[2]] = SPAN / (2.0 * U)
    part = np.abs(np.linalg.inv(vectors).T * vectors)
    part = part / part.sum(axis=0)
    rows = []
    for k, lam in enumerate(values):
        if lam.imag < -1e-9:
            continue
        v = np.abs(vectors[:, k] * scale) ** 2
        taking = dict(zip(states, part[index, k], strict=True))
        rows.append({"lam": lam, "share": v[index].sum() / v.sum(), "real": abs(lam.imag) < 1e-9,
                     "sub": dict(zip(states, np.sqrt(v[index] / v[index].sum()), strict=True)),
                     "part": taking, "rigid": sum(taking.values()) > 0.5,
                     "lead": max(taking, key=taking.get), "name": None})
    for r in rows:
        r["name"] = "rigid-body" if r["rigid"] else "aerodynamic lag"
    phi_led = [r for r in rows if r["real"] and r["lead"] == "phi" and r["part"]["phi"] > 1e-9]
    if phi_led:
        min(phi_led, key=lambda r: abs(r["lam"]))["name"] = "spiral"
    for name, lead in (("roll subsidence", "p"), ("heading", "psi")):
        led = [r for r in rows if r["real"] and r["rigid"] and r["lead"] == lead
               and r["name"] == "rigid-body"]
        if led:
            max(led, key=lambda r: r["part"][lead])["name"] = name
    dutch = [r for r in rows if not r["real"] and r["rigid"] and r["part"]["beta"] > r["part"]["p"]]
    if dutch:
        max(dutch, key=lambda r: r["part"]["beta"])["name"] = "Dutch roll"
    rolls = [r for r in rows if not r["real"] and r["name"] == "rigid-body"
             and r["part"]["p"] + r["part"]["phi"] > r["part"]["beta"] + r["part"]["r"]]
    if rolls:
        max(rolls, key=lambda r: r["part"]["p"] + r["part"]["phi"])["name"] = (
            "roll-spiral oscillation")
    return rows


def _check_against_numpy(sys):
    """The table of `sys` names each of numpy's eigenvalues as :func:`_numpy_modes` does."""
    table = us.lateral_modes_table(sys, airspeed=U, span=SPAN)
    rows = _numpy_modes(sys)
    assert len(table) == len(rows)
    for r in rows:
        mode = min(table, key=lambda m: abs(m.eigenvalue - r["lam"]))
        assert mode.eigenvalue == pytest.approx(complex(r["lam"]), rel=1e-10)
        assert mode.rigid_body_share == pytest.approx(r["share"], rel=1e-10)
        assert mode.name == r["name"], (r["lam"], r["part"], mode.name)
    textbook = [m.name for m in table if m.name not in ("rigid-body", "aerodynamic lag")]
    assert len(textbook) == len(set(textbook))  # no textbook name twice
    return table, rows


def _row(rows, lam, tol=5e-3):
    """The reference row of the eigenvalue near `lam`."""
    found = [r for r in rows if abs(r["lam"] - lam) < tol * max(1.0, abs(lam))]
    assert len(found) == 1, (lam, [r["lam"] for r in rows])
    return found[0]


@pytest.mark.parametrize("case", ["open", "damper", 0.5, 1.0, 2.0, 100.0])
def test_rigid_body_names_need_the_rigid_body_in_the_mode(case):
    # An earlier review's finding: with a 20 rad/s rudder actuator at gain 1, a 7.83 rad/s pair
    # was named "Dutch roll". Reference: _numpy_modes, numpy's eigen-analysis of each loop.
    sys = {"open": MODEL.statespace(), "damper": _yaw_damper(0.2)}.get(case)
    sys = _with_actuator(case) if sys is None else sys
    table, rows = _check_against_numpy(sys)
    if case in ("open", "damper", 0.5):  # the Dutch roll of the root locus: 2.4 to 2.6 rad/s
        assert 2.3 < abs(table["Dutch roll"].eigenvalue) < 2.7
    if case == 1.0:
        # The 7.83 rad/s pair (-7.57 +- 2.01j) is the roll coupled with the yaw-rate loop: r
        # leads its participation (0.49), p (0.16) more than beta (0.05), rigid (0.70): a
        # "rigid-body" mode, no Dutch roll (the Dutch roll is overdamped into -0.29, the
        # phi-led spiral, and -1.007, beta-led) and no real p-led mode, so no roll subsidence.
        pair = _row(rows, -7.568 + 2.009j)
        assert pair["lead"] == "r" and pair["part"]["p"] > pair["part"]["beta"]
        assert table.names() == ["spiral", "rigid-body", "rigid-body", "aerodynamic lag"]
        assert _row(rows, -1.007)["lead"] == "beta"
    if case in (2.0, 100.0):
        # Yaw rate and actuator: a fast pair that they share half and half (0.52 at gain 2,
        # 0.50 at 100), so "rigid-body" or a loop's lag by a hair, never a textbook name; the
        # slow pair, in beta (0.46-0.48) and phi, is the Dutch roll that the loop leaves.
        fast = max(table, key=lambda m: m.natural_frequency)
        assert fast.name in ("rigid-body", "aerodynamic lag")
        assert sum(_row(rows, fast.eigenvalue)["part"].values()) == pytest.approx(0.5, abs=0.03)
        assert table.names().count("Dutch roll") == 1
        assert table["Dutch roll"].natural_frequency < 1.0


def _washed_loop(gain, scale=1.0, washout=True, realised="tf"):
    """A flight-test engineer's loop: rudder_cmd = gain * s/(s + 1) r through 20/(s + 20).

    The washout's state is scaled by `scale` (the same transfer function); the actuator is
    python-control's realisation of 20/(s + 20) (`realised` "tf") or ours, x' = -20 x + 20 u.
    """
    plant = MODEL.statespace(outputs=["r"])
    if realised == "tf":
        act = control.ss(control.tf([20.0], [1.0, 20.0]), inputs="rudder_cmd",
                         outputs="rudder", name="act")
    else:
        act = control.ss([[-20.0]], [[20.0]], [[1.0]], [[0.0]], inputs="rudder_cmd",
                         outputs="rudder", name="act")
    blocks, signal = [plant, act], "r"
    if washout:
        blocks.append(control.ss([[-1.0]], [[1.0 / scale]], [[-scale]], [[1.0]], inputs="r",
                                 outputs="r_wo", name="wo"))
        signal = "r_wo"
    blocks.append(control.ss([], [], [], [[gain]], inputs=signal, outputs="rudder_cmd",
                             name="K"))
    return control.interconnect(blocks, inplist=["aileron"], outlist=["r"], inputs=["aileron"],
                                outputs=["r"])


def test_a_washed_out_yaw_damper_keeps_its_spiral_and_dutch_roll():
    # A lateral flight-test engineer's review (Navion, 20 rad/s actuator, 1 s washout, gain 1):
    # the spiral (-0.007, its rigid sub-vector 0.98 phi) was named "roll subsidence", the
    # -8.88 +- 2.55j pair "roll-spiral oscillation". Reference: _numpy_modes.
    table, rows = _check_against_numpy(_washed_loop(1.0))
    spiral = _row(rows, -0.007, tol=0.2)
    assert spiral["real"] and spiral["sub"]["phi"] > 0.97 and spiral["lead"] == "phi"
    # the pair: roll coupled with the yaw-rate loop (p 0.13 > beta 0.02, r leads): rigid-body
    pair = _row(rows, -8.882 + 2.545j)
    assert pair["lead"] == "r" and pair["part"]["p"] > pair["part"]["beta"] and pair["rigid"]
    assert [(m.name, round(m.eigenvalue.real, 2)) for m in table] == [
        ("spiral", -0.01), ("Dutch roll", -0.55), ("rigid-body", -8.88),
        ("aerodynamic lag", -11.55)]


def test_a_high_gain_washout_leaves_the_spiral_a_spiral():
    # The review at gain 8: the spiral (-0.003, 97 % of its eigenvector in the rigid states)
    # was an "aerodynamic lag": the washout sets its speed and takes 0.65 of its
    # participation. It is still the slowest phi-led real mode, so the spiral.
    table, rows = _check_against_numpy(_washed_loop(8.0))
    spiral = _row(rows, table["spiral"].eigenvalue)
    assert not spiral["rigid"] and spiral["lead"] == "phi" and spiral["sub"]["phi"] > 0.97
    assert table.names() == ["spiral", "Dutch roll", "roll subsidence", "aerodynamic lag"]


def test_without_washout_the_overdamped_dutch_roll_is_no_roll_subsidence():
    # The review at gain 1 without washout (python-control's realisation of the actuator):
    # the -7.57 +- 2.01j pair was the "Dutch roll", the beta-led -1.007 the
    # "roll subsidence". Our realisation of the actuator names them alike.
    table, _ = _check_against_numpy(_washed_loop(1.0, washout=False))
    ours = us.lateral_modes_table(_washed_loop(1.0, washout=False, realised="ours"),
                                  airspeed=U, span=SPAN)
    assert table.names() == ours.names() == ["spiral", "rigid-body", "rigid-body",
                                            "aerodynamic lag"]
    assert "Dutch roll" not in table.names() and "roll subsidence" not in table.names()


@pytest.mark.parametrize("gain", [1.0, 8.0])
def test_the_names_do_not_depend_on_how_the_washout_is_realised(gain):
    # The review: the washout's state scaled by 0.1 (the same transfer function) turned the
    # Dutch roll and others into lags (an eigenvector-share test). Participation is the same
    # in any scaling of the states. Reference: the unscaled loop's table, and _numpy_modes.
    plain = us.lateral_modes_table(_washed_loop(gain), airspeed=U, span=SPAN)
    for scale in (0.1, 10.0):
        table, _ = _check_against_numpy(_washed_loop(gain, scale))
        assert table.names() == plain.names()
        np.testing.assert_allclose([m.eigenvalue for m in table],
                                   [m.eigenvalue for m in plain], rtol=1e-10)


def test_the_heading_state_is_a_rigid_state_and_its_zero_root_the_heading():
    # The review: with heading=True the spiral and psi's zero root were "aerodynamic lag".
    # Reference: _numpy_modes (psi counted rigid) and the four-state model's own modes.
    sys = MODEL.statespace(heading=True)
    table, rows = _check_against_numpy(sys)
    assert table.names() == ["heading", "spiral", "Dutch roll", "roll subsidence"]
    heading = table["heading"]
    assert heading.eigenvalue == 0 and heading.time_constant == float("inf")
    assert _row(rows, 0.0)["part"]["psi"] == pytest.approx(1.0, abs=1e-9)
    for mode in MODEL.modes():
        assert table[mode.name].eigenvalue == pytest.approx(mode.eigenvalue, rel=1e-9)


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
