"""The builder contract and the names of the estimated vector: no silent wrong answer.

Regressions of a review hunting silent wrong answers in the identification
layer. Each case below used to return plausible estimates:

* a builder whose model runs in half-chord time (``time_base="half_chords"``,
  :func:`unsteady_ss.time_base_of`) was fitted to data in seconds, its
  rates read as rates per second;
* a model that names a signal twice (python-control then keeps one label
  for two rows) had its second output silently ignored;
* a builder whose states change name or order between calls had its
  known initial states and state-equation constants applied by the first
  model's order;
* a parameter named like another entry of the vector
  (``"state_bias[x]"``) merged with it in ``result.params``;
* a non-string parameter name was accepted (and the result could not be
  saved).

Reference: the first-order model ``x' = a x + b u``, ``y = x`` and its
exact response (``control.forced_response``); with the correct contract
the estimates are the true ``(a, b)`` (noise-free data give them back).
"""

import control
import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss import FlightData, Nuisance, output_error

T = np.arange(200) * 0.02
U = np.sign(np.sin(2.0 * T))
TRUE = {"a": -2.0, "b": 3.0}
START = {"a": -1.0, "b": 1.0}


def first_order(p):
    """``x' = a x + b u``, ``y = x`` (seconds)."""
    return control.ss([[p["a"]]], [[p["b"]]], [[1.0]], [[0.0]], inputs=["u"], outputs=["y"],
                      states=["x"])


DATA = FlightData(T, {"u": U}, {"y": control.forced_response(first_order(TRUE), T, U).outputs})


def test_the_reference_problem_gives_back_the_true_parameters():
    res = output_error(first_order, START, DATA)
    assert res.success
    assert res.params == pytest.approx(TRUE, rel=1e-6)


def test_a_model_in_half_chord_time_is_refused():
    def half_chords(p):
        sys = first_order(p)
        sys.time_base = us.HALF_CHORDS  # as the package's factories record it
        assert us.time_base_of(sys) == us.HALF_CHORDS
        return sys

    with pytest.raises(ValueError, match="builder's model runs in half-chord time"):
        output_error(half_chords, START, DATA)


def test_a_builder_that_switches_to_half_chord_time_is_refused():
    calls = []

    def switching(p):
        sys = first_order(p)
        calls.append(1)
        if len(calls) > 1:
            sys.time_base = us.HALF_CHORDS
        return sys

    with pytest.raises(ValueError, match="half-chord time"):
        output_error(switching, START, DATA)


@pytest.mark.parametrize("what", ["inputs", "outputs", "states"])
def test_a_model_that_names_a_signal_twice_is_refused(what):
    names = {"inputs": ["u"], "outputs": ["y"], "states": ["x"]}
    names[what] = [names[what][0]] * 2
    b = np.ones((1, len(names["inputs"])))
    c = np.ones((len(names["outputs"]), 1))

    def twice(p):
        a = p["a"] * np.eye(len(names["states"]))
        return control.ss(a, np.ones((a.shape[0], b.shape[1])), np.ones((c.shape[0], a.shape[0])),
                          np.zeros((c.shape[0], b.shape[1])), **names)

    with pytest.raises(ValueError, match=f"names each of its {what} once"):
        output_error(twice, {"a": -1.0}, DATA)


def test_a_builder_whose_states_change_between_calls_is_refused():
    calls = []

    def renaming(p):
        calls.append(1)
        sys = first_order(p)
        return sys if len(calls) == 1 else control.ss(sys.A, sys.B, sys.C, sys.D, inputs=["u"],
                                                      outputs=["y"], states=["z"])

    with pytest.raises(ValueError, match="same states in the same order"):
        output_error(renaming, START, DATA, estimate=Nuisance(state_bias=True))


def test_a_parameter_named_like_a_state_equation_constant_is_refused():
    def builder(p):
        return first_order({"a": p["a"], "b": p["state_bias[x]"]})

    with pytest.raises(ValueError, match=r"initial names the parameters \['state_bias\[x\]'\]"):
        output_error(builder, {"a": -1.0, "state_bias[x]": 1.0}, DATA,
                     estimate=Nuisance(state_bias=True))


def test_parameter_names_must_be_strings():
    with pytest.raises(TypeError, match=r"initial \(its parameter names\) must be a nonempty "
                                        r"string at every position; got 1"):
        output_error(lambda p: first_order({"a": p[1], "b": p["b"]}), {1: -1.0, "b": 1.0}, DATA)


def test_an_estimate_held_at_its_bound_is_reported():
    # Regression (review): an estimate on its bound came back as a plain
    # success, its Cramer-Rao standard deviation read as that of a free
    # estimate. Noise-free data: the free optimum is the truth a = -2, so
    # the bound a >= -1.5 holds the estimate at -1.5 exactly (projection).
    held = output_error(first_order, START, DATA, bounds={"a": (-1.5, 0.0)})
    assert held.params["a"] == -1.5
    assert any("held at their bounds (a = -1.5)" in w for w in held.extra.warnings)
    assert "held at their bounds" in held.message
    free = output_error(first_order, START, DATA, bounds={"a": (-5.0, -1.0)})
    assert free.params == pytest.approx(TRUE, rel=1e-6)
    assert not free.extra.warnings


def test_a_manoeuvre_given_twice_is_refused():
    # Regression (review): [data, data] counted the record twice, every
    # Cramer-Rao standard deviation sqrt(2) too small (the information
    # matrix is a sum over the samples).
    with pytest.raises(ValueError, match=r"data\[1\] holds the same samples as data\[0\]"):
        output_error(first_order, START, [DATA, DATA])
    copy = FlightData(DATA.time, dict(DATA.inputs), dict(DATA.outputs))
    with pytest.raises(ValueError, match=r"data\[2\] holds the same samples as data\[0\]"):
        output_error(first_order, START, [DATA, _shorter(DATA), copy])
    both = output_error(first_order, START, [DATA, _shorter(DATA)])
    assert both.params == pytest.approx(TRUE, rel=1e-6)
    # the same samples on a clock started elsewhere (a record re-read with
    # absolute times) count twice as well: the likelihood sees only samples and dt
    shifted = FlightData(DATA.time + 100.0, dict(DATA.inputs), dict(DATA.outputs))
    with pytest.raises(ValueError, match=r"data\[1\] holds the same samples as data\[0\]"):
        output_error(first_order, START, [DATA, shifted])
    # the same values at another sample interval are another manoeuvre
    slower = FlightData(2.0 * DATA.time, dict(DATA.inputs), dict(DATA.outputs))
    from unsteady_ss.identification._estimator import _same_record
    assert not _same_record(DATA, slower)


def _shorter(data):
    """The first 150 samples of `data`: another record of the same system."""
    return FlightData(data.time[:150], {k: v[:150] for k, v in data.inputs.items()},
                      {k: v[:150] for k, v in data.outputs.items()})


def test_an_output_only_a_later_manoeuvre_measures_is_not_silently_left_out():
    # Regression (review): by default the outputs are those of data[0]; a
    # model output that only data[1] measures was dropped without a word.
    def two_outputs(p):
        return control.ss([[p["a"]]], [[p["b"]]], [[1.0], [2.0]], [[0.0], [0.0]], inputs=["u"],
                          outputs=["y", "w"], states=["x"])

    y = DATA.outputs["y"]
    more = FlightData(T[:150], {"u": U[:150]}, {"y": y[:150], "w": 2.0 * y[:150]})
    with pytest.raises(ValueError, match=r"data\[1\] measures the model outputs \['w'\]"):
        output_error(two_outputs, START, [DATA, more])
    res = output_error(two_outputs, START, [DATA, more], outputs=["y"])
    assert res.params == pytest.approx(TRUE, rel=1e-6)


def test_an_input_of_the_data_that_the_model_does_not_take_is_refused():
    # Regression (review): a measured input the model lacks (a throttle
    # moving during the manoeuvre) was ignored, its effect fitted away
    # into the other parameters.
    data = FlightData(T, {"u": U, "throttle": np.cos(T)}, dict(DATA.outputs))
    with pytest.raises(ValueError, match=r"data\[0\] has the inputs \['throttle'\], which the "
                                         "model does not take"):
        output_error(first_order, START, data)


def test_an_input_of_the_data_held_at_zero_is_accepted():
    # Regression (review): a record's control held at trim (a throttle
    # column of zero perturbation, which no model output can depend on)
    # was refused like a moving one. Reference: the estimate from the same
    # record without that column, and the true parameters.
    data = FlightData(T, {"u": U, "throttle": np.zeros_like(T)}, dict(DATA.outputs))
    held = output_error(first_order, START, data)
    without = output_error(first_order, START, DATA)
    assert held.params == pytest.approx(without.params, rel=1e-12)
    assert held.params == pytest.approx(TRUE, rel=1e-6)
