"""Benchmark: the Monte-Carlo study, serial loop against warm worker pools.

``unsteady_ss.paper.experiment.monte_carlo`` with S seeds (default 200) of
the paper's case (quasi-steady estimator on unsteady data, 3-2-1-1): the
serial loop in this process (``workers=0``), a pool of one worker and a pool
of two (chunks of seeds per task, the fits handed to each worker once),
interleaved over the repeats, minimum wall time of each, whole calls
(pool start included). The aerodynamic fits, which every study needs once
and ``fit_aerodynamics`` keeps per process, are timed apart first (the
one serial part a study cannot share out). Checks that the three
summaries are the same bit for bit.

Run: ``python benchmarks/bench_monte_carlo.py [--seeds 200] [--repeat 3]``
"""

import argparse
import functools
import time

import _record
import _timing
from unsteady_ss import fit_aerodynamics, navion
from unsteady_ss.paper.experiment import monte_carlo


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=200)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    seeds = range(args.seeds)
    t0 = time.perf_counter()
    fit_aerodynamics(navion())  # the first call fits; the studies below find the fits kept
    fits_s = time.perf_counter() - t0
    print(f"the aerodynamic fits, once per process: {fits_s:.2f} s")
    runs = {"serial": 0, "1 worker": 1, "2 workers": 2}
    best, out = _timing.interleaved_best(
        {k: functools.partial(monte_carlo, seeds, workers=w, progress=False)
         for k, w in runs.items()}, args.repeat)
    same = all(out[k] == out["serial"] for k in runs)
    speed = {k: best["serial"] / v for k, v in best.items()}
    for k in runs:
        print(f"{k:>10}: {best[k]:7.2f} s  speed-up {speed[k]:.2f}x")
    print("results identical to the serial loop bit for bit:", same)
    summary = (f"{args.seeds} seeds of the paper's case: serial loop {best['serial']:.1f} s; "
               f"1 worker {best['1 worker']:.1f} s ({speed['1 worker']:.2f}x), 2 workers "
               f"{best['2 workers']:.1f} s (**{speed['2 workers']:.2f}x**); results "
               f"{'identical' if same else 'NOT identical'} to the serial loop bit for bit; the "
               f"fits, once per process and kept, {fits_s:.2f} s before the first study")
    _record.record("bench_monte_carlo", {"seeds": args.seeds, "repeat": args.repeat,
                                         "seconds": best, "speed_up": speed,
                                         "fits_seconds": fits_s,
                                         "bit_identical": same}, summary)
    print(summary)


if __name__ == "__main__":
    main()
