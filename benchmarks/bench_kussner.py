"""Benchmark: the exact Küssner function against naive adaptive quadrature.

Prints, measured in one run on this machine: points per second and time per
point of ``unsteady_ss.aero._gust.kussner`` (fixed branch-cut Gauss rule with
the algebraic tail taken out in closed form, module docstring Eq. G5-G6) on
1e5 points of ``s`` in [0, 200], of a naive evaluation of the same
branch-cut integral

    psi(s) = 1 - int_0^inf exp(-x s) g(x) dx

by adaptive quadrature (QUADPACK QAGS on [0, 1], QAGI on [1, inf), one call
per point), their ratio, and the largest difference between the two.

Run: ``python benchmarks/bench_kussner.py``
"""

import time

import numpy as np
from scipy import integrate, special

import _record
from _timing import best_time_per_point, blas_threads_comparison
from unsteady_ss.aero import _gust as gust
from unsteady_ss.aero._gust import kussner


def density(x):
    """g(x) = e^x (I0 + I1) / (x^2 [(K0 - K1)^2 + pi^2 (I0 + I1)^2]), scalar x > 0."""
    i_sum = special.i0e(x) + special.i1e(x)
    k_diff = special.k0e(x) - special.k1e(x)
    return i_sum / (x * x * (np.exp(-4.0 * x) * k_diff**2 + np.pi**2 * i_sum**2))


def naive_kussner(s):
    """1 - int_0^inf exp(-x s) g(x) dx per point, adaptive QUADPACK."""
    out = []
    for v in np.atleast_1d(s):
        def f(x, v=v):
            return np.exp(-x * v) * density(x) if x > 0 else 1.0

        head = integrate.quad(f, 0.0, 1.0, limit=200, epsabs=1e-13)[0]
        tail = integrate.quad(f, 1.0, np.inf, limit=200, epsabs=1e-13)[0]
        out.append(1.0 - head - tail)
    return np.array(out)


def main():
    s = np.linspace(0.0, 200.0, 100_001)
    kussner(s[:10])  # build the cached rule
    t_fast, fast = best_time_per_point(kussner, s)
    threads = blas_threads_comparison(gust._kussner_exact.__wrapped__, s[1:])
    sub = s[1::2500]  # 41 points for the slow method (s > 0)
    t0 = time.perf_counter()
    slow = naive_kussner(sub)
    t_slow = (time.perf_counter() - t0) / sub.size
    err = float(np.max(np.abs(fast[1::2500] - slow)))
    print(f"exact Kussner, branch-cut rule: {1e6 * t_fast:9.2f} us per point, "
          f"{1.0 / t_fast:10.3g} points per second ({s.size} points)")
    print(f"  kernel under 1 / 2 BLAS threads: {1e6 * threads[1]:.2f} / {1e6 * threads[2]:.2f} "
          f"us per point ({threads[2] / threads[1]:.2f}x)")
    print(f"naive adaptive quadrature     : {1e6 * t_slow:9.2f} us per point, "
          f"{1.0 / t_slow:10.3g} points per second ({sub.size} points)")
    print(f"ratio naive / ours            : {t_slow / t_fast:9.0f}")
    print(f"max |difference| on s in (0, 200]: {err:.2e}")
    summary = (f"exact Kussner function {1e6 * t_fast:.1f} us per point (1e5 points, one BLAS "
               f"thread; the same kernel under two threads {threads[2] / threads[1]:.1f}x "
               f"slower); naive adaptive quadrature {1e3 * t_slow:.1f} ms per point: "
               f"{t_slow / t_fast:.0f} times slower; max difference {err:.1e} on s in (0, 200]")
    _record.record("bench_kussner", {"us_per_point": 1e6 * t_fast,
                                     "us_per_point_blas_threads": {k: 1e6 * v for k, v in
                                                                   threads.items()},
                                     "naive_us_per_point": 1e6 * t_slow, "max_difference": err,
                                     "points": s.size}, summary)


if __name__ == "__main__":
    main()
