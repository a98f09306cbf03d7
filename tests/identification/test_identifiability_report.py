"""The identifiability report before iterating, and a builder's default bounds.

Reference: a parameter pair that enters the model only through its sum
``a + b`` leaves the outputs unchanged along ``(da, db) = (1, -1)``; a pair
entering only through its product ``a b`` along ``(da, db) = (a, -b)``
(d(ab) = b da + a db = 0). Those are the directions the report must name.
"""

import numpy as np
import pytest

import test_state_bias as sp
from unsteady_ss import Nuisance, OutputErrorOptions, output_error
from unsteady_ss.identification._statistics import identifiability


def _sum_model(p):
    return sp.short_period({**sp.TRUE, "z_alpha": p["a"] + p["b"], "m_q": p["m_q"]})


def _product_model(p):
    return sp.short_period({**sp.TRUE, "m_de": p["k1"] * p["k2"], "m_q": p["m_q"]})


def test_a_sum_of_two_parameters_is_refused_before_iterating():
    data = sp._data()
    start = {"a": -0.5, "b": -0.5, "m_q": -2.0}
    with pytest.raises(ValueError, match=r"rank 4 of 5.*: \+1 d\[a\] -1 d\[b\]\. "):
        output_error(_sum_model, start, data, estimate=Nuisance(state_bias=True))


def test_a_product_is_named_along_its_own_direction():
    data = sp._data()
    start = {"k1": -2.0, "k2": 4.0, "m_q": -2.0}  # k1 k2 = -8
    # (dk1, dk2) = (k1, -k2) = (-2, -4): +0.5 d[k1] +1 d[k2] with the largest 1
    with pytest.raises(ValueError, match=r"rank 4 of 5.*: \+0\.5 d\[k1\] \+1 d\[k2\]\. "):
        output_error(_product_model, start, data, estimate=Nuisance(state_bias=True))
    res = output_error(_product_model, start, data, estimate=Nuisance(state_bias=True),
                       options=OutputErrorOptions(check_identifiability=False, max_iterations=3))
    report = res.extra.identifiability
    assert report.rank == 4 and report.size == 5 and report.condition > 1e10
    assert report.combinations == ("+0.5 d[k1] +1 d[k2]",)  # a tuple


def test_a_well_posed_start_reports_full_rank_and_its_condition():
    res = output_error(sp.short_period, sp.START, sp._data(), estimate=Nuisance(state_bias=True))
    report = res.extra.identifiability
    assert report.rank == report.size == 8 and report.combinations == ()
    assert 1 < report.condition < 1e10 and report.identified


def test_identifiability_of_a_known_matrix():
    # diag scaling must not matter; a zero row is a parameter with no effect
    info = np.array([[4.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 0.0]])  # rank 1
    report = identifiability(info, ["a", "b", "c"])
    assert report.rank == 1 and report.size == 3 and report.condition == np.inf
    assert sorted(report.combinations) == sorted(["+1 d[c]", "-0.5 d[a] +1 d[b]"]) or \
        sorted(report.combinations) == sorted(["+1 d[c]", "+0.5 d[a] -1 d[b]"])
    scaled = identifiability(np.diag([1e8, 1e-8]) @ np.eye(2) @ np.diag([1.0, 1.0]), ["a", "b"])
    assert scaled.identified and scaled.condition == pytest.approx(1.0)


class _BoundedBuilder:
    """A builder with physics bounds (the protocol of ``ModelBuilder.bounds``)."""

    bounds = {"m_q": (None, -2.4), "z_alpha": (-5.0, 0.0), "not_estimated": (0.0, 1.0)}

    def __call__(self, p):
        return sp.short_period({**sp.TRUE, **p})


def test_builder_bounds_apply_by_default_and_explicit_bounds_win():
    data = sp._data()
    start = {"m_q": -3.0, "z_alpha": -1.0}
    # the truth m_q = -2.5 lies inside the bound: found
    res = output_error(_BoundedBuilder(), start, data, estimate=Nuisance(state_bias=True))
    assert res.params["m_q"] == pytest.approx(-2.5, rel=1e-8)

    class Tight(_BoundedBuilder):
        bounds = {"m_q": (None, -2.7)}

    held = output_error(Tight(), start, data, estimate=Nuisance(state_bias=True))
    assert held.params["m_q"] == pytest.approx(-2.7, abs=1e-12)  # held at the bound
    free = output_error(Tight(), start, data, bounds={}, estimate=Nuisance(state_bias=True))
    assert free.params["m_q"] == pytest.approx(-2.5, rel=1e-8)

    class Broken(_BoundedBuilder):
        bounds = [("m_q", (0, 1))]

    with pytest.raises(TypeError, match="builder.bounds must be a mapping"):
        output_error(Broken(), start, data)


def test_two_null_directions_are_named_separately():
    # Regression (review): with a null space of dimension 2 the eigenvectors
    # mixed the combinations and repeated parameters. Reference: the two
    # exact null directions of S = [s1, s1, s2, 2 s2], (1, -1, 0, 0) and
    # (0, 0, 2, -1), by construction.
    rng = np.random.default_rng(3)
    s1, s2 = rng.normal(size=(2, 200))
    sens = np.column_stack([s1, s1, s2, 2.0 * s2])
    report = identifiability(sens.T @ sens, ["p1", "p2", "p3", "p4"])
    assert report.rank == 2 and not report.identified
    assert sorted(report.combinations) == ["+1 d[p1] -1 d[p2]", "+1 d[p3] -0.5 d[p4]"]
