"""Benchmark: the Monte-Carlo study, serial loop against 2 workers of each start method and dask.

``unsteady_ss.paper.experiment.monte_carlo`` of the paper's case
(quasi-steady estimator on unsteady data, 3-2-1-1) at S seeds (default 100
and 400): the serial loop in this process (``workers=0``); two workers of
the local pool under each start method (fork, forkserver, spawn), cold (a
one-off study: the pool started in the call and shut down at its end,
``keep_workers=False``; the forkserver's first call also starts its
server, timed apart) and warm (the pool kept from the study before); and a
dask ``LocalCluster`` of two worker processes of one thread (its start
timed apart; the first study on it, cold, imports the package in the
workers). Whole calls, minimum wall time over the repeats. The aerodynamic
fits, which every study needs once and ``fit_aerodynamics`` keeps per
process, are timed first (the one serial part a study cannot share out).
Checks that every table is the serial loop's bit for bit, and records the
load average before and after (the machine may be shared).

Run: ``python benchmarks/bench_monte_carlo.py [--seeds 100 400] [--repeat 3]``
"""

import argparse
import dataclasses
import functools
import os
import time

import _record
from unsteady_ss import Aircraft, fit_aerodynamics, monte_carlo, navion
from unsteady_ss.paper.experiment import estimate_case

METHODS = ("fork", "forkserver", "spawn")


@dataclasses.dataclass(frozen=True)
class PaperSeed:
    """One seed of the paper's study (``experiment.monte_carlo``'s estimate, the fits given)."""

    aircraft: Aircraft
    fits: object

    def __call__(self, seed):
        return estimate_case("quasisteady_on_unsteady", aircraft=self.aircraft, input_kind="3211",
                             seed=seed, fits=self.fits).result


def _timed(function, repeat):
    """Best wall time [s] of `repeat` calls of ``function()``, and the last value."""
    best, value = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        value = function()
        best = min(best, time.perf_counter() - t0)
    return best, value


def _local(estimate, seeds, repeat, first_call):
    """Seconds of two local workers per start method (cold, warm), and their tables."""
    seconds, tables = {}, []
    for method in METHODS:
        def study(keep, method=method):
            return monte_carlo(estimate, seeds, workers=2, start_method=method,
                               keep_workers=keep, progress=False)
        if method not in first_call:  # the first call of all (the forkserver's server starts)
            first_call[method], first = _timed(lambda: study(False), 1)
            tables.append(first)
        seconds[f"{method} cold"], cold = _timed(lambda: study(False), repeat)
        study(True)  # the pool that the warm studies find
        seconds[f"{method} warm"], warm = _timed(lambda: study(True), repeat)
        study(False)  # (one more warm study, which shuts the pool down)
        tables += [cold, warm]
    return seconds, tables


def _dask(estimate, seed_sets, repeat):
    """Seconds of a 2-process dask LocalCluster (its start; per seed count: cold, warm), tables."""
    distributed = __import__("distributed")
    t0 = time.perf_counter()
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address="127.0.0.1:0") as cluster, \
            distributed.Client(cluster) as client:
        start = time.perf_counter() - t0
        seconds, tables = {}, {}
        for n, seeds in seed_sets.items():
            study = functools.partial(monte_carlo, estimate, seeds, executor=client,
                                      progress=False)
            seconds[n], tables[n] = {}, []
            if n == next(iter(seed_sets)):  # the first study: the workers import the package
                seconds[n]["dask cold"], first = _timed(study, 1)
                tables[n].append(first)
            seconds[n]["dask warm"], warm = _timed(study, repeat)
            tables[n].append(warm)
    return start, seconds, tables


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[100, 400])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    load_before = os.getloadavg()
    t0 = time.perf_counter()
    fit_aerodynamics(navion())  # the first call fits; the studies below find the fits kept
    fits_s = time.perf_counter() - t0
    aircraft = navion()
    estimate = PaperSeed(aircraft, fit_aerodynamics(aircraft))
    seed_sets = {n: range(n) for n in args.seeds}
    seconds, serial, same, first_call = {}, {}, True, {}
    for n, seeds in seed_sets.items():
        seconds[n] = {}
        seconds[n]["serial"], serial[n] = _timed(
            functools.partial(monte_carlo, estimate, seeds, workers=0, progress=False),
            args.repeat)
        local, tables = _local(estimate, seeds, args.repeat, first_call)
        seconds[n].update(local)
        same &= all(table == serial[n] for table in tables)
    cluster_s, dask_s, dask_tables = _dask(estimate, seed_sets, args.repeat)
    for n in seed_sets:
        seconds[n].update(dask_s[n])
        same &= all(table == serial[n] for table in dask_tables[n])
    speed = {n: {k: s["serial"] / v for k, v in s.items()} for n, s in seconds.items()}
    load = [load_before[0], os.getloadavg()[0]]
    for n in seconds:
        for k, v in seconds[n].items():
            print(f"{n:4d} seeds {k:>16}: {v:7.2f} s  speed-up {speed[n][k]:.2f}x")
    print(f"first calls (the forkserver's server started): {first_call}")
    print(f"dask LocalCluster start: {cluster_s:.2f} s; load average {load}")
    print("results identical to the serial loop bit for bit:", same)
    parts = [f"{n} seeds: serial {seconds[n]['serial']:.1f} s, 2 workers cold/warm "
             + ", ".join(f"{m} {speed[n][m + ' cold']:.2f}x/{speed[n][m + ' warm']:.2f}x"
                         for m in METHODS)
             + "".join(f", dask {speed[n][k]:.2f}x ({k.split()[1]})" for k in seconds[n]
                       if k.startswith("dask"))
             for n in seconds]
    summary = ("2 workers against the serial loop (paper's case). " + "; ".join(parts)
               + f"; results {'identical' if same else 'NOT identical'} to the serial loop "
               f"bit for bit; load average {load[0]:.1f} before, {load[1]:.1f} after")
    _record.record("bench_monte_carlo", {
        "seeds": args.seeds, "repeat": args.repeat, "seconds": {str(n): s for n, s in
                                                                 seconds.items()},
        "speed_up": {str(n): s for n, s in speed.items()}, "first_call_seconds": first_call,
        "dask_cluster_start_seconds": cluster_s, "fits_seconds": fits_s,
        "load_average_before_after": load, "bit_identical": same}, summary)
    print(summary)


if __name__ == "__main__":
    main()
