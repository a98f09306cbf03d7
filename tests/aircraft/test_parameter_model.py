"""ParameterModel: any Aircraft field, the Table 1 aliases and the lag constants by name."""

import dataclasses
import pickle

import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.aircraft._aircraft import PLAUSIBLE_RANGES
from unsteady_ss.aircraft._parameter_model import (
    GEOMETRY_FIELDS,
    LAG_CONSTANTS,
    PARAMETER_FIELDS,
    TABLE1_ALIASES,
    ParameterModel,
)

AC = us.navion()
FITS = us.fit_aerodynamics(AC)
QS = ParameterModel(AC, "quasisteady")
US = ParameterModel(AC, "unsteady", FITS)


def _same(a, b):
    return all(np.array_equal(np.asarray(getattr(a, m)), np.asarray(getattr(b, m)))
               for m in "ABCD")


@pytest.mark.parametrize("field", PARAMETER_FIELDS)
def test_parameter_model_every_field_is_the_aircraft_with_that_field_replaced(field):
    # reference: longitudinal_model of Aircraft.replace, the documented meaning of a field
    value = getattr(AC, field)
    new = 0.97 * value if value else 0.01
    if field == "tail_arm":
        new = 1.03 * value
    expected = AC.replace(**{field: new}, **({"altitude": None} if field == "density" else {}))
    assert _same(QS({field: new}), us.longitudinal_model(expected, "quasisteady"))


def test_parameter_model_every_numeric_field_but_altitude_is_a_parameter():
    numeric = {f.name for f in dataclasses.fields(us.Aircraft)} - {"name", "sources", "altitude"}
    assert set(PARAMETER_FIELDS) == numeric - {"lift_coefficient"}


def test_parameter_model_refuses_the_trim_lift_coefficient():
    # lift_coefficient is m g/(q S), checked by Aircraft: not a free parameter
    with pytest.raises(ValueError, match="unknown parameters.*lift_coefficient"):
        QS({"lift_coefficient": 0.3})


@pytest.mark.parametrize("alias, field", TABLE1_ALIASES.items())
def test_parameter_model_table1_names_are_aliases(alias, field):
    value = 1.1 * getattr(AC, field)
    assert _same(US({alias: value}), US({field: value}))
    with pytest.raises(ValueError, match="twice"):
        US({alias: value, field: value})


def test_parameter_model_lag_rates_set_the_lag_poles():
    # Eq. 11 and 15-16: the lags 1 - a e^{-b s} and 1 - g e^{-h s} in s = 2Ut/c
    # have the poles -b 2U/c and -h 2U/c in seconds (closed form)
    sys = US({"b": 0.5, "h": 0.2, "a": 0.3, "g": 0.4})
    scale = 2.0 * AC.airspeed / AC.wing_chord
    states = list(sys.state_labels)
    tail, eps = states.index("CL_t_lag1"), states.index("eps_lag1")
    assert np.asarray(sys.A)[tail, tail] == pytest.approx(-0.5 * scale, rel=1e-12)
    assert np.asarray(sys.A)[eps, eps] == pytest.approx(-0.2 * scale, rel=1e-12)
    fits = dataclasses.replace(FITS, constants=dataclasses.replace(
        FITS.constants, a=0.3, b=0.5, g=0.4, h=0.2))
    assert _same(sys, us.longitudinal_model(AC, "unsteady", fits=fits))


def test_parameter_model_values_are_the_aircraft_and_fit_constants():
    values = US.values(["CLa_t", "b", "h", "mass"])
    assert values == {"CLa_t": 3.88, "b": FITS.constants.b, "h": FITS.constants.h,
                      "mass": AC.mass}
    assert set(US.values()) == set(US.names)


def test_parameter_model_geometry_of_the_unsteady_model_needs_refit():
    with pytest.raises(ValueError, match=r"\['tail_arm'\] change the wing-tail geometry.*refit"):
        US({"tail_arm": 1.05 * AC.tail_arm})
    refit = ParameterModel(AC, "unsteady", FITS, refit=True)
    moved = AC.replace(tail_arm=1.05 * AC.tail_arm)
    assert _same(refit({"tail_arm": moved.tail_arm}),
                 us.longitudinal_model(moved, "unsteady", fits=us.fit_aerodynamics(moved)))
    # the same value as the aircraft's is no change: no refit, no refusal
    assert _same(US({"tail_arm": AC.tail_arm}), US({}))
    assert set(GEOMETRY_FIELDS) <= set(PARAMETER_FIELDS)


def test_parameter_model_bounds_are_the_physical_ranges():
    bounds = US.bounds
    assert bounds["wing_lift_slope"] == PLAUSIBLE_RANGES["wing_lift_slope"]
    assert bounds["downwash_gradient"] == (0.0, 1.0)
    assert bounds["CLa_t"] == PLAUSIBLE_RANGES["tail_lift_slope"]
    assert bounds["b"][0] == 0.0 and bounds["h"][0] == 0.0 and bounds["a"] == (None, None)
    assert US.bounds_for(["b", "Cmq"]) == {"b": (0.0, None), "Cmq": PLAUSIBLE_RANGES["cm_q"]}
    assert "b" not in QS.bounds
    bounds["b"] = (5.0, 6.0)  # a copy: the model's own bounds are unchanged
    assert US.bounds["b"] == (0.0, None)


def test_parameter_model_bounds_keep_the_estimator_physical():
    # the estimate of a bounded pair from a start inside stays inside (and is right)
    t = np.arange(0.0, 10.0, 0.025)
    elevator = np.radians(1.0) * ((t > 1) & (t < 2)) - np.radians(1.0) * ((t > 2) & (t < 3))
    sys = QS({})
    y = us.simulate(np.asarray(sys.A), np.asarray(sys.B), np.asarray(sys.C), np.asarray(sys.D),
                    elevator[:, None], 0.025)
    noise = np.random.default_rng(1).normal(0.0, 1e-4, (t.size, 4))
    data = us.FlightData(t, {"elevator": elevator},
                         {k: y[:, i] + noise[:, i] for i, k in enumerate(["u", "alpha", "q",
                                                                          "theta"])})
    # (the quasi-steady model has the tail's lift slope only in CLa_t (1 - d eps/d alpha),
    # so the pair estimated is the wing's slope and the downwash gradient)
    res = us.output_error(QS, {"wing_lift_slope": 3.5, "downwash_gradient": 0.3}, data,
                          bounds=QS.bounds_for(["wing_lift_slope", "downwash_gradient"]))
    assert res.success and 0 < res.params["downwash_gradient"] < 1
    for k in ("wing_lift_slope", "downwash_gradient"):
        assert res.params[k] == pytest.approx(getattr(AC, k), abs=5 * res.std[k])


@pytest.mark.parametrize("call, error, match", [
    (lambda: QS({"b": 0.5}), ValueError, "unsteady model only"),
    (lambda: US({"nope": 1.0}), ValueError, r"unknown parameters \['nope'\]"),
    (lambda: US({"altitude": 1000.0}), ValueError, "unknown parameters"),
    (lambda: US([1.0]), TypeError, "params must be a dict"),
    (lambda: US({"b": -1.0}), ValueError, "b must be"),
    (lambda: US({"downwash_gradient": 1.0}), ValueError, "downwash_gradient must be"),
    (lambda: US.bounds_for("b"), TypeError, "names must be an iterable"),
    (lambda: ParameterModel(AC, "unsteady", refit="yes"), TypeError, "refit"),
    (lambda: ParameterModel(AC, "unsteady", fits=1), TypeError, "fits must be"),
])
def test_parameter_model_refusals_name_the_parameter(call, error, match):
    with pytest.raises(error, match=match):
        call()


def test_parameter_model_pickles_and_fits_once():
    made = ParameterModel(AC, "unsteady")
    assert isinstance(made.fits, us.AerodynamicFits)
    again = pickle.loads(pickle.dumps(US))
    assert _same(again({"b": 0.7}), US({"b": 0.7}))
    assert set(LAG_CONSTANTS) <= set(US.names) and not set(LAG_CONSTANTS) & set(QS.names)
