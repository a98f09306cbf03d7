"""filter_error of a nonlinear builder with output_error's options, against independent results.

References, each independent of the nonlinear filter's code:
- the linear filter_error (exact first-order-hold sampling, the Stein
  sensitivity equations) on the same linear model written as a
  ``control.nlsys``, with the same option; the two differ only by Runge-Kutta
  4 against the exact sampling, measured here on the innovations at one
  parameter vector;
- without process noise the filter-error likelihood is the output-error one
  (the gain is zero where ``F = 0``): on records with measurement noise only,
  the nonlinear output_error with the same option (its own integration and
  sensitivities) gives the same estimate to a small share of its bound.
"""

import control
import numpy as np
import pytest
from test_filter_error import SP_TRUTH, short_period
from test_filter_error_options import START, sp_record
from test_nonlinear_filter import linear_rhs

import unsteady_ss as us
from unsteady_ss.identification import _filter_error as fem
from unsteady_ss.identification import _nonlinear_filter as nlf
from unsteady_ss.identification._estimator import checked_request

F_SP = (0.02, 0.05)  # process noise on alpha and q of the records
NOISE = {"alpha": 0.01, "q": 0.01}  # its start values


def as_nlsys(p):
    """The short-period model x' = A x + B u as a control.nlsys (matrices in sys.params)."""
    lin = short_period(p)
    return control.nlsys(linear_rhs, None, params={"a": lin.A, "b": lin.B},
                         states=["alpha", "q"], inputs=["elevator"], outputs=["alpha", "q"])


def _vector(fit, names):
    """The estimate of a FilterErrorResult as the filter's vector, in the order of `names`."""
    values = {**fit.params, **{f"F[{k}]": v for k, v in fit.process_noise.items()},
              **{f"R[{k}]": np.sqrt(v) for k, v in fit.noise_cov.items()}}
    for j, biases in enumerate(fit.biases or ()):
        values.update({f"bias[{k}] of manoeuvre {j}": v for k, v in biases.items()})
    for j, x0 in enumerate(fit.initial_states or ()):
        values.update({f"x0[{s}] of manoeuvre {j}": v for s, v in zip(["alpha", "q"], x0,
                                                                      strict=True)})
    return np.array([values[k] for k in names])


def _known_start(data, x0):
    """The record with its initial state given (known, not estimated)."""
    return us.FlightData(data.time, data.inputs, data.outputs, initial_state=x0,
                         input_delays=data.input_delays)


CASES = {
    "output bias, known initial state": (
        lambda: _known_start(sp_record(7, F_SP, bias=(0.01, -0.02), x0=[0.03, -0.01],
                                       start=3.0, duration=8.0), [0.03, -0.01]),
        us.Nuisance(output_bias=True)),
    "state bias, estimated initial state, input delay": (
        lambda: sp_record(8, F_SP, state_bias=(0.0, 0.04), x0=[0.03, -0.01], start=3.0,
                          delay=0.01, duration=8.0),
        us.Nuisance(state_bias=["q"], initial_state=True)),
    "two manoeuvres, their own state biases and initial states": (
        lambda: [sp_record(10, F_SP, state_bias=(0.0, 0.03), duration=6.0),
                 sp_record(11, F_SP, state_bias=(0.0, -0.02), x0=[0.02, 0.0], start=3.0,
                           duration=6.0)],
        us.Nuisance(state_bias="per_manoeuvre", initial_state=True)),
}


@pytest.mark.parametrize("case", list(CASES))
def test_linear_model_as_nlsys_equals_the_linear_filter_with_each_option(case):
    # reference: the linear filter_error on the same model and option. Runge-Kutta 4
    # at dt = 0.02 s on modes of |lambda| = 2.9 rad/s: a local error (|lambda| dt)^5 / 120
    # = 5e-9 per step, some 1e-7 of the signal over the mode's memory; the innovations
    # at one vector differ by < 7e-7 of the outputs' RMS (measured), the estimates by
    # < 1e-5 of their bounds and the bounds by < 1e-5 relative (measured): the
    # tolerances below are 3 and 100 times those
    make, estimate = CASES[case]
    data = make()
    linear = us.filter_error(short_period, START, data, process_noise=NOISE, estimate=estimate)
    nonlinear = us.filter_error(as_nlsys, START, data, process_noise=NOISE, estimate=estimate)
    assert linear.success and nonlinear.success, (linear.message, nonlinear.message)
    assert set(nonlinear.params) == set(linear.params) and set(nonlinear.std) == set(linear.std)
    vector = _vector(linear, list(linear.std))
    for name, s in linear.std.items():
        got = _vector(nonlinear, [name])[0]
        assert abs(got - vector[list(linear.std).index(name)]) < 1e-3 * s, name
        assert nonlinear.std[name] == pytest.approx(s, rel=1e-3), name
    # the two filters at the same vector (the linear estimate)
    lin_problem = fem._set_up(checked_request(short_period, START, data, None, None, estimate,
                                              None), NOISE, None)
    nl_problem = nlf._set_up(checked_request(as_nlsys, START, data, None, None, estimate, None),
                             NOISE, None)
    assert nl_problem.all_names == lin_problem.all_names == list(linear.std)
    want = fem._evaluate(lin_problem, vector)
    got = nlf._evaluate(nl_problem, [vector])[0][0]  # (results, Eq. 6 terms): column 0
    for (nu_w, b_w), (nu_g, b_g), z in zip(want, got, lin_problem.z, strict=True):
        assert np.max(np.abs(nu_g - nu_w)) < 2e-6 * np.sqrt(np.mean(z**2))
        np.testing.assert_allclose(b_g, b_w, rtol=1e-9)
    # the gains at the two estimates (1e-5 of a bound apart): 2e-5 relative measured
    np.testing.assert_allclose(nonlinear.kalman_gain, linear.kalman_gain, rtol=1e-4)
    for j, x0 in enumerate(linear.initial_states or ()):
        np.testing.assert_allclose(nonlinear.initial_states[j], x0, atol=1e-6)


@pytest.mark.parametrize("case", ["output bias", "state bias, initial state, input delay"])
def test_without_process_noise_filter_error_equals_output_error(case):
    # reference: the nonlinear output_error with the same option, on records with
    # measurement noise only (F -> 0: the filter is the simulation). F creeping to 0
    # stops the iteration a few hundredths of a bound short (0.05 measured, as the
    # linear path's): the tolerance is the linear filter's test's, 0.2 of a bound
    if case == "output bias":
        data, estimate = sp_record(1, bias=(0.01, -0.02), duration=8.0), us.Nuisance(
            output_bias=True)
    else:
        data = sp_record(2, state_bias=(0.0, 0.05), x0=[0.02, -0.01], start=3.0, delay=0.01,
                         duration=8.0)
        estimate = us.Nuisance(state_bias=["q"], initial_state=True)
    fe = us.filter_error(as_nlsys, START, data, process_noise={"q": 0.01}, estimate=estimate)
    oe = us.output_error(as_nlsys, START, data, estimate=estimate)
    assert fe.success and oe.success, (fe.message, oe.message)
    assert fe.process_noise["q"] < 3 * fe.std["F[q]"] + 1e-3
    for name in oe.params:  # the model parameters and any state-equation constants
        assert fe.params[name] == pytest.approx(oe.params[name], abs=0.2 * oe.std[name]), name
        assert fe.std[name] == pytest.approx(oe.std[name], rel=0.2), name
    for k, v in (oe.biases or [{}])[0].items():
        assert abs(fe.biases[0][k] - v) < 0.2 * fe.std[f"bias[{k}] of manoeuvre 0"], k
    if oe.initial_states is not None:
        for i, s in enumerate(["alpha", "q"]):
            assert abs(fe.initial_states[0][i] - oe.initial_states[0][i]) \
                < 0.2 * fe.std[f"x0[{s}] of manoeuvre 0"], s
    assert set(fe.params) == set(oe.params) and set(SP_TRUTH) <= set(fe.params)


def test_nonlinear_result_has_the_linear_filters_diagnostics_checks_and_history():
    # reference: the linear filter_error's result on the same model and record (its
    # diagnostics, identifiability check and Iteration history come from the same
    # functions, but from its own innovations and sensitivities: exact sampling and
    # the Stein sensitivity equations); the innovations differ by < 7e-7 of the RMS
    # (previous test), so the residual statistics agree to 1e-4 relative
    make, estimate = CASES["output bias, known initial state"]
    data = make()
    linear = us.filter_error(short_period, START, data, process_noise=NOISE, estimate=estimate)
    nonlinear = us.filter_error(as_nlsys, START, data, process_noise=NOISE, estimate=estimate)
    assert nonlinear.diagnostics is not None and linear.diagnostics is not None
    for field in ("rms_error", "mean", "mean_std"):
        want, got = getattr(linear.diagnostics, field), getattr(nonlinear.diagnostics, field)
        assert set(got) == set(want) == {"alpha", "q"}
        for k in want:
            assert got[k] == pytest.approx(want[k], rel=1e-4,
                                           abs=1e-3 * linear.diagnostics.rms_error[k]), \
                (field, k)
    assert nonlinear.identifiability.identified and linear.identifiability.identified
    assert nonlinear.identifiability.rank == linear.identifiability.rank
    assert nonlinear.warnings == linear.warnings
    # the history: one Iteration per step plus the start, its costs those of cost_history,
    # its steps the differences of its vectors
    assert len(nonlinear.history) == nonlinear.iterations + 1 == len(nonlinear.cost_history)
    assert [it.cost for it in nonlinear.history] == list(nonlinear.cost_history)
    for before, after in zip(nonlinear.history, nonlinear.history[1:]):
        for k, d in after.step.items():
            assert d == pytest.approx(after.params[k] - before.params[k], abs=1e-12), k
    assert nonlinear.history[-1].cost == nonlinear.cost


def test_nonlinear_filter_refuses_a_pair_the_data_cannot_separate():
    # reference: output_error's refusal of a rank-deficient start. Two parameters that
    # enter only as their sum (M_q = a1 + a2) leave the innovations unchanged along
    # d[a1] = -d[a2]: the start's information matrix has rank one less than its size
    start = {**{k: v for k, v in START.items() if k != "m_q"}, "a1": START["m_q"] / 2,
             "a2": START["m_q"] / 2}

    def builder(p):
        return as_nlsys({**{k: v for k, v in p.items() if k not in ("a1", "a2")},
                         "m_q": p["a1"] + p["a2"]})

    data = sp_record(3, F_SP, duration=6.0)
    with pytest.raises(ValueError, match="do not identify"):
        us.filter_error(builder, start, data, process_noise=NOISE)
    fit = us.filter_error(builder, start, data, process_noise=NOISE,
                          options=us.OutputErrorOptions(check_identifiability=False))
    assert not fit.success and "a1" in fit.message and "a2" in fit.message
    assert not fit.identifiability.identified
