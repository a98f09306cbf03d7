"""Benchmark: the exact Wagner function against naive adaptive quadrature.

Prints, measured in one run on this machine: time per point of
``unsteady_ss.wagner`` (branch-cut Gauss rule) and of a naive evaluation by
adaptive quadrature of the Fourier-integral inversion
``phi(s) = (2/pi) int_0^inf Re C(k) sin(k s)/k dk`` (QUADPACK QAWF, one call
per point), their ratio, and the largest difference between the two.

Run: ``python benchmarks/bench_wagner.py``
"""

import time

import numpy as np
from scipy import integrate

import _record
from _timing import best_time_per_point, blas_threads_comparison
from unsteady_ss import theodorsen, wagner
from unsteady_ss.aero import _wagner_function as wagner_function


def naive_wagner(s):
    """(2/pi) int_0^inf F(k)/k sin(k s) dk per point, QAWF (adaptive)."""
    def f(k):
        return float(np.real(theodorsen(k))) / k if k > 0 else 0.0

    out = []
    for x in np.atleast_1d(s):
        if x == 0:
            out.append(0.5)
            continue
        # F(k)/k ~ 1/k at k -> 0: integrate [0, 1] with the sin weight, then QAWF.
        head = integrate.quad(f, 0.0, 1.0, weight="sin", wvar=x, limit=200)[0]
        tail = integrate.quad(lambda k: f(k + 1.0), 0.0, np.inf, weight="sin", wvar=x,
                              limlst=200)[0]
        # shift: sin(x (k + 1)) = sin(xk) cos(x) + cos(xk) sin(x)
        tail_cos = integrate.quad(lambda k: f(k + 1.0), 0.0, np.inf, weight="cos", wvar=x,
                                  limlst=200)[0]
        out.append(2 / np.pi * (head + tail * np.cos(x) + tail_cos * np.sin(x)))
    return np.array(out)


def main():
    s = np.linspace(0.0, 200.0, 100_001)
    wagner(s[:10])  # build the cached rule
    best, fast = best_time_per_point(wagner, s)
    threads = blas_threads_comparison(wagner_function._wagner_exact.__wrapped__, s)
    sub = s[::2500]  # 41 points for the slow method
    t0 = time.perf_counter()
    slow = naive_wagner(sub)
    t_slow = (time.perf_counter() - t0) / sub.size
    err = float(np.max(np.abs(fast[::2500] - slow)))
    print(f"exact Wagner, branch-cut rule : {1e6 * best:9.2f} us per point ({s.size} points)")
    print(f"  kernel under 1 / 2 BLAS threads: {1e6 * threads[1]:.2f} / {1e6 * threads[2]:.2f} "
          f"us per point ({threads[2] / threads[1]:.2f}x)")
    print(f"naive adaptive Fourier (QAWF): {1e6 * t_slow:9.2f} us per point ({sub.size} points)")
    print(f"ratio naive / ours           : {t_slow / best:9.0f}")
    print(f"max |difference| on s in [0, 200]: {err:.2e}")
    summary = (f"exact Wagner function {1e6 * best:.1f} us per point (1e5 points, one BLAS "
               f"thread; the same kernel under two threads {threads[2] / threads[1]:.1f}x "
               f"slower); naive adaptive Fourier quadrature {1e3 * t_slow:.0f} ms per point: "
               f"{t_slow / best:.0f} times slower; max difference {err:.1e} on s in [0, 200]")
    _record.record("bench_wagner", {"us_per_point": 1e6 * best,
                                    "us_per_point_blas_threads": {k: 1e6 * v for k, v in
                                                                  threads.items()},
                                    "naive_us_per_point": 1e6 * t_slow, "max_difference": err,
                                    "points": s.size}, summary)


if __name__ == "__main__":
    main()
