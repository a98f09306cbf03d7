"""Every public reader, fuzzed with malformed and hostile files.

The readers: :func:`unsteady_ss.read_flight_data` (CSV, whitespace ASCII,
MATLAB v4 / v5 and v7.3), ``FlightData.load``, ``OutputErrorResult.load``,
``MonteCarloResult.load`` and :func:`unsteady_ss.read_aircraft`. Each try
writes a good file (hypothesis draws its numbers and layout), damages it one
way (truncated, bytes inserted or flipped, a field of the wrong type, a
declared size or dtype far beyond the file, NaN / inf text, a BOM, another
encoding, binary garbage, deep nesting, a key twice, a folder or a link in
place of the file, nothing at all) and reads it under :mod:`tracemalloc`.
A try is accepted only as

* a clean refusal: ``ValueError`` / ``TypeError`` (``OSError`` for a path
  that cannot be opened) naming the file, and naming a line that the file
  has where it names one; or
* a correct read: equal to an independent reading of the same file (the
  :mod:`csv` module and ``float`` by hand for text, :func:`scipy.io.loadmat`
  and h5py directly for MAT files, :func:`json.loads` for the records,
  :mod:`tomllib` for aircraft files),

and the reader's peak allocation must stay within a bound set by the
file's size (a declared size is not allocated before it is checked). The
counts go to ``tests/_fuzz_counts.py`` (category ``files``).
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import re
import struct
import tomllib
import tracemalloc
import zlib
from pathlib import Path

import numpy as np
import pytest
import scipy.io
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import _forked as forked
import unsteady_ss as us
from _fuzz_counts import record, write_report

CATEGORY = "files"


def fuzz(examples):
    """The settings of one fuzz test: `examples` tries, the same on every run."""
    return settings(max_examples=examples, deadline=None, derandomize=True, database=None,
                    suppress_health_check=list(HealthCheck))
DEG = math.pi / 180.0  # the unit's definition, not the package's table
#: A reader may allocate a fixed working set plus a few times the file's size.
PEAK_FIXED, PEAK_PER_BYTE = 16 * 2**20, 16

#: Obscure messages of defects reported, not fixed here (owned elsewhere):
#: their reproducers are in /work/notes/fuzz_defects/. Counted as
#: ``known_obscure``; any other message that does not name the file fails.
#: None is left: read_flight_data names the file in every refusal
#: (tests/identification/test_reader_messages.py).
KNOWN_OBSCURE = ()


@pytest.fixture(scope="module", autouse=True)
def _report():
    yield
    write_report()


def _folder(tmp_path_factory, name):
    return tmp_path_factory.mktemp(name)


def _read(function, *args, **kwargs):
    """``(result, error, peak bytes)`` of one call under tracemalloc."""
    tracemalloc.start()
    try:
        result, error = function(*args, **kwargs), None
    except Exception as exc:  # judged below: only clean errors pass
        result, error = None, exc
    finally:
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
    return result, error, peak


def _judge_error(error, path, lines=None, detail="", good=False):
    """The outcome of a refusal: clean if it names the file (and a line the file has);
    of a `good` file (one the reference reads), a silent bad result."""
    if not isinstance(error, (ValueError, TypeError, OSError)):
        return record(CATEGORY, "obscure", detail)
    message = str(error)
    if path.name not in message:
        known = any(re.search(p, message) for p in KNOWN_OBSCURE)
        return record(CATEGORY, "known_obscure" if known else "obscure", detail)
    named = [int(n) for n in re.findall(r"\bline (\d+)", message)]
    if lines is not None and any(not 1 <= n <= lines for n in named):
        return record(CATEGORY, "obscure", detail)
    if good:
        return record(CATEGORY, "silent_bad", f"refused a good file ({detail})")
    return record(CATEGORY, "refusals", detail)


def _check(outcome, error, what):
    assert outcome not in ("obscure", "silent_bad"), (
        f"{what}: {outcome}: {type(error).__name__ if error else ''} {error}")


def _peak_ok(peak, path):
    size = path.stat().st_size if path.is_file() else 0
    return peak <= PEAK_FIXED + PEAK_PER_BYTE * size


# --- text records: CSV and whitespace ASCII ------------------------------------------------

COLUMNS = {"t": "time", "AOA [deg]": "alpha", "de": "elevator"}
UNITS = {"AOA [deg]": "deg"}
FIELD_BAD = ["nan", "NaN", "inf", "-Infinity", "1e400", "", " ", "abc", "0x1f", "1_0", '"1',
             "1,5", "\x00", "--1", "1e", "\u00a0", "+-2", "١", "\ufeff1"]


def _formatted(draw, value):
    style = draw(st.sampled_from(["repr", "e", "f", "g", "padded", "plus"]))
    text = {"repr": repr(value), "e": f"{value:.6e}", "f": f"{value:.9f}", "g": f"{value:g}",
            "padded": f"  {value!r} ", "plus": f"{value:+.17g}"}[style]
    return text


@st.composite
def text_records(draw):
    """A good text record (bytes) and its layout: CSV or whitespace, comments, blank lines."""
    n = draw(st.integers(3, 12))
    dt = draw(st.sampled_from([0.01, 0.02, 0.05, 0.1, 0.25, 1.0]))
    t0 = draw(st.sampled_from([0.0, -1.0, 10.0]))
    alpha = draw(st.lists(st.floats(-30, 30, allow_nan=False), min_size=n, max_size=n))
    de = draw(st.lists(st.floats(-10, 10, allow_nan=False), min_size=n, max_size=n))
    kind = draw(st.sampled_from(["csv", "whitespace"]))
    sep = "," if kind == "csv" else draw(st.sampled_from([" ", "\t", "   "]))
    header = ["t", "AOA [deg]", "de"] if kind == "csv" else ["t", "AOA[deg]", "de"]
    rows = [sep.join(header)]
    for k in range(n):
        rows.append(sep.join([repr(t0 + k * dt), _formatted(draw, alpha[k]),
                              _formatted(draw, de[k])]))
        if draw(st.integers(0, 9)) == 0:
            rows.append(draw(st.sampled_from(["", "# a comment", "   ", "#"])))
    newline = draw(st.sampled_from(["\n", "\r\n", "\r"]))
    text = newline.join(rows) + draw(st.sampled_from(["", newline, newline * 2]))
    return kind, text


def _mutate_text(draw, text):
    """`text` damaged one way (bytes); also whether the damage keeps the record valid."""
    data = text.encode("utf-8")
    how = draw(st.sampled_from(["none", "bom", "truncate", "insert", "flip", "field", "latin1",
                                "utf16", "garbage", "empty", "drop_field", "extra_field",
                                "huge_field", "header_twice", "nul"]))
    if how == "none":
        return how, data, True
    if how == "bom":
        return how, b"\xef\xbb\xbf" + data, True
    if how == "truncate":
        return how, data[:draw(st.integers(0, max(len(data) - 1, 0)))], False
    if how == "insert":
        k = draw(st.integers(0, len(data)))
        return how, data[:k] + draw(st.binary(min_size=1, max_size=6)) + data[k:], False
    if how == "flip":
        k = draw(st.integers(0, len(data) - 1))
        return how, data[:k] + bytes([data[k] ^ draw(st.integers(1, 255))]) + data[k + 1:], False
    if how in ("field", "drop_field", "extra_field", "huge_field", "nul"):
        lines = text.splitlines(keepends=True)
        rows = [i for i, line in enumerate(lines) if i > 0 and line.strip()
                and not line.lstrip().startswith("#")]
        i = draw(st.sampled_from(rows))
        body = lines[i].rstrip("\r\n")
        ending = lines[i][len(body):]
        sep = "," if "," in body else None
        fields = body.split(sep)
        j = draw(st.integers(0, len(fields) - 1))
        if how == "field":
            fields[j] = draw(st.sampled_from(FIELD_BAD))
        elif how == "drop_field":
            del fields[j]
        elif how == "extra_field":
            fields.insert(j, "1.0")
        elif how == "huge_field":
            fields[j] = "1" * 200_000  # beyond csv's field size limit
        else:
            fields[j] = fields[j] + "\x00"
        lines[i] = (sep or " ").join(fields) + ending
        return how, "".join(lines).encode("utf-8"), False
    if how == "latin1":
        return how, ("# caf\xe9 sensor\n" + text).encode("latin-1"), False
    if how == "utf16":
        return how, text.encode("utf-16"), False
    if how == "garbage":
        return how, draw(st.binary(min_size=1, max_size=400)), False
    if how == "header_twice":
        return how, data.replace(b"de", b"t", 1), False
    return how, b"", False  # empty


def _independent_text_reading(data, kind):
    """The record as the csv module and float() read it, by hand; None if it is no record.

    Reference: the rules of the reader's docstring (UTF-8, a BOM dropped,
    ``#`` and blank lines skipped, a header, every field a finite number
    without ``_``, every row as long as the header, at least three rows),
    applied with :mod:`csv` (strict) and :func:`float`; the unit by its
    definition (1 deg = pi/180 rad).
    """
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return None
    lines = [line for line in io.StringIO(text, newline="")
             if line.strip() and not line.lstrip().startswith("#")]
    try:
        if kind == "csv":
            rows = [next(csv.reader((line,), strict=True)) for line in lines]
        else:
            rows = [line.split() for line in lines]
    except (csv.Error, StopIteration):
        return None
    if len(rows) < 4:
        return None
    names = [f.strip() for f in rows[0]]
    want = list(COLUMNS) if kind == "csv" else ["t", "AOA[deg]", "de"]
    if names != want or any(len(r) != len(names) for r in rows[1:]):
        return None
    try:
        table = np.array([[float(f) if "_" not in f else math.nan for f in r] for r in rows[1:]])
    except ValueError:
        return None
    if not np.isfinite(table).all():
        return None
    steps = np.diff(table[:, 0])
    mean = (table[-1, 0] - table[0, 0]) / (len(table) - 1)
    if not mean > 0 or np.abs(steps - mean).max() > 1e-9 * mean + 4 * np.spacing(
            np.abs(table[:, 0]).max()):  # uniform to 1e-9 of the mean step, or float64's
        return None                      # resolution of the stamps (the docstring's rule)
    return {"time": table[:, 0], "alpha": table[:, 1] * DEG, "elevator": table[:, 2]}


def _same_record(data, expected):
    return (np.array_equal(data.time, expected["time"])
            and np.allclose(data.outputs["alpha"], expected["alpha"], rtol=1e-15, atol=0)
            and np.array_equal(data.inputs["elevator"], expected["elevator"])
            and list(data.outputs) == ["alpha"] and list(data.inputs) == ["elevator"])


@fuzz(100)
@given(record_=text_records(), data=st.data())
def test_text_records_read_correctly_or_refused_naming_the_file(tmp_path_factory, record_, data):
    kind, text = record_
    how, raw, valid = _mutate_text(data.draw, text)
    folder = _folder(tmp_path_factory, "text")
    path = folder / ("run.csv" if kind == "csv" else "run.txt")
    path.write_bytes(raw)
    columns = COLUMNS if kind == "csv" else {"t": "time", "AOA[deg]": "alpha", "de": "elevator"}
    units = UNITS if kind == "csv" else {"AOA[deg]": "deg"}
    result, error, peak = _read(us.read_flight_data, path, columns, inputs=["elevator"],
                                units=units)
    expected = _independent_text_reading(raw, kind)
    if error is not None:
        lines = raw.count(b"\n") + raw.count(b"\r") + 1
        outcome = _judge_error(error, path, lines, how, good=valid or expected is not None)
    elif expected is None or not _same_record(result, expected):
        outcome = record(CATEGORY, "silent_bad", how)
    else:
        outcome = record(CATEGORY, "correct", how)
    _check(outcome, error, f"{how} of {raw[:200]!r}")
    assert _peak_ok(peak, path), f"{how}: peak {peak} B for a file of {len(raw)} B"


# --- paths that are no file ---------------------------------------------------------------

def _places(folder):
    """Folders, links and missing files in place of a record (name -> path)."""
    good = folder / "good.csv"
    good.write_text("t,a,e\n0,1,0\n0.1,2,1\n0.2,3,0\n")
    (folder / "dir.csv").mkdir()
    (folder / "dir.mat").mkdir()
    (folder / "dir.json").mkdir()
    (folder / "dir.toml").mkdir()
    links = {"to_dir.csv": folder / "dir.csv", "dangling.csv": folder / "nowhere.csv",
             "dangling.mat": folder / "nowhere.mat", "dangling.json": folder / "nowhere.json",
             "to_good.csv": good, "loop.csv": folder / "loop.csv"}
    for name, target in links.items():
        (folder / name).symlink_to(target)
    return folder


READERS = {
    "read_flight_data": lambda p: us.read_flight_data(p, {"t": "time", "a": "alpha", "e": "e"},
                                                      inputs=["e"]),
    "FlightData.load": us.FlightData.load,
    "OutputErrorResult.load": us.OutputErrorResult.load,
    "MonteCarloResult.load": us.MonteCarloResult.load,
    "read_aircraft": us.read_aircraft,
}


@pytest.mark.parametrize("reader", sorted(READERS))
@pytest.mark.parametrize("name", ["dir.csv", "dir.mat", "dir.json", "dir.toml", "to_dir.csv",
                                  "dangling.csv", "dangling.mat", "dangling.json", "loop.csv",
                                  "missing.toml", "to_good.csv"])
def test_a_folder_or_link_in_place_of_a_file_is_refused_naming_it(tmp_path, reader, name):
    path = _places(tmp_path) / name
    result, error, _ = _read(READERS[reader], path)
    if name == "to_good.csv" and reader == "read_flight_data":
        # reference: the linked file's text, by hand: t = 0, 0.1, 0.2; a = 1, 2, 3
        ok = error is None and result.time.tolist() == [0.0, 0.1, 0.2] and \
            result.outputs["alpha"].tolist() == [1.0, 2.0, 3.0]
        outcome = record(CATEGORY, "correct" if ok else "silent_bad", "link to a file")
    elif error is None:
        outcome = record(CATEGORY, "silent_bad", "read a folder or link")
    else:
        outcome = _judge_error(error, path, detail="place")
    _check(outcome, error, f"{reader}({name})")


# --- MATLAB files ---------------------------------------------------------------------------

MAT_COLUMNS = {"t": "time", "aoa": "alpha", "de": "elevator"}


@st.composite
def mat_records(draw):
    n = draw(st.integers(3, 40))
    t = np.arange(n) * draw(st.sampled_from([0.01, 0.02, 0.1]))
    values = {"t": t, "aoa": np.array(draw(st.lists(st.floats(-1, 1), min_size=n, max_size=n))),
              "de": np.array(draw(st.lists(st.floats(-1, 1), min_size=n, max_size=n)))}
    shape = draw(st.sampled_from(["row", "column", "flat"]))
    values = {k: (v[None, :] if shape == "row" else v[:, None] if shape == "column" else v)
              for k, v in values.items()}
    if draw(st.booleans()):
        values["aoa"] = values["aoa"].astype(draw(st.sampled_from([np.float32, np.int16])))
    fmt = draw(st.sampled_from(["5", "5z", "4"]))
    buf = io.BytesIO()
    scipy.io.savemat(buf, values, format=fmt[0], do_compression=fmt == "5z")
    return fmt, buf.getvalue()


def _mutate_mat(draw, raw):
    how = draw(st.sampled_from(["none", "truncate", "flip", "insert", "int32_huge", "garbage",
                                "empty", "text", "inflated_int32", "complex_flag"]))
    if how == "none":
        return how, raw
    if how == "complex_flag" and raw[128:132] == struct.pack("<i", 14):
        # the first variable flagged complex, holding one part (was: scipy crashed)
        return how, raw[:145] + bytes([raw[145] | 0x08]) + raw[146:]
    if how == "truncate":
        return how, raw[:draw(st.integers(0, len(raw) - 1))]
    if how == "flip":
        k = draw(st.integers(0, len(raw) - 1))
        return how, raw[:k] + bytes([raw[k] ^ draw(st.integers(1, 255))]) + raw[k + 1:]
    if how == "insert":
        k = draw(st.integers(0, len(raw)))
        return how, raw[:k] + draw(st.binary(min_size=1, max_size=8)) + raw[k:]
    if how == "int32_huge":  # a size, a dimension or a byte count declared far beyond the file
        k = draw(st.integers(0, (len(raw) - 4) // 4)) * 4
        big = draw(st.sampled_from([2**30, 2**31 - 1, 2**31 - 8, 10**8, 2**28 + 3]))
        return how, raw[:k] + struct.pack("<i", big) + raw[k + 4:]
    if how == "inflated_int32" and raw[128:132] == struct.pack("<i", 15):
        # a compressed variable whose inflated sizes lie: patched inside, deflated again
        size = struct.unpack_from("<i", raw, 132)[0]
        inner = bytearray(zlib.decompress(raw[136:136 + size]))
        k = draw(st.integers(0, (len(inner) - 4) // 4)) * 4
        inner[k:k + 4] = struct.pack("<i", draw(st.sampled_from([2**30, 2**31 - 1, 10**8])))
        packed = zlib.compress(bytes(inner))
        return how, raw[:132] + struct.pack("<i", len(packed)) + packed + raw[136 + size:]
    if how == "garbage":
        return how, draw(st.binary(min_size=0, max_size=600))
    if how == "text":
        return how, b"t,aoa,de\n0,1,0\n0.1,2,1\n0.2,3,0\n"
    return how, b""


def _independent_mat_reading(path):
    """The variables as :func:`scipy.io.loadmat` reads them directly, or None."""
    try:
        raw = scipy.io.loadmat(str(path), squeeze_me=False)
        values = {k: np.asarray(raw[k]) for k in MAT_COLUMNS}
    except Exception:  # noqa: BLE001 - any failure: no record by this reading
        return None
    if any(v.dtype.kind not in "iuf" or sum(n > 1 for n in v.shape) > 1 for v in values.values()):
        return None
    flat = {k: v.astype(float).ravel() for k, v in values.items()}
    if len({v.size for v in flat.values()}) != 1:
        return None
    return flat


def _mat_read_is_correct(result, path):
    expected = _independent_mat_reading(path)
    return expected is not None and (
        np.array_equal(result.time, expected["t"])
        and np.array_equal(result.outputs["alpha"], expected["aoa"])
        and np.array_equal(result.inputs["elevator"], expected["de"]))


@fuzz(100)
@given(record_=mat_records(), data=st.data())
def test_mat_files_read_as_scipy_reads_them_or_refused_naming_the_file(tmp_path_factory,
                                                                       record_, data):
    fmt, raw = record_
    how, damaged = _mutate_mat(data.draw, raw)
    path = _folder(tmp_path_factory, "mat") / "run.mat"
    path.write_bytes(damaged)
    result, error, peak = _read(us.read_flight_data, path, MAT_COLUMNS, inputs=["elevator"])
    detail = f"mat v{fmt} {how}"
    if error is not None:
        outcome = _judge_error(error, path, detail=detail, good=how == "none")
    else:
        outcome = record(CATEGORY, "correct" if _mat_read_is_correct(result, path)
                         else "silent_bad", detail)
    _check(outcome, error, detail)
    assert _peak_ok(peak, path), f"{detail}: peak {peak / 2**20:.0f} MiB for {len(damaged)} B"


_CRASHED = """
import sys
import unsteady_ss as us
try:
    us.read_flight_data(sys.argv[1], {"t": "time", "aoa": "alpha", "de": "elevator"},
                        inputs=["elevator"])
except ValueError as exc:
    print(exc)
"""


@forked.ONE_SERVER
def test_a_variable_flagged_complex_with_one_part_is_refused_not_a_crash(tmp_path):
    # was: scipy.io.loadmat read the next variable's tag as the imaginary part and
    # crashed the interpreter (SIGSEGV); in a process of its own, so that a crash
    # fails this test only
    path = tmp_path / "run.mat"
    n = 12
    scipy.io.savemat(path, {"t": np.arange(n) * 0.1, "aoa": np.ones(n), "de": np.zeros(n)})
    raw = bytearray(path.read_bytes())
    raw[145] |= 0x08  # the complex flag of the first variable, "t"
    path.write_bytes(bytes(raw))
    proc = forked.run(_CRASHED, path, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "run.mat' is a damaged MAT file: variable 't' has no imaginary part" in proc.stdout


_V73_HEADER = (b"MATLAB 7.3 MAT-file, written by hand".ljust(116, b" ") + b"\x00" * 8
               + b"\x00\x02IM")


def _v73(path, variables):
    """A MATLAB v7.3 file as MATLAB writes one: HDF5 after a 512-byte MAT header."""
    h5py = pytest.importorskip("h5py")  # the hdf5 extra (also in the test extra)
    with h5py.File(path, "w", userblock_size=512) as fh:
        for name, (shape, dtype, klass, chunks, data) in variables.items():
            ds = fh.create_dataset(name, shape=shape, dtype=dtype, chunks=chunks, data=data)
            ds.attrs["MATLAB_class"] = np.bytes_(klass)
    with open(path, "r+b") as fh:
        fh.write(_V73_HEADER)


@st.composite
def v73_records(draw):
    n = draw(st.integers(3, 30))
    good = {"t": ((n,), "f8", "double", None, np.arange(n) * 0.1),
            "aoa": ((1, n), "f8", "double", None, np.linspace(0, 1, n)[None, :]),
            "de": ((n, 1), "f4", "single", None, np.zeros((n, 1), "f4"))}
    how = draw(st.sampled_from(["none", "huge_declared", "char_class", "matrix", "other_length",
                                "truncate", "logical", "compressed_huge"]))
    name = draw(st.sampled_from(sorted(good)))
    if how == "huge_declared":  # chunks never written: a few KiB of file declaring 8 GB
        good[name] = ((10**9,), "f8", "double", (4096,), None)
    elif how == "compressed_huge":
        good[name] = ((2**27, 4), "f8", "double", (2**16, 1), None)
    elif how == "char_class":
        good[name] = ((n,), "u2", "char", None, np.full(n, 65, "u2"))
    elif how == "logical":
        good[name] = ((n,), "u1", "logical", None, np.ones(n, "u1"))
    elif how == "matrix":
        good[name] = ((n, 2), "f8", "double", None, np.ones((n, 2)))
    elif how == "other_length":
        good[name] = ((n + 1,), "f8", "double", None, np.arange(n + 1) * 0.1)
    return how, good, draw(st.integers(0, 3000))


@fuzz(100)
@given(record_=v73_records())
def test_mat_v73_files_read_as_h5py_reads_them_or_refused_without_allocating(tmp_path_factory,
                                                                            record_):
    h5py = pytest.importorskip("h5py")  # the reference reader (the hdf5 extra)
    how, variables, cut = record_
    path = _folder(tmp_path_factory, "v73") / "run.mat"
    _v73(path, variables)
    if how == "truncate":
        path.write_bytes(path.read_bytes()[:cut])
    result, error, peak = _read(us.read_flight_data, path, MAT_COLUMNS, inputs=["elevator"])
    detail = f"mat v7.3 {how}"
    if error is not None:
        outcome = _judge_error(error, path, detail=detail, good=how == "none")
    else:
        # reference: h5py's own reading of each dataset, flattened
        with h5py.File(path, "r") as fh:
            expected = {k: np.asarray(fh[k][()], float).ravel() for k in MAT_COLUMNS}
        ok = (how == "none" and np.array_equal(result.time, expected["t"])
              and np.array_equal(result.outputs["alpha"], expected["aoa"])
              and np.array_equal(result.inputs["elevator"], expected["de"]))
        outcome = record(CATEGORY, "correct" if ok else "silent_bad", detail)
    _check(outcome, error, detail)
    assert _peak_ok(peak, path), f"{detail}: peak {peak / 2**20:.0f} MiB for a small file"


# --- the records' JSON files ---------------------------------------------------------------

def _documents():
    """One good document per record class (written by the package, read back as JSON)."""
    t = np.arange(6) * 0.1
    flight = us.FlightData(t, {"de": np.sin(t)}, {"q": np.cos(t), "nz": -t},
                           initial_state={"x": 0.5}, input_delays={"de": 0.1})
    # a saved result, as this version writes it (an older file lacks the fields added
    # since, which load as their default: tests/identification/test_saved_files.py)
    result = us.OutputErrorResult.from_dict(json.loads(
        (Path(__file__).parent / "identification" / "data"
         / "output_error_result_v1.json").read_text())).to_dict()
    study = {"format": "unsteady_ss.MonteCarloResult/1",
             "runs": [{"seed": s, "success": True, "params": {"a": a}, "std": {"a": 0.5},
                       "message": "converged"} for s, a in ((1, 1.0), (2, 2.0))],
             "truth": {"a": 1.5},
             "summary": {"a": {"mean": 1.5, "sample_std": math.sqrt(0.5), "mean_cr_std": 0.5,
                               "n": 2, "true": 1.5, "bias": 0.0}}}
    return {"FlightData": (us.FlightData, flight.to_dict()),
            "OutputErrorResult": (us.OutputErrorResult, result),
            "MonteCarloResult": (us.MonteCarloResult, study)}


DOCUMENTS = _documents()
#: Values put in place of one node of a document (a wrong type, or a hostile one).
NODE_BAD = ["abc", True, None, [], {}, [1.0, "x"], 10**30, -1, 1.5, 0, "NaN",
            {"__float__": "nan"}, {"__float__": "bogus"},
            {"__ndarray__": [], "dtype": "<U20000000", "shape": [0]},
            {"__ndarray__": [], "dtype": "<f8", "shape": [10**12]},
            {"__ndarray__": [], "dtype": "<f8", "shape": [0, 2**62]},
            {"__ndarray__": [[1.0], [2.0, 3.0]], "dtype": "<f8", "shape": [2, 1]},
            {"__ndarray__": [1.0], "dtype": "O", "shape": [1]},
            {"__ndarray__": [1.0], "dtype": "<f8", "shape": [1], "extra": 1}]


def _nodes(doc, where=()):
    """Every place in `doc` (paths of keys and indices), the root included."""
    yield where
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from _nodes(v, (*where, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from _nodes(v, (*where, i))


def _replaced(doc, where, value):
    if not where:
        return value
    copy = doc.copy() if isinstance(doc, dict) else list(doc)
    copy[where[0]] = _replaced(doc[where[0]], where[1:], value)
    return copy


def _deleted(doc, where):
    parent = _get(doc, where[:-1])
    copy = parent.copy() if isinstance(parent, dict) else list(parent)
    del copy[where[-1]]
    return _replaced(doc, where[:-1], copy)


def _get(doc, where):
    for k in where:
        doc = doc[k]
    return doc


def _mutate_json(draw, doc):
    """``(how, file bytes, the documents it may mean or None)``: the document damaged one way."""
    places = list(_nodes(doc))
    how = draw(st.sampled_from(["none", "node", "delete", "add_key", "twice", "deep", "truncate",
                                "bom", "utf16", "garbage", "empty", "nan_literal", "big_float",
                                "big_int"]))
    text = json.dumps(doc)
    if how == "none":
        return how, text.encode(), (doc,)
    if how == "node":
        where = draw(st.sampled_from(places))
        new = _replaced(doc, where, draw(st.sampled_from(NODE_BAD)))
        return how, json.dumps(new).encode(), (new,)
    if how == "delete":
        where = draw(st.sampled_from([p for p in places if p]))
        new = _deleted(doc, where)  # an optional field left out reads as its default, null
        return how, json.dumps(new).encode(), (new, _replaced(doc, where, None))
    if how == "add_key":
        dicts = [p for p in places if isinstance(_get(doc, p), dict)]
        where = draw(st.sampled_from(dicts))
        new = _replaced(doc, where, {**_get(doc, where), "zz_unknown": 1.0})
        return how, json.dumps(new).encode(), (new,)
    if how == "twice":  # a key given twice: json.loads would keep the last silently
        return how, text.replace('{"', '{"format": "x", "', 1).encode(), None
    if how == "deep":
        depth = draw(st.sampled_from([50, 2000, 100_000]))
        where = draw(st.sampled_from(places))
        nested = "[" * depth + "1.0" + "]" * depth
        marker = json.dumps(_replaced(doc, where, "@@DEEP@@"))
        return how, marker.replace('"@@DEEP@@"', nested).encode(), None
    if how == "truncate":
        return how, text.encode()[:draw(st.integers(0, len(text) - 1))], None
    if how == "bom":
        return how, b"\xef\xbb\xbf" + text.encode(), None
    if how == "utf16":
        return how, text.encode("utf-16"), None
    if how == "garbage":
        return how, draw(st.binary(min_size=0, max_size=300)), None
    numbers = [m.start() for m in re.finditer(r"(?<![\"\w.])-?\d+\.\d+", text)]
    if how in ("nan_literal", "big_float", "big_int") and numbers:
        k = draw(st.sampled_from(numbers))
        stop = re.match(r"-?\d+\.\d+(e-?\d+)?", text[k:]).end() + k
        new = {"nan_literal": "NaN", "big_float": "1e400", "big_int": "9" * 5000}[how]
        return how, (text[:k] + new + text[stop:]).encode(), None
    return "empty", b"", None


def _strict_equal(a, b):
    """Equal JSON values, a bool never equal to a number (unlike Python's ``==``)."""
    if isinstance(a, bool) or isinstance(b, bool):
        return type(a) is type(b) and a == b
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_strict_equal(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_strict_equal(x, y) for x, y in zip(a, b))
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):  # an int read as a float:
        if isinstance(a, float) or isinstance(b, float):  # its nearest float64
            return float(a) == float(b) or (a != a and b != b)
        return a == b
    return type(a) is type(b) and a == b


@pytest.mark.parametrize("name", sorted(DOCUMENTS))
def test_record_files_load_what_they_hold_or_are_refused_naming_the_file(tmp_path_factory, name):
    cls, doc = DOCUMENTS[name]

    @fuzz(90)
    @given(data=st.data())
    def run(data):
        how, raw, meant = _mutate_json(data.draw, doc)
        path = _folder(tmp_path_factory, "json") / "saved.json"
        path.write_bytes(raw)
        result, error, peak = _read(cls.load, path)
        detail = f"{name} {how}"
        if error is not None:
            outcome = _judge_error(error, path, raw.count(b"\n") + 1, detail, good=how == "none")
        else:
            # reference: the document the file holds (json.loads of its text): what is
            # loaded must write back as exactly that, nothing dropped, nothing changed
            # (or, of a field left out, that document with the field null: its default)
            ok = meant is not None and any(_strict_equal(result.to_dict(), m) for m in meant)
            outcome = record(CATEGORY, "correct" if ok else "silent_bad", detail)
        _check(outcome, error, f"{detail}: {raw[:300]!r}")
        assert _peak_ok(peak, path), f"{detail}: peak {peak / 2**20:.0f} MiB"

    run()


# --- aircraft files -------------------------------------------------------------------------

NAVION_TEXT = Path(us.NAVION_FILE).read_text(encoding="utf-8")
NAVION = us.read_aircraft(us.NAVION_FILE)
#: Fields of [longitudinal] given per radian or as pure numbers: SI as written.
PLAIN_FIELDS = ("wing_lift_slope", "tail_lift_slope", "downwash_gradient", "cx_alpha", "cm_q",
                "cz_delta_e", "cm_delta_e")
TOML_BAD = ['"abc"', "true", "[1.0, 2.0]", "{}", "nan", "inf", "-inf", "1e400", "1979-05-27",
            '"1.0"', "0x10", "1_000", "{ value = 1.0 }", '{ value = "x", unit = "-" }']


def _mutate_toml(draw):
    """``(how, bytes, {field: SI value} expected or None)``."""
    how = draw(st.sampled_from(["none", "bom", "crlf", "comment", "number", "bad_value",
                                "unit", "truncate", "flip", "twice", "utf16", "latin1",
                                "garbage", "empty", "unknown_key"]))
    text = NAVION_TEXT
    if how == "none":
        return how, text.encode(), {}
    if how == "bom":
        return how, b"\xef\xbb\xbf" + text.encode(), {}
    if how == "crlf":
        return how, text.replace("\n", "\r\n").encode(), {}
    if how == "comment":
        return how, text.replace("\n[", "\n# an inserted comment\n[").encode(), {}
    field = draw(st.sampled_from(PLAIN_FIELDS))
    pattern = re.compile(rf"^{field} = \{{ value = (-?[0-9.]+)", re.M)
    match = pattern.search(text)
    if how == "number":
        value = draw(st.floats(-50.0, 50.0, allow_nan=False))
        new = text[:match.start(1)] + repr(value) + text[match.end(1):]
        return how, new.encode(), {field: value}
    if how == "bad_value":
        new = text[:match.start(1)] + draw(st.sampled_from(TOML_BAD)) + text[match.end(1):]
        return how, new.encode(), None
    if how == "unit":
        unit = draw(st.sampled_from(["1/deg", "deg", "ft", "", "rad", "1/rad ", "1/RAD"]))
        new = re.sub(rf'(^{field} = .*?unit = )"[^"]*"', rf'\1"{unit}"', text, count=1, flags=re.M)
        return how, new.encode(), None
    if how == "truncate":
        return how, text.encode()[:draw(st.integers(0, len(text) - 1))], None
    if how == "flip":
        data = text.encode()
        k = draw(st.integers(0, len(data) - 1))
        return how, data[:k] + bytes([data[k] ^ draw(st.integers(1, 255))]) + data[k + 1:], None
    if how == "twice":
        return how, text.replace("[condition]\n", "[condition]\nairspeed = { value = 1.0, "
                                 'unit = "m/s" }\n', 1).encode(), None
    if how == "utf16":
        return how, text.encode("utf-16"), None
    if how == "latin1":
        return how, text.replace("Navion", "Navi\xf3n", 1).encode("latin-1"), None
    if how == "garbage":
        return how, draw(st.binary(min_size=0, max_size=400)), None
    if how == "unknown_key":
        return how, text.replace("[airframe]\n", "[airframe]\nwingspan = 1.0\n").encode(), None
    return "empty", b"", None


@fuzz(120)
@given(data=st.data())
def test_aircraft_files_read_as_written_or_refused_naming_the_file(tmp_path_factory, data):
    # Not drawn here: nesting deeper than Python's recursion limit (slow to draw);
    # tests/aircraft/test_toml_files.py holds its refusal.
    how, raw, expected = _mutate_toml(data.draw)
    path = _folder(tmp_path_factory, "toml") / "plane.toml"
    path.write_bytes(raw)
    result, error, peak = _read(us.read_aircraft, path)
    if error is not None:
        outcome = _judge_error(error, path, raw.count(b"\n") + 1, how, good=expected == {})
    elif expected is None:
        # it loaded although damaged: only right if tomllib reads the same values
        try:
            table = tomllib.loads(raw.decode("utf-8-sig"))["longitudinal"]
            same = all(getattr(result.longitudinal, f) == table[f]["value"] for f in PLAIN_FIELDS
                       if table[f].get("unit") in ("-", "1/rad"))
        except Exception:  # noqa: BLE001 - no TOML by the reference reading
            same = False
        outcome = record(CATEGORY, "correct" if same else "silent_bad", how)
    else:
        # reference: the Navion as read from the package's file, with the one field
        # replaced by the number written (these fields are in SI as written)
        want = {f: getattr(NAVION.longitudinal, f) for f in PLAIN_FIELDS} | expected
        got = {f: getattr(result.longitudinal, f) for f in PLAIN_FIELDS}
        same = got == want and result.airframe == NAVION.airframe and \
            result.condition == NAVION.condition
        outcome = record(CATEGORY, "correct" if same else "silent_bad", how)
    _check(outcome, error, f"{how}")
    assert _peak_ok(peak, path), f"{how}: peak {peak / 2**20:.0f} MiB"
