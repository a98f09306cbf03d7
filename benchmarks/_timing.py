"""Timing helpers shared by the benchmarks."""

import time

from threadpoolctl import threadpool_limits


def best_time_per_point(function, s, repeat=3):
    """The best of `repeat` runs of ``function(s)``, in seconds per point, and its value."""
    best, value = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        value = function(s)
        best = min(best, (time.perf_counter() - t0) / s.size)
    return best, value


def blas_threads_comparison(kernel, s, repeat=3):
    """Best time per point [s] of `kernel` under one BLAS thread (as the package
    runs it) and under two, interleaved: ``{1: t1, 2: t2}``."""
    best = {1: float("inf"), 2: float("inf")}
    for _ in range(repeat):
        for threads in (1, 2):
            with threadpool_limits(limits=threads, user_api="blas"):
                t0 = time.perf_counter()
                kernel(s)
                best[threads] = min(best[threads], (time.perf_counter() - t0) / s.size)
    return best


def interleaved_best(methods, repeat, *args):
    """Every ``methods[name](*args)`` run `repeat` times, interleaved (each once a round).

    Returns ``(best, outputs)``: per name, the best wall time [s] and what its
    last run returned.
    """
    best, outputs = {k: float("inf") for k in methods}, {}
    for _ in range(repeat):
        for name, fn in methods.items():
            t0 = time.perf_counter()
            outputs[name] = fn(*args)
            best[name] = min(best[name], time.perf_counter() - t0)
    return best, outputs
