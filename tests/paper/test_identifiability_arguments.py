"""Arguments of the identifiability study that used to be answered silently wrong.

Each case below was accepted before and gave a number: a criterion without
one nuisance parameter, an infinite bound, a negative noise taken as
positive, a repeated output dropped. Now each is refused, naming the
argument.
"""

import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.paper import experiment as ex
from unsteady_ss.paper import identifiability as idf

NAMES = list(idf.IDENTIFIABILITY_PARAMETERS)
RNG = np.random.default_rng(3)
_A = RNG.normal(size=(6, 6))
INFO = _A @ _A.T + 6 * np.eye(6)  # symmetric positive definite


def test_ds_criterion_of_every_parameter_is_minus_log_det_of_the_covariance():
    # no nuisance block: the complement is M itself, det M = 1 / det M^-1
    expected = -np.log10(np.linalg.det(np.linalg.inv(INFO)))
    assert idf.ds_criterion(INFO, NAMES, focus=NAMES) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("names, focus, match", [
    (NAMES[:3] + ["b", "h"], ("b", "h"),
     r"info must have the shape \(5, 5\) of a row and a column per name; got \(6, 6\)"),
    (NAMES, ("b", "b"), r"focus must be distinct: focus names \['b'\] more than once"),
    (NAMES, (), r"focus must name at least one of \[.*\]; got none"),
    (NAMES, ("x",), "focus must be one of"),
    (["CLa_t"] * 6, ("CLa_t",), r"names must be distinct: names names \['CLa_t'\] more than once"),
])
def test_ds_criterion_refuses_names_that_do_not_fit_the_matrix(names, focus, match):
    # five names for six rows gave the criterion without the sixth parameter (1.95 for
    # 1.87); a repeated focus gave -inf
    with pytest.raises(ValueError, match=match):
        idf.ds_criterion(INFO, names, focus)


@pytest.mark.parametrize("info, names, match", [
    (np.eye(3)[:2], ["x", "y"], r"info must have the shape \(2, 2\) .*; got \(2, 3\)"),
    (np.diag([1.0, np.nan]), ["x", "y"], "info must be finite"),
    (np.eye(3), ["x", "y"], r"info must have the shape \(2, 2\) .*; got \(3, 3\)"),
])
def test_cramer_rao_bounds_refuses_a_matrix_that_is_not_the_names(info, names, match):
    # these were taken as singular: every bound infinite
    with pytest.raises(ValueError, match=match):
        idf.cramer_rao_bounds(info, names)


def test_information_matrix_refuses_a_noise_that_is_not_positive():
    ac = us.navion()
    model = us.LongitudinalModel(ac, "unsteady", us.fit_aerodynamics(ac))
    t = np.arange(0.0, 10.0, 0.025)
    args = (model, model.values(["Cmq"]), ex.elevator_input("3211", t), 0.025)
    # a negative standard deviation was squared into a valid weight
    with pytest.raises(ValueError, match=r"noise_std\['q'\] must be > 0"):
        idf.information_matrix(*args, {"q": -0.01})
    with pytest.raises(TypeError, match="noise_std must be a nonempty dict"):
        idf.information_matrix(*args, {})
    # and the weight is 1 / sigma^2 (Eq. 6.24): a tenth of the noise, 100 times the information
    assert idf.information_matrix(*args, {"q": 0.001})[0, 0] == pytest.approx(
        100 * idf.information_matrix(*args, {"q": 0.01})[0, 0], rel=1e-12)


@pytest.mark.parametrize("outputs, error, match", [
    (("alpha", "alpha", "q"), ValueError,
     r"outputs must be distinct: outputs names \['alpha'\] more than once"),
    (("alpha", "beta"), ValueError, "outputs must be one of"),
    ("alpha", TypeError, "outputs must be a nonempty list or tuple"),
])
def test_design_input_refuses_outputs_it_cannot_measure_once_each(outputs, error, match):
    # a repeated output was dropped by the dict of noises, and the design made without it
    ac = us.navion()
    model = us.LongitudinalModel(ac, "unsteady", us.fit_aerodynamics(ac))
    with pytest.raises(error, match=match):
        idf.design_input(model, outputs=outputs, units=(0.3,))


@pytest.mark.parametrize("kwargs, match", [
    ({"input_kinds": ("3211", "3211")}, "input_kinds must be distinct"),
    # 1 and 1.0 print the same in the case keys ("noise x1"): the second overwrote the first
    ({"noise_scales": (1, 1.0)}, r"noise_scales must be distinct: noise_scales names \['1'\]"),
])
def test_unsteady_identifiability_refuses_a_repeated_case_before_any_work(kwargs, match,
                                                                          monkeypatch):
    # a repeat ran every seed of its cases again and overwrote them under the same key
    def no_work(*args, **kw):
        raise AssertionError("the study started before checking its arguments")

    monkeypatch.setattr(idf, "_cases_of_input", no_work)
    with pytest.raises(ValueError, match=match):
        idf.unsteady_identifiability(2, design=False, many_parameters=False, **kwargs)
