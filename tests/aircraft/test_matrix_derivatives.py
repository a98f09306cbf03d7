"""ModelBuilder.matrix_derivatives against central differences of the builder itself.

Reference: the builder's own models at theta +- h (step 1e-4 relative, not the
method's), every aerodynamic variant, the gust input and sensors off the cg,
and every parameter family: a stability derivative and a Table 1 alias (one
block each), the lift slopes and the downwash gradient (the chain, and the
alpha-dot rigid body's solve), the lag constants (rates: not affine), an
airframe field (every block) and the airspeed (the finishing step's
coefficient: the whole connection differenced).
"""

import numpy as np
import pytest

import unsteady_ss as us

AC = us.navion()
FITS = us.fit_aerodynamics(AC)
FAMILIES = ["Cmq", "cz_q", "cm_alpha", "Czde", "wing_lift_slope", "CLa_t", "downwash_gradient",
            "mass", "airspeed"]
LAGS = ["b", "h", "a"]
CASES = [("quasisteady", {}), ("quasisteady_alpha_dot", {}), ("unsteady", {}),
         ("unsteady", {"gust": True}),
         ("unsteady", {"sensors": us.SensorPositions(accelerometer=(0.5, 0.2),
                                                     alpha_vane=1.0)})]


def _central(builder, params, name, rel=1e-4):
    h = rel * max(abs(params[name]), 1.0)
    hi = builder({**params, name: params[name] + h})
    lo = builder({**params, name: params[name] - h})
    return [(np.asarray(getattr(hi, m)) - np.asarray(getattr(lo, m))) / (2 * h) for m in "ABCD"]


@pytest.mark.parametrize(("variant", "options"), CASES)
def test_the_derivatives_are_the_builders_central_differences(variant, options):
    sensors = options.get("sensors")
    model = us.LongitudinalModel(AC, variant, None if variant.startswith("quasi") else FITS,
                                 **({} if sensors is None else {"sensors": sensors}))
    names = FAMILIES + ([] if variant.startswith("quasi") else LAGS)
    builder = model.builder(names, gust=options.get("gust", False))
    params = builder.values()
    sys, derivs = builder.matrix_derivatives(params)
    plain = builder(params)
    for m, d in zip("ABCD", derivs):  # the model itself, as a build makes it
        np.testing.assert_array_equal(getattr(sys, m), getattr(plain, m))
        assert d.shape == (len(names),) + getattr(plain, m).shape
    assert sys.state_labels == plain.state_labels and sys.output_labels == plain.output_labels
    for k, name in enumerate(names):
        for m, d, fd in zip("ABCD", derivs, _central(builder, params, name)):
            # rounding of the differences: 1e-9 of the matrix's own scale
            scale = max(1e-7 * np.abs(fd).max(), 1e-9 * np.abs(getattr(plain, m)).max())
            np.testing.assert_allclose(d[k], fd, rtol=1e-7, atol=scale, err_msg=name)


def test_the_derivatives_follow_the_order_of_params_and_refuse_what_a_build_refuses():
    builder = us.LongitudinalModel(AC, "quasisteady").builder(["Cmq", "Cmde"])
    _, (da, _, _, _) = builder.matrix_derivatives({"Cmde": -1.4, "Cmq": -20.0})
    _, (db, _, _, _) = builder.matrix_derivatives({"Cmq": -20.0, "Cmde": -1.4})
    np.testing.assert_array_equal(da[::-1], db)
    with pytest.raises(ValueError, match="Cmq|cm_q"):
        builder.matrix_derivatives({"Cmq": 1e9, "Cmde": -1.4})
