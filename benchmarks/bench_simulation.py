"""Benchmark: ``simulate`` against python-control, scipy and a compiled C loop.

The unsteady Navion (lag-state model of ``fit_aerodynamics``, 14 states,
1 input, 10 outputs), a smoothed 3-2-1-1 elevator over 60 s sampled with N
points, first-order hold everywhere (the input linear between samples):

* ``unsteady_ss.simulate`` (block-diagonal basis, one ``lfilter`` per mode);
* ``control.forced_response`` (python-control, linear interpolation);
* ``scipy.signal.lsim`` (``interp=True``);
* the dense recursion ``x_{k+1} = Phi x_k + (G1 - G2) u_k + G2 u_{k+1}`` of
  the same discretisation in plain C (``foh_reference.c``), compiled here
  with ``cc -O3`` and called through ctypes; skipped, and said so, when no
  compiler is found.

Repeats are interleaved and the minimum of each is kept (the machine may be
shared). Accuracy: the largest output error against the same dense
recursion run in long double (``foh_recursion_ld``, 64-bit mantissa),
relative to the largest output; all four methods compute the same exact
discretisation, so this is their rounding. ``tests/lti/test_simulation_basis.py``
checks ``simulate`` against closed-form solutions.

Run: ``python benchmarks/bench_simulation.py [--max 1000000] [--repeat 3]``
"""

import argparse
import ctypes
import shutil
import subprocess
import tempfile
from pathlib import Path

import control
import numpy as np
from scipy import signal

import _record
import _timing
import unsteady_ss as us
from unsteady_ss.lti import foh_matrices

HERE = Path(__file__).resolve().parent


def smooth_3211(t, amplitude=np.radians(1.0), unit=0.3, start=1.0, ramp=0.1):
    """A 3-2-1-1 elevator [rad] whose edges are raised-cosine ramps of `ramp` s."""
    out = np.zeros_like(t)
    level, t0 = 0.0, start
    for width, sign in ((3, 1), (2, -1), (1, 1), (1, -1), (0, 0)):
        x = np.clip((t - t0) / ramp, 0.0, 1.0)
        out += (sign * amplitude - level) * 0.5 * (1 - np.cos(np.pi * x))
        level, t0 = sign * amplitude, t0 + width * unit
    return out


def compiled_reference(workdir):
    """The C recursion as a Python callable, or None (and why) without a compiler."""
    cc = shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")
    if cc is None:
        return None, "no C compiler found (cc, gcc, clang)"
    lib = Path(workdir) / "foh_reference.so"
    subprocess.run([cc, "-O3", "-shared", "-fPIC", "-o", str(lib),
                    str(HERE / "foh_reference.c")], check=True)
    version = subprocess.run([cc, "--version"], capture_output=True, text=True).stdout
    library = ctypes.CDLL(str(lib))
    dptr = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
    for fn in (library.foh_recursion, library.foh_recursion_ld):
        fn.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_long] + [dptr] * 8 + [
            ctypes.c_void_p]
        fn.restype = None

    def run(a, b, c, d, u, dt, extended=False):
        phi, g1, g2 = foh_matrices(a, b, dt)
        n, m = b.shape
        y = np.empty((u.shape[0], c.shape[0]))
        mats = [np.ascontiguousarray(x) for x in (phi, g1 - g2, g2, c, d, u)]
        work = np.zeros(4 * n, dtype=np.longdouble)  # room for 2 n long doubles
        fn = library.foh_recursion_ld if extended else library.foh_recursion
        fn(n, m, c.shape[0], u.shape[0], *mats, np.zeros(n), y, work.ctypes.data)
        return y

    return run, f"{cc} -O3 ({version.splitlines()[0]})"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max", type=int, default=1_000_000, help="largest N")
    parser.add_argument("--repeat", type=int, default=3, help="interleaved repeats")
    args = parser.parse_args()
    ac = us.navion()
    sys = us.longitudinal_model(ac, "unsteady", fits=us.fit_aerodynamics(ac))
    a, b, c, d = (np.asarray(x, dtype=float) for x in (sys.A, sys.B, sys.C, sys.D))
    lti = signal.StateSpace(a, b, c, d)
    sizes = [n for n in (10_000, 100_000, 1_000_000) if n <= args.max]
    with tempfile.TemporaryDirectory() as tmp:
        c_run, compiler = compiled_reference(tmp)
        print(f"unsteady Navion, {sys.nstates} states, {sys.ninputs} input, {sys.noutputs} "
              f"outputs; compiled reference: {compiler}")
        methods = {
            "simulate": lambda t, e: us.simulate(a, b, c, d, e[:, None], t[1] - t[0]),
            "forced_response": lambda t, e: control.forced_response(sys, t, e).outputs.T,
            "lsim": lambda t, e: signal.lsim(lti, e, t, interp=True)[1],
        }
        if c_run is not None:
            methods["c_loop"] = lambda t, e: c_run(a, b, c, d, e[:, None], t[1] - t[0])
        rows = []
        for n in sizes:
            t = np.linspace(0.0, 60.0, n)
            e = smooth_3211(t)
            best, outs = _timing.interleaved_best(methods, args.repeat, t, e)
            # accuracy reference: the same exact discretisation in long double
            ref = (c_run(a, b, c, d, e[:, None], t[1] - t[0], extended=True)
                   if c_run is not None else outs["forced_response"])
            scale = np.max(np.abs(ref))
            row = {"N": n, "seconds": best,
                   "ratio_to_simulate": {k: v / best["simulate"] for k, v in best.items()},
                   "max_relative_difference_from_reference": {
                       k: float(np.max(np.abs(v - ref)) / scale) for k, v in outs.items()},
                   "reference": ("long-double C recursion" if c_run is not None
                                 else "forced_response")}
            rows.append(row)
            print(f"N = {n:>8}: " + ", ".join(
                f"{k} {best[k]:.4f} s ({row['ratio_to_simulate'][k]:.2f}x, diff "
                f"{row['max_relative_difference_from_reference'][k]:.1e})" for k in methods),
                flush=True)
    parts = []
    for row in rows:
        r = row["ratio_to_simulate"]
        text = (f"N = {row['N']:.0e}: simulate {row['seconds']['simulate']:.3g} s; "
                f"forced_response {r['forced_response']:.1f}x, lsim {r['lsim']:.1f}x slower")
        if "c_loop" in r:
            text += f"; C -O3 loop {r['c_loop']:.2f}x simulate's time"
        parts.append(text)
    errors = {k: max(r["max_relative_difference_from_reference"][k] for r in rows)
              for k in methods}
    summary = (f"unsteady Navion (14 states, 1 input, 10 outputs), FOH, best of "
               f"{args.repeat} interleaved. " + "; ".join(parts)
               + ". Largest error against the same discretisation in long double (relative "
               "to the largest output): " + ", ".join(f"{k} {v:.1e}" for k, v in errors.items()))
    _record.record("bench_simulation", {"compiler": compiler, "rows": rows,
                                        "repeat": args.repeat}, summary)
    print(summary)


if __name__ == "__main__":
    main()
