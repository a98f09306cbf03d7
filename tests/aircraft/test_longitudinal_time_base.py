"""The longitudinal models say they run in seconds; modes_table refuses half-chord models."""

import pytest

import unsteady_ss as us


@pytest.mark.parametrize("aerodynamics", ["quasisteady", "quasisteady_alpha_dot"])
@pytest.mark.parametrize("gust", [False, True])
def test_longitudinal_model_is_marked_in_seconds(aerodynamics, gust):
    ac = us.navion()
    sys = us.longitudinal_model(ac, aerodynamics, gust=gust, outputs=["q", "n_z"])
    assert us.time_base_of(sys) == us.TimeBase.seconds(ac.condition.airspeed, ac.airframe.wing_chord)
    assert us.time_base_of(sys) == ac.time_base


def test_modes_table_refuses_a_half_chord_model():
    ac = us.navion()
    half = us.JONES_WAGNER.to_statespace(time_base="half_chords")
    assert us.time_base_of(half) == us.HALF_CHORDS
    with pytest.raises(ValueError, match="sys runs in half-chord time"):
        us.modes_table(half, airspeed=ac.condition.airspeed, chord=ac.airframe.wing_chord)
    with pytest.raises(ValueError, match="reference runs in half-chord time"):
        us.modes_table(us.longitudinal_model(ac, "quasisteady"), airspeed=ac.condition.airspeed,
                       chord=ac.airframe.wing_chord, reference=half)
