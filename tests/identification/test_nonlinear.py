"""Nonlinear builders (control.nlsys) in output_error and filter_error, against independent results.

References, each independent of the package's nonlinear path:
- python-control's own integrator, ``control.input_output_response``
  (scipy's adaptive Runge-Kutta 4(5) at rtol 1e-10), for the simulated
  records and the integrator's accuracy;
- a Runge-Kutta 4 written here in complex arithmetic, whose complex-step
  derivative (Squire & Trapp, SIAM Review 40, 1998) is the sensitivity
  exact to rounding;
- the package's linear estimators (exact first-order-hold sampling, the
  sensitivity equations) on the same linear model written as an nlsys;
- python-control's ``sys.dynamics``/``sys.output`` and the per-column path for
  the batched evaluation, ``scipy.linalg.solve_discrete_are`` (QZ) for the
  batched Riccati solutions.
"""

import control
import numpy as np
import pytest
import scipy.linalg

import unsteady_ss as us
from unsteady_ss.identification._estimator import _set_up, checked_request
from unsteady_ss.identification import _nonlinear
from unsteady_ss.identification._nonlinear import Columns, riccati_columns, simulate_columns

DT = 0.05
#: The second-order coefficients of the simulated aircraft (the truth).
EXTRA = {"CL_alpha2": -3.0, "Cm_alpha2": -1.5, "CD_alpha2": 1.2}
#: The estimated coefficients of the large-excursion case.
ESTIMATED = ["CL0", "CL_alpha", "CL_alpha2", "CL_de", "CD0", "CD_alpha", "CD_alpha2",
             "Cm_alpha", "Cm_alpha2", "Cm_q", "Cm_de"]
SIGMA = {"V": 0.1, "alpha": 0.002, "q": 0.002, "theta": 0.002, "n_z": 0.01}


def duffing(p):
    """x'' = -k x - c x' - e x^3 + u: a nonlinear oscillator, parameters in sys.params."""
    return _oscillator(_duffing_rhs, p)


def _oscillator(rhs, p):
    """The system of states x, v (both measured) and input u whose update is `rhs`."""
    return control.nlsys(rhs, None, params=dict(p), states=["x", "v"], inputs=["u"],
                         outputs=["x", "v"])


def _duffing_rhs(t, x, u, p):
    return np.array([x[1], -p["k"] * x[0] - p["c"] * x[1] - p["e"] * x[0] ** 3 + u[0]])


def duffing_closure(p):
    """The same oscillator, its parameters in a closure (no batched evaluation possible)."""
    k, c, e = p["k"], p["c"], p["e"]
    return control.nlsys(lambda t, x, u, _: np.array([x[1], -k * x[0] - c * x[1]
                                                      - e * x[0] ** 3 + u[0]]),
                         None, states=["x", "v"], inputs=["u"], outputs=["x", "v"])


DUFFING = {"k": 4.0, "c": 0.6, "e": 2.0}


def duffing_record(seed=None, dt=DT, duration=20.0):
    t = np.arange(0.0, duration + dt / 2, dt)
    u = 3.0 * np.sign(np.sin(0.9 * t)) * (t > 0.5)
    y = control.input_output_response(duffing(DUFFING), t, u, [0.0, 0.0], solve_ivp_kwargs={
        "rtol": 1e-11, "atol": 1e-12, "max_step": dt / 4}).outputs
    if seed is not None:
        y = y + 0.01 * np.random.default_rng(seed).standard_normal(y.shape)
    return us.FlightData(t, {"u": u}, {"x": y[0], "v": y[1]})


def _complex_rk4(p, t, u, h):
    """Runge-Kutta 4 with inputs linear between samples, in complex arithmetic (the reference)."""
    x = np.zeros(2, complex)
    out = [x]
    for k in range(t.size - 1):
        um = 0.5 * (u[k] + u[k + 1])
        f = lambda xx, uu: np.array([xx[1], -p["k"] * xx[0] - p["c"] * xx[1]  # noqa: E731
                                     - p["e"] * xx[0] ** 3 + uu])
        k1 = f(x, u[k])
        k2 = f(x + h / 2 * k1, um)
        k3 = f(x + h / 2 * k2, um)
        k4 = f(x + h * k3, u[k + 1])
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(x)
    return np.array(out)


def test_runge_kutta_is_fourth_order_against_an_adaptive_integrator():
    # reference: control.input_output_response at rtol 1e-11; halving the step
    # divides a fourth-order method's error by about 16
    data = duffing_record(dt=0.1)
    errors = []
    for refine in (1, 2):
        t = np.arange(0.0, 20.0 + 0.05 / refine, 0.1 / refine)
        u = np.interp(t, data.time, data.inputs["u"])
        y = simulate_columns(Columns([duffing(DUFFING)]), t, u[:, None], np.zeros((2, 1)))
        errors.append(np.max(np.abs(y[::refine, 0, 0] - data.outputs["x"])))
    assert errors[0] < 1e-3 * np.ptp(data.outputs["x"])
    assert 12.0 < errors[0] / errors[1] < 20.0


def test_batched_columns_equal_one_by_one_and_closures():
    # the batched evaluation against each model's own (closures cannot batch)
    t = np.arange(0.0, 5.0, DT)
    u = np.sin(t)[:, None]
    values = [{"k": 4.0 + i, "c": 0.6, "e": 2.0 - i} for i in range(3)]
    batched = Columns([duffing(v) for v in values])
    x0 = np.full((2, 3), 0.1)
    assert batched.keep_batch(0.0, x0, np.ones((1, 3)))
    one = Columns([duffing_closure(v) for v in values])
    assert not one.keep_batch(0.0, x0, np.ones((1, 3)))
    np.testing.assert_allclose(simulate_columns(batched, t, u, x0),
                               simulate_columns(one, t, u, x0), rtol=1e-13, atol=1e-15)


def test_aircraft_columns_batched_equal_the_models_one_by_one():
    # reference: python-control's own sys.dynamics / sys.output of each model, and
    # the per-column integration (the path of models that cannot batch); the
    # batched functions sum in the same order, so they agree to the bit
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"), {**EXTRA, "CD_de2": 0.4})
    trim = builder.trim()
    rng = np.random.default_rng(3)
    models = [builder({"Cm_q": -9.0 - i, "CL_alpha2": -3.0 + 0.5 * i, "CD0": 0.05 + 0.01 * i})
              for i in range(5)]
    x = np.array(trim.state)[:, None] + np.array([5.0, 0.1, 0.2, 0.1])[:, None] * rng.uniform(
        -1.0, 1.0, (4, 5))
    u = np.array([trim.elevator, trim.thrust])[:, None] + np.array([0.05, 300.0])[:, None] * (
        rng.uniform(-1.0, 1.0, (2, 5)))
    batched = Columns(models)
    assert batched.keep_batch(0.0, x, u)
    rhs, out = batched.rhs(0.0, x, u), batched.out(0.0, x, u)
    for j, sys in enumerate(models):
        xj, uj = x[:, j], u[:, j]
        np.testing.assert_array_equal(rhs[:, j], sys.dynamics(0.0, xj, uj))
        np.testing.assert_array_equal(out[:, j], sys.output(0.0, xj, uj))
    t = np.arange(0.0, 10.0, DT)
    inputs = np.column_stack([trim.elevator + 0.05 * np.sin(t), np.full(t.size, trim.thrust)])
    x0 = np.repeat(np.array(trim.state)[:, None], 5, axis=1)
    one = Columns(models, vectorised=False)
    np.testing.assert_array_equal(simulate_columns(batched, t, inputs, x0),
                                  simulate_columns(one, t, inputs, x0))


def test_riccati_columns_against_scipy_one_by_one(monkeypatch):
    # reference: scipy.linalg.solve_discrete_are (QZ) column by column
    rng = np.random.default_rng(5)
    m, n, n_out = 6, 4, 3
    a = rng.normal(size=(m, n, n))
    phi = 0.95 * a / np.max(np.abs(np.linalg.eigvals(a)), axis=1)[:, None, None]  # stable
    phi[0, 0, 0] += 0.2  # one column with a mode outside the unit circle, detectable
    c = rng.normal(size=(m, n_out, n))
    f = rng.normal(size=(m, n, n)) * 0.1
    q = f @ np.swapaxes(f, 1, 2)
    r2 = rng.uniform(0.01, 1.0, (m, n_out))
    reference = np.array([scipy.linalg.solve_discrete_are(phi[j].T, c[j].T, q[j], np.diag(r2[j]))
                          for j in range(m)])
    scale = np.max(np.abs(reference), axis=(1, 2))[:, None, None]
    assert np.max(np.abs(riccati_columns(phi, c, q, r2) - reference) / scale) < 1e-10
    monkeypatch.setattr(_nonlinear, "RICCATI_MAX_DOUBLINGS", 1)  # none converges: QZ for all
    np.testing.assert_array_equal(riccati_columns(phi, c, q, r2), reference)


def test_difference_sensitivities_against_the_complex_step_and_a_second_step():
    # reference: the complex-step derivative of a Runge-Kutta 4 written here
    data = duffing_record(dt=0.05)
    start = {"k": 4.2, "c": 0.5, "e": 1.8}
    layout_sens = []
    for step in (1e-6, 1e-5):
        problem = _set_up(checked_request(duffing, start, data, None, None, None,
                                   us.OutputErrorOptions(fd_step=step)))
        layout_sens.append(problem.evaluator.responses(problem.start)[0][1])
    u = data.inputs["u"]
    for i, name in enumerate(start):
        p = {k: complex(v) for k, v in start.items()}
        p[name] += 1e-30j
        exact = _complex_rk4(p, data.time, u, DT).imag / 1e-30
        scale = np.max(np.abs(exact))
        for s in layout_sens:
            assert np.max(np.abs(s[:, :, i] - exact)) < 1e-7 * scale
    assert np.max(np.abs(layout_sens[0] - layout_sens[1])) < 1e-7 * np.max(np.abs(
        layout_sens[0]))


def test_noise_free_duffing_is_recovered_exactly():
    # reference: the record of the adaptive integrator; the estimate differs only
    # by Runge-Kutta 4's discretisation (3e-5 at 20 samples per second, 1e-6 at 50)
    fit = us.output_error(duffing, {"k": 3.0, "c": 1.0, "e": 1.0},
                          duffing_record(dt=0.02, duration=10.0))
    assert fit.success
    for k, v in DUFFING.items():
        assert abs(fit.params[k] - v) < 1e-5 * abs(v)


def aircraft_record(seed, amplitude=0.08, dt=DT, n=601):
    """A 3-2-1-1-like elevator input about trim, simulated by python-control's integrator."""
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"), EXTRA)
    trim = builder.trim()
    t = np.arange(n) * dt
    de = np.zeros(n)
    for lo, hi, sign in ((1, 2, -1), (2, 3, 1), (8, 9, -0.6), (15, 16, 0.6)):
        de[(t > lo) & (t <= hi)] = sign * amplitude
    de += trim.elevator
    thrust = np.full(n, trim.thrust)
    sys = builder({})
    y = control.input_output_response(sys, t, [de, thrust], trim.state, solve_ivp_kwargs={
        "rtol": 1e-10, "atol": 1e-12, "max_step": dt / 4}).outputs
    names = list(sys.output_labels)
    rng = None if seed is None else np.random.default_rng(seed)
    outputs = {k: y[names.index(k)] + (0.0 if rng is None else s * rng.standard_normal(n))
               for k, s in SIGMA.items()}
    return us.FlightData(t, {"elevator": de, "thrust": thrust}, outputs,
                         initial_state=dict(zip(sys.state_labels, trim.state)))


def test_large_alpha_excursion_recovered_within_its_bounds(tmp_path):
    # reference: the truth of a record simulated by control.input_output_response, in
    # which alpha swings by 0.17 rad; the linear model's response misses it by far
    data = aircraft_record(1)
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"), EXTRA, names=ESTIMATED)
    truth = builder.values()
    fit = us.output_error(builder, {k: 1.2 * v + 0.01 for k, v in truth.items()}, data)
    assert fit.success, fit.message
    z = np.array([(fit.params[k] - truth[k]) / fit.std[k] for k in ESTIMATED])
    assert np.all(np.abs(z) < 4.0) and np.mean(z**2) < 3.0, z
    clean = aircraft_record(None)
    assert np.ptp(clean.outputs["alpha"]) > 0.15
    linear = us.LongitudinalModel(us.navion("complete"), "quasisteady").statespace(["alpha"])
    de = clean.inputs["elevator"] - clean.inputs["elevator"][0]
    alpha = control.forced_response(linear, clean.time, de).outputs
    miss = np.max(np.abs(alpha - (clean.outputs["alpha"] - clean.outputs["alpha"][0])))
    assert miss > 5 * SIGMA["alpha"] and miss > 0.05 * np.ptp(clean.outputs["alpha"])
    # the result's other fields: the diagnostics fit each output to its noise (the
    # record's SIGMA), save and load
    assert set(fit.diagnostics.outputs) == set(SIGMA)
    for k, s in SIGMA.items():
        assert fit.diagnostics.rms_error[k] == pytest.approx(s, rel=0.1), k
    path = tmp_path / "fit.json"
    fit.save(path)
    assert us.OutputErrorResult.load(path) == fit
    assert fit.extra.builds > 2 * len(ESTIMATED) and not fit.extra.affine_model
    table = fit.fit_statistics()
    assert list(table.index) == ESTIMATED
    assert table[("std", "")].tolist() == [fit.std[k] for k in ESTIMATED]


def test_noise_free_aircraft_is_recovered_exactly():
    # reference: the truth. The record is the model's own discretisation (Runge-Kutta 4
    # on the samples), so that the estimate must be the truth to rounding; against
    # the adaptive integrator's record it is off by Runge-Kutta 4's error (8e-5 on
    # CL_alpha2, a tenth of a percent of its standard deviation in the noisy case)
    names = ["CL_alpha", "CL_alpha2", "Cm_alpha", "Cm_alpha2", "Cm_q", "Cm_de"]
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"), EXTRA, names=names)
    truth = builder.values()
    clean = aircraft_record(None, n=301)
    u = np.column_stack([clean.inputs["elevator"], clean.inputs["thrust"]])
    y = simulate_columns(Columns([builder({})]), clean.time, u,
                         np.array(builder.trim().state)[:, None])[:, :, 0]
    outputs = {k: y[:, i] for i, k in enumerate(us.NonlinearLongitudinalBuilder(
        us.navion("complete")).output_units) if k in SIGMA}
    data = us.FlightData(clean.time, dict(clean.inputs), outputs,
                         initial_state=clean.initial_state)
    fit = us.output_error(builder, {k: 1.1 * v for k, v in truth.items()}, data)
    assert fit.success, fit.message
    for k in names:
        assert abs(fit.params[k] - truth[k]) < 1e-8 * abs(truth[k]), k


def test_nonlinear_refusals():
    data = duffing_record(dt=0.1)
    with pytest.raises(TypeError, match=r"input_noise\['u'\] must be a ShapingFilter"):
        us.filter_error(duffing, DUFFING, data, process_noise={"x": 0.1},
                        input_noise={"u": object()})
    with pytest.raises(ValueError, match="input_noise"):  # an input the model lacks
        us.filter_error(duffing, DUFFING, data, process_noise={"x": 0.1},
                        input_noise={"w_gust": us.ShapingFilter(us.DrydenFilterBuilder(
                            us.navion(), 150.0), {"sigma_w": 1.0})})
    with pytest.raises(ValueError, match="process_noise"):
        us.filter_error(duffing, DUFFING, data, process_noise={"nope": 0.1})

    def switching(p):
        return duffing(p) if p["k"] == 4.0 else control.ss(-1.0, 1.0, [[1.0], [0.0]],
                                                           [[0.0], [0.0]], states=["x"])
    with pytest.raises(TypeError, match="NonlinearIOSystem"):
        us.output_error(switching, DUFFING, data)


def _missing_parameter(p):
    """duffing without ``e`` in its params (its right-hand side reads ``p["e"]``)."""
    return duffing({k: p[k] for k in ("k", "c")})


def _missing_attribute(p):
    """A system whose right-hand side reads an attribute its params do not have."""
    return control.nlsys(lambda t, x, u, q: q.missing, None, states=["x", "v"], inputs=["u"],
                         outputs=["x", "v"], params=dict(p))


@pytest.mark.parametrize("builder, raised", [(_missing_parameter, "KeyError: 'e'"),
                                             (_missing_attribute, "AttributeError")])
def test_a_model_whose_functions_cannot_run_is_refused_naming_the_builder(builder, raised):
    # before: the raw KeyError from deep inside the integrator (output_error) or
    # the filter's "initial: the model's response ... is not finite"
    data = duffing_record(dt=0.1)
    for estimate, options in ((us.output_error, {}),
                              (us.filter_error, {"process_noise": {"v": 0.01}})):
        with pytest.raises(TypeError, match=r"builder must return systems whose updfcn .*"
                                            + raised):
            estimate(builder, {"k": 4.0, "c": 0.6}, data, **options)


def test_predict_a_nonlinear_estimate_on_another_record():
    # reference: the other record simulated by control.input_output_response
    fit = us.output_error(duffing, {"k": 3.0, "c": 1.0, "e": 1.0}, duffing_record(0))
    t = np.arange(0.0, 10.0, DT)
    u = 2.0 * np.sin(1.3 * t)
    y = control.input_output_response(duffing(DUFFING), t, u, [0.0, 0.0], solve_ivp_kwargs={
        "rtol": 1e-11, "atol": 1e-12, "max_step": DT / 4}).outputs
    check = us.predict(fit, duffing, us.FlightData(t, {"u": u}, {"x": y[0], "v": y[1]}))
    assert check.theil[0]["x"] < 0.01 and check.r_squared[0]["x"] > 0.999


def test_initial_state_and_state_constant_estimated_for_a_nonlinear_model():
    # reference: the truth of a noise-free record (Runge-Kutta 4 at 50 Hz against the
    # adaptive integrator: 1e-6) started at x0 = (0.3, -0.2) with a constant 0.5 on v'
    t = np.arange(0.0, 10.0, 0.02)
    u = 3.0 * np.sign(np.sin(0.9 * t))
    biased = control.nlsys(lambda tt, x, uu, p: _duffing_rhs(tt, x, uu, p) + [0.0, 0.5],
                           None, params=DUFFING, states=["x", "v"], inputs=["u"],
                           outputs=["x", "v"])
    y = control.input_output_response(biased, t, u, [0.3, -0.2], solve_ivp_kwargs={
        "rtol": 1e-11, "atol": 1e-12, "max_step": 0.005}).outputs
    data = us.FlightData(t, {"u": u}, {"x": y[0], "v": y[1]})
    fit = us.output_error(duffing, {"k": 3.5, "c": 0.8, "e": 1.5}, data,
                          estimate=us.Nuisance(initial_state=True, state_bias=["v"]))
    assert fit.success, fit.message
    for k, v in DUFFING.items():
        assert abs(fit.params[k] - v) < 1e-4 * v, k
    np.testing.assert_allclose(fit.initial_states[0], [0.3, -0.2], atol=1e-5)
    assert fit.state_biases["v"] == pytest.approx(0.5, abs=1e-5)


def test_a_model_of_one_column_only_is_integrated_column_by_column():
    # reference: the broadcasting model of the same equations, batched
    def scalar_rhs(t, x, u, p):  # float() refuses a column of states
        return np.array([float(x[1]), -p["k"] * float(x[0]) - p["c"] * float(x[1])
                         - p["e"] * float(x[0]) ** 3 + float(u[0])])

    def scalar(p):
        return control.nlsys(scalar_rhs, None, params=dict(p), states=["x", "v"],
                             inputs=["u"], outputs=["x", "v"])
    values = [{"k": 4.0 + i, "c": 0.6, "e": 2.0} for i in range(3)]
    t = np.arange(0.0, 2.0, DT)
    x0 = np.full((2, 3), 0.1)
    one = Columns([scalar(v) for v in values])
    assert not one.keep_batch(0.0, x0, np.ones((1, 3)))
    np.testing.assert_allclose(simulate_columns(one, t, np.sin(t)[:, None], x0),
                               simulate_columns(Columns([duffing(v) for v in values]), t,
                                                np.sin(t)[:, None], x0), rtol=1e-13)


def test_filter_error_batched_equals_one_column_at_a_time():
    # reference: the same iterations with models whose functions are new closures at
    # every build (they cannot batch: every column integrated and filtered on its
    # own, each model's functions called one state vector at a time); the
    # aircraft's functions sum in one order for both, so they agree to the bit
    names = ["CL_alpha2", "Cm_q"]
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"), EXTRA, names=names)

    def one_by_one(params):
        sys = builder(params)
        f, g = sys.updfcn, sys.outfcn
        return control.nlsys(lambda t, x, u, p: f(t, x, u, p), lambda t, x, u, p: g(t, x, u, p),
                             params=sys.params, states=sys.state_labels,
                             inputs=sys.input_labels, outputs=sys.output_labels)

    data = aircraft_record(4, n=201)
    start = {k: 1.1 * v for k, v in builder.values().items()}
    fits = [us.filter_error(b, start, data, process_noise={"alpha": 0.01, "q": 0.02},
                            options=us.OutputErrorOptions(max_iterations=3))
            for b in (builder, one_by_one)]
    assert fits[0].iterations == fits[1].iterations == 3
    assert fits[0].history == fits[1].history
    assert fits[0].params == fits[1].params and fits[0].noise_cov == fits[1].noise_cov
    assert fits[0].process_noise == fits[1].process_noise


def test_a_builder_whose_functions_cannot_run_or_that_turns_linear_is_refused():
    # the builder contract (module notes), at the face: functions that read a
    # parameter their system's params lack are refused whatever the values, and
    # so is a later build that is no nonlinear system (here the perturbed k)
    data = duffing_record(duration=2.0)

    def missing(p):
        return control.nlsys(lambda t, x, u, q: np.array([x[1], -q["k"] * x[0] + u[0]]), None,
                             params={"c": p["k"]}, states=["x", "v"], inputs=["u"],
                             outputs=["x", "v"])
    with pytest.raises(TypeError, match=r"builder must return systems whose updfcn and outfcn "
                                        r"take .*raise KeyError: 'k'"):
        us.output_error(missing, {"k": 4.0}, data)

    def turns_linear(p):
        if p["k"] == 4.0:
            return duffing({**DUFFING, "k": p["k"]})
        return control.ss([[0.0, 1.0], [-p["k"], -0.6]], [[0.0], [1.0]], np.eye(2),
                          np.zeros((2, 1)), states=["x", "v"], inputs=["u"], outputs=["x", "v"])
    with pytest.raises(TypeError, match=r"builder must return a control\.NonlinearIOSystem each "
                                        r"time \(its first model was one\); got StateSpace"):
        us.output_error(turns_linear, {"k": 4.0}, data)


def test_a_diverging_start_is_refused_naming_initial():
    # a softening spring of negative stiffness, x'' = 4 x + 2 x^3 - 0.6 x' + u: the
    # duffing record's input drives it past any bound in finite time (x^3), so its
    # response at the start is not finite whichever estimator simulates it
    data = duffing_record(dt=0.1, duration=4.0)
    escaping = {"k": -4.0, "c": 0.6, "e": -2.0}
    with pytest.raises(ValueError, match=r"^initial: the starting model's response overflows "
                                         r"\(the nonlinear model's response is not finite"):
        us.output_error(duffing, escaping, data)
    with pytest.raises(ValueError, match=r"^initial: the model's simulation at the start values "
                                         "is not finite"):
        us.filter_error(duffing, escaping, data, process_noise={"v": 0.01})


def _nonlinear_lag(p):
    """x' = -a x + b u as a control.nlsys."""
    return control.nlsys(lambda t, x, u, q: -q["a"] * x + q["b"] * u, None, params=dict(p),
                         states=["x"], inputs=["u"], outputs=["x"])


def test_a_trial_step_to_a_diverging_model_is_a_failed_step():
    # reference: the linear lag's response by control.forced_response (a = 1, b = 2).
    # From a = 20 the model's response is about b u / a, its sensitivity to a about
    # -b u / a^2: the first Gauss-Newton steps go to a of -400 to -880, lags growing
    # as exp(|a| t) whose responses overflow over the 5 s. Each such trial is a failed
    # step (damped further), not an error, and the fit reaches the truth.
    t = np.arange(0.0, 5.0, 0.05)
    u = np.sign(np.sin(0.7 * t))
    y = control.forced_response(control.ss([[-1.0]], [[2.0]], [[1.0]], [[0.0]]), t, u).outputs
    fit = us.output_error(_nonlinear_lag, {"a": 20.0, "b": 2.0},
                          us.FlightData(t, {"u": u}, {"x": y}))
    assert fit.success, fit.message
    assert fit.params["a"] == pytest.approx(1.0, rel=1e-6)
    assert fit.params["b"] == pytest.approx(2.0, rel=1e-6)


def test_a_filter_without_a_riccati_solution_at_the_start_is_refused_naming_initial():
    # x' = -a x + b u measured, w' = c w unmeasured and unstable (c > 0) and driven by
    # process noise: no gain can keep the error of w bounded (the pair (Phi, C) is not
    # detectable), so the Riccati equation has no stabilising solution (scipy's
    # solve_discrete_are: "Failed to find a finite solution"), though the model's own
    # response, with w(0) = 0, is finite
    def hidden_growth(p):
        return control.nlsys(lambda t, x, u, q: np.array([-q["a"] * x[0] + q["b"] * u[0],
                                                          q["c"] * x[1]]),
                             lambda t, x, u, q: x[:1], params=dict(p), states=["x", "w"],
                             inputs=["u"], outputs=["x"])

    t = np.arange(0.0, 5.0, 0.05)
    u = np.sign(np.sin(0.7 * t))
    y = control.forced_response(control.ss([[-1.0]], [[2.0]], [[1.0]], [[0.0]]), t, u).outputs
    data = us.FlightData(t, {"u": u}, {"x": y + 0.01 * np.cos(17 * t)})
    with pytest.raises(ValueError, match=r"^initial: the filter fails at the start values"):
        us.filter_error(hidden_growth, {"a": 1.2, "b": 1.8, "c": 0.1}, data,
                        process_noise={"w": 0.1})


def test_a_model_with_a_parameter_that_is_no_number_is_fitted_column_by_column():
    # a text entry in sys.params cannot be stacked over the columns: each model's functions
    # run on their own; reference: the noise-free record's truth, as for the batched
    # duffing (test_noise_free_duffing_is_recovered_exactly; Runge-Kutta 4 at 20 samples
    # per second: 3e-5)
    def labelled(p):
        return control.nlsys(_duffing_rhs, None, params={**p, "label": "duffing"},
                             states=["x", "v"], inputs=["u"], outputs=["x", "v"])

    _recovers_the_duffing(labelled)


def _recovers_the_duffing(builder):
    """output_error of `builder` from (3, 1, 1) on the 10 s noise-free record: the truth."""
    fit = us.output_error(builder, {"k": 3.0, "c": 1.0, "e": 1.0},
                          duffing_record(dt=0.05, duration=10.0))
    assert fit.success, fit.message
    for k, v in DUFFING.items():
        assert abs(fit.params[k] - v) < 1e-4 * abs(v)


def test_functions_whose_batch_differs_from_the_columns_are_evaluated_one_by_one():
    # k - mean(k) is 0 for one model but not for a batch of columns of other k (at any state,
    # the start's zero included): the check of the batch against the models one by one
    # rejects it, and the model is the duffing oscillator; reference: the noise-free
    # record's truth, as for the batched
    # duffing (test_noise_free_duffing_is_recovered_exactly; Runge-Kutta 4 at 20 samples per
    # second: 3e-5)
    def averaging_rhs(t, x, u, p):
        return np.array([x[1], -p["k"] * x[0] - p["c"] * x[1] - p["e"] * x[0] ** 3 + u[0]
                         + (p["k"] - np.mean(p["k"]))])

    def averaging(p):
        return _oscillator(averaging_rhs, p)

    values = [{"k": 4.0 + i, "c": 0.6, "e": 2.0} for i in range(3)]
    assert not Columns([averaging(v) for v in values]).keep_batch(
        0.0, np.zeros((2, 3)), np.zeros((1, 3)))
    _recovers_the_duffing(averaging)


def test_a_batch_that_differs_only_off_the_start_is_not_kept():
    # k enters as mean(k) x: for one model the Duffing oscillator, for a batch of columns
    # their mean k times x, which vanishes at the start x = 0 where the batch was compared.
    # Before, the batch was kept, every column saw the mean k, and the fit stopped with
    # "the data do not identify k". Reference: the same fit of the plain Duffing builder.
    def mean_k(t, x, u, p):
        return np.array([x[1], -np.mean(p["k"]) * x[0] - p["c"] * x[1] - p["e"] * x[0] ** 3
                         + u[0]])

    def builder(p):
        return _oscillator(mean_k, p)

    data, start = duffing_record(dt=0.05, duration=10.0), {"k": 3.0, "c": 1.0, "e": 1.0}
    fit, plain = us.output_error(builder, start, data), us.output_error(duffing, start, data)
    assert fit.success and plain.success, (fit.message, plain.message)
    for k, v in plain.params.items():
        assert fit.params[k] == pytest.approx(v, rel=1e-9), k
