"""The JSON writer and validator of the records refuse what they would write or accept wrongly."""

import json
import math

import numpy as np
import pytest

from unsteady_ss import _record as records


@pytest.mark.parametrize("value", [float("nan"), float("inf"), -math.inf])
def test_validate_refuses_a_non_finite_number_that_strict_json_cannot_hold(value):
    # json.loads reads "NaN" and "Infinity" (a non-strict extension); results.json
    # writes non-finite values as null (json.dumps(..., allow_nan=False) refuses them)
    data = json.loads(json.dumps([1.0, value]))
    assert records.validate(data, ["number"], "x") == [
        f"x[1]: expected a number or null (JSON has no NaN or Infinity); got {value!r}"]
    assert records.validate([1.0, None, 10 ** 400], ["number"], "x") == []  # still numbers


@pytest.mark.parametrize("value", [True, "2.5", b"2"])
def test_to_json_refuses_a_bool_or_string_for_a_float(value):
    # was: True written as 1.0 and "2.5" as 2.5
    with pytest.raises(TypeError, match="expected a number; got"):
        records.to_json(value, float)
    assert records.to_json(2, float) == 2.0 and records.to_json(None, float) is None


def test_to_json_refuses_keys_that_collide_as_strings():
    # was: {"1": 3.0}, the value of the key 1 silently dropped
    with pytest.raises(ValueError, match="not distinct as strings"):
        records.to_json({1: 2.0, "1": 3.0}, dict[str, float])
    assert records.to_json({1: 2.0, "2": 3.0}, dict[str, float]) == {"1": 2.0, "2": 3.0}


def test_a_mode_of_an_eigenvalue_and_its_refusals():
    from unsteady_ss import Mode
    row = Mode.of("short period", -3.0 - 4.0j)
    # reference: |(-3, 4)| = 5 (a 3-4-5 triangle), damping ratio 3/5, time constant 1/3
    assert (row.eigenvalue.real, row.eigenvalue.imag, row.natural_frequency,
            row.damping_ratio) == (-3.0, 4.0, 5.0, 0.6)
    assert row.time_constant == pytest.approx(1.0 / 3.0, rel=1e-15)
    assert row.rigid_body_share is None and "rigid_body_share" not in row.to_dict()
    assert row.to_dict()["eigenvalue"] == {"real": -3.0, "imag": 4.0}
    with pytest.raises(ValueError, match="finite and nonzero"):
        Mode.of("x", 0.0)  # was: ZeroDivisionError
    with pytest.raises(ValueError, match="finite and nonzero"):
        Mode.of("x", complex("nan"))  # was: a row of nan
    with pytest.raises(TypeError, match="eigenvalue must be a complex number"):
        Mode.of("x", "-3+4j")  # was: parsed by complex()


def test_records_refuse_a_string_for_a_sequence_and_complex_values_for_an_array():
    from unsteady_ss.paper.figures import TailLiftResponse
    from unsteady_ss.paper.experiment import Table2
    with pytest.raises(TypeError, match="parameters must be a sequence; got 'Cmq'"):
        Table2("Cmq", ((1.0,),))  # was: the parameters ('C', 'm', 'q')
    with pytest.raises(TypeError, match="A must be real numbers; got complex values"):
        TailLiftResponse(np.array([1.0 + 2.0j]), np.array([1.0]))  # was: the real part kept
    row = Table2(("Cmq",), ((1.0,),))
    assert row.parameters == ("Cmq",) and row.correlation == ((1.0,),)


def test_validate_strict_must_be_a_bool():
    # was: strict="no" taken as True (extra keys reported)
    with pytest.raises(TypeError, match="strict must be True or False; got 'no'"):
        records.validate({"a": 1, "b": 2}, {"a": "int"}, strict="no")
    assert records.validate({"a": 1, "b": 2}, {"a": "int"}, strict=False) == []
