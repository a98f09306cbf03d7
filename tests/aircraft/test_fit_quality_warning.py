"""fit_aerodynamics warns when a fit misses the exact indicial function.

Reference for the errors: the exact Eq. 13 downwash
(:meth:`WingTailGeometry.downwash`, the paper's closed form) against the
fitted Eq. 16 model on a grid of its own, more than one half-chord from the
pole, computed here rather than taken from ``constants_fit_errors``.
"""

import warnings

import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.aircraft._longitudinal import FIT_WARNING_ERROR


def _downwash_error(fits, geometry, s_max):
    """Max |Eq. 16 fit - Eq. 13| / final value on a grid of its own, over 1 half-chord off the pole."""
    s = np.linspace(0.0, s_max, 7001)
    s = s[np.abs(s - geometry.singularity_location) > 1.0]
    model = fits.constants.downwash_model(geometry.tail_arm, geometry.x0)  # Eq. 16, normalised
    exact = geometry.downwash()  # Eq. 13, normalised
    return float(np.max(np.abs(model(s) - exact(s))))


def test_the_navion_fits_warn_nothing():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        us.fit_aerodynamics(us.navion())


@pytest.mark.parametrize("change", [{"wing_span": 3.0}, {"tail_arm": 40.0}])
def test_a_geometry_the_one_lag_downwash_cannot_follow_warns_on_every_call(change):
    # a 3 m span or a 40 m tail arm: the downwash's one-lag form (Eq. 16) is
    # some 30 % off the exact Eq. 13
    ac = us.navion().replace(**change)
    with pytest.warns(us.FitQualityWarning, match=r"downwash \(Eq. 16 against Eq. 13\) by 0\.[23]"):
        fits = us.fit_aerodynamics(ac)
    with pytest.warns(us.FitQualityWarning):  # the kept fits warn too
        us.fit_aerodynamics(ac)
    assert issubclass(us.FitQualityWarning, UserWarning)
    geometry = ac.airframe.wing_tail_geometry()
    independent = _downwash_error(fits, geometry, 30.0)
    assert independent > FIT_WARNING_ERROR  # the warning is not a false alarm
