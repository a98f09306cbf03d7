"""Inputs of the aircraft layer that once gave a plausible wrong answer.

Each test fails on the code before its fix: a valid input now gets the
correct answer (checked against an independent reference named in the
test) and a bad one a ValueError/TypeError naming the argument.
"""

import control
import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.aero._indicial import SingularIndicial
from unsteady_ss.aircraft import plausible
from unsteady_ss.lti._exponential import ExponentialModel

COMPLETE = us.navion("complete")


def _steady_kernels():
    """Indicial functions at their final values: the Duhamel reference is quasi-steady."""
    ones = lambda x: np.ones_like(x)  # noqa: E731
    return {"wing": ones, "tail": ones, "downwash": SingularIndicial(ones, 3.614, 0.0)}


@pytest.mark.parametrize("thrust_speed_exponent", [0.0, -1.0])
def test_duhamel_integration_has_the_complete_equations_trim_terms(thrust_speed_exponent):
    # integrate_longitudinal dropped lift_coefficient, drag_coefficient and
    # thrust_speed_exponent: for the complete Navion its u was 11 % off the
    # model's. Reference: the quasi-steady longitudinal_model (a second coding
    # of the complete equations, itself checked against Nelson's (1998, Ch. 4)
    # state matrix in test_complete_dynamics.py); with steady kernels the
    # Duhamel integration is that model exactly.
    ac = COMPLETE.replace(thrust_speed_exponent=thrust_speed_exponent)
    t = np.linspace(0.0, 6.0, 1201)
    pulse = np.where((t > 0) & (t <= 0.2), np.radians(2.0), 0.0)
    sim = us.integrate_longitudinal(ac, t, pulse, kernels=_steady_kernels())
    ref = control.forced_response(us.longitudinal_model(ac, "quasisteady"), t, pulse)
    for i, name in enumerate(("u", "alpha", "q", "theta")):
        peak = np.max(np.abs(ref.outputs[i]))
        assert np.max(np.abs(sim.states[name] - ref.outputs[i])) <= 1e-8 * peak, name


def test_duhamel_integration_agrees_with_the_unsteady_complete_model():
    # The same check for the unsteady model, with the model's own fitted
    # kernels in the Duhamel integrals (as test_longitudinal.py does for the
    # paper's Navion): only the Ei-term model and the time discretisation
    # remain (measured 0.09 % on q; before the fix u was 11 % off).
    fits = us.fit_aerodynamics(COMPLETE)
    c = fits.constants
    kernels = {"wing": fits.wing, "tail": ExponentialModel(1.0, [c.a], [c.b]),
               "downwash": c.downwash_model(COMPLETE.airframe.wing_tail_geometry().tail_arm)}
    t = np.linspace(0.0, 4.0, 2001)
    pulse = np.where((t > 0) & (t <= 0.1), np.radians(1.0), 0.0)
    sim = us.integrate_longitudinal(COMPLETE, t, pulse, kernels=kernels)
    ref = control.forced_response(us.longitudinal_model(COMPLETE, fits=fits), t, pulse)
    for i, name in enumerate(("u", "alpha", "q", "theta")):
        peak = np.max(np.abs(ref.outputs[i]))
        assert np.max(np.abs(sim.states[name] - ref.outputs[i])) < 0.002 * peak, name


NAVION = us.navion()
QUASI = us.longitudinal_model(NAVION, "quasisteady")


def test_modes_table_refuses_a_discrete_time_model():
    # The eigenvalues of a discrete model's A are e^{lambda T}, not rates: they
    # were classified as modes (a "short period" of damping -0.999).
    discrete = control.c2d(QUASI, 0.01)
    with pytest.raises(ValueError, match="sys must be continuous-time"):
        us.modes_table(discrete, airspeed=NAVION.condition.airspeed, chord=NAVION.airframe.wing_chord)
    unsteady = us.longitudinal_model(NAVION, "unsteady")
    with pytest.raises(ValueError, match="reference must be continuous-time"):
        us.modes_table(unsteady, airspeed=NAVION.condition.airspeed, chord=NAVION.airframe.wing_chord,
                       reference=discrete)


def test_modes_table_refuses_an_airspeed_other_than_the_models():
    # An airspeed in ft/s (240 for 73.15 m/s) scaled the eigenvectors wrongly
    # without a word; the model records the airspeed it was built at.
    with pytest.raises(ValueError, match="airspeed = 240.0 m/s is not the airspeed"):
        us.modes_table(QUASI, airspeed=240.0, chord=NAVION.airframe.wing_chord)
    other = us.longitudinal_model(NAVION.replace(airspeed=60.0), "quasisteady")
    unsteady = us.longitudinal_model(NAVION, "unsteady")
    with pytest.raises(ValueError, match="not the airspeed the model was built at"):
        us.modes_table(unsteady, airspeed=NAVION.condition.airspeed, chord=NAVION.airframe.wing_chord,
                       reference=other)
    # The recorded one passes, and a hand-made model (no record) too.
    names = [m.name for m in us.modes_table(QUASI, airspeed=NAVION.condition.airspeed,
                                            chord=NAVION.airframe.wing_chord)]
    assert names.count("short period") == 1
    bare = control.ss(QUASI.A, QUASI.B, QUASI.C, QUASI.D, states=list(QUASI.state_labels))
    assert len(us.modes_table(bare, airspeed=NAVION.condition.airspeed, chord=NAVION.airframe.wing_chord)) == 3


def test_a_field_given_two_sources_is_refused():
    # A dict of the pairs kept only the last: source("mass") said "b" and "a"
    # was lost without a word.
    with pytest.raises(ValueError,
                       match=r"sources \(fields of \w+\) names \['mass'\] more than once"):
        NAVION.replace(sources=(("mass", "a"), ("cm_q", "c"), ("mass", "b")))
    assert NAVION.replace(sources={"mass": "a"}).source("mass") == "a"


def _navion_text(old, new):
    text = us.NAVION_FILE.read_text(encoding="utf-8")
    assert old in text
    return text.replace(old, new)


@pytest.mark.parametrize("unit", ['["lb"]', "1", "{ name = \"lb\" }"])
def test_a_unit_that_is_not_text_is_named(tmp_path, unit):
    # A list as the unit raised "TypeError: unhashable type: 'list'", naming no key.
    path = tmp_path / "unit.toml"
    path.write_text(_navion_text('value = 2750.0, unit = "lb"', f"value = 2750.0, unit = {unit}"),
                    encoding="utf-8")
    with pytest.raises(ValueError, match=r"mass: unit must be one of 'kg'"):
        us.read_aircraft(path)


def test_a_utf8_file_with_a_byte_order_mark_reads(tmp_path):
    # Notepad's UTF-8 begins with a BOM; it was "not valid TOML: Invalid
    # statement (at line 1, column 1)". The same aircraft as without it.
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + us.NAVION_FILE.read_bytes())
    back = us.read_aircraft(path)
    assert back == NAVION
    assert dict(back.sources) == dict(NAVION.sources)


def test_builder_refuses_fits_of_another_geometry_at_once():
    # The fits were kept, values(["a", ...]) gave the other geometry's lag
    # constants as this model's, and only each build failed.
    other = us.fit_aerodynamics(NAVION.replace(tail_arm=6.0))
    for aerodynamics in ("unsteady", "quasisteady"):
        with pytest.raises(ValueError, match="fits were made for another wing-tail geometry"):
            us.LongitudinalModel(NAVION, aerodynamics, fits=other)


@pytest.mark.parametrize("params", [{"mass": COMPLETE.airframe.mass * 1.1},
                                    {"mass": COMPLETE.airframe.mass * 0.97},
                                    {"density": 1.1}, {"airspeed": 50.0},
                                    {"wing_area": COMPLETE.airframe.wing_area * 1.08}])
def test_builder_keeps_the_trim_lift_with_mass_density_airspeed(params):
    # lift_coefficient stayed at the aircraft's 0.41 when the estimator moved
    # the mass, density, airspeed or wing area: within 5 % of m g/(q S) the
    # model was linearised about untrimmed flight (its -2 C_L0 u/U term wrong
    # by the change), beyond it the build failed naming lift_coefficient,
    # which the caller never gave. Closed form: with C_L0 = r m g/(q S) the
    # alpha' row's u entry, (rho U S/2m)(C_zu - 2 C_L0)/U with C_zu = 0 for
    # the complete Navion (Nelson 1998, App. B), is -2 r g/U^2 whatever the
    # mass, density and wing area; r = 0.41 / (m g/(q S)) of the aircraft.
    assert COMPLETE.longitudinal.cz_u == 0.0
    ratio = COMPLETE.longitudinal.lift_coefficient / COMPLETE.trim_lift_coefficient
    sys = us.LongitudinalModel(COMPLETE, "quasisteady").builder(list(params))(params)
    airspeed = params.get("airspeed", COMPLETE.condition.airspeed)
    expected = -2.0 * ratio * COMPLETE.condition.gravity / airspeed**2
    assert sys.A[1, 0] == pytest.approx(expected, rel=1e-12)
    # Beyond any aircraft's trim lift, the parameters that led there are named.
    with pytest.raises(ValueError, match=r"\{'airspeed': 10.0\} give the trim lift"):
        us.LongitudinalModel(COMPLETE, "quasisteady").builder(["airspeed"])({"airspeed": 10.0})
    with pytest.raises(ValueError, match=r"\{'airspeed': 10.0\} give the trim lift"):
        COMPLETE.replace(airspeed=10.0)  # the same rule for the aircraft itself
    # An aircraft without the trim terms is left as it is.
    assert us.LongitudinalModel(NAVION, "quasisteady").builder(["mass"])(
        {"mass": NAVION.airframe.mass * 1.3}).A[1, 0] == 0.0


def test_plausible_names_an_unknown_key():
    # plausible(1.0, "speed") raised KeyError('speed').
    with pytest.raises(ValueError, match="key must be one of 'mass'.*got 'speed'"):
        plausible(1.0, "speed")
    assert plausible(70, "airspeed") == 70.0


@pytest.mark.parametrize("kwargs, error, match", [
    ({"gust": "False"}, TypeError, "gust must be True or False"),
    ({"gust": 0}, TypeError, "gust must be True or False"),
    ({"aerodynamics": (True, True, True)}, ValueError, "aerodynamics must be an Aerodynamics"),
    ({"aerodynamics": "False"}, ValueError, "aerodynamics must be an Aerodynamics"),
])
def test_gust_options_that_are_not_booleans_are_refused(kwargs, error, match):
    # quasi="False" is truthy: add_gust built the quasi-steady gust blocks
    # without a word; three switches raised "not enough values to unpack". The
    # variant is one checked value now, and the gust switch is checked at the face.
    options = {"aerodynamics": "unsteady", "gust": True} | kwargs
    with pytest.raises(error, match=match):
        us.longitudinal_model(NAVION, options["aerodynamics"], gust=options["gust"])


@pytest.mark.parametrize("key, scale", [("wing", NAVION.longitudinal.wing_lift_slope),
                                        ("tail", NAVION.longitudinal.tail_lift_slope),
                                        ("downwash", NAVION.longitudinal.downwash_gradient)])
def test_duhamel_kernels_must_be_normalised(key, scale):
    # A kernel scaled by its lift slope or downwash gradient (the docstring
    # asks for each to tend to 1) gave a plausible, wrong simulation.
    kernels = _steady_kernels()
    if key == "downwash":
        kernels[key] = SingularIndicial(lambda x: scale * np.ones_like(x), 3.614, 0.0)
    else:
        kernels[key] = lambda x: scale * np.ones_like(x)
    t = np.linspace(0.0, 1.0, 101)
    with pytest.raises(ValueError, match=rf"kernels\['{key}'\] must be a normalised"):
        us.integrate_longitudinal(NAVION, t, np.full(101, 0.01), kernels=kernels)


def test_duhamel_kernel_tabulated_over_the_record_only_is_accepted():
    # A kernel tabulated over the record (scipy's interp1d raises beyond its
    # table) was refused by scipy's "above the interpolation range" error
    # from the check at 1e6 half-chords, though the integration never goes
    # there. Reference: the same simulation with the exact Eq. 12 kernel it
    # tabulates (densely: linear interpolation error below 1e-6).
    from scipy.interpolate import interp1d
    geo = NAVION.airframe.wing_tail_geometry()
    t = np.linspace(0.0, 1.0, 101)
    pulse = np.where((t > 0) & (t <= 0.1), np.radians(1.0), 0.0)
    s_end = float(us.reduced_time(t[-1], NAVION.condition.airspeed, NAVION.airframe.wing_chord))
    grid = np.linspace(0.0, 1.01 * s_end, 20001)
    exact = us.integrate_longitudinal(NAVION, t, pulse)
    kernels = {"wing": interp1d(grid, us.wing_lift_indicial(grid, geo.aspect_ratio, geo.x0)),
               "tail": lambda x: us.tail_lift_indicial(x, geo.tail_aspect_ratio,
                                                       geo.chord_ratio, geo.x0,
                                                       geo.wake_speed_ratio),
               "downwash": us.tail_downwash_kernel(geo.aspect_ratio, geo.tail_arm, geo.x0)}
    tabulated = us.integrate_longitudinal(NAVION, t, pulse, kernels=kernels)
    scale = np.max(np.abs(exact.states["alpha"]))
    assert np.max(np.abs(tabulated.states["alpha"] - exact.states["alpha"])) < 1e-4 * scale
    # the same table scaled by the lift slope is still refused, at the record's end
    kernels["wing"] = interp1d(grid, NAVION.longitudinal.wing_lift_slope
                               * us.wing_lift_indicial(grid, geo.aspect_ratio, geo.x0))
    with pytest.raises(ValueError, match=r"kernels\['wing'\] must be a normalised.*record's end"):
        us.integrate_longitudinal(NAVION, t, pulse, kernels=kernels)
