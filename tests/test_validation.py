"""The shared validators of names and state-space models (unsteady_ss._validation).

Each refusal names the argument and says what was expected; the references
are the inputs themselves (what a valid call returns is what was given, in
order, as a tuple, or the very model).
"""

import control
import numpy as np
import pytest

from unsteady_ss._validation import as_instance, as_names, as_statespace, as_uniform_times


def test_as_names_returns_the_names_in_order_as_a_tuple():
    assert as_names(["b", "a"], "outputs") == ("b", "a")
    assert as_names(("x",), "outputs") == ("x",)
    assert as_names((n for n in ["u", "q"]), "outputs") == ("u", "q")  # any iterable of str
    assert as_names([], "outputs") == ()  # emptiness is the caller's rule
    assert as_names(["a", "a"], "inputs", distinct=False) == ("a", "a")
    assert as_names(["q", "u"], "outputs", choices=("u", "q", "theta")) == ("q", "u")


@pytest.mark.parametrize("value, error, match", [
    # list("ab") would be the names "a" and "b": a string alone is refused
    ("ab", TypeError, r"outputs must be a list of names \(a sequence of str, not one str\); "
                      r"got 'ab'"),
    (b"ab", TypeError, "outputs must be a list of names"),
    (3, TypeError, "outputs must be a list of names"),
    (None, TypeError, "outputs must be a list of names"),
    (["u", 2], TypeError, "outputs must be a nonempty string at every position; got 2 at "
                          "position 1"),
    (["u", ""], TypeError, "outputs must be a nonempty string at every position; got '' at "
                           "position 1"),
    (["u", "w"], ValueError, "outputs must be one of 'u', 'q'; got 'w'"),
    (["q", "u", "q", "u", "u"], ValueError,
     r"outputs must be distinct: outputs names \['q', 'u'\] more than once"),
])
def test_as_names_refuses_naming_the_argument_the_choices_and_the_repeats(value, error, match):
    with pytest.raises(error, match=match):
        as_names(value, "outputs", choices=("u", "q"))


def test_as_statespace_passes_a_model_and_refuses_other_things():
    sys = control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]])
    assert as_statespace(sys) is sys
    gain = control.ss([], [], [], [[2.0]])  # dt None (unspecified): continuous for python-control
    assert as_statespace(gain, "gain") is gain
    discrete = control.c2d(sys, 0.1)
    assert as_statespace(discrete, continuous=False) is discrete
    with pytest.raises(ValueError, match=r"model must be continuous-time .*got dt = 0.1"):
        as_statespace(discrete, "model")
    with pytest.raises(TypeError, match="model must be a control.StateSpace; got TransferFunction"):
        as_statespace(control.tf([1.0], [1.0, 1.0]), "model")
    with pytest.raises(TypeError, match="sys must be a control.StateSpace; got ndarray"):
        as_statespace(np.eye(2))


def test_as_instance_passes_the_value_and_names_the_expected_classes():
    sys = control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]])
    assert as_instance(sys, "sys", control.StateSpace) is sys
    assert as_instance(True, "flag", int) is True  # isinstance's rule: a bool is an int
    with pytest.raises(TypeError, match="aircraft must be an Aircraft; got str"):
        as_instance("navion", "aircraft", type("Aircraft", (), {}))
    with pytest.raises(TypeError, match="model must be a StateSpace or a TransferFunction; "
                                        "got ndarray"):
        as_instance(np.eye(2), "model", (control.StateSpace, control.TransferFunction))


def test_as_uniform_times_returns_uniform_times_and_refuses_others():
    t = np.arange(5) * 0.1  # spacings 0.1 to rounding, far below the tolerance
    out = as_uniform_times(list(t), "timepts")
    assert out.dtype == float and np.array_equal(out, t)
    assert np.array_equal(as_uniform_times(t + 2.0, "time", from_zero=False), t + 2.0)
    with pytest.raises(ValueError, match=r"timepts must start at 0; got 2.0"):
        as_uniform_times(t + 2.0, "timepts")
    with pytest.raises(ValueError, match=r"timepts must be uniformly spaced \(to 1e-09 of the "
                                         r"mean spacing\); got spacings from 0.25 to 0.5"):
        as_uniform_times([0.0, 0.25, 0.75], "timepts")  # exact binary spacings
    with pytest.raises(ValueError, match="timepts must hold at least 3 samples; got 2"):
        as_uniform_times([0.0, 0.1], "timepts", min_length=3)
    with pytest.raises(ValueError, match="timepts must be strictly increasing"):
        as_uniform_times([0.0, 0.2, 0.1], "timepts")
