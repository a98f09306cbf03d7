"""Switches must be booleans and options one of their choices (no silent wrong model)."""

import numpy as np
import pytest

import unsteady_ss as us

AC = us.navion()


@pytest.mark.parametrize("value", ["False", "no", 2, 0.0, "true"])
@pytest.mark.parametrize("flag", ["wing", "tail", "downwash", "downwash_pole", "alpha_dot"])
def test_aerodynamics_switches_must_be_booleans(flag, value):
    # Regression: unsteady_wing="False" built the unsteady wing.
    with pytest.raises(TypeError, match=f"{flag} must be True or False"):
        us.Aerodynamics(**{flag: value})


@pytest.mark.parametrize("switches, match", [
    ({"downwash": False, "downwash_pole": True}, "downwash_pole=True needs the unsteady"),
    ({"alpha_dot": True}, "alpha_dot=True needs downwash=False"),
])
def test_aerodynamics_refuses_switches_that_contradict_each_other(switches, match):
    # Regression (review): "quasisteady" with unsteady_wing=True was silently ignored; a
    # variant is now one value, and a combination that means nothing is refused.
    with pytest.raises(ValueError, match=match):
        us.Aerodynamics(**switches)


@pytest.mark.parametrize("flag", ["unsteady_wing", "unsteady_tail", "unsteady_downwash",
                                  "downwash_pole", "wing_terms"])
def test_longitudinal_model_takes_no_loose_switches_or_fit_options(flag):
    # the variant is an Aerodynamics value and fit options go to fit_aerodynamics: a
    # keyword of the former faces is refused, never silently ignored
    with pytest.raises(TypeError, match=flag):
        us.longitudinal_model(AC, "quasisteady", **{flag: True})


def test_fit_options_go_to_fit_aerodynamics(navion_fits):
    three = us.fit_aerodynamics(AC, wing_terms=3)
    assert us.longitudinal_model(AC, "unsteady", fits=three).nstates == 15
    assert us.longitudinal_model(AC, "unsteady", fits=navion_fits).nstates == 14


def test_numpy_booleans_are_booleans():
    a = us.longitudinal_model(AC, us.Aerodynamics(wing=np.False_))
    b = us.longitudinal_model(AC, us.Aerodynamics(wing=False))
    assert a.state_labels == b.state_labels
    assert us.Aerodynamics(wing=np.False_) == us.Aerodynamics(wing=False)


def test_every_quasisteady_combination_is_the_preset():
    # the unsteady model with every element at its final value is the quasi-steady model
    off = us.Aerodynamics(wing=False, tail=False, downwash=False)
    assert off is not us.Aerodynamics.QUASISTEADY and off == us.Aerodynamics.QUASISTEADY
    assert off.name == "quasisteady" and off.is_quasisteady


@pytest.mark.parametrize("value", ["unsteady ", "unstedy", "Unsteady", None, 1])
def test_aerodynamics_must_be_one_of_the_choices(value):
    with pytest.raises(ValueError, match="aerodynamics must be an Aerodynamics or one of "
                                         "'unsteady', 'quasisteady'"):
        us.longitudinal_model(AC, value)


@pytest.mark.parametrize("call", [
    lambda: us.delay_tail_lift([0.1], tail_lag="no"),
    lambda: us.delay_tail_lift_model(time_base="half_chords", tail_lag=1),
    lambda: us.plunge_tail_lift_model(time_base="half_chords", report="yes"),
])
def test_plunge_switches_must_be_booleans(call):
    with pytest.raises(TypeError, match="must be True or False"):
        call()


@pytest.mark.parametrize("call, error, match", [
    (lambda: us.frequency_response_data(None, "q", "elevator", [1.0]), TypeError,
     "sys must be a LongitudinalModel or a control.StateSpace"),
    (lambda: us.impulse_response_data(us.longitudinal_model(AC, "quasisteady"), "q", "elevator",
                                      [0.0, 0.1, 0.3]), ValueError, "uniformly spaced"),
    (lambda: us.modes_table(us.longitudinal_model(AC, "unsteady"), airspeed=70.0, chord=1.7,
                            reference="x"), TypeError,
     "reference must be a LongitudinalModel or a control.StateSpace"),
])
def test_analysis_names_the_wrong_argument(call, error, match):
    with pytest.raises(error, match=match):
        call()
