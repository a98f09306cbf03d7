"""results.json["gust_loads"]: the records hold what the aircraft layer's analyses return.

Reference: the analyses called directly (part23_gust_loads, tuned_gust_sweep)
on the same models; the record's JSON read back. The record and sweeps are
the main job's own (one ``gust_loads_results()`` call for the job and these
tests).
"""

import pytest

import unsteady_ss as us
from unsteady_ss.paper.gust_loads import TUNED_GUST_OUTPUTS, GustLoadsResults


@pytest.fixture(scope="module")
def computed(main_job_gust_loads):
    # the main job's own call (tests/paper/conftest.py), not a second one
    return main_job_gust_loads


def test_the_rows_are_the_analyses_numbers(computed):
    record, sweeps = computed
    ac = us.navion()
    assert (record.aircraft, record.altitude, record.airspeed) == (
        ac.name, ac.condition.altitude, ac.condition.airspeed)
    for name in ("quasisteady", "unsteady"):
        loads = us.part23_gust_loads(us.LongitudinalModel(ac, name))
        row = record.part23[name]
        assert row.pratt_load_factor == loads.pratt_load_factor
        assert row.dynamic_load_factor == loads.dynamic_load_factor
        assert row.ratio == loads.ratio and row.gust_velocity == 50 * 0.3048
        tuned = record.tuned_gust[name]
        assert set(tuned.peaks) == set(TUNED_GUST_OUTPUTS)
        assert dict(tuned.peaks) == dict(sweeps[name].peaks)
        assert dict(tuned.critical_gradients) == dict(sweeps[name].critical_gradients)
        assert not any(tuned.truncated.values())


def test_the_record_reads_back_from_its_json(computed):
    record, _ = computed
    back = GustLoadsResults.from_dict(record.to_dict())
    assert back == record
    # the sweeps are kept in memory only: not in the JSON, None when read back
    assert "sweeps" not in record.to_dict() and back.sweeps is None
