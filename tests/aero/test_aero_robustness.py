"""Property-based robustness tests of the aero layer (hypothesis).

Bad input of every kind must raise ValueError or TypeError naming the
argument; the state-space models over random valid geometries must be real
and stable with their documented DC gains, checked against their closed
forms (final values of the indicial functions), independent of the
realisations. The bad scalars are the shared ``bad_scalar`` fixture
(tests/conftest.py).
"""

import control
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import unsteady_ss as us

BAD_ARRAYS = [
    ([0.0, np.nan], ValueError, "finite"),
    ([0.0, np.inf], ValueError, "finite"),
    ([-1.0, 2.0], ValueError, ">= 0"),
    ("abc", TypeError, "real numbers"),
    ([None, 1.0], TypeError, "real numbers"),
    ([[1.0, 2.0], [3.0]], TypeError, "array of real numbers"),
    ([1 + 2j], TypeError, "real numbers"),
]

SCALAR_CALLS = {
    "wing_lift_indicial.aspect_ratio": lambda v: us.wing_lift_indicial([0.0, 1.0], v),
    "wing_lift_indicial.x0": lambda v: us.wing_lift_indicial([0.0, 1.0], 6.0, x0=v),
    "tail_downwash_indicial.tail_arm": lambda v: us.tail_downwash_indicial([0.0], 6.0, v),
    "tail_lift_indicial.chord_ratio": lambda v: us.tail_lift_indicial([0.0], 3.0, v),
    "half_chord_rate.airspeed": lambda v: us.half_chord_rate(v, 1.0),
    "ei_term.delay": lambda v: us.ei_term([0.1j], v),
}
ARRAY_CALLS = {
    "wagner": lambda s: us.wagner(s),
    "wing_lift_indicial": lambda s: us.wing_lift_indicial(s, 6.0),
    "tail_downwash_indicial": lambda s: us.tail_downwash_indicial(s, 6.0, 7.29),
    "tail_lift_indicial": lambda s: us.tail_lift_indicial(s, 3.0, 2.0),
    "JONES_WAGNER": lambda s: us.JONES_WAGNER(s),
    "reduced_time": lambda s: us.reduced_time(s, 70.0, 1.7),
}


@pytest.mark.parametrize("call", list(SCALAR_CALLS), ids=list(SCALAR_CALLS))
def test_aero_functions_reject_bad_scalars_naming_the_argument(call, bad_scalar):
    value, error, match = bad_scalar
    name = call.split(".")[-1]
    with pytest.raises(error) as info:
        SCALAR_CALLS[call](value)
    text = str(info.value)
    assert name in text, text
    assert match in text


# a negative time is a valid input of reduced_time (it is not a duration) and of wagner
# (0 before the step, as kussner before the gust)
BAD_ARRAY_CASES = [(call, *case) for call in ARRAY_CALLS for case in BAD_ARRAYS
                   if not (call in ("reduced_time", "wagner") and case[2] == ">= 0")]


@pytest.mark.parametrize(("call", "value", "error", "match"), BAD_ARRAY_CASES,
                         ids=[f"{c[0]}-{c[1]!r}" for c in BAD_ARRAY_CASES])
def test_aero_functions_reject_bad_time_arrays_naming_the_argument(call, value, error, match):
    with pytest.raises(error, match=match) as info:
        ARRAY_CALLS[call](value)
    assert str(info.value).startswith(("s ", "t ")), str(info.value)


@pytest.mark.parametrize("call", list(ARRAY_CALLS), ids=list(ARRAY_CALLS))
def test_aero_functions_give_empty_results_for_empty_times(call):
    assert ARRAY_CALLS[call](np.array([])).shape == (0,)


@given(st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=1, max_size=20))
def test_wing_lift_indicial_never_returns_silent_nan(values):
    s = np.array(values)
    try:
        out = us.wing_lift_indicial(s, 6.0)
    except ValueError as exc:
        assert "s must be" in str(exc)
        return
    assert np.all(np.isfinite(out))


@given(st.lists(st.floats(min_value=-1e6, max_value=1e6), min_size=0, max_size=30))
def test_duhamel_validates_sampled_data(values):
    s = np.array(values)
    try:
        out = us.duhamel(us.wagner, s, np.ones_like(s))
        assert np.all(np.isfinite(out)) and np.allclose(out, us.wagner(s - s[0]))
    except (ValueError, TypeError) as exc:
        assert any(word in str(exc) for word in ("s ", "time", "samples", "span", "values"))


geometries = st.builds(
    us.WingTailGeometry,
    aspect_ratio=st.floats(2.0, 12.0),
    tail_aspect_ratio=st.floats(2.0, 6.0),
    chord_ratio=st.floats(1.0, 3.0),
    tail_arm=st.floats(4.0, 14.0),
)


@settings(max_examples=8)
@given(geometries, st.floats(2.5, 5.0), st.floats(0.1, 0.7))
def test_plunge_tail_lift_model_over_random_geometries_is_real_stable_with_dc_gain(geo, slope,
                                                                                   grad):
    cfg = us.WingTailConfiguration.from_geometry(geo, slope, grad)
    sys = us.plunge_tail_lift_model(cfg, time_base="half_chords")
    assert np.isrealobj(sys.A) and np.all(sys.poles().real < 0)
    # documented DC gains: C_La,t (1 - d eps/d alpha) and d eps/d alpha
    assert control.dcgain(sys).ravel() == pytest.approx([slope * (1 - grad), grad], rel=1e-9)
