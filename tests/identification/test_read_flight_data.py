"""read_flight_data: CSV and whitespace ASCII records, column mapping, units, checks.

The unit factors are checked against their definitions (NIST SP 811, 2008,
App. B: 1 ft = 0.3048 m, 1 kt = 1852/3600 m/s, g = 9.80665 m/s^2 exactly;
1 deg = pi/180 rad).
"""

import math
from fractions import Fraction
import re

import numpy as np
import pytest

from unsteady_ss import FlightData, read_flight_data
from unsteady_ss.aircraft._units import FOOT, KNOT, STANDARD_GRAVITY

T = np.round(np.arange(0, 1.0, 0.02), 10)
DE_DEG = 2.0 * np.sin(3 * T)
ALPHA_DEG = 4.0 + np.cos(2 * T)
Q_DEGS = 3.0 * np.sin(T)
V_KT = 120.0 + T
H_FT = 5000.0 + 10 * T
NZ_G = 1.0 + 0.1 * T


def _write(path, sep=",", header=True, rows=None, comment=True):
    names = ["Time", "DE", "AOA", "Q", "VTAS", "ALT", "NZ"]
    data = rows if rows is not None else np.column_stack(
        [T, DE_DEG, ALPHA_DEG, Q_DEGS, V_KT, H_FT, NZ_G])
    lines = ["# flight 12, run 3"] if comment else []
    if header:
        lines.append(sep.join(names))
    lines += [sep.join(repr(float(x)) for x in row) if not isinstance(row, str) else row
              for row in data]
    path.write_text("\n".join(lines) + "\n")
    return path


COLUMNS = {"Time": "time", "DE": "elevator", "AOA": "alpha", "Q": "q", "VTAS": "u",
           "ALT": "h", "NZ": "a_z"}
UNITS = {"DE": "deg", "AOA": "deg", "Q": "deg/s", "VTAS": "kt", "ALT": "ft", "NZ": "g"}


def test_read_flight_data_csv_maps_and_converts(tmp_path):
    data = read_flight_data(_write(tmp_path / "run.csv"), COLUMNS, inputs=["elevator"],
                            units=UNITS, initial_state={"alpha": 0.07})
    assert isinstance(data, FlightData) and list(data.inputs) == ["elevator"]
    assert list(data.outputs) == ["alpha", "q", "u", "h", "a_z"]
    np.testing.assert_allclose(data.time, T, rtol=0, atol=0)
    np.testing.assert_allclose(data.inputs["elevator"], DE_DEG * math.pi / 180, rtol=1e-15)
    np.testing.assert_allclose(data.outputs["q"], Q_DEGS * math.pi / 180, rtol=1e-15)
    np.testing.assert_allclose(data.outputs["u"], V_KT * 1852 / 3600, rtol=1e-15)
    np.testing.assert_allclose(data.outputs["h"], H_FT * 0.3048, rtol=1e-15)
    np.testing.assert_allclose(data.outputs["a_z"], NZ_G * 9.80665, rtol=1e-15)
    assert data.initial_state == {"alpha": 0.07}
    # one definition of each factor: the aircraft layer's are the same numbers
    assert (FOOT, KNOT, STANDARD_GRAVITY) == (0.3048, 1852 / 3600, 9.80665)


def test_read_flight_data_whitespace_ascii_and_no_header(tmp_path):
    path = _write(tmp_path / "run.dat", sep="   ")
    data = read_flight_data(path, {"Time": "time", "DE": "elevator", "Q": "q"},
                            inputs=["elevator"], units={"Q": "deg/s"}, input_delays={"elevator": 0.04})
    np.testing.assert_allclose(data.outputs["q"], np.radians(Q_DEGS), rtol=1e-15)
    assert data.input_delays == {"elevator": 0.04}
    bare = _write(tmp_path / "bare.txt", sep="\t", header=False, comment=False)
    data = read_flight_data(bare, {0: "time", 1: "elevator", 3: "q"}, inputs=["elevator"],
                            delimiter="\t", header=False)
    np.testing.assert_array_equal(data.outputs["q"], Q_DEGS)


def test_read_flight_data_errors_name_the_column(tmp_path):
    good = _write(tmp_path / "run.csv")
    with pytest.raises(ValueError, match=r"run\.csv has no column 'AOAX'; its columns are \['Time'"):
        read_flight_data(good, {"Time": "time", "AOAX": "alpha", "DE": "elevator"},
                         inputs=["elevator"])
    with pytest.raises(ValueError, match=r"units\['AOA'\] \(a unit\) must be one of '-', 's', "
                                         r"'rad', 'deg', .*; got 'degree'"):
        read_flight_data(good, COLUMNS, inputs=["elevator"], units={"AOA": "degree"})
    with pytest.raises(ValueError, match=r"inputs \(signals read by columns, not the time\) must be "
                                         r"one of .*; got 'rudder'"):
        read_flight_data(good, COLUMNS, inputs=["rudder"])
    with pytest.raises(ValueError, match="map one column to the time signal 'time'"):
        read_flight_data(good, {"DE": "elevator", "Q": "q"}, inputs=["elevator"])
    with pytest.raises(ValueError, match=r"columns must map at least one measured output"):
        read_flight_data(good, {"Time": "time", "DE": "elevator"}, inputs=["elevator"])
    with pytest.raises(ValueError, match="units names the column 'QQ', which columns does not read"):
        read_flight_data(good, COLUMNS, inputs=["elevator"], units={"QQ": "deg/s"})
    rows = [",".join(repr(float(x)) for x in r) for r in np.column_stack(
        [T, DE_DEG, ALPHA_DEG, Q_DEGS, V_KT, H_FT, NZ_G])]
    nan = list(rows)
    nan[5] = nan[5].replace(repr(float(Q_DEGS[5])), "nan")
    with pytest.raises(ValueError, match=r"column 'Q' of nan.csv line 8 is 'nan'"):
        read_flight_data(_write(tmp_path / "nan.csv", rows=nan), COLUMNS, inputs=["elevator"])
    gap = list(rows)
    gap[4] = gap[4].replace(repr(float(ALPHA_DEG[4])), "")
    with pytest.raises(ValueError, match=r"column 'AOA' of gap.csv line 7 is empty"):
        read_flight_data(_write(tmp_path / "gap.csv", rows=gap), COLUMNS, inputs=["elevator"])
    short = list(rows)
    short[3] = ",".join(short[3].split(",")[:-1])
    with pytest.raises(ValueError, match=r"short.csv line 6 has 6 fields; the header has 7"):
        read_flight_data(_write(tmp_path / "short.csv", rows=short), COLUMNS, inputs=["elevator"])
    jitter = np.column_stack([T, DE_DEG, ALPHA_DEG, Q_DEGS, V_KT, H_FT, NZ_G])
    jitter[10, 0] += 0.001
    with pytest.raises(ValueError,
                       match=r"time column 'Time' of jit\.csv must be uniformly spaced.*line 13"):
        read_flight_data(_write(tmp_path / "jit.csv", rows=jitter), COLUMNS, inputs=["elevator"])
    back = jitter.copy()
    back[10, 0] = back[8, 0]
    with pytest.raises(ValueError, match=r"time column 'Time' of back\.csv must increase: line 13"):
        read_flight_data(_write(tmp_path / "back.csv", rows=back), COLUMNS, inputs=["elevator"])
    with pytest.raises(ValueError, match="has 2 samples; a manoeuvre needs at least 3"):
        read_flight_data(_write(tmp_path / "two.csv", rows=jitter[:2]), COLUMNS,
                         inputs=["elevator"])
    with pytest.raises(ValueError, match=r"units\['Time'\] = 'deg' is a unit of angle, not of time"):
        read_flight_data(good, COLUMNS, inputs=["elevator"], units={"Time": "deg"})
    with pytest.raises(TypeError, match="columns must be keyed by 0-based column index"):
        read_flight_data(good, COLUMNS, inputs=["elevator"], header=False)
    with pytest.raises(ValueError, match="delimiter must be one of"):
        read_flight_data(good, COLUMNS, inputs=["elevator"], delimiter="|")


def test_read_flight_data_refuses_a_missing_or_binary_file(tmp_path):
    with pytest.raises(ValueError, match="path .*missing.csv' cannot be read"):
        read_flight_data(tmp_path / "missing.csv", COLUMNS, inputs=["elevator"])
    binary = tmp_path / "b.csv"
    binary.write_bytes(b"\xff\xfe\x00t,de\n")
    with pytest.raises(ValueError, match="not UTF-8 text"):
        read_flight_data(binary, COLUMNS, inputs=["elevator"])


def test_read_flight_data_time_stamps_rounded_in_the_file(tmp_path):
    # 30 Hz written with three decimals: steps 0.033 / 0.034 s
    t = np.round(np.arange(40) / 30.0, 3)
    rows = np.column_stack([t, np.sin(t), np.cos(t), t, t, t, t])
    path = _write(tmp_path / "30hz.csv", rows=rows)
    with pytest.raises(ValueError, match=r"time column 'Time' of 30hz\.csv must be uniformly spaced"):
        read_flight_data(path, COLUMNS, inputs=["elevator"])
    data = read_flight_data(path, COLUMNS, inputs=["elevator"], time_resolution=0.001)
    np.testing.assert_allclose(np.diff(data.time), 1.3 / 39, rtol=1e-12)
    assert data.time[-1] == 1.3 and np.max(np.abs(data.time - t)) <= 0.0005
    with pytest.raises(ValueError, match="time_resolution"):
        read_flight_data(path, COLUMNS, inputs=["elevator"], time_resolution=-1.0)


def _small(path, header="time,de,q", rows=("0,1,2", "0.1,1,2", "0.2,1,2", "0.3,1,2"),
           encoding="utf-8"):
    path.write_text("\n".join([header, *rows]) + "\n", encoding=encoding)
    return path


@pytest.mark.parametrize(("signal", "unit", "match"), [
    ("q", "deg", "'deg' is a unit of angle, not of angular rate"),
    ("alpha", "deg/s", "'deg/s' is a unit of angular rate, not of angle"),
    ("u", "g", "'g' is a unit of acceleration, not of speed"),
    ("n_z", "g", "n_z is a load factor in g already"),
    ("a_x", "kt", "'kt' is a unit of speed, not of acceleration"),
])
def test_read_flight_data_refuses_a_unit_of_the_wrong_dimension(tmp_path, signal, unit, match):
    # the dimensions are the model's documented output units (longitudinal_model)
    path = _small(tmp_path / "r.csv")
    with pytest.raises(ValueError, match=match):
        read_flight_data(path, {"time": "time", "de": "elevator", "q": signal}, inputs=["elevator"],
                         units={"q": unit})


def test_read_flight_data_units_that_fit_and_unknown_signals(tmp_path):
    path = _small(tmp_path / "r.csv")
    # a_x and a_z in g stay valid (g = 9.80665 m/s^2, NIST SP 811); n_z takes "-"
    for signal, unit, factor in [("a_z", "g", 9.80665), ("a_x", "g", 9.80665), ("n_z", "-", 1.0),
                                 ("q", "deg/s", math.pi / 180), ("my_signal", "deg", math.pi / 180)]:
        data = read_flight_data(path, {"time": "time", "de": "elevator", "q": signal},
                                inputs=["elevator"], units={"q": unit})
        np.testing.assert_allclose(data.outputs[signal], 2.0 * factor, rtol=1e-15)


def test_read_flight_data_refuses_a_duplicate_header_and_reads_a_bom(tmp_path):
    dup = _small(tmp_path / "dup.csv", header="time,de,q,q", rows=("0,1,2,5", "0.1,1,2,5",
                                                                    "0.2,1,2,5"))
    with pytest.raises(ValueError, match=r"the header of dup\.csv \(line 1\) must be distinct \("
                       r"columns must have unique names\): .* names \['q'\] more than once"):
        read_flight_data(dup, {"time": "time", "de": "elevator", "q": "q"}, inputs=["elevator"])
    bom = _small(tmp_path / "bom.csv", encoding="utf-8-sig")
    assert bom.read_bytes()[:3] == b"\xef\xbb\xbf"
    data = read_flight_data(bom, {"time": "time", "de": "elevator", "q": "q"}, inputs=["elevator"])
    np.testing.assert_array_equal(data.time, [0.0, 0.1, 0.2, 0.3])


def test_read_flight_data_time_resolution_cannot_hide_a_missing_sample(tmp_path):
    columns = {"time": "time", "de": "elevator", "q": "q"}
    # one sample (t = 0.2) missing: steps 0.1, 0.2, 0.1
    gap = _small(tmp_path / "gap.csv", rows=("0,1,2", "0.1,1,2", "0.3,1,2", "0.4,1,2"))
    with pytest.raises(ValueError, match="time_resolution 0.2 s is more than half the sample "
                                         "interval of time column 'time'"):
        read_flight_data(gap, columns, inputs=["elevator"], time_resolution=0.2)
    with pytest.raises(ValueError, match="time column 'time'"):
        read_flight_data(gap, columns, inputs=["elevator"], time_resolution=0.06)
    # a drift: ten steps of 0.104 s, then ten of 0.096 s: every step within 0.005 s of the
    # mean (0.0998 s), but the stamp 0.936 s lies 0.038 s from its uniform time 9 * 1.896 / 19
    t = np.round(np.r_[np.arange(10) * 0.104, 0.936 + np.arange(1, 11) * 0.096], 6)
    rows = [f"{float(x)!r},1,2" for x in t]
    drift = _small(tmp_path / "drift.csv", rows=rows)
    with pytest.raises(ValueError, match="from its uniform time .*a missing sample"):
        read_flight_data(drift, columns, inputs=["elevator"], time_resolution=0.005)


def test_read_flight_data_empty_inputs_message_fits_a_list(tmp_path):
    with pytest.raises(ValueError, match=r"inputs \(signals read by columns, not the time\) "
                       r"must name at least one of \['elevator', 'q'\]; got none"):
        read_flight_data(_small(tmp_path / "r.csv"), {"time": "time", "de": "elevator", "q": "q"},
                         inputs=[])


@pytest.mark.parametrize(("row", "what"), [
    ('0.1,"' + "9" * 200_000 + '",2', "field larger than field limit"),
    ("0.1," + "9" * 200_000 + ",2", "field larger than field limit"),
    ('0.1,"1,2', "unexpected end of data"),
    ('0.1,"1"2,2', "',' expected after '\"'"),
])
@pytest.mark.parametrize("sep", [",", ";"])
def test_read_flight_data_a_row_csv_cannot_split_is_named_by_file_and_line(tmp_path, row, what,
                                                                         sep):
    # Regression (audit): csv's own errors surfaced raw (_csv.Error: field
    # larger than field limit), and an unterminated quote swallowed the next
    # line, ending in "zip() argument 2 is shorter than argument 1"
    path = _small(tmp_path / "bad.csv", header=sep.join(["time", "de", "q"]),
                  rows=("0,1,2", row.replace(",", sep), "0.2,1,2", "0.3,1,2"))
    what = re.escape(what.replace(",", sep))
    with pytest.raises(ValueError, match=rf"bad.csv line 3: not a row of .*{what}"):
        read_flight_data(path, {"time": "time", "de": "elevator", "q": "q"}, inputs=["elevator"],
                         delimiter=sep)


def _stamped(path, stamps):
    """A record whose time column holds `stamps` (str, as written), elevator 1, q = k."""
    return _small(path, rows=[f"{s},1,{k}" for k, s in enumerate(stamps)])


@pytest.mark.parametrize("resolution", [None, 0.001])
def test_read_flight_data_reads_pre_trigger_negative_times(tmp_path, resolution):
    # Regression (audit): a record whose time starts before the trigger
    # (t < 0) was refused ("time must be >= 0") although valid
    stamps = [f"{(k - 4) * 0.05:.2f}" for k in range(12)]  # -0.20 ... 0.35
    data = read_flight_data(_stamped(tmp_path / "pre.csv", stamps),
                            {"time": "time", "de": "elevator", "q": "q"}, inputs=["elevator"],
                            time_resolution=resolution)
    np.testing.assert_allclose(data.time, [float(s) for s in stamps], rtol=0, atol=1e-15)
    assert math.isclose(data.dt, 0.05, rel_tol=1e-12) and data.time[0] == -0.2
    assert FlightData(data.time, data.inputs, data.outputs) == data


EPOCH = 1_700_000_000  # s, a Unix time stamp (2023-11-14); float64 resolves it to 2**-22 s
EPOCH_ULP = 2.0**-22  # np.spacing(1.7e9): the float64 resolution of such stamps [s]


def _epoch_stamps(n=1501, rate=50):
    """Unix time stamps of a 50 Hz record written with three decimals; the exact times."""
    exact = [Fraction(EPOCH) + Fraction(k, rate) for k in range(n)]
    return [f"{EPOCH + k // rate}.{(k % rate) * 1000 // rate:03d}" for k in range(n)], exact


@pytest.mark.parametrize("resolution", [None, 0.001])
def test_read_flight_data_reads_epoch_time_stamps(tmp_path, resolution):
    # Regression (audit): Unix time stamps (1.7e9 s) were refused, with
    # time_resolution or without: at 1.7e9 s float64 resolves 2.4e-7 s, so
    # the steps of 0.02 s differ by that, far more than 1e-9 of the step.
    # The uniform time must stay within the stamps' float64 resolution of
    # the exact grid t0 + k / 50, built here in exact rational arithmetic.
    stamps, exact = _epoch_stamps()
    assert [Fraction(s) for s in stamps] == exact  # what the file holds: the exact grid
    data = read_flight_data(_stamped(tmp_path / "epoch.csv", stamps),
                            {"time": "time", "de": "elevator", "q": "q"}, inputs=["elevator"],
                            time_resolution=resolution)
    error = [abs(Fraction(float(t)) - x) for t, x in zip(data.time, exact, strict=True)]
    assert max(error) <= 2 * EPOCH_ULP  # the nearest float64 is within EPOCH_ULP / 2
    # the sample interval: over the record it adds up to the stamps' resolution, no more
    assert abs(Fraction(data.dt) * (len(stamps) - 1) - (exact[-1] - exact[0])) <= 2 * EPOCH_ULP
    np.testing.assert_array_equal(data.outputs["q"], np.arange(len(stamps)))


def test_epoch_time_stamps_still_refuse_a_jitter_and_a_missing_sample(tmp_path):
    # the float64 resolution admitted for epoch stamps (2.4e-7 s) hides no
    # jitter of the clock (1e-5 s here) and no missing sample
    stamps, _ = _epoch_stamps(n=200)
    columns = {"time": "time", "de": "elevator", "q": "q"}
    jitter = list(stamps)
    jitter[100] = jitter[100] + "01"  # 10 us late
    with pytest.raises(ValueError, match="must be uniformly spaced.*line 102"):
        read_flight_data(_stamped(tmp_path / "jit.csv", jitter), columns, inputs=["elevator"])
    late = list(stamps)
    late[100] = late[100][:-1] + "3"  # 3 ms late
    with pytest.raises(ValueError, match="must be uniformly spaced.*line 102"):
        read_flight_data(_stamped(tmp_path / "late.csv", late), columns, inputs=["elevator"],
                         time_resolution=0.001)
    with pytest.raises(ValueError, match="must be uniformly spaced.*line 102"):
        read_flight_data(_stamped(tmp_path / "gap.csv", stamps[:100] + stamps[101:]), columns,
                         inputs=["elevator"], time_resolution=0.001)


def test_flight_data_at_epoch_times_drives_the_model_as_the_same_record_from_zero():
    # the delayed inputs of a record stamped in Unix time are those of the
    # same record stamped from 0 (np.interp at 1.7e9 s would round every
    # delayed time to 2.4e-7 s, 1e-5 of a 0.02 s step)
    _, exact = _epoch_stamps(n=101)
    t = np.array([float(x) for x in exact])
    u = {"elevator": np.sin(np.arange(101) / 7.0)}
    z = {"q": np.zeros(101)}
    epoch = FlightData(t, u, z, input_delays={"elevator": 0.025})
    zero = FlightData(np.arange(101) * 0.02, u, z, input_delays={"elevator": 0.025})
    assert epoch.refinement == zero.refinement == 4
    np.testing.assert_allclose(epoch.model_inputs(["elevator"]), zero.model_inputs(["elevator"]),
                               rtol=0, atol=1e-12)


def test_read_flight_data_refuses_stamps_float64_cannot_resolve(tmp_path):
    # 1e13 s in steps of 5 ms: float64 holds 1e13 to 2**-9 s = 2 ms, so the
    # resolution allowed for the stamps (4 eps |t| = 8.9 ms) would hide any
    # jitter; such a time column is refused, not taken as uniform
    stamps = [f"10000000000000.{5 * k:03d}" for k in range(100)]
    with pytest.raises(ValueError, match=r"time column 'time' of far\.csv: float64 holds its "
                                         r"stamps \(up to 1e\+13 s\) to 0.00888.* s only, "
                                         r"more than half"):
        read_flight_data(_stamped(tmp_path / "far.csv", stamps),
                         {"time": "time", "de": "elevator", "q": "q"}, inputs=["elevator"])


# Plain files are parsed by numpy in one pass, others line by line; the two
# must agree. Guards the fast path: newlines of each kind, a BOM, comment and
# blank lines before the header and blank lines after the rows keep the
# values written and the line numbers of the file in messages.
@pytest.mark.parametrize("newline", ["\n", "\r\n", "\r"])
def test_read_flight_data_plain_files_keep_values_and_line_numbers(tmp_path, newline):
    rows = [f"{0.1 * k:.1f},{k},{-k}" for k in range(6)]
    head = ["\ufeff# flight 1", "", "t,a,e"]
    path = tmp_path / "plain.csv"
    path.write_text(newline.join(head + rows + ["", "  ", ""]), newline="")
    data = read_flight_data(path, {"t": "time", "a": "alpha", "e": "elevator"},
                            inputs=["elevator"])
    assert np.array_equal(data.outputs["alpha"], np.arange(6.0))
    assert np.array_equal(data.inputs["elevator"], -np.arange(6.0))
    rows[3] = "0.35,3,-3"  # line 7 of the file (4 lines before the fourth row)
    path.write_text(newline.join(head + rows), newline="")
    with pytest.raises(ValueError, match=r"uniformly spaced.*the step to line 7 is"):
        read_flight_data(path, {"t": "time", "a": "alpha", "e": "elevator"},
                         inputs=["elevator"])


@pytest.mark.parametrize("row, what", [
    ("0.6,1_0,2", r"column 'a' of f.csv line 8 is '1_0'"),
    ("0.6,inf,2", r"column 'a' of f.csv line 8 is 'inf'"),
    ("0.6,,2", r"column 'a' of f.csv line 8 is empty"),
    ("0.6,1", r"f.csv line 8 has 2 fields; the header has 3"),
    ("0.6,1,2,3", r"f.csv line 8 has 4 fields; the header has 3"),
    ("0.6,0x1p3,2", r"column 'a' of f.csv line 8 is '0x1p3'")])
def test_read_flight_data_a_fault_in_a_plain_looking_file_is_named(tmp_path, row, what):
    # numpy refuses the fault (or reads it non-finite): the message is the line-by-line one
    lines = ["t,a,e", *(f"{0.1 * k:.1f},{k},{k}" for k in range(6)), row]
    path = tmp_path / "f.csv"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ValueError, match=what):
        read_flight_data(path, {"t": "time", "a": "alpha", "e": "elevator"},
                         inputs=["elevator"])


@pytest.mark.parametrize("text", ["", "# flight 12, run 3\n\n"])
def test_read_flight_data_refuses_a_file_without_a_header_line(tmp_path, text):
    path = tmp_path / "run.csv"
    path.write_text(text)
    with pytest.raises(ValueError, match=r"^run\.csv is empty: no header line$"):
        read_flight_data(path, COLUMNS, inputs=["elevator"])


@pytest.mark.parametrize("sep", [",", ";"])
def test_read_flight_data_a_header_csv_cannot_split_is_named_by_file_and_line(tmp_path, sep):
    # plain rows below a header csv refuses (text after a closing quote): the fast numpy
    # path gives up on the header, and the line-by-line reader names it (line 2, after the
    # comment line)
    path = _small(tmp_path / "bad.csv", header=f'# run 1\ntime{sep}"de"x{sep}q')
    with pytest.raises(ValueError, match=rf"bad.csv line 2: not a row of '{sep}'-separated "
                                         rf"fields \('{sep}' expected after '\"'"):
        read_flight_data(path, {"time": "time", "de": "elevator", "q": "q"}, inputs=["elevator"],
                         delimiter=sep)


def test_read_flight_data_a_quoted_header_over_plain_rows_is_read(tmp_path):
    # the header's quotes are csv's (its fields de and q); the rows are read by numpy
    path = _small(tmp_path / "quoted.csv", header='time,"de","q"')
    data = read_flight_data(path, {"time": "time", "de": "elevator", "q": "q"},
                            inputs=["elevator"])
    np.testing.assert_array_equal(data.time, [0.0, 0.1, 0.2, 0.3])
    np.testing.assert_array_equal(data.outputs["q"], [2.0] * 4)


# gaps="split": the pieces are compared with numpy slices of the arrays the test wrote (as
# the clean record reads them, or converted by hand), the record's rows dropped and cut by hand

def _rows(table):
    return [",".join(repr(float(x)) for x in row) for row in table]


def _clean_table():
    return np.column_stack([T, DE_DEG, ALPHA_DEG, Q_DEGS, V_KT, H_FT, NZ_G])


def _assert_pieces(pieces, whole, slices):
    """Each piece is `whole` (the record without gaps, read) sliced: bit for bit."""
    assert [p.time.size for p in pieces] == [s.stop - s.start for s in slices]
    for piece, s in zip(pieces, slices, strict=True):
        np.testing.assert_array_equal(piece.time, whole.time[s])
        for kind in ("inputs", "outputs"):
            got, ref = getattr(piece, kind), getattr(whole, kind)
            assert list(got) == list(ref)
            for k in ref:
                np.testing.assert_array_equal(got[k], ref[k][s])


def test_gaps_split_cuts_a_csv_at_nan_rows_and_a_missing_stamp(tmp_path):
    rows = _rows(_clean_table())
    rows[12] = rows[12].replace(repr(float(Q_DEGS[12])), "nan")
    rows[13] = rows[13].replace(repr(float(ALPHA_DEG[13])), "NA")  # two rows dropped, one cut
    del rows[30]  # a missing stamp: the step from T[29] to T[31] is two intervals
    kwargs = dict(inputs=["elevator"], units=UNITS, trim={"a_z": 9.80665},
                  input_delays={"elevator": 0.04})
    pieces = read_flight_data(_write(tmp_path / "gaps.csv", rows=rows), COLUMNS, gaps="split",
                              initial_state={"alpha": 0.07}, **kwargs)
    whole = read_flight_data(_write(tmp_path / "clean.csv"), COLUMNS, **kwargs)
    _assert_pieces(pieces, whole, [slice(0, 12), slice(14, 30), slice(31, 50)])
    # and by hand: the written degrees and knots in SI, the trim off
    np.testing.assert_allclose(pieces[1].outputs["q"], np.radians(Q_DEGS[14:30]), rtol=1e-15)
    np.testing.assert_allclose(pieces[2].outputs["u"], V_KT[31:] * 1852 / 3600, rtol=1e-15)
    np.testing.assert_allclose(pieces[2].outputs["a_z"], (NZ_G[31:] - 1.0) * 9.80665,
                               rtol=1e-13, atol=1e-15)
    assert all(p.trim == {"a_z": 9.80665} and p.input_delays == {"elevator": 0.04}
               for p in pieces)
    assert [p.initial_state for p in pieces] == [{"alpha": 0.07}, None, None]
    # one interval, to the 1e-9 of uniform steps (the stamps as written are kept)
    assert np.ptp([p.dt for p in pieces]) <= 1e-9 * 0.02 and abs(pieces[0].dt - 0.02) <= 1e-15
    # a record without gaps, split, is the record
    assert read_flight_data(_write(tmp_path / "clean.csv"), COLUMNS, gaps="split",
                            **kwargs) == [whole]


def test_gaps_split_keeps_a_short_record_without_gaps_whole(tmp_path):
    # 6 rows and no gap: "split" is the record as "refuse" reads it (it was refused as a
    # piece below MIN_PIECE_SAMPLES, the message speaking of gaps there were none of)
    path = _write(tmp_path / "short.csv", rows=_rows(_clean_table()[:6]))
    whole = read_flight_data(path, COLUMNS, inputs=["elevator"])
    assert whole.time.size == 6
    assert read_flight_data(path, COLUMNS, inputs=["elevator"], gaps="split") == [whole]
    # with a gap, pieces of fewer than MIN_PIECE_SAMPLES are still dropped, and warned
    rows = _rows(_clean_table()[:30])
    rows[4] = rows[4].replace(rows[4].split(",")[3], "NA", 1)
    with pytest.warns(UserWarning, match=r"1 piece\(s\) between the record's gaps dropped"):
        pieces = read_flight_data(_write(tmp_path / "gap.csv", rows=rows), COLUMNS,
                                  inputs=["elevator"], gaps="split")
    assert [p.time.size for p in pieces] == [25]


@pytest.mark.parametrize("marker", ["NA", "n/a", "#N/A", "null", "None", "--", "-", "?",
                                    "missing", "", "  ", "nan", "inf", "-inf", "1e999"])
def test_gaps_split_drops_a_row_with_any_missing_marker(tmp_path, marker):
    rows = _rows(_clean_table())
    fields = rows[20].split(",")
    fields[3] = marker  # Q
    rows[20] = ",".join(fields)
    pieces = read_flight_data(_write(tmp_path / "m.csv", rows=rows), COLUMNS,
                              inputs=["elevator"], gaps="split")
    whole = read_flight_data(_write(tmp_path / "clean.csv"), COLUMNS, inputs=["elevator"])
    _assert_pieces(pieces, whole, [slice(0, 20), slice(21, 50)])


def test_gaps_split_the_time_column_missing_and_whitespace_files(tmp_path):
    # a row without its stamp is dropped like any other; a whitespace file alike
    table = _clean_table()
    rows = [("   ".join(repr(float(x)) for x in row)) for row in table]
    rows[25] = "   ".join(["NA", *rows[25].split()[1:]])
    pieces = read_flight_data(_write(tmp_path / "t.dat", sep="   ", rows=rows), COLUMNS,
                              inputs=["elevator"], gaps="split")
    whole = read_flight_data(_write(tmp_path / "clean.dat", sep="   "), COLUMNS,
                             inputs=["elevator"])
    _assert_pieces(pieces, whole, [slice(0, 25), slice(26, 50)])


def test_gaps_split_warns_of_pieces_too_short_and_refuses_when_none_is_left(tmp_path):
    rows = _rows(_clean_table())
    for k in (3, 9, 40):  # pieces 0:3 (0-0.04 s), 4:9 (0.08-0.16 s), 10:40, 41:50 (0.82-0.98)
        rows[k] = rows[k].replace(repr(float(DE_DEG[k])), "")
    with pytest.warns(UserWarning, match=r"3 piece\(s\) between the record's gaps dropped, "
                      r"shorter than 10 samples: 0 to 0\.04 s, 0\.08 to 0\.16 s, "
                      r"0\.82 to 0\.98 s") as caught:
        pieces = read_flight_data(_write(tmp_path / "short.csv", rows=rows), COLUMNS,
                                  inputs=["elevator"], gaps="split")
    assert caught[0].filename == __file__  # stacklevel: the user's call
    whole = read_flight_data(_write(tmp_path / "clean.csv"), COLUMNS, inputs=["elevator"])
    _assert_pieces(pieces, whole, [slice(10, 40)])
    # the given initial state is the first row's: its piece dropped, it is refused
    with pytest.warns(UserWarning), pytest.raises(ValueError, match=r"initial_state is the "
                                                  r"state at the record's first row, but its "
                                                  r"first piece starts at line 13 \(0\.2 s\)"):
        read_flight_data(tmp_path / "short.csv", COLUMNS, inputs=["elevator"], gaps="split",
                         initial_state={"alpha": 0.1})
    # every fourth row missing: no piece of 10 samples; 13 pieces, ten spans named
    holes = _rows(_clean_table())
    for k in range(3, 50, 4):
        holes[k] = holes[k].replace(repr(float(Q_DEGS[k])), "--")
    with pytest.warns(UserWarning, match=r"13 piece\(s\) .*: 0 to 0\.04 s, 0\.08 to 0\.12 s, "
                      r"(\S+ to \S+ s, ){7}0\.72 to 0\.76 s and 3 more$"), \
            pytest.raises(ValueError, match=r"time column 'Time' of holes\.csv: no piece of 10 "
                          r"samples or more is left between the record's gaps \(38 of 50 rows "
                          r"complete\)"):
        read_flight_data(_write(tmp_path / "holes.csv", rows=holes), COLUMNS,
                         inputs=["elevator"], gaps="split")
    empty = [",".join(["NA"] * 7)] * 5
    with pytest.raises(ValueError, match=r"no piece .* \(0 of 5 rows complete\)"):
        read_flight_data(_write(tmp_path / "empty.csv", rows=empty), COLUMNS,
                         inputs=["elevator"], gaps="split")


def test_gaps_split_refuses_an_initial_state_whose_first_row_was_dropped(tmp_path):
    rows = _rows(_clean_table())
    rows[0] = rows[0].replace(repr(float(ALPHA_DEG[0])), "NA")
    with pytest.raises(ValueError, match=r"initial_state .* first piece starts at line 4 "
                                         r"\(0\.02 s\)"):
        read_flight_data(_write(tmp_path / "late.csv", rows=rows), COLUMNS,
                         inputs=["elevator"], gaps="split", initial_state={"alpha": 0.1})
    pieces = read_flight_data(tmp_path / "late.csv", COLUMNS, inputs=["elevator"], gaps="split")
    assert [p.time.size for p in pieces] == [49] and pieces[0].initial_state is None


def test_gaps_split_keeps_the_jitter_tolerance_and_refuses_a_bad_gaps_value(tmp_path):
    table = _clean_table()
    table[20, 0] += 0.004  # a step of 1.2 intervals, then 0.8: a jitter, no missing stamp
    with pytest.raises(ValueError, match=r"must be uniformly spaced .*line 23 is 0\.024 s"):
        read_flight_data(_write(tmp_path / "jit.csv", rows=table), COLUMNS,
                         inputs=["elevator"], gaps="split")
    back = _clean_table()
    back[20, 0] = back[18, 0]
    with pytest.raises(ValueError, match=r"must increase: line 23"):
        read_flight_data(_write(tmp_path / "back.csv", rows=back), COLUMNS,
                         inputs=["elevator"], gaps="split")
    for bad in ("drop", "Split", True, None):
        with pytest.raises(ValueError, match=r"gaps must be one of 'refuse', 'split'; got"):
            read_flight_data(tmp_path / "jit.csv", COLUMNS, inputs=["elevator"], gaps=bad)
    # the refusal without split points to it
    rows = _rows(_clean_table())
    rows[5] = rows[5].replace(repr(float(Q_DEGS[5])), "NA")
    with pytest.raises(ValueError, match=r"line 8 is 'NA', a missing value .*gaps='split'"):
        read_flight_data(_write(tmp_path / "na.csv", rows=rows), COLUMNS, inputs=["elevator"])


def test_gaps_split_pieces_share_one_interval_with_rounded_stamps(tmp_path):
    # 30 Hz with three decimals (steps 0.033 / 0.034 s), samples 40-44 missing: the pieces'
    # times are within the resolution of the exact stamps k / 30, on one interval near 1/30
    exact = np.arange(120) / 30.0
    keep = np.r_[0:40, 45:120]
    t = np.round(exact[keep], 3)
    rows = np.column_stack([t, np.sin(t), np.cos(t), t, t, t, t])
    path = _write(tmp_path / "30hz.csv", rows=rows)
    pieces = read_flight_data(path, COLUMNS, inputs=["elevator"], time_resolution=0.001,
                              gaps="split")
    assert [p.time.size for p in pieces] == [40, 75]
    dts = [np.diff(p.time) for p in pieces]
    assert np.ptp(np.concatenate(dts)) <= 1e-15 and abs(dts[0][0] - 1 / 30) <= 1e-5
    np.testing.assert_allclose(np.concatenate([p.time for p in pieces]), exact[keep],
                               rtol=0, atol=0.001)
    np.testing.assert_array_equal(pieces[1].outputs["alpha"], np.cos(t[40:]))
    with pytest.raises(ValueError, match="must be uniformly spaced"):  # without the resolution
        read_flight_data(path, COLUMNS, inputs=["elevator"], gaps="split")


def test_gaps_split_pieces_estimated_together_as_the_pieces_by_hand(tmp_path):
    # x' = -a x + b u, y = x, noise-free, simulated by the first-order hold; cut by hand
    import control

    from unsteady_ss import Nuisance, output_error, simulate

    def lag(p):
        return control.ss([[-p["a"]]], [[p["b"]]], [[1.0]], [[0.0]], inputs=["u"],
                          outputs=["y"], states=["x"])

    t = np.arange(121) * 0.05
    u = np.sin(1.3 * t) + np.sign(np.sin(0.7 * t))
    y = simulate(np.array([[-2.0]]), np.array([[1.5]]), np.array([[1.0]]), np.array([[0.0]]),
                 u[:, None], 0.05)[:, 0]
    rows = [f"{float(a)!r},{float(b)!r},{float(c)!r}" for a, b, c in zip(t, u, y)]
    rows[40] = f"{float(t[40])!r},NA,{float(y[40])!r}"
    del rows[80:83]
    path = tmp_path / "lag.csv"
    path.write_text("t,u,y\n" + "\n".join(rows) + "\n")
    pieces = read_flight_data(path, {"t": "time", "u": "u", "y": "y"}, inputs=["u"],
                              gaps="split")
    by_hand = [FlightData(t[s], {"u": u[s]}, {"y": y[s]})
               for s in (slice(0, 40), slice(41, 80), slice(83, 121))]
    assert pieces == by_hand
    nuisance = Nuisance(initial_state=True)  # the later pieces start mid-response
    fit = output_error(lag, {"a": 1.5, "b": 1.0}, pieces, estimate=nuisance)
    ref = output_error(lag, {"a": 1.5, "b": 1.0}, by_hand, estimate=nuisance)
    assert fit.params == ref.params and fit.std == ref.std
    assert fit.success and abs(fit.params["a"] - 2.0) < 1e-6 and abs(fit.params["b"] - 1.5) < 1e-6


def test_gaps_split_a_mat_file_with_a_nan_sample(tmp_path):
    # a MAT variable's NaN is a gap as a text field's is; the reference: the arrays written
    import scipy.io

    t = np.arange(40) * 0.025
    de, q = np.sin(t), np.cos(t)
    gappy = q.copy()
    gappy[15] = np.nan
    scipy.io.savemat(tmp_path / "run.mat", {"t": t, "de": de, "q_deg_s": gappy})
    columns = {"t": "time", "de": "elevator", "q_deg_s": "q"}
    with pytest.raises(ValueError, match=r"variable 'q_deg_s' of run\.mat sample 16 is nan.*"
                                         r"gaps='split'"):
        read_flight_data(tmp_path / "run.mat", columns, inputs=["elevator"])
    pieces = read_flight_data(tmp_path / "run.mat", columns, inputs=["elevator"], gaps="split")
    for piece, s in zip(pieces, (slice(0, 15), slice(16, 40)), strict=True):
        np.testing.assert_array_equal(piece.time, t[s])
        np.testing.assert_array_equal(piece.inputs["elevator"], de[s])
        np.testing.assert_array_equal(piece.outputs["q"], q[s] * (math.pi / 180))
