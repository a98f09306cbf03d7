"""The nonlinear longitudinal aircraft against the linear models and closed forms.

References:
- the package's quasi-steady complete small-perturbation model
  (``LongitudinalModel(aircraft, "quasisteady")``, Eq. 18-28 with the
  phugoid terms of Nelson 1998 Ch. 3-4 / Etkin & Reid 1996 Ch. 4), against the
  nonlinear model's Jacobians at trim by the complex step (Squire & Trapp,
  SIAM Review 40, 1998: exact to rounding, no difference step);
- level flight written out here from Eqs. 1-8 (lift and thrust balance
  weight, thrust balances drag, no moment);
- for small inputs, the linear model's response (control.forced_response)
  against the nonlinear one's (control.input_output_response, scipy's
  adaptive integrator): their difference is of second order in the input.
"""

import pickle

import control
import numpy as np
import pytest

import unsteady_ss as us

OUTPUTS = ["u", "alpha", "q", "theta", "a_x", "a_z", "n_z"]


def trimmed(aircraft):
    """The aircraft with its trim lift coefficient exactly m g/(q S) (module notes)."""
    return aircraft.replace(lift_coefficient=aircraft.trim_lift_coefficient)


def jacobians(sys, x0, u0, h=1e-30):
    """A, B, C, D of an nlsys at (x0, u0) by the complex step."""
    def jac(f, which):
        base = [np.array(x0, complex), np.array(u0, complex)]
        cols = []
        for i in range(base[which].size):
            z = [v.copy() for v in base]
            z[which][i] += 1j * h
            cols.append(f(0.0, z[0], z[1], sys.params).imag / h)
        return np.column_stack(cols)
    return (jac(sys.updfcn, 0), jac(sys.updfcn, 1), jac(sys.outfcn, 0), jac(sys.outfcn, 1))


@pytest.mark.parametrize("changes", [
    {},
    {"cx_u": -0.02, "cz_u": -0.05, "cm_u": 0.01, "thrust_speed_exponent": -1.0},
])
def test_linearisation_at_trim_is_the_quasisteady_model(changes):
    ac = trimmed(us.navion("complete")).replace(**changes) if changes else trimmed(
        us.navion("complete"))
    builder = us.NonlinearLongitudinalBuilder(ac, {"CL_alpha2": -3.0, "Cm_alpha2": -1.5,
                                                   "CD_alpha2": 1.2, "CD_de2": 0.4})
    trim = builder.trim()
    a, b, c, d = jacobians(builder({}), trim.state, [trim.elevator, trim.thrust])
    linear = us.LongitudinalModel(ac, "quasisteady").statespace(OUTPUTS)
    for mine, theirs in ((a, linear.A), (b[:, :1], linear.B), (c, linear.C),
                         (d[:, :1], linear.D)):
        theirs = np.asarray(theirs)
        assert np.max(np.abs(mine - theirs) / np.maximum(np.abs(theirs), 1.0)) < 1e-8
    mass = ac.airframe.mass  # the thrust column: V' and a_x gain 1/m, nothing else
    np.testing.assert_allclose(b[:, 1], [1 / mass, 0, 0, 0], atol=1e-15)
    np.testing.assert_allclose(d[:, 1], [0, 0, 0, 0, 1 / mass, 0, 0], atol=1e-15)


def test_trim_balances_the_forces_at_another_airspeed():
    # reference: level flight from Eqs. 5-8 written out here
    ac = us.navion("complete")
    coefficients = {"CL_alpha2": -3.0, "Cm_alpha2": -1.5, "CD_alpha2": 1.2}
    builder = us.NonlinearLongitudinalBuilder(ac, coefficients)
    trim = builder.trim(airspeed=42.0)
    k = dict(builder.coefficients)
    alpha, de, v = trim.alpha, trim.elevator, 42.0
    dv = v / ac.condition.airspeed - 1.0
    cl = k["CL0"] + k["CL_alpha"] * alpha - 3.0 * alpha**2 + k["CL_de"] * de + k["CL_u"] * dv
    cd = k["CD0"] + k["CD_alpha"] * alpha + 1.2 * alpha**2 + k["CD_u"] * dv
    cm = k["Cm_alpha"] * alpha - 1.5 * alpha**2 + k["Cm_de"] * de + k["Cm_u"] * dv
    force = 0.5 * ac.condition.density * v**2 * ac.airframe.wing_area
    weight = ac.airframe.mass * ac.condition.gravity
    assert force * cl + trim.thrust * np.sin(alpha) == pytest.approx(weight, rel=1e-12)
    assert trim.thrust * np.cos(alpha) == pytest.approx(force * cd, rel=1e-12)
    assert abs(cm) < 1e-12
    assert trim.alpha > 0.05 and trim.residual < us.aircraft._nonlinear_longitudinal.TRIM_TOLERANCE
    assert us.NonlinearTrim.from_dict(trim.to_dict()) == trim


def test_an_airspeed_without_a_level_flight_found_is_refused():
    # at 1 mm/s (dynamic pressure 6e-7 Pa) the solver, started at alpha = 0 and
    # the drag, is left with a residual of the weight's order, far above TRIM_TOLERANCE
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"))
    with pytest.raises(ValueError, match=r"airspeed: no level flight found at 0\.001 m/s \(a "
                                         r"residual of [0-9.e+]+ left"):
        builder.trim(airspeed=1e-3)


@pytest.mark.parametrize("airspeed", [1.0, 5.0])
def test_a_trim_beyond_90_degrees_is_refused(airspeed):
    # The polynomials of Eqs. 6-8 have a root far below the Navion's speeds: at 1 and
    # 5 m/s alpha = 249 and 11.9 rad (the residual below TRIM_TOLERANCE). Eqs. 1-3
    # are 2 pi-periodic in alpha (theta = alpha in level flight), so alpha = 249 rad is an
    # aircraft at 237 deg; before, each was returned as a trim. The model's own speed trims.
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"))
    with pytest.raises(ValueError, match=r"airspeed: no level flight found at [0-9.]+ m/s "
                                         r"with alpha and the elevator within 90 deg"):
        builder.trim(airspeed=airspeed)
    assert abs(builder.trim(airspeed=30.0).alpha) < np.pi / 2


def _difference(amplitude):
    """Max |nonlinear - linear| of alpha, q and n_z for an elevator doublet of `amplitude`."""
    ac = trimmed(us.navion("complete"))
    builder = us.NonlinearLongitudinalBuilder(ac, {"CL_alpha2": -3.0, "Cm_alpha2": -1.5})
    trim = builder.trim()
    t = np.arange(0.0, 10.0, 0.02)
    de = amplitude * (((t > 1) & (t <= 2)).astype(float) - ((t > 2) & (t <= 3)))
    nonlinear = control.input_output_response(
        builder({}), t, [de + trim.elevator, np.full(t.size, trim.thrust)], trim.state,
        solve_ivp_kwargs={"rtol": 1e-11, "atol": 1e-13, "max_step": 0.01}).outputs
    linear = control.forced_response(us.LongitudinalModel(ac, "quasisteady").statespace(
        ["alpha", "q", "n_z"]), t, de).outputs
    rows = [1, 2, 6]  # alpha, q, n_z of the nonlinear outputs
    trim_rows = np.array([trim.alpha, 0.0, 1.0])[:, None]
    return np.max(np.abs(nonlinear[rows] - trim_rows - linear), axis=1), np.max(
        np.abs(linear), axis=1)


def test_small_input_response_matches_the_linear_model_to_second_order():
    small, response = _difference(1e-3)
    double, _ = _difference(2e-3)
    assert np.all(small < 0.01 * response)  # 1 % of the response at 1 mrad
    ratio = double / small  # second order: four times the error at twice the input
    assert np.all((ratio > 3.5) & (ratio < 4.5)), ratio
    assert np.all(small / 1e-3**2 < 10.0 * response / 1e-3)  # error/amplitude^2 bounded


def test_builder_checks_and_pickles():
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"), names=["Cm_q", "CD0"])
    with pytest.raises(ValueError, match="unknown parameters"):
        builder({"CL_alpha": 4.0})
    with pytest.raises(ValueError, match="Cm_q"):
        builder({"Cm_q": float("nan")})
    with pytest.raises(ValueError, match="coefficients"):
        us.NonlinearLongitudinalBuilder(us.navion("complete"), {"CL_beta": 1.0})
    with pytest.raises(TypeError, match="aircraft"):
        us.NonlinearLongitudinalBuilder("navion")
    copy = pickle.loads(pickle.dumps(builder))
    x, u = [50.0, 0.1, 0.2, 0.05], [0.01, 1500.0]
    np.testing.assert_array_equal(copy({"Cm_q": -12.0}).dynamics(0.0, x, u),
                                  builder({"Cm_q": -12.0}).dynamics(0.0, x, u))
    assert builder.values() == {"Cm_q": -9.96, "CD0": 0.05}


def test_gust_input_at_trim_is_the_linear_models_gust_input():
    # reference: the quasi-steady linear model's w_gust column (statespace(gust=True)) on
    # the rigid-body states and the outputs, and its steady gain (a steady updraft: alpha
    # -> -w/U, u, q, theta, n_z -> 0; its tail penetration delay has unit gain), against the
    # nonlinear model's Jacobians at trim by the complex step
    ac = trimmed(us.navion("complete"))
    builder = us.NonlinearLongitudinalBuilder(ac, {"CL_alpha2": -3.0, "Cm_alpha2": -1.5,
                                                   "CD_alpha2": 1.2}, gust=True)
    trim = builder.trim()
    sys = builder({})
    assert sys.input_labels == ["elevator", "thrust", "w_gust"]
    a, b, c, d = jacobians(sys, trim.state, [trim.elevator, trim.thrust, 0.0])
    linear = us.LongitudinalModel(ac, "quasisteady").statespace(OUTPUTS, gust=True)
    column = list(linear.input_labels).index("w_gust")
    for mine, theirs in ((b[:, 2], np.asarray(linear.B)[:4, column]),
                         (d[:, 2], np.asarray(linear.D)[:, column])):
        assert np.max(np.abs(mine - theirs) / np.maximum(np.abs(theirs), 1.0)) < 1e-8
    steady = -c @ np.linalg.solve(a, b[:, 2]) + d[:, 2]
    theirs = np.asarray(linear.dcgain())[:, column]
    assert np.max(np.abs(steady - theirs)) < 1e-8 * np.max(np.abs(theirs))
    assert steady[1] == pytest.approx(-1.0 / ac.condition.airspeed, rel=1e-10)
    # still air: the gust input at 0 leaves the model as it was, to the bit
    still = us.NonlinearLongitudinalBuilder(ac, {"CL_alpha2": -3.0, "Cm_alpha2": -1.5,
                                                 "CD_alpha2": 1.2})({})
    x = np.array(trim.state) + [1.0, 0.05, 0.02, -0.03]
    u = [trim.elevator + 0.01, trim.thrust]
    assert np.array_equal(sys.dynamics(0.0, x, [*u, 0.0]), still.dynamics(0.0, x, u))
    assert np.array_equal(sys.output(0.0, x, [*u, 0.0]), still.output(0.0, x, u))
