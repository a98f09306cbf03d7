"""Starting values: refused or unstable starts name `initial`; far starts on exact data converge."""

import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.paper import experiment as ex

AC = us.navion()
TRUE = {"CLa_t": AC.longitudinal.tail_lift_slope, "Cmq": AC.longitudinal.cm_q, "Czde": AC.longitudinal.cz_delta_e, "Cmde": AC.longitudinal.cm_delta_e}
QS = us.LongitudinalModel(AC, "quasisteady").builder()
DATA = ex.simulate_flight_data(AC, aerodynamics="quasisteady", input_kind="3211", duration=15.0)


def test_starting_values_the_builder_refuses_name_initial():
    # Regression: a start of 1e6 failed inside the aircraft validation with no
    # word of `initial`; now it is outside the builder's physical bounds.
    with pytest.raises(ValueError, match=r"initial\['Cmq'\] must be in \[.*\] \(its bounds: "
                                         r"bounds=, or the builder's own bounds\); got 1000000.0"):
        us.output_error(QS, {"Cmq": 1e6}, DATA)
    with pytest.raises(ValueError, match="initial: the builder refuses the starting values"):
        us.output_error(QS, {"Cmq": 1e6}, DATA, bounds={})


def test_an_unstable_starting_model_names_initial():
    # Regression: FloatingPointError from the simulator (C_mq = +300), or, for a
    # start that does not overflow (C_mq = +50, an eigenvalue of +10 1/s), the
    # wrong reason "the information matrix is singular".
    for cmq in (300.0, 50.0):
        with pytest.raises(ValueError, match="initial: the starting model is unstable"):
            us.output_error(QS, dict(TRUE, Cmq=cmq), DATA)


@pytest.mark.parametrize("factor", [2.0, 0.5])
def test_noise_free_data_from_a_far_start_converge_to_the_truth(factor):
    # Reference: the parameters the data were made with (noise-free).
    clean = ex.simulate_flight_data(AC, aerodynamics="quasisteady", input_kind="3211",
                                    duration=15.0, noise_std={k: 0.0 for k in ex.NOISE_STD})
    res = us.output_error(QS, {k: factor * v for k, v in TRUE.items()}, clean)
    assert res.success, res.message
    for k, v in TRUE.items():
        assert res.params[k] == pytest.approx(v, rel=1e-6)
    assert np.isfinite(res.cost_history).all()


def test_noise_free_unsteady_data_from_a_far_start_are_a_success_at_the_truth():
    # Regression: noise-free unsteady data from 10x the truth ran 50 iterations and
    # reported success=False at estimates equal to the truth to 6 digits. 10x is now
    # refused as no aircraft's tail (C_La,t = 38.8); the farthest plausible start:
    fits = us.fit_aerodynamics(AC)
    clean = ex.simulate_flight_data(AC, aerodynamics="unsteady", input_kind="3211",
                                    noise_std={k: 0.0 for k in ex.NOISE_STD}, fits=fits)
    factors = {"CLa_t": 2.4, "Cmq": 10.0, "Czde": 10.0, "Cmde": 10.0}
    res = us.output_error(us.LongitudinalModel(AC, "unsteady", fits).builder(),
                          {k: factors[k] * v for k, v in TRUE.items()}, clean)
    assert res.success, res.message
    for k, v in TRUE.items():
        assert res.params[k] == pytest.approx(v, rel=1e-6)
