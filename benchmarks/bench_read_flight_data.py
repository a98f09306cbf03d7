"""Benchmark: ``read_flight_data`` on a 1e6-row CSV against ``numpy.loadtxt``.

Writes a CSV of 1e6 rows (time and six signals, 69 MB) to a temporary
folder and times, in the same run (best of ``--repeat``, interleaved):

* ``read_flight_data`` of four of its columns (numpy parses a plain file);
* ``numpy.loadtxt`` of the same four columns (the floor);
* the line-by-line path (the one that names the line and column of a bad
  field, taken for files numpy may not parse alike) on the first 1e5 rows,
  per row, for the record of what it costs.

Peak memory of each read (tracemalloc, in a separate pass since tracing
slows the reads) is printed beside.

Run: ``python benchmarks/bench_read_flight_data.py [--rows 1000000] [--repeat 3]``
"""

import argparse
import tempfile
import time
import tracemalloc
from pathlib import Path
from unittest import mock

import numpy as np

import _record
from unsteady_ss import read_flight_data
from unsteady_ss.identification import _flight_files

COLUMNS = {"time": "time", "AOA": "alpha", "Q": "q", "DE": "elevator"}


def write_csv(path, rows):
    rng = np.random.default_rng(0)
    data = np.column_stack([np.arange(rows) * 0.01] + [rng.standard_normal(rows)
                                                        for _ in range(6)])
    np.savetxt(path, data, delimiter=",", header="time,AOA,Q,THETA,DE,U,NZ", comments="",
               fmt="%.6f")


def ours(path):
    return read_flight_data(path, COLUMNS, inputs=["elevator"])


def loadtxt(path):
    return np.loadtxt(path, delimiter=",", skiprows=1, usecols=[0, 1, 2, 4])


def line_by_line(path):
    with mock.patch.object(_flight_files, "_plain_lines", return_value=None):
        return ours(path)


def best(function, path, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        function(path)
        times.append(time.perf_counter() - t0)
    return min(times)


def peak_mib(function, path):
    tracemalloc.start()
    function(path)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return peak / 2**20


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=1_000_000)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        big, small = Path(folder) / "big.csv", Path(folder) / "small.csv"
        write_csv(big, args.rows)
        small_rows = min(args.rows, 100_000)
        write_csv(small, small_rows)
        data = ours(big)  # the same numbers as numpy reads
        assert np.array_equal(data.outputs["alpha"], loadtxt(big)[:, 1])
        t = {"ours": float("inf"), "loadtxt": float("inf")}
        for _ in range(args.repeat):
            t["ours"] = min(t["ours"], best(ours, big, 1))
            t["loadtxt"] = min(t["loadtxt"], best(loadtxt, big, 1))
        slow = best(line_by_line, small, 1) / small_rows
        mem = {"ours": peak_mib(ours, big), "loadtxt": peak_mib(loadtxt, big),
               "line_by_line": peak_mib(line_by_line, small)}
        size = big.stat().st_size / 1e6
    print(f"{args.rows} rows ({size:.0f} MB), 4 of 7 columns, best of {args.repeat}")
    print(f"read_flight_data : {t['ours']:.2f} s, peak {mem['ours']:.0f} MiB")
    print(f"numpy.loadtxt    : {t['loadtxt']:.2f} s, peak {mem['loadtxt']:.0f} MiB")
    print(f"ratio            : {t['ours'] / t['loadtxt']:.2f}x loadtxt's time")
    print(f"line-by-line path: {1e6 * slow:.1f} us per row ({small_rows} rows, peak "
          f"{mem['line_by_line']:.0f} MiB), {slow * args.rows:.0f} s for {args.rows} rows")
    summary = (f"`read_flight_data` of a {args.rows:.0e}-row CSV ({size:.0f} MB, 4 of 7 columns): "
               f"{t['ours']:.2f} s, peak {mem['ours']:.0f} MiB; `numpy.loadtxt` of the same "
               f"columns {t['loadtxt']:.2f} s ({t['ours'] / t['loadtxt']:.2f}x its time); the "
               f"line-by-line path (taken to name a bad line and column) {1e6 * slow:.1f} us "
               f"per row, {slow * args.rows:.0f} s at {args.rows:.0e} rows")
    _record.record("bench_read_flight_data", {
        "rows": args.rows, "seconds": t["ours"], "loadtxt_seconds": t["loadtxt"],
        "ratio_to_loadtxt": t["ours"] / t["loadtxt"], "peak_mib": mem["ours"],
        "loadtxt_peak_mib": mem["loadtxt"], "line_by_line_us_per_row": 1e6 * slow,
        "line_by_line_peak_mib_per_1e5_rows": mem["line_by_line"] * 1e5 / small_rows},
        summary)


if __name__ == "__main__":
    main()
