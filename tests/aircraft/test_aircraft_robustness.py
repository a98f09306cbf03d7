"""Property-based robustness tests of the aircraft layer (hypothesis).

Bad input must raise ValueError or TypeError naming the argument (the bad
scalars are the shared ``bad_scalar`` fixture, tests/conftest.py); the
longitudinal models of random valid aircraft must be real and stable apart
from the two integrators, with the DC gains of their closed forms (final
values of the indicial functions), independent of the realisations.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import unsteady_ss as us


def test_isa_density_rejects_bad_altitude_naming_it(bad_scalar):
    value, error, match = bad_scalar
    with pytest.raises(error) as info:
        us.isa_density(value)
    text = str(info.value)
    assert "altitude" in text, text
    assert match in text


aircraft_changes = st.fixed_dictionaries({
    "wing_span": st.floats(8.0, 14.0),
    "tail_area": st.floats(2.5, 5.0),
    "tail_arm": st.floats(3.5, 7.0),
    "airspeed": st.floats(40.0, 90.0),
    "downwash_gradient": st.floats(0.2, 0.6),
    "cm_q": st.floats(-25.0, -5.0),
})


@settings(max_examples=6)
@given(changes=aircraft_changes)
def test_longitudinal_model_over_random_aircraft_is_stable_with_documented_dc_gains(
        navion_aircraft, changes):
    ac = navion_aircraft.replace(**changes)
    quasi = us.longitudinal_model(ac, "quasisteady")
    unsteady = us.longitudinal_model(ac, "unsteady")
    for sys in (quasi, unsteady):
        assert np.isrealobj(sys.A)
        poles = sys.poles()
        zero = np.abs(poles) < 1e-8
        assert zero.sum() == 2 and np.all(poles[~zero].real < 0)
    # equal alpha and q DC gains (the unsteady functions' final values are
    # the quasi-steady coefficients)
    low = 1e-9j
    for name in ("alpha", "q"):
        i = quasi.output_labels.index(name)
        assert complex(np.asarray(unsteady(low))[i, 0]) == pytest.approx(
            complex(np.asarray(quasi(low))[i, 0]), rel=1e-6)
    # documented DC gains of the aerodynamic outputs per unit alpha, from
    # Eq. 23 at final values: eps = d eps/d alpha * alpha
    i_a, i_e = quasi.output_labels.index("alpha"), quasi.output_labels.index("eps")
    g = np.asarray(unsteady(low))
    assert complex(g[i_e, 0] / g[i_a, 0]) == pytest.approx(ac.longitudinal.downwash_gradient, rel=1e-6)
