"""The paper's Monte-Carlo study record: one MonteCarloResult per case and input, strict JSON.

Reference: the definition of the bias (mean - true, with Table 1's true
values) and the results written and read back through JSON.
"""

import json
import math

import pytest

import unsteady_ss as us
from unsteady_ss import MonteCarloResult, MonteCarloRun
from unsteady_ss.paper import experiment as ex

CASE = "quasisteady_on_quasisteady"


@pytest.fixture(scope="module")
def study():
    return ex.monte_carlo([1, 2], cases=(CASE,), input_kinds=("3211", "pulse"), workers=0,
                          progress=False)


def test_the_study_holds_one_result_per_case_and_input(study):
    assert isinstance(study, ex.MonteCarloStudy)
    assert list(study.results) == [(CASE, "3211"), (CASE, "pulse")]
    result = study.results[(CASE, "3211")]
    assert isinstance(result, MonteCarloResult) and result.seeds == [1, 2]
    s = result.summary["Cmq"]
    truth = us.LongitudinalModel(us.navion(), "quasisteady").values(["Cmq"])["Cmq"]
    assert s.true == truth
    assert s.bias == pytest.approx(s.mean - s.true, rel=1e-12, abs=1e-15)
    assert study.failed == []
    with pytest.raises(TypeError):
        study.results[(CASE, "3211")] = result  # read-only


def test_the_study_round_trips_through_json_bit_for_bit(study, tmp_path):
    text = json.dumps(study.to_dict(), allow_nan=False)  # strict JSON
    back = ex.MonteCarloStudy.from_dict(json.loads(text))
    assert back == study
    for key, result in study.results.items():
        for name, s in result.summary.items():
            assert back.results[key].summary[name].mean == s.mean
    study.save(tmp_path / "mc.json")
    assert ex.MonteCarloStudy.load(tmp_path / "mc.json") == study
    pytest.importorskip("pandas")
    frame = study.to_pandas()
    assert frame.loc[(CASE, "pulse", "Cmq"), "n"] == 2


def test_failed_runs_are_named_by_case_input_and_seed():
    runs = [MonteCarloRun(7, False, {"Cmq": 1.0}, {"Cmq": math.nan}, "stopped")]
    study = ex.MonteCarloStudy({("a", "3211"): MonteCarloResult(runs, {"Cmq": 1.0})})
    assert study.failed == [("a", "3211", 7)]
    back = ex.MonteCarloStudy.from_dict(json.loads(json.dumps(study.to_dict(),
                                                              allow_nan=False)))
    assert back == study and math.isnan(back.results[("a", "3211")].summary["Cmq"].mean)


@pytest.mark.parametrize("edit, message", [
    # a key without its input kind was read as the kind ""
    (lambda d: d.update(results={"a": d["results"]["a/3211"]}),
     r"results: keys must be tuples of 2 nonempty str without '/'; got \('a',\)"),
    (lambda d: d.update(results={"a/b/3211": d["results"]["a/3211"]}),
     r"results: keys must be tuples of 2 .*; got \('a', 'b', '3211'\)"),
    (lambda d: d.update(results=[]), r"data\.results: expected an object"),
    (lambda d: d.update(format="other"), "format"),
])
def test_a_study_document_with_wrong_keys_is_refused(edit, message):
    runs = [MonteCarloRun(4, True, {"Cmq": 1.0}, {"Cmq": 0.1}, "converged")]
    data = json.loads(json.dumps(ex.MonteCarloStudy(
        {("a", "3211"): MonteCarloResult(runs)}).to_dict(), allow_nan=False))
    edit(data)
    with pytest.raises(ValueError, match=message):
        ex.MonteCarloStudy.from_dict(data)


@pytest.mark.parametrize("key", [("a/b", "3211"), ("a", ""), "a/3211", ("a", "3211", "x")])
def test_keys_its_json_form_cannot_hold_are_refused(key):
    # ("a/b", "3211") would be written as "a/b/3211", which cannot be read back
    runs = [MonteCarloRun(4, True, {"Cmq": 1.0}, {"Cmq": 0.1}, "converged")]
    with pytest.raises(ValueError, match="keys must be"):
        ex.MonteCarloStudy({key: MonteCarloResult(runs)})


def test_the_study_file_keys_its_results_by_case_slash_input():
    # reference: the codec's form of a dict[tuple[str, str], X] field (the
    # names joined by "/") and of a nested record (its fields, no format tag)
    runs = [MonteCarloRun(4, True, {"Cmq": 1.0}, {"Cmq": 0.1}, "converged")]
    doc = ex.MonteCarloStudy({("a", "3211"): MonteCarloResult(runs)}).to_dict()
    assert doc["format"] == ex.MONTE_CARLO_STUDY_FORMAT and list(doc["results"]) == ["a/3211"]
    assert doc["results"]["a/3211"] == {k: v for k, v in MonteCarloResult(runs).to_dict().items()
                                        if k != "format"}
