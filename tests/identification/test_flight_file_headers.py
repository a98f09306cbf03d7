"""read_flight_data: units declared in header names, digit separators, ragged rows.

Regressions of a review hunting silent wrong answers: a column headed
``"AOA [deg]"`` read without ``units`` was taken as radians (57 times too
large), ``"Time [ms]"`` as seconds (a unit a header declares is now
applied; ``units`` only confirms it or names an ambiguous one), a field ``"1_0"`` as 10 (Python's
``float`` reads digit separators), and a headerless file whose rows have
more fields than the first was read from shifted columns; an empty
generator of inputs got FlightData's message about its dict.

Reference for the converted values: the degree is exactly pi/180 rad
(NIST SP 811, 2008, App. B.9), here ``math.radians``.
"""

import math
import re

import numpy as np
import pytest

from unsteady_ss import read_flight_data

ROWS = ("0,1,2,3", "0.1,1,2,3", "0.2,1,2,4", "0.3,2,2,4")


def _file(path, header, rows=ROWS):
    path.write_text("\n".join([header, *rows]) + "\n", encoding="utf-8")
    return path


@pytest.mark.parametrize("name", ["AOA [deg]", "AOA (deg)", "AOA [DEG]", "AOA [degrees]",
                                  "AOA_deg", "AOA [\u00b0]"])
def test_a_header_in_degrees_is_applied_and_units_may_only_confirm_it(tmp_path, name):
    # Regression (review): "AOA [deg]" read without units was taken as
    # radians, 57 times too large; then it had to be repeated in units=;
    # now the header's unit is applied, and units= must agree with it
    path = _file(tmp_path / "run.csv", f"t,de,{name},q")
    columns = {"t": "time", "de": "elevator", name: "alpha", "q": "q"}
    expected = [math.radians(x) for x in (2, 2, 2, 2)]
    data = read_flight_data(path, columns, inputs=["elevator"])
    np.testing.assert_array_equal(data.outputs["alpha"], expected)
    assert read_flight_data(path, columns, inputs=["elevator"], units={name: "deg"}) == data
    with pytest.raises(ValueError, match=rf"units\[{re.escape(repr(name))}\] = 'rad' "
                                         r"contradicts the column's header, which says 'deg'"):
        read_flight_data(path, columns, inputs=["elevator"], units={name: "rad"})


@pytest.mark.parametrize("name, unit", [("Q [deg / s]", "deg/s"), ("AOA [deg.]", "deg"),
                                        ("Q_DEG_S", "deg/s"), ("Q_deg_sec", "deg/s"),
                                        ("Q_DPS", "deg/s")])
def test_spaced_dotted_and_per_second_suffix_spellings_are_recognised(tmp_path, name, unit):
    # Regression (review): these spellings escaped the header check and were
    # read as SI, 57 times too small in rad or rad/s; now they are applied
    path = _file(tmp_path / "run.csv", f"t,de,{name},q")
    columns = {"t": "time", "de": "elevator", name: "alpha" if unit == "deg" else "q"}
    data = read_flight_data(path, columns, inputs=["elevator"])
    np.testing.assert_array_equal(data.outputs[columns[name]],
                                  [math.radians(x) for x in (2, 2, 2, 2)])


@pytest.mark.parametrize("name", ["Q_degps", "Q_DEGPS", "Q_rads", "Q_radps",
                                  "Q_deg_p_s"])
def test_an_angle_suffix_the_reader_does_not_know_is_ambiguous_not_si(tmp_path, name):
    # Regression (a new user's record): "Q_degps" was no known suffix, so the name was
    # read as declaring nothing and the column as rad/s, 57 times too large, with the fit
    # "converged" and q weighted out; a suffix that spells an angle is now a unit to name
    path = _file(tmp_path / "run.csv", f"t,de,AOA,{name}")
    columns = {"t": "time", "de": "elevator", "AOA": "alpha", name: "q"}
    with pytest.raises(ValueError, match=rf"column {re.escape(repr(name))}: its suffix says "
                                         r"'[a-z_]+', which is no unit the reader knows, so "
                                         r"the column's unit is ambiguous; give it in units"):
        read_flight_data(path, columns, inputs=["elevator"])
    data = read_flight_data(path, columns, inputs=["elevator"], units={name: "deg/s"})
    np.testing.assert_array_equal(data.outputs["q"], [math.radians(x) for x in (3, 3, 4, 4)])


@pytest.mark.parametrize("name", ["AOA_degrees", "AOA_DEGREE", "AOA_radians"])
def test_a_spelled_out_angle_suffix_is_applied(tmp_path, name):
    path = _file(tmp_path / "run.csv", f"t,de,{name},q")
    data = read_flight_data(path, {"t": "time", "de": "elevator", name: "alpha", "q": "q"},
                            inputs=["elevator"])
    expected = [math.radians(2)] * 4 if "deg" in name.lower() else [2.0] * 4
    np.testing.assert_array_equal(data.outputs["alpha"], expected)


def test_a_bracketed_unit_must_agree_with_units_and_an_ambiguous_suffix_needs_one(tmp_path):
    path = _file(tmp_path / "run.csv", "t,de,AOA (deg),Q_DEG")
    columns = {"t": "time", "de": "elevator", "AOA (deg)": "alpha", "Q_DEG": "q"}
    with pytest.raises(ValueError, match=r"units\['AOA \(deg\)'\] = 'rad' contradicts"):
        read_flight_data(path, columns, inputs=["elevator"], units={"AOA (deg)": "rad",
                                                                   "Q_DEG": "deg/s"})
    # a "_DEG" suffix on a rate may mean deg or deg/s: units= must say which
    with pytest.raises(ValueError, match=r"column 'Q_DEG': its suffix says 'deg', a unit of "
                                         r"angle, but the signal 'q' is of angular rate, so "
                                         r"the suffix is ambiguous; give the column's unit in "
                                         r"units"):
        read_flight_data(path, columns, inputs=["elevator"])
    data = read_flight_data(path, columns, inputs=["elevator"], units={"Q_DEG": "deg/s"})
    np.testing.assert_array_equal(data.outputs["q"], [math.radians(x) for x in (3, 3, 4, 4)])
    np.testing.assert_array_equal(data.outputs["alpha"], [math.radians(2)] * 4)


def test_a_header_unit_of_the_wrong_dimension_is_refused_naming_the_column(tmp_path):
    path = _file(tmp_path / "run.csv", "t,de,Q [deg],NZ [m/s^2]")
    columns = {"t": "time", "de": "elevator", "Q [deg]": "q"}
    with pytest.raises(ValueError, match=r"column 'Q \[deg\]': its header says 'deg', a unit "
                                         r"of angle, not of angular rate as the signal 'q' "
                                         r"needs"):
        read_flight_data(path, columns, inputs=["elevator"])
    # a loose header, confirmed by a unit of the signal's dimension and the same factor
    data = read_flight_data(path, columns, inputs=["elevator"], units={"Q [deg]": "deg/s"})
    np.testing.assert_array_equal(data.outputs["q"], [math.radians(2)] * 4)
    with pytest.raises(ValueError, match=r"column 'NZ \[m/s\^2\]': its header says 'm/s\^2', "
                                         r"a unit of acceleration, but n_z is a load factor"):
        read_flight_data(path, {"t": "time", "de": "elevator", "NZ [m/s^2]": "n_z"},
                         inputs=["elevator"])


def test_headers_in_si_or_a_load_factor_in_g_read_as_before(tmp_path):
    path = _file(tmp_path / "run.csv", "Time [s],de [rad],NZ [g],alpha (vane 1)")
    columns = {"Time [s]": "time", "de [rad]": "elevator", "NZ [g]": "n_z",
               "alpha (vane 1)": "alpha"}
    # a bracketed word that is no unit, on a signal of known dimension: ambiguous
    with pytest.raises(ValueError, match=r"column 'alpha \(vane 1\)': its header says "
                                         r"'vane 1', which is no unit the reader knows"):
        read_flight_data(path, columns, inputs=["elevator"])
    data = read_flight_data(path, columns, inputs=["elevator"], units={"alpha (vane 1)": "rad"})
    np.testing.assert_array_equal(data.outputs["n_z"], [2.0, 2.0, 2.0, 2.0])  # in g, as n_z is
    np.testing.assert_array_equal(data.outputs["alpha"], [3.0, 3.0, 4.0, 4.0])
    np.testing.assert_array_equal(data.time, [0.0, 0.1, 0.2, 0.3])
    # a signal the reader knows no dimension of: the bracket is a word of its name
    other = read_flight_data(path, {**columns, "alpha (vane 1)": "vane"}, inputs=["elevator"])
    np.testing.assert_array_equal(other.outputs["vane"], [3.0, 3.0, 4.0, 4.0])


def test_a_column_in_g_is_a_load_factor_as_n_z_and_converted_as_a_z(tmp_path):
    # n_z [g] positive up is the load factor itself; a_z [m/s^2] positive
    # down takes g's SI factor 9.80665 m/s^2 (exact, NIST SP 811) and the
    # samples' own sign (a positive-down accelerometer in g is legal)
    path = _file(tmp_path / "run.csv", "t,de,NZ_G,AZ [g]")
    data = read_flight_data(path, {"t": "time", "de": "elevator", "NZ_G": "n_z",
                                   "AZ [g]": "a_z"}, inputs=["elevator"])
    np.testing.assert_array_equal(data.outputs["n_z"], [2.0, 2.0, 2.0, 2.0])
    np.testing.assert_array_equal(data.outputs["a_z"], np.array([3.0, 3.0, 4.0, 4.0]) * 9.80665)


# The SI factors of the time units, from their definitions (1 ms = 1e-3 s,
# 1 us = 1e-6 s, 1 min = 60 s, 1 h = 3600 s; NIST SP 811, 2008, App. B.9).
TIME_FACTORS = {"ms": 1e-3, "us": 1e-6, "min": 60.0, "h": 3600.0}


@pytest.mark.parametrize(("name", "unit"), [
    ("Time [ms]", "ms"), ("TIME_MS", "ms"), ("TIME_MSEC", "ms"), ("Time [millisec]", "ms"),
    ("Time (milliseconds)", "ms"), ("time_us", "us"), ("Time [\u00b5s]", "us"),
    ("time [usec]", "us"), ("t (min)", "min"), ("t_min", "min"), ("time [minutes]", "min"),
    ("Time_Hours", "h"), ("time (hr)", "h"),
])
def test_a_time_column_in_another_unit_is_converted_by_its_header(tmp_path, name, unit):
    # Regression (audit): TIME_MSEC, Time [millisec], time_us, t_min and
    # time [minutes] escaped the header check and were read as seconds
    # (1000, 1e6 or 1/60 times off); the time units have one alias table
    # for brackets, parentheses and suffixes, and the header's unit is applied
    path = _file(tmp_path / "run.csv", f"{name},de,a,q",
                 rows=("0,1,2,3", "20,1,2,3", "40,1,2,4", "60,2,2,4"))
    columns = {name: "time", "de": "elevator", "q": "q"}
    data = read_flight_data(path, columns, inputs=["elevator"])
    np.testing.assert_allclose(data.time, np.array([0, 20, 40, 60]) * TIME_FACTORS[unit],
                               rtol=1e-15, atol=0)
    assert read_flight_data(path, columns, inputs=["elevator"], units={name: unit}) == data
    other = "min" if unit == "us" else "us"
    with pytest.raises(ValueError, match=rf"= '{other}' contradicts the column's header, "
                                         rf"which says '{unit}'"):
        read_flight_data(path, columns, inputs=["elevator"], units={name: other})


@pytest.mark.parametrize("name", ["Time [s]", "TIME_SEC", "time_s", "Time (seconds)",
                                  "t [secs]", "Time"])
def test_a_time_column_in_seconds_reads_as_before(tmp_path, name):
    path = _file(tmp_path / "run.csv", f"{name},de,a,q")
    data = read_flight_data(path, {name: "time", "de": "elevator", "q": "q"},
                            inputs=["elevator"])
    np.testing.assert_array_equal(data.time, [0.0, 0.1, 0.2, 0.3])


@pytest.mark.parametrize("name", ["Time [ticks]", "time (UTC)", "Time [deg]", "t [-]"])
def test_a_time_column_headed_in_a_word_that_is_no_time_unit_is_refused(tmp_path, name):
    # Regression (audit): a time header in a word the reader does not know
    # (not a unit of time) was read as seconds; units= may say what it is
    path = _file(tmp_path / "run.csv", f"{name},de,a,q")
    columns = {name: "time", "de": "elevator", "q": "q"}
    with pytest.raises(ValueError, match=rf"time column {re.escape(repr(name))}: its header "
                                         r"says .*, which is no unit of time"):
        read_flight_data(path, columns, inputs=["elevator"])
    if name in ("Time [deg]", "t [-]"):  # a unit the reader knows must agree with units
        with pytest.raises(ValueError, match="contradicts the column's header"):
            read_flight_data(path, columns, inputs=["elevator"], units={name: "ms"})
    else:  # a word it does not know yields to the unit units= gives
        data = read_flight_data(path, columns, inputs=["elevator"], units={name: "ms"})
        np.testing.assert_allclose(data.time, [0.0, 1e-4, 2e-4, 3e-4], rtol=1e-15)


@pytest.mark.parametrize("name", ["delay [ms]", "lag (msec)", "age [min]"])
def test_a_bracketed_time_unit_on_another_column_is_applied(tmp_path, name):
    # Regression (audit): "delay [ms]" on a column other than the time was
    # read as SI (seconds) without a word, 1000 times too large
    path = _file(tmp_path / "run.csv", f"t,de,{name},q")
    columns = {"t": "time", "de": "elevator", name: "delay"}
    unit = "min" if "min" in name else "ms"
    data = read_flight_data(path, columns, inputs=["elevator"])
    np.testing.assert_allclose(data.outputs["delay"], 2 * TIME_FACTORS[unit], rtol=1e-15)


@pytest.mark.parametrize("name", ["FLAP_DEG", "ALT_FT", "delay_ms"])
def test_a_suffix_on_a_signal_of_no_known_dimension_needs_units(tmp_path, name):
    # "_ms" is no suffix off the time column (m/s or ms?): read as a name;
    # "_DEG", "_FT" on a signal the reader knows no dimension of: ambiguous
    path = _file(tmp_path / "run.csv", f"t,de,{name},q")
    columns = {"t": "time", "de": "elevator", name: "other"}
    if name == "delay_ms":
        data = read_flight_data(path, columns, inputs=["elevator"])
        np.testing.assert_array_equal(data.outputs["other"], [2.0] * 4)
        return
    with pytest.raises(ValueError, match=rf"column '{name}': its suffix says '(deg|ft)', but "
                                         r"the signal 'other' has no dimension the reader "
                                         r"knows, so a suffix is ambiguous; give its unit in "
                                         r"units"):
        read_flight_data(path, columns, inputs=["elevator"])
    unit = "deg" if name == "FLAP_DEG" else "ft"
    data = read_flight_data(path, columns, inputs=["elevator"], units={name: unit})
    np.testing.assert_allclose(data.outputs["other"],
                               [2 * (math.radians(1) if unit == "deg" else 0.3048)] * 4,
                               rtol=1e-15)


def test_a_field_with_a_digit_separator_is_refused(tmp_path):
    path = _file(tmp_path / "run.csv", "t,de,a,q", rows=("0,1_0,2,3", *ROWS[1:]))
    assert float("1_0") == 10.0  # what float() alone would have read
    with pytest.raises(ValueError, match=r"column 'de' of run.csv line 2 is '1_0'"):
        read_flight_data(path, {"t": "time", "de": "elevator", "q": "q"}, inputs=["elevator"])


def test_without_a_header_every_row_has_the_first_rows_fields(tmp_path):
    path = tmp_path / "bare.csv"
    path.write_text("0,1,2\n0.1,9,1,2\n0.2,1,2\n", encoding="utf-8")
    with pytest.raises(ValueError, match="bare.csv line 2 has 4 fields; the first row has 3"):
        read_flight_data(path, {0: "time", 1: "elevator", 2: "q"}, inputs=["elevator"],
                         header=False)


def test_an_empty_iterable_of_inputs_is_named(tmp_path):
    path = _file(tmp_path / "run.csv", "t,de,a,q")
    with pytest.raises(ValueError, match=r"inputs \(signals read by columns, not the time\) "
                       r"must name at least one of \['elevator', 'q'\]; got none"):
        read_flight_data(path, {"t": "time", "de": "elevator", "q": "q"}, inputs=iter([]))


def test_a_row_of_units_is_named_as_such_and_a_gap_says_how_to_repair_it(tmp_path):
    # A data system's export with a units row under the header: the message spoke of NaN
    # and gaps ("must be repaired"), which the file has none of
    path = _file(tmp_path / "run.csv", "t,de,AOA,q", ("s,rad,rad,rad/s", *ROWS))
    columns = {"t": "time", "de": "elevator", "AOA": "alpha", "q": "q"}
    with pytest.raises(ValueError, match=r"column 't' of run\.csv line 2 is 's', not a number "
                                         r"\(a row of units\? read it with units_row=True\)"):
        read_flight_data(path, columns, inputs=["elevator"])
    # read so, the row's units are applied as a header's bracket would be (1 deg = pi/180 rad)
    data = read_flight_data(path, columns, inputs=["elevator"], units_row=True)
    np.testing.assert_array_equal(data.outputs["alpha"], [2.0] * 4)  # rad: as given
    np.testing.assert_array_equal(data.outputs["q"], [3.0, 3.0, 4.0, 4.0])
    degrees = _file(tmp_path / "deg.csv", "t,de,AOA,q", ("s,deg,deg,deg/s", *ROWS))
    data = read_flight_data(degrees, columns, inputs=["elevator"], units_row=True)
    np.testing.assert_array_equal(data.outputs["q"], [math.radians(x) for x in (3, 3, 4, 4)])
    np.testing.assert_array_equal(data.inputs["elevator"], [math.radians(x) for x in (1, 1, 1, 2)])
    # a comment among the rows, or a blank line before the units, takes the line-by-line
    # reader: the same record
    commented = _file(tmp_path / "c.csv", "t,de,AOA,q", ("s,deg,deg,deg/s", "# run 3", *ROWS))
    assert read_flight_data(commented, columns, inputs=["elevator"], units_row=True) == data
    spaced = _file(tmp_path / "b.csv", "t,de,AOA,q", ("", "s,deg,deg,deg/s", *ROWS))
    assert read_flight_data(spaced, columns, inputs=["elevator"], units_row=True) == data
    with pytest.raises(ValueError, match=r"units\['q'\] = 'rad/s' contradicts the column's "
                                         r"units row, which says 'deg/s'"):
        read_flight_data(degrees, columns, inputs=["elevator"], units_row=True,
                         units={"q": "rad/s"})
    short = _file(tmp_path / "s.csv", "t,de,AOA,q", ("s,deg,deg", *ROWS))
    with pytest.raises(ValueError, match=r"s\.csv line 2: the units row has 3 fields; the "
                                         r"header has 4"):
        read_flight_data(short, columns, inputs=["elevator"], units_row=True)
    own = _file(tmp_path / "o.csv", "t,de [rad],AOA,q", ("s,deg,deg,deg/s", *ROWS))
    with pytest.raises(ValueError, match=r"column 'de \[rad\]' of o\.csv: its header says "
                                         r"'rad' and the units row 'deg'"):
        read_flight_data(own, {"t": "time", "de [rad]": "elevator", "AOA": "alpha", "q": "q"},
                         inputs=["elevator"], units_row=True)
    with pytest.raises(ValueError, match="units_row applies to a text file with a header"):
        read_flight_data(path, {0: "time", 1: "elevator", 2: "alpha", 3: "q"},
                         inputs=["elevator"], header=False, units_row=True)
    # the markers of a missing value are gaps, not a units row
    for marker in ("NA", "#N/A", "null", "--"):
        gap = _file(tmp_path / "g.csv", "t,de,AOA,q", ("0,1,2,3", f"0.1,1,{marker},3",
                                                         "0.2,1,2,4"))
        with pytest.raises(ValueError, match=rf"column 'AOA' of g\.csv line 3 is "
                                             rf"{re.escape(repr(marker))}, a missing value "
                                             r"\(NaN and gaps must be repaired"):
            read_flight_data(gap, columns, inputs=["elevator"])
    gap = _file(tmp_path / "gap.csv", "t,de,AOA,q", ("0,1,2,3", "0.1,1,,3", "0.2,1,2,4"))
    with pytest.raises(ValueError, match=r"column 'AOA' of gap\.csv line 3 is empty \(NaN and "
                                         r"gaps must be repaired before estimation: interpolate"):
        read_flight_data(gap, {"t": "time", "de": "elevator", "AOA": "alpha", "q": "q"},
                         inputs=["elevator"])


@pytest.mark.parametrize("name", ["Q_DEGPS", "Q_rads"])
def test_an_unknown_angle_suffix_is_ambiguous_for_a_signal_of_no_known_dimension_too(tmp_path,
                                                                                     name):
    # A reviewer's finding: mapped to a builder's own output name ("pitch_rate", of no
    # dimension the reader knows) the column was still read in SI, 57 times too large
    path = _file(tmp_path / "run.csv", f"t,de,AOA,{name}")
    columns = {"t": "time", "de": "elevator", "AOA": "alpha", name: "pitch_rate"}
    with pytest.raises(ValueError, match=r"which is no unit the reader knows, so the column's "
                                         r"unit is ambiguous; give it in units .*'deg/s'"):
        read_flight_data(path, columns, inputs=["elevator"])
    data = read_flight_data(path, columns, inputs=["elevator"], units={name: "deg/s"})
    np.testing.assert_array_equal(data.outputs["pitch_rate"],
                                  [math.radians(x) for x in (3, 3, 4, 4)])


@pytest.mark.parametrize("name", ["P_RAD_PER_SEC", "p_deg_per_s"])
def test_per_second_suffixes_spelled_out_are_applied(tmp_path, name):
    path = _file(tmp_path / "run.csv", f"t,de,AOA,{name}")
    data = read_flight_data(path, {"t": "time", "de": "elevator", "AOA": "alpha", name: "q"},
                            inputs=["elevator"])
    expected = [3.0, 3.0, 4.0, 4.0] if "rad" in name.lower() else \
        [math.radians(x) for x in (3, 3, 4, 4)]
    np.testing.assert_array_equal(data.outputs["q"], expected)


def test_a_units_row_bracketed_or_unreadable_or_against_the_header_is_not_read_as_si(tmp_path):
    # A second review's findings: "[deg/s]" in the row was read as SI (57 times too large),
    # "deg/s (filt)" crashed, a suffix the row contradicts was overridden, and a comment
    # line before the row made the first data row the units
    columns = {"t": "time", "de": "elevator", "AOA": "alpha", "q": "q"}
    bracketed = _file(tmp_path / "b.csv", "t,de,AOA,q", ("[s],[deg],(deg),[deg/s]", *ROWS))
    data = read_flight_data(bracketed, columns, inputs=["elevator"], units_row=True)
    np.testing.assert_array_equal(data.outputs["q"], [math.radians(x) for x in (3, 3, 4, 4)])
    np.testing.assert_array_equal(data.outputs["alpha"], [math.radians(2)] * 4)
    odd = _file(tmp_path / "o.csv", "t,de,AOA,q", ("s,deg,deg,deg/s (filt)", *ROWS))
    with pytest.raises(ValueError, match=r"column 'q' of o\.csv: the units row says "
                                         r"'deg/s \(filt\)', which the reader cannot read"):
        read_flight_data(odd, columns, inputs=["elevator"], units_row=True)
    suffix = _file(tmp_path / "s.csv", "t,de,AOA_RAD,q", ("s,deg,deg,deg/s", *ROWS))
    with pytest.raises(ValueError, match=r"column 'AOA_RAD' of s\.csv: its header says 'rad' "
                                         r"and the units row 'deg'"):
        read_flight_data(suffix, {**{k: v for k, v in columns.items() if k != "AOA"},
                                  "AOA_RAD": "alpha"}, inputs=["elevator"], units_row=True)
    commented = _file(tmp_path / "c.csv", "t,de,AOA,q", ("# s,deg,deg,deg/s", *ROWS))
    with pytest.raises(ValueError, match=r"c\.csv line 3: the units row holds numbers, a data "
                                         r"row\?"):
        read_flight_data(commented, columns, inputs=["elevator"], units_row=True)
    # a contradiction names where the unit was written
    degrees = _file(tmp_path / "d.csv", "t,de,AOA,q", ("s,deg,deg,rad/s", *ROWS))
    with pytest.raises(ValueError, match=r"units\['q'\] = 'deg/s' contradicts the column's "
                                         r"units row, which says 'rad/s'"):
        read_flight_data(degrees, columns, inputs=["elevator"], units_row=True,
                         units={"q": "deg/s"})
