"""Tests of the parameter layout of the output-error estimator.

Reference: the layout written out by hand for a small case (2 system
parameters, 2 manoeuvres, 2 initial states and 1 bias each): the vector
``[p0, p1, x0a, x0b, bias | x0a, x0b, bias]``, its labels and the columns
of the sensitivity matrix.
"""

import numpy as np
import pytest

from unsteady_ss._validation import as_names
from unsteady_ss.identification import Nuisance
from unsteady_ss.identification._parameters import (
    ParameterLayout,
    bias_outputs,
    parse_bounds,
)

LAYOUT = ParameterLayout(["p0", "p1"], ["alpha", "q", "theta"], 2, initial_states=["w", "q"],
                         bias_outputs=["q"], low=[0.0, -np.inf], high=[np.inf, 5.0])
# by hand: p0, p1 | manoeuvre 0: x0[w], x0[q], bias[q] | manoeuvre 1: the same
VECTOR = np.array([1.0, 2.0, 0.1, 0.2, 0.03, -0.1, -0.2, -0.03])


def test_sizes_and_labels_written_out():
    assert (LAYOUT.n_model, LAYOUT.n_x0, LAYOUT.n_bias, LAYOUT.n_total) == (2, 2, 1, 8)
    assert LAYOUT.labels == [
        "p0", "p1",
        "x0[w] of manoeuvre 0", "x0[q] of manoeuvre 0", "bias[q] of manoeuvre 0",
        "x0[w] of manoeuvre 1", "x0[q] of manoeuvre 1", "bias[q] of manoeuvre 1"]
    assert [LAYOUT.offset(j) for j in range(2)] == [2, 5]


def test_pack_and_unpack_round_trip():
    vec = LAYOUT.pack([1.0, 2.0], initial_states=[[0.1, 0.2], [-0.1, -0.2]],
                      biases=[[0.03], [-0.03]])
    assert np.array_equal(vec, VECTOR)
    x0, bias = LAYOUT.unpack(vec, 1)
    assert np.array_equal(x0, [-0.1, -0.2])
    assert np.array_equal(bias, [0.0, -0.03, 0.0])  # only q is biased
    assert np.array_equal(LAYOUT.system(vec), [1.0, 2.0])
    assert LAYOUT.params(vec) == {"p0": 1.0, "p1": 2.0}
    assert [list(x) for x in LAYOUT.initial_state_estimates(vec)] == [[0.1, 0.2], [-0.1, -0.2]]
    assert LAYOUT.bias_estimates(vec) == [{"q": 0.03}, {"q": -0.03}]
    # the start: initial states and biases at zero
    assert np.array_equal(LAYOUT.pack([1.0, 2.0]), [1.0, 2.0, 0, 0, 0, 0, 0, 0])


def test_without_initial_states_and_biases():
    plain = ParameterLayout(["a"], ["y"], 3)
    assert plain.n_total == 1 and plain.labels == ["a"]
    x0, bias = plain.unpack(np.array([4.0]), 2)
    assert x0 is None and np.array_equal(bias, [0.0])
    assert plain.initial_state_estimates(np.array([4.0])) is None
    assert plain.bias_estimates(np.array([4.0])) is None


def test_bounds_hold_only_the_system_parameters():
    vec = np.array([-1.0, 9.0, -1e9, 1e9, 5.0, 0.0, 0.0, 0.0])
    clipped = np.clip(vec, LAYOUT.lower, LAYOUT.upper)  # the projection of the step
    assert np.array_equal(clipped, [0.0, 5.0, -1e9, 1e9, 5.0, 0.0, 0.0, 0.0])
    assert np.array_equal(LAYOUT.lower[:2], [0.0, -np.inf]) and np.all(LAYOUT.lower[2:] == -np.inf)
    assert np.array_equal(LAYOUT.upper[:2], [np.inf, 5.0]) and np.all(LAYOUT.upper[2:] == np.inf)


def test_embed_places_the_columns_by_hand():
    n = 4
    rng = np.random.default_rng(1)
    sens = [rng.normal(size=(n, 3)) for _ in range(4)]  # p0, p1, x0[w], x0[q]
    big = LAYOUT.embed(1, sens, n)
    expected = np.zeros((n, 3, 8))
    expected[:, :, 0], expected[:, :, 1] = sens[0], sens[1]
    expected[:, :, 5], expected[:, :, 6] = sens[2], sens[3]  # manoeuvre 1's x0 columns
    expected[:, 1, 7] = 1.0  # its bias on q moves q one for one
    assert np.array_equal(big, expected)


def test_parse_bounds():
    low, high = parse_bounds(["a", "b", "c"], {"a": (None, 2.0), "c": (-1, None)})
    assert np.array_equal(low, [-np.inf, -np.inf, -1.0])
    assert np.array_equal(high, [2.0, np.inf, np.inf])
    assert all(np.isinf(parse_bounds(["a"], None)[0]))
    with pytest.raises(ValueError, match="unknown parameter 'z'"):
        parse_bounds(["a"], {"z": (0, 1)})
    with pytest.raises(TypeError, match=r"bounds\['a'\] must be a pair"):
        parse_bounds(["a"], {"a": 1.0})
    with pytest.raises(ValueError, match=r"bounds\['a'\] must be finite"):
        parse_bounds(["a"], {"a": (0.0, np.inf)})
    with pytest.raises(ValueError, match="low < high"):
        parse_bounds(["a"], {"a": (1.0, 1.0)})


def test_bias_outputs():
    assert bias_outputs(True, ["a", "b"]) == ["a", "b"]
    assert bias_outputs(False, ["a", "b"]) == []
    assert bias_outputs(["b"], ["a", "b"]) == ["b"]
    assert bias_outputs(Nuisance(output_bias=np.True_).output_bias, ["a"]) == ["a"]
    with pytest.raises(ValueError, match=r"output_bias \(outputs used\) must be one of 'a', 'b'; "
                                         r"got 'c'"):
        bias_outputs(("c",), ["a", "b"])
    for bad in (None, 1.0, "a", np.zeros((2, 2))):  # the form is checked once, by Nuisance
        with pytest.raises(TypeError, match="output_bias must"):
            Nuisance(output_bias=bad)


def test_as_names():
    # the layer's names are checked by the shared validator (unsteady_ss._validation)
    assert as_names(("a", "b"), "outputs") == ("a", "b")
    assert as_names([], "outputs") == ()
    with pytest.raises(TypeError, match=r"outputs must be a list of names \(a sequence of str, "
                                        r"not one str\); got 'q'"):
        as_names("q", "outputs")
    with pytest.raises(TypeError, match="outputs must be a list of names .*got 1.0"):
        as_names(1.0, "outputs")
    with pytest.raises(TypeError, match=r"outputs must be a nonempty string at every position; "
                                        r"got \['q'\] at position 0"):
        as_names([["q"]], "outputs")


def test_state_bias_layout_written_out():
    # by hand: p0 | manoeuvre j: x0[w], x0[q], state_bias[w], state_bias[q], bias[q]
    per = ParameterLayout(["p0"], ["alpha", "q"], 2, initial_states=["w", "q"],
                          bias_outputs=["q"], state_biases=["w", "q"], state_bias_shared=False)
    assert per.labels == [
        "p0",
        "x0[w] of manoeuvre 0", "x0[q] of manoeuvre 0", "state_bias[w] of manoeuvre 0",
        "state_bias[q] of manoeuvre 0", "bias[q] of manoeuvre 0",
        "x0[w] of manoeuvre 1", "x0[q] of manoeuvre 1", "state_bias[w] of manoeuvre 1",
        "state_bias[q] of manoeuvre 1", "bias[q] of manoeuvre 1"]
    assert per.reported == [0, 3, 4, 8, 9]
    vec = np.arange(11.0)
    assert np.array_equal(per.state_bias_values(vec, 1), [8.0, 9.0])
    assert per.unpack(vec, 1)[1].tolist() == [0.0, 10.0]
    assert per.state_bias_estimates(vec) == [{"w": 3.0, "q": 4.0}, {"w": 8.0, "q": 9.0}]
    # shared: p0, state_bias[q] | manoeuvre j: bias[q]
    shared = ParameterLayout(["p0"], ["alpha", "q"], 2, bias_outputs=["q"], state_biases=["q"])
    assert shared.labels == ["p0", "state_bias[q]", "bias[q] of manoeuvre 0",
                             "bias[q] of manoeuvre 1"]
    assert shared.reported == [0, 1] and shared.state_bias_estimates(vec[:4]) == {"q": 1.0}
    assert shared.reported_params(vec[:4]) == {"p0": 0.0, "state_bias[q]": 1.0}
    # sensitivities: system, then state constants, then x0, placed in their columns
    big = shared.embed(1, [np.full((3, 2), 1.0), np.full((3, 2), 2.0)], 3)
    assert big[0, :, 1].tolist() == [2.0, 2.0] and big[0, :, 3].tolist() == [0.0, 1.0]
    assert not big[:, :, 2].any()
