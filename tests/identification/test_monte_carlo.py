"""The Monte-Carlo driver ``unsteady_ss.monte_carlo``: any estimate function over many seeds.

References: the serial loop written out here (the estimate called seed
after seed, the statistics taken with numpy by hand); every executor and
worker count must give the same table bit for bit. The estimate is a real
output-error fit of a first-order lag ``y' = -a y + b u`` to noisy data,
whose scatter over seeds must match its Cramér-Rao bound and whose bias
must vanish within the scatter (an efficient, unbiased estimator on the
right model; Klein and Morelli 2006, Sec. 6.3).
"""

import concurrent.futures
import io
import json
import multiprocessing
import os
import sys
from types import SimpleNamespace

import control
import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.identification._monte_carlo import MONTE_CARLO_CHUNKS_PER_WORKER

TRUE = {"a": 2.0, "b": 1.5}
T = np.arange(0.0, 6.0, 0.02)
U = us.multistep(T, "3211", 0.4, 1.0, start=0.5)
SEEDS = [7, 3, 11, 5, 2]


def _lag(p):
    return control.ss([[-p["a"]]], [[p["b"]]], [[1.0]], [[0.0]], inputs=["u"], outputs=["y"],
                      states=["x"])


def _clean():
    sys = _lag(TRUE)
    return us.simulate(np.asarray(sys.A), np.asarray(sys.B), np.asarray(sys.C),
                       np.asarray(sys.D), U[:, None], T[1] - T[0])[:, 0]


CLEAN = _clean()


def fit_lag(seed):
    """One seed's estimate: output error on the lag's response plus noise of std 0.02."""
    noise = 0.02 * np.random.default_rng(seed).standard_normal(T.size)
    data = us.FlightData(T, {"u": U}, {"y": CLEAN + noise})
    return us.output_error(_lag, {"a": 1.6, "b": 1.2}, data)


@pytest.fixture(scope="module")
def serial():
    return us.monte_carlo(fit_lag, SEEDS, truth=TRUE, workers=0, progress=False)


def test_the_serial_loop_is_the_table_and_statistics_of_the_single_estimates(serial):
    single = [fit_lag(s) for s in SEEDS]
    assert serial.seeds == SEEDS and serial.parameters == ("a", "b") and serial.failed == []
    for run, res in zip(serial.runs, single, strict=True):
        assert run.params == res.params and run.std == res.std and run.success
        assert run.message == res.message
    for name in TRUE:
        est = np.array([r.params[name] for r in single])
        s = serial.summary[name]
        assert s.n == len(SEEDS) and s.true == TRUE[name]
        assert s.mean == np.mean(est) and s.bias == np.mean(est) - TRUE[name]
        assert s.sample_std == np.std(est, ddof=1)
        assert s.mean_cr_std == np.mean([r.std[name] for r in single])


def test_scatter_matches_the_bound_and_the_bias_vanishes():
    mc = us.monte_carlo(fit_lag, range(40), truth=TRUE, workers=0, progress=False)
    for name, s in mc.summary.items():
        assert s.n == 40
        assert 0.7 < s.sample_std / s.mean_cr_std < 1.4, name  # 40 seeds: +-25 % (2 sigma)
        assert abs(s.bias) < 3 * s.sample_std / np.sqrt(s.n), name


def test_pools_and_executors_give_the_serial_table_bit_for_bit(serial):
    seen = []
    pooled = us.monte_carlo(fit_lag, SEEDS, truth=TRUE, workers=2, chunksize=1,
                            progress=lambda done, total: seen.append((done, total)))
    assert pooled == serial  # exact float equality throughout
    assert sorted(d for d, _ in seen) == [1, 2, 3, 4, 5] and {t for _, t in seen} == {5}
    assert us.monte_carlo(fit_lag, SEEDS, truth=TRUE, workers=1, chunksize=3,
                          progress=False) == serial
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        assert us.monte_carlo(fit_lag, SEEDS, truth=TRUE, executor=pool, chunksize=2,
                              progress=False) == serial


def test_a_dask_executor_gives_the_serial_table(serial):
    from distributed import Client

    with Client(processes=False, n_workers=1, threads_per_worker=2,
                dashboard_address="127.0.0.1:0") as client:
        got = us.monte_carlo(fit_lag, SEEDS, truth=TRUE, executor=client.get_executor(),
                             chunksize=2, progress=False)
    assert got == serial


def test_progress_on_stderr_is_one_plain_line_per_chunk(capsys):
    us.monte_carlo(fit_lag, SEEDS[:4], workers=0, chunksize=2, progress=True)
    err = capsys.readouterr().err  # not a terminal: plain lines, no bar
    assert err.splitlines() == ["Monte Carlo: 2/4 estimates", "Monte Carlo: 4/4 estimates"]
    us.monte_carlo(fit_lag, SEEDS[:1], workers=0, progress=False)
    assert capsys.readouterr() == ("", "")


def test_without_truth_there_is_no_bias_and_failed_runs_are_left_out(serial):
    def flaky(seed):  # seed 3 fails: its numbers must not enter the summary
        res = fit_lag(seed)
        return SimpleNamespace(params=res.params, std=res.std, success=seed != 3,
                               message="made to fail" if seed == 3 else res.message)

    mc = us.monte_carlo(flaky, SEEDS, workers=0, progress=False)
    assert mc.failed == [3] and mc.runs[1].message == "made to fail"
    kept = [r.params["a"] for r in serial.runs if r.seed != 3]
    assert mc.summary["a"].n == 4 and mc.summary["a"].mean == np.mean(kept)
    assert mc.summary["a"].true is None and mc.summary["a"].bias is None


def _no_std(seed):
    return SimpleNamespace(params={"a": 1.0}, success=True)


def _other_names(seed):
    return SimpleNamespace(params={"a": 1.0} if seed else {"b": 1.0}, std={"a": 0.1},
                           success=True)


@pytest.mark.parametrize(("kwargs", "error", "match"), [
    ({"estimate": 3}, TypeError, "estimate must be a callable"),
    ({"seeds": None}, TypeError, "seeds must be a sequence of integers"),
    ({"seeds": []}, ValueError, "seeds must not be empty"),
    ({"seeds": [1.5]}, TypeError, "seeds must be an integer"),
    ({"seeds": [1, 2, 1]}, ValueError, "seeds must be distinct"),
    ({"truth": [("a", 1.0)]}, TypeError, "truth must be a mapping"),
    ({"truth": {"a": np.nan}}, ValueError, r"truth\['a'\] must be finite"),
    ({"truth": {"c": 1.0}}, ValueError, r"truth names \['c'\]"),
    ({"executor": "x"}, TypeError, r"executor must be an executor with submit\(\)"),
    ({"progress": "yes"}, TypeError, "progress must be"),
    ({"workers": -1}, ValueError, "workers must be >= 0"),
    ({"workers": 1.5}, TypeError, "workers must be an integer"),
    ({"chunksize": 0}, ValueError, "chunksize must be >= 1"),
    ({"workers": 2, "executor": concurrent.futures.ThreadPoolExecutor(1)}, ValueError,
     "give executor, or workers and start_method"),
    ({"start_method": "fork", "executor": concurrent.futures.ThreadPoolExecutor(1)}, ValueError,
     "give executor, or workers and start_method"),
    ({"start_method": "thread"}, ValueError, "start_method must be one of 'fork'"),
    ({"keep_workers": "no"}, TypeError, "keep_workers must be True or False"),
    ({"estimate": lambda seed: None, "workers": 1}, TypeError,
     "estimate must pickle to run on the process pool"),
    ({"estimate": _no_std}, TypeError, r"must return a result with \.params, \.std"),
    ({"estimate": _other_names, "seeds": [1, 0]}, ValueError,
     "estimate must return the same parameters for every seed"),
])
def test_bad_arguments_name_themselves(kwargs, error, match):
    arguments = {"estimate": fit_lag, "seeds": [1, 2], "workers": 0, "progress": False,
                 **kwargs}
    if "executor" in kwargs and "workers" not in kwargs or "start_method" in kwargs:
        del arguments["workers"]
    with pytest.raises(error, match=match):
        us.monte_carlo(**arguments)


def test_the_result_reads_back_equal_and_as_tables(serial, tmp_path):
    serial.save(tmp_path / "mc.json")
    back = us.MonteCarloResult.load(tmp_path / "mc.json")
    assert back == serial and back is not serial
    assert back.runs[2].params == serial.runs[2].params  # bit for bit
    assert json.loads((tmp_path / "mc.json").read_text())["summary"]["a"]["n"] == len(SEEDS)
    pandas = pytest.importorskip("pandas")
    frame = serial.to_pandas()
    assert list(frame.index) == ["a", "b"] and frame.loc["a", "n"] == len(SEEDS)
    assert frame.loc["b", "bias"] == serial.summary["b"].bias
    table = serial.to_pandas(per_seed=True)
    assert list(table.index) == SEEDS and table.loc[11, "std[a]"] == serial.runs[2].std["a"]
    assert isinstance(table, pandas.DataFrame)


BLAS_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def test_the_pool_leaves_the_environment_alone(monkeypatch, serial):
    # audit: the default pool set the BLAS thread variables of os.environ to
    # 1 while it ran (and restored them after): process-wide, so another
    # thread's subprocesses saw them, and two studies in threads restored
    # each other's values. The environment seen during the run (from the
    # progress callback, in this process) must be the caller's.
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "2")
    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    monkeypatch.delenv("MKL_NUM_THREADS", raising=False)
    seen = []
    got = us.monte_carlo(fit_lag, SEEDS, truth=TRUE, workers=1, chunksize=2,
                         progress=lambda *_: seen.append({k: os.environ.get(k)
                                                          for k in BLAS_VARIABLES}))
    assert got == serial  # one BLAS thread in the worker all the same: bit for bit
    assert seen == [{"OPENBLAS_NUM_THREADS": "2", "OMP_NUM_THREADS": None,
                     "MKL_NUM_THREADS": None}] * 3


@pytest.mark.filterwarnings("ignore:This process .* is multi-threaded:DeprecationWarning")
@pytest.mark.parametrize(("seeds", "chunksize", "expected"), [
    (SEEDS[:2], None, 2),  # two seeds: two workers, not eight
    (SEEDS, 5, 1),  # one chunk of five: one worker
])
def test_the_pool_has_no_more_workers_than_chunks(seeds, chunksize, expected):
    # audit: workers=8 started eight processes for two seeds. The children
    # that this study started are those alive during it and not before.
    before = {p.pid for p in multiprocessing.active_children()}
    started = set()
    mc = us.monte_carlo(fit_lag, seeds, workers=8, chunksize=chunksize, keep_workers=False,
                        start_method="fork",
                        progress=lambda *_: started.update(
                            p.pid for p in multiprocessing.active_children()))
    assert mc.seeds == seeds and len(started - before) == expected


def _seed_itself(seed):
    return SimpleNamespace(params={"s": float(seed)}, std={"s": 1.0}, success=True, message="")


@pytest.mark.parametrize("n", [1, 7, 10, 100, 101])
def test_default_chunks_are_balanced_consecutive_runs_of_the_seeds(n):
    # The reference: numpy.array_split's sizes (differing by one at most)
    # for the default chunks of the serial loop's one worker, and the seeds
    # in order.
    seen = []
    mc = us.monte_carlo(_seed_itself, range(n), workers=0,
                        progress=lambda done, total: seen.append(done))
    sizes = np.diff([0, *seen])
    expected = [len(part) for part in np.array_split(np.arange(n), min(n, MONTE_CARLO_CHUNKS_PER_WORKER))]
    assert sorted(sizes) == sorted(expected) and sum(sizes) == n
    assert [run.params["s"] for run in mc.runs] == list(range(n))


def _threads_of_the_worker(seed):
    """The threads of the process that runs the estimate (Linux's /proc/self/task)."""
    count = float(len(os.listdir("/proc/self/task")))
    return SimpleNamespace(params={"threads": count}, std={"threads": 0.0}, success=True,
                           message="")


@pytest.mark.skipif(not os.path.isdir("/proc/self/task") or (os.cpu_count() or 1) < 2
                    or "fork" not in multiprocessing.get_all_start_methods(),
                    reason="needs fork, two cores and Linux's /proc/self/task")
def test_forked_workers_run_one_thread_though_the_parents_blas_runs_two():
    # Reference: the kernel's list of each worker's threads. A fork copies
    # only the forking thread and leaves OpenBLAS's pool behind; a worker
    # forked while the parent ran two BLAS threads built the pool again when
    # its initializer set the limit (three threads: its own and one per BLAS
    # library), whose threads spun beside the other worker.
    from threadpoolctl import threadpool_limits
    a = np.random.default_rng(0).random((300, 300))
    with threadpool_limits(limits=2, user_api="blas"):
        a @ a  # the parent's pool is running
        mc = us.monte_carlo(_threads_of_the_worker, range(4), workers=2, start_method="fork",
                            keep_workers=False, progress=False)
    assert [run.params["threads"] for run in mc.runs] == [1.0] * 4


class _Terminal(io.StringIO):
    """A stderr that says it is a terminal (what it was written is kept)."""

    def isatty(self):
        return True


def test_progress_on_a_terminal_without_tqdm_is_one_line_rewritten(monkeypatch):
    # tqdm absent (the "progress" extra not installed; refused here even where it is): the
    # line is rewritten in place ("\r") and ended by a newline when the study is done
    from unsteady_ss.identification import _monte_carlo

    real = _monte_carlo.optional_module

    def without_tqdm(name, *args, **kwargs):
        if name == "tqdm":
            raise ImportError("tqdm is not installed (simulated)")
        return real(name, *args, **kwargs)

    monkeypatch.setattr(_monte_carlo, "optional_module", without_tqdm)
    monkeypatch.setattr(sys, "stderr", _Terminal())
    us.monte_carlo(fit_lag, SEEDS[:4], workers=0, chunksize=2, progress=True)
    assert sys.stderr.getvalue() == ("\rMonte Carlo: 2/4 estimates\rMonte Carlo: 4/4 "
                                     "estimates\n")


def test_progress_on_a_terminal_with_tqdm_is_its_bar(monkeypatch):
    # tqdm's bar where tqdm is installed: made with the study's total, advanced by each
    # chunk's count, closed at the end; nothing else on stderr. tqdm is not installed in
    # the test environment: a recorder stands in for its module (only what the study calls)
    from unsteady_ss.identification import _monte_carlo

    calls = []

    class Bar:
        def __init__(self, **kwargs):
            calls.append(("new", kwargs))

        def update(self, count):
            calls.append(("update", count))

        def close(self):
            calls.append(("close",))

    real = _monte_carlo.optional_module
    monkeypatch.setattr(_monte_carlo, "optional_module", lambda name, *a, **k: (
        SimpleNamespace(tqdm=Bar) if name == "tqdm" else real(name, *a, **k)))
    monkeypatch.setattr(sys, "stderr", _Terminal())
    got = us.monte_carlo(fit_lag, SEEDS, truth=TRUE, workers=0, chunksize=2, progress=True)
    assert calls == [("new", {"total": 5, "desc": "Monte Carlo", "unit": "estimate"}),
                     ("update", 2), ("update", 2), ("update", 1), ("close",)]
    assert sys.stderr.getvalue() == ""
    assert got.seeds == SEEDS
