"""read_flight_data of MATLAB .mat files: variables mapped by columns, as the CSV path.

Every expectation is the array the test wrote into the file, converted by
the unit's definition (1 deg = pi/180 rad, 1 ft = 0.3048 m exactly).
"""

import importlib.util
import math
import sys

import numpy as np
import pytest
import scipy.io

from unsteady_ss import read_flight_data

T = np.arange(50) * 0.02
DE_DEG = 2.0 * np.sin(3 * T)
ALPHA_DEG = 4.0 + np.cos(2 * T)
H_FT = 5000.0 + 10 * T
COLUMNS = {"t": "time", "de": "elevator", "aoa": "alpha", "alt": "h"}
UNITS = {"de": "deg", "aoa": "deg", "alt": "ft"}


@pytest.mark.parametrize("shape", ["row", "column", "flat"])
@pytest.mark.parametrize("compress", [False, True])
def test_mat_variables_read_as_columns_with_units(tmp_path, shape, compress):
    # the reader of MAT files: each variable, whatever its vector shape,
    # is the column `columns` maps it to, converted as the CSV path converts
    def as_shape(x):
        return {"row": x[None, :], "column": x[:, None], "flat": x}[shape]
    path = tmp_path / "run.mat"
    scipy.io.savemat(path, {"t": as_shape(T), "de": as_shape(DE_DEG), "aoa": as_shape(ALPHA_DEG),
                            "alt": as_shape(H_FT), "other": np.eye(3)},
                     do_compression=compress)
    data = read_flight_data(path, COLUMNS, inputs=["elevator"], units=UNITS)
    np.testing.assert_array_equal(data.time, T)
    np.testing.assert_allclose(data.inputs["elevator"], DE_DEG * math.pi / 180, rtol=1e-15)
    np.testing.assert_allclose(data.outputs["alpha"], ALPHA_DEG * math.pi / 180, rtol=1e-15)
    np.testing.assert_allclose(data.outputs["h"], H_FT * 0.3048, rtol=1e-15)
    assert list(data.outputs) == ["alpha", "h"]


def test_mat_v4_and_integer_and_single_variables(tmp_path):
    path = tmp_path / "v4.mat"
    counts = np.arange(50, dtype=np.int16)
    scipy.io.savemat(path, {"t": T, "de": DE_DEG.astype(np.float32), "aoa": counts,
                            "alt": H_FT}, format="4")
    data = read_flight_data(path, COLUMNS, inputs=["elevator"])
    np.testing.assert_array_equal(data.inputs["elevator"], DE_DEG.astype(np.float32))
    np.testing.assert_array_equal(data.outputs["alpha"], counts)


def test_mat_missing_variable_names_file_and_variables(tmp_path):
    path = tmp_path / "run.mat"
    scipy.io.savemat(path, {"t": T, "de": DE_DEG, "aoa": ALPHA_DEG})
    with pytest.raises(ValueError, match=r"run\.mat has no variable 'alt'; its variables are "
                                         r"\['aoa', 'de', 't'\]"):
        read_flight_data(path, COLUMNS, inputs=["elevator"])


@pytest.mark.parametrize("bad, what", [
    (np.ones((50, 2)), r"must be a vector .* 50 x 2"),
    (np.array(["abc"]), r"real numeric vector; it holds <U3"),
    (np.ones(50) + 1j, r"real numeric vector; it holds complex128"),
    ({"a": 1.0}, r"real numeric vector"),
])
def test_mat_variable_that_is_no_signal_is_refused(tmp_path, bad, what):
    path = tmp_path / "run.mat"
    scipy.io.savemat(path, {"t": T, "de": DE_DEG, "aoa": ALPHA_DEG, "alt": bad})
    with pytest.raises(ValueError, match=r"variable 'alt' of run\.mat " + "(?:.*)" + what):
        read_flight_data(path, COLUMNS, inputs=["elevator"])


def test_mat_variables_of_other_lengths_are_refused(tmp_path):
    path = tmp_path / "run.mat"
    scipy.io.savemat(path, {"t": T, "de": DE_DEG, "aoa": ALPHA_DEG, "alt": H_FT[:-1]})
    with pytest.raises(ValueError, match=r"variable 'alt' of run\.mat has 49 samples; 't' has 50"):
        read_flight_data(path, COLUMNS, inputs=["elevator"])


def test_mat_time_checked_as_a_csv_column_naming_the_sample(tmp_path):
    # a missing sample: refused as in a CSV file, the place named by sample number
    path = tmp_path / "run.mat"
    gap = np.delete(T, 10)
    scipy.io.savemat(path, {"t": gap, "de": gap, "aoa": gap, "alt": gap})
    with pytest.raises(ValueError, match=r"time column 't' of run\.mat must be uniformly spaced"
                                         r".*the step to sample \d+ is"):
        read_flight_data(path, COLUMNS, inputs=["elevator"])


def test_mat_name_suffix_units_are_applied_as_header_units(tmp_path):
    path = tmp_path / "run.mat"
    scipy.io.savemat(path, {"t": T, "de": DE_DEG, "alpha_deg": ALPHA_DEG, "q_deg": ALPHA_DEG})
    data = read_flight_data(path, {"t": "time", "de": "elevator", "alpha_deg": "alpha"},
                            inputs=["elevator"])
    np.testing.assert_allclose(data.outputs["alpha"], np.radians(ALPHA_DEG), rtol=1e-15)
    with pytest.raises(ValueError, match=r"units\['alpha_deg'\] = 'rad' contradicts"):
        read_flight_data(path, {"t": "time", "de": "elevator", "alpha_deg": "alpha"},
                         inputs=["elevator"], units={"alpha_deg": "rad"})
    with pytest.raises(ValueError, match=r"column 'q_deg': its suffix says 'deg'.*ambiguous"):
        read_flight_data(path, {"t": "time", "de": "elevator", "q_deg": "q"},
                         inputs=["elevator"])


def test_mat_refuses_text_options_and_damaged_files(tmp_path):
    path = tmp_path / "run.mat"
    scipy.io.savemat(path, {"t": T, "de": DE_DEG, "aoa": ALPHA_DEG, "alt": H_FT})
    with pytest.raises(ValueError, match=r"run\.mat is a MAT file.*delimiter"):
        read_flight_data(path, COLUMNS, inputs=["elevator"], delimiter=",")
    with pytest.raises(ValueError, match=r"header=False"):
        read_flight_data(path, COLUMNS, inputs=["elevator"], header=False)
    damaged = tmp_path / "damaged.mat"
    damaged.write_bytes(b"not a MAT file at all" * 10)
    with pytest.raises(ValueError, match=r"damaged\.mat' cannot be read as a MAT file"):
        read_flight_data(damaged, COLUMNS, inputs=["elevator"])
    with pytest.raises(ValueError, match=r"missing\.mat' cannot be read"):
        read_flight_data(tmp_path / "missing.mat", COLUMNS, inputs=["elevator"])


def _v73_header_only(path):
    """A v7.3 file: a 128-byte MATLAB header (version 0x0200 at byte 124), then zeros."""
    text = b"MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Thu Jan  1 00:00:00 2026 HDF5"
    path.write_bytes(text.ljust(116, b" ") + b"\0" * 8 + b"\x00\x02IM" + b"\0" * 384)
    return path


@pytest.mark.skipif(importlib.util.find_spec("h5py") is not None, reason="h5py is installed")
def test_mat_v73_without_h5py_names_the_file_and_the_extra(tmp_path):
    path = _v73_header_only(tmp_path / "big.mat")
    with pytest.raises(ImportError, match=r"big\.mat is a MATLAB v7\.3 \(HDF5\) file.*"
                                          r"unsteady_ss\[hdf5\]"):
        read_flight_data(path, COLUMNS, inputs=["elevator"])


def test_mat_v73_with_h5py_hidden_names_the_file_and_the_extra(tmp_path, monkeypatch):
    # the test above where h5py is installed: hidden, importing it fails as if it were not
    monkeypatch.setitem(sys.modules, "h5py", None)
    path = _v73_header_only(tmp_path / "big.mat")
    with pytest.raises(ImportError, match=r"big\.mat is a MATLAB v7\.3 \(HDF5\) file: reading "
                                          r"it .*unsteady_ss\[hdf5\].*; or save it with save -v7"):
        read_flight_data(path, COLUMNS, inputs=["elevator"])


@pytest.mark.skipif(importlib.util.find_spec("h5py") is None, reason="needs h5py")
def test_mat_v73_read_by_h5py(tmp_path):
    import h5py
    path = tmp_path / "big.mat"
    with h5py.File(path, "w", userblock_size=512) as fh:
        for name, x in {"t": T, "de": DE_DEG, "aoa": ALPHA_DEG, "alt": H_FT}.items():
            fh[name] = x[None, :]  # MATLAB writes a column vector transposed
            fh[name].attrs["MATLAB_class"] = b"double"
    with open(path, "r+b") as fh:
        fh.write(b"MATLAB 7.3 MAT-file".ljust(116, b" ") + b"\0" * 8 + b"\x00\x02IM")
    data = read_flight_data(path, COLUMNS, inputs=["elevator"], units=UNITS)
    np.testing.assert_allclose(data.outputs["h"], H_FT * 0.3048, rtol=1e-15)


def _damaged(tmp_path, edit, compress=False):
    """A v5 file of T alone (``t``, 1 x 50 doubles, the first variable at byte 128), edited."""
    path = tmp_path / "damaged.mat"
    scipy.io.savemat(path, {"t": T}, do_compression=compress)
    raw = bytearray(path.read_bytes())
    edit(raw)
    path.write_bytes(bytes(raw))
    return path


@pytest.mark.parametrize("edit, message", [
    # the matrix's tag at 128, its flags' tag at 136, dimensions (1, 50) at 160
    (lambda raw: raw.__setitem__(slice(164, 168), (51).to_bytes(4, "little")),
     r"the real part of variable 't' is not its \(1, 51\) numbers"),
    (lambda raw: raw.__setitem__(slice(136, 140), (7).to_bytes(4, "little")),
     r"the variable at byte 128 has no flags, dimensions and name"),
    (lambda raw: raw.__delitem__(slice(300, None)),
     r"the element at byte 128 declares \d+ bytes beyond its end"),
    # 4 bytes after the last element (the file is 584 bytes): less than a tag
    (lambda raw: raw.extend(bytes(4)), r"an element at byte 584 is cut short"),
    # the matrix's tag as a small element (bytes in its upper half) of 8 bytes: at most 4 fit
    (lambda raw: raw.__setitem__(slice(128, 132), (8 << 16 | 14).to_bytes(4, "little")),
     r"the small element at byte 128 declares 8 bytes"),
])
def test_mat_v5_layout_faults_are_refused_naming_the_file(tmp_path, edit, message):
    # the layout (MathWorks, "MAT-File Format", Ch. 1) checked before scipy reads
    # the file: each fault a ValueError naming it, whatever scipy would do
    path = _damaged(tmp_path, edit)
    with pytest.raises(ValueError, match=r"damaged\.mat' is a damaged MAT file: " + message):
        read_flight_data(path, {"t": "time", "t2": "elevator", "t3": "alpha"},
                         inputs=["elevator"])


@pytest.mark.parametrize("tail, message", [
    (bytes(10), r"a variable header at byte 422 is cut short"),  # < 20 bytes: no header
    (b"\xff" * 20, r"the variable header at byte 422 is no v4 header"),  # type code -1
])
def test_mat_v4_layout_faults_are_refused_naming_the_file(tmp_path, tail, message):
    # a v4 file of T alone (a 20-byte header, the name "t\0", 50 doubles: 422 bytes), then
    # `tail`; the layout (MathWorks, "MAT-File Format", Level 4) checked before scipy reads
    path = tmp_path / "damaged.mat"
    scipy.io.savemat(path, {"t": T}, format="4")
    path.write_bytes(path.read_bytes() + tail)
    with pytest.raises(ValueError, match=r"damaged\.mat' is a damaged MAT file: " + message):
        read_flight_data(path, {"t": "time", "t2": "elevator", "t3": "alpha"},
                         inputs=["elevator"])


def test_mat_v4_variable_cut_in_its_data_is_refused_naming_the_file(tmp_path):
    # the v4 file of T alone less its last 8 bytes: the header declares 50 doubles
    # (400 bytes) of which 392 are in the file
    path = tmp_path / "damaged.mat"
    scipy.io.savemat(path, {"t": T}, format="4")
    path.write_bytes(path.read_bytes()[:-8])
    with pytest.raises(ValueError, match=r"damaged\.mat' is a damaged MAT file: a variable "
                                         r"declares 400 bytes of data beyond the file's end$"):
        read_flight_data(path, {"t": "time", "t2": "elevator", "t3": "alpha"},
                         inputs=["elevator"])


def test_mat_v5_top_level_element_that_is_no_matrix_is_left_to_scipy(tmp_path):
    # an int8 element (type 1, 8 bytes) after the matrix (the file is 584 bytes): the layout
    # check reads only matrices' parts, so it passes; scipy's refusal is named with the file
    path = _damaged(tmp_path, lambda raw: raw.extend((1).to_bytes(4, "little")
                                                     + (8).to_bytes(4, "little") + bytes(8)))
    with pytest.raises(ValueError, match=r"damaged\.mat' cannot be read as a MAT file: "
                                         r"TypeError: .*miMATRIX"):
        read_flight_data(path, {"t": "time", "t2": "elevator", "t3": "alpha"},
                         inputs=["elevator"])


def test_mat_v5_compressed_element_that_cannot_inflate_is_refused(tmp_path):
    # a compressed element (type 15 at 128, its deflate stream from 136) cut in its stream
    def edit(raw):
        raw[140:150] = bytes(10)
    path = _damaged(tmp_path, edit, compress=True)
    with pytest.raises(ValueError, match=r"damaged\.mat' is a damaged MAT file: the compressed "
                                         r"variable at byte 128 cannot be inflated"):
        read_flight_data(path, {"t": "time", "t2": "elevator", "t3": "alpha"},
                         inputs=["elevator"])
