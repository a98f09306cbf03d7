"""The longitudinal model with the exact kernels of Eq. 12-14 at j omega, and its estimates.

References, each independent of the code under test:

* the quasi-steady variant, whose kernels are 1: the state space's own
  frequency response (python-control vocabulary, a batched solve), which
  checks the loop closed at each frequency;
* the time domain: ``integrate_longitudinal``, the Duhamel integration of
  Eq. 25-28 with the exact indicial functions (no lag state), whose
  response's finite Fourier transform (``fourier_transform``) over the
  elevator's is the exact model's frequency response;
* the kernels: QUADPACK's QAWF, one frequency at a time
  (``plunge_tail_lift(method="indicial")``), and mpmath's ``quadosc`` for
  the wing's Eq. 12;
* estimates: the truth the Duhamel integration is run with.
"""

import control
import mpmath
import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.aero import indicial_operators

AIRCRAFT = us.navion()
MODEL = us.LongitudinalModel(AIRCRAFT, "unsteady")
NAMES = ["Cmq", "Cmde", "CLa_t", "Czde"]


def test_the_quasisteady_variant_is_its_state_space_and_low_frequencies_meet_the_lag_model():
    qs = us.LongitudinalModel(AIRCRAFT, "quasisteady")
    omega = np.geomspace(0.05, 30.0, 40)
    exact = qs.exact_response().frequency_response(omega)
    np.testing.assert_allclose(exact, us.frequency_values(qs.statespace(), omega), rtol=1e-8,
                               atol=1e-10)
    low = np.array([1e-3, 1e-2])  # the kernels tend to 1, as the fits do
    exact = MODEL.exact_response(["alpha", "q", "n_z"]).frequency_response(low)
    lag = us.frequency_values(MODEL.statespace(["alpha", "q", "n_z"]), low)
    assert np.all(np.abs(exact - lag) <= 1e-3 * np.abs(lag))


def test_the_exact_response_is_the_transform_of_the_duhamel_integration():
    dt = 0.01
    t = np.arange(0.0, 12.0, dt)
    u = np.where(t < 1.0, np.deg2rad(1.0) * np.sin(2 * np.pi * t)
                 * (1.0 - np.cos(2 * np.pi * t)) / 2, 0.0)  # smooth, at rest by 1 s
    sim = us.integrate_longitudinal(AIRCRAFT, t, u, method="fft")
    assert sim.converged and abs(sim.states["q"][-1]) < 1e-8  # at rest at the end
    omega = np.arange(1, 60) * np.pi / 12.0  # 0.26 to 15 rad/s
    fd = us.fourier_transform(us.FlightData(t, {"elevator": u}, {"q": sim.states["q"]}), omega)
    measured = fd.outputs["q"] / fd.inputs["elevator"]
    exact = MODEL.exact_response(["q"]).frequency_response(omega)[0, 0]
    lag = us.frequency_values(MODEL.statespace(["q"]), omega)[0, 0]
    scale = np.max(np.abs(exact))
    assert np.max(np.abs(exact - measured)) < 2e-3 * scale  # measured 5.8e-4 (dt of Duhamel)
    assert np.max(np.abs(lag - measured)) > 10 * np.max(np.abs(exact - measured))  # 2.7e-2


def test_the_kernels_agree_with_qawf_and_mpmath():
    config = us.jones_fehlner_example()
    omega = np.array([0.0, 0.02, 0.1, 0.3, 0.5])
    _, downwash, tail = indicial_operators(omega, config.geometry)
    by_rule = config.tail_lift_slope * tail * (1.0 - config.downwash_gradient * downwash)
    np.testing.assert_allclose(by_rule, us.plunge_tail_lift(omega, config, method="indicial"),
                               rtol=1e-8, atol=1e-9)
    geometry = AIRCRAFT.airframe.wing_tail_geometry()
    wing = indicial_operators([0.05, 0.2], geometry)[0]
    aspect = geometry.aspect_ratio
    big_r = mpmath.sqrt(aspect ** 2 + 1)
    for w, value in zip([0.05, 0.2], wing):
        def minus_one(s, w=w):  # Eq. 12 - 1, times e^{-i w s}
            z = geometry.x0 + s / 2
            return ((1 + big_r) / (big_r + mpmath.sqrt(1 + aspect ** 2 / z ** 2)) - 1) \
                * mpmath.exp(-1j * w * s)
        reference = 1 + 1j * w * mpmath.quadosc(minus_one, [0, mpmath.inf], omega=w)
        assert abs(value - complex(reference)) < 1e-8


def _duhamel_sweep(seed):
    dt = 0.025
    t = np.arange(0.0, 40.0, dt)
    on = t <= 30.0
    u = np.zeros(t.size)
    u[on] = us.frequency_sweep(t[on], (0.5, 12.0), np.deg2rad(1.0), method="logarithmic")
    sim = us.integrate_longitudinal(AIRCRAFT, t, u, method="fft")
    rng = np.random.default_rng(seed)
    noise = {"alpha": np.deg2rad(0.05), "q": np.deg2rad(0.1)}
    measured = {k: sim.states[k] + s * rng.standard_normal(t.size) for k, s in noise.items()}
    omega = np.arange(7, 77) * 2 * np.pi / 40.0  # 1.1 to 12 rad/s
    return us.fourier_transform(us.FlightData(t, {"elevator": u}, measured), omega)


def test_on_duhamel_data_the_exact_kernels_find_the_truth_and_the_lag_states_do_not():
    data = _duhamel_sweep(0)
    truth = MODEL.values(NAMES)
    start = {k: 0.8 * v for k, v in truth.items()}
    exact = us.frequency_output_error(MODEL.exact_builder(NAMES), start, data)
    lag = us.frequency_output_error(MODEL.builder(NAMES), start, data)
    assert exact.success and lag.success
    for k, v in truth.items():
        assert abs(exact.params[k] - v) < 4 * exact.std[k]
    assert max(abs(lag.params[k] - v) / lag.std[k] for k, v in truth.items()) > 5
    assert exact.cost_history[-1] < lag.cost_history[-1]  # the better model fits better


def test_bad_variants_and_names_are_refused():
    with pytest.raises(ValueError, match="no exact form"):
        us.LongitudinalModel(AIRCRAFT, "quasisteady_alpha_dot").exact_response()
    offset = us.LongitudinalModel(AIRCRAFT, "unsteady",
                                  sensors=us.SensorPositions(accelerometer=(2.0, 0.0)))
    for call in (offset.exact_response, offset.exact_builder):  # the kernels see the cg only
        with pytest.raises(ValueError, match=r"exact-kernel response is of sensors at the cg; this "
                                             r"model has SensorPositions\(accelerometer=\(2.0"):
            call()
    with pytest.raises(ValueError, match="does not take"):
        MODEL.exact_builder(["Cmq", "b"])
    with pytest.raises(ValueError, match="does not take"):
        MODEL.exact_builder(["airspeed"])
    with pytest.raises(ValueError, match="unknown parameters"):
        MODEL.exact_builder(["Cmq"])({"Cmde": -1.0})
    assert "Cmq" in MODEL.exact_builder().names and "b" not in MODEL.exact_builder().names
    with pytest.raises(ValueError, match=r"names \(their fields\) names \['cm_q'\] more "
                                         r"than once"):
        MODEL.exact_builder()({"Cmq": -20.0, "cm_q": -20.0})


def test_the_exact_response_is_shown_by_its_model_name_and_outputs():
    assert repr(MODEL.exact_response(["q", "n_z"])) == (
        f"ExactLongitudinalResponse({MODEL.name!r}, outputs=['q', 'n_z'])")
