"""One quadrature-rule builder for both branch-cut sums of the gust module (review finding).

Küssner's function (G5, G6) and the gust's effective angle (G10) subtract the
closed-form ``x^(-3/2)`` tail from their densities on the same fixed rule;
``_branch_cut_rule(density, tail_coefficient)`` builds both. The sum over the
rule skips the terms far out in ``x`` and takes those near 0 by their Taylor
moments; it is checked against the direct sum of every term in extended
precision (``numpy.longdouble``), its reference.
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
    assert np.array_equal(built[2], gust._taylor_moments(*rule))
    expected = single_blas_thread(gust._branch_cut_sum)(S, (*rule, built[2]), coefficient)
    assert np.array_equal(function(S), expected)


def _direct_sum_in_extended_precision(s, rule, coefficient):
    # 1 - c T(s) - sum_j w_j exp(-x_j s) over every node, in numpy.longdouble
    # (64-bit mantissa on x86-64): the sum the fast path must equal to rounding
    x, wf = (np.asarray(a, dtype=np.longdouble) for a in rule[:2])
    with np.errstate(under="ignore", over="ignore"):
        lag = np.exp(-np.outer(np.asarray(s, dtype=np.longdouble), x)) @ wf
    return 1.0 - coefficient * np.asarray(gust._tail_transform(s), dtype=np.longdouble) - lag


@pytest.mark.parametrize("density, coefficient", [
    (gust._branch_cut_density, gust._TAIL_COEFFICIENT),
    (gust._angle_density, gust._ANGLE_TAIL_COEFFICIENT),
])
def test_the_sum_by_moments_and_cutoffs_is_the_direct_sum_to_rounding(density, coefficient):
    # tiny to huge s, a dense grid (blocks of several ratios and the element cap),
    # unsorted: measured 1.7e-16 and 1.2e-16 (the direct double sum: 2.9e-16, 3.3e-16)
    s = np.concatenate([np.geomspace(1e-300, 1e13, 900), np.linspace(1e-6, 300.0, 9000)[::-1],
                        [1e20, 1e100, 1e300, np.finfo(float).max]])
    rule = gust._branch_cut_rule(density, coefficient)
    fast = single_blas_thread(gust._branch_cut_sum)(s, rule, coefficient)
    reference = _direct_sum_in_extended_precision(s, rule, coefficient)
    # (where numpy.longdouble is only double, the reference has the direct sum's rounding)
    bound = 4e-16 if np.finfo(np.longdouble).eps < 1e-18 else 1.5e-15
    assert np.max(np.abs(fast - reference)) < bound
    # one point at a time (its own block) agrees with the blocks to rounding
    pointwise = [gust._branch_cut_sum(s[i : i + 1], rule, coefficient)[0] for i in range(0, s.size, 97)]
    np.testing.assert_allclose(pointwise, fast[::97], rtol=0, atol=bound)


def test_each_panel_of_the_rule_is_exactly_four_times_the_one_below():
    # the squaring in _branch_cut_sum needs x_{p+1,k} = 4 x_{p,k} bit for bit
    # (panels [x_j, 4 x_j] scale by a power of 2, which floating point keeps exact)
    x = gust._branch_cut_rule(gust._branch_cut_density, gust._TAIL_COEFFICIENT)[0]
    n = gust._PANEL_NODES
    assert gust._PANEL_RATIO == 4.0 and (x.size - 1) % n == 0
    assert np.array_equal(x[1 + n :], 4.0 * x[1:-n])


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


@pytest.mark.parametrize("function, density, coefficient", [
    (gust.kussner, gust._branch_cut_density, gust._TAIL_COEFFICIENT),
    (gust.gust_effective_angle, gust._angle_density, gust._ANGLE_TAIL_COEFFICIENT),
])
def test_beyond_every_taylor_panel_the_midpoint_node_is_still_summed(function, density,
                                                                     coefficient):
    # s from 1 / x_0 = 2e14 to 50 / x_0 = 1e16: no panel is taken by its moments, and the
    # midpoint node x_0 = 5e-15 (weight ~1e-14) alone is left before the cutoff; its term
    # w_0 e^{-x_0 s} is 3e-15 at 2.5e14, some 25 ulps of the result
    s = np.array([2.5e14, 1e15, 5e15])
    rule = gust._branch_cut_rule(density, coefficient)
    assert rule[0][0] * s[0] > gust._TAYLOR_REACH and rule[0][0] * s[-1] < gust._EXP_CUTOFF
    reference = _direct_sum_in_extended_precision(s, rule, coefficient)
    bound = 4e-16 if np.finfo(np.longdouble).eps < 1e-18 else 1.5e-15
    assert np.max(np.abs(function(s) - reference)) < bound
