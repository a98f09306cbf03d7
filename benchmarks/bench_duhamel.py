"""Benchmark: simulating the unsteady Navion, lag states against Duhamel.

One model, three algorithms. The model is the unsteady Navion with the
exponential and rational fits of ``fit_aerodynamics`` (the lag-state model's
own indicial functions); its response to a smoothed 3-2-1-1 elevator input over 60 s
sampled with N points is computed

* by the lag-state ``control.StateSpace`` model, first-order hold in the
  Schur basis (``unsteady_ss.simulate``), O(N);
* by waveform relaxation of Eq. 25-28 with the Duhamel integrals of the
  same indicial functions summed directly (``integrate_longitudinal(...,
  method="direct")``), O(N^2) per sweep;
* the same with FFT convolution (``method="fft"``), O(N log N) per sweep.

Accuracy: max |q - q_ref| / max |q_ref| with q_ref the Richardson
extrapolation of the FFT Duhamel solutions at the largest N and N/2 (the
quadrature is second order), interpolated to each grid.

Run: ``python benchmarks/bench_duhamel.py [--max-direct 100000] [--max 1000000]``
"""

import argparse
import time

import numpy as np

import _record
import unsteady_ss as us


def smooth_3211(t, amplitude=np.radians(1.0), unit=0.3, start=1.0, ramp=0.1):
    """A 3-2-1-1 whose edges are raised-cosine ramps of `ramp` seconds.

    Smooth, so that every grid samples the same continuous input and the
    errors below are those of the algorithms (a sharp-edged input would be a
    different piecewise-linear input on every grid).
    """
    out = np.zeros_like(t)
    level, t0 = 0.0, start
    for width, sign in ((3, 1), (2, -1), (1, 1), (1, -1), (0, 0)):
        target = sign * amplitude
        x = np.clip((t - t0) / ramp, 0.0, 1.0)
        out += (target - level) * 0.5 * (1 - np.cos(np.pi * x))
        level, t0 = target, t0 + width * unit
    return out


def kernels_of(fits, tail_arm):
    c = fits.constants
    ei = fits.ei.model
    lag = c.downwash_lag_model()

    def downwash(s):
        return lag(s) - 2.0 * c.f * ei.step_response(s)  # step response of 1 - g p/(p+h) - 2f R(p)

    return {"wing": fits.wing, "tail": c.tail_lift_model(),
            "downwash": us.SingularIndicial(downwash, tail_arm, 0.0)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max", type=int, default=1_000_000, help="largest N")
    parser.add_argument("--max-direct", type=int, default=100_000, help="largest N for direct")
    args = parser.parse_args()
    ac = us.navion()
    fits = us.fit_aerodynamics(ac)
    sys = us.longitudinal_model(ac, "unsteady", fits=fits)
    kernels = kernels_of(fits, ac.airframe.wing_tail_geometry().tail_arm)
    duration = 60.0
    sizes = [n for n in (1_000, 10_000, 100_000, 1_000_000) if n <= args.max]

    def grid(n):
        t = np.linspace(0.0, duration, n)
        return t, smooth_3211(t)

    # reference: Richardson from the two finest FFT solutions
    n_fine = sizes[-1]
    t_f, e_f = grid(n_fine)
    t_h, e_h = grid((n_fine + 1) // 2)
    q_f = us.integrate_longitudinal(ac, t_f, e_f, kernels=kernels, method="fft").states["q"]
    q_h = us.integrate_longitudinal(ac, t_h, e_h, kernels=kernels, method="fft").states["q"]
    q_ref_h = (4 * np.interp(t_h, t_f, q_f) - q_h) / 3
    peak = np.max(np.abs(q_ref_h))

    def error(t, q):
        return np.max(np.abs(q - np.interp(t, t_h, q_ref_h))) / peak

    print(f"Navion, unsteady model ({sys.nstates} states), smoothed 3-2-1-1 elevator, "
          f"{duration:g} s; error = max|q - q_ref| / max|q_ref|")
    print(f"{'N':>9} | {'lag states':>22} | {'Duhamel direct':>24} | {'Duhamel FFT':>22} |"
          f" {'direct/lag':>10} | {'FFT/lag':>8}")
    print(f"{'':>9} | {'time [s]   error':>22} | {'time [s]   error':>24} | "
          f"{'time [s]   error':>22} |")
    a, b, c, d = (np.asarray(m) for m in (sys.A, sys.B, sys.C, sys.D))
    iq = sys.output_labels.index("q")
    rows = []
    for n in sizes:
        t, e = grid(n)
        t0 = time.perf_counter()
        q_lag = us.simulate(a, b, c, d, e[:, None], t[1] - t[0])[:, iq]
        t_lag = time.perf_counter() - t0
        t0 = time.perf_counter()
        sim = us.integrate_longitudinal(ac, t, e, kernels=kernels, method="fft")
        t_fft = time.perf_counter() - t0
        row = (f"{n:>9} | {t_lag:9.4f}  {error(t, q_lag):9.1e} | ")
        if n <= args.max_direct:
            t0 = time.perf_counter()
            direct = us.integrate_longitudinal(ac, t, e, kernels=kernels, method="direct")
            t_dir = time.perf_counter() - t0
            row += f"{t_dir:9.3f}  {error(t, direct.states['q']):9.1e}     | "
            ratio = f"{t_dir / t_lag:10.0f}"
        else:
            row += f"{'(not run)':>24} | "
            ratio = f"{'-':>10}"
        row += f"{t_fft:9.3f}  {error(t, sim.states['q']):9.1e} | {ratio} | {t_fft / t_lag:8.1f}"
        print(row, flush=True)
        rows.append({"N": n, "lag_seconds": t_lag, "lag_error": float(error(t, q_lag)),
                     "fft_seconds": t_fft, "fft_error": float(error(t, sim.states["q"])),
                     "direct_seconds": t_dir if n <= args.max_direct else None,
                     "direct_error": (float(error(t, direct.states["q"]))
                                      if n <= args.max_direct else None)})
    print(f"(relaxation sweeps per Duhamel run: {sim.iterations})")

    # cost against the number of lag states: Ei-term order
    print("\nCost against the number of states (N = 100000, lag-state simulation):")
    t, e = grid(100_000)
    by_states = {}
    for order in (2, 4, 7, 10, 14):
        ei = us.fit_ei_term(ac.airframe.wing_tail_geometry().singularity_location, order=order)
        f2 = us.AerodynamicFits(fits.wing, fits.wing_max_error, fits.constants,
                                fits.constants_errors, ei, fits.geometry)
        s2 = us.longitudinal_model(ac, "unsteady", fits=f2)
        a, b, c, d = (np.asarray(m) for m in (s2.A, s2.B, s2.C, s2.D))
        t0 = time.perf_counter()
        us.simulate(a, b, c, d, e[:, None], t[1] - t[0])
        by_states[s2.nstates] = time.perf_counter() - t0
        print(f"  {s2.nstates:3d} states: {by_states[s2.nstates]:.3f} s")
    parts = []
    for r in rows:
        text = f"N = {r['N']:.0e}: lag states {r['lag_seconds']:.3g} s (error {r['lag_error']:.1e})"
        if r["direct_seconds"] is not None:
            text += (f", direct Duhamel {r['direct_seconds']:.3g} s ({r['direct_error']:.1e}): "
                     f"{r['direct_seconds'] / r['lag_seconds']:.0f}x")
        text += (f", FFT Duhamel {r['fft_seconds']:.3g} s ({r['fft_error']:.1e}): "
                 f"{r['fft_seconds'] / r['lag_seconds']:.1f}x")
        parts.append(text)
    states = sorted(by_states)
    summary = ("unsteady Navion, smoothed 3-2-1-1, 60 s; lag-state `simulate` against Duhamel "
               "relaxation (direct and FFT). " + "; ".join(parts)
               + ". Error = max |q - q_ref| / max |q_ref|, q_ref Richardson-extrapolated FFT "
               f"Duhamel. Lag-state cost at N = 1e5 from {by_states[states[0]]:.3f} s "
               f"({states[0]} states) to {by_states[states[-1]]:.3f} s ({states[-1]} states)")
    _record.record("bench_duhamel", {"rows": rows, "iterations": int(sim.iterations),
                                     "seconds_by_states": by_states}, summary)
    print(summary)


if __name__ == "__main__":
    main()
