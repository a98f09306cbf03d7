"""Tests of the aircraft description, its TOML files and the ISA density.

References: unit conversions by hand (exact definitions of the foot, pound
and slug), the US Standard Atmosphere 1976 table (5000 ft: 0.0020482
slug/ft^3, 1.0555 kg/m^3), and the paper's Table 1 values as comparisons.
"""

import numpy as np
import pytest

from pathlib import Path

from unsteady_ss import Aircraft, isa_density, navion, read_aircraft, write_aircraft
from unsteady_ss.aircraft import FIELD_PARTS

#: Today's Navion file in the flat format 1 (the package's files are format 2 now): the
#: error tests edit its lines, and format 1 must still be read.
NAVION_FILE = Path(__file__).with_name("data") / "navion_format1.toml"

FT = 0.3048
LB = 0.45359237
SLUG = LB * 9.80665 / FT  # 1 lbf / (1 ft/s^2)


def test_isa_density_against_standard_atmosphere_table():
    assert isa_density(0.0) == pytest.approx(1.225, rel=1e-12)
    assert isa_density(5000 * FT) == pytest.approx(1.0555, abs=5e-4)  # USSA 1976 table
    assert isa_density(5000 * FT) / (SLUG / FT**3) == pytest.approx(0.0020482, abs=1e-6)
    assert isa_density(11000.0) == pytest.approx(0.36392, abs=5e-5)
    with pytest.raises(ValueError, match=r"altitude must be in \[-500, 47000\] m"):
        isa_density(50000.0)  # above the stratopause, the top of the range


def test_navion_values_and_units():
    ac = navion()
    assert ac.airframe.mass == pytest.approx(2750 * LB, rel=1e-12)
    assert ac.airframe.pitch_inertia == pytest.approx(3000 * SLUG * FT**2, rel=1e-9)
    assert ac.airframe.wing_area == pytest.approx(184 * FT**2, rel=1e-12)
    assert ac.condition.airspeed == pytest.approx(240 * FT, rel=1e-12)
    assert ac.condition.density == pytest.approx(isa_density(5000 * FT), rel=1e-12)
    # The paper's Table 1 "true" values (comparisons, kept in the data file)
    assert (ac.longitudinal.tail_lift_slope, ac.longitudinal.cm_q, ac.longitudinal.cz_delta_e, ac.longitudinal.cm_delta_e) == (3.88, -18.10, -0.51, -1.42)
    assert ac.airframe.wing_aspect_ratio == pytest.approx(33.4**2 / 184)
    assert ac.airframe.tail_span == pytest.approx(np.sqrt(4 * 43) * FT)
    assert ac.trim_lift_coefficient == pytest.approx(0.2534, abs=5e-4)
    geo = ac.airframe.wing_tail_geometry()
    assert geo.tail_arm == pytest.approx(16 / (5.7 / 2))
    assert geo.chord_ratio == pytest.approx(5.7 / (43 / np.sqrt(4 * 43)))


def test_navion_every_value_has_a_source():
    ac = navion()
    for key in FIELD_PARTS:
        if key in ("name", "cx_u", "cz_u", "cm_u", "cm_alpha", "cz_q", "x0",
                   "wake_speed_ratio", "gravity", "density", "lift_coefficient",
                   "drag_coefficient", "thrust_speed_exponent"):
            continue
        assert ac.source(key), f"{key} has no source"
    assert "Table 1" in ac.source("cm_q")


def test_navion_complete_every_value_has_a_source():
    ac = navion("complete")
    for key in FIELD_PARTS:
        if key in ("name", "x0", "wake_speed_ratio", "gravity", "density"):
            continue
        assert ac.source(key), f"{key} has no source"
    assert "App. B" in ac.source("drag_coefficient")


def test_toml_round_trip(tmp_path, navion_aircraft):
    ac = navion_aircraft.replace(cm_alpha=-0.2, cx_u=-0.05)
    path = tmp_path / "a.toml"
    write_aircraft(ac, path)
    back = read_aircraft(path)
    assert back == ac
    assert back.source("cm_q") == ac.source("cm_q")
    assert not list(tmp_path.glob(".*.tmp"))


def _write(tmp_path, text):
    path = tmp_path / "x.toml"
    path.write_text(NAVION_FILE.read_text() + text)
    return path


@pytest.mark.parametrize(
    ("extra", "error", "match"),
    [("wingspan = 3.0\n", ValueError, r"unknown keys \['wingspan'\]"),
     ('density = { value = 1.0, unit = "g/cm^3" }\n', ValueError, r"density: unit must be one of .*got 'g/cm\^3'"),
     ('cz_q = { value = 1.0, units = "-" }\n', ValueError, r"unknown keys \['units'\] in \[cz_q\]; allowed are value, unit, source"),
     ('cz_q = "large"\n', TypeError, r"cz_q must be a real number"),
     ("cz_q = [1, 2]\n", TypeError, r"cz_q must be a real number")],
)
def test_toml_errors_name_the_key(tmp_path, extra, error, match):
    with pytest.raises(error, match=match):
        read_aircraft(_write(tmp_path, extra))


def test_toml_missing_key_and_bad_syntax(tmp_path):
    text = "\n".join(line for line in NAVION_FILE.read_text().splitlines()
                     if not line.startswith("cm_q"))
    path = tmp_path / "m.toml"
    path.write_text(text)
    with pytest.raises(ValueError, match=r"missing keys \['cm_q'\]"):
        read_aircraft(path)
    path.write_text("name = \n")
    with pytest.raises(ValueError, match="not valid TOML"):
        read_aircraft(path)


def test_toml_values_in_other_units(tmp_path):
    lines = NAVION_FILE.read_text().replace(
        'airspeed = { value = 240.0, unit = "ft/s"', 'airspeed = { value = 142.1959, unit = "kt"')
    lines = lines.replace('cz_delta_e = { value = -0.51, unit = "1/rad"',
                          'cz_delta_e = { value = -0.0089012, unit = "1/deg"')
    path = tmp_path / "u.toml"
    path.write_text(lines)
    ac = read_aircraft(path)
    assert ac.condition.airspeed == pytest.approx(240 * FT, rel=1e-5)
    assert ac.longitudinal.cz_delta_e == pytest.approx(-0.51, rel=1e-4)


@pytest.mark.parametrize(
    ("change", "error", "match"),
    [({"mass": -1.0}, ValueError, r"mass must be in \[0.1, 2e\+06\] kg .*; got -1.0"),
     ({"wing_area": np.nan}, ValueError, r"wing_area must be finite"),
     ({"airspeed": 0.0}, ValueError, r"airspeed must be in \[0.5, 1000\] m/s"),
     ({"tail_arm": 1.0}, ValueError, r"tail_arm must be > \(1 \+ x0\) c/2"),
     ({"tail_area": 20.0}, ValueError, r"tail_area must be < wing_area"),
     ({"downwash_gradient": 1.2}, ValueError, r"downwash_gradient must be in \[0, 1\)"),
     ({"cm_q": np.inf}, ValueError, r"cm_q must be finite"),
     ({"cm_q": "x"}, TypeError, r"cm_q must be a real number"),
     ({"name": ""}, TypeError, r"name must be a nonempty string"),
     ({"sources": 1}, TypeError, r"sources must be \(field, text\) pairs")],
)
def test_aircraft_validation_names_the_field(navion_aircraft, change, error, match):
    with pytest.raises(error, match=match):
        navion_aircraft.replace(**change)


def test_part_sources_name_their_own_fields(navion_aircraft):
    with pytest.raises(ValueError,
                       match=r"sources \(fields of Airframe\) must be one of .*; got 'nonsense'"):
        navion_aircraft.airframe.replace(sources=(("nonsense", "x"),))
    with pytest.raises(ValueError,
                       match=r"sources \(fields of Airframe\) must be one of 'mass', .*; "
                             r"got 'cm_q'"):
        navion_aircraft.airframe.replace(sources=(("cm_q", "x"),))


def test_aircraft_at_altitude(navion_aircraft):
    ac = navion_aircraft.at_altitude(1524.0, navion_aircraft.condition.airspeed)
    assert ac.condition.density == pytest.approx(isa_density(1524.0)) and ac.condition.altitude == 1524.0
    assert isinstance(ac, Aircraft) and ac.airframe is navion_aircraft.airframe


def test_toml_needs_units_and_consistent_density(tmp_path):
    text = NAVION_FILE.read_text().replace(
        'airspeed = { value = 240.0, unit = "ft/s", source = "WQ Sec. VI trim condition" }',
        "airspeed = 240.0")
    path = tmp_path / "bare.toml"
    path.write_text(text)
    with pytest.raises(ValueError, match="airspeed: a dimensional value needs its unit"):
        read_aircraft(path)
    path.write_text(NAVION_FILE.read_text() + 'density = { value = 1.225, unit = "kg/m^3" }\n')
    with pytest.raises(ValueError, match="disagrees with the standard atmosphere"):
        read_aircraft(path)


def _guide_totals_file(tmp_path, replace=None):
    """examples/my_aircraft.toml with its [longitudinal] table replaced by the guide's
    [longitudinal_totals] example (docs/guide/aircraft-models.md)."""
    import re

    root = Path(__file__).resolve().parents[2]
    base = (root / "examples" / "my_aircraft.toml").read_text(encoding="utf-8")
    guide = (root / "docs" / "guide" / "aircraft-models.md").read_text(encoding="utf-8")
    block = re.search(r"```toml\n(\[longitudinal_totals\].*?)```", guide, re.S).group(1)
    i = base.index("[longitudinal]")
    j = base.find("\n[", i + 1)
    text = base[:i] + block + ("" if j < 0 else base[j:])
    for old, new in (replace or {}).items():
        text = text.replace(old, new)
    path = tmp_path / "totals.toml"
    path.write_text(text, encoding="utf-8")
    return path


def test_the_guides_totals_table_reads_and_a_rate_derivative_per_rad_is_explained(tmp_path):
    # the guide's example is a file the reader takes: the totals split (T3), cm_q as given
    ac = read_aircraft(_guide_totals_file(tmp_path))
    assert ac.longitudinal.cm_q == -12.4
    assert "split from totals (T3)" in ac.longitudinal.source("wing_lift_slope")
    # Regression (a gust-loads engineer's review): cm_q "per rad" got only "unit must be
    # one of '-'"; the message says why, and what to write
    with pytest.raises(ValueError, match=r"cm_q: unit must be '-' \(a pure number\); got "
                                         r"'1/rad': a rate or alpha-dot derivative is per "
                                         r"q c/\(2U\).*give the value bare \(cm_q = -12\.4\)"):
        read_aircraft(_guide_totals_file(tmp_path, {
            "cm_q = -12.4 ": 'cm_q = { value = -12.4, unit = "1/rad" } '}))
    # a pure number that is no rate derivative gets the plain refusal (a reviewer's finding)
    with pytest.raises(ValueError, match=r"lift_coefficient: unit must be one of '-'; got "
                                         r"'1/rad'"):
        read_aircraft(_guide_totals_file(tmp_path, {
            "lift_coefficient = 0.31": 'lift_coefficient = { value = 0.31, unit = "1/rad" }'}))
