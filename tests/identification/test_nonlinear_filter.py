"""filter_error (and output_error) of nonlinear builders against independent results.

References, each independent of the package's nonlinear path:
- the package's linear estimators (exact first-order-hold sampling, the
  sensitivity equations, the linear filter) on the same linear model written
  as a ``control.nlsys``;
- the truth of a record simulated here with known process noise: Runge-Kutta 4
  on a grid ten times finer, unit-intensity white noise held over each substep;
- on noise-free data the filter-error estimate is the output-error one (the
  innovations vanish at the model that reproduces the data, whatever the gain):
  the nonlinear output_error, its own iteration and convergence test.
"""

import control
import numpy as np
import pytest
from test_nonlinear import DT, EXTRA, SIGMA, aircraft_record

from unsteady_ss.identification._nonlinear import Columns, simulate_columns

import unsteady_ss as us


def linear_rhs(t, x, u, p):
    """``A x + B u`` for one column or many (``A`` of shape (n, n) or (n, n, m))."""
    return (np.einsum("ij...,j...->i...", p["a"], x)
            + np.einsum("ij...,j...->i...", p["b"], u))


def test_linear_model_as_nlsys_matches_the_linear_estimators():
    # reference: output_error and filter_error of the same model as a control.StateSpace
    # (exact first-order-hold sampling); Runge-Kutta 4 at 50 Hz differs by ~1e-9
    from test_filter_error import SP_TRUTH, short_period, short_period_record

    def as_nlsys(p):  # x' = A x + B u, the matrices in sys.params (broadcast over columns)
        lin = short_period(p)
        return control.nlsys(linear_rhs, None, params={"a": lin.A, "b": lin.B},
                             states=["alpha", "q"], inputs=["elevator"], outputs=["alpha", "q"])

    data = short_period_record(3)
    start = {k: 0.8 * v for k, v in SP_TRUTH.items()}
    linear = us.output_error(short_period, start, data)
    nonlinear = us.output_error(as_nlsys, start, data)  # a record in turbulence: both fail
    assert nonlinear.message == linear.message  # the same way (the response below the noise)
    for k in SP_TRUTH:
        assert abs(nonlinear.params[k] - linear.params[k]) < 1e-3 * linear.std[k]
        assert nonlinear.std[k] == pytest.approx(linear.std[k], rel=1e-4)
    noise = {"alpha": 0.01, "q": 0.01}
    fe_linear = us.filter_error(short_period, start, data, process_noise=noise)
    fe_nonlinear = us.filter_error(as_nlsys, start, data, process_noise=noise)
    assert fe_nonlinear.success, fe_nonlinear.message
    for k, s in fe_linear.std.items():
        value = fe_linear.params.get(k, fe_linear.process_noise.get(k[2:-1]))
        other = fe_nonlinear.params.get(k, fe_nonlinear.process_noise.get(k[2:-1]))
        if value is not None:
            assert abs(other - value) < 0.02 * s, k
        assert fe_nonlinear.std[k] == pytest.approx(s, rel=0.02), k
    np.testing.assert_allclose(fe_nonlinear.kalman_gain, fe_linear.kalman_gain, rtol=1e-4)


def process_noise_record(seed, f, dt=DT, n=601, sub=10, *, delay=0.0, dx0=None, bias=None):
    """The aircraft in process noise F w: Runge-Kutta 4 at dt/sub, w held over each substep
    with variance 1/(dt/sub) (white noise of unit intensity), then measurement noise.

    `delay` [s] delays the elevator (linear between samples, held before the record),
    `dx0` {state: offset} moves the initial state off the trim (the record's own
    initial_state stays the trim), `bias` {output: value} is added to the measurements.
    """
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"), EXTRA)
    sys, trim = builder({}), builder.trim()
    clean = aircraft_record(None, dt=dt, n=n)
    de, thrust = clean.inputs["elevator"], clean.inputs["thrust"]
    rng = np.random.default_rng(seed)
    scale = np.array([f.get(s, 0.0) for s in sys.state_labels])
    h = dt / sub
    x = np.array(trim.state) + [(dx0 or {}).get(s, 0.0) for s in sys.state_labels]
    states = [x]
    elevator = lambda tt: np.interp(tt - delay, clean.time, de)  # noqa: E731
    for k in range(n - 1):
        for i in range(sub):
            t0 = clean.time[k] + i * h
            u0, u1 = np.array([elevator(t0), thrust[k]]), np.array([elevator(t0 + h), thrust[k]])
            w = scale * rng.standard_normal(4) / np.sqrt(h)
            rhs = lambda xx, uu: sys.updfcn(0.0, xx, uu, sys.params) + w  # noqa: E731
            um = 0.5 * (u0 + u1)
            k1 = rhs(x, u0)
            k2 = rhs(x + h / 2 * k1, um)
            k3 = rhs(x + h / 2 * k2, um)
            k4 = rhs(x + h * k3, u1)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        states.append(x)
    states = np.array(states).T
    y = sys.outfcn(0.0, states, np.array([elevator(clean.time), thrust]), sys.params)
    names = list(sys.output_labels)
    outputs = {k: y[names.index(k)] + (bias or {}).get(k, 0.0) + s * rng.standard_normal(n)
               for k, s in SIGMA.items()}
    return us.FlightData(clean.time, dict(clean.inputs), outputs,
                         initial_state=clean.initial_state,
                         input_delays={"elevator": delay} if delay else None)


F_TRUE = {"alpha": 0.01, "q": 0.02}


def test_filter_error_recovers_the_process_noise_of_a_nonlinear_model():
    # reference: the truth of a record simulated with known F (process_noise_record)
    names = ["CL_alpha", "Cm_alpha", "Cm_alpha2", "Cm_q", "Cm_de"]
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"), EXTRA, names=names)
    truth = builder.values()
    data = process_noise_record(2, F_TRUE, n=401)
    fit = us.filter_error(builder, {k: 1.1 * v for k, v in truth.items()}, data,
                          process_noise={k: 0.005 for k in F_TRUE})
    assert fit.success, fit.message
    for k in names:
        assert abs(fit.params[k] - truth[k]) < 4.0 * fit.std[k], k
    for k, v in F_TRUE.items():
        assert abs(fit.process_noise[k] - v) < 4.0 * fit.std[f"F[{k}]"], k
    assert fit.filter_states == ("V", "alpha", "q", "theta")
    assert us.FilterErrorResult.from_dict(fit.to_dict()) == fit


def test_noise_free_nonlinear_filter_error_converges_to_output_error():
    # reference: the nonlinear output_error on the same noise-free record (the model's own
    # Runge-Kutta 4 on the samples), which reproduces it to rounding in 4 iterations.
    # The likelihood has no minimum in F and R there (ln det B falls without end, each
    # scoring step halving them): the iteration ends on the innovations fitted to
    # rounding (measured: 25 iterations, 2.2 s CPU, estimates within 1e-9 relative)
    names = ["CL_alpha", "CL_alpha2", "Cm_alpha", "Cm_alpha2", "Cm_q", "Cm_de"]
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"), EXTRA, names=names)
    clean = aircraft_record(None, n=301)
    u = np.column_stack([clean.inputs["elevator"], clean.inputs["thrust"]])
    y = simulate_columns(Columns([builder({})]), clean.time, u,
                         np.array(builder.trim().state)[:, None])[:, :, 0]
    labels = list(builder({}).output_labels)
    data = us.FlightData(clean.time, dict(clean.inputs),
                         {k: y[:, labels.index(k)] for k in SIGMA},
                         initial_state=clean.initial_state)
    start = {k: 1.1 * v for k, v in builder.values().items()}
    oe = us.output_error(builder, start, data)
    fit = us.filter_error(builder, start, data, process_noise={"alpha": 0.01, "q": 0.01})
    assert oe.success and fit.success, (oe.message, fit.message)
    assert fit.message == "converged: the model reproduces the data to rounding"
    assert fit.iterations < us.OutputErrorOptions().max_iterations
    for k in names:
        assert fit.params[k] == pytest.approx(oe.params[k], rel=1e-8), k
    for k, v in fit.diagnostics.rms_error.items():  # the innovations at rounding
        assert v < 1e-9 * np.sqrt(np.mean(data.outputs[k] ** 2)), k


def test_a_builder_refusing_a_difference_step_beside_the_estimate_fails_the_bounds():
    # x' = a x + b u + w (Euler, process noise 0.3), measured in noise 0.02. The same fit
    # with a builder that refuses a below the estimate less 1e-9: the iteration never
    # steps there, but the bounds' central differences do. Before: TypeError "cannot
    # unpack non-iterable NoneType" from the result; now the estimate with success=False.
    dt, rng = 0.05, np.random.default_rng(1)
    t = np.arange(0.0, 30.0, dt)
    u = np.sign(np.sin(0.7 * t))
    x = np.zeros(t.size)
    for k in range(t.size - 1):
        x[k + 1] = x[k] + dt * (-x[k] + 2.0 * u[k]) + np.sqrt(dt) * 0.3 * rng.standard_normal()
    data = us.FlightData(t, {"u": u}, {"x": x + 0.02 * rng.standard_normal(t.size)})

    def rhs(t, x, u, p):
        return p["a"] * x + p["b"] * u

    def builder(limit):
        def build(p):
            if p["a"] < limit:
                raise ValueError("a is below its limit")
            return control.nlsys(rhs, None, params=dict(p), states=["x"], inputs=["u"],
                                 outputs=["x"])
        return build

    start, noise = {"a": -0.8, "b": 1.5}, {"x": 0.1}
    free = us.filter_error(builder(-np.inf), start, data, process_noise=noise)
    assert free.success, free.message
    a = free.params["a"]
    edge = us.filter_error(builder(a - 1e-9 * abs(a)), start, data, process_noise=noise)
    assert not edge.success
    assert edge.message == "stopped: the filter fails beside the estimate"
    assert edge.params["a"] == pytest.approx(a, rel=1e-12)
    assert np.isnan(edge.std["a"])


def _first_order_record(seed=1):
    """x' = -x + 2 u + w (Euler, process noise 0.3), measured in noise 0.02."""
    dt, rng = 0.05, np.random.default_rng(seed)
    t = np.arange(0.0, 20.0, dt)
    u = np.sign(np.sin(0.7 * t))
    x = np.zeros(t.size)
    for k in range(t.size - 1):
        x[k + 1] = x[k] + dt * (-x[k] + 2.0 * u[k]) + np.sqrt(dt) * 0.3 * rng.standard_normal()
    return us.FlightData(t, {"u": u}, {"x": x + 0.02 * rng.standard_normal(t.size)})


def _first_order_nlsys(p):
    return control.nlsys(lambda t, x, u, q: q["a"] * x + q["b"] * u, None, params=dict(p),
                         states=["x"], inputs=["u"], outputs=["x"])


FIRST_START, FIRST_NOISE = {"a": -0.5, "b": 1.0}, {"x": 0.1}


def test_a_builder_refusing_every_step_stops_without_success_at_the_start():
    # the builder takes a move of one parameter (each difference column moves one) but not
    # of both, as every damped trial does: no damped step lowers the cost
    def one_at_a_time(p):
        if p["a"] != FIRST_START["a"] and p["b"] != FIRST_START["b"]:
            raise ValueError("a and b moved together")
        return _first_order_nlsys(p)

    fit = us.filter_error(one_at_a_time, FIRST_START, _first_order_record(),
                          process_noise=FIRST_NOISE)
    assert not fit.success
    assert fit.message.startswith("stopped: no damped step lowers the cost")
    assert fit.iterations == 0 and dict(fit.params) == FIRST_START


def test_a_shaping_filter_refusing_a_difference_step_at_the_start_is_refused_naming_initial():
    # the lag's builder refuses s above its start: the start's forward difference column
    # in s is refused, so the start has no scoring
    def lag(p):
        if p["s"] > 0.3:
            raise ValueError("s above 0.3 refused")
        return control.ss([[-p["r"]]], [[p["s"]]], [[1.0]], [[0.0]], states=["w_lag"],
                          inputs=["n"], outputs=["w"])

    def model(p):
        return control.nlsys(lambda t, x, u, q: q["a"] * x + q["b"] * u[0] + u[1], None,
                             params=dict(p), states=["x"], inputs=["u", "w"], outputs=["x"])

    shaping = us.ShapingFilter(lag, {"r": 0.5, "s": 0.3})
    with pytest.raises(ValueError, match=r"^initial: the filter fails at the start values"):
        us.filter_error(model, FIRST_START, _first_order_record(), input_noise={"w": shaping})


def test_a_filter_failing_beside_an_accepted_step_stops_without_success(monkeypatch):
    # the filter's difference columns made to fail (not finite) from the first trial on
    # (after the start's point; the simulations that set the noise's start are left):
    # the trial's cost is lower, so it is taken, but it has no scoring to go on with
    from unsteady_ss.identification import _nonlinear_filter

    real, calls = _nonlinear_filter._evaluate, []

    def failing_beside(problem, vectors, simulated=False):
        out = real(problem, vectors, simulated)
        if simulated or out is None:
            return out
        calls.append(len(vectors))
        if len(calls) == 1:
            return out
        return [out[0][0]] + [None] * (len(vectors) - 1), out[1]

    monkeypatch.setattr(_nonlinear_filter, "_evaluate", failing_beside)
    fit = us.filter_error(_first_order_nlsys, FIRST_START, _first_order_record(),
                          process_noise=FIRST_NOISE)
    assert not fit.success
    assert fit.message == "stopped: the filter fails beside the estimate"
    assert fit.iterations == 1 and fit.cost < fit.cost_history[0]
    assert np.isnan(fit.std["a"])


def test_a_singular_information_matrix_at_the_estimate_is_no_success(monkeypatch):
    # LAPACK's verdict on the inverse made singular (np.linalg.inv raises for an exactly
    # singular matrix only): the converged estimate is kept, without success or bounds
    from unsteady_ss.identification import _nonlinear_filter

    def singular(*args):
        raise np.linalg.LinAlgError("Singular matrix")

    plain = us.filter_error(_first_order_nlsys, FIRST_START, _first_order_record(),
                            process_noise=FIRST_NOISE)
    monkeypatch.setattr(_nonlinear_filter, "filter_covariance", singular)
    fit = us.filter_error(_first_order_nlsys, FIRST_START, _first_order_record(),
                          process_noise=FIRST_NOISE)
    assert plain.success, plain.message
    assert not fit.success
    assert fit.message == "singular information matrix at the estimate"
    assert dict(fit.params) == dict(plain.params) and np.isnan(fit.std["a"])
