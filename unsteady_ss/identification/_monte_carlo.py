"""A Monte-Carlo driver: any estimate function over many seeds, on warm workers.

:func:`monte_carlo` calls ``estimate(seed)`` for every seed and tabulates
the results (:class:`~unsteady_ss.identification.MonteCarloResult`). The
seeds run in chunks, one task each. With the default local process pool the
callable is handed to each worker once, by the pool's initializer (a warm
worker keeps it, and whatever it caches, for all its chunks); with another
executor (a ``concurrent.futures`` pool, ``dask.distributed``'s
``client.get_executor()``) it travels with each chunk. Every estimate runs
with one BLAS thread, so that the results are the same bit for bit on any
executor, any number of workers and in the serial loop.
"""

from __future__ import annotations

import concurrent.futures
import multiprocessing
import sys
import threading
from collections.abc import Callable, Mapping

from .._optional import optional_module
from .._threads import limit_process_blas, single_blas_thread
from .._validation import as_finite_scalar, as_instance, as_int, as_names
from ._monte_carlo_result import MonteCarloResult, MonteCarloRun

__all__ = ["MONTE_CARLO_CHUNKS_PER_WORKER", "MONTE_CARLO_WORKERS", "monte_carlo"]

#: Worker processes of the default pool: the machines this runs on have two
#: cores or more, and two workers halve a study's time on two cores.
MONTE_CARLO_WORKERS = 2
#: Default chunks of seeds per worker: few enough that a warm worker's
#: fixed costs are paid rarely, enough for the progress report and for
#: balancing the load.
MONTE_CARLO_CHUNKS_PER_WORKER = 4
#: The estimate function of a pool's worker, set once by its initializer.
_WORKER = {}


def monte_carlo(estimate, seeds, *, truth=None, executor=None, progress=True, workers=None,
                chunksize=None):
    """Run an estimate function over many seeds: the scatter of the estimates against their bound.

    Parameters
    ----------
    estimate : callable
        ``estimate(seed) -> result`` with ``result.params`` and
        ``result.std`` (mappings name -> float, the same names for every
        seed), ``result.success`` and ``result.message`` (an
        :class:`~unsteady_ss.identification.OutputErrorResult`). Picklable
        (a module-level function or an instance of a module-level class)
        unless `workers` is 0 or `executor` runs threads.
    seeds : sequence of int
        Distinct seeds >= 0 (a repeated seed repeats its noise and would
        understate the scatter).
    truth : Mapping of str to float, optional
        True values of some or all parameters: their summaries get
        ``true`` and ``bias``.
    executor : concurrent.futures.Executor, optional
        Any executor (``client.get_executor()`` of ``dask.distributed``
        works unchanged); default a local process pool of `workers`.
    progress : bool or callable
        ``True`` reports to stderr (a tqdm bar on a terminal where tqdm is
        installed, else a line per chunk); a callable gets ``(done, total)``
        estimates after each chunk; ``False`` is silent.
    workers : int, optional
        Processes of the default pool (default :data:`MONTE_CARLO_WORKERS`),
        at most one per chunk of seeds (so never more than the seeds);
        0 runs the serial loop in this process. Not with `executor`.
    chunksize : int, optional
        Seeds per task (default: :data:`MONTE_CARLO_CHUNKS_PER_WORKER`
        chunks per worker).

    Returns
    -------
    MonteCarloResult
        The per-seed table (in the order of `seeds`) and the summary per
        parameter over the converged runs.

    Raises
    ------
    TypeError, ValueError
        For a bad argument, or results without ``params``, ``std`` and
        ``success``, or with other parameters for some seed (naming
        `estimate`). An error raised by `estimate` reaches the caller.

    See Also
    --------
    output_error : the estimator an estimate function typically calls.
    MonteCarloResult : the result, its summaries and JSON form.

    Examples
    --------
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> from types import SimpleNamespace
    >>> def mean_of_noise(seed):  # the mean of 100 unit-variance samples
    ...     x = np.random.default_rng(seed).standard_normal(100)
    ...     return SimpleNamespace(params={"mu": x.mean()}, std={"mu": 0.1}, success=True,
    ...                            message="")
    >>> mc = us.monte_carlo(mean_of_noise, range(50), truth={"mu": 0.0}, workers=0,
    ...                     progress=False)
    >>> s = mc.summary["mu"]  # the scatter is the claimed 0.1, the bias within it
    >>> s.n, round(s.sample_std, 3), round(s.mean_cr_std, 3), round(s.bias, 3)
    (50, 0.103, 0.1, -0.016)
    """
    seeds, truth, workers, chunksize = _checked(estimate, seeds, truth, executor, progress,
                                                workers, chunksize)
    workers = min(workers, len(seeds))  # no more workers than seeds
    if chunksize is None:  # a few chunks per worker
        chunksize = -(-len(seeds) // (MONTE_CARLO_CHUNKS_PER_WORKER * max(workers, 1)))
    chunks = [seeds[i:i + chunksize] for i in range(0, len(seeds), chunksize)]
    report = _Progress(progress, len(seeds))
    try:
        runs = [run for chunk in _run(chunks, estimate, executor, workers, report)
                for run in chunk]
    finally:
        report.close()
    return MonteCarloResult(runs, truth)  # refuses runs, or a truth, naming other parameters


def _checked(estimate, seeds, truth, executor, progress, workers, chunksize):
    """The arguments of :func:`monte_carlo`, checked: ``(seeds, truth, workers, chunksize)``.

    A chunksize not given stays None (the caller sizes it by the seeds and workers).
    """
    as_instance(estimate, "estimate", Callable, "a callable seed -> result")
    if isinstance(seeds, (str, bytes)) or not hasattr(seeds, "__iter__"):
        raise TypeError(f"seeds must be a sequence of integers; got {type(seeds).__name__}")
    seeds = [as_int(s, "seeds", minimum=0) for s in seeds]
    if not seeds:
        raise ValueError("seeds must not be empty")
    repeated = sorted({s for s in seeds if seeds.count(s) > 1})
    if repeated:  # the same noise twice would shrink the scatter
        raise ValueError(f"seeds must be distinct (a repeated seed repeats its noise and "
                         f"understates the scatter); got {repeated} more than once")
    if truth is not None:
        as_names(as_instance(truth, "truth", Mapping, "a mapping of parameter name -> value"),
                 "truth (its parameter names)")
        truth = {k: as_finite_scalar(v, f"truth[{k!r}]") for k, v in truth.items()}
    as_instance(executor, "executor", (concurrent.futures.Executor, type(None)),
                "a concurrent.futures.Executor or None")
    as_instance(progress, "progress", (bool, Callable), "True, False or a callable")
    if workers is not None and executor is not None:
        raise ValueError("give executor or workers, not both (workers sizes the default "
                         "process pool)")
    workers = MONTE_CARLO_WORKERS if workers is None else as_int(workers, "workers", minimum=0)
    chunksize = None if chunksize is None else as_int(chunksize, "chunksize", minimum=1)
    return seeds, truth, workers, chunksize


def _row(seed, result):
    """The :class:`MonteCarloRun` of one seed's result (small to send back from a worker)."""
    if not all(hasattr(result, k) for k in ("params", "std", "success")):
        raise TypeError(f"estimate(seed) must return a result with .params, .std and .success "
                        f"(an OutputErrorResult); got {type(result).__name__} for seed {seed}")
    return MonteCarloRun(seed, bool(result.success),
                         {k: float(v) for k, v in result.params.items()},
                         {k: float(v) for k, v in result.std.items()},
                         str(getattr(result, "message", "")))


def _init_worker(estimate):
    """Initializer of a pool's worker: one BLAS thread, the estimate function kept.

    The limit is set in the worker (by threadpoolctl), never through the
    parent's environment: ``os.environ`` is the whole process's, and
    changing it while the pool starts would reach every thread's
    subprocesses and race with studies run in other threads.
    """
    limit_process_blas(1)
    _WORKER["estimate"] = estimate


@single_blas_thread
def _task(args):
    """One chunk ``(seeds, estimate)``: its runs. ``estimate`` is None in a warm worker.

    One BLAS thread in every path (serial, pool, any executor), so that the
    results are the same bit for bit wherever a chunk runs.
    """
    seeds, estimate = args
    estimate = _WORKER["estimate"] if estimate is None else estimate
    return [_row(seed, estimate(seed)) for seed in seeds]


def _pool(workers, estimate):
    """A pool of warm workers: forked where safe, else spawned.

    Forked (no import in the workers: the pool starts in milliseconds) when
    the process runs no other Python thread and the interpreter is older
    than 3.12, which deprecates forking a process that has threads (it
    counts the BLAS library's too); spawned otherwise (each worker then
    imports the package once, about a second).
    """
    safe_fork = ("fork" in multiprocessing.get_all_start_methods()
                 and threading.active_count() == 1 and sys.version_info < (3, 12))
    context = multiprocessing.get_context("fork" if safe_fork else "spawn")
    return concurrent.futures.ProcessPoolExecutor(
        max_workers=workers, mp_context=context, initializer=_init_worker, initargs=(estimate,))


def _run(chunks, estimate, executor, workers, report):
    """Runs of every chunk, in the order of `chunks` (not of completion)."""
    if executor is None and workers == 0:  # the serial loop, in this process
        results = []
        for seeds in chunks:
            results.append(_task((seeds, estimate)))
            report.update(len(seeds))
        return results
    own = executor is None
    if own:  # no more workers than chunks (a worker without a chunk is started for nothing)
        executor = _pool(min(workers, len(chunks)), estimate)
    try:
        futures = {executor.submit(_task, (seeds, None if own else estimate)): i
                   for i, seeds in enumerate(chunks)}
        results = [None] * len(chunks)
        for future in concurrent.futures.as_completed(futures):
            results[futures[future]] = future.result()
            report.update(len(chunks[futures[future]]))
        return results
    finally:
        if own:
            executor.shutdown()


class _Progress:
    """Progress of a study: a callable, tqdm on a terminal, or plain lines on stderr."""

    def __init__(self, progress, total):
        self.progress, self.total, self.done = progress, total, 0
        self.bar = None
        self.terminal = sys.stderr.isatty()
        if progress is True and self.terminal:
            try:  # a bar where tqdm is installed (the "progress" extra)
                self.bar = optional_module("tqdm").tqdm(total=total, desc="Monte Carlo",
                                                        unit="estimate")
            except ImportError:  # plain lines instead
                self.bar = None

    def update(self, count):
        self.done += count
        if callable(self.progress):
            self.progress(self.done, self.total)
        elif self.bar is not None:
            self.bar.update(count)
        elif self.progress:
            start, end = ("\r", "") if self.terminal else ("", "\n")
            print(f"{start}Monte Carlo: {self.done}/{self.total} estimates", end=end,
                  file=sys.stderr, flush=True)

    def close(self):
        if self.bar is not None:
            self.bar.close()
        elif self.progress is True and self.terminal:
            print(file=sys.stderr)
