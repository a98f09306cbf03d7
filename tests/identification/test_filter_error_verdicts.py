"""filter_error's checks of the result, those of output_error: identifiability, channels, history.

References, each independent of the estimator's own bookkeeping:
- a pair of parameters that enters the model only through its sum (``x' =
  (a1 + a2) x + b u``): the direction ``d[a1] = -d[a2]`` leaves every
  innovation unchanged, in closed form;
- a constant offset added to a measured channel, which output_error on the same
  record flags on the same channel (and which an estimated output bias removes);
- each iteration's cost recomputed by a textbook steady-state Kalman filter
  written for the tests (tests/_kalman_reference.py: Maybeck 1979, Ch. 5) at
  the parameters the history records.
"""

import control
import numpy as np
import pytest
from _kalman_reference import textbook_filter

import unsteady_ss as us

DT = 0.05


def record(seed, offset=0.0):
    """x' = -x + 2 u + 0.3 w, x measured with noise 0.02 (and `offset`), 60 s."""
    t = np.arange(0.0, 60.0, DT)
    u = np.sign(np.sin(0.7 * t))
    x = control.forced_response(control.ss(-1.0, 2.0, 1.0, 0.0), t, u).outputs
    rng = np.random.default_rng(seed)
    phi, q = np.exp(-DT), 0.3**2 * (1.0 - np.exp(-2 * DT)) / 2.0  # Eq. 4 of a scalar system
    noise = np.zeros(t.size)
    for k in range(1, t.size):
        noise[k] = phi * noise[k - 1] + np.sqrt(q) * rng.standard_normal()
    z = x + noise + offset + 0.02 * rng.standard_normal(t.size)
    return us.FlightData(t, {"u": u}, {"x": z})


def builder(p):
    return control.ss([[p["a"]]], [[p["b"]]], [[1.0]], [[0.0]], states=["x"], inputs=["u"],
                      outputs=["x"])


def summed(p):
    """The pole is a1 + a2: only the sum is identified."""
    return builder({"a": p["a1"] + p["a2"], "b": p["b"]})


def test_a_pair_entering_as_a_sum_is_refused_or_fails_naming_it():
    data, start = record(0), {"a1": -0.3, "a2": -0.2, "b": 1.0}
    with pytest.raises(ValueError, match=r"\+1 d\[a1\] -1 d\[a2\]"):  # as output_error refuses
        us.filter_error(summed, start, data, process_noise={"x": 0.1})
    with pytest.raises(ValueError, match=r"\+1 d\[a1\] -1 d\[a2\]"):
        us.output_error(summed, start, data)
    fit = us.filter_error(summed, start, data, process_noise={"x": 0.1},
                          options=us.OutputErrorOptions(check_identifiability=False))
    assert not fit.success
    assert fit.message.startswith("the information matrix is singular"), fit.message
    assert "a1" in fit.message and "a2" in fit.message and "b" not in fit.message.split(":")[-1]
    report = fit.identifiability
    assert (report.rank, report.size) == (4, 5)  # a1, a2, b, F[x], R[x]: one direction lost
    assert report.combinations == ("+1 d[a1] -1 d[a2]",)
    good = us.filter_error(builder, {"a": -0.5, "b": 1.0}, data, process_noise={"x": 0.1})
    assert good.success and good.identifiability.identified, good.message


def sensed(p):
    """x' = a x + b u measured, and a second sensor y = d u that no state moves."""
    return control.ss([[p["a"]]], [[p["b"]]], [[1.0], [0.0]], [[0.0], [p["d"]]], states=["x"],
                      inputs=["u"], outputs=["x", "y"])


def test_an_offset_channel_fails_as_in_output_error():
    # y sees no state, so no filter state can take up its offset: its innovations carry it
    # whole (on x, with process noise, the filter would follow a constant)
    base = record(1)
    rng = np.random.default_rng(11)
    y = 0.5 * base.inputs["u"] + 0.01 * rng.standard_normal(base.time.size)
    data = us.FlightData(base.time, dict(base.inputs), {**base.outputs, "y": y + 0.05})
    start = {"a": -0.5, "b": 1.0, "d": 0.3}
    fit = us.filter_error(sensed, start, data, process_noise={"x": 0.1})
    oe = us.output_error(sensed, start, data)
    for result in (fit, oe):  # the offset named: the mean of y's residual at the estimate
        assert not result.success
        mean = np.mean(data.outputs["y"] - result.params["d"] * data.inputs["u"])
        assert f"y: a constant {mean:#.3g} offset" in result.message, result.message
    assert fit.message.startswith("converged, but a channel is not fitted"), fit.message
    fixed = us.filter_error(sensed, start, data, process_noise={"x": 0.1},
                            estimate=us.Nuisance(output_bias=["y"]))
    assert fixed.success, fixed.message
    assert fixed.biases[0]["y"] == pytest.approx(0.05, abs=3 * fixed.std["bias[y] of manoeuvre 0"])
    clean = us.filter_error(sensed, start, us.FlightData(base.time, dict(base.inputs),
                                                         {**base.outputs, "y": y}),
                            process_noise={"x": 0.1})
    assert clean.success and clean.warnings == (), clean.message


def test_history_records_each_iterations_vector_step_and_cost():
    data = record(2)
    fit = us.filter_error(builder, {"a": -0.5, "b": 1.0}, data, process_noise={"x": 0.1})
    assert fit.success, fit.message
    history = fit.history
    assert len(history) == fit.iterations + 1 == len(fit.cost_history)
    assert history[0].step is None and history[0].damping is None
    assert [h.cost for h in history] == list(fit.cost_history)
    assert all(b.cost < a.cost for a, b in zip(history, history[1:], strict=False))
    assert history[-1].params["a"] == fit.params["a"] and history[-1].cost == fit.cost
    u, z = data.inputs["u"][:, None], data.outputs["x"][:, None]
    for before, after in zip(history, history[1:], strict=False):
        for k, step in after.step.items():
            assert after.params[k] - before.params[k] == pytest.approx(step, abs=1e-12)
        assert after.damping >= 0.0
    for h in history:  # the cost recorded is the textbook filter's at the recorded vector
        p = h.params
        cost = textbook_filter(np.array([[p["a"]]]), np.array([[p["b"]]]), np.eye(1),
                               np.zeros((1, 1)), np.array([[p["F[x]"] ** 2]]),
                               np.array([[p["R[x]"] ** 2]]), u, z, DT)[2]
        assert h.cost == pytest.approx(cost, rel=1e-9)
