"""TOML files: every value with its unit, clear errors, files that always read back."""

import errno
import math

import numpy as np
import pytest
import tomli_w
from hypothesis import given, settings
from hypothesis import strategies as st

import unsteady_ss as us
from unsteady_ss import _files
from unsteady_ss.aircraft import PLAUSIBLE_RANGES
from unsteady_ss.aircraft._aircraft import LATERAL_FIELD_PARTS


def _write(tmp_path, text, name="a.toml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_a_table_entry_without_its_unit_is_refused(tmp_path):
    # Regression: mass = { value = 2750.0 } (meant in lb) was read as kg.
    text = us.NAVION_FILE.read_text(encoding="utf-8").replace(
        'mass = { value = 2750.0, unit = "lb",', 'mass = { value = 2750.0,')
    with pytest.raises(ValueError, match=r"a\.toml: mass: a dimensional value needs its unit.*'lb'"):
        us.read_aircraft(_write(tmp_path, text))


def test_a_file_that_is_not_utf8_names_the_file(tmp_path):
    path = tmp_path / "latin1.toml"
    path.write_bytes('name = "Flugzeug für Tests"\n'.encode("latin-1"))
    with pytest.raises(ValueError, match=r"latin1\.toml': not UTF-8 text"):
        us.read_aircraft(path)


def test_an_empty_file_lists_every_missing_key(tmp_path):
    with pytest.raises(ValueError, match=r"missing keys \['name', 'mass'.*'density or altitude'\]"):
        us.read_aircraft(_write(tmp_path, ""))


def test_another_format_version_is_refused(tmp_path):
    text = us.NAVION_FILE.read_text(encoding="utf-8").replace("format = 2", "format = 99")
    with pytest.raises(ValueError, match=r"format must be one of \[1, 2\] .*got 99"):
        us.read_aircraft(_write(tmp_path, text))


@pytest.mark.parametrize("key, value, match", [
    ("mass", 1e300, r"mass must be in \[0.1, 2e\+06\] kg"),
    ("airspeed", 1e5, r"airspeed must be in \[0.5, 1000\] m/s"),
    ("wing_lift_slope", 0.0, r"wing_lift_slope must be in \(0, 9.42478\] 1/rad"),
    ("density", 50.0, r"density must be in \[0.001, 2.5\] kg/m\^3"),
    ("cm_q", -1e6, r"cm_q must be in \[-1000, 1000\]"),
])
def test_values_no_aircraft_can_have_are_refused_with_the_range(key, value, match):
    with pytest.raises(ValueError, match=match):
        us.navion().replace(**{key: value})


def test_the_navion_is_plausible_everywhere():
    ac = us.navion()
    lateral = us.navion("complete")  # the lateral fields: the complete Navion has them
    for key, (low, high) in PLAUSIBLE_RANGES.items():
        value = (lateral if key in LATERAL_FIELD_PARTS else ac).value(key)
        assert low <= value <= high


def test_the_name_can_carry_a_source(tmp_path):
    # Regression: a source given for the name was dropped by write_aircraft.
    ac = us.navion().replace(sources=us.navion().sources + (("name", "Ryan Navion A"),))
    path = tmp_path / "named.toml"
    us.write_aircraft(ac, path)
    assert us.read_aircraft(path).source("name") == "Ryan Navion A"


text_anything = st.text(alphabet=st.characters(blacklist_categories=("Cs",)), min_size=1,
                        max_size=40).filter(lambda t: t.strip())


@settings(max_examples=60)
@given(name=text_anything, source=st.text(alphabet=st.characters(blacklist_categories=("Cs",)),
                                          max_size=60),
       scale=st.floats(0.5, 2.0), cm_q=st.floats(-1e3, 1e3))
def test_write_then_read_gives_back_every_field_and_source(tmp_path_factory, name, source, scale,
                                                           cm_q):
    # Regression: a name or source with a newline or a control character made
    # write_aircraft write a file that read_aircraft could not read.
    base = us.navion()
    sources = tuple((k, source) for k, _ in base.sources[:3]) + (("name", source),)
    ac = base.replace(name=name, mass=base.airframe.mass * scale, cm_q=cm_q,
                      sources=tuple(s for s in sources if s[1]))
    path = tmp_path_factory.mktemp("rt") / "ac.toml"
    us.write_aircraft(ac, path)
    back = us.read_aircraft(path)
    assert back == ac  # every compared field, exactly (floats written with repr)
    assert back.name == name
    assert dict(back.sources) == dict(ac.sources)
    assert math.isclose(back.airframe.mass, ac.airframe.mass, rel_tol=0.0)


def test_write_is_atomic_when_the_folder_is_missing(tmp_path):
    with pytest.raises(ValueError, match="path .* cannot be written"):
        us.write_aircraft(us.navion(), tmp_path / "missing" / "a.toml")
    with pytest.raises(ValueError, match="is a folder"):
        us.write_aircraft(us.navion(), tmp_path)
    with pytest.raises(ValueError, match="cannot be read"):
        us.read_aircraft(tmp_path / "missing.toml")
    assert not list(tmp_path.iterdir())


def test_a_folder_the_system_refuses_is_named_and_the_old_file_kept(tmp_path, monkeypatch):
    # The OS error of a folder that cannot be written (mkstemp raises what a
    # read-only folder gives; as root no folder is read-only, so it is raised
    # here) becomes one ValueError naming the path and the system's reason.
    path = tmp_path / "a.toml"
    path.write_text("old", encoding="utf-8")

    def refuse(*args, **kwargs):
        raise PermissionError(errno.EACCES, "Permission denied", str(tmp_path))

    monkeypatch.setattr(_files.tempfile, "mkstemp", refuse)
    with pytest.raises(ValueError, match=r"path '.*a\.toml' cannot be written: Permission denied"):
        us.write_aircraft(us.navion(), path)
    assert path.read_text(encoding="utf-8") == "old"


def test_a_document_that_does_not_read_back_is_not_written(tmp_path, monkeypatch):
    # tomli_w's guarantee, checked before the file is replaced: a writer that
    # loses a line (here the last) leaves the old file as it was.
    path = tmp_path / "a.toml"
    path.write_text("old", encoding="utf-8")
    dumps = tomli_w.dumps
    monkeypatch.setattr(tomli_w, "dumps", lambda document: dumps(document).rsplit("\n", 2)[0])
    with pytest.raises(RuntimeError, match="did not reproduce the aircraft; not written"):
        us.write_aircraft(us.navion(), path)
    assert path.read_text(encoding="utf-8") == "old"


def test_write_refuses_what_is_not_an_aircraft(tmp_path):
    with pytest.raises(TypeError, match="aircraft must be an Aircraft"):
        us.write_aircraft({"name": "x"}, tmp_path / "a.toml")
    assert np.isfinite(us.navion().airframe.mass)


def test_an_aircraft_with_density_and_altitude_apart_is_refused(tmp_path):
    # Regression (review): replace(altitude=3000) kept the 5000 ft density, and
    # write_aircraft then wrote a file that read_aircraft refused.
    with pytest.raises(ValueError, match="disagrees with the standard atmosphere"):
        us.navion().replace(altitude=3000.0)
    moved = us.navion().at_altitude(3000.0, us.navion().condition.airspeed)
    path = tmp_path / "moved.toml"
    us.write_aircraft(moved, path)
    assert us.read_aircraft(path) == moved


@pytest.mark.parametrize("changes, error, match", [
    ({"name": "x\ud800"}, ValueError, "name must be text that UTF-8 can encode"),
    ({"sources": (("cm_q", "y\udfff"),)}, ValueError, r"sources\['cm_q'\] must be text"),
    ({"sources": 5}, TypeError, "sources must be"),
    ({"sources": "cm_q"}, TypeError, "sources must be"),
])
def test_text_that_no_file_can_hold_is_refused(changes, error, match):
    # Regression (review): a lone surrogate made write_aircraft raise
    # UnicodeEncodeError; sources=5 raised "'int' object is not iterable".
    with pytest.raises(error, match=match):
        us.navion().replace(**changes)


def test_a_source_of_an_unknown_field_is_an_error_not_an_empty_text():
    with pytest.raises(ValueError, match="key must be a field of Aircraft"):
        us.navion().source("cmq")
    assert us.navion().source("cm_q").startswith("WQ Table 1")


@pytest.mark.parametrize("text", ["a = " + "[" * 100_000 + "]" * 100_000,
                                  "a = " + "{b=" * 5000 + "1" + "}" * 5000])
def test_a_file_nested_too_deeply_is_refused_naming_it(tmp_path, text):
    # Regression (fuzz of hostile files): tomllib recurses into nested arrays and
    # inline tables, so such a file raised a bare RecursionError naming nothing.
    path = tmp_path / "plane.toml"
    path.write_text(text)
    with pytest.raises(ValueError, match="nested too deeply") as info:
        us.read_aircraft(path)
    assert str(path) in str(info.value)
