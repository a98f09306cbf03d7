"""Inputs of the aircraft layer that once gave a plausible wrong answer.

Each test fails on the code before its fix: a valid input now gets the
correct answer (checked against an independent reference named in the
test) and a bad one a ValueError/TypeError naming the argument.
"""

import control
import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.aero.indicial import SingularIndicial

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
