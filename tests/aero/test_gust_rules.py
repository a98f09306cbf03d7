"""One quadrature-rule builder for both branch-cut sums of the gust module (review finding).

Küssner's function (G5, G6) and the gust's effective angle (G10) subtract the
closed-form ``x^(-3/2)`` tail from their densities on the same fixed rule;
``_branch_cut_rule(density, tail_coefficient)`` builds both.
"""

import numpy as np
import pytest

from unsteady_ss._quadrature import geometric_gauss_rule
from unsteady_ss._threads import single_blas_thread
from unsteady_ss.aero import _gust as gust

S = np.concatenate([np.geomspace(1e-12, 1e6, 400), np.linspace(0.01, 50.0, 300)])


def _rule_as_written_before(density, tail_coefficient):
    # the two copies the builder replaced: weights x (density - c h) on the geometric
    # Gauss-Legendre rule of (G6), panels [x, 4x] of 16 nodes from 1e-14 to 1e10
    x, weights = geometric_gauss_rule(1e-14, 1e10, 4.0, 16)
    return x, weights * (density(x) - tail_coefficient * gust._tail_density(x))


@pytest.mark.parametrize("function, density, coefficient", [
    (gust.kussner, gust._branch_cut_density, 1.0 / (np.pi * np.sqrt(2.0 * np.pi))),
    (gust.gust_effective_angle, gust._angle_density, 2.0 / (np.pi * np.sqrt(2.0 * np.pi))),
])
def test_both_sums_are_bit_for_bit_those_of_their_former_rules(function, density, coefficient):
    # c_inf = 1 / (pi sqrt(2 pi)) of (G5) and 2 c_inf of (G10), the module docstring
    rule = _rule_as_written_before(density, coefficient)
    built = gust._branch_cut_rule(density, coefficient)
    assert np.array_equal(built[0], rule[0]) and np.array_equal(built[1], rule[1])
    assert not built[1].flags.writeable  # the cached arrays cannot be changed by a caller
    expected = single_blas_thread(gust._branch_cut_sum)(S, rule, coefficient)
    assert np.array_equal(function(S), expected)


def test_kussner_and_the_effective_angle_share_the_one_builder(monkeypatch):
    calls = []
    builder = gust._branch_cut_rule

    def spy(density, tail_coefficient):
        calls.append((density, tail_coefficient))
        return builder(density, tail_coefficient)

    monkeypatch.setattr(gust, "_branch_cut_rule", spy)
    gust.kussner([1.0])
    gust.gust_effective_angle([1.0])
    assert calls == [(gust._branch_cut_density, gust._TAIL_COEFFICIENT),
                     (gust._angle_density, gust._ANGLE_TAIL_COEFFICIENT)]
    assert gust._ANGLE_TAIL_COEFFICIENT == 2.0 * gust._TAIL_COEFFICIENT  # (G10)
