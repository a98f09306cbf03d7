"""ModelBuilder.matrix_derivatives against central differences of the builder itself.

Reference: the builder's own models at theta +- h (step 1e-4 relative, not the
method's), every aerodynamic variant, the gust input and sensors off the cg,
and every parameter family: a stability derivative and a Table 1 alias (one
block each), the lift slopes and the downwash gradient (the chain, and the
alpha-dot rigid body's solve), the lag constants (rates: not affine), an
airframe field (every block) and the airspeed (the finishing step's
coefficient: the whole connection differenced). The closed forms (the rigid
body's stability and control derivatives, the lift slopes, the lag rates) also
against the builder's differences at a 1 % step (exact for a model affine in
them) and against the kernel's own difference path.
"""

import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.aircraft import _longitudinal as longitudinal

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


@pytest.mark.parametrize(("variant", "names"), [
    ("quasisteady", ["airspeed"]), ("unsteady", ["airspeed"]),
    ("quasisteady_alpha_dot", ["downwash_gradient", "airspeed"]),
])
def test_parameters_all_of_the_finishing_step_are_each_differenced_whole(variant, names):
    # every parameter moves a coefficient of the finishing step (the airspeed; in the
    # alpha-dot model the downwash gradient too): none is chained through the blocks, all
    # are differenced through the whole connection. Reference: the builder's central
    # differences (step 1e-4 relative, not the method's), as above.
    model = us.LongitudinalModel(AC, variant, None if variant.startswith("quasi") else FITS)
    builder = model.builder(names)
    params = builder.values()
    sys, derivs = builder.matrix_derivatives(params)
    plain = builder(params)
    for k, name in enumerate(names):
        for m, d, fd in zip("ABCD", derivs, _central(builder, params, name)):
            assert d.shape == (len(names),) + getattr(plain, m).shape
            scale = max(1e-7 * np.abs(fd).max(), 1e-9 * np.abs(getattr(plain, m)).max())
            np.testing.assert_allclose(d[k], fd, rtol=1e-7, atol=scale, err_msg=name)
    assert np.abs(derivs[0][-1]).max() > 0  # the airspeed moves A


def test_the_derivatives_follow_the_order_of_params_and_refuse_what_a_build_refuses():
    builder = us.LongitudinalModel(AC, "quasisteady").builder(["Cmq", "Cmde"])
    _, (da, _, _, _) = builder.matrix_derivatives({"Cmde": -1.4, "Cmq": -20.0})
    _, (db, _, _, _) = builder.matrix_derivatives({"Cmq": -20.0, "Cmde": -1.4})
    np.testing.assert_array_equal(da[::-1], db)
    with pytest.raises(ValueError, match="Cmq|cm_q"):
        builder.matrix_derivatives({"Cmq": 1e9, "Cmde": -1.4})


# Every parameter written in closed form (rigid_body_partials, the proportional blocks)
CLOSED = ["Cmq", "Cmde", "Czde", "cz_q", "cm_alpha", "cx_alpha", "cx_u", "cz_u", "cm_u",
          "drag_coefficient", "thrust_speed_exponent", "wing_lift_slope", "CLa_t"]


@pytest.mark.parametrize(("variant", "options"), CASES)
def test_the_closed_forms_are_exact_differences_of_the_affine_model(variant, options):
    # Reference: the builder's own models at theta +- 1 % (not the method's
    # step). The connected model's matrices are affine in these parameters
    # (Eq. 25-27 are; the wing and tail-lift gains and the lag rates scale
    # matrices of blocks no algebraic loop passes through), so a large step has
    # no truncation error and its rounding is about 1e-14: the closed forms
    # match to 1e-10, tighter than the method's own differences can
    # (DERIVATIVE_STEP 1e-5: rounding up to about 1e-9 of A's (1, 2) entry,
    # 1 + kz cz_q c/(2U)).
    sensors = options.get("sensors")
    aircraft = AC.replace(drag_coefficient=0.03, thrust_speed_exponent=-1.0)  # their terms on
    quasi = variant.startswith("quasi")
    model = us.LongitudinalModel(aircraft, variant, None if quasi else FITS,
                                 **({} if sensors is None else {"sensors": sensors}))
    names = [n for n in CLOSED + ([] if quasi else ["b", "h"])
             if not (variant.endswith("alpha_dot") and n == "CLa_t")]  # differenced there
    builder = model.builder(names, gust=options.get("gust", False))
    params = builder.values()
    _, derivs = builder.matrix_derivatives(params)
    for k, name in enumerate(names):
        for m, d, fd in zip("ABCD", derivs, _central(builder, params, name, rel=1e-2)):
            scale = 1e-12 * np.abs(np.asarray(getattr(builder(params), m))).max()
            np.testing.assert_allclose(d[k], fd, rtol=1e-10, atol=scale, err_msg=name)


def test_the_closed_forms_agree_with_the_kernels_difference_path():
    # Reference: build_derivatives' difference path itself (the rigid body and the
    # blocks built again at theta + h, one-sided, as before the closed forms), at
    # the rounding of its step (1e-8 relative).
    ac = AC.replace(drag_coefficient=0.03, thrust_speed_exponent=-1.0)
    aero = us.Aerodynamics.UNSTEADY
    fields = ["cm_q", "cz_q", "cx_u", "drag_coefficient", "wing_lift_slope", "tail_lift_slope"]
    closed = [(f, None, None, None) for f in fields]
    stepped = []
    for f in fields:
        h = 1e-5 * max(abs(ac.value(f)), 1.0)
        stepped.append((f, h, (ac.replace(**{f: ac.value(f) + h}), FITS), None))
    kw = {"gust": False, "outputs": longitudinal.MODEL_OUTPUTS, "name": "m"}
    _, exact = longitudinal.build_derivatives(ac, aero, FITS, closed, **kw)
    _, diffs = longitudinal.build_derivatives(ac, aero, FITS, stepped, **kw)
    for d, fd in zip(exact, diffs):
        for k, name in enumerate(fields):
            np.testing.assert_allclose(d[k], fd[k], rtol=1e-8, atol=1e-8 * np.abs(fd[k]).max(),
                                       err_msg=name)


def test_a_geometry_parameter_of_a_fitted_model_is_differenced_through_refits():
    # the tail's aspect ratio moves its lift lags: with refit, each side of the difference
    # is a model refitted at its own geometry, as the builder makes it (without the refit
    # the lag rows would not move at all). The references: the builder's central
    # differences at 1e-2 and at 1e-3, steps other than the method's own. A refit is smooth
    # in the geometry only to the fits' tolerances: at the 1e-5 step the method took before
    # (DERIVATIVE_STEP), A[13, 1] was 3 % off; the two references agree with each other to
    # 1e-4 of the largest entry, and so must the method.
    builder = us.LongitudinalModel(AC, "unsteady", FITS).builder(["tail_aspect_ratio"],
                                                                 refit=True)
    params = builder.values()
    _, derivs = builder.matrix_derivatives(params)
    for rel in (1e-2, 1e-3):
        for m, d, fd in zip("ABCD", derivs, _central(builder, params, "tail_aspect_ratio",
                                                     rel=rel), strict=True):
            np.testing.assert_allclose(d[0], fd, rtol=0,
                                       atol=2e-4 * max(np.abs(fd).max(), 1.0), err_msg=m)
    lags = [k for k, label in enumerate(builder(params).state_labels) if "_lag" in label]
    assert np.abs(derivs[0][0][lags]).max() > 0.05  # the lag rows move
