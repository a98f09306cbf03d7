"""Benchmark: ``frequency_output_error`` against ``output_error`` on the same two manoeuvres.

The unsteady Navion (the lag-state model of ``LongitudinalModel(navion(),
"unsteady")``, 14 states), eight parameters in which its matrices are
affine (the four of Table 1, ``Cmq``, ``Cmde``, ``Czde``, ``CLa_t``, the
wing's lift slope, the downwash lag's rate ``h`` of Eq. 16, the wing-body
``cm_alpha`` and ``cz_q``; the builder states its matrix derivatives, so
``output_error`` calls it 3 times, the first model with its derivatives,
the build that confirms the affine form at the first step and the final
estimate's, ``frequency_output_error`` twice, the first model with its
derivatives and the build that confirms the estimate), two manoeuvres of
1,400 samples (35 s at 40 samples per second: logarithmic sweeps of 0.4-12
and 0.8-15 rad/s over 28 s, then at rest), alpha, q and n_z measured with
white noise. Both estimators start from 0.8 times the truth; the time
domain fits the samples, the frequency domain the finite Fourier
transforms on 1-15 rad/s (the transforms are inside its timing). The best
of ``--repeat`` whole fits of each, the fits of the two alternating, and
their ratio, are printed. Target: ``frequency_output_error`` at least 10
times faster. Printed too: the CPU times (the machine is shared), the time
of one build and of one call for the derivatives, and the ratio without
the builder's calls (which both estimators pay, and which bound the
ratio).

Run: ``python benchmarks/bench_frequency.py [--repeat 7]``
"""

import argparse
import time

import _record
import control
import numpy as np

import unsteady_ss as us

NAMES = ["Cmq", "Cmde", "Czde", "CLa_t", "wing_lift_slope", "h", "cm_alpha", "cz_q"]
OUTPUTS = ["alpha", "q", "n_z"]
NOISE = {"alpha": np.deg2rad(0.05), "q": np.deg2rad(0.1), "n_z": 0.005}
DT, SAMPLES = 0.025, 1400
OMEGA = np.arange(6, 84) * 2 * np.pi / (SAMPLES * DT)  # DFT bins, 1.1 to 15 rad/s


def manoeuvres(model, seed=0):
    """Two sweeps through the lag-state model, with noise."""
    t = np.arange(SAMPLES) * DT
    sys = model.statespace(OUTPUTS)
    rng = np.random.default_rng(seed)
    records = []
    for band in ((0.4, 12.0), (0.8, 15.0)):
        u = np.zeros(t.size)
        on = t <= 28.0
        u[on] = us.frequency_sweep(t[on], band, np.deg2rad(1.0), method="logarithmic")
        y = control.forced_response(sys, t, u).outputs
        records.append(us.FlightData(t, {"elevator": u}, {
            k: y[i] + NOISE[k] * rng.standard_normal(t.size) for i, k in enumerate(OUTPUTS)}))
    return records


def best(functions, repeat):
    """The best wall-clock and CPU times of `repeat` calls of each function, interleaved.

    The calls alternate (one of each in turn), so a change of the machine's
    load during the run falls on both estimators alike; returns
    ``{function: (wall s, CPU s, result)}``.
    """
    times = {f: ([], []) for f in functions}
    results = {}
    for _ in range(repeat):
        for function in functions:
            t0, c0 = time.perf_counter(), time.process_time()
            results[function] = function()
            times[function][0].append(time.perf_counter() - t0)
            times[function][1].append(time.process_time() - c0)
    return {f: (min(wall), min(cpu), results[f]) for f, (wall, cpu) in times.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    model = us.LongitudinalModel(us.navion(), "unsteady")
    records = manoeuvres(model)
    truth = model.values(NAMES)
    start = {k: 0.8 * v for k, v in truth.items()}
    builder = model.builder(NAMES)

    def in_frequency():
        data = [us.fourier_transform(r, OMEGA) for r in records]
        return us.frequency_output_error(builder, start, data)

    def in_time():
        return us.output_error(builder, start, records)

    timed = best([in_time, in_frequency], args.repeat)
    (time_fit, time_cpu, oe), (freq_fit, freq_cpu, fe) = timed[in_time], timed[in_frequency]
    ratio = time_fit / freq_fit
    cpu_ratio = time_cpu / freq_cpu
    t0 = time.perf_counter()
    for j in range(20):  # builds at moving values, as in a fit
        builder({k: v * (0.8 + 0.01 * j) for k, v in truth.items()})
    build_time = (time.perf_counter() - t0) / 20
    t0 = time.perf_counter()
    for j in range(20):
        builder.matrix_derivatives({k: v * (0.8 + 0.01 * j) for k, v in truth.items()})
    derivative_time = (time.perf_counter() - t0) / 20
    # each fit asks for the derivatives once (the start: the model is affine), the rest builds
    builds = derivative_time + (fe.extra.builds - 1) * build_time
    oe_builds = derivative_time + (oe.extra.builds - 1) * build_time
    print(f"output_error: {time_fit:.2f} s, {oe.iterations} iterations, success {oe.success}")
    print(f"frequency_output_error: {freq_fit:.3f} s, {fe.iterations} iterations, "
          f"success {fe.success}")
    for k in NAMES:
        print(f"  {k:18s} truth {truth[k]:9.4f}  time {oe.params[k]:9.4f} +- {oe.std[k]:.4f}  "
              f"frequency {fe.params[k]:9.4f} +- {fe.std[k]:.4f}")
    print(f"ratio: {ratio:.1f} (target >= 10); one build {1e3 * build_time:.2f} ms, the "
          f"derivatives {1e3 * derivative_time:.2f} ms; {fe.extra.builds} builder calls = "
          f"{builds:.4f} s of the frequency fit, {oe.extra.builds} of output_error's; ratio "
          f"without them {(time_fit - oe_builds) / (freq_fit - builds):.1f}; CPU time "
          f"{time_cpu:.3f} s against {freq_cpu:.3f} s, ratio {cpu_ratio:.1f}")
    figures = {"output_error_s": time_fit, "frequency_output_error_s": freq_fit,
               "ratio": ratio, "cpu_ratio": cpu_ratio, "output_error_cpu_s": time_cpu,
               "frequency_output_error_cpu_s": freq_cpu,
               "output_error_iterations": oe.iterations,
               "frequency_output_error_iterations": fe.iterations,
               "build_ms": 1e3 * build_time, "derivatives_ms": 1e3 * derivative_time,
               "frequency_builds": fe.extra.builds,
               "output_error_builds": oe.extra.builds,
               "samples": 2 * SAMPLES, "frequencies": 2 * OMEGA.size, "parameters": len(NAMES)}
    _record.record("bench_frequency", figures,
                   f"frequency_output_error {freq_fit:.2f} s, {ratio:.1f}x faster than "
                   f"output_error (CPU time {cpu_ratio:.1f}x; target >= 10), 2 x 1400 samples, "
                   f"8 parameters; {fe.extra.builds} builder calls (the derivatives "
                   f"{1e3 * derivative_time:.1f} ms, a build {1e3 * build_time:.1f} ms), "
                   f"{oe.extra.builds} of output_error's")


if __name__ == "__main__":
    main()
