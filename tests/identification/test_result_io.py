"""OutputErrorResult: JSON save/load, to_dict/from_dict, to_pandas, the iteration history."""

import json
import subprocess
import sys
from collections.abc import Mapping
from dataclasses import fields

import numpy as np
import pandas
import pytest

import test_state_bias as sp
from unsteady_ss import FlightData, Nuisance, OutputErrorOptions, OutputErrorResult, output_error


def _same(a, b, where="result"):
    """Equal values of equal types, arrays bit for bit (NaN equal to NaN)."""
    assert type(a) is type(b), f"{where}: {type(a).__name__} != {type(b).__name__}"
    if isinstance(a, np.ndarray):
        assert a.dtype == b.dtype and a.shape == b.shape, where
        assert np.array_equal(a, b, equal_nan=True), where
    elif isinstance(a, Mapping):  # a record's read-only dict
        assert list(a) == list(b), where
        for k in a:
            _same(a[k], b[k], f"{where}[{k!r}]")
    elif isinstance(a, (list, tuple)):  # a record holds tuples
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _same(x, y, f"{where}[{i}]")
    elif isinstance(a, float) and np.isnan(a):
        assert np.isnan(b), where
    else:
        assert a == b, where


@pytest.fixture(scope="module")
def results():
    data = sp._data(noise=0.05, rng=np.random.default_rng(4))
    full = output_error(sp.short_period, sp.START, data,
                        estimate=Nuisance(state_bias="per_manoeuvre", output_bias=["alpha"]))
    # (with the initial states estimated too, an output bias on alpha takes
    # one direction of each manoeuvre's constants: the start check refuses it)
    states = output_error(sp.short_period, sp.START, data,
                          estimate=Nuisance(state_bias=["q"], initial_state=True,
                                            output_bias=["alpha"]))
    # a singular one: NaN covariance, no corrected deviations
    dummy = output_error(lambda p: sp.short_period({**sp.TRUE, "m_q": p["m_q"]}),
                         {"m_q": -2.0, "dummy": 1.0}, data,
                         options=OutputErrorOptions(check_identifiability=False, max_iterations=2))
    return full, dummy, states


def test_result_round_trips_through_a_json_file(results, tmp_path):
    for j, res in enumerate(results):
        path = tmp_path / f"r{j}.json"
        res.save(path)
        json.loads(path.read_text(), parse_constant=lambda c: pytest.fail(f"non-strict {c}"))
        back = OutputErrorResult.load(path)
        for f in fields(OutputErrorResult):
            _same(getattr(res, f.name), getattr(back, f.name), f.name)
    assert np.isnan(results[1].cov).all() and results[1].std_corrected is None


def test_result_from_dict_refuses_other_dicts(results):
    data = results[0].to_dict()
    with pytest.raises(ValueError, match="format"):
        OutputErrorResult.from_dict({**data, "format": "other"})
    with pytest.raises(ValueError, match=r"missing \['history'\]"):
        OutputErrorResult.from_dict({k: v for k, v in data.items() if k != "history"})
    with pytest.raises(TypeError, match="path must be a path"):
        results[0].save(3)


def test_result_to_pandas(results):
    res = results[0]
    frame = res.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.index) == list(res.names)
    assert frame.loc["m_q", "estimate"] == res.params["m_q"]
    assert frame.loc["state_bias[q] of manoeuvre 1", "std"] == \
        res.std["state_bias[q] of manoeuvre 1"]
    assert frame.loc["z_de", "std_corrected"] == res.std_corrected["z_de"]


def test_result_history_holds_vector_cost_and_step(results):
    res = results[0]
    hist = res.history
    assert len(hist) == res.iterations + 1 == len(res.cost_history)
    assert [h.cost for h in hist] == list(res.cost_history)
    assert hist[0].step is None and hist[0].params["m_q"] == sp.START["m_q"]
    for before, after in zip(hist, hist[1:]):
        for k, v in after.step.items():
            assert after.params[k] - before.params[k] == pytest.approx(v, abs=1e-15)
    assert {k: hist[-1].params[k] for k in res.params} == res.params
    assert "bias[alpha] of manoeuvre 1" in hist[-1].params
    assert all(h.cost <= g.cost for g, h in zip(hist, hist[1:]))


def test_flight_data_round_trips_through_json():
    t = np.arange(0, 1, 0.02)
    for extra in ({}, {"initial_state": {"q": 0.1}, "input_delays": {"elevator": 0.03}},
                  {"initial_state": np.array([0.01, -0.02])}):
        data = FlightData(t, {"elevator": np.sin(t)}, {"q": np.cos(t), "alpha": t}, **extra)
        back = FlightData.from_dict(json.loads(json.dumps(data.to_dict(), allow_nan=False)))
        for name in ("time", "inputs", "outputs", "initial_state", "input_delays"):
            a, b = getattr(data, name), getattr(back, name)
            _same(dict(a) if hasattr(a, "keys") else a, dict(b) if hasattr(b, "keys") else b, name)
        assert back.refinement == data.refinement
    with pytest.raises(ValueError, match="format"):
        FlightData.from_dict({"time": [0, 1, 2]})


def test_to_pandas_without_pandas_says_how_to_get_it(results, monkeypatch):
    # a missing package: sys.modules[name] = None makes its import fail
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(ImportError, match=r"pip install 'unsteady_ss\[pandas\]'"):
        results[0].to_pandas()


def test_import_does_not_load_pandas():
    # issue 15, item 3: optional packages load when first used
    code = "import sys, unsteady_ss; print('pandas' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "False"


def test_result_load_names_an_unreadable_or_non_json_path(tmp_path):
    # one loader for every saved record (the codec's load_json, unsteady_ss._record)
    with pytest.raises(ValueError, match="cannot be read"):
        OutputErrorResult.load(tmp_path / "missing.json")
    (tmp_path / "bad.json").write_text("{", encoding="utf-8")
    with pytest.raises(ValueError, match="is not JSON"):
        OutputErrorResult.load(tmp_path / "bad.json")


def test_a_results_read_only_params_start_another_estimate():
    # a result's params are a read-only mapping; output_error takes them as
    # its start (was: "initial must be a nonempty dict" for anything but a dict)
    data = sp._data(constants=(0.0, 0.0))
    first = output_error(sp.short_period, sp.START, data)
    again = output_error(sp.short_period, first.params, data)
    assert not isinstance(first.params, dict) and again.success
    # reference: the estimate is a stationary point, so starting there stays there
    assert again.params == pytest.approx(dict(first.params), rel=1e-6)
    assert again.iterations <= 1


def _one_parameter_result(**fields):
    """A made-up result of one parameter (its fields, not an estimate), `fields` replaced."""
    values = dict(params={"a": -1.0}, std={"a": 0.1}, std_corrected=None, corr=[[1.0]],
                  cov=[[0.01]], names=["a"], noise_cov={"y": 1.0}, residuals=[{"y": np.zeros(3)}],
                  fitted=[{"y": np.zeros(3)}], initial_states=None, biases=None,
                  cost_history=[0.0], iterations=0, simulations=1, success=True, message="")
    return OutputErrorResult(**{**values, **fields})


@pytest.mark.parametrize("names", [3, "a"])
def test_names_that_are_not_a_sequence_are_refused_by_name(names):
    # the names check leaves names that are no list of names to the field's own check
    # (else list(3) would raise the bare "'int' object is not iterable")
    assert _one_parameter_result().names == ("a",)
    with pytest.raises(TypeError, match="^names must be a sequence; got"):
        _one_parameter_result(names=names)
