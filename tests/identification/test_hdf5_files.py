"""read_flight_data of HDF5 files: datasets by path, units attributes, refusals by name.

Every expectation is h5py's own reading of the dataset the test wrote
(``fh[path][()]``), converted by the unit's definition typed here by hand
(NIST SP 811: 1 deg = pi/180 rad, 1 ft = 0.3048 m, 1 kt = 1852/3600 m/s,
1 ms = 1e-3 s exactly), or the record read from a CSV file of the same
numbers (written with ``repr``, which reads back bit for bit).
"""

import math
import re
import sys
import tracemalloc

import numpy as np
import pytest

from unsteady_ss import read_flight_data

T = np.arange(50) * 0.02
DE_DEG = 2.0 * np.sin(3 * T)
ALPHA_DEG = 4.0 + np.cos(2 * T)
H_FT = 5000.0 + 10 * T
DEG, FT, KT = math.pi / 180, 0.3048, 1852 / 3600

#: The columns of the nested file of `nested`, and the unit of each by hand.
COLUMNS = {"/flight/run1/t": "time", "flight/run1/controls/de": "elevator",
           "/flight/run1/air/alpha": "alpha", "flight/run1/air/alt": "h"}


def _h5py():
    return pytest.importorskip("h5py")


@pytest.fixture
def nested(tmp_path):
    """A file of nested groups: signals in deg and ft (units attributes), others besides."""
    h5py = _h5py()
    path = tmp_path / "run.h5"
    with h5py.File(path, "w") as fh:
        fh["flight/run1/t"] = T
        fh["flight/run1/controls/de"] = DE_DEG.astype(np.float32)[:, None]  # N x 1
        fh["flight/run1/controls/de"].attrs["units"] = "deg"
        fh["flight/run1/air/alpha"] = ALPHA_DEG.astype(">f8")[None, :]  # 1 x N, big-endian
        fh["flight/run1/air/alpha"].attrs["units"] = np.bytes_(b"degrees")  # fixed-length bytes
        fh["flight/run1/air/alt"] = np.round(H_FT).astype(np.int16)
        fh["flight/run1/air/alt"].attrs["unit"] = "ft"  # the singular spelling
        fh["flight/run2/t"] = T[:10]
        fh["notes"] = np.array([b"not a signal"])
    return path


def test_datasets_of_nested_groups_read_with_their_units_attributes(nested):
    h5py = _h5py()
    data = read_flight_data(nested, COLUMNS, inputs=["elevator"])
    with h5py.File(nested, "r") as fh:  # h5py's own reading, converted by hand
        expected = {k: fh[k][()].astype(float).ravel() for k in COLUMNS}
    np.testing.assert_array_equal(data.time, expected["/flight/run1/t"])
    np.testing.assert_allclose(data.inputs["elevator"], expected["flight/run1/controls/de"] * DEG,
                               rtol=1e-15)
    np.testing.assert_allclose(data.outputs["alpha"], expected["/flight/run1/air/alpha"] * DEG,
                               rtol=1e-15)
    np.testing.assert_allclose(data.outputs["h"], expected["flight/run1/air/alt"] * FT, rtol=1e-15)
    assert list(data.outputs) == ["alpha", "h"]
    # the float32 and int16 samples as h5py reads them, not as written in float64
    assert data.inputs["elevator"][7] == pytest.approx(float(np.float32(DE_DEG[7])) * DEG, 1e-15)
    assert data.outputs["h"][7] == round(H_FT[7]) * FT


@pytest.mark.parametrize("suffix", [".hdf5", ".he5", ".H5"])
def test_every_hdf5_suffix_is_read_as_hdf5(tmp_path, suffix):
    h5py = _h5py()
    path = tmp_path / f"run{suffix}"
    with h5py.File(path, "w") as fh:
        fh["t"], fh["de"], fh["v"] = T, DE_DEG, 100 + T
        fh["v"].attrs["units"] = "kt"
    data = read_flight_data(path, {"t": "time", "de": "elevator", "v": "V"}, inputs=["elevator"])
    np.testing.assert_allclose(data.outputs["V"], (100 + T) * KT, rtol=1e-15)
    np.testing.assert_array_equal(data.inputs["elevator"], DE_DEG)  # no attribute: SI


def test_record_equals_the_same_numbers_read_from_csv(tmp_path):
    # the same table through the text reader, its units in bracketed headers;
    # trim, initial state and input delays applied by the same path
    h5py = _h5py()
    n_z = 1.0 + 0.1 * np.sin(T)
    csv = tmp_path / "run.csv"
    rows = ["time [ms],DE [deg],AOA [deg],nz [g]"]
    rows += [",".join(repr(float(x)) for x in row) for row in zip(1e3 * T, DE_DEG, ALPHA_DEG, n_z)]
    csv.write_text("\n".join(rows) + "\n")
    h5 = tmp_path / "run.h5"
    with h5py.File(h5, "w") as fh:
        for name, values, unit in [("time", 1e3 * T, "ms"), ("DE", DE_DEG, "deg"),
                                   ("AOA", ALPHA_DEG, "deg"), ("nz", n_z, "g")]:
            fh[f"rec/{name}"] = values
            fh[f"rec/{name}"].attrs["units"] = unit
    options = dict(inputs=["elevator"], trim={"n_z": 1.0}, input_delays={"elevator": 0.04},
                   initial_state=[0.0, 0.1])
    from_csv = read_flight_data(csv, {"time [ms]": "time", "DE [deg]": "elevator",
                                      "AOA [deg]": "alpha", "nz [g]": "n_z"}, **options)
    from_h5 = read_flight_data(h5, {"rec/time": "time", "rec/DE": "elevator", "rec/AOA": "alpha",
                                    "rec/nz": "n_z"}, **options)
    assert from_h5.to_dict() == from_csv.to_dict()
    np.testing.assert_allclose(from_h5.outputs["n_z"], n_z - 1.0, rtol=0, atol=1e-15)
    np.testing.assert_allclose(from_h5.time, T, rtol=1e-15)  # ms by the attribute


def _flat(tmp_path, **extra):
    """A flat file of t, de, aoa (units attribute "deg") and `extra` datasets (or callables)."""
    h5py = _h5py()
    path = tmp_path / "run.h5"
    with h5py.File(path, "w") as fh:
        fh["t"], fh["de"], fh["aoa"] = T, DE_DEG, ALPHA_DEG
        fh["aoa"].attrs["units"] = "deg"
        for name, value in extra.items():
            if callable(value):
                value(fh, name)
            else:
                fh[name] = value
    return path


FLAT = {"t": "time", "de": "elevator", "aoa": "alpha"}


def test_units_argument_confirms_the_attribute_or_is_refused(tmp_path):
    path = _flat(tmp_path)
    data = read_flight_data(path, FLAT, inputs=["elevator"], units={"aoa": "deg"})
    np.testing.assert_allclose(data.outputs["alpha"], ALPHA_DEG * DEG, rtol=1e-15)
    with pytest.raises(ValueError, match=r"dataset 'aoa' of run\.h5, whose units attribute says "
                                         r"'deg': units\['aoa'\] = 'rad' contradicts"):
        read_flight_data(path, FLAT, inputs=["elevator"], units={"aoa": "rad"})


def test_attribute_of_the_wrong_dimension_is_refused_naming_the_dataset(tmp_path):
    path = _flat(tmp_path)
    with pytest.raises(ValueError, match=r"dataset 'aoa' of run\.h5, whose units attribute says "
                                         r"'deg': column 'aoa': .*a unit of angle, not of "
                                         r"angular rate .*\{'aoa': unit\}"):
        read_flight_data(path, {"t": "time", "de": "elevator", "aoa": "q"}, inputs=["elevator"])


def test_attribute_settles_an_ambiguous_name_and_must_agree_with_a_clear_one(tmp_path):
    def with_unit(unit):
        def write(fh, name):
            fh[name] = np.sin(T)
            fh[name].attrs["units"] = unit
        return write
    path = _flat(tmp_path, Q_DEG=with_unit("deg/s"), q_deg_s=with_unit("rad/s"))
    # "Q_DEG" on a rate: deg or deg/s? The attribute says deg/s
    data = read_flight_data(path, {**FLAT, "Q_DEG": "q"}, inputs=["elevator"])
    np.testing.assert_allclose(data.outputs["q"], np.sin(T) * DEG, rtol=1e-15)
    with pytest.raises(ValueError, match=r"dataset 'q_deg_s' of run\.h5: its units attribute "
                                         r"says 'rad/s', its name 'deg/s'"):
        read_flight_data(path, {**FLAT, "q_deg_s": "q"}, inputs=["elevator"])


def test_time_attribute_in_a_word_of_no_time_unit_needs_units(tmp_path):
    def epoch(fh, name):
        fh[name] = 1.7e9 + T
        fh[name].attrs["units"] = "seconds since 1970-01-01"
    path = _flat(tmp_path, stamp=epoch)
    columns = {"stamp": "time", "de": "elevator", "aoa": "alpha"}
    with pytest.raises(ValueError, match=r"dataset 'stamp' of run\.h5, whose units attribute "
                                         r"says 'seconds since 1970-01-01': time column 'stamp'"):
        read_flight_data(path, columns, inputs=["elevator"])
    data = read_flight_data(path, columns, inputs=["elevator"], units={"stamp": "s"})
    np.testing.assert_array_equal(data.time, 1.7e9 + T)


def test_a_unit_in_brackets_and_one_of_no_known_dimension(tmp_path):
    def with_unit(unit, values):
        def write(fh, name):
            fh[name] = values
            fh[name].attrs["units"] = unit
        return write
    path = _flat(tmp_path, az=with_unit("ft/(s^2)", np.cos(T)), flap=with_unit("percent", T))
    data = read_flight_data(path, {**FLAT, "az": "a_z", "flap": "flap"}, inputs=["elevator"])
    np.testing.assert_allclose(data.outputs["a_z"], np.cos(T) * FT, rtol=1e-15)
    np.testing.assert_array_equal(data.outputs["flap"], T)  # a signal of the user's units


def test_datasets_not_named_are_not_read(tmp_path):
    # beside the signals: a dataset declaring 10^12 samples it never stored, a
    # compound table and a dangling link; none is read, so none is refused
    h5py = _h5py()

    def huge(fh, name):
        fh.create_dataset(name, shape=(10**12,), dtype="f8")
    path = _flat(tmp_path, huge=huge, table=np.zeros(3, dtype=[("a", "f8"), ("b", "i4")]),
                 dangling=h5py.SoftLink("/nowhere"))
    data = read_flight_data(path, FLAT, inputs=["elevator"])
    np.testing.assert_allclose(data.outputs["alpha"], ALPHA_DEG * DEG, rtol=1e-15)


def test_missing_dataset_names_file_and_lists_datasets(nested):
    with pytest.raises(ValueError, match=r"run\.h5 has no dataset 'alpha'; its datasets are "
                                         r"\['/flight/run1/air/alpha', '/flight/run1/air/alt', "
                                         r"'/flight/run1/controls/de', '/flight/run1/t', "
                                         r"'/flight/run2/t', '/notes'\] \(a dataset 'alpha' is "
                                         r"at \['/flight/run1/air/alpha'\]\)"):
        read_flight_data(nested, {**COLUMNS, "/flight/run1/air/alpha": "x", "alpha": "alpha"},
                         inputs=["elevator"])


def test_group_is_refused_naming_what_it_holds(nested):
    with pytest.raises(ValueError, match=r"'flight/run1/air' of run\.h5 is a group, not a "
                                         r"dataset; it holds \['alpha', 'alt'\]"):
        read_flight_data(nested, {"/flight/run1/t": "time", "flight/run1/controls/de": "elevator",
                                  "flight/run1/air": "alpha"}, inputs=["elevator"])
    with pytest.raises(ValueError, match=r"'/' of run\.h5 is a group, not a dataset; it holds "
                                         r"\['flight', 'notes'\]"):
        read_flight_data(nested, {"/flight/run1/t": "time", "flight/run1/controls/de": "elevator",
                                  "/": "alpha"}, inputs=["elevator"])


def _enum(fh, name):
    h5py = _h5py()
    fh.create_dataset(name, data=np.zeros(50, "u1"),
                      dtype=h5py.enum_dtype({"OFF": 0, "ON": 1}, basetype="u1"))


def _array_of_3(fh, name):  # 50 elements of an HDF5 array type (h5py would make it 50 x 3)
    h5py = _h5py()
    h5py.h5d.create(fh.id, name.encode(), h5py.h5t.array_create(h5py.h5t.IEEE_F64LE, (3,)),
                    h5py.h5s.create_simple((50,)))


@pytest.mark.parametrize("bad, what", [
    (np.array([b"abc"] * 50), r"must hold real numbers \(integers or floats\); it holds strings"),
    (np.ones(50) + 1j, r"it holds complex numbers \(complex128\)"),
    (np.ones(50, dtype=bool), r"it holds bools"),
    (_enum, r"it holds an enumeration of \['OFF', 'ON'\]"),
    (np.zeros(50, dtype=[("a", "f8"), ("b", "i4")]),
     r"it holds a compound type of fields \['a', 'b'\]"),
    (_array_of_3, r"it holds arrays of \(3,\) per element"),
    (lambda fh, name: fh.create_dataset(name, (50,), dtype=_h5py().vlen_dtype(np.float64)),
     r"it holds variable-length sequences"),
    (np.ones((50, 2)), r"must be a vector \(N, N x 1 or 1 x N\); it is 50 x 2"),
    (np.ones((50, 1, 1)), r"must be a vector .*; it is 50 x 1 x 1"),
    (1.0, r"must be a vector of samples; it is a scalar"),
    ("empty", r"must be a vector of samples; it is empty \(a null dataspace\)"),
    (np.ones(49), r"has 49 samples; 't' has 50"),
])
def test_dataset_that_is_no_signal_is_refused_naming_it(tmp_path, bad, what):
    h5py = _h5py()
    bad = h5py.Empty("f8") if isinstance(bad, str) else bad
    path = _flat(tmp_path, alt=bad)
    with pytest.raises(ValueError, match=r"dataset 'alt' of run\.h5 (?:.*)" + what):
        read_flight_data(path, {**FLAT, "alt": "h"}, inputs=["elevator"])


def test_links_to_nowhere_are_refused_and_links_to_datasets_followed(tmp_path):
    h5py = _h5py()
    other = tmp_path / "other.h5"
    with h5py.File(other, "w") as fh:
        fh["alt"] = H_FT
    path = _flat(tmp_path, soft=h5py.SoftLink("/aoa"), lost=h5py.SoftLink("/gone"),
                 ext=h5py.ExternalLink(str(other), "/alt"),
                 ext_lost=h5py.ExternalLink(str(tmp_path / "missing.h5"), "/alt"))
    data = read_flight_data(path, {**FLAT, "soft": "alpha2", "ext": "h"}, inputs=["elevator"])
    np.testing.assert_allclose(data.outputs["alpha2"], ALPHA_DEG * DEG, rtol=1e-15)
    np.testing.assert_array_equal(data.outputs["h"], H_FT)
    with pytest.raises(ValueError, match=r"dataset 'lost' of run\.h5 is a soft link to '/gone', "
                                         r"which is not in the file"):
        read_flight_data(path, {**FLAT, "lost": "h"}, inputs=["elevator"])
    with pytest.raises(ValueError, match=r"dataset 'ext_lost' of run\.h5 is an external link to "
                                         r"'/alt' in the file '.*missing\.h5', which cannot be "
                                         r"opened"):
        read_flight_data(path, {**FLAT, "ext_lost": "h"}, inputs=["elevator"])


def test_huge_declared_shape_is_refused_without_allocating_it(tmp_path):
    # every dataset declares 10^11 float64 samples (800 GB) and stores none:
    # read, it would raise MemoryError or be HDF5's fill value; refused from
    # its metadata, the reader's peak allocation stays under 1 MiB
    h5py = _h5py()
    path = tmp_path / "huge.h5"
    with h5py.File(path, "w") as fh:
        for name in ("t", "de", "aoa"):
            fh.create_dataset(name, shape=(10**11,), dtype="f8")
    tracemalloc.start()
    try:
        with pytest.raises(ValueError, match=r"dataset 't' of huge\.h5 declares 100000000000 "
                                             r"samples but the file stores 0 of its "
                                             r"800000000000 bytes"):
            read_flight_data(path, FLAT, inputs=["elevator"])
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 2**20


def test_chunked_dataset_written_in_part_is_refused(tmp_path):
    # 2 of its 5 chunks written: the other 30 samples would read as zeros
    def part(fh, name):
        dset = fh.create_dataset(name, shape=(50,), dtype="f8", chunks=(10,), compression="gzip")
        dset[:20] = H_FT[:20]
    path = _flat(tmp_path, alt=part)
    with pytest.raises(ValueError, match=r"dataset 'alt' of run\.h5 declares 50 samples but the "
                                         r"file stores 2 of its 5 chunks"):
        read_flight_data(path, {**FLAT, "alt": "h"}, inputs=["elevator"])


@pytest.mark.parametrize("old_h5py", [False, True])
def test_empty_datasets_are_refused_as_too_short_a_record(tmp_path, monkeypatch, old_h5py):
    # datasets of shape (0,) are vectors of no samples: not read (h5py before 3.14, which the
    # hdf5 extra allows, raised ZeroDivisionError in read_direct of a 0 in the shape: h5py
    # issue 870, fixed by its pull request 2577; `old_h5py` puts that back)
    h5py = _h5py()
    if old_h5py:
        read_direct = h5py.Dataset.read_direct

        def zero_division(self, dest, *args, **kwargs):
            if 0 in self.shape:
                raise ZeroDivisionError("integer division or modulo by zero")
            return read_direct(self, dest, *args, **kwargs)
        monkeypatch.setattr(h5py.Dataset, "read_direct", zero_division)
    path = tmp_path / "run.h5"
    with h5py.File(path, "w") as fh:
        for name in FLAT:
            fh.create_dataset(name, shape=(0,), dtype="f8")
    with pytest.raises(ValueError, match=r"^run\.h5 has 0 samples; a manoeuvre needs at least "
                                         r"3$"):
        read_flight_data(path, FLAT, inputs=["elevator"])


def test_compressed_chunked_dataset_fully_written_is_read(tmp_path):
    def packed(fh, name):
        fh.create_dataset(name, data=H_FT, chunks=(7,), compression="gzip", shuffle=True)
    path = _flat(tmp_path, alt=packed)
    data = read_flight_data(path, {**FLAT, "alt": "h"}, inputs=["elevator"])
    np.testing.assert_array_equal(data.outputs["h"], H_FT)


def test_virtual_and_external_storage_are_refused(tmp_path):
    h5py = _h5py()
    raw = tmp_path / "raw.bin"
    H_FT.tofile(raw)

    def external(fh, name):
        fh.create_dataset(name, shape=(50,), dtype="<f8", external=[(str(raw), 0, 400)])

    def virtual(fh, name):
        layout = h5py.VirtualLayout(shape=(50,), dtype="f8")
        layout[:] = h5py.VirtualSource(".", "t", shape=(50,))
        fh.create_virtual_dataset(name, layout)
    path = _flat(tmp_path, ext=external, virt=virtual)
    with pytest.raises(ValueError, match=r"dataset 'ext' of run\.h5 is stored in external raw "
                                         r"files: its samples are not in the file"):
        read_flight_data(path, {**FLAT, "ext": "h"}, inputs=["elevator"])
    with pytest.raises(ValueError, match=r"dataset 'virt' of run\.h5 is a virtual dataset"):
        read_flight_data(path, {**FLAT, "virt": "h"}, inputs=["elevator"])


@pytest.mark.parametrize("attrs, what", [
    ({"units": 3.0}, r"the 'units' attribute of dataset 'alt' of run\.h5 must be one string"),
    ({"units": np.array([b"ft", b"m"])}, r"'units' attribute .* must be one string .* \(2,\)"),
    ({"units": "ft", "unit": "m"}, r"dataset 'alt' of run\.h5 declares two units: "
                                   r"units='ft', unit='m'"),
    ({"units": np.bytes_(b"\xff\xfe")}, r"'units' attribute of dataset 'alt' of run\.h5 is not "
                                        r"UTF-8 text"),
])
def test_units_attribute_that_is_no_unit_text_is_refused(tmp_path, attrs, what):
    def alt(fh, name):
        fh[name] = H_FT
        fh[name].attrs.update(attrs)
    path = _flat(tmp_path, alt=alt)
    with pytest.raises(ValueError, match=what):
        read_flight_data(path, {**FLAT, "alt": "h"}, inputs=["elevator"])


def test_units_attribute_empty_declares_nothing_and_equal_pair_is_one(tmp_path):
    def alt(fh, name):
        fh[name] = H_FT
        fh[name].attrs.update({"units": "", "unit": " "})

    def de(fh, name):
        fh[name] = DE_DEG
        fh[name].attrs.update({"units": "deg", "unit": b"deg"})
    path = _flat(tmp_path, alt=alt, de2=de)
    data = read_flight_data(path, {"t": "time", "de2": "elevator", "aoa": "alpha", "alt": "h"},
                            inputs=["elevator"])
    np.testing.assert_array_equal(data.outputs["h"], H_FT)
    np.testing.assert_allclose(data.inputs["elevator"], DE_DEG * DEG, rtol=1e-15)


def test_text_file_named_h5_and_text_options_are_refused(tmp_path):
    _h5py()
    fake = tmp_path / "fake.h5"
    fake.write_text("t,de\n0,1\n")
    with pytest.raises(ValueError, match=r"path '.*fake\.h5' cannot be read as an HDF5 file"):
        read_flight_data(fake, FLAT, inputs=["elevator"])
    path = _flat(tmp_path)
    with pytest.raises(ValueError, match=r"run\.h5 is an HDF5 file: its columns are its "
                                         r"datasets, by name; delimiter and header=False"):
        read_flight_data(path, FLAT, inputs=["elevator"], header=False)
    with pytest.raises(TypeError, match=r"columns of an HDF5 file must be keyed by dataset path "
                                        r"\(str\); got 0"):
        read_flight_data(path, {0: "time", "de": "elevator", "aoa": "alpha"},
                         inputs=["elevator"])


def test_without_h5py_the_error_names_the_file_and_the_extra(tmp_path, monkeypatch):
    # h5py hidden: importing it fails as if it were not installed
    monkeypatch.setitem(sys.modules, "h5py", None)
    path = tmp_path / "run.h5"
    path.write_bytes(b"\x89HDF\r\n\x1a\n")
    with pytest.raises(ImportError, match=r"run\.h5 is an HDF5 file: reading it this needs h5py: "
                                          r"pip install 'unsteady_ss\[hdf5\]'"):
        read_flight_data(path, FLAT, inputs=["elevator"])


def _mat73(path, variables):
    """A MATLAB v7.3 file: HDF5 after a 512-byte user block holding MATLAB's header."""
    h5py = _h5py()
    with h5py.File(path, "w", userblock_size=512) as fh:
        for name, write in variables.items():
            write(fh, name)
            fh[name].attrs["MATLAB_class"] = b"double"
    with open(path, "r+b") as fh:  # version 0x0200 at byte 124: v7.3
        fh.write(b"MATLAB 7.3 MAT-file".ljust(116, b" ") + b"\0" * 8 + b"\x00\x02IM")


def _row(values):
    def write(fh, name):
        fh[name] = np.asarray(values)[None, :]  # MATLAB writes a column vector transposed
    return write


MAT_COLUMNS = {"t": "time", "de": "elevator", "aoa": "alpha", "alt": "h"}


def test_mat_v73_variable_declaring_more_than_stored_is_refused_unallocated(tmp_path):
    # the MAT reader's v7.3 path checks storage as the HDF5 reader does
    path = tmp_path / "big.mat"
    _mat73(path, {"t": _row(T), "de": _row(DE_DEG), "aoa": _row(ALPHA_DEG),
                  "alt": lambda fh, name: fh.create_dataset(name, shape=(1, 10**11), dtype="f8")})
    tracemalloc.start()
    try:
        # (refused by the MAT reader's expansion limit, before the storage check)
        with pytest.raises(ValueError, match=r"big\.mat.*'alt' declares 100000000000 elements "
                                             r"in 0 stored bytes"):
            read_flight_data(path, MAT_COLUMNS, inputs=["elevator"])
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 2**20


@pytest.mark.parametrize("write, what", [
    (lambda fh, name: fh.create_dataset(name, data=np.zeros(50, [("real", "f8"),
                                                                 ("imag", "f8")])[None, :]),
     r"it holds MATLAB class double, complex"),
    (lambda fh, name: (fh.create_dataset(name, data=np.array([0, 0], "u8")),
                       fh[name].attrs.create("MATLAB_empty", 1, dtype="u1")),
     r"it holds MATLAB class double, an empty array"),
])
def test_mat_v73_complex_and_empty_variables_are_refused_by_name(tmp_path, write, what):
    # MATLAB's layout: a complex double is a compound (real, imag); an empty
    # array holds its dimensions, flagged MATLAB_empty
    path = tmp_path / "run.mat"
    _mat73(path, {"t": _row(T), "de": _row(DE_DEG), "aoa": _row(ALPHA_DEG), "alt": write})
    with pytest.raises(ValueError, match=r"variable 'alt' of run\.mat must be a real numeric "
                                         r"vector; " + what):
        read_flight_data(path, MAT_COLUMNS, inputs=["elevator"])


def test_mat_v73_variable_written_in_part_is_a_damaged_file(tmp_path):
    # the HDF5 reader's storage check (2 of 5 chunks written) as a damaged MAT file
    def part(fh, name):
        fh.create_dataset(name, shape=(1, 50), dtype="f8", chunks=(1, 10))[0, :20] = H_FT[:20]
    path = tmp_path / "run.mat"
    _mat73(path, {"t": _row(T), "de": _row(DE_DEG), "aoa": _row(ALPHA_DEG), "alt": part})
    with pytest.raises(ValueError, match=r"run\.mat' is a damaged MAT file: dataset 'alt' of "
                                         r"run\.mat declares 50 samples but the file stores 2 "
                                         r"of its 5 chunks"):
        read_flight_data(path, MAT_COLUMNS, inputs=["elevator"])


def test_named_datatype_is_refused_as_no_dataset(tmp_path):
    path = _flat(tmp_path, alt=np.dtype("f8"))  # a committed (named) datatype, not a dataset
    with pytest.raises(ValueError, match=r"^'alt' of run\.h5 is a Datatype, not a dataset$"):
        read_flight_data(path, {**FLAT, "alt": "h"}, inputs=["elevator"])


def test_damaged_compressed_chunk_is_refused_naming_the_dataset(tmp_path):
    h5py = _h5py()
    path = _flat(tmp_path, alt=lambda fh, name: fh.create_dataset(
        name, data=H_FT, chunks=(50,), compression="gzip"))
    with h5py.File(path, "r") as fh:  # where the file holds the one chunk's deflated bytes
        chunk = fh["alt"].id.get_chunk_info(0)
    with open(path, "r+b") as fh:  # damage them: inflate fails, as on a corrupted disk
        fh.seek(chunk.byte_offset)
        fh.write(b"\xff" * chunk.size)
    with pytest.raises(ValueError, match=r"^dataset 'alt' of run\.h5 cannot be read: .* "
                                         r"\(damaged, or compressed by a filter h5py lacks\?\)$"):
        read_flight_data(path, {**FLAT, "alt": "h"}, inputs=["elevator"])


def test_an_object_whose_header_is_damaged_is_refused_naming_the_dataset(tmp_path):
    # a hard link to an object h5py cannot open: its header overwritten, as on a bad disk
    h5py = _h5py()
    path = _flat(tmp_path, alt=H_FT)
    with h5py.File(path, "r") as fh:  # where the file holds the dataset's object header
        address = h5py.h5o.get_info(fh["alt"].id).addr
    with open(path, "r+b") as fh:
        fh.seek(address)
        fh.write(b"\xff" * 8)
    with pytest.raises(ValueError, match=r"^dataset 'alt' of run\.h5 is an object that cannot be "
                                         r"opened \(.*\)$"):
        read_flight_data(path, {**FLAT, "alt": "h"}, inputs=["elevator"])
    data = read_flight_data(path, FLAT, inputs=["elevator"])  # the others are read
    np.testing.assert_array_equal(data.time, T)


def test_a_long_listing_names_the_first_datasets_and_counts_the_others(tmp_path):
    # LISTED_DATASETS (30) names, sorted, then how many more: 3 + 32 datasets in all
    path = _flat(tmp_path, **{f"s{k:02d}": T for k in range(32)})
    every = sorted(["/t", "/de", "/aoa"] + [f"/s{k:02d}" for k in range(32)])
    listed = re.escape(f"its datasets are {every[:30]} and 5 more")
    with pytest.raises(ValueError, match=rf"run\.h5 has no dataset 'alt'; {listed}$"):
        read_flight_data(path, {**FLAT, "alt": "h"}, inputs=["elevator"])
    with _h5py().File(path, "a") as fh:
        for k in range(32):
            fh.move(f"s{k:02d}", f"g/s{k:02d}")
    members = re.escape(str([f"s{k:02d}" for k in range(30)]) + " and 2 more")
    with pytest.raises(ValueError, match=rf"'g' of run\.h5 is a group, not a dataset; it holds "
                                         rf"{members}$"):
        read_flight_data(path, {**FLAT, "g": "h"}, inputs=["elevator"])
