"""Accelerometer outputs a_x, a_z, n_z of the longitudinal models (issue 11, item 1)."""

import control
import numpy as np
import pytest
from scipy.linalg import expm

import unsteady_ss as us


@pytest.fixture(scope="module", params=["unsteady", "quasisteady"])
def model(request, navion_aircraft, navion_fits):
    fits = navion_fits if request.param == "unsteady" else None
    return navion_aircraft, us.longitudinal_model(navion_aircraft, request.param, fits=fits)


def _index(sys, name):
    return sys.output_labels.index(name)


def test_accelerations_follow_from_the_models_own_state_derivatives(model):
    # Reference: Eq. 18-19 with the model's own x' = A x + B u at random states
    # and inputs: a_x = u' + g theta, a_z = U (alpha' - q), n_z = -a_z / g.
    ac, sys = model
    rng = np.random.default_rng(3)
    for _ in range(5):
        x = rng.normal(size=sys.nstates) * 0.01
        u = rng.normal(size=1) * 0.01
        xdot = sys.A @ x + sys.B @ u
        y = sys.C @ x + sys.D @ u
        i = {k: sys.state_labels.index(k) for k in ("u", "alpha", "q", "theta")}
        scale = max(abs(y[_index(sys, "a_z")]), 1e-12)
        assert y[_index(sys, "a_x")] == pytest.approx(xdot[i["u"]] + ac.condition.gravity * x[i["theta"]],
                                                      rel=1e-12, abs=1e-15)
        assert y[_index(sys, "a_z")] == pytest.approx(
            ac.condition.airspeed * (xdot[i["alpha"]] - x[i["q"]]), rel=1e-12, abs=1e-12 * scale)
        assert y[_index(sys, "n_z")] == pytest.approx(-y[_index(sys, "a_z")] / ac.condition.gravity,
                                                      rel=1e-14)


def test_accelerations_match_finite_differences_of_a_simulated_response(model):
    # Reference: central differences of the simulated alpha and u (second
    # order in the sample interval) of a smooth elevator input.
    ac, sys = model
    dt = 0.002
    t = np.arange(0.0, 3.0, dt)
    elevator = np.radians(1.0) * np.sin(2.0 * t) ** 2
    y = us.simulate(sys.A, sys.B, sys.C, sys.D, elevator[:, None], dt)
    alpha, q, u, theta = (y[:, _index(sys, k)] for k in ("alpha", "q", "u", "theta"))
    a_z_fd = ac.condition.airspeed * (np.gradient(alpha, dt) - q)
    a_x_fd = np.gradient(u, dt) + ac.condition.gravity * theta
    inner = slice(5, -5)
    for name, fd in (("a_z", a_z_fd), ("a_x", a_x_fd)):
        got = y[:, _index(sys, name)]
        assert np.max(np.abs(got[inner] - fd[inner])) < 1e-3 * np.max(np.abs(got))


def test_steady_pull_up_load_factor_has_the_documented_sign(navion_aircraft):
    # A nose-up elevator step (negative deflection, C_mde < 0) raises alpha
    # and, in the steady state of the short period, pulls positive n_z.
    sys = us.longitudinal_model(navion_aircraft, "quasisteady")
    dt = 0.01
    t = np.arange(0.0, 2.0, dt)
    y = us.simulate(sys.A, sys.B, sys.C, sys.D, -np.radians(1.0) * np.ones((t.size, 1)), dt)
    assert y[-1, _index(sys, "alpha")] > 0 and y[-1, _index(sys, "n_z")] > 0


def test_an_impulse_response_with_feedthrough_is_refused(navion_aircraft):
    # a_z responds to the elevator at once (D != 0): its impulse response holds a
    # Dirac delta that no sampled response shows.
    sys = us.longitudinal_model(navion_aircraft, "quasisteady")
    t = np.linspace(0.0, 1.0, 11)
    with pytest.raises(ValueError, match="output 'a_z' has a direct feedthrough"):
        us.impulse_response_data(sys, "a_z", "elevator", t)
    q = us.impulse_response_data(sys, "q", "elevator", t).outputs
    # Reference: the exact impulse response C e^{At} B of the q channel.
    i = sys.output_labels.index("q")
    exact = [float((sys.C[i] @ expm(sys.A * tk) @ sys.B)[0]) for tk in t]
    assert np.allclose(q, exact, rtol=1e-8, atol=1e-10)


@pytest.mark.parametrize("aircraft, output", [
    (us.boeing747, "n_z"), (lambda: us.navion("complete"), "n_z"),
    (lambda: us.navion("complete"), "a_z")])
def test_the_gust_impulse_response_of_an_accelerometer_is_given(aircraft, output):
    # The gust models' feedthroughs to n_z and a_z cancel analytically (the gust angle fit
    # starts at 0, the downwash fit at the Ei model's r_g E_i(inf)) and leave ~1e-17 in
    # float, which was refused as a "direct feedthrough" (the 747: D = -7.52e-18).
    model = us.LongitudinalModel(aircraft(), "unsteady")
    t = np.linspace(0.0, 5.0, 51)
    response = model.impulse_response(output, "w_gust", t).outputs
    # Reference: the exact impulse response C e^{At} B of the channel, by scipy's expm.
    sys = model.statespace(gust=True)
    i, j = sys.output_labels.index(output), sys.input_labels.index("w_gust")
    exact = [float(sys.C[i] @ expm(sys.A * tk) @ sys.B[:, j]) for tk in t]
    assert np.allclose(response, exact, rtol=1e-8, atol=1e-10 * np.max(np.abs(exact)))
    # a true feedthrough is still refused: the elevator's to the same output
    with pytest.raises(ValueError, match=f"output '{output}' has a direct feedthrough"):
        model.impulse_response(output, "elevator", t)


@pytest.mark.parametrize("d, refused", [(1e-20, False), (1e-3, True)])
def test_a_feedthrough_is_rounding_only_against_the_channels_gain(d, refused):
    # An undamped oscillator (poles on the imaginary axis, where i omega I - A is singular)
    # with a gain of about 1: D = 1e-20 is rounding, D = 1e-3 a feedthrough. Reference:
    # the impulse response of x'' = -x from x'(0) = 1 is sin t.
    sys = control.ss([[0.0, 1.0], [-1.0, 0.0]], [[0.0], [1.0]], [[1.0, 0.0]], [[d]],
                     inputs=["u"], outputs=["y"], states=["x", "v"])
    t = np.linspace(0.0, 3.0, 31)
    if refused:
        with pytest.raises(ValueError, match="output 'y' has a direct feedthrough"):
            us.impulse_response_data(sys, "y", "u", t)
    else:
        y = us.impulse_response_data(sys, "y", "u", t).outputs
        assert np.allclose(y, np.sin(t), atol=1e-9)
