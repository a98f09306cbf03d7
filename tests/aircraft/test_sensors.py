"""Sensors as installed: accelerometer and alpha vane off the cg, units, trim readings.

References, each independent of the code under test:

* the corrections themselves are the rigid body's kinematics (Klein &
  Morelli 2006, Ch. 10): a point at ``(x, z)`` from the cg accelerates by
  ``q' x r``, so ``a_x_s = a_x + z q'``, ``a_z_s = a_z - x q'``; the air at
  a vane ``x_v`` ahead moves by ``-x_v q``, so ``alpha_v = alpha - x_v q /
  V``. Here ``q'`` is found (a) by differentiating the simulated ``q`` of
  the cg model numerically and (b) from ``A x + B u`` of its simulated
  states, and in frequency as ``j omega q(j omega)``;
* the high-frequency limit is the closed form of Eq. 19-20: ``a_z/de ->
  (rho U^2 S / 2m) C_zde - x_a (rho U^2 S c / 2 I_y) C_mde``;
* the trim readings are those of steady flight, where the specific force
  is minus gravity: ``(g sin gamma, -g cos gamma)``, ``n_z = cos gamma``.
"""

import math
import pickle

import control
import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.aircraft._longitudinal import MODEL_OUTPUTS, build_statespace

AC = us.navion()
FITS = us.fit_aerodynamics(AC)
VARIANTS = ("quasisteady", "quasisteady_alpha_dot", "unsteady")
OFFSET = us.SensorPositions(accelerometer=(2.0, 0.6), alpha_vane=3.5)
G = AC.condition.gravity
V = AC.condition.airspeed


def _model(aero, sensors=None, aircraft=AC):
    return us.LongitudinalModel(aircraft, aero, None if aero == "quasisteady" else FITS,
                                sensors=sensors)


def _matrices(sys):
    return [np.asarray(m) for m in (sys.A, sys.B, sys.C, sys.D)]


# --- defaults: today's model, bit for bit -------------------------------------

@pytest.mark.parametrize("aero", VARIANTS)
@pytest.mark.parametrize("gust", [False, True])
def test_sensors_at_the_cg_give_todays_model_bit_for_bit(aero, gust):
    fits = None if aero == "quasisteady" else FITS
    # the kernel without any sensors argument: the model before sensors existed
    old = build_statespace(AC, us.Aerodynamics.of(aero), fits, gust=gust,
                           outputs=MODEL_OUTPUTS, name="m")
    for sensors in (None, us.SensorPositions(), us.SensorPositions((0.0, 0.0), 0.0)):
        new = _model(aero, sensors).statespace(gust=gust, name="m")
        for a, b in zip(_matrices(old), _matrices(new)):
            assert a.tobytes() == b.tobytes()
        assert new.output_labels == old.output_labels


# --- the corrections against a simulation of the cg model ---------------------

def _simulate(sys, t, u):
    res = control.forced_response(sys, t, u, return_x=True)
    return np.asarray(res.outputs), np.asarray(res.states)


@pytest.mark.parametrize("aero", VARIANTS)
@pytest.mark.parametrize("gust", [False, True])
def test_offset_outputs_are_the_textbook_corrections_of_the_cg_outputs(aero, gust):
    t = np.linspace(0.0, 6.0, 6001)
    # smooth inputs, so that q can be differentiated numerically
    u = [0.02 * np.sin(2.0 * t) * np.sin(0.5 * t)]
    if gust:
        u.append(1.5 * np.sin(1.3 * t) ** 2)
    u = np.array(u)
    cg = _model(aero).statespace(gust=gust)
    off = _model(aero, OFFSET).statespace(gust=gust)
    y_cg, x = _simulate(cg, t, u)
    y_off, x_off = _simulate(off, t, u)
    np.testing.assert_array_equal(x, x_off)  # the sensors change no state
    k = {n: cg.output_labels.index(n) for n in cg.output_labels}
    q = y_cg[k["q"]]
    q_dot_fd = np.gradient(q, t)  # (a) numerical derivative of the simulated q
    iq = cg.state_labels.index("q")
    q_dot = np.asarray(cg.A)[iq] @ x + np.asarray(cg.B)[iq] @ u  # (b) the state derivative
    scale = np.max(np.abs(q_dot))
    assert np.max(np.abs(q_dot_fd[1:-1] - q_dot[1:-1])) < 1e-4 * scale
    x_a, z_a = OFFSET.accelerometer
    x_v = OFFSET.alpha_vane
    for name, expected in (("a_x", y_cg[k["a_x"]] + z_a * q_dot_fd),
                           ("a_z", y_cg[k["a_z"]] - x_a * q_dot_fd),
                           ("n_z", -(y_cg[k["a_z"]] - x_a * q_dot_fd) / G),
                           ("alpha", y_cg[k["alpha"]] - x_v * q / V)):
        got = y_off[k[name]]
        span = np.max(np.abs(expected))
        assert np.max(np.abs(got[1:-1] - expected[1:-1])) < 2e-4 * span, name
    # exactly, with q' from A x + B u
    np.testing.assert_allclose(y_off[k["a_z"]], y_cg[k["a_z"]] - x_a * q_dot,
                               rtol=0, atol=1e-10 * np.max(np.abs(y_off[k["a_z"]])))
    np.testing.assert_allclose(y_off[k["n_z"]], -y_off[k["a_z"]] / G, rtol=0, atol=1e-12)
    for name in ("u", "q", "theta", "CL_w", "CL_t", "eps"):  # untouched outputs
        np.testing.assert_array_equal(y_off[k[name]], y_cg[k[name]])


@pytest.mark.parametrize("aero", ["quasisteady", "unsteady"])
def test_frequency_response_offset_term_is_x_a_times_j_omega_q(aero):
    omega = np.geomspace(0.05, 300.0, 40)
    cg, off = _model(aero), _model(aero, OFFSET)
    q = cg.frequency_response("q", "elevator", omega).complex.ravel()
    az_cg = cg.frequency_response("a_z", "elevator", omega).complex.ravel()
    az_off = off.frequency_response("a_z", "elevator", omega).complex.ravel()
    ax_cg = cg.frequency_response("a_x", "elevator", omega).complex.ravel()
    ax_off = off.frequency_response("a_x", "elevator", omega).complex.ravel()
    alpha_cg = cg.frequency_response("alpha", "elevator", omega).complex.ravel()
    alpha_off = off.frequency_response("alpha", "elevator", omega).complex.ravel()
    x_a, z_a = OFFSET.accelerometer
    np.testing.assert_allclose(az_off - az_cg, -x_a * 1j * omega * q, rtol=1e-9)
    np.testing.assert_allclose(ax_off - ax_cg, z_a * 1j * omega * q, rtol=1e-9)
    np.testing.assert_allclose(alpha_off - alpha_cg, -OFFSET.alpha_vane * q / V, rtol=1e-9)


def test_high_frequency_a_z_is_the_closed_form_of_eq_19_20():
    # quasi-steady Navion: as omega -> oo, q' -> (rho U^2 S c / 2 I_y) C_mde de and
    # a_z -> (rho U^2 S / 2 m) C_zde de: the direct terms of Eq. 19-20
    f, c, d = AC.airframe, AC.condition, AC.longitudinal
    heave = c.density * c.airspeed**2 * f.wing_area / (2 * f.mass) * d.cz_delta_e
    pitch = (c.density * c.airspeed**2 * f.wing_area * f.wing_chord / (2 * f.pitch_inertia)
             * d.cm_delta_e)
    for x_a in (0.0, 1.0, -2.5):
        model = _model("quasisteady", us.SensorPositions((x_a, 0.0)))
        fr = model.frequency_response("a_z", "elevator", [1e5]).complex.ravel()[0]
        expected = heave - x_a * pitch
        assert abs(fr - expected) < 1e-3 * abs(expected)
        nz = model.frequency_response("n_z", "elevator", [1e5]).complex.ravel()[0]
        assert abs(nz + expected / G) < 1e-3 * abs(expected / G)
    # an accelerometer ahead of the cg: the pitch acceleration's share is large
    assert abs(1.0 * pitch) > 0.5 * abs(heave)


def test_half_chord_time_keeps_the_corrections():
    # the outputs are the same signals: C and D do not change with the time base
    model = _model("unsteady", OFFSET)
    s, h = model.statespace(), model.statespace(time_base="half_chords")
    np.testing.assert_array_equal(np.asarray(s.C), np.asarray(h.C))
    np.testing.assert_array_equal(np.asarray(s.D), np.asarray(h.D))


# --- the builder carries the sensors: an estimate ------------------------------

def _record(model, seed=3):
    t = np.arange(0.0, 12.0, 0.025)
    de = us.multistep(t, "3211", 0.3, 0.02, start=0.5)
    sys = model.statespace(outputs=["q", "alpha", "a_z"])
    y = np.asarray(control.forced_response(sys, t, de).outputs)
    rng = np.random.default_rng(seed)
    noise = {"q": 1e-3, "alpha": 5e-4, "a_z": 0.02}
    return us.FlightData(t, {"elevator": de},
                         {k: y[i] + noise[k] * rng.standard_normal(t.size)
                          for i, k in enumerate(sys.output_labels)})


def test_output_error_with_the_offset_accelerometer_recovers_the_truth_the_cg_model_does_not():
    sensors = us.SensorPositions(accelerometer=(2.5, 0.0))
    names = ["Cmq", "CLa_t", "Czde", "Cmde"]
    truth = _model("quasisteady").values(names)
    data = _record(_model("quasisteady", sensors))
    start = {k: 0.8 * v for k, v in truth.items()}
    right = us.output_error(_model("quasisteady", sensors).builder(names), start, data)
    wrong = us.output_error(_model("quasisteady").builder(names), start, data)
    assert right.success
    for k in names:
        # within 4 Cramer-Rao bounds of the truth
        assert abs(right.params[k] - truth[k]) < 4 * right.std[k] + 1e-9, k
    error_right = max(abs(right.params[k] / truth[k] - 1) for k in names)
    error_wrong = max(abs(wrong.params[k] / truth[k] - 1) for k in names)
    assert error_right < 0.02
    assert error_wrong > 5 * error_right  # the cg model is biased on the offset record


def test_builder_builds_the_models_of_with_values_with_sensors():
    model = _model("unsteady", OFFSET)
    builder = model.builder(["Cmq", "b", "airspeed"])
    params = {"Cmq": -21.0, "b": 0.8, "airspeed": 60.0}
    built = builder(params)
    direct = model.with_values(**params).statespace()
    for a, b in zip(_matrices(built), _matrices(direct)):
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=0)
    # the vane's q x_v / V follows the built airspeed, not the model's
    k, j = built.output_labels.index("alpha"), built.state_labels.index("q")
    cg = _model("unsteady").builder(["Cmq", "b", "airspeed"])(params)
    assert np.asarray(built.C)[k, j] - np.asarray(cg.C)[k, j] == pytest.approx(-3.5 / 60.0)


# --- the value object and its checks ------------------------------------------

def test_pickle_with_values_and_twins_keep_the_sensors():
    model = _model("unsteady", OFFSET)
    again = pickle.loads(pickle.dumps(model))
    assert again.sensors == OFFSET
    for a, b in zip(_matrices(model.statespace()), _matrices(again.statespace())):
        np.testing.assert_array_equal(a, b)
    assert model.with_values(Cmq=-20.0).sensors == OFFSET
    assert model.quasisteady.sensors == OFFSET
    builder = pickle.loads(pickle.dumps(model.builder(["Cmq"])))
    assert builder.model.sensors == OFFSET
    assert "sensors=SensorPositions(accelerometer=(2.0, 0.6), alpha_vane=3.5)" in repr(model)
    assert repr(_model("quasisteady")) == "LongitudinalModel('Navion', 'quasisteady')"
    sys = us.longitudinal_model(AC, "quasisteady", sensors=OFFSET)
    for a, b in zip(_matrices(sys), _matrices(_model("quasisteady", OFFSET).statespace())):
        np.testing.assert_array_equal(a, b)


def test_sensor_positions_are_stored_as_floats_and_compare_by_value():
    s = us.SensorPositions(np.array([1, 2]), np.float32(0.5))
    assert s.accelerometer == (1.0, 2.0) and isinstance(s.accelerometer[0], float)
    assert s.alpha_vane == 0.5 and s == us.SensorPositions([1.0, 2.0], 0.5)
    assert us.SensorPositions().at_cg and not s.at_cg
    assert not us.SensorPositions(alpha_vane=0.1).at_cg


@pytest.mark.parametrize("kwargs, error, name", [
    ({"accelerometer": (np.nan, 0.0)}, ValueError, "accelerometer"),
    ({"accelerometer": (1.0, np.inf)}, ValueError, "accelerometer"),
    ({"accelerometer": (1.0, 2.0, 3.0)}, ValueError, "accelerometer"),
    ({"accelerometer": 1.0}, TypeError, "accelerometer"),
    ({"accelerometer": "ab"}, TypeError, "accelerometer"),
    ({"accelerometer": ("a", "b")}, TypeError, "accelerometer"),
    ({"accelerometer": [[1.0, 2.0]]}, ValueError, "accelerometer"),
    ({"accelerometer": {1.0, 2.0}}, TypeError, "accelerometer"),  # unordered: which is x?
    ({"accelerometer": {1.0: 0, 2.0: 0}}, TypeError, "accelerometer"),
    ({"alpha_vane": np.nan}, ValueError, "alpha_vane"),
    ({"alpha_vane": "front"}, TypeError, "alpha_vane"),
    ({"alpha_vane": True}, TypeError, "alpha_vane"),
    ({"alpha_vane": (1.0,)}, TypeError, "alpha_vane"),
])
def test_bad_sensor_positions_are_refused_naming_the_argument(kwargs, error, name):
    with pytest.raises(error, match=name):
        us.SensorPositions(**kwargs)


@pytest.mark.parametrize("sensors, error", [
    (us.SensorPositions((50.0, 0.0)), ValueError),  # 50 m: inches given as metres?
    (us.SensorPositions((0.0, -14.0)), ValueError),
    (us.SensorPositions(alpha_vane=120.0), ValueError),
    ((1.0, 0.0), TypeError),
    ({"accelerometer": (1.0, 0.0)}, TypeError),
])
def test_the_model_refuses_sensors_off_the_airframe(sensors, error):
    with pytest.raises(error, match="sensors"):
        us.LongitudinalModel(AC, "quasisteady", sensors=sensors)


def test_the_reach_is_relative_to_the_airframe():
    reach = us.aircraft.SENSOR_REACH * (AC.airframe.tail_arm + AC.airframe.wing_chord)
    _model("quasisteady", us.SensorPositions((0.99 * reach, -0.99 * reach), -0.99 * reach))
    with pytest.raises(ValueError, match="sensors.alpha_vane"):
        _model("quasisteady", us.SensorPositions(alpha_vane=1.01 * reach))
    small = AC.replace(tail_arm=2.0, wing_chord=0.5)  # a smaller airframe: a shorter reach
    with pytest.raises(ValueError, match="sensors.accelerometer x"):
        us.LongitudinalModel(small, "quasisteady", sensors=us.SensorPositions((6.0, 0.0)))


# --- units and trim -----------------------------------------------------------

def test_output_units_name_every_output_once_and_are_read_only():
    assert tuple(us.OUTPUT_UNITS) == MODEL_OUTPUTS
    assert us.OUTPUT_UNITS["n_z"] == "g" and us.OUTPUT_UNITS["a_z"] == "m/s^2"
    assert us.OUTPUT_UNITS["q"] == "rad/s" and us.OUTPUT_UNITS["CL_t"] == "-"
    builder = _model("unsteady", OFFSET).builder(["Cmq"])
    assert list(builder.output_units) == builder({"Cmq": -18.0}).output_labels
    with pytest.raises(TypeError):
        builder.output_units["n_z"] = "m/s^2"
    with pytest.raises(TypeError):
        us.OUTPUT_UNITS["n_z"] = "m/s^2"
    assert pickle.loads(pickle.dumps(builder)).output_units == dict(us.OUTPUT_UNITS)


@pytest.mark.parametrize("gamma", [0.0, math.radians(3.0), math.radians(-6.0)])
def test_trim_outputs_are_those_of_steady_flight(gamma):
    model = _model("unsteady", OFFSET)  # at trim q = q' = 0: the sensors change nothing
    trim = model.trim_outputs(flight_path_angle=gamma, angle_of_attack=0.06)
    assert list(trim) == ["u", "alpha", "q", "theta", "a_x", "a_z", "n_z"]
    # steady flight: the specific force is minus gravity, (g sin gamma, -g cos gamma)
    assert trim["a_x"] == pytest.approx(G * math.sin(gamma), abs=1e-15)
    assert trim["a_z"] == pytest.approx(-G * math.cos(gamma), rel=1e-15)
    assert math.hypot(trim["a_x"], trim["a_z"]) == pytest.approx(G, rel=1e-15)
    assert trim["n_z"] == pytest.approx(math.cos(gamma), rel=1e-15)
    assert trim["n_z"] == pytest.approx(-trim["a_z"] / G, rel=1e-15)  # the one sign convention
    assert trim["u"] == V and trim["q"] == 0.0
    assert trim["alpha"] == 0.06 and trim["theta"] == pytest.approx(gamma + 0.06, rel=1e-15)


def test_trim_outputs_level_flight_reads_one_g_and_knows_only_what_it_can():
    model = _model("quasisteady")
    assert model.trim_outputs(["n_z"]) == {"n_z": 1.0}
    assert model.trim_outputs(["a_z", "n_z"]) == {"a_z": -G, "n_z": 1.0}
    assert set(model.trim_outputs()) == {"u", "q", "a_x", "a_z", "n_z"}
    with pytest.raises(ValueError, match="angle_of_attack"):
        model.trim_outputs(["alpha"])
    with pytest.raises(ValueError, match="outputs"):
        model.trim_outputs(["CL_w"])
    with pytest.raises(ValueError, match="outputs"):
        model.trim_outputs(["w"])
    with pytest.raises(ValueError, match="flight_path_angle"):
        model.trim_outputs(flight_path_angle=2.0)
    with pytest.raises(TypeError, match="flight_path_angle"):
        model.trim_outputs(flight_path_angle="level")
    with pytest.raises(ValueError, match="angle_of_attack"):
        model.trim_outputs(angle_of_attack=np.nan)
