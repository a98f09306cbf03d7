"""The transport's CS-25 gust loads (results.json["gust_loads"]["transport"]).

References: 14 CFR 25.341(a)(6) (F_g) and 25.341(b)(3) (U_sigma) evaluated by
hand here; the limit loads' definition P = +- U_sigma A-bar (25.341(b)(1));
N0 infinite exactly for an output with direct feedthrough from the gust.
"""

import math

import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss._units import FOOT
from unsteady_ss.paper.gust_loads import TRANSPORT_OUTPUTS, transport_loads


@pytest.fixture(scope="module")
def loads():
    return transport_loads()


def test_flight_profile_factor_by_hand(loads):
    # 25.341(a)(6): F_gz = 1 - Z_mo/250000 ft, F_gm = sqrt(R2 tan(pi R1 / 4)), F_g = mean
    r1, r2 = 564000.0 / 735000.0, 526500.0 / 735000.0
    f_gz = 1.0 - 45100.0 / 250000.0
    f_gm = math.sqrt(r2 * math.tan(math.pi * r1 / 4.0))
    assert loads.flight_profile_factor == pytest.approx(0.5 * (f_gz + f_gm), rel=1e-12)


def test_u_sigma_and_limit_loads(loads):
    for row in loads.continuous.values():
        # 25.341(b)(3): 90 ft/s TAS at sea level, times F_g
        assert row.u_sigma == pytest.approx(90.0 * FOOT * loads.flight_profile_factor, rel=1e-12)
        for name in TRANSPORT_OUTPUTS:
            low, high = row.limit_loads[name]
            assert high == pytest.approx(row.u_sigma * row.a_bar[name], rel=1e-12)
            assert low == -high


@pytest.mark.parametrize("aerodynamics", ["quasisteady", "unsteady"])
def test_n0_is_infinite_exactly_with_feedthrough(loads, aerodynamics):
    sys = us.LongitudinalModel(us.boeing747(), aerodynamics).statespace(
        list(TRANSPORT_OUTPUTS), gust=True)
    column = sys.input_labels.index("w_gust")
    row = loads.continuous[aerodynamics]
    gain = np.abs(sys.frequency_response([1.0]).complex[:, column, 0])  # at 1 rad/s
    for i, name in enumerate(TRANSPORT_OUTPUTS):
        feedthrough = abs(np.asarray(sys.D)[i, column]) > 1e-9 * gain[i]  # beyond rounding
        assert (name not in row.n0) == feedthrough, name
        assert bool(row.n0_reason[name]) == feedthrough


def test_the_unsteady_model_lightens_the_load_factor_and_pitch_rate(loads):
    """A comparison, not a fixed number: the lags lower A-bar and the tuned-gust peaks of n_z, q.

    (Not of the tail's lift: the unsteady downwash of the gust raises its A-bar.)
    """
    for name in ("n_z", "q"):
        assert loads.continuous["unsteady"].a_bar[name] < loads.continuous["quasisteady"].a_bar[name]
        assert loads.tuned_gust["unsteady"].peaks[name] < loads.tuned_gust["quasisteady"].peaks[name]


def test_refuses_what_is_not_an_aircraft():
    with pytest.raises(TypeError, match="aircraft must be an Aircraft"):
        transport_loads("boeing747")


@pytest.mark.parametrize("profile, error, match", [
    ([1.0, 0.7, 0.7], TypeError, "flight_profile must be a Mapping; got list"),
    ({"zmo": 1.0e4, "r1": 0.7}, ValueError, r"missing keys \['r2'\] in flight_profile"),
    ({"zmo": 1.0e4, "r1": 0.7, "r2": 0.7, "r3": 0.7}, ValueError,
     r"unknown keys \['r3'\] in flight_profile; allowed are zmo, r1, r2"),
])
def test_a_flight_profile_without_the_three_keys_of_25_341_is_refused(profile, error, match):
    # 25.341(a)(6)'s F_g is of Z_mo, R1 and R2 exactly: any other set is a mistake
    with pytest.raises(error, match=match):
        transport_loads(flight_profile=profile)
