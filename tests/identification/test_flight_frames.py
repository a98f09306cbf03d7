"""FlightData.from_dataframe (and its round trip with to_pandas) and FlightData.plot.

The expectations are the arrays the test put into the frame, converted by
the units' definitions (1 deg = pi/180 rad, 1 ft = 0.3048 m, 1 ms = 1e-3 s).
"""

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from unsteady_ss import FlightData  # noqa: E402

pd = pytest.importorskip("pandas")

T = np.arange(40) * 0.025
DE_DEG = 2.0 * np.sin(3 * T)
ALPHA_DEG = 4.0 + np.cos(2 * T)
H_FT = 5000.0 + 10 * T


def _frame():
    return pd.DataFrame({"t": T, "de": DE_DEG, "AOA [deg]": ALPHA_DEG, "alt": H_FT})


def test_from_dataframe_time_column_columns_and_units():
    data = FlightData.from_dataframe(
        _frame(), time="t", inputs=["elevator"],
        columns={"de": "elevator", "AOA [deg]": "alpha", "alt": "h"},
        units={"de": "deg", "AOA [deg]": "deg", "alt": "ft"})
    np.testing.assert_array_equal(data.time, T)
    np.testing.assert_allclose(data.inputs["elevator"], DE_DEG * math.pi / 180, rtol=1e-15)
    np.testing.assert_allclose(data.outputs["alpha"], ALPHA_DEG * math.pi / 180, rtol=1e-15)
    np.testing.assert_allclose(data.outputs["h"], H_FT * 0.3048, rtol=1e-15)
    assert list(data.outputs) == ["alpha", "h"]


def test_from_dataframe_index_as_time_in_ms():
    frame = pd.DataFrame({"elevator": DE_DEG, "q": ALPHA_DEG},
                         index=pd.Index(T * 1000.0, name="t_ms"))
    data = FlightData.from_dataframe(frame, inputs=["elevator"], units={"t_ms": "ms"})
    np.testing.assert_allclose(data.time, T, rtol=1e-15, atol=1e-15)
    np.testing.assert_array_equal(data.outputs["q"], ALPHA_DEG)
    unnamed = pd.DataFrame({"elevator": DE_DEG, "q": ALPHA_DEG}, index=T)
    assert np.array_equal(FlightData.from_dataframe(unnamed, inputs=["elevator"]).time, T)


def test_from_dataframe_round_trip_with_to_pandas():
    data = FlightData(T, {"elevator": DE_DEG, "thrust": H_FT},
                      {"q": ALPHA_DEG, "alpha": DE_DEG[::-1]},
                      initial_state={"q": 0.1}, input_delays={"elevator": 0.05})
    frame = data.to_pandas()
    back = FlightData.from_dataframe(frame, inputs=["elevator", "thrust"],
                                     initial_state={"q": 0.1}, input_delays={"elevator": 0.05})
    assert back == data  # every sample bit for bit
    flat = pd.DataFrame({"elevator": DE_DEG, "thrust": H_FT, "q": ALPHA_DEG,
                         "alpha": DE_DEG[::-1]}, index=pd.Index(T, name="time"))
    back_flat = FlightData.from_dataframe(flat, inputs=["elevator", "thrust"])
    pd.testing.assert_frame_equal(back_flat.to_pandas(), FlightData(
        T, {"elevator": DE_DEG, "thrust": H_FT}, {"q": ALPHA_DEG, "alpha": DE_DEG[::-1]}
    ).to_pandas())


def test_from_dataframe_two_level_kinds_must_agree_with_inputs():
    frame = FlightData(T, {"elevator": DE_DEG}, {"q": ALPHA_DEG}).to_pandas()
    with pytest.raises(ValueError, match=r"\('output', 'q'\) says 'q' is an output, but inputs"):
        FlightData.from_dataframe(frame, inputs=["elevator", "q"])
    with pytest.raises(ValueError, match=r"\('input', 'elevator'\) says 'elevator' is an input"):
        FlightData.from_dataframe(frame, inputs=["q"])


@pytest.mark.parametrize("change, message", [
    (lambda f: f.assign(alt=f["alt"].where(f.index != 7)),
     r"frame column 'alt' row 7 \(index 7\) is nan, not a finite number"),
    (lambda f: f.assign(alt="x"), r"frame column 'alt' must hold real numbers; it holds "
                                  r"dtype object"),
    (lambda f: f.assign(t=pd.to_datetime(f["t"], unit="s")),
     r"frame column 't' must hold real numbers; it holds times of day"),
    (lambda f: f.drop(index=[10]), r"time column 't' must be uniformly spaced.*row \d+"),
    (lambda f: f.head(2), r"frame has 2 rows; a manoeuvre needs at least 3"),
])
def test_from_dataframe_refuses_what_a_file_reader_refuses(change, message):
    with pytest.raises(ValueError, match=message):
        FlightData.from_dataframe(change(_frame()), time="t", inputs=["de"],
                                  units={"AOA [deg]": "deg"})


def test_from_dataframe_checks_units_as_read_flight_data():
    # the unit a column's name declares is applied, as a file header's; units= must agree
    data = FlightData.from_dataframe(_frame(), time="t", inputs=["de"])
    np.testing.assert_allclose(data.outputs["AOA [deg]"], ALPHA_DEG * math.pi / 180, rtol=1e-15)
    with pytest.raises(ValueError, match=r"units\['AOA \[deg\]'\] = 'rad' contradicts the "
                                         r"column's header, which says 'deg'"):
        FlightData.from_dataframe(_frame(), time="t", inputs=["de"], units={"AOA [deg]": "rad"})
    index_ms = pd.DataFrame({"elevator": DE_DEG, "q": ALPHA_DEG},
                            index=pd.Index(T * 1000.0, name="t_ms"))
    np.testing.assert_allclose(FlightData.from_dataframe(index_ms, inputs=["elevator"]).time, T,
                               rtol=1e-15, atol=1e-15)  # the index's name "t_ms" says ms
    with pytest.raises(ValueError, match=r"units\['de'\] = 'deg/s' is a unit of angular rate, "
                                         r"not of angle"):
        FlightData.from_dataframe(_frame(), time="t", inputs=["elevator"],
                                  columns={"de": "elevator", "alt": "h"},
                                  units={"de": "deg/s"})
    with pytest.raises(ValueError, match=r"time='clock' is no column of frame"):
        FlightData.from_dataframe(_frame(), time="clock", inputs=["de"])
    with pytest.raises(ValueError, match=r"frame has no column 'pitch'"):
        FlightData.from_dataframe(_frame(), time="t", inputs=["de"], columns={"pitch": "q",
                                                                               "de": "de"})
    with pytest.raises(TypeError, match=r"frame must be a pandas.DataFrame"):
        FlightData.from_dataframe(_frame().to_numpy(), time="t", inputs=["de"])


def test_plot_draws_each_signal_with_its_unit_and_returns_it():
    data = FlightData(T, {"elevator": DE_DEG}, {"q": ALPHA_DEG, "n_z": H_FT, "vane": T})
    cplt = data.plot()
    try:
        assert cplt.lines.shape == cplt.axes.shape == (4, 1)
        labels = [a.get_ylabel() for a in cplt.axes[:, 0]]
        assert labels == ["elevator [rad]", "q [rad/s]", "n_z [g]", "vane [model's unit]"]
        assert cplt.axes[-1, 0].get_xlabel() == "time [s]"
        for (line,), values, gid in zip(cplt.lines[:, 0], [DE_DEG, ALPHA_DEG, H_FT, T],
                                        ["input:elevator", "output:q", "output:n_z",
                                         "output:vane"]):
            np.testing.assert_array_equal(line.get_xdata(), T)
            np.testing.assert_array_equal(line.get_ydata(), values)
            assert line.get_gid() == gid
    finally:
        plt.close(cplt.figure)


def test_plot_into_given_axes_checked():
    data = FlightData(T, {"elevator": DE_DEG}, {"q": ALPHA_DEG})
    fig, axes = plt.subplots(1, 2)
    try:
        cplt = data.plot(ax=axes)
        assert cplt.figure is fig and list(cplt.axes[:, 0]) == list(axes)
        with pytest.raises(ValueError, match=r"ax must hold 2 Axes \(one per input and output\); "
                                             r"got 1"):
            data.plot(ax=axes[0])
        with pytest.raises(TypeError, match=r"ax must be matplotlib Axes; got str"):
            data.plot(ax=["a", "b"])
    finally:
        plt.close(fig)


def test_from_dataframe_without_pandas_names_the_extra(monkeypatch):
    # pandas is an optional extra: imported when a frame is read, and its
    # absence named with the extra that installs it
    monkeypatch.setitem(__import__("sys").modules, "pandas", None)
    with pytest.raises(ImportError, match=r"pip install 'unsteady_ss\[pandas\]'"):
        FlightData.from_dataframe(object(), inputs=["elevator"])


def test_from_dataframe_refuses_row_numbers_as_the_time():
    # a frame built without a time index has row numbers 0, 1, 2, ...: read
    # as the time they would be a silent 1 s sampling
    frame = pd.DataFrame({"elevator": DE_DEG, "q": ALPHA_DEG})
    with pytest.raises(ValueError, match=r"frame's index is a RangeIndex \(row numbers, not "
                                         r"times\): give time="):
        FlightData.from_dataframe(frame, inputs=["elevator"])


def test_from_dataframe_refuses_a_signal_both_input_and_output():
    frame = FlightData(T, {"elevator": DE_DEG}, {"elevator": DE_DEG, "q": T}).to_pandas()
    with pytest.raises(ValueError, match=r"frame's signals must be distinct \(an input and an "
                       r"output of one name\?\): frame's signals names \['elevator'\] more than "
                       r"once"):
        FlightData.from_dataframe(frame, inputs=["elevator"])


def test_from_dataframe_refuses_a_repeated_column():
    frame = pd.concat([_frame(), _frame()[["alt"]]], axis=1)  # 'alt' twice
    with pytest.raises(ValueError, match=r"frame has the column 'alt' more than once; columns "
                                         r"must be unique"):
        FlightData.from_dataframe(frame, time="t", inputs=["de"])


def test_from_dataframe_refuses_two_nan_column_labels():
    # Regression: pandas counts two NaN labels as a repeat, but list.count did not
    # (nan != nan), and the search for the repeated label raised a bare StopIteration.
    frame = _frame().set_index("t")[["de", "alt"]]
    frame.columns = [np.nan, np.nan]
    with pytest.raises(ValueError, match=r"frame has the column nan more than once"):
        FlightData.from_dataframe(frame, inputs=[])


def test_from_dataframe_refuses_a_column_named_as_the_time_index():
    frame = pd.DataFrame({"elevator": DE_DEG, "time": T}, index=pd.Index(T, name="time"))
    with pytest.raises(ValueError, match=r"frame has a column 'time' besides its index of that "
                                         r"name; give time="):
        FlightData.from_dataframe(frame, inputs=["elevator"])


@pytest.mark.parametrize("columns", [
    [("input", "elevator"), ("state", "q")],  # a kind not of to_pandas
    [("input", "elevator", "a"), ("output", "q", "b")],  # three levels
])
def test_from_dataframe_refuses_columns_not_of_to_pandas(columns):
    frame = pd.DataFrame(np.column_stack([DE_DEG, ALPHA_DEG]), index=pd.Index(T, name="time"),
                         columns=pd.MultiIndex.from_tuples(columns))
    with pytest.raises(ValueError, match=r"frame's columns must be labels, or the pairs "
                                         r"\(kind, signal\) of FlightData.to_pandas"):
        FlightData.from_dataframe(frame, inputs=["elevator"])


def test_from_dataframe_time_resolution_takes_rounded_stamps_as_uniform():
    # 30 Hz stamps rounded to ms (steps 0.033 / 0.034 s), as read_flight_data's test: refused
    # as non-uniform without time_resolution, the uniform grid from 0 to 1.3 s with it
    t = np.round(np.arange(40) / 30.0, 3)
    frame = pd.DataFrame({"t": t, "elevator": np.sin(t), "q": np.cos(t)})
    with pytest.raises(ValueError, match="time column 't' must be uniformly spaced"):
        FlightData.from_dataframe(frame, time="t", inputs=["elevator"])
    data = FlightData.from_dataframe(frame, time="t", inputs=["elevator"], time_resolution=0.001)
    np.testing.assert_allclose(np.diff(data.time), 1.3 / 39, rtol=1e-12)
    assert data.time[-1] == 1.3 and np.max(np.abs(data.time - t)) <= 0.0005
    for bad, error in ((-1.0, ValueError), (0.0, ValueError), ("1 ms", TypeError)):
        with pytest.raises(error, match="time_resolution"):
            FlightData.from_dataframe(frame, time="t", inputs=["elevator"], time_resolution=bad)


def test_from_dataframe_gaps_split_cuts_at_nan_rows_and_missing_stamps():
    # the reference: the arrays the frame was made of, sliced by numpy where the test cut it
    t = np.arange(60) * 0.025
    de, alpha, alt = 2.0 * np.sin(3 * t), 4.0 + np.cos(2 * t), 5000.0 + 10 * t

    def frame():
        return pd.DataFrame({"t": t, "de": de, "AOA [deg]": alpha, "alt": alt})

    gappy = frame()
    gappy.loc[12, "alt"] = np.nan
    gappy.loc[25, "t"] = np.nan  # a row without its time stamp
    gappy = gappy.drop(index=[40, 41])  # two missing stamps
    kwargs = dict(time="t", inputs=["elevator"], columns={"de": "elevator", "AOA [deg]": "alpha",
                                                          "alt": "h"},
                  units={"de": "deg", "alt": "ft"}, trim={"h": 1524.0})
    pieces = FlightData.from_dataframe(gappy, gaps="split", initial_state={"alpha": 0.01},
                                       **kwargs)
    whole = FlightData.from_dataframe(frame(), **kwargs)
    slices = [slice(0, 12), slice(13, 25), slice(26, 40), slice(42, 60)]
    assert [p.time.size for p in pieces] == [12, 12, 14, 18]
    for piece, s in zip(pieces, slices, strict=True):
        np.testing.assert_array_equal(piece.time, t[s])
        np.testing.assert_array_equal(piece.inputs["elevator"], whole.inputs["elevator"][s])
        np.testing.assert_array_equal(piece.outputs["h"], whole.outputs["h"][s])
        np.testing.assert_allclose(piece.inputs["elevator"], np.radians(de[s]), rtol=1e-15)
        np.testing.assert_allclose(piece.outputs["alpha"], np.radians(alpha[s]), rtol=1e-15)
        np.testing.assert_allclose(piece.outputs["h"], alt[s] * 0.3048 - 1524.0, rtol=0,
                                   atol=1e-12)
        assert piece.trim == {"h": 1524.0}
    assert [p.initial_state for p in pieces] == [{"alpha": 0.01}, None, None, None]


def test_from_dataframe_gaps_split_warns_of_short_pieces_and_refuses_a_bad_value():
    frame = _frame()
    frame.loc[12, "de"] = np.inf
    frame = frame.drop(index=[30])
    with pytest.warns(UserWarning, match=r"time column 't': 1 piece\(s\) .* shorter than 10 "
                      r"samples: 0\.775 to 0\.975 s$") as caught:
        pieces = FlightData.from_dataframe(frame, time="t", inputs=["de"], gaps="split")
    assert caught[0].filename == __file__
    assert [(p.time[0], p.time.size) for p in pieces] == [(0.0, 12), (T[13], 17)]
    with pytest.raises(ValueError, match=r"gaps must be one of 'refuse', 'split'; got 'cut'"):
        FlightData.from_dataframe(frame, time="t", inputs=["de"], gaps="cut")
    with pytest.raises(ValueError, match=r"row 12 \(index 12\) is inf, not a finite number "
                                         r"\(.*gaps='split'"):
        FlightData.from_dataframe(frame, time="t", inputs=["de"])
    # a frame without gaps, split, is the frame's record
    assert FlightData.from_dataframe(_frame(), time="t", inputs=["de"], gaps="split") == [
        FlightData.from_dataframe(_frame(), time="t", inputs=["de"])]
