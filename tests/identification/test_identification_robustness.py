"""Robustness tests of the identification layer (hypothesis).

Split out of the former tests/test_robustness.py; they belong in
tests/identification/ (edited by another engineer at the time of the
split) and move there unchanged.

Bad input of every kind must raise ValueError or TypeError naming the
argument.
"""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import unsteady_ss as us
import unsteady_ss.paper.experiment
from unsteady_ss import FlightData


@given(st.lists(st.floats(min_value=-1e6, max_value=1e6), min_size=0, max_size=30))
def test_flight_data_validates_sampled_times(values):
    s = np.array(values)
    try:
        data = us.FlightData(s, {"elevator": np.ones_like(s)}, {"q": np.ones_like(s)})
        assert data.time.shape == s.shape
    except (ValueError, TypeError) as exc:
        assert any(word in str(exc) for word in ("s ", "time", "samples", "span", "values"))


def test_output_error_rejects_bad_arguments(navion_aircraft):
    ac = navion_aircraft
    builder = us.LongitudinalModel(ac, "quasisteady").builder()
    data = us.paper.experiment.simulate_flight_data(ac, aerodynamics="quasisteady", duration=5.0)
    with pytest.raises(TypeError, match="builder must be callable"):
        us.output_error(3.0, {"Cmq": -10.0}, data)
    with pytest.raises(TypeError, match="initial must be a nonempty dict"):
        us.output_error(builder, [], data)
    with pytest.raises(ValueError, match=r"initial\['Cmq'\] must be finite"):
        us.output_error(builder, {"Cmq": np.nan}, data)
    with pytest.raises(TypeError, match="data must be a FlightData"):
        us.output_error(builder, {"Cmq": -10.0}, {"q": [1, 2]})
    with pytest.raises(ValueError, match="sensitivity must be"):
        us.output_error(builder, {"Cmq": -10.0}, data,
                        options=us.OutputErrorOptions(sensitivity="adjoint"))


def test_flight_data_keys_are_names_and_the_record_is_read_only():
    # Regression (review): non-string keys were accepted and the checked arrays and
    # dicts stayed mutable (a NaN could be written in after the check).
    t = np.arange(5) * 0.1
    with pytest.raises(TypeError, match=r"inputs \(its keys, the signal names\) must be a nonempty "
                                        r"string at every position; got 1"):
        FlightData(t, {1: np.zeros(5)}, {"q": np.zeros(5)})
    data = FlightData(t, {"elevator": np.zeros(5)}, {"q": np.ones(5)})
    with pytest.raises(ValueError, match="read-only"):
        data.outputs["q"][0] = np.nan
    with pytest.raises(TypeError, match="read-only"):
        data.outputs["alpha"] = np.zeros(5)
    with pytest.raises(ValueError, match="read-only"):
        data.time[0] = 1.0
