"""results.json: its schema and its writer are derived from one set of records.

The tests show that the schema and the JSON cannot drift apart (every record
field is in both, and the written document has exactly the schema's keys),
that the derived schema catches the violations it is for, and how each kind
of annotation is written.
"""

import copy
import dataclasses
import json
import math
import typing
from collections.abc import Mapping

import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss import _record as records
from unsteady_ss.paper import figures, results
from unsteady_ss.paper import reproduce as reproduce_module
from unsteady_ss.paper.experiment import CASES, MonteCarloStudy, Table1


def _record_types(hint, seen=None):
    """Every record class reachable from the annotation `hint` through written fields."""
    seen = set() if seen is None else seen
    args = [a for a in typing.get_args(hint) if a is not Ellipsis]
    if args:
        for arg in args:
            _record_types(arg, seen)
    elif (isinstance(hint, type) and hint not in seen
          and (dataclasses.is_dataclass(hint) or hasattr(hint, "_fields"))):
        seen.add(hint)
        for _, sub, _ in records.written_fields(hint):
            _record_types(sub, seen)
    return seen


def _walk_record(value, document, path, seen):
    """Every written field of every record in `value` is a key of `document`, and vice versa."""
    if dataclasses.is_dataclass(value) or (isinstance(value, tuple) and hasattr(value, "_fields")):
        fields = records.written_fields(type(value))
        expected = {name for name, _, optional in fields
                    if not (optional and getattr(value, name) is None)}
        assert set(document) == expected, path
        seen.add(type(value))
        for name in expected:
            _walk_record(getattr(value, name), document[name], f"{path}.{name}", seen)
    elif isinstance(value, Mapping):
        assert set(document) == {str(k) for k in value}, path
        for k, v in value.items():
            _walk_record(v, document[str(k)], f"{path}.{k}", seen)
    elif isinstance(value, tuple) and value and not isinstance(value[0], (int, float, str)):
        for i, (v, d) in enumerate(zip(value, document, strict=True)):
            _walk_record(v, d, f"{path}[{i}]", seen)


@pytest.fixture(scope="module")
def document(produced):
    out, _, _ = produced
    return json.loads((out / "results.json").read_text())


def test_the_schema_is_derived_from_the_records():
    assert results.RESULTS_SCHEMA == records.json_schema(results.Results)
    assert reproduce_module.RESULTS_SCHEMA is results.RESULTS_SCHEMA
    assert reproduce_module.validate_results is results.validate_results
    # every written field of every record is a key of the schema at its place
    for cls in _record_types(results.Results):
        schema = records.json_schema(cls)
        for name, hint, optional in records.written_fields(cls):
            key = name + "?" if optional else name
            assert key in schema, f"{cls.__name__}.{name}"
            assert schema[key] == records.json_schema(hint)
        hidden = [f.name for f in dataclasses.fields(cls)
                  if not f.metadata.get(records.WRITTEN, True)] if dataclasses.is_dataclass(cls) \
            else []
        assert not [h for h in hidden if h in schema or h + "?" in schema]
    assert set(results.RESULTS_SCHEMA) == {"schema_version", "fig3", "constants",
                                           "jones_fehlner_indicial", "fig5", "fig6", "table1",
                                           "table2", "monte_carlo?", "modes_complete?",
                                           "table1_by_outputs?", "table2_by_outputs?",
                                           "unsteady_identifiability?", "gust?", "gust_loads?",
                                           "lateral?", "frequency_domain?", "filter_error?"}


def test_the_written_document_has_exactly_the_schema_keys(document):
    assert results.validate_results(document, strict=True) == []
    assert document["schema_version"] == results.RESULTS_SCHEMA_VERSION
    # documented exclusions: written elsewhere or never written
    assert "constants" not in document["jones_fehlner_indicial"]
    assert "fitted_constants" not in document["constants"]
    assert "std_corrected" not in document["table1"]["unsteady_on_unsteady"]["Cmq"]
    assert "monte_carlo" not in document
    # the wing-lift model is written as an object of its three fields
    assert set(document["jones_fehlner_indicial"]["wing_lift"]["model"]) == {
        "final_value", "amplitudes", "rates"}


def test_every_field_of_the_figure_records_is_written():
    small = {
        "fig3": figures.fig3_data(n_points=11),
        "jones_fehlner_indicial": figures.jones_fehlner_indicial_data(n_points=61),
        "fig5": figures.fig5_data(n_points=11, orders=(1, 2)),
    }
    seen = set()
    for key, value in small.items():
        doc = records.to_json(value)
        assert records.validate(doc, results.RESULTS_SCHEMA[key], key, strict=True) == []
        _walk_record(value, doc, key, seen)
    assert {figures.Fig3Data, figures.EllipticWingCurves, figures.JonesDifference,
            figures.JonesFehlnerIndicialData, figures.WingLiftFit, figures.ConstantsCurves,
            figures.Fig5Data, figures.Fig5Methods, figures.TailLiftResponse,
            figures.StateSpaceSummary, figures.ErrorVsOrder} <= seen
    table = small["jones_fehlner_indicial"].constants
    doc = records.to_json(table)
    assert records.validate(doc, results.RESULTS_SCHEMA["constants"], strict=True) == []
    _walk_record(table, doc, "constants", seen)
    assert {figures.ConstantsTable, figures.ConstantsRow, figures.FitErrors,
            figures.ErrorStats, figures.FitWindow} <= seen


def test_the_derived_schema_catches_missing_keys_wrong_types_and_list_elements(document):
    broken = copy.deepcopy(document)
    del broken["fig5"]["omega"]
    del broken["fig6"]["verification"]["iterations"]
    broken["table1"]["unsteady_on_unsteady"]["Cmq"]["std"] = "small"
    broken["fig5"]["statespace"]["order"] = 9.5
    broken["fig3"]["s"][3] = "3.0"
    broken["fig6"]["models"]["unsteady"]["modes"]["modes"][1] = [1.0, 2.0]
    broken["fig5"]["error_vs_order"]["states"][0] = True
    broken["table2"]["correlation"][2][1] = {"r": 0.5}
    broken["fig3"]["curves"] = {}
    broken["constants"]["paper"]["errors"] = [0.1, 0.2]
    problems = results.validate_results(broken)
    expected = [
        "results.fig5: missing key 'omega'",
        "results.fig6.verification: missing key 'iterations'",
        "results.table1.unsteady_on_unsteady.Cmq.std: expected a number; got str",
        "results.fig5.statespace.order: expected an integer; got float",
        "results.fig3.s[3]: expected a number; got str",
        "results.fig6.models.unsteady.modes.modes[1]: expected an object; got list",
        "results.fig5.error_vs_order.states[0]: expected an integer; got bool",
        "results.table2.correlation[2][1]: expected a number; got dict",
        "results.fig3.curves: expected a nonempty object",
        "results.constants.paper.errors: expected an object; got list",
    ]
    assert sorted(problems) == sorted(expected)
    # extra keys are allowed, unless strict
    extra = copy.deepcopy(document)
    extra["fig5"]["note"] = "x"
    assert results.validate_results(extra) == []
    assert results.validate_results(extra, strict=True) == ["results.fig5: unexpected key 'note'"]


def test_table1_fields_are_the_experiment_cases():
    assert [f.name for f in dataclasses.fields(Table1)] == list(CASES)


def test_monte_carlo_rows_are_optional_and_follow_the_schema():
    nan = float("nan")
    # one converged run (its sample std is nan: n = 1) and a failed one, left out
    runs = [us.MonteCarloRun(3, False, {"Cmq": 5.0}, {"Cmq": nan}, "stopped"),
            us.MonteCarloRun(4, True, {"Cmq": -20.0}, {"Cmq": 0.2}, "converged")]
    study = MonteCarloStudy({("quasisteady_on_unsteady", "pulse"): us.MonteCarloResult(
        runs, {"Cmq": -18.0})})
    rows = results.monte_carlo_rows(study)
    hint = dict[str, dict[str, results.MonteCarloRow]]
    doc = records.to_json(rows, hint)
    assert doc == {"quasisteady_on_unsteady/pulse": {"Cmq": {
        "true": -18.0, "mean": -20.0, "bias": -2.0, "sample_std": None, "mean_cr_std": 0.2,
        "n": 1}}}
    assert records.validate(doc, results.RESULTS_SCHEMA["monte_carlo?"], strict=True) == []
    with pytest.raises(TypeError, match="read-only"):  # a table keyed by names, not to edit
        rows["quasisteady_on_unsteady/pulse"]["Cmq"] = None


# --- the records and their JSON, on made-up records -------------------------

class _Inner(records.Record):
    x: float
    label: str


class _Outer(records.Record):
    values: np.ndarray
    count: int
    ratio: float
    items: tuple[_Inner, ...]
    by_name: dict[str, _Inner]
    pairs: tuple[tuple[float, ...], ...]
    note: str | None = None
    cache: object = records.not_written(default=None)


def _outer(**changes):
    fields = dict(values=[1.0, np.inf, 3.0], count=np.int64(2), ratio=np.float64(np.nan),
                  items=[_Inner(1.5, "a")], by_name={"b": _Inner(-1.0, "b")},
                  pairs=[[1.0, 2.0], [3.0, 4.0]], cache={"not": "written"})
    return _Outer(**{**fields, **changes})


def test_each_annotation_has_its_json_form_and_schema():
    value = _outer()
    doc = records.to_json(value)
    assert doc == {"values": [1.0, None, 3.0], "count": 2, "ratio": None,
                   "items": [{"x": 1.5, "label": "a"}], "by_name": {"b": {"x": -1.0, "label": "b"}},
                   "pairs": [[1.0, 2.0], [3.0, 4.0]]}
    assert records.json_schema(_Outer) == {
        "values": ["number"], "count": "int", "ratio": "number",
        "items": [{"x": "number", "label": "str"}], "by_name": {"*": {"x": "number", "label": "str"}},
        "pairs": [["number"]], "note?": "str"}
    assert records.validate(doc, records.json_schema(_Outer), strict=True) == []
    assert isinstance(doc["count"], int) and json.dumps(doc, allow_nan=False)
    noted = records.to_json(_outer(note="hello"))
    assert noted["note"] == "hello"
    assert records.validate(noted, records.json_schema(_Outer), strict=True) == []


def test_records_are_frozen_all_the_way_down():
    value = _outer()
    with pytest.raises(dataclasses.FrozenInstanceError):
        value.count = 3
    with pytest.raises(ValueError, match="read-only"):
        value.values[0] = 0.0
    with pytest.raises(TypeError, match="read-only"):
        value.by_name["c"] = _Inner(0.0, "c")
    assert isinstance(value.items, tuple) and isinstance(value.pairs[0], tuple)
    source = np.array([1.0, 2.0])
    copy_ = _outer(values=source)
    source[0] = 5.0
    assert copy_.values[0] == 1.0  # a copy, not a view of the caller's array
    assert math.isnan(value.ratio)


def test_bad_values_and_annotations_are_refused():
    with pytest.raises(ValueError, match="1-D array"):
        _outer(values=np.zeros((2, 2)))
    with pytest.raises(TypeError, match="expected an integer"):
        records.to_json(_outer(count=2.5))
    with pytest.raises(TypeError, match="expected _Inner"):
        records.to_json(_outer(items=[{"x": 1.0, "label": "a"}]))
    with pytest.raises(TypeError, match="no JSON form"):
        records.json_schema(bytes)  # (a complex number has one: its real and imaginary parts)
    with pytest.raises(TypeError, match="no JSON form"):
        records.to_json(b"1", bytes)


def test_results_document_refuses_what_the_schema_refuses(monkeypatch):
    # a writer bug (here: a document without most keys) stops the main job
    # before it writes results.json
    monkeypatch.setattr(results, "to_json", lambda value, hint: {"schema_version": 1})
    with pytest.raises(RuntimeError, match="does not follow its schema: results: missing key"):
        results.results_document(results.Results.__new__(results.Results))


def test_write_results_writes_the_checked_document_and_returns_nothing(produced, tmp_path):
    # reference: the main job's own results.json, written by the same call; a writer returns
    # nothing, as Record.save does (results_document gives the document)
    out, record, _ = produced
    path = tmp_path / "results.json"
    assert results.write_results(path, record) is None
    assert json.loads(path.read_text()) == json.loads((out / "results.json").read_text())
    assert json.loads(path.read_text()) == json.loads(json.dumps(results.results_document(record)))
