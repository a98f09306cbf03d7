"""Validation on another manoeuvre: predict() against an independent simulation and statistics.

Every expectation here is computed in the test: the response by
``control.forced_response`` of the builder's model (python-control's own
simulation, not the package's), the statistics by hand with numpy, or a
closed form (a wrong gain ``y = a u`` predicted as ``b u`` has Theil's
``U = |a - b| / (|a| + |b|)``).
"""

import control
import numpy as np
import pytest

import unsteady_ss as us

T = np.arange(400) * 0.02
U1 = np.sin(1.3 * T) + 0.5 * np.sign(np.sin(0.4 * T))
U2 = np.where((T > 1.0) & (T < 2.0), 1.0, 0.0) - np.where((T > 2.0) & (T < 3.0), 1.0, 0.0)


def second_order(p):
    """Two states, two outputs, parameters w (frequency) and k (gain)."""
    w = p["w"]
    return control.ss([[0.0, 1.0], [-w * w, -0.8 * w]], [[0.0], [p["k"]]],
                      [[1.0, 0.0], [0.0, 1.0]], [[0.0], [0.0]],
                      inputs=["u"], outputs=["x", "v"], states=["s1", "s2"])


def gain(p):
    """y = k u exactly (a state that the input does not reach)."""
    return control.ss([[-1.0]], [[0.0]], [[0.0]], [[p["k"]]], inputs=["u"], outputs=["y"],
                      states=["s"])


def estimate(params, outputs, *, biases=None, initial_states=None, state_biases=None):
    """An OutputErrorResult made by hand at `params` (state-equation constants included)."""
    names = list(params)
    n = len(names)
    return us.OutputErrorResult(
        params=params, std={k: 0.1 for k in names}, std_corrected=None, corr=np.eye(n),
        cov=0.01 * np.eye(n), names=names, noise_cov={k: 1e-6 for k in outputs},
        residuals=(), fitted=(), initial_states=initial_states, biases=biases,
        cost_history=[0.0], iterations=0, simulations=1, success=True, message="by hand",
        state_biases=state_biases)


def forced(sys, u, x0=0.0):
    """python-control's response (rows: outputs) to the input columns `u` (rows: inputs)."""
    return control.forced_response(sys, T, np.atleast_2d(u), X0=x0).outputs.reshape(
        sys.noutputs, -1)


def by_hand(z, y):
    """Theil's U, R^2 and the RMS error of measured `z` and predicted `y`, as defined."""
    e = z - y
    rms = np.sqrt(np.mean(e ** 2))
    return (rms / (np.sqrt(np.mean(z ** 2)) + np.sqrt(np.mean(y ** 2))),
            1.0 - np.sum(e ** 2) / np.sum((z - np.mean(z)) ** 2), rms)


def test_the_prediction_is_the_model_response_and_the_statistics_their_definitions():
    # The truth is another model (w 2.0, k 1.5); the estimate is off (w 2.2, k 1.3).
    truth = second_order({"w": 2.0, "k": 1.5})
    data = [us.FlightData(T, {"u": u}, dict(zip(["x", "v"], forced(truth, u), strict=True)))
            for u in (U1, U2)]
    params = {"w": 2.2, "k": 1.3}
    pred = us.predict(estimate(params, ["x", "v"]), second_order, data)
    assert pred.outputs == ("x", "v")
    for j, u in enumerate((U1, U2)):
        expected = forced(second_order(params), u)
        response = pred.responses[j]
        assert isinstance(response, control.TimeResponseData)
        np.testing.assert_allclose(response.time, T)
        np.testing.assert_allclose(response.outputs, expected, rtol=1e-8, atol=1e-12)
        np.testing.assert_array_equal(np.ravel(response.inputs), u)
        for i, k in enumerate(["x", "v"]):
            theil, r2, rms = by_hand(data[j].outputs[k], expected[i])
            assert pred.theil[j][k] == pytest.approx(theil, rel=1e-7)
            assert pred.r_squared[j][k] == pytest.approx(r2, rel=1e-7)
            assert pred.rms_error[j][k] == pytest.approx(rms, rel=1e-7)
    frame = pred.to_pandas()
    assert frame.loc[(1, "v"), "theil"] == pred.theil[1]["v"]
    assert "responses" not in pred.to_dict()


def test_a_perfect_model_has_u_zero_and_r_squared_one():
    params = {"w": 2.0, "k": 1.5}
    outputs = forced(second_order(params), U2)
    data = us.FlightData(T, {"u": U2}, {"x": outputs[0], "v": outputs[1]})
    pred = us.predict(estimate(params, ["x", "v"]), second_order, data)
    for k in ("x", "v"):
        assert pred.theil[0][k] == pytest.approx(0.0, abs=1e-9)
        assert pred.r_squared[0][k] == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize(("a", "b"), [(2.0, 1.5), (2.0, -0.5), (-1.0, 3.0)])
def test_a_wrong_gain_gives_the_closed_form_theil_u(a, b):
    data = us.FlightData(T, {"u": U1}, {"y": a * U1})
    pred = us.predict(estimate({"k": b}, ["y"]), gain, data)
    assert pred.theil[0]["y"] == pytest.approx(abs(a - b) / (abs(a) + abs(b)), rel=1e-12)
    # R^2 = 1 - (a - b)^2 sum u^2 / (a^2 sum (u - mean u)^2)
    spread = np.sum((U1 - U1.mean()) ** 2)
    assert pred.r_squared[0]["y"] == pytest.approx(
        1.0 - (a - b) ** 2 * np.sum(U1 ** 2) / (a * a * spread), rel=1e-10)
    assert pred.rms_error[0]["y"] == pytest.approx(abs(a - b) * np.sqrt(np.mean(U1 ** 2)),
                                                   rel=1e-12)


def test_the_manoeuvre_s_own_initial_state_and_delay_are_used_not_the_estimate_s():
    # The estimate's initial states and output biases belong to its own records:
    # predict uses the new manoeuvre's known initial state and input delay.
    params = {"w": 2.0, "k": 1.5}
    x0 = np.array([0.3, -0.2])
    data = us.FlightData(T, {"u": U1}, {"x": np.zeros(T.size), "v": np.zeros(T.size)},
                         initial_state=x0, input_delays={"u": 0.02})  # one sample late
    result = estimate(params, ["x", "v"], biases=[{"x": 5.0, "v": -5.0}],
                      initial_states=[np.array([9.0, 9.0])])
    pred = us.predict(result, second_order, data)
    delayed = np.concatenate([U1[:1], U1[:-1]])  # the first sample held before the record
    np.testing.assert_allclose(pred.responses[0].outputs,
                               forced(second_order(params), delayed, x0), rtol=1e-8, atol=1e-12)


def test_shared_state_equation_constants_apply_per_manoeuvre_ones_do_not():
    params = {"w": 2.0, "k": 1.5}
    data = us.FlightData(T, {"u": U2}, {"x": np.zeros(T.size), "v": np.zeros(T.size)})
    shared = estimate({**params, "state_bias[s2]": 0.4}, ["x", "v"],
                      state_biases={"s2": 0.4})
    sys = second_order(params)
    augmented = control.ss(sys.A, np.hstack([sys.B, [[0.0], [0.4]]]), sys.C,
                           np.zeros((2, 2)))  # x' = A x + B u + b: b the input 1's column
    np.testing.assert_allclose(us.predict(shared, second_order, data).responses[0].outputs,
                               forced(augmented, np.vstack([U2, np.ones(T.size)])),
                               rtol=1e-8, atol=1e-12)
    own = estimate({**params, "state_bias[s2] of manoeuvre 0": 0.4}, ["x", "v"],
                   state_biases=[{"s2": 0.4}])
    np.testing.assert_allclose(us.predict(own, second_order, data).responses[0].outputs,
                               forced(sys, U2), rtol=1e-8, atol=1e-12)


def test_constant_measured_output_has_no_r_squared():
    # R^2 divides by the measured output's spread: NaN (not a warning or inf) when constant.
    data = us.FlightData(T, {"u": np.zeros(T.size)}, {"y": np.full(T.size, 0.0)})
    pred = us.predict(estimate({"k": 1.0}, ["y"]), gain, data)
    assert np.isnan(pred.r_squared[0]["y"]) and np.isnan(pred.theil[0]["y"])
    assert pred.rms_error[0]["y"] == 0.0


GOOD = us.FlightData(T, {"u": U1}, {"y": U1})


def test_bad_arguments_are_refused_naming_them():
    result = estimate({"k": 1.0}, ["y"])
    with pytest.raises(TypeError, match="result"):
        us.predict({"k": 1.0}, gain, GOOD)
    with pytest.raises(TypeError, match="builder"):
        us.predict(result, "gain", GOOD)
    with pytest.raises(TypeError, match="data"):
        us.predict(result, gain, {"u": U1})
    with pytest.raises(TypeError, match="data"):
        us.predict(result, gain, [GOOD, "another"])


def test_a_manoeuvre_lacking_an_input_or_an_output_is_named():
    result = estimate({"k": 1.0}, ["y"])
    no_input = us.FlightData(T, {"w": U1}, {"y": U1})
    with pytest.raises(ValueError, match=r"data lack the model inputs \['u'\] \(data\[1\]\)"):
        us.predict(result, gain, [GOOD, no_input])
    no_output = us.FlightData(T, {"u": U1}, {"z": U1})
    with pytest.raises(ValueError, match=r"data lack the outputs \['y'\] \(data\[0\]\)"):
        us.predict(result, gain, no_output)


def test_a_builder_of_the_wrong_model_is_named():
    result = estimate({"k": 1.0}, ["y"])
    with pytest.raises(ValueError, match=r"builder must return a model with the estimate's "
                                         r"outputs; it lacks \['y'\]"):
        us.predict(result, lambda p: second_order({"w": 1.0, **p}), GOOD)
    with pytest.raises(TypeError, match="builder must return a control.StateSpace"):
        us.predict(result, lambda p: np.eye(2), GOOD)
    with pytest.raises(ValueError, match=r"^result.params: the builder looks up 'w', which "
                                         r"result.params does not name \(result.params names "
                                         r"\['k'\]\): the builder of another estimate\?$"):
        us.predict(result, second_order, GOOD)

    def refuses(p):
        raise ValueError("k must be positive")
    with pytest.raises(ValueError, match="^result.params: the builder refuses the estimate: k "
                                         "must be positive$"):
        us.predict(result, refuses, GOOD)


def test_an_estimate_that_does_not_fit_the_manoeuvre_or_the_model_is_named():
    # A state-equation constant of a state the builder's model lacks.
    shared = estimate({"k": 1.0, "state_bias[q]": 0.1}, ["y"], state_biases={"q": 0.1})
    with pytest.raises(ValueError, match=r"result.state_biases\); it lacks \['q'\]"):
        us.predict(shared, gain, GOOD)
    # A manoeuvre's known initial state of another length than the model's states.
    started = us.FlightData(T, {"u": U1}, {"y": U1}, initial_state=[0.0, 1.0])
    with pytest.raises(ValueError, match=r"data\[1\]: initial_state must have one value per "
                                         r"state of the model \(1\)"):
        us.predict(estimate({"k": 1.0}, ["y"]), gain, [GOOD, started])
    # A model unstable over the record: its overflow names result.params.
    def unstable(p):
        return control.ss([[p["k"]]], [[1.0]], [[1.0]], [[0.0]], inputs=["u"], outputs=["y"],
                          states=["s"])
    with pytest.raises(ValueError, match=r"result.params: the model's response to data "
                                         r"overflows"):
        us.predict(estimate({"k": 200.0}, ["y"]), unstable, GOOD)
