"""D- and Ds-optimal input design (design_input): closed-form information, Monte-Carlo bounds."""

import control
import numpy as np
import pytest

import unsteady_ss as us

T = np.arange(0.0, 6.0, 0.02)


def _lag(p):
    return control.ss([[-p["a"]]], [[p["k"]]], [[1.0]], [[0.0]], inputs="u", outputs="y",
                      states="x")


def _record(u):
    return us.FlightData(T, {"u": u}, {"y": np.zeros(T.size)})


def test_the_information_of_a_step_is_the_closed_form():
    # reference: y = (k/a)(1 - e^-at) for a unit step from rest, its sensitivities by hand:
    # dy/dk = (1 - e^-at)/a, dy/da = -(k/a^2)(1 - e^-at) + (k/a) t e^-at; M = S^T S / sigma^2
    a, k, sigma = 1.5, 2.0, 0.01
    e = np.exp(-a * T)
    s = np.column_stack([-(k / a ** 2) * (1 - e) + (k / a) * T * e, (1 - e) / a])
    info = s.T @ s / sigma ** 2
    design = us.design_input(_lag, {"a": a, "k": k}, {"step": _record(np.ones(T.size))},
                             {"y": sigma})
    np.testing.assert_allclose(design.information["step"], info, rtol=1e-6)
    assert design.values["step"] == pytest.approx(np.linalg.slogdet(info)[1], rel=1e-7)
    cov = np.linalg.inv(info)
    assert design.standard_errors["step"]["a"] == pytest.approx(np.sqrt(cov[0, 0]), rel=1e-6)
    # Ds of a alone: the Schur complement is 1 / (M^-1)_aa (a second way, by the inverse)
    ds = us.design_input(_lag, {"a": a, "k": k}, {"step": _record(np.ones(T.size))},
                         {"y": sigma}, criterion="Ds", parameters=["a"])
    assert ds.values["step"] == pytest.approx(-np.log(cov[0, 0]), rel=1e-7)


def _gains(p):
    """y = g1 u1 + g2 u2 (a static map, with one state that nothing drives)."""
    return control.ss([[-1.0]], [[0.0, 0.0]], [[0.0]], [[p["g1"], p["g2"]]],
                      inputs=["u1", "u2"], outputs="y", states="x")


def test_d_and_ds_can_choose_different_inputs():
    # y = g1 u1 + g2 u2 with orthogonal inputs: M = diag(|u1|^2, |u2|^2) / sigma^2 (by hand).
    # "even": |u1| = |u2| = r; "lopsided": |u1| = 3 r, |u2| = 0.2 r. det M: r^4 against
    # 0.36 r^4 (D takes "even"); M_11 given g2: r^2 against 9 r^2 (Ds of g1 takes "lopsided")
    w = 2 * np.pi / (T[-1] - T[0])
    s, c = np.sin(3 * w * T), np.cos(5 * w * T)
    family = {"even": us.FlightData(T, {"u1": s, "u2": c}, {"y": 0 * T}),
              "lopsided": us.FlightData(T, {"u1": 3 * s, "u2": 0.2 * c}, {"y": 0 * T})}
    p = {"g1": 1.0, "g2": 1.0}
    d = us.design_input(_gains, p, family, {"y": 0.1})
    ds = us.design_input(_gains, p, family, {"y": 0.1}, criterion="Ds", parameters=["g1"])
    assert (d.best, ds.best) == ("even", "lopsided")
    r2 = np.sum(s ** 2) / 0.1 ** 2
    np.testing.assert_allclose(np.diag(d.information["even"]), [r2, np.sum(c ** 2) / 0.01],
                               rtol=1e-9)
    assert ds.values["lopsided"] == pytest.approx(np.log(9 * r2), rel=1e-6)


def test_ds_of_an_input_that_leaves_a_nuisance_parameter_unexcited_is_minus_infinity():
    # without u2, g2 has no information: M_nn = 0 has no inverse, so the chosen g1's
    # Schur complement is undefined (-inf, never chosen); with orthogonal inputs it is
    # M_11 = |u1|^2 / sigma^2 (by hand)
    w = 2 * np.pi / (T[-1] - T[0])
    s, c = np.sin(3 * w * T), np.cos(5 * w * T)
    family = {"u1 only": us.FlightData(T, {"u1": 3 * s, "u2": 0 * T}, {"y": 0 * T}),
              "both": us.FlightData(T, {"u1": s, "u2": c}, {"y": 0 * T})}
    ds = us.design_input(_gains, {"g1": 1.0, "g2": 1.0}, family, {"y": 0.1}, criterion="Ds",
                         parameters=["g1"])
    assert ds.values["u1 only"] == -np.inf and ds.best == "both"
    assert ds.values["both"] == pytest.approx(np.log(np.sum(s ** 2) / 0.1 ** 2), rel=1e-6)


def test_an_input_that_excites_nothing_is_never_chosen():
    family = {"zero": _record(np.zeros(T.size)), "step": _record(np.ones(T.size))}
    design = us.design_input(_lag, {"a": 1.0, "k": 1.0}, family, {"y": 0.1})
    assert design.values["zero"] == -np.inf and design.best == "step"
    assert np.isnan(design.standard_errors["zero"]["a"])


def test_the_predicted_bounds_of_the_lag_constants_hold_in_monte_carlo():
    # Ds design for the unsteady Navion's lag constants b and h (with Cmq, Cmde): multisines
    # of several bands and 3-2-1-1 of several unit times, all 2 degrees. Reference: the
    # scatter of 60 output-error estimates (seeds 0-59) on the chosen input, against the
    # bounds predicted before any data were drawn; 60 runs resolve the ratio to about 9 %.
    model = us.LongitudinalModel(us.navion(), "unsteady")
    names = ["Cmq", "Cmde", "b", "h"]
    builder, nominal = model.builder(names), model.values(names)
    t = np.arange(0.0, 12.0, 0.02)
    amplitude = np.radians(2.0)
    inputs = {f"multisine {lo:g}-{hi:g} rad/s": us.multisine(
        t, ["elevator"], (lo, hi), amplitude).inputs["elevator"]
        for lo, hi in ((0.3, 6.0), (1.0, 12.0), (4.0, 25.0))}
    inputs |= {f"3211 of {w:g} s": us.multistep(t, "3211", w, amplitude) for w in (0.1, 0.6)}
    family = {k: us.FlightData(t, {"elevator": u}, {"q": 0 * t}) for k, u in inputs.items()}
    noise = {"q": 0.0005, "n_z": 0.0025}
    design = us.design_input(builder, nominal, family, noise, criterion="Ds",
                             parameters=["b", "h"])
    assert design.best == "multisine 1-12 rad/s"  # a number of this build
    u = inputs[design.best]
    sys = builder(nominal)
    clean = control.forced_response(sys, t, u).outputs
    rows = {k: list(sys.output_labels).index(k) for k in noise}
    estimates = []
    for seed in range(60):
        rng = np.random.default_rng(seed)
        data = us.FlightData(t, {"elevator": u}, {k: clean[rows[k]] + s * rng.standard_normal(
            t.size) for k, s in noise.items()})
        fit = us.output_error(builder, nominal, data, outputs=list(noise))
        assert fit.success
        estimates.append([fit.params[k] for k in names])
    scatter = np.std(estimates, axis=0, ddof=1)
    ratio = scatter / np.array([design.standard_errors[design.best][k] for k in names])
    assert np.all((ratio > 0.8) & (ratio < 1.25)), dict(zip(names, ratio.round(3)))


def test_arguments_are_checked_at_the_face():
    family = {"step": _record(np.ones(T.size))}
    p = {"a": 1.0, "k": 1.0}
    with pytest.raises(ValueError, match="parameters"):
        us.design_input(_lag, p, family, {"y": 0.1}, parameters=["a"])
    with pytest.raises(ValueError, match="parameters"):
        us.design_input(_lag, p, family, {"y": 0.1}, criterion="Ds")
    with pytest.raises(ValueError, match="parameters"):
        us.design_input(_lag, p, family, {"y": 0.1}, criterion="Ds", parameters=["c"])
    with pytest.raises(ValueError, match="noise_std"):
        us.design_input(_lag, p, family, {"y": 0.0})
    with pytest.raises(ValueError, match="criterion"):
        us.design_input(_lag, p, family, {"y": 0.1}, criterion="A")
    with pytest.raises(TypeError, match=r"candidates\['step'\]"):
        us.design_input(_lag, p, {"step": np.ones(3)}, {"y": 0.1})
    with pytest.raises(ValueError, match="outputs|noise_std"):
        us.design_input(_lag, p, family, {"z": 0.1})
    with pytest.raises(TypeError, match=r"^builder must be callable \(params -> model\); got int"):
        us.design_input(3, p, family, {"y": 0.1})
    with pytest.raises(TypeError, match="^params must be a nonempty dict of parameter name -> "
                                        "value; got an empty dict"):
        us.design_input(_lag, {}, family, {"y": 0.1})


def test_a_builder_that_refuses_the_nominal_values_or_lacks_one_is_named():
    # the refusal and the unknown name reached the caller as the builder raised
    # them (a bare KeyError 'b'); output_error names its initial values alike
    family = {"step": _record(np.ones(T.size))}

    def refuses(p):
        raise ValueError("a must be positive")
    with pytest.raises(ValueError, match="^params: the builder refuses the nominal values: a "
                                         "must be positive$"):
        us.design_input(refuses, {"a": 1.0, "k": 1.0}, family, {"y": 0.1})
    with pytest.raises(ValueError, match=r"^params: the builder looks up 'k', which params "
                                         r"does not name \(params names \['a'\]\)$"):
        us.design_input(_lag, {"a": 1.0}, family, {"y": 0.1})
    with pytest.raises(TypeError, match="builder must return a control.StateSpace"):
        us.design_input(lambda p: np.eye(1), {"a": 1.0}, family, {"y": 0.1})
