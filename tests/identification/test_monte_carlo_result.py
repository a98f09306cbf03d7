"""The Monte-Carlo result record: its summary follows from its runs; strict JSON, read back equal.

Reference: the statistics of a small table written out by hand (mean,
sample standard deviation with ddof = 1, mean bound, bias = mean - true).
"""

import json
import math

import pytest

from unsteady_ss import MonteCarloResult, MonteCarloRun
from unsteady_ss.identification._monte_carlo_result import MONTE_CARLO_FORMAT

RUNS = [MonteCarloRun(1, True, {"Cmq": -18.0}, {"Cmq": 0.5}, "converged"),
        MonteCarloRun(2, True, {"Cmq": -17.0}, {"Cmq": 0.7}, "converged"),
        MonteCarloRun(4, False, {"Cmq": 99.0}, {"Cmq": math.nan}, "no step lowers the cost")]


def test_the_summary_is_the_statistics_of_the_converged_runs():
    res = MonteCarloResult(RUNS, {"Cmq": -18.1})
    s = res.summary["Cmq"]
    assert (s.n, s.mean, s.mean_cr_std) == (2, -17.5, 0.6)
    assert s.sample_std == pytest.approx(math.sqrt(0.5), rel=1e-15)  # (0.25 + 0.25) / 1
    assert s.bias == pytest.approx(0.6, rel=1e-12) and s.true == -18.1
    assert res.failed == [4] and res.seeds == [1, 2, 4]
    with pytest.raises(TypeError):
        res.runs[0].params["Cmq"] = 0.0  # read-only


def test_non_finite_numbers_and_empty_summaries_read_back_bit_for_bit(tmp_path):
    only_failed = MonteCarloResult(RUNS[2:], {"Cmq": 1.0})
    s = only_failed.summary["Cmq"]
    assert s.n == 0 and math.isnan(s.mean) and math.isnan(s.bias) and math.isnan(s.sample_std)
    text = json.dumps(only_failed.to_dict(), allow_nan=False)  # strict JSON
    back = MonteCarloResult.from_dict(json.loads(text))
    assert back == only_failed and not back != only_failed  # nan equals itself here
    assert math.isnan(back.runs[0].std["Cmq"]) and back.failed == [4]
    one = MonteCarloResult(RUNS[:1])
    assert one.summary["Cmq"].n == 1 and math.isnan(one.summary["Cmq"].sample_std)
    one.save(tmp_path / "one.json")
    assert MonteCarloResult.load(tmp_path / "one.json") == one
    assert MonteCarloResult(RUNS[:2]) != MonteCarloResult(RUNS[:2], {"Cmq": 0.0})  # truth counts
    assert MonteCarloResult(RUNS) != MonteCarloResult(RUNS[:2])


def test_other_documents_are_refused(tmp_path):
    with pytest.raises(ValueError, match=f"format {MONTE_CARLO_FORMAT!r}"):
        MonteCarloResult.from_dict({"format": "other"})
    (tmp_path / "bad.json").write_text("{", encoding="utf-8")
    with pytest.raises(ValueError, match="is not JSON"):
        MonteCarloResult.load(tmp_path / "bad.json")
    with pytest.raises(ValueError, match="cannot be read"):
        MonteCarloResult.load(tmp_path / "missing.json")


def _document():
    res = MonteCarloResult(RUNS, {"Cmq": -18.1})
    return json.loads(json.dumps(res.to_dict(), allow_nan=False))


@pytest.mark.parametrize("edit, message", [
    # a fractional or boolean seed was taken as given
    (lambda d: d["runs"][0].update(seed=1.7), r"data\.runs\[0\]\.seed: expected an integer"),
    (lambda d: d["runs"][0].update(seed=True), r"data\.runs\[0\]\.seed: expected an integer"),
    (lambda d: d["runs"][1].update(success="yes"),
     r"data\.runs\[1\]\.success: expected true or false"),
    (lambda d: d["runs"][1]["params"].update(Cmq="1.1"),
     r"data\.runs\[1\]\.params\['Cmq'\]: expected a number"),
    (lambda d: d["runs"][1]["std"].update(Cmq=True),
     r"data\.runs\[1\]\.std\['Cmq'\]: expected a number"),
    (lambda d: d["runs"][0].pop("message"), r"data\.runs\[0\] must have the fields"),
    (lambda d: d["runs"][2]["params"].update(Cmde=1.0), r"runs\[2\] names other"),
    (lambda d: d.update(runs={"a": 1}), r"data\.runs: expected a list"),
    (lambda d: d.update(truth={"Cmq": "x"}), r"data\.truth\['Cmq'\]: expected a number"),
    # an edited summary no longer follows from the runs
    (lambda d: d["summary"]["Cmq"].update(mean=-17.4), "does not follow from"),
    (lambda d: d["runs"][0]["params"].update(Cmq=-18.5), "does not follow from"),
])
def test_a_document_with_wrong_fields_or_values_is_refused(edit, message):
    data = _document()
    assert MonteCarloResult.from_dict(data).failed == [4]  # as written
    edit(data)
    with pytest.raises(ValueError, match=message):
        MonteCarloResult.from_dict(data)


def test_the_file_is_the_record_codecs_lossless_form(tmp_path):
    # reference: the lossless encoding as unsteady_ss._record's docstring
    # defines it (format tag first, non-finite floats tagged, None as null),
    # written out here by hand; the summary of no converged run is all nan
    res = MonteCarloResult(RUNS[2:], {"Cmq": 1.0})
    nan = {"__float__": "nan"}
    res.save(tmp_path / "mc.json")
    assert json.loads((tmp_path / "mc.json").read_text(encoding="utf-8")) == {
        "format": MONTE_CARLO_FORMAT,
        "runs": [{"seed": 4, "success": False, "params": {"Cmq": 99.0}, "std": {"Cmq": nan},
                  "message": "no step lowers the cost"}],
        "truth": {"Cmq": 1.0},
        "summary": {"Cmq": {"mean": nan, "sample_std": nan, "mean_cr_std": nan, "n": 0,
                            "true": 1.0, "bias": nan}}}
    assert MonteCarloResult(RUNS[:1]).to_dict()["truth"] is None


@pytest.mark.parametrize("runs, message", [
    ([1], r"^runs\[0\]: expected MonteCarloRun; got int$"),
    ([RUNS[0], "x"], r"^runs\[1\]: expected MonteCarloRun; got str$"),
    (3, r"^runs must be a sequence; got 3$")])
def test_runs_that_are_not_monte_carlo_runs_are_refused_naming_the_run(runs, message):
    # the summary is not computed from them: the field check names the first wrong run
    with pytest.raises(TypeError, match=message):
        MonteCarloResult(runs)


def test_the_repr_counts_the_seeds_and_the_failed_runs():
    assert repr(MonteCarloResult(RUNS, {"Cmq": -18.1})) == (
        "MonteCarloResult(3 seeds, parameters=['Cmq'], failed=1)")
    assert repr(MonteCarloResult(RUNS[:2])) == (
        "MonteCarloResult(2 seeds, parameters=['Cmq'], failed=0)")


def test_runs_given_as_an_iterator_are_kept():
    # an iterator is read once: before, the summary was of its two runs and runs was ()
    runs = [MonteCarloRun(1, True, {"a": 1.0}, {"a": 0.1}, ""),
            MonteCarloRun(2, True, {"a": 2.0}, {"a": 0.1}, "")]
    from_iterator = MonteCarloResult(iter(runs))
    assert from_iterator.runs == tuple(runs) and from_iterator.seeds == [1, 2]
    assert from_iterator == MonteCarloResult(runs)
    assert from_iterator.summary["a"].n == 2 and from_iterator.summary["a"].mean == 1.5
