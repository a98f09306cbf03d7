"""flight_path_reconstruction of the full kinematics against an independent simulation.

The reference record: smooth closed-form body rates p, q, r and specific
forces a_x, a_y, a_z about a level trim (V = 60 m/s, alpha = 0.05) are
sampled; the rigid body is then flown through them by scipy.integrate.odeint
(LSODA, tight tolerance, the inputs linear between samples as the package
assumes) with the attitude as a *quaternion* and gravity rotated into body
axes by its direction-cosine matrix (Stevens, Lewis & Johnson, *Aircraft
Control and Simulation*, 3rd ed., Eqs. 1.8-15 and 1.3-33), written out here,
not the package's Euler-angle rates. The Euler angles are read off the
quaternion, the height from the NED velocity. Sensor errors are then planted
by hand.
"""

import functools

import numpy as np
import pytest
import scipy.integrate

import unsteady_ss as us
from unsteady_ss.identification import _gauss_newton as gauss_newton
from unsteady_ss.identification import _reconstruction as recon

G = 9.80665
V0, ALPHA0 = 60.0, 0.05
TAU_P = 0.03  # [s] the planted delay of the roll gyro
TRUTH = {"bias[a_y]": 0.05, "bias[a_z]": 0.1, "bias[p]": 0.003, "bias[r]": -0.002,
         "scale[alpha]": 0.04, "scale[beta]": -0.03, "delay[p]": TAU_P}
ERRORS = {"biases": ("a_x", "a_y", "a_z", "p", "q", "r"),
          "scale_factors": ("alpha", "beta"), "delays": ("p",)}
NOISE = {"V": 0.2, "alpha": np.radians(0.1), "beta": np.radians(0.1), "phi": np.radians(0.1),
         "theta": np.radians(0.1), "psi": np.radians(0.1), "h": 0.5}


def rates(t):
    """Closed-form body rates [rad/s] and their derivatives."""
    w = np.array([1.7, 1.3, 0.6])
    a = np.array([0.15, 0.04, 0.06])
    value = a[:, None] * np.sin(w[:, None] * t)
    value[2] += 0.02
    return value, a[:, None] * w[:, None] * np.cos(w[:, None] * t)


def forces(t):
    """Closed-form specific forces [m/s^2] about the trim readings."""
    return np.array([G * np.sin(ALPHA0) + 0.3 * np.sin(0.7 * t),
                     0.5 * np.sin(1.1 * t),
                     -G * np.cos(ALPHA0) + 1.0 * np.sin(0.9 * t)])


def dcm(quat):
    """Body-to-NED direction-cosine matrix of a unit quaternion (scalar first)."""
    q0, q1, q2, q3 = quat
    return np.array([
        [q0**2 + q1**2 - q2**2 - q3**2, 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)],
        [2 * (q1 * q2 + q0 * q3), q0**2 - q1**2 + q2**2 - q3**2, 2 * (q2 * q3 - q0 * q1)],
        [2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), q0**2 - q1**2 - q2**2 + q3**2]])


@functools.lru_cache(maxsize=None)
def clean_record(duration=6.0, dt=0.02):
    """The sampled true inputs and the true states (u, v, w, phi, theta, psi, h)."""
    t = np.arange(0.0, duration, dt)
    omega, _ = rates(t)
    acc = forces(t)

    def derivative(x, time):
        vel, quat = x[:3], x[3:7]
        p, q, r = (np.interp(time, t, s) for s in omega)
        a = np.array([np.interp(time, t, s) for s in acc])
        c = dcm(quat / np.linalg.norm(quat))
        gravity = c.T @ np.array([0.0, 0.0, G])
        vdot = a + gravity - np.cross([p, q, r], vel)
        omat = 0.5 * np.array([[0, -p, -q, -r], [p, 0, r, -q], [q, -r, 0, p], [r, q, -p, 0]])
        hdot = -(c @ vel)[2]
        return np.concatenate([vdot, omat @ quat, [hdot]])

    x0 = np.concatenate([[V0 * np.cos(ALPHA0), 0.0, V0 * np.sin(ALPHA0)],
                         [np.cos(ALPHA0 / 2), 0.0, np.sin(ALPHA0 / 2), 0.0], [1000.0]])
    x = scipy.integrate.odeint(derivative, x0, t, tcrit=t, rtol=1e-12, atol=1e-12)
    u, v, w = x[:, :3].T
    q0, q1, q2, q3 = (x[:, 3:7] / np.linalg.norm(x[:, 3:7], axis=1)[:, None]).T
    phi = np.arctan2(2 * (q0 * q1 + q2 * q3), 1 - 2 * (q1**2 + q2**2))
    theta = np.arcsin(2 * (q0 * q2 - q1 * q3))
    psi = np.arctan2(2 * (q0 * q3 + q1 * q2), 1 - 2 * (q2**2 + q3**2))
    return t, omega, acc, (u, v, w, phi, theta, psi, x[:, 7])


def true_outputs(states):
    u, v, w, phi, theta, psi, h = states
    speed = np.sqrt(u**2 + v**2 + w**2)
    return {"V": speed, "alpha": np.arctan2(w, u), "beta": np.arcsin(v / speed),
            "phi": phi, "theta": theta, "psi": psi, "h": h}


def measured(seed=None, duration=6.0, dt=0.02, errors=TRUTH, channels=tuple(NOISE)):
    """The record with the planted errors and, for a seed, white noise.

    Noise-free records measure no heading or height by default: those
    channels would fit to rounding (1e-19) and, weighted by its inverse,
    swamp the information matrix.
    """
    t, omega, acc, states = clean_record(duration, dt)
    true = true_outputs(states)
    rng = np.random.default_rng(seed)
    e = {k: errors.get(k, 0.0) for k in TRUTH}
    p_late, _ = rates(t - e["delay[p]"])  # the roll gyro's reading of t - tau (closed form)
    inputs = {"a_x": acc[0], "a_y": acc[1] + e["bias[a_y]"], "a_z": acc[2] + e["bias[a_z]"],
              "p": p_late[0] + e["bias[p]"], "q": omega[1], "r": omega[2] + e["bias[r]"]}
    outputs = {k: (1 + errors.get(f"scale[{k}]", 0.0)) * true[k]
               + (0.0 if seed is None else NOISE[k] * rng.standard_normal(t.size))
               for k in true if k in channels}
    return us.FlightData(t, inputs, outputs)


FLOW_AND_ATTITUDE = ("V", "alpha", "beta", "phi", "theta")


def test_the_reference_flight_is_a_lateral_manoeuvre():
    # the test means something only if the lateral motion is not small
    *_, (u, v, w, phi, theta, psi, h) = clean_record()
    assert np.ptp(phi) > 0.15 and np.ptp(np.arcsin(v / np.sqrt(u**2 + v**2 + w**2))) > 0.02
    assert np.ptp(psi) > 0.1 and np.ptp(h) > 1.0


def test_error_free_record_is_reproduced():
    # the package's Euler-angle kinematics against the quaternion reference: no errors
    # to find, the initial states recovered
    fit = us.flight_path_reconstruction(measured(errors={}, channels=FLOW_AND_ATTITUDE),
                                        **ERRORS)
    assert fit.success, fit.message
    assert fit.message.startswith("converged")
    for name in TRUTH:
        scale = 1.0 if name.startswith(("scale", "delay")) else 0.1
        assert abs(fit.params[name]) < 1e-6 * scale, name
    *_, states = clean_record()
    for name, value in zip(("u", "v", "w", "phi", "theta"), states):
        assert fit.params[f"{name}(0)"] == pytest.approx(value[0], abs=1e-6), name


def test_rounding_sized_undamped_steps_converge_however_the_cost_wobbles():
    # The error-free record's last iterations (numpy 2.4, scipy 1.17): undamped steps of
    # 1e-13 of the parameters' sizes, the cost (-3.78e4, the log-determinant of a residual
    # covariance at rounding level) changing by +-1e-2 between them, 30 times FTOL |cost|.
    # Such a step has converged; a damped one, or one of 1e-9 of the sizes, has not.
    typical = np.array([1.0, 0.1, 60.0])
    costs = [-37823.49, -37823.48]
    assert abs(costs[1] - costs[0]) > 10 * recon.FTOL * abs(costs[1])

    def step(relative, damping):
        return gauss_newton.Step(None, relative * typical, 1e-4, damping)

    assert recon._converged(costs, step(1e-13, 0.0), typical) == recon.STEP_CONVERGED
    assert recon._converged(costs, step(1e-13, 1e-4), typical) is None
    assert recon._converged(costs, step(1e-9, 0.0), typical) is None
    assert recon._converged([costs[0], costs[0]], step(1e-13, 1e-4), typical) == recon.CONVERGED


def test_planted_errors_recovered_from_a_noise_free_record():
    fit = us.flight_path_reconstruction(measured(channels=FLOW_AND_ATTITUDE), **ERRORS)
    assert fit.success, fit.message
    # to 1e-4 of the planted errors: the package's RK4 at 50 Hz (its error ~dt^4) on
    # inputs linear between samples against the LSODA reference at 1e-12
    for name in (f"bias[{c}]" for c in ERRORS["biases"]):
        assert fit.params[name] == pytest.approx(TRUTH.get(name, 0.0), rel=1e-4,
                                                    abs=1e-6), name
    for name in ("scale[alpha]", "scale[beta]", "delay[p]"):
        assert fit.params[name] == pytest.approx(TRUTH[name], rel=1e-4), name
    # the corrected record: the inputs' biases removed and the roll gyro's delay undone,
    # to the accuracy of the estimates (1e-4 of the errors)
    t, omega, acc, states = clean_record()
    corrected = fit.corrected[0]
    np.testing.assert_allclose(corrected.inputs["a_y"], acc[1], atol=1e-5)
    np.testing.assert_allclose(corrected.inputs["p"][5:-5], omega[0][5:-5], atol=1e-6)
    np.testing.assert_allclose(corrected.outputs["beta"], true_outputs(states)["beta"],
                               atol=1e-6)


def test_noisy_record_within_three_bounds_and_monte_carlo_scatter():
    names = [*TRUTH, "bias[a_x]", "bias[q]"]
    fits = [us.flight_path_reconstruction(measured(seed=s), **ERRORS)
            for s in range(10)]
    assert all(f.success for f in fits), [f.message for f in fits]
    first = fits[0]
    for name in names:
        assert abs(first.params[name] - TRUTH.get(name, 0.0)) < 3 * first.std[name], name
    for k, s in NOISE.items():  # the noise variances found are those planted
        assert first.noise_cov[k] == pytest.approx(s**2, rel=0.2), k
    # 10 seeds: a ratio's sampling spread is 1/sqrt(18) = 0.24, and nine are tested:
    # bounds at about 3.2 spreads (40 seeds gave 0.94-1.08 for all nine)
    for name in names:
        values = np.array([f.params[name] for f in fits])
        ratio = values.std(ddof=1) / np.mean([f.std[name] for f in fits])
        assert 0.45 < ratio < 1.75, (name, ratio)


def test_biases_per_manoeuvre():
    # the vertical accelerometer's offset moved between the runs; the gyros' did not
    records = [measured(duration=d, errors={**TRUTH, "bias[a_z]": b}, channels=FLOW_AND_ATTITUDE)
               for d, b in ((4.0, 0.1), (5.0, -0.2))]
    shared_biases = ("a_x", "a_y", "p", "q", "r")
    fit = us.flight_path_reconstruction(records, biases=shared_biases, manoeuvre_biases=("a_z",),
                                        scale_factors=ERRORS["scale_factors"], delays=("p",))
    assert fit.success, fit.message
    # to 1e-4, as above (RK4 at 50 Hz)
    assert fit.params["bias[a_z][0]"] == pytest.approx(0.1, rel=1e-4)
    assert fit.params["bias[a_z][1]"] == pytest.approx(-0.2, rel=1e-4)
    assert fit.params["bias[p]"] == pytest.approx(TRUTH["bias[p]"], rel=1e-4)
    # shared instead, the two offsets cannot both be matched: the fit is poorer
    shared = us.flight_path_reconstruction(records, biases=(*shared_biases, "a_z"),
                                           scale_factors=ERRORS["scale_factors"], delays=("p",))
    assert sum(shared.noise_cov.values()) > 100 * sum(fit.noise_cov.values())


def test_sensors_off_the_centre_of_gravity_and_moved_to_it():
    # the readings written out here (Klein & Morelli 2006, Ch. 10): the accelerometer
    # a + omega' x r + omega x (omega x r); a vane the velocity (u, v, w) + omega x r
    t, omega, acc, states = clean_record()
    _, omega_dot = rates(t)
    u, v, w = states[:3]
    r_acc, r_alpha, r_beta = np.array([1.5, 0.3, 0.4]), np.array([4.0, -0.5, -0.6]), \
        np.array([3.5, 0.0, -0.8])
    reading = acc + np.cross(omega_dot.T, r_acc).T + np.cross(omega.T, np.cross(omega.T, r_acc)).T
    at_alpha = np.stack([u, v, w]) + np.cross(omega.T, r_alpha).T
    at_beta = np.stack([u, v, w]) + np.cross(omega.T, r_beta).T
    true = true_outputs(states)
    outputs = {"V": true["V"], "alpha": np.arctan2(at_alpha[2], at_alpha[0]),
               "beta": np.arcsin(at_beta[1] / np.linalg.norm(at_beta, axis=0)),
               "phi": true["phi"], "theta": true["theta"]}
    inputs = {"a_x": reading[0], "a_y": reading[1] + 0.05, "a_z": reading[2], "p": omega[0],
              "q": omega[1], "r": omega[2], "pdot": omega_dot[0], "qdot": omega_dot[1],
              "rdot": omega_dot[2]}
    data = us.FlightData(t, inputs, outputs)
    positions = {"accelerometer": r_acc, "alpha_vane": r_alpha, "beta_vane": r_beta}
    fit = us.flight_path_reconstruction(data, biases=ERRORS["biases"],
                                        sensor_positions=positions, move_to_cg=True)
    assert fit.success, fit.message
    assert fit.params["bias[a_y]"] == pytest.approx(0.05, rel=1e-4)
    corrected = fit.corrected[0]
    # moved to the cg: the cg's specific force, to the accuracy of the biases removed
    # (1e-4 of 0.05 at 50 Hz, as above)
    for i, c in enumerate(("a_x", "a_y", "a_z")):
        np.testing.assert_allclose(corrected.inputs[c], acc[i], atol=1e-5, err_msg=c)
    for c in ("alpha", "beta"):
        np.testing.assert_allclose(corrected.outputs[c], true[c], atol=1e-6, err_msg=c)
    # ignoring the positions leaves the record inconsistent: the a_y bias is then off
    ignored = us.flight_path_reconstruction(data, biases=ERRORS["biases"])
    assert abs(ignored.params["bias[a_y]"] - 0.05) > 1e-3


def test_heading_bias_and_initial_heading_named_as_inseparable():
    # psi enters no other equation: a heading bias and psi(0) add the same
    fit = us.flight_path_reconstruction(measured(seed=3), biases=("p", "psi"))
    assert not fit.success
    assert "bias[psi]" in fit.message and "psi(0)" in fit.message
    assert "bias[p]" not in fit.message
