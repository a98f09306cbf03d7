"""Saved files of the identification layer that do not hold what they say.

Every file here is written by hand (``json.dumps`` of a document in the
lossless form that unsteady_ss._record's docstring defines, then doctored),
never by the code under test; each test says which defect it guards.
"""

import json
import math

import pytest

from unsteady_ss import FlightData, MonteCarloResult, OutputErrorResult


def _tagged(data, shape, dtype="<f8"):
    return {"__ndarray__": data, "dtype": dtype, "shape": shape}


def _result_document(**changes):
    """A result made by hand: one parameter, one output, one manoeuvre of two samples."""
    doc = {"format": "unsteady_ss.OutputErrorResult/1", "params": {"Cmq": -12.3},
           "std": {"Cmq": 0.4}, "std_corrected": None, "corr": _tagged([[1.0]], [1, 1]),
           "cov": _tagged([[0.16]], [1, 1]), "names": ["Cmq"], "noise_cov": {"q": 1e-6},
           "residuals": [{"q": _tagged([0.5, -0.5], [2])}],
           "fitted": [{"q": _tagged([1.0, 2.0], [2])}], "initial_states": None, "biases": None,
           "cost_history": [0.0], "iterations": 0, "simulations": 1, "success": True,
           "message": "made by hand", "extra": None, "state_biases": None, "history": []}
    return {**doc, **changes}


def _write(tmp_path, doc, name="file.json"):
    path = tmp_path / name
    path.write_text(json.dumps(doc), encoding="utf-8")
    return path


def test_the_hand_written_result_reads_as_written(tmp_path):
    # the reference of the doctored files below
    res = OutputErrorResult.load(_write(tmp_path, _result_document(
        state_biases=[{"u": 0.25}, {"u": -1}])))
    assert res.params == {"Cmq": -12.3} and res.success is True and res.names == ("Cmq",)
    assert res.residuals[0]["q"].tolist() == [0.5, -0.5]
    assert [dict(m) for m in res.state_biases] == [{"u": 0.25}, {"u": -1.0}]
    assert type(res.state_biases[1]["u"]) is float


@pytest.mark.parametrize("changes, error, message", [
    # a wrong type was refused naming the key but not the file it came from
    ({"params": "abc"}, ValueError, r"data\.params: expected an object; got str"),
    ({"success": "yes"}, ValueError, r"data\.success: expected true or false; got str"),
    ({"iterations": 1.5}, ValueError, r"data\.iterations: expected an integer; got float"),
    ({"residuals": [{"q": _tagged([0.5, -0.5], [2], "<U20000000")}]}, ValueError,
     r"data\.residuals\[0\]\['q'\]: a tagged array's dtype must be one of"),
    # state_biases (an object field) loaded whatever the file held
    ({"state_biases": "abc"}, TypeError,
     r"data: state_biases must be None, a mapping \{state: float\} or a sequence of such "
     r"mappings .*; got 'abc'"),
    ({"state_biases": [{"u": "0.25"}]}, TypeError,
     r"data: state_biases\[0\]\['u'\] must be a real number; got str"),
    ({"state_biases": {"u": True}}, TypeError,
     r"data: state_biases\['u'\] must be a real number; got bool"),
    ({"state_biases": [{"u": 0.25}, 5]}, TypeError,
     r"data: state_biases\[1\] must be a mapping \{state: float\}; got int"),
    ({"state_biases": {"": 0.25}}, TypeError,
     r"data: state_biases \(its state names\) must be a nonempty string at every position; "
     r"got '' at position 0"),
    # estimates of parameters that the names do not list, a covariance of another size
    ({"names": ["Cmq", "Cmde"]}, ValueError,
     r"data: params names \['Cmq'\], not the parameters of names \['Cmde', 'Cmq'\]"),
    ({"std": {"Cma": 0.4}}, ValueError, r"data: std names \['Cma'\], not the parameters of names "
                                        r"\['Cmq'\]"),
    ({"cov": _tagged([[1.0, 0.0], [0.0, 1.0]], [2, 2])}, ValueError,
     r"data: cov must have the shape \(1, 1\) of the 1 names; got \(2, 2\)"),
])
def test_a_result_file_of_wrong_fields_is_refused_naming_the_file_and_the_key(
        tmp_path, changes, error, message):
    path = _write(tmp_path, _result_document(**changes), "fit.json")
    with pytest.raises(error, match=r"path '.*fit\.json' does not hold an? OutputErrorResult: "
                                    + message):
        OutputErrorResult.load(path)


def test_a_result_of_state_biases_not_keyed_by_names_is_refused():
    # made in Python (a file's keys are strings): a key that names no state
    doc = _result_document()
    kwargs = {k: v for k, v in doc.items() if k != "format"}
    kwargs.update(corr=[[1.0]], cov=[[0.16]], residuals=(), fitted=(), state_biases={1: 0.5})
    with pytest.raises(TypeError, match=r"state_biases \(its state names\) must be a nonempty "
                                        r"string at every position; got 1 at position 0"):
        OutputErrorResult(**kwargs)


def test_a_truncated_result_file_is_refused_naming_the_file_line_and_column(tmp_path):
    text = json.dumps(_result_document())
    (tmp_path / "fit.json").write_text(text[:60], encoding="utf-8")
    with pytest.raises(ValueError, match=r"path '.*fit\.json' is not JSON: .*line 1 column \d+"):
        OutputErrorResult.load(tmp_path / "fit.json")


def _flight_document(time=None):
    return {"format": "unsteady_ss.FlightData/1",
            "time": time or _tagged([0.0, 0.1, 0.2], [3]),
            "inputs": {"elevator": _tagged([0.0, 1.0, 0.0], [3])},
            "outputs": {"q": _tagged([0.0, 0.1, 0.2], [3])},
            "initial_state": None, "input_delays": None}


@pytest.mark.parametrize("time, message", [
    # the dtype was handed to numpy as the file said: 80 MB an element
    (_tagged([0.0, 0.1, 0.2], [3], "<U20000000"), r"data\.time: a tagged array's dtype must be"),
    (_tagged([0.0, 0.1, 0.2], [-1]), r"data\.time: a tagged array's shape must be a list of "
                                     r"integers >= 0; got \[-1\]"),  # numpy inferred it
])
def test_a_flight_data_file_of_a_doctored_array_is_refused(tmp_path, time, message):
    assert FlightData.load(_write(tmp_path, _flight_document())).time.tolist() == [0.0, 0.1, 0.2]
    with pytest.raises(ValueError, match=r"path '.*file\.json' does not hold a FlightData: "
                                         + message):
        FlightData.load(_write(tmp_path, _flight_document(time)))


def _study_document(*rows):
    """A Monte-Carlo study of `rows` ``(seed, estimate, std)``, all converged, its summary."""
    est = [a for _, a, _ in rows]
    mean = sum(est) / len(est)
    sample_std = math.sqrt(sum((a - mean) ** 2 for a in est) / (len(est) - 1))
    return {"format": "unsteady_ss.MonteCarloResult/1",
            "runs": [{"seed": s, "success": True, "params": {"a": a}, "std": {"a": sd},
                      "message": "converged"} for s, a, sd in rows],
            "truth": None,
            "summary": {"a": {"mean": mean, "sample_std": sample_std,
                              "mean_cr_std": sum(sd for *_, sd in rows) / len(rows),
                              "n": len(rows), "true": None, "bias": None}}}


@pytest.mark.parametrize("rows, message", [
    # a seed twice: one seed's noise counted twice in the scatter
    (((1, 1.0, 0.5), (2, 2.0, 0.5), (1, 1.0, 0.5)),
     r"data: runs \(their seeds\) must be distinct \(each run is the estimate of one seed; "
     r"a repeated seed repeats its noise\): runs \(their seeds\) names \[1\] more than once"),
    # a negative standard deviation was averaged into the mean Cramér-Rao bound
    (((1, 1.0, 0.5), (2, 2.0, -0.5)),
     r"data\.runs\[1\]: std\['a'\] must be >= 0 \(or nan\); got -0\.5"),
])
def test_a_study_file_of_inconsistent_rows_is_refused(tmp_path, rows, message):
    good = MonteCarloResult.load(_write(tmp_path, _study_document((1, 1.0, 0.5), (2, 2.0, 0.5))))
    assert good.seeds == [1, 2] and good.summary["a"].mean == 1.5
    with pytest.raises(ValueError, match=r"path '.*file\.json' does not hold a MonteCarloResult: "
                                         + message):
        MonteCarloResult.load(_write(tmp_path, _study_document(*rows)))


def test_a_study_row_of_other_parameters_is_refused_naming_the_file(tmp_path):
    doc = _study_document((1, 1.0, 0.5), (2, 2.0, 0.5))
    doc["runs"][1]["params"] = {"b": 2.0}  # a row whose parameters differ from the others'
    with pytest.raises(ValueError, match=r"path '.*file\.json' does not hold a MonteCarloResult: "
                                         r"data: runs\[1\] names other parameters than runs\[0\]"):
        MonteCarloResult.load(_write(tmp_path, doc))
    doc["runs"][1]["params"] = {"a": 2.0, "b": 2.0}  # lengths that disagree with std's
    with pytest.raises(ValueError, match=r"runs\[1\] names other parameters than runs\[0\]: "
                                         r"\['a', 'b'\] \(std \['a'\]\)"):
        MonteCarloResult.load(_write(tmp_path, doc))
