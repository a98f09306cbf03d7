"""The paper's Monte-Carlo study (``unsteady_ss.monte_carlo`` per case), in chunks on warm workers.

Reference: the serial loop, i.e. :func:`estimate_case` seed after seed in
this process and the summary statistics taken with numpy by hand; the pool
and the dask executor must give the same summary bit for bit.
"""

import concurrent.futures

import numpy as np
import pytest

import unsteady_ss.paper.experiment as ex

CASE = "quasisteady_on_quasisteady"
SEEDS = [3, 1, 4, 5]


@pytest.fixture(scope="module")
def serial():
    return ex.monte_carlo(SEEDS, cases=(CASE,), workers=0, progress=False)


def test_serial_loop_summary_is_the_statistics_of_the_single_estimates(serial):
    ac = ex.navion()
    estimates = [ex.estimate_case(CASE, aircraft=ac, seed=s).result.params["Cmq"]
                 for s in SEEDS]
    entry = serial.results[(CASE, "3211")].summary["Cmq"]
    assert entry.n == len(SEEDS)
    assert entry.mean == pytest.approx(np.mean(estimates), rel=1e-12)
    assert entry.sample_std == pytest.approx(np.std(estimates, ddof=1), rel=1e-9)


def test_process_pool_gives_the_serial_results_bit_for_bit(serial):
    seen = []
    pooled = ex.monte_carlo(SEEDS, cases=(CASE,), workers=2, chunksize=1,
                            progress=lambda done, total: seen.append((done, total)))
    assert pooled == serial  # exact float equality throughout
    assert [d for d, _ in seen] == [1, 2, 3, 4] and {t for _, t in seen} == {4}
    one = ex.monte_carlo(SEEDS, cases=(CASE,), workers=1, chunksize=3, progress=False)
    assert one == serial


def test_dask_executor_gets_the_same_chunks_and_results(serial):
    from distributed import Client

    with Client(processes=False, n_workers=1, threads_per_worker=2,
                dashboard_address="127.0.0.1:0") as client:
        got = ex.monte_carlo(SEEDS, cases=(CASE,), executor=client.get_executor(),
                             chunksize=2, progress=False)
    assert got == serial


def test_thread_pool_results_and_plain_progress_lines(serial, capsys):
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        got = ex.monte_carlo(SEEDS, cases=(CASE,), executor=pool, chunksize=2, progress=True)
    assert got == serial
    err = capsys.readouterr().err  # not a terminal: one plain line per chunk, no bar
    assert err.splitlines() == ["Monte Carlo: 2/4 estimates", "Monte Carlo: 4/4 estimates"]
    ex.monte_carlo(SEEDS[:1], cases=(CASE,), workers=0, progress=False)
    assert capsys.readouterr() == ("", "")


@pytest.mark.parametrize(("kwargs", "error", "match"), [
    ({"workers": -1}, ValueError, "workers must be >= 0"),
    ({"workers": 1.5}, TypeError, "workers must be an integer"),
    ({"chunksize": 0}, ValueError, "chunksize must be >= 1"),
    ({"workers": 2, "executor": concurrent.futures.ThreadPoolExecutor(1)}, ValueError,
     "give executor, or workers and start_method .*, not both"),
])
def test_workers_and_chunksize_are_validated(kwargs, error, match):
    with pytest.raises(error, match=match):
        ex.monte_carlo([1], **kwargs)
