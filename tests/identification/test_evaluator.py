"""Tests of the model evaluator: responses, sensitivities, builds, the builder contract.

Reference: a hand-built first-order model ``x' = -a x + b u``, outputs
``y = x`` and ``z = x / 2 + u / 5``, affine in ``(a, b)``. For a constant
input ``u = 1`` and initial state ``x0`` its response and derivatives are
known in closed form (by hand):
``x = x0 e + (b/a)(1 - e)`` with ``e = exp(-a t)``,
``dx/da = -t x0 e - (b/a^2)(1 - e) + (b/a) t e``, ``dx/db = (1 - e)/a``,
``dx/dx0 = e``; a bias moves its output one for one. The build counts
follow from the affine shortcut's rule (p + 2 builds until confirmed).
"""

import control
import numpy as np
import pytest

from unsteady_ss.identification import FlightData, OutputErrorOptions, output_error
from unsteady_ss.identification._evaluator import (
    ModelEvaluator,
    ModelRefused,
    check_model,
    used_outputs,
)
from unsteady_ss.identification._parameters import ParameterLayout

T = np.arange(0, 4, 0.05)
DATA = FlightData(T, {"u": np.ones_like(T)}, {"y": np.zeros_like(T), "z": np.zeros_like(T)})
START = {"a": 1.0, "b": 2.0}


def first_order(p, *, outputs=("y", "z"), states=1, dt=0):
    """``x' = -a x + b u``; y = x, z = x/2 + u/5 (optionally with more states)."""
    a = -p["a"] * np.eye(states)
    b = np.full((states, 1), p["b"])
    c = np.zeros((2, states))
    c[:, 0] = [1.0, 0.5]
    return control.ss(a, b, c, [[0.0], [0.2]], dt, inputs=["u"], outputs=list(outputs),
                      states=[f"x{i}" if i else "x" for i in range(states)])


def closed_form(a, b, x0, bias_y=0.0):
    """Outputs (N, 2) and sensitivities (N, 2, 4) to (a, b, x0, bias on y), by hand."""
    e = np.exp(-a * T)
    x = x0 * e + b / a * (1 - e)
    dx = [-T * x0 * e - b / a**2 * (1 - e) + b / a * T * e, (1 - e) / a, e]
    y = np.column_stack([x + bias_y, 0.5 * x + 0.2])
    s = np.zeros((T.size, 2, 4))
    for i, d in enumerate(dx):
        s[:, 0, i], s[:, 1, i] = d, 0.5 * d
    s[:, 0, 3] = 1.0
    return y, s


def make(builder=first_order, start=START, *, sensitivity="equations", x0=False, bias=(),
         data=(DATA,)):
    """An evaluator set up the way output_error sets it up."""
    names, theta = list(start), np.array(list(start.values()), float)
    first = builder(dict(zip(names, theta, strict=True)))
    check_model(first)
    use = used_outputs(first, list(data))
    layout = ParameterLayout(names, use, len(data), initial_states=first.state_labels if x0 else (),
                             bias_outputs=bias)
    return ModelEvaluator(builder, layout, theta, first, list(data), sensitivity, 1e-6), layout


@pytest.mark.parametrize(("sensitivity", "rtol"),
                         [("equations", 1e-8), ("finite_difference", 1e-6)])
def test_responses_and_sensitivities_match_the_closed_form(sensitivity, rtol):
    ev, layout = make(sensitivity=sensitivity, x0=True, bias=["y"])
    for a, b, x0, bias in [(1.0, 2.0, 0.0, 0.0), (1.4, 1.7, 0.3, -0.05), (0.9, 2.2, -0.1, 0.02)]:
        [(y, s)] = ev.responses(layout.pack([a, b], [[x0]], [[bias]]))
        want_y, want_s = closed_form(a, b, x0, bias)
        # (the third vector runs on the confirmed affine form: its matrices
        # carry the ~1e-10 rounding of the forward-difference derivatives)
        assert np.allclose(y, want_y, rtol=1e-9, atol=1e-12)
        assert np.allclose(s, want_s, rtol=rtol, atol=rtol * 1e-2)
    assert np.array_equal(ev.measured[0], np.zeros((T.size, 2)))


def test_each_manoeuvre_has_its_own_initial_state_and_bias_columns():
    ev, layout = make(x0=True, bias=["y"], data=(DATA, DATA))
    vec = layout.pack([1.2, 2.0], [[0.5], [-0.5]], [[0.1], [0.2]])
    (y0, s0), (y1, s1) = ev.responses(vec)
    for y, s, x0, bias, own, other in [(y0, s0, 0.5, 0.1, [2, 3], [4, 5]),
                                       (y1, s1, -0.5, 0.2, [4, 5], [2, 3])]:
        want_y, want_s = closed_form(1.2, 2.0, x0, bias)
        assert np.allclose(y, want_y, rtol=1e-12, atol=1e-13)
        assert np.allclose(s[:, :, [0, 1, *own]], want_s, rtol=1e-8, atol=1e-10)
        assert not np.any(s[:, :, other])


def test_affine_shortcut_builds_p_plus_two_times_then_predicts():
    ev, layout = make()
    ev.responses(layout.pack([1.0, 2.0]))  # the first model serves; 2 derivative builds
    assert (ev.builds, ev.simulations, ev.affine) == (3, 1, None)
    ev.responses(layout.pack([1.3, 1.8]))  # one build confirms the affine form
    assert (ev.builds, ev.affine) == (4, True)
    [(y, s)] = ev.responses(layout.pack([0.7, 2.5]))  # predicted, no build
    assert ev.builds == 4 and ev.simulations == 3
    want_y, want_s = closed_form(0.7, 2.5, 0.0)
    assert np.allclose(y, want_y, rtol=1e-10)
    assert np.allclose(s[:, :, :2], want_s[:, :, :2], rtol=1e-8)
    assert ev.confirm_final(layout.pack([0.7, 2.5])) is None
    assert ev.builds == 5


def test_a_model_not_affine_is_built_every_time():
    def squared(p):  # A = -a^2: not affine in a
        return first_order({"a": p["a"] ** 2, "b": p["b"]})

    ev, layout = make(squared)
    ev.responses(layout.pack([1.0, 2.0]))
    ev.responses(layout.pack([1.2, 2.0]))
    assert ev.affine is False and ev.builds == 1 + 2 + 1 + 2
    [(_, s)] = ev.responses(layout.pack([1.1, 2.0]))
    assert ev.builds == 9
    # chain rule: dy/da = dy/dA' * 2a with A' = a^2 (forward difference, O(h) error)
    _, want_s = closed_form(1.21, 2.0, 0.0)
    assert np.allclose(s[:, :, 0], 2 * 1.1 * want_s[:, :, 0], rtol=1e-5, atol=1e-8)
    assert ev.confirm_final(layout.pack([1.1, 2.0])) is None  # nothing to confirm


def test_the_first_model_serves_once():
    ev, layout = make()
    ev.responses(layout.pack([1.0, 2.0]))
    ev.responses(layout.pack([1.0, 2.0]))  # built now, and its derivatives again
    assert ev.builds == 3 + 1 + 2


def _confirmed(builder):
    ev, layout = make(builder)
    ev.responses(layout.pack([1.0, 2.0]))
    ev.responses(layout.pack([1.3, 2.0]))
    assert ev.affine
    return ev, layout


def test_final_estimate_refused_or_not_affine_after_all():
    def refusing(p):
        if p["a"] > 2:
            raise ValueError("a > 2 refused")
        return first_order(p)

    ev, layout = _confirmed(refusing)
    ev.responses(layout.pack([3.0, 2.0]))  # predicted: the builder is not asked
    message = ev.confirm_final(layout.pack([3.0, 2.0]))
    assert message == "the builder refuses the final estimate: a > 2 refused"

    def kinked(p):  # affine below a = 2 only
        return first_order({"a": p["a"] + (0.1 if p["a"] > 2 else 0.0), "b": p["b"]})

    ev, layout = _confirmed(kinked)
    assert "not affine in the parameters after all" in ev.confirm_final(layout.pack([3.0, 2.0]))



def scaled_input(p, kink=0.0):
    """``x' = -a (1 + kink max(k - 2, 0)) x + b k u``: ``b k`` bilinear, ``a`` alone (below k = 2)."""
    return first_order({"a": p["a"] * (1.0 + kink * max(p["k"] - 2.0, 0.0)), "b": p["b"] * p["k"]})


def test_a_partly_affine_model_keeps_the_constant_derivatives():
    """Reference: the closed form with ``b_eff = b k`` and the chain rule,
    ``dy/db = k dy/db_eff``, ``dy/dk = b dy/db_eff``."""
    ev, layout = make(scaled_input, {"a": 1.0, "b": 2.0, "k": 1.0})
    ev.responses(layout.pack([1.0, 2.0, 1.0]))  # the first model serves; 3 derivative builds
    ev.responses(layout.pack([1.2, 1.8, 1.1]))  # the affine form fails: 1 + 3 builds
    assert ev.affine is False and ev.builds == 8
    assert ev._constant.tolist() == [True, False, False]  # dA/da is constant; b and k multiply
    [(y, s)] = ev.responses(layout.pack([0.8, 2.4, 1.3]))  # 1 + 2 builds: a's derivatives kept
    assert ev.builds == 11
    want_y, want_s = closed_form(0.8, 2.4 * 1.3, 0.0)
    assert np.allclose(y, want_y, rtol=1e-10)
    assert np.allclose(s[:, :, 0], want_s[:, :, 0], rtol=1e-7, atol=1e-10)
    assert np.allclose(s[:, :, 1], 1.3 * want_s[:, :, 1], rtol=1e-5, atol=1e-8)
    assert np.allclose(s[:, :, 2], 2.4 * want_s[:, :, 1], rtol=1e-5, atol=1e-8)
    assert ev.confirm_final(layout.pack([0.8, 2.4, 1.3])) is None  # its model built: 1 build
    assert ev.builds == 12


def test_a_parameter_that_has_not_moved_postpones_the_classification():
    """``A = -a^2``, ``B = b k``: no derivative is constant; ``dA/db`` would
    seem so while k has not moved."""
    ev, layout = make(lambda p: scaled_input({**p, "a": p["a"] ** 2}),
                      {"a": 1.0, "b": 2.0, "k": 1.0})
    ev.responses(layout.pack([1.0, 2.0, 1.0]))
    ev.responses(layout.pack([1.2, 1.8, 1.0]))  # k still at its start: nothing classified
    assert ev.affine is False and ev._constant is None and ev.builds == 8
    ev.responses(layout.pack([1.1, 1.9, 1.2]))
    assert ev._constant.tolist() == [False, False, False] and ev.builds == 12


def test_constant_derivatives_that_change_later_fail_the_final_estimate():
    """``dA/da`` depends on k above k = 2 only: constant at the first two
    points, no longer at the final one (k = 3)."""
    ev, layout = make(lambda p: scaled_input(p, kink=0.5), {"a": 1.0, "b": 2.0, "k": 1.0})
    ev.responses(layout.pack([1.0, 2.0, 1.0]))
    ev.responses(layout.pack([1.2, 1.8, 1.1]))
    assert ev._constant.tolist() == [True, False, False]
    message = ev.confirm_final(layout.pack([1.5, 2.0, 3.0]))
    assert message == ("the model is not affine in ['a'] after all; rerun with "
                       "sensitivity='finite_difference'")


def gain_scaled(p):
    """``x' = -a x + b u``, ``y = x``, ``z = k b x``: ``dA/da`` constant, b and k multiply in C."""
    return control.ss([[-p["a"]]], [[p["b"]]], [[1.0], [p["k"] * p["b"]]], [[0.0], [0.0]],
                      inputs=["u"], outputs=["y", "z"], states=["x"])


def test_output_error_on_a_partly_affine_model_recovers_the_truth():
    """Noise-free data of ``gain_scaled`` at a = 1.5, b = 2, k = 0.5 (a
    square-wave input): the estimate is the truth (reference: the values the
    data were simulated at), as with finite-difference sensitivities, and
    after the first two points each evaluation builds 1 + 2 times (b, k),
    not 1 + 3."""
    t = np.arange(0, 20, 0.05)
    u = np.sign(np.sin(0.7 * t))
    truth = {"a": 1.5, "b": 2.0, "k": 0.5}
    y = control.forced_response(gain_scaled(truth), t, u).outputs
    data = FlightData(t, {"u": u}, {"y": y[0], "z": y[1]})
    start = {"a": 1.0, "b": 1.5, "k": 0.8}
    res = output_error(gain_scaled, start, data)
    fd = output_error(gain_scaled, start, data,
                      options=OutputErrorOptions(sensitivity="finite_difference"))
    assert res.success and fd.success
    for k, v in truth.items():
        assert abs(res.params[k] - v) <= 1e-6 * abs(v) and abs(fd.params[k] - v) <= 1e-6 * abs(v)
    evaluations = res.simulations  # one sensitivity simulation per evaluated point
    assert not res.extra.affine_model and evaluations > 2
    # 4 + 4 builds at the first two points, 3 at each later one, at most 2 for the final check
    assert 8 + 3 * (evaluations - 2) <= res.extra.builds <= 8 + 3 * (evaluations - 2) + 2


BREAKERS = [
    (lambda p: first_order(p, outputs=("y", "w")), ValueError, "same outputs in the same order"),
    (lambda p: first_order(p, states=2), ValueError, "same states in the same order"),
    (lambda p: first_order(p, dt=0.05), ValueError, "continuous-time model"),
    (lambda p: None, TypeError, "must return a control.StateSpace"),
]


@pytest.mark.parametrize("sensitivity", ["equations", "finite_difference"])
@pytest.mark.parametrize(("breaker", "error", "match"), BREAKERS)
def test_a_model_breaking_the_contract_is_an_error_even_for_a_trial(breaker, error, match,
                                                                    sensitivity):
    def builder(p):
        return breaker(p) if p["a"] > 2 else first_order(p)

    ev, layout = make(builder, sensitivity=sensitivity)
    with pytest.raises(error, match=match):
        ev.responses(layout.pack([3.0, 2.0]), trial=True)
    ev, layout = _confirmed(builder)
    with pytest.raises(error, match=match):  # and at the final build
        ev.confirm_final(layout.pack([3.0, 2.0]))


@pytest.mark.parametrize("error", [ValueError, ZeroDivisionError, np.linalg.LinAlgError])
def test_a_refusal_by_the_builder_is_model_refused_only_for_a_trial(error):
    def builder(p):
        if p["a"] > 2:
            raise error("a > 2 refused")
        return first_order(p)

    ev, layout = make(builder)
    with pytest.raises(ModelRefused, match="a > 2 refused"):
        ev.responses(layout.pack([3.0, 2.0]), trial=True)
    with pytest.raises(error, match="a > 2 refused"):
        ev.responses(layout.pack([3.0, 2.0]))


def test_other_errors_of_the_builder_are_never_a_refusal():
    def builder(p):
        if p["a"] > 2:
            raise KeyError("bug")
        return first_order(p)

    ev, layout = make(builder)
    with pytest.raises(KeyError):
        ev.responses(layout.pack([3.0, 2.0]), trial=True)


@pytest.mark.parametrize("sensitivity", ["equations", "finite_difference"])
def test_an_overflowing_trial_response_is_model_refused(sensitivity):
    # a = -50: e^{50 t} overflows the doubles after 14 s of the 20 s record
    t = np.arange(0, 20, 0.05)
    data = FlightData(t, {"u": np.ones_like(t)}, {"y": np.zeros_like(t), "z": np.zeros_like(t)})
    ev, layout = make(sensitivity=sensitivity, data=(data,))
    with pytest.raises(ModelRefused, match="overflowed"):
        ev.responses(layout.pack([-50.0, 2.0]), trial=True)
    if sensitivity == "finite_difference":
        with pytest.raises(FloatingPointError):
            ev.responses(layout.pack([-50.0, 2.0]))


def test_used_outputs_checks_the_data_against_the_model():
    model = first_order(START)
    assert used_outputs(model, [DATA]) == ["y", "z"]
    assert used_outputs(model, [DATA], ["z"]) == ["z"]
    with pytest.raises(ValueError, match=r"lack the outputs \['w'\]"):
        used_outputs(model, [DATA], ["w"])
    other = FlightData(T, {"v": np.ones_like(T)}, {"y": np.zeros_like(T)})
    with pytest.raises(ValueError, match=r"lack the model inputs \['u'\]"):
        used_outputs(model, [other])
    extra = FlightData(T, {"u": np.ones_like(T)}, {"w": np.zeros_like(T)})
    with pytest.raises(ValueError, match=r"data\[0\]'s outputs \(the default outputs\) "
                                         r"must be one of .*; got 'w'"):
        used_outputs(model, [extra])


def test_a_static_gain_with_python_controls_unspecified_dt_is_continuous():
    # control.ss of a gain alone has dt None ("either"), not 0: it runs as
    # continuous-time; the estimate is checked against the least-squares
    # gain of y = k u, which the data were made with (k = 2)
    t = np.arange(0.0, 5.0, 0.05)
    data = FlightData(t, {"u": np.sin(t)}, {"y": 2.0 * np.sin(t)})

    def gain(p):
        return control.ss([], [], [], [[p["k"]]], inputs=["u"], outputs=["y"])

    assert gain({"k": 1.0}).dt is None
    result = output_error(gain, {"k": 1.0}, data)
    assert result.success
    assert result.params["k"] == pytest.approx(2.0, rel=1e-9)


def _gain_scaled_record():
    """Noise-free data of ``gain_scaled`` at a = 1.5, b = 2, k = 0.5 (a square-wave input)."""
    t = np.arange(0, 20, 0.05)
    u = np.sign(np.sin(0.7 * t))
    y = control.forced_response(gain_scaled({"a": 1.5, "b": 2.0, "k": 0.5}), t, u).outputs
    return t, u, FlightData(t, {"u": u}, {"y": y[0], "z": y[1]})


def test_a_constant_parameter_back_at_its_start_needs_no_confirming_build():
    """a (constant derivatives) held at its bound 1.0, its start: it moves below and comes
    back to the bound exactly, so the final check of the constant derivatives has nothing
    to move and builds nothing. Reference: with a = 1, y = b x1 and z = (k b^2) x1 for x1
    the response of x' = -x + u, two linear least-squares fits (lstsq)."""
    t, u, data = _gain_scaled_record()
    calls = []

    def counted(p):
        calls.append(dict(p))
        return gain_scaled(p)

    res = output_error(counted, {"a": 1.0, "b": 0.5, "k": 0.1}, data, bounds={"a": (None, 1.0)})
    assert res.success, res.message
    assert min(c["a"] for c in calls) < 1.0 - 0.1 and res.params["a"] == 1.0
    x1 = control.forced_response(control.ss(-1.0, 1.0, 1.0, 0.0), t, u).outputs[:, None]
    b = np.linalg.lstsq(x1, data.outputs["y"], rcond=None)[0][0]
    kbb = np.linalg.lstsq(x1, data.outputs["z"], rcond=None)[0][0]
    # (to the estimator's convergence tolerance: some 2e-6 here)
    assert res.params["b"] == pytest.approx(b, rel=1e-5)
    assert res.params["k"] == pytest.approx(kbb / b**2, rel=1e-5)
    # the last build is a forward difference beside the estimate, not one at it
    assert calls[-1] != dict(res.params)


def test_a_refused_check_of_the_constant_derivatives_fails_the_estimate():
    """The final check builds the estimate with a back at its start (1.0): the builder
    refuses that point (it is never asked there during the search), so the estimate,
    the truth of the noise-free record, is no success."""
    _, _, data = _gain_scaled_record()

    def refusing(p):
        if p["a"] < 1.05 and p["k"] < 0.55:
            raise ValueError("a near its start with k below 0.55 refused")
        return gain_scaled(p)

    res = output_error(refusing, {"a": 1.0, "b": 1.5, "k": 0.8}, data)
    assert not res.success
    assert res.message == ("the builder refuses the final estimate or its check of the affine "
                           "form: a near its start with k below 0.55 refused")
    assert res.params == pytest.approx({"a": 1.5, "b": 2.0, "k": 0.5}, rel=1e-9)
