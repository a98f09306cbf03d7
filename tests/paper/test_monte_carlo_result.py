"""The Monte-Carlo result: a read-only mapping with a strict-JSON form (issue 11, item 8)."""

import json
import math

import pytest

from unsteady_ss.paper import experiment as ex
from unsteady_ss.paper._monte_carlo_result import MONTE_CARLO_FORMAT, MonteCarloResult

CASE = "quasisteady_on_quasisteady"


@pytest.fixture(scope="module")
def result():
    return ex.monte_carlo([1, 2], cases=(CASE,), input_kinds=("3211", "pulse"), workers=0,
                          progress=False)


def test_monte_carlo_result_reads_like_the_former_dict(result):
    assert isinstance(result, MonteCarloResult)
    assert set(result) == {"failed", (CASE, "3211"), (CASE, "pulse")}
    row = result[(CASE, "3211")]["Cmq"]
    assert set(row) == {"true", "mean", "bias", "sample_std", "mean_cr_std", "n"}
    # reference: the definition of the bias, mean - true
    assert row["bias"] == pytest.approx(row["mean"] - row["true"], rel=1e-12, abs=1e-15)
    with pytest.raises(TypeError):
        result[(CASE, "3211")]["Cmq"] = {}  # read-only


def test_monte_carlo_result_round_trips_through_json_bit_for_bit(result, tmp_path):
    text = json.dumps(result.to_dict(), allow_nan=False)  # strict JSON
    back = MonteCarloResult.from_dict(json.loads(text))
    for key in result:
        if key == "failed":
            assert back[key] == result[key]
            continue
        for name, row in result[key].items():
            for field, value in row.items():
                other = back[key][name][field]
                assert other == value or (math.isnan(value) and math.isnan(other))
    result.save(tmp_path / "mc.json")
    again = MonteCarloResult.load(tmp_path / "mc.json")
    assert again.to_dict() == result.to_dict()


def test_monte_carlo_result_keeps_non_finite_numbers_and_failed_runs():
    rows = {("a", "3211"): {"Cmq": {"true": 1.0, "mean": float("nan"), "bias": float("nan"),
                                    "sample_std": float("inf"), "mean_cr_std": 0.5, "n": 0}}}
    res = MonteCarloResult(rows, [("a", "3211", 7)])
    back = MonteCarloResult.from_dict(json.loads(json.dumps(res.to_dict(), allow_nan=False)))
    row = back[("a", "3211")]["Cmq"]
    assert math.isnan(row["mean"]) and row["sample_std"] == math.inf and row["n"] == 0
    assert back["failed"] == [("a", "3211", 7)]


def test_monte_carlo_result_refuses_other_documents(tmp_path):
    with pytest.raises(ValueError, match=f"format {MONTE_CARLO_FORMAT!r}"):
        MonteCarloResult.from_dict({"format": "other"})
    (tmp_path / "bad.json").write_text("{", encoding="utf-8")
    with pytest.raises(ValueError, match="is not JSON"):
        MonteCarloResult.load(tmp_path / "bad.json")
    with pytest.raises(ValueError, match="cannot be read"):
        MonteCarloResult.load(tmp_path / "missing.json")
    bad = MonteCarloResult({("a", "b"): {"p": {"true": 1.0}}}, [])
    with pytest.raises(ValueError, match="expected"):
        MonteCarloResult.from_dict(bad.to_dict())


def _document():
    row = {"true": 1.0, "mean": 1.1, "bias": 0.1, "sample_std": 0.2, "mean_cr_std": 0.1, "n": 3}
    res = MonteCarloResult({("a", "3211"): {"Cmq": row}}, [("a", "3211", 4)])
    return json.loads(json.dumps(res.to_dict(), allow_nan=False))


@pytest.mark.parametrize("edit, message", [
    # a key without its input kind was read as the kind ""
    (lambda d: d.update(cases={"a": d["cases"]["a/3211"]}), "case/input_kind"),
    (lambda d: d.update(cases={"a/b/3211": d["cases"]["a/3211"]}), "case/input_kind"),
    # a fractional count and a seed 1.7 (read as 1) or True were taken as given
    (lambda d: d["cases"]["a/3211"]["Cmq"].update(n=2.5), "n must be an integer"),
    (lambda d: d["cases"]["a/3211"]["Cmq"].update(mean="1.1"), "mean must be a number"),
    (lambda d: d["cases"]["a/3211"]["Cmq"].update(bias=True), "bias must be a number"),
    (lambda d: d["failed"][0].update(seed=1.7), r"failed'\]\[0\]"),
    (lambda d: d["failed"][0].update(seed=True), r"failed'\]\[0\]"),
    (lambda d: d["failed"][0].pop("input_kind"), r"failed'\]\[0\]"),
    (lambda d: d.update(failed={"a": 1}), r"data\['failed'\] must be a list"),
    (lambda d: d.update(cases=[]), r"data\['cases'\] must be a dict"),
])
def test_monte_carlo_result_refuses_a_document_with_wrong_keys_or_values(edit, message):
    data = _document()
    assert MonteCarloResult.from_dict(data)["failed"] == [("a", "3211", 4)]  # as written
    edit(data)
    with pytest.raises(ValueError, match=message):
        MonteCarloResult.from_dict(data)


@pytest.mark.parametrize("key", [("a/b", "3211"), ("a", ""), "a/3211", ("a", "3211", "x")])
def test_monte_carlo_result_refuses_keys_its_json_form_cannot_hold(key):
    # was: ("a/b", "3211") written as "a/b/3211", which cannot be read back
    # as it was (split at its first "/" it gave the case "a", the kind "b/3211")
    row = {"true": 1.0, "mean": 1.1, "bias": 0.1, "sample_std": 0.2, "mean_cr_std": 0.1, "n": 3}
    with pytest.raises(ValueError, match="keys must be"):
        MonteCarloResult({key: {"Cmq": row}}, [])


def test_a_result_read_back_equals_the_one_written_even_with_nan_rows():
    # was: False for a bit-identical round trip, since nan != nan (and True for
    # the object itself only because dict comparison tries identity first)
    rows = {("a", "3211"): {"Cmq": {"true": 1.0, "mean": float("nan"), "bias": float("nan"),
                                    "sample_std": float("nan"), "mean_cr_std": 0.5, "n": 0}}}
    res = MonteCarloResult(rows, [("a", "3211", 2)])
    back = MonteCarloResult.from_dict(json.loads(json.dumps(res.to_dict(), allow_nan=False)))
    assert back == res and not back != res
    other = MonteCarloResult({("a", "3211"): {"Cmq": {**rows[("a", "3211")]["Cmq"], "n": 1}}},
                             [("a", "3211", 2)])
    assert other != res
    assert MonteCarloResult(rows, []) != res  # the failed runs count too
