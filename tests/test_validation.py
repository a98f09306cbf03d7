"""The shared validators of names and state-space models (unsteady_ss._validation).

Each refusal names the argument and says what was expected; the references
are the inputs themselves (what a valid call returns is what was given, in
order, as a tuple, or the very model).
"""

import re
from collections.abc import Callable, Mapping
from fractions import Fraction

import control
import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss._validation import (
    as_frequencies,
    as_finite_scalar,
    as_flag,
    as_float_array,
    as_in_interval,
    as_instance,
    as_keys,
    as_names,
    as_statespace,
    as_table,
    as_uniform_times,
    float_resolution,
    uniform_step,
)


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


def test_as_instance_passes_an_instance_and_refuses_naming_the_argument_and_the_class():
    value = [1.0]
    assert as_instance(value, "values", list) is value
    assert as_instance(True, "flag", int) is True  # isinstance's rule: a bool is an int
    assert as_instance(len, "function", Callable, "callable") is len
    with pytest.raises(TypeError, match=r"^geometry must be a dict; got str$"):
        as_instance("navion", "geometry", dict)
    with pytest.raises(TypeError, match=r"^gain must be an int or a float; got NoneType$"):
        as_instance(None, "gain", (int, float))
    with pytest.raises(TypeError, match=r"^regular must be callable; got float$"):
        as_instance(1.0, "regular", Callable, "callable")


def test_as_instance_passes_the_value_itself_and_refuses_naming_the_argument():
    given = {"a": 1.0}
    assert as_instance(given, "initial", Mapping) is given
    assert as_instance(len, "builder", Callable, "callable") is len
    assert as_instance(2.0, "x", (int, float)) == 2.0
    with pytest.raises(TypeError, match="builder must be callable; got int"):
        as_instance(3, "builder", Callable, "callable")
    with pytest.raises(TypeError, match="options must be a dict or a tuple; got str"):
        as_instance("a", "options", (dict, tuple))
    # emptiness is refused only when asked, and the message says that it was empty
    assert as_instance({}, "units", Mapping, "a dict") == {}
    with pytest.raises(TypeError, match=r"initial must be a nonempty dict \{name: value\}; got "
                                        r"an empty dict"):
        as_instance({}, "initial", Mapping, "a nonempty dict {name: value}", nonempty=True)
    with pytest.raises(TypeError, match="initial must be a nonempty dict; got list"):
        as_instance([1], "initial", Mapping, "a nonempty dict", nonempty=True)


@pytest.mark.parametrize("value, closed, expected", [
    (0.0, (True, False), 0.0), (0.5, (False, False), 0.5), (1, (True, True), 1.0),
    (np.float32(0.25), (False, True), 0.25),
])
def test_as_in_interval_passes_values_inside_as_floats(value, closed, expected):
    got = as_in_interval(value, "x", 0.0, 1.0, closed=closed)
    assert got == expected and type(got) is float


@pytest.mark.parametrize("value, closed, error, match", [
    # each end as the interval's notation says: a square bracket belongs to it
    (1.0, (False, False), ValueError, r"ftol must be in \(0, 1\) \(a relative change\); got 1.0"),
    (0.0, (False, False), ValueError, r"ftol must be in \(0, 1\) \(a relative change\); got 0.0"),
    (1.0, (True, False), ValueError, r"ftol must be in \[0, 1\) \(a relative change\); got 1.0"),
    (-0.5, (True, True), ValueError, r"ftol must be in \[0, 1\] \(a relative change\); got -0.5"),
    (np.nan, (True, True), ValueError, "ftol must be finite"),
    ("0.5", (True, True), TypeError, "ftol must be a real number; got str"),
])
def test_as_in_interval_refuses_naming_the_interval_and_its_ends(value, closed, error, match):
    with pytest.raises(error, match=match):
        as_in_interval(value, "ftol", 0.0, 1.0, closed=closed, detail="(a relative change)")


@pytest.mark.parametrize("value, dtype", [
    (np.bool_(True), "bool"), (np.array(True), "bool"),  # numpy's bool is no numbers.Real
    (np.complex128(0.1), "complex128"), (np.array(0.1 + 0j), "complex128"),
    (np.datetime64(1, "s"), "datetime64"),
])
def test_as_finite_scalar_refuses_a_numpy_scalar_of_no_real_dtype_naming_it(value, dtype):
    with pytest.raises(TypeError, match=rf"^dt must be a real number; got dtype {dtype}"):
        as_finite_scalar(value, "dt")
    # at a public face: the step of simulate (a complex step would drop its imaginary part)
    with pytest.raises(TypeError, match=rf"^dt must be a real number; got dtype {dtype}"):
        us.simulate([[-1.0]], [[1.0]], [[1.0]], [[0.0]], np.ones(3), value)


def test_as_uniform_times_passes_uniform_times_and_names_the_spacings_otherwise():
    t = as_uniform_times([0.0, 0.1, 0.2, 0.3], "time", min_length=3)
    assert t.dtype == float and t.tolist() == [0.0, 0.1, 0.2, 0.3]
    # decimal steps are not exact binary fractions: 1e-9 relative is uniform
    assert as_uniform_times(np.arange(100) * 0.02, "timepts").size == 100
    with pytest.raises(ValueError, match=r"time must be uniformly spaced \(to 1e-09 of the mean "
                                         r"spacing; a gap\?\); got spacings from 0.1 to 0.15"):
        as_uniform_times([0.0, 0.1, 0.25], "time", detail="a gap?")
    with pytest.raises(ValueError, match="time must hold at least 3 samples; got 2"):
        as_uniform_times([0.0, 0.1], "time", min_length=3)
    with pytest.raises(ValueError, match="time must be strictly increasing"):
        as_uniform_times([0.0, 0.2, 0.1], "time")


def test_as_instance_names_each_accepted_class():
    sys = control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]])
    assert as_instance(sys, "sys", control.StateSpace) is sys
    with pytest.raises(TypeError, match="aircraft must be an Aircraft; got str"):
        as_instance("navion", "aircraft", type("Aircraft", (), {}))
    with pytest.raises(TypeError, match="model must be a StateSpace or a TransferFunction; "
                                        "got ndarray"):
        as_instance(np.eye(2), "model", (control.StateSpace, control.TransferFunction))


def test_as_uniform_times_from_zero_refuses_a_late_start_and_passes_exact_binary_spacings():
    t = np.arange(5) * 0.1  # spacings 0.1 to rounding, far below the tolerance
    out = as_uniform_times(list(t), "timepts", from_zero=True)
    assert out.dtype == float and np.array_equal(out, t)
    assert np.array_equal(as_uniform_times(t + 2.0, "time"), t + 2.0)
    with pytest.raises(ValueError, match=r"timepts must start at 0; got 2.0"):
        as_uniform_times(t + 2.0, "timepts", from_zero=True)
    with pytest.raises(ValueError, match=r"timepts must be uniformly spaced \(to 1e-09 of the "
                                         r"mean spacing\); got spacings from 0.25 to 0.5"):
        as_uniform_times([0.0, 0.25, 0.75], "timepts")  # exact binary spacings


def test_as_names_nonempty_refuses_no_names_and_lists_the_choices():
    assert as_names([], "focus") == ()
    assert as_names(["a"], "focus", nonempty=True) == ("a",)
    with pytest.raises(ValueError, match=r"^focus must name at least one of \['a', 'b'\]; "
                                         r"got none$"):
        as_names((), "focus", ("a", "b"), nonempty=True)
    with pytest.raises(ValueError, match=r"^inputs must name at least one; got none$"):
        as_names(iter(()), "inputs", nonempty=True)


def test_uniform_times_allow_their_float64_resolution_and_negative_times_when_asked():
    # Unix time stamps (1.7e9 s) are held by float64 to 2**-22 s = 2.4e-7 s:
    # the nearest doubles of the exact 50 Hz grid have steps 0.02 s +- that,
    # 1e-5 of the step, and must count as uniform; a 1e-5 s jitter must not
    t = np.array([float(Fraction(1_700_000_000) + Fraction(k, 50)) for k in range(500)])
    assert np.ptp(np.diff(t)) >= 2.0**-22  # the steps do differ by the resolution
    assert abs(uniform_step(t) - 0.02) <= 2.0**-22 / 499 * 2
    jitter = t.copy()
    jitter[250] += 1e-5
    assert uniform_step(jitter) is None
    assert float_resolution(t) == 4 * np.finfo(float).eps * t[-1]
    pre = np.arange(-4, 8) * 0.05  # a record from before its trigger
    with pytest.raises(ValueError, match="must be >= 0"):
        as_uniform_times(pre, "time")
    np.testing.assert_array_equal(as_uniform_times(pre, "time", nonnegative=False), pre)
    # times that float64 holds to more than half their spacing are not uniform
    coarse = 1e16 + 8.0 * np.arange(10)  # held to 2 s, 4 eps |t| = 8.9 s > 4 s
    assert np.all(np.diff(coarse) == 8.0) and uniform_step(coarse) is None


@pytest.mark.parametrize("value", [10**400, [1.0, -(10**400)]])
def test_as_float_array_refuses_an_integer_beyond_a_float_naming_the_argument(value):
    # an int of more than 308 digits (a JSON file may hold one) raised an OverflowError
    with pytest.raises(ValueError, match=r"^initial_state must be finite; got an integer beyond "
                                         r"the range of a float$"):
        as_float_array(value, "initial_state")


# --- the schema reader of configuration tables -----------------------------
# The references: what each row's validator returns for the entry by itself
# (as_finite_scalar(2, ...) is 2.0), and the keys as written in the table.

_SCHEMA = {"gain": as_finite_scalar, "on?": as_flag,
           "limits?": {"*": as_finite_scalar},
           "sensor?": {"x": as_finite_scalar, "z?": as_finite_scalar}}


def test_as_table_returns_each_entry_as_its_validator_returns_it_in_the_tables_order():
    table = {"on": True, "gain": 2, "limits": {"low": -1, "high": np.float32(3.5)},
             "sensor": {"x": 1}}
    got = as_table(table, "", _SCHEMA)
    assert got == {"on": True, "gain": 2.0, "limits": {"low": -1.0, "high": 3.5},
                   "sensor": {"x": 1.0}}
    assert list(got) == list(table) and list(got["limits"]) == ["low", "high"]
    assert all(type(v) is float for v in got["limits"].values())


@pytest.mark.parametrize("table, error, match", [
    ({"gain": 2, "colour": 1}, ValueError,
     r"^unknown keys \['colour'\]; allowed are gain, on, limits, sensor$"),
    ({"on": True}, ValueError, r"^missing keys \['gain'\]$"),
    ({"gain": "2"}, TypeError, r"^gain must be a real number; got str$"),
    ({"gain": 2, "on": 1}, TypeError, r"^on must be True or False; got 1 \(int\)$"),
    ({"gain": 2, "limits": {"low": float("inf")}}, ValueError,
     r"^limits\['low'\] must be finite; got inf$"),
    ({"gain": 2, "limits": {}}, TypeError, r"^limits must be a nonempty table; got an empty dict$"),
    ({"gain": 2, "limits": [1.0]}, TypeError, r"^limits must be a nonempty table; got list$"),
    ({"gain": 2, "sensor": {"z": 1}}, ValueError, r"^missing keys \['x'\] in sensor$"),
    ({"gain": 2, "sensor": {"x": 1, "y": 2}}, ValueError,
     r"^unknown keys \['y'\] in sensor; allowed are x, z$"),
    ({"gain": 2, "sensor": {"x": None}}, TypeError,
     r"^sensor\.x must be a real number; got NoneType$"),
    ("gain = 2", TypeError, r"^the document must be a table; got str$"),
])
def test_as_table_refuses_naming_the_keys_path_and_what_it_expected(table, error, match):
    with pytest.raises(error, match=match):
        as_table(table, "", _SCHEMA)


def test_as_table_names_a_nested_table_by_its_path_from_the_given_name():
    with pytest.raises(TypeError, match=r"^config\.sensor\.z must be a real number; got str$"):
        as_table({"gain": 1, "sensor": {"x": 0, "z": "up"}}, "config", _SCHEMA)


def test_as_keys_joins_alternatives_and_names_no_place_for_a_document():
    allowed, required = ("density", "altitude", "airspeed"), (("density", "altitude"), "airspeed")
    assert as_keys({"altitude": 0.0, "airspeed": 50.0}, "[condition]", allowed, required) == {
        "altitude": 0.0, "airspeed": 50.0}
    with pytest.raises(ValueError, match=r"^missing keys \['density or altitude', 'airspeed'\]$"):
        as_keys({}, "", allowed, required)
    with pytest.raises(ValueError, match=r"^unknown keys \['mach', 'speed'\] in \[condition\]; "
                                         r"allowed are density, altitude, airspeed$"):
        as_keys({"speed": 1, "mach": 2, "airspeed": 3, "density": 1}, "[condition]", allowed,
                required)


@pytest.mark.parametrize("value, increasing, error, match", [
    ([1.0, 0.0], False, ValueError, r"omega must be > 0 \[rad/s\]; got 0.0"),
    ([-2.0, 1.0], True, ValueError, r"omega must be > 0 \[rad/s\]; got -2.0"),
    ([2.0, 1.0], True, ValueError, r"omega must be strictly increasing; got omega\[0\] = 2.0"),
    ([[1.0, 2.0]], False, ValueError, r"omega must have 1 dimension"),
    ("1", False, TypeError, r"omega must be real numbers; got a string"),
])
def test_as_frequencies_refuses_naming_the_argument_and_the_first_bad_frequency(
        value, increasing, error, match):
    with pytest.raises(error, match=match):
        as_frequencies(value, increasing=increasing)


def test_as_frequencies_passes_positive_frequencies_in_any_order_unless_asked():
    # reference: the values themselves, as float64 (no sorting, no copy of their order)
    assert as_frequencies([3, 1.0, 2.0]).tolist() == [3.0, 1.0, 2.0]
    assert as_frequencies(np.array([0.5, 4.0]), "w", increasing=True).dtype == np.float64


def test_as_sequence_gives_the_items_and_refuses_a_string_a_scalar_a_refused_type_and_a_length():
    # The reference: what tuple() of the iterables gives, and the rule the
    # faces state (a str is one value, never its letters).
    from unsteady_ss._validation import as_sequence
    assert as_sequence((x for x in (1, 2)), "v", "two numbers") == (1, 2)  # any iterable, once
    assert as_sequence(np.array([0.5, 1.0]), "band", "a pair", length=2) == (0.5, 1.0)
    assert as_sequence([], "v", "a list") == ()
    for value, got in (("ab", "'ab'"), (b"ab", "b'ab'"), (3.0, "3.0"), (np.float64(2), "2.0"),
                       (np.array(2.0), "2.0"), ({"a": 1}, "dict"), ([1, 2, 3], "3 items")):
        with pytest.raises(TypeError, match=f"^v must be a pair; got {re.escape(got)}$"):
            as_sequence(value, "v", "a pair", length=2, refused=(dict,))
    # a set's order is its hashes', a dict's items its keys: refused where the order is meant
    assert as_sequence({2.0}, "v", "one number") == (2.0,)
    for value, got in (({0.1, 2.0}, "set"), ({0.1: 1, 2.0: 2}, "dict")):
        with pytest.raises(TypeError, match=f"^v must be a pair; got {got}$"):
            as_sequence(value, "v", "a pair", length=2, ordered=True)


def test_as_sequence_nonempty_refuses_no_items_with_a_value_error_naming_the_argument():
    from unsteady_ss._validation import as_sequence
    assert as_sequence([3], "seeds", "a sequence", nonempty=True) == (3,)
    with pytest.raises(ValueError, match="^seeds must not be empty$"):
        as_sequence([], "seeds", "a sequence", nonempty=True)
    with pytest.raises(ValueError, match="^seeds must not be empty$"):
        as_sequence(iter(()), "seeds", "a sequence", nonempty=True)  # an exhausted iterable


def test_as_float_array_positive_refuses_zero_and_negatives_naming_the_first():
    # the reference: numpy's own comparison arr > 0, element by element
    values = np.array([[0.5, 2.0], [1e-300, 3.0]])
    np.testing.assert_array_equal(as_float_array(values, "w", positive=True), values)
    for bad, first in (([1.0, 0.0, -1.0], "0.0"), ([-2.0, 1.0], "-2.0"), (-0.0, "-0.0")):
        with pytest.raises(ValueError, match=f"^w must be > 0; got {re.escape(first)}$"):
            as_float_array(bad, "w", positive=True)
    with pytest.raises(ValueError, match="^w must be >= 0; got -1.0$"):
        as_float_array([0.0, -1.0], "w", nonnegative=True)  # zero passes, as before
    assert as_float_array(0.0, "w", nonnegative=True) == 0.0


@pytest.mark.parametrize(("value", "kwargs", "expected"), [
    ([0.0, 0.5], {"minimum": 0.0}, (0.0, 0.5)),
    (np.array([-3, 2]), {}, (-3.0, 2.0)),
    ((1e-9, 1e9), {"minimum": 0.0, "strict": True}, (1e-9, 1e9)),
])
def test_as_pair_passes_an_increasing_pair_as_floats(value, kwargs, expected):
    from unsteady_ss._validation import as_pair
    got = as_pair(value, "band", **kwargs)
    assert got == expected and all(type(x) is float for x in got)


@pytest.mark.parametrize(("value", "kwargs", "error", "match"), [
    ((2.0, 1.0), {}, ValueError, r"^band must satisfy low < high; got \(2.0, 1.0\)$"),
    ((1.0, 1.0), {}, ValueError, r"^band must satisfy low < high"),
    ((0.0, 1.0), {"minimum": 0.0, "strict": True}, ValueError,
     r"^band must satisfy 0 < low < high; got \(0.0, 1.0\)$"),
    ((-1.0, 1.0), {"minimum": 0.0}, ValueError, r"^band must satisfy 0 <= low < high"),
    ((0.0, 1.0), {"labels": ("start", "end"), "minimum": 0.5}, ValueError,
     r"^band must satisfy 0.5 <= start < end"),
    ((0.0, np.inf), {}, ValueError, r"^band must be finite; got inf$"),
    ((0.0, 1.0, 2.0), {}, TypeError, r"^band must be a pair \(low, high\); got 3 items$"),
    ({0.0, 1.0}, {}, TypeError, r"^band must be a pair \(low, high\); got set$"),
    ("ab", {}, TypeError, r"^band must be a pair \(low, high\); got 'ab'$"),
    ((0.0, "1"), {}, TypeError, r"^band must be a real number; got str$"),
])
def test_as_pair_refuses_naming_the_argument_and_the_order_it_needs(value, kwargs, error, match):
    from unsteady_ss._validation import as_pair
    with pytest.raises(error, match=match):
        as_pair(value, "band", **kwargs)
