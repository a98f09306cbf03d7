"""Each default and tolerance is defined once (unsteady_ss._defaults) and used as such.

The checks read the defaults that the public functions actually carry and
the behaviour at the uniform-spacing tolerance, so a value typed again in a
signature or a check fails here.
"""

import inspect

import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss import _defaults


def _default(function, name):
    return inspect.signature(function).parameters[name].default


@pytest.mark.parametrize("function, band, rtol", [
    (us.fit_ei_term, "band", "rtol"),
    (us.plunge_tail_lift_model, "band", "ei_rtol"),
    (us.fit_aerodynamics, "band", "ei_rtol"),
])
def test_ei_band_and_tolerance_defaults_are_the_shared_ones(function, band, rtol):
    assert _default(function, band) is _defaults.EI_BAND
    assert _default(function, rtol) is _defaults.EI_RTOL


@pytest.mark.parametrize("function, name, value", [
    (us.wing_lift_indicial, "x0", "SHED_VORTEX_X0"),
    (us.tail_downwash_indicial, "x0", "SHED_VORTEX_X0"),
    (us.tail_downwash_kernel, "x0", "SHED_VORTEX_X0"),
    (us.tail_downwash_singularity, "x0", "SHED_VORTEX_X0"),
    (us.tail_lift_indicial, "x0", "SHED_VORTEX_X0"),
    (us.tail_lift_indicial, "wake_speed_ratio", "WAKE_SPEED_RATIO"),
    (us.WingTailGeometry, "x0", "SHED_VORTEX_X0"),
    (us.WingTailGeometry, "wake_speed_ratio", "WAKE_SPEED_RATIO"),
    (us.Airframe, "x0", "SHED_VORTEX_X0"),
    (us.Airframe, "wake_speed_ratio", "WAKE_SPEED_RATIO"),
    (us.fit_wing_tail_constants, "s_max", "FIT_WINDOW"),
    (us.fit_wing_tail_constants, "exclude_halfwidth", "EXCLUDE_HALFWIDTH"),
    (us.constants_fit_errors, "s_max", "FIT_WINDOW"),
    (us.constants_fit_errors, "exclude_halfwidth", "EXCLUDE_HALFWIDTH"),
    (us.fit_aerodynamics, "wing_terms", "WING_TERMS"),
    (us.delay_tail_lift_model, "pade_order", "PADE_ORDER"),
    (us.fit_ei_term, "n_samples", "EI_SAMPLES"),
])
def test_geometry_and_fit_defaults_are_the_shared_ones(function, name, value):
    # `is`, not ==: a default typed again as the same number is a second
    # definition (floats and ints built by separate literals are distinct objects)
    assert _default(function, name) is getattr(_defaults, value)


def _jittered(n, dt, jitter):
    t = dt * np.arange(n)
    t[n // 2] += jitter * dt  # one sample moved by `jitter` of the spacing
    return t


def test_uniform_spacing_means_the_same_everywhere():
    # Just inside the tolerance every user treats the grid as uniform; well
    # outside it every user that needs uniform samples refuses it.
    tol = _defaults.UNIFORM_SPACING_RTOL
    n, dt = 41, 0.025
    inside, outside = _jittered(n, dt, 0.4 * tol), _jittered(n, dt, 100 * tol)
    zeros = np.zeros(n)
    us.FlightData(inside, {"elevator": zeros}, {"q": zeros})
    with pytest.raises(ValueError, match="uniformly spaced"):
        us.FlightData(outside, {"elevator": zeros}, {"q": zeros})
    ac = us.navion()
    us.integrate_longitudinal(ac, inside, zeros, max_iterations=1)
    with pytest.raises(ValueError, match="uniformly spaced"):
        us.integrate_longitudinal(ac, outside, zeros, max_iterations=1)
