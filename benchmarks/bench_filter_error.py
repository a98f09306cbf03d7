"""Benchmark: ``filter_error`` against ``output_error`` per iteration, on the same linear problem.

The short-period model of ``tests/identification/test_filter_error.py``
(states alpha and q, four derivatives; process noise on both states, 20 s
at 50 Hz, 1000 samples, two outputs), sampled exactly from the stochastic
model. Both estimators start from 0.8 times the truth; the time per
iteration of each (best of ``--repeat`` whole fits, the two in turn in
each round, in wall and in CPU time) and their ratios are printed. Target:
at most 3 (the filter-error method's sensitivities come from the filter's
sensitivity equations: the moved models sampled in one batched ``expm``,
one Stein equation and one recursion for all parameters, against output
error's one augmented simulation).

A second case: the Navion (quasi-steady, four derivatives) in Dryden
turbulence of ``tests/identification/test_filter_error_gust.py``, 30 s at
50 Hz, the gust as the fit's process noise (a Dryden filter on ``w_gust``,
``sigma_w`` estimated: a filter of eight states), against output error on
the same record.

A third: the Navion's lateral model (``LateralModel(navion("complete"))``,
all 15 derivatives) in white process noise on beta, p, r and phi, 321
samples at 20 Hz of 3211 aileron and rudder inputs, five outputs: 24
parameters with ``F`` and ``sqrt R``. Target: converged in under 2 s.

Run: ``python benchmarks/bench_filter_error.py [--repeat 3]``
"""

import argparse
import sys
import time
from pathlib import Path

import _record
import numpy as np
import scipy.linalg

import unsteady_ss as us
from unsteady_ss.lti import simulate

TESTS = Path(__file__).resolve().parents[1] / "tests"
sys.path[:0] = [str(TESTS), str(TESTS / "identification")]  # the cases and their reference
import test_filter_error as case  # noqa: E402  (the test's model and record)
import test_filter_error_gust as gust_case  # noqa: E402  (the turbulence case)


def per_iteration(functions, repeat):
    """Per function the best wall time per iteration of `repeat` whole fits, the best CPU
    time, and the fit; the functions run in turn in each round (a shared machine's load
    then weighs on each alike)."""
    best = [[float("inf"), float("inf"), None] for _ in functions]
    for _ in range(repeat):
        for entry, function in zip(best, functions, strict=True):
            t0, c0 = time.perf_counter(), time.process_time()
            result = function()
            n = max(result.iterations, 1)
            entry[0] = min(entry[0], (time.perf_counter() - t0) / n)
            entry[1] = min(entry[1], (time.process_time() - c0) / n)
            entry[2] = result
    return best


LATERAL = ("cy_beta", "cl_beta", "cn_beta", "cl_p", "cn_p", "cl_r", "cn_r", "cl_delta_a",
           "cn_delta_a", "cy_delta_r", "cl_delta_r", "cn_delta_r", "cy_p", "cy_r", "cy_delta_a")
LATERAL_OUTPUTS = ("beta", "p", "r", "phi", "a_y")


def lateral_record(model, seed=0, dt=0.05):
    """321 samples of the lateral model in white process noise (sampled exactly), measured."""
    sys = model.statespace(list(LATERAL_OUTPUTS))
    t = np.arange(321) * dt
    u = np.column_stack([us.multistep(t, "3211", 0.5, np.radians(5.0), start=1.0),
                         us.multistep(t, "3211", 0.5, np.radians(5.0), start=8.0)])
    a, b, c, d = (np.asarray(m) for m in (sys.A, sys.B, sys.C, sys.D))
    n = a.shape[0]
    block = scipy.linalg.expm(np.block([[-a, np.diag([0.005, 0.02, 0.01, 0.0]) ** 2],
                                        [np.zeros((n, n)), a.T]]) * dt)  # Van Loan
    phi = block[n:, n:].T
    vals, vecs = np.linalg.eigh(phi @ block[:n, n:])
    root = vecs * np.sqrt(np.clip(vals, 0.0, None))
    rng = np.random.default_rng(seed)
    x = np.zeros((t.size, n))
    for k in range(1, t.size):
        x[k] = phi @ x[k - 1] + root @ rng.standard_normal(n)
    sigma = np.array([*np.radians([0.1, 0.2, 0.2, 0.1]), 0.05])
    z = simulate(a, b, c, d, u, dt) + x @ c.T + sigma * rng.standard_normal((t.size, 5))
    return us.FlightData(t, {"aileron": u[:, 0], "rudder": u[:, 1]},
                         {k: z[:, i] for i, k in enumerate(LATERAL_OUTPUTS)})


def lateral_fit(repeat):
    """The best wall time of the 24-parameter lateral fit, and the fit."""
    model = us.LateralModel(us.navion("complete"))
    data = lateral_record(model)
    start = {k: 0.8 * v for k, v in model.values(list(LATERAL)).items()}
    best, fit = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        fit = us.filter_error(model.builder(list(LATERAL)), start, data,
                              process_noise={k: 0.01 for k in ("beta", "p", "r", "phi")})
        best = min(best, time.perf_counter() - t0)
    return best, fit


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    data = case.short_period_record(3)
    start = {k: 0.8 * v for k, v in case.SP_TRUTH.items()}
    noise = {"alpha": 0.01, "q": 0.01}
    (fem_time, fem_cpu, fem), (oem_time, oem_cpu, oem) = per_iteration(
        [lambda: us.filter_error(case.short_period, start, data, process_noise=noise),
         lambda: us.output_error(case.short_period, start, data)], args.repeat)
    ratio, cpu_ratio = fem_time / oem_time, fem_cpu / oem_cpu
    model = us.LongitudinalModel(us.navion(), "quasisteady")
    names = ["Cmq", "Cmde", "CLa_t", "Czde"]
    navion = gust_case.navion_record(0, model)
    navion_start = {k: 0.8 * v for k, v in model.values(names).items()}
    gust = us.ShapingFilter(us.DrydenFilterBuilder(model.aircraft, 533.0), {"sigma_w": 1.0})
    (gust_time, _, gust_fit), (gust_oe_time, _, gust_oe) = per_iteration(
        [lambda: us.filter_error(model.builder(names, gust=True), navion_start, navion,
                                 input_noise={"w_gust": gust}),
         lambda: us.output_error(model.builder(names), navion_start, navion)], args.repeat)
    print(f"Navion in turbulence: filter_error {gust_fit.iterations} iterations, "
          f"{1e3 * gust_time:.1f} ms each; output_error {gust_oe.iterations}, "
          f"{1e3 * gust_oe_time:.1f} ms each")
    lateral_time, lateral = lateral_fit(args.repeat)
    print(f"lateral, {len(lateral.std)} parameters: {lateral.iterations} iterations, "
          f"{lateral_time:.2f} s (target < 2 s), success {lateral.success}")
    print(f"filter_error: {fem.iterations} iterations, {1e3 * fem_time:.1f} ms each "
          f"({1e3 * fem_cpu:.1f} ms CPU)")
    print(f"output_error: {oem.iterations} iterations, {1e3 * oem_time:.1f} ms each "
          f"({1e3 * oem_cpu:.1f} ms CPU)")
    print(f"ratio per iteration: {ratio:.1f} wall, {cpu_ratio:.1f} CPU (target <= 3)")
    figures = {"filter_error_ms_per_iteration": 1e3 * fem_time,
               "output_error_ms_per_iteration": 1e3 * oem_time,
               "ratio": ratio, "filter_error_cpu_ms_per_iteration": 1e3 * fem_cpu,
               "output_error_cpu_ms_per_iteration": 1e3 * oem_cpu, "cpu_ratio": cpu_ratio,
               "filter_error_iterations": fem.iterations,
               "output_error_iterations": oem.iterations,
               "gust_filter_error_ms_per_iteration": 1e3 * gust_time,
               "gust_filter_error_iterations": gust_fit.iterations,
               "gust_output_error_ms_per_iteration": 1e3 * gust_oe_time,
               "lateral_parameters": len(lateral.std), "lateral_iterations": lateral.iterations,
               "lateral_seconds": lateral_time}
    _record.record("bench_filter_error", figures,
                   f"filter_error {1e3 * fem_time:.1f} ms per iteration, "
                   f"{ratio:.1f}x output_error's (CPU {cpu_ratio:.1f}x; target <= 3)")


if __name__ == "__main__":
    main()
