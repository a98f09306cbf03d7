"""Errors of the identification layer that name the argument at fault.

Regressions of a review hunting misleading errors: each case below used to
raise a message that named no argument (or the wrong one), a KeyError, a
dataclass's TypeError, an IsADirectoryError, or, for a state list given as
a string or naming a state twice, returned an initial state built from its
characters or its first match.
"""

import dataclasses
import json

import control
import numpy as np
import pytest

from unsteady_ss import (
    FlightData,
    Nuisance,
    OutputErrorOptions,
    OutputErrorResult,
    output_error,
    read_flight_data,
)
from unsteady_ss._record import LOSSLESS, from_json, save_json, to_json
from unsteady_ss.identification._parameters import parse_bounds

T = np.arange(50) * 0.1
DATA = FlightData(T, {"u": np.sin(T)}, {"y": np.cos(T)}, initial_state={"x": 1.0})


def test_empty_bounds_name_the_parameter():
    with pytest.raises(ValueError, match=r"bounds\['b'\] must have low < high .*got \(2.0, 1.0\)"):
        parse_bounds(["a", "b"], {"a": (0.0, 1.0), "b": (2.0, 1.0)})


def test_an_empty_list_of_outputs_is_named():
    def builder(p):
        return control.ss([[p["a"]]], [[1.0]], [[1.0]], [[0.0]], inputs=["u"], outputs=["y"],
                          states=["x"])

    with pytest.raises(ValueError, match=r"^outputs must name at least one of \['y'\]; got none"):
        output_error(builder, {"a": -1.0}, DATA, outputs=[])


def test_model_inputs_names_an_unknown_input_and_refuses_a_string():
    with pytest.raises(ValueError, match=r"input_labels \(inputs of the data\) must be one of "
                                         r"'u'; got 'v'"):
        DATA.model_inputs(["v"])
    with pytest.raises(TypeError, match=r"input_labels .*must be a list of names"):
        DATA.model_inputs("u")


def test_initial_state_vector_refuses_a_string_and_a_repeated_state():
    data = FlightData(T, {"u": np.sin(T)}, {"y": np.cos(T)}, initial_state=[1.0, 2.0])
    with pytest.raises(TypeError, match="state_labels must be a list of names"):
        data.initial_state_vector("xy")  # list("xy") has the array's length
    with pytest.raises(ValueError, match=r"state_labels must be distinct: state_labels names "
                                         r"\['x'\] more than once"):
        DATA.initial_state_vector(["x", "x"])
    assert np.array_equal(DATA.initial_state_vector(["w", "x"]), [0.0, 1.0])


def test_flight_data_from_dict_names_missing_and_unknown_fields():
    doc = DATA.to_dict()
    with pytest.raises(ValueError, match=r"missing \['outputs'\]"):
        FlightData.from_dict({k: v for k, v in doc.items() if k != "outputs"})
    with pytest.raises(ValueError, match=r"unknown \['extra'\]"):
        FlightData.from_dict({**doc, "extra": 1})
    # the optional fields may be absent (a record saved without them)
    bare = FlightData.from_dict({k: v for k, v in doc.items() if k != "input_delays"})
    assert bare.input_delays is None and bare.initial_state == {"x": 1.0}


@pytest.mark.parametrize("key", ["__ndarray__", "__float__"])
def test_a_key_that_is_a_tag_of_the_json_form_is_refused_on_saving(key):
    value = {key: np.zeros(2)}
    # without the check it reads back as something else, or not at all
    with pytest.raises((TypeError, ValueError)):
        from_json(json.loads(json.dumps({key: to_json(np.zeros(2), object, encoding=LOSSLESS)})),
                  object, encoding=LOSSLESS)
    with pytest.raises(ValueError, match="reserved for the tags"):
        to_json(value, object, encoding=LOSSLESS)
    with pytest.raises(ValueError, match="reserved for the tags"):
        FlightData(T, {key: np.sin(T)}, {"y": np.cos(T)}).to_dict()


def test_saving_to_a_folder_is_named(tmp_path):
    with pytest.raises(ValueError, match="is a folder; give a file name"):
        save_json(tmp_path, {"a": 1})
    with pytest.raises(ValueError, match="is a folder"):
        _small_result().save(tmp_path)


def _small_result():
    """A made-up result of one parameter (its fields, not an estimate)."""
    return OutputErrorResult(
        params={"a": -1.0}, std={"a": 0.1}, std_corrected=None, corr=[[1.0]], cov=[[0.01]],
        names=["a"], noise_cov={"y": 1.0}, residuals=[{"y": np.zeros(3)}],
        fitted=[{"y": np.zeros(3)}], initial_states=None, biases=None, cost_history=[0.0],
        iterations=0, simulations=1, success=True, message="")


@pytest.mark.parametrize("name", ["ftol", "xtol"])
def test_a_convergence_tolerance_of_one_or_more_is_refused(name):
    # Regression (review): ftol = xtol = 5 "converged" after one step at
    # a point far from the optimum (relative changes are always below 5).
    def builder(p):
        return control.ss([[p["a"]]], [[1.0]], [[1.0]], [[0.0]], inputs=["u"], outputs=["y"],
                          states=["x"])

    with pytest.raises(ValueError, match=rf"{name} must be in \(0, 1\)"):
        output_error(builder, {"a": -1.0}, DATA, options=OutputErrorOptions(**{name: 1.0}))


def test_a_starting_model_with_nan_entries_names_initial():
    # Regression (review): numpy's LinAlgError "Array must not contain infs or NaNs"
    def builder(p):
        return control.ss([[np.nan if p["a"] < 0 else p["a"]]], [[1.0]], [[1.0]], [[0.0]],
                          inputs=["u"], outputs=["y"], states=["x"])

    with pytest.raises(ValueError, match="initial: the builder's model at the starting values "
                                         "has non-finite entries in A"):
        output_error(builder, {"a": -1.0}, DATA)


def test_a_parameter_the_builder_needs_but_initial_lacks_names_initial():
    # Regression (review): the builder's KeyError 'b' reached the caller as is
    def builder(p):
        return control.ss([[p["a"]]], [[p["b"]]], [[1.0]], [[0.0]], inputs=["u"],
                          outputs=["y"], states=["x"])

    with pytest.raises(ValueError, match=r"initial: the builder looks up 'b', which initial "
                                         r"does not name \(initial names \['a'\]\)"):
        output_error(builder, {"a": -1.0}, DATA)


def test_a_delimiter_that_is_no_string_is_named(tmp_path):
    # Regression (review): an array gave numpy's "truth value ... is ambiguous"
    path = tmp_path / "r.csv"
    path.write_text("t,de,q\n0,1,2\n0.1,1,2\n0.2,1,2\n", encoding="utf-8")
    with pytest.raises(ValueError, match="delimiter must be one of"):
        read_flight_data(path, {"t": "time", "de": "elevator", "q": "q"}, inputs=["elevator"],
                         delimiter=np.zeros((2, 2)))


def test_model_inputs_of_no_inputs_is_an_empty_matrix():
    # Regression (review): numpy's "need at least one array to concatenate"
    assert DATA.model_inputs([]).shape == (T.size, 0)


def test_a_damaged_array_tag_is_named():
    # Regression (review): a KeyError 'dtype'
    doc = {**DATA.to_dict(), "time": {"__ndarray__": T.tolist()}}
    with pytest.raises(ValueError, match="a tagged array must have the keys"):
        FlightData.from_dict(doc)


def test_a_result_equals_the_one_loaded_back(tmp_path):
    # Regression (review): == raised numpy's "truth value of an array with
    # more than one element is ambiguous" for a result and its copy.
    def builder(p):
        return control.ss([[p["a"]]], [[p["b"]]], [[1.0]], [[0.0]], inputs=["u"],
                          outputs=["y"], states=["x"])

    res = output_error(builder, {"a": -1.0, "b": 1.0}, DATA, estimate=Nuisance(output_bias=True))
    res.save(tmp_path / "r.json")
    back = OutputErrorResult.load(tmp_path / "r.json")
    assert back == res and back is not res
    assert back != dataclasses.replace(res, params={**res.params, "a": res.params["a"] + 1e-15})
    assert back != dataclasses.replace(res, corr=res.corr.astype(np.float32))
    assert res != "a result"
    # not hashable, as its docstring says (the dataclass decorator had
    # replaced the class's __hash__ = None by a field hash that failed on a dict)
    with pytest.raises(TypeError, match="unhashable type: 'OutputErrorResult'"):
        hash(res)


def test_a_builder_bound_that_is_no_pair_is_named():
    # Regression (review): tuple(1.0) raised "'float' object is not iterable"
    class Bounded:
        bounds = {"a": -1.5}

        def __call__(self, p):
            return control.ss([[p["a"]]], [[1.0]], [[1.0]], [[0.0]], inputs=["u"],
                              outputs=["y"], states=["x"])

    with pytest.raises(TypeError, match=r"builder.bounds\['a'\] must be a pair"):
        output_error(Bounded(), {"a": -1.0}, DATA)

    class Infinite(Bounded):  # the builder's bounds are checked as bounds=, under their own name
        bounds = {"a": (-np.inf, 0.0)}

    with pytest.raises(ValueError, match=r"builder.bounds\['a'\] must be finite"):
        output_error(Infinite(), {"a": -1.0}, DATA)


def test_a_flight_record_equals_the_one_rebuilt_from_its_dict():
    # Regression (review): FlightData compared by identity, so the record
    # that from_dict "rebuilds equal" compared unequal to the original.
    d = FlightData(T, {"u": np.sin(T)}, {"y": np.cos(T)}, initial_state={"x": 1.0},
                   input_delays={"u": 0.05})
    assert FlightData.from_dict(json.loads(json.dumps(d.to_dict()))) == d
    assert d != FlightData(T, {"u": np.sin(T)}, {"y": np.cos(T)}, initial_state={"x": 1.0})
    assert d != dataclasses.replace(d, outputs={"y": np.cos(T) + 1e-16})
    assert d != "a record"
