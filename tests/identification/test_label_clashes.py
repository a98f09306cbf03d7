"""Parameters named like an entry the estimators add are refused, by argument and name.

Reference: the labels written out by hand from the naming convention of the
vector (``_parameters`` module notes: ``x0[state] of manoeuvre j``,
``state_bias[state]``, ``bias[output] of manoeuvre j``; the filter-error
method's ``F[state]`` and ``R[output]``). Results are keyed by these names, so
that a parameter of the same name would merge with the entry: each estimator
(output_error and filter_error, linear and nonlinear model) refuses it before
it simulates, naming the argument and the clashing name.
"""

import re

import control
import numpy as np
import pytest
from test_nonlinear import duffing_record

import unsteady_ss as us


def first_order(p):  # reads a and b; a clashing name in initial is passed on, unread
    return control.ss([[p["a"]]], [[p["b"]]], [[1.0]], [[0.0]], states=["x"], inputs=["u"],
                      outputs=["x"])


def duffing(p):  # x'' = -k x - c x' - e x^3 + u, parameters in sys.params
    return control.nlsys(lambda t, x, u, q: np.array([x[1], -q["k"] * x[0] - q["c"] * x[1]
                                                      - q["e"] * x[0] ** 3 + u[0]]),
                         None, params=dict(p), states=["x", "v"], inputs=["u"],
                         outputs=["x", "v"])


def first_order_record():
    t = np.arange(0.0, 10.0, 0.05)
    u = np.sign(np.sin(0.7 * t))
    x = control.forced_response(first_order({"a": -1.0, "b": 2.0}), t, u).outputs
    return us.FlightData(t, {"u": u}, {"x": x + 0.01 * np.cos(17 * t)})


LINEAR = {"a": -0.5, "b": 1.0}
NONLINEAR = {"k": 3.0, "c": 1.0, "e": 1.0}
CASES = [  # (estimator, model, clashing name, keyword arguments)
    ("output_error", "linear", "bias[x] of manoeuvre 0", {"estimate": us.Nuisance(
        output_bias=True)}),
    ("output_error", "linear", "state_bias[x]", {"estimate": us.Nuisance(state_bias=True)}),
    ("output_error", "nonlinear", "x0[v] of manoeuvre 0", {"estimate": us.Nuisance(
        initial_state=True)}),
    ("filter_error", "linear", "F[x]", {"process_noise": {"x": 0.1}}),
    ("filter_error", "linear", "R[x]", {"process_noise": {"x": 0.1}}),
    ("filter_error", "linear", "x0[x] of manoeuvre 0", {"process_noise": {"x": 0.1},
                                                        "estimate": us.Nuisance(
                                                            initial_state=True)}),
    ("filter_error", "linear", "bias[x] of manoeuvre 0", {"process_noise": {"x": 0.1},
                                                          "estimate": us.Nuisance(
                                                              output_bias=True)}),
    ("filter_error", "nonlinear", "F[v]", {"process_noise": {"v": 0.1}}),
    ("filter_error", "nonlinear", "R[x]", {"process_noise": {"v": 0.1}}),
    ("filter_error", "nonlinear", "state_bias[v]", {"process_noise": {"v": 0.1},
                                                    "estimate": us.Nuisance(
                                                        state_bias=["v"])}),
    ("filter_error", "nonlinear", "bias[v] of manoeuvre 0", {"process_noise": {"v": 0.1},
                                                             "estimate": us.Nuisance(
                                                                 output_bias=True)}),
]


@pytest.mark.parametrize(("estimator", "model", "name", "kwargs"), CASES)
def test_a_parameter_named_like_an_added_entry_is_refused(estimator, model, name, kwargs):
    builder, start, data = ((first_order, LINEAR, first_order_record()) if model == "linear"
                            else (duffing, NONLINEAR, duffing_record(dt=0.1)))
    with pytest.raises(ValueError, match=r"^initial names the parameters \[" + re.escape(
            repr(name)) + r"\]"):
        getattr(us, estimator)(builder, {**start, name: 0.1}, data, **kwargs)


def test_a_shaping_filter_parameter_named_like_an_added_entry_is_refused():
    # the filter's parameters are named by input_noise: the message names that argument
    def model(p):  # x' = a x + b u + w, w the unmeasured gust input
        return control.ss([[p["a"]]], [[p["b"], 1.0]], [[1.0]], [[0.0, 0.0]], states=["x"],
                          inputs=["u", "w"], outputs=["x"])

    def lag(p):  # a first-order Gauss-Markov w of RMS p["R[x]"]
        return control.ss([[-1.0]], [[np.sqrt(2.0) * p["R[x]"]]], [[1.0]], [[0.0]],
                          states=["w_lag"], inputs=["n"], outputs=["w"])

    shaping = us.ShapingFilter(lag, {"R[x]": 0.5})
    with pytest.raises(ValueError, match=r"^input_noise names the parameters \['R\[x\]'\]"):
        us.filter_error(model, LINEAR, first_order_record(), input_noise={"w": shaping})


def test_names_that_only_look_alike_are_taken():
    # not a clash: "F[u]" names no process noise (u is an input), "bias[x]" lacks the
    # manoeuvre; the estimate is that of the same model without the unread parameters
    fit = us.filter_error(first_order, {**LINEAR, "F[u]": 0.1, "bias[x]": 0.2},
                          first_order_record(), process_noise={"x": 0.1},
                          options=us.OutputErrorOptions(check_identifiability=False,
                                                        max_iterations=1))
    assert "F[u]" in fit.std and "bias[x]" in fit.std and "F[x]" in fit.std
