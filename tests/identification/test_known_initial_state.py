"""A manoeuvre that starts from a known, non-zero state (issue 11, item 3)."""

import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.paper import experiment as ex

AC = us.navion()
TRUE = {"CLa_t": AC.longitudinal.tail_lift_slope, "Cmq": AC.longitudinal.cm_q, "Czde": AC.longitudinal.cz_delta_e, "Cmde": AC.longitudinal.cm_delta_e}
QS = us.LongitudinalModel(AC, "quasisteady").builder()
X0 = {"u": 1.5, "alpha": np.radians(2.0), "q": np.radians(-3.0), "theta": np.radians(1.0)}


def _clean_data(x0):
    # Reference data: the true model simulated from x0 (noise-free).
    sys = QS({})
    t = np.arange(0.0, 15.0, 0.025)
    elevator = ex.elevator_input("3211", t)
    start = np.array([x0[k] for k in sys.state_labels])
    y = us.simulate(sys.A, sys.B, sys.C, sys.D, elevator[:, None], 0.025, start)
    outputs = {k: y[:, sys.output_labels.index(k)] for k in ("u", "alpha", "q", "theta")}
    return t, elevator, outputs


@pytest.mark.parametrize("form", ["dict", "array"])
def test_a_known_initial_state_gives_back_the_truth(form):
    t, elevator, outputs = _clean_data(X0)
    x0 = X0 if form == "dict" else np.array(list(X0.values()))
    data = us.FlightData(t, {"elevator": elevator}, outputs, initial_state=x0)
    res = us.output_error(QS, {k: 0.8 * v for k, v in TRUE.items()}, data)
    assert res.success, res.message
    for k, v in TRUE.items():
        assert res.params[k] == pytest.approx(v, rel=1e-6)


def test_leaving_the_known_state_out_is_worse():
    # The same data treated as starting at rest: the fit cannot be exact.
    t, elevator, outputs = _clean_data(X0)
    at_rest = us.output_error(QS, {k: 0.8 * v for k, v in TRUE.items()},
                              us.FlightData(t, {"elevator": elevator}, outputs))
    assert max(abs(at_rest.params[k] / v - 1) for k, v in TRUE.items()) > 1e-3


def test_estimated_initial_states_start_from_the_known_one():
    t, elevator, outputs = _clean_data(X0)
    data = us.FlightData(t, {"elevator": elevator}, outputs, initial_state=X0)
    res = us.output_error(QS, {k: 0.8 * v for k, v in TRUE.items()}, data,
                          estimate=us.Nuisance(initial_state=True))
    assert res.success, res.message
    assert res.initial_states[0] == pytest.approx([X0[k] for k in ("u", "alpha", "q", "theta")],
                                                  rel=1e-6, abs=1e-9)


def test_a_partial_dict_starts_the_other_states_at_zero():
    t, elevator, outputs = _clean_data({"u": 0.0, "alpha": 0.0, "q": 0.0, "theta": 0.02})
    data = us.FlightData(t, {"elevator": elevator}, outputs, initial_state={"theta": 0.02})
    res = us.output_error(QS, {k: 0.8 * v for k, v in TRUE.items()}, data)
    assert res.success and res.params["Cmq"] == pytest.approx(TRUE["Cmq"], rel=1e-6)


@pytest.mark.parametrize("x0, error, match", [
    ({"beta": 0.1}, ValueError,
     "initial_state \\(names of the model's states\\) must be one of .*got 'beta'"),
    (np.zeros(3), ValueError, "one value per state of the model \\(4\\)"),
    ({"q": np.nan}, ValueError, "initial_state\\['q'\\] must be finite"),
    ({1: 0.0}, TypeError,
     "initial_state \\(its keys, the state names\\) must be a nonempty string"),
    ("alpha", TypeError, "initial_state must be real numbers"),
])
def test_a_bad_initial_state_names_the_argument(x0, error, match):
    t, elevator, outputs = _clean_data(X0)
    with pytest.raises(error, match=match):
        data = us.FlightData(t, {"elevator": elevator}, outputs, initial_state=x0)
        us.output_error(QS, TRUE, data)
