"""Files saved before the record codec still load, and are written again byte for byte.

Fields added since the files were saved (``diagnostics``) read as None and
are written, last, as null.

The files in ``data/`` were written by the package at main 95173b9 (before
:mod:`unsteady_ss._record`), by ``OutputErrorResult.save`` and
``json.dumps([FlightData.to_dict(), ...], allow_nan=False)``:

* ``output_error_result_v1.json``: a one-state model ``x' = a x + b u``
  (``a = -1.3``, ``b = 0.7``) fitted to two noisy manoeuvres of 25 samples
  with ``estimate_initial_state=True, state_bias="per_manoeuvre"``;
* ``output_error_result_singular_v1.json``: the same data with a parameter
  the model ignores (``dummy``), ``check_identifiability=False``: NaN
  covariance, no corrected deviations, ``success=False``;
* ``flight_data_v1.json``: the second manoeuvre (an initial state by name,
  an input delay of 0.05 s) and a record with an initial state by array.

The references are those files themselves (their JSON text) and the
relations between them: the fitted outputs plus the residuals are the
measured outputs of the flight data.
"""

import json
import math
from pathlib import Path

import numpy as np
import pandas
import pytest

from unsteady_ss import FlightData, OutputErrorResult
from unsteady_ss.identification import Identifiability, OutputErrorDiagnostics

DATA = Path(__file__).parent / "data"
RESULTS = ["output_error_result_v1.json", "output_error_result_singular_v1.json"]
#: The fields a FlightData without a trim writes since records may carry one.
NO_TRIM = {"trim": None, "trim_subtracted": None}


@pytest.mark.parametrize("name", RESULTS)
def test_a_result_saved_before_loads_and_is_written_again_byte_for_byte(name, tmp_path):
    res = OutputErrorResult.load(DATA / name)
    added = {"diagnostics": None, "initial_states_std": None, "biases_std": None}
    assert all(getattr(res, k) is None for k in added)  # fields added since, absent: None
    res.save(tmp_path / name)
    # the file's bytes, with the new fields written last as null
    assert (tmp_path / name).read_bytes() == (DATA / name).read_bytes()[:-1] + \
        b', "diagnostics": null, "initial_states_std": null, "biases_std": null}'
    assert res.to_dict() == {**json.loads((DATA / name).read_text()), **added}


def test_the_fields_of_a_result_saved_before_have_their_types():
    res = OutputErrorResult.load(DATA / RESULTS[0])
    assert res.success and res.std_corrected is not None
    assert res.names == ("a", "b", "state_bias[x] of manoeuvre 0", "state_bias[x] of manoeuvre 1")
    assert res.corr.shape == res.cov.shape == (4, 4) and res.cov.dtype == np.float64
    assert [x0.shape for x0 in res.initial_states] == [(1,), (1,)]
    assert len(res.state_biases) == 2 and set(res.state_biases[0]) == {"x"}
    assert res.history[-1].params["a"] == res.params["a"]
    assert res.history[0].step is None and res.history[0].damping is None  # the file's nulls
    assert type(res.iterations) is int and type(res.success) is bool
    singular = OutputErrorResult.load(DATA / RESULTS[1])
    assert not singular.success and singular.std_corrected is None
    assert np.isnan(singular.cov).all() and math.isnan(singular.std["dummy"])
    assert singular.initial_states is None and singular.biases is None
    assert OutputErrorResult.load(DATA / RESULTS[1]) == singular  # NaN equal to NaN
    # the diagnostics, a plain dict in those files, read back as their records
    for loaded in (res, singular):
        assert isinstance(loaded.extra, OutputErrorDiagnostics)
        assert isinstance(loaded.extra.identifiability, Identifiability)
    assert res.extra.builds == 5 and res.extra.affine_model and res.extra.warnings == ()
    assert res.extra.identifiability.identified and res.extra.identifiability.rank == 6
    report = singular.extra.identifiability  # the file's {"__float__": "inf"}
    assert report.condition == math.inf and report.combinations == ("+1 d[dummy]",)
    assert not report.identified and type(singular.extra.outliers["y"]) is int


def test_flight_data_saved_before_loads_and_matches_the_results_saved_with_it():
    docs = json.loads((DATA / "flight_data_v1.json").read_text())
    delayed, by_array = (FlightData.from_dict(d) for d in docs)
    # written again the same, with the trim's two fields (null: none) that came after
    assert [json.dumps(r.to_dict(), allow_nan=False) for r in (delayed, by_array)] == \
        [json.dumps({**d, **NO_TRIM}, allow_nan=False) for d in docs]
    assert dict(delayed.input_delays) == {"u": 0.05} and delayed.refinement == 2
    assert dict(delayed.initial_state) == {"x": -0.1}
    assert np.array_equal(by_array.initial_state, [0.5, -0.25])
    # the result was fitted to these data: fitted + residual = measured (to rounding)
    res = OutputErrorResult.load(DATA / RESULTS[0])
    np.testing.assert_allclose(res.fitted[1]["y"] + res.residuals[1]["y"],
                               delayed.outputs["y"], rtol=0, atol=1e-15)


def test_flight_data_to_pandas_is_indexed_by_time_with_inputs_then_outputs():
    t = np.arange(4) * 0.5
    data = FlightData(t, {"u": np.sin(t)}, {"u": t, "y": -t})  # a signal both input and output
    frame = data.to_pandas()
    assert isinstance(frame, pandas.DataFrame) and frame.index.name == "time"
    assert list(frame.columns) == [("input", "u"), ("output", "u"), ("output", "y")]
    assert np.array_equal(frame.index, t)
    assert np.array_equal(frame[("input", "u")], np.sin(t))
    assert np.array_equal(frame[("output", "y")], -t)
    assert frame.columns.names == ["kind", "signal"]


def test_flight_data_saves_and_loads_through_a_file_bit_for_bit(tmp_path):
    doc = json.loads((DATA / "flight_data_v1.json").read_text())[0]
    data = FlightData.from_dict(doc)
    data.save(tmp_path / "manoeuvre.json")
    back = FlightData.load(tmp_path / "manoeuvre.json")
    assert back == data and back is not data
    assert back.time.tobytes() == data.time.tobytes()
    assert back.outputs["y"].tobytes() == data.outputs["y"].tobytes()
    assert json.loads((tmp_path / "manoeuvre.json").read_text()) == {**doc, **NO_TRIM}
    with pytest.raises(ValueError, match="format 'unsteady_ss.FlightData/1'"):
        FlightData.load(DATA / RESULTS[0])  # a result is no flight data
