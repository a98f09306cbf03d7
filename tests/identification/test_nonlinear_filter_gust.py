"""filter_error of a nonlinear builder with a shaping filter (a gust through the Dryden filter).

References, each independent of the nonlinear filter's code:
- the linear filter_error (the model in series with the filter as block
  matrices, exact first-order-hold sampling, the Stein sensitivity equations,
  its own stationary start term) on the same linear model written as a
  ``control.nlsys``: the two differ only by Runge-Kutta 4 against the exact
  sampling;
- records of turbulence from us.turbulence, which samples the Dryden
  autocorrelation of MIL-F-8785C exactly (no shaping filter), through the
  nonlinear aircraft integrated here (Runge-Kutta 4 on a grid four times
  finer than the estimator's, the inputs linear between samples): the truth
  sigma_w is known;
- for small inputs and gusts the linear filter_error of the nonlinear model's
  linearisation at trim (control.linearize) on the same record: the models
  differ to second order in the signals.
"""

import control
import numpy as np
import pytest
from test_filter_error_gust import SP_TRUTH, dryden, gust_record, gust_short_period
from test_nonlinear_filter import linear_rhs

import unsteady_ss as us

#: The aircraft's second-order coefficients (the truth) and the estimated ones.
EXTRA = {"CL_alpha2": -3.0, "Cm_alpha2": -1.5, "CD_alpha2": 1.2}
NAMES = ["CL_alpha", "Cm_alpha", "Cm_q", "Cm_de"]
SIGMA = {"V": 0.1, "alpha": 0.002, "q": 0.002, "theta": 0.002}
LENGTH = 150.0  # the Dryden scale length [m]: a correlation time L / U of 2.8 s


def gust_nlsys(p):
    """The short-period gust model x' = A x + B (elevator, w_gust) as a control.nlsys."""
    lin = gust_short_period(p)
    return control.nlsys(linear_rhs, None, params={"a": lin.A, "b": lin.B},
                         states=["alpha", "q"], inputs=["elevator", "w_gust"],
                         outputs=["alpha", "q"])


@pytest.mark.parametrize("start", ["stationary", "estimated"])
def test_linear_model_as_nlsys_equals_the_linear_filter_with_a_shaping_filter(start):
    # reference: the linear filter_error on the same model and shaping filter (each
    # start of the filter's states: the stationary term, Eq. 17 there, or estimated)
    data = gust_record(4)
    shaping = us.ShapingFilter(dryden, {"sigma_w": 0.5}, intensity=np.pi, initial_state=start)
    begin = {k: 0.8 * v for k, v in SP_TRUTH.items()}
    linear = us.filter_error(gust_short_period, begin, data, input_noise={"w_gust": shaping})
    nonlinear = us.filter_error(gust_nlsys, begin, data, input_noise={"w_gust": shaping})
    assert linear.success and nonlinear.success, (linear.message, nonlinear.message)
    assert nonlinear.filter_states == linear.filter_states
    assert set(nonlinear.std) == set(linear.std)
    for k, s in linear.std.items():
        value = {**linear.params, **linear.input_noise["w_gust"]}.get(k)
        if value is not None:
            other = {**nonlinear.params, **nonlinear.input_noise["w_gust"]}[k]
            assert abs(other - value) < 0.02 * s, k
        assert nonlinear.std[k] == pytest.approx(s, rel=0.02), k
    assert nonlinear.cost == pytest.approx(linear.cost, abs=0.05)
    np.testing.assert_allclose(nonlinear.kalman_gain, linear.kalman_gain, rtol=1e-3,
                               atol=1e-6 * np.max(np.abs(linear.kalman_gain)))
    if start == "estimated":
        for got, want in zip(nonlinear.input_noise_states, linear.input_noise_states,
                             strict=True):
            assert got == pytest.approx(want, rel=1e-3, abs=1e-3)


def _rk4(sys, t, u, x0, sub):
    """The states ``(n, N)``: Runge-Kutta 4 on a grid `sub` times finer, `u` ``(n_u, N)``
    linear between the samples."""
    x, states = x0, [x0]
    for k in range(t.size - 1):
        h = (t[k + 1] - t[k]) / sub
        for i in range(sub):
            a, b = u[:, k] + (u[:, k + 1] - u[:, k]) * np.array([i, i + 1])[:, None] / sub
            f = lambda xx, uu: sys.updfcn(0.0, xx, uu, sys.params)  # noqa: E731
            k1 = f(x, a)
            k2 = f(x + h / 2 * k1, (a + b) / 2)
            k3 = f(x + h / 2 * k2, (a + b) / 2)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + f(x + h * k3, b))
        states.append(x)
    return np.array(states).T


def aircraft_gust_record(seed, sigma_w, amplitude, noise=1.0, dt=0.05, n=601):
    """Exact Dryden samples (us.turbulence) through the nonlinear aircraft, a 3-2-1-1-like
    elevator about trim, then sensor noise `noise` SIGMA; the data carry no gust."""
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"), EXTRA, gust=True)
    trim = builder.trim()
    t = np.arange(n) * dt
    de = np.full(n, trim.elevator)
    for lo, hi, sign in ((1, 2, -1), (2, 3, 1), (8, 9, -0.6), (15, 16, 0.6)):
        de[(t > lo) & (t <= hi)] += sign * amplitude
    w = us.turbulence(t, sigma_w, LENGTH, builder.aircraft.condition.airspeed,
                      seed=seed).outputs[0]
    sys = builder({})
    u = np.array([de, np.full(n, trim.thrust), w])
    y = sys.outfcn(0.0, _rk4(sys, t, u, np.array(trim.state), 4), u, sys.params)
    rng = np.random.default_rng(seed + 1000)
    names = list(sys.output_labels)
    outputs = {k: y[names.index(k)] + noise * s * rng.standard_normal(n)
               for k, s in SIGMA.items()}
    return us.FlightData(t, {"elevator": de, "thrust": np.full(n, trim.thrust)}, outputs,
                         initial_state=dict(zip(sys.state_labels, trim.state, strict=True)))


def _aircraft():
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"), EXTRA, names=NAMES,
                                              gust=True)
    shaping = us.ShapingFilter(us.DrydenFilterBuilder(builder.aircraft, LENGTH),
                               {"sigma_w": 1.0})
    return builder, shaping, {k: 1.1 * v for k, v in builder.values().items()}


def test_sigma_w_of_the_nonlinear_aircraft_recovered_within_its_bound():
    # reference: the truth of the record (sigma_w = 0.5 m/s, exact Dryden samples); measured
    # at seed 0: sigma_w 0.501 +- 0.036, the coefficients within 1.6 of their bounds
    builder, shaping, start = _aircraft()
    data = aircraft_gust_record(0, 0.5, 0.02)
    fit = us.filter_error(builder, start, data, input_noise={"w_gust": shaping})
    assert fit.success, fit.message
    assert fit.filter_states == ("V", "alpha", "q", "theta", "w_gust_lag1", "w_gust_lag2")
    assert abs(fit.input_noise["w_gust"]["sigma_w"] - 0.5) < 3.0 * fit.std["sigma_w"]
    assert fit.std["sigma_w"] < 0.15 * 0.5
    truth = builder.values()
    for k in NAMES:
        assert abs(fit.params[k] - truth[k]) < 3.0 * fit.std[k], k
    assert "sigma_w" not in fit.params and fit.process_noise == {}
    assert us.FilterErrorResult.from_dict(fit.to_dict()) == fit


def test_nonlinear_aircraft_against_its_linearisation_for_small_inputs():
    # reference: the linear filter_error of the model linearised at trim, on the record
    # less its trim values. Signals and noise a tenth of the previous test's (sigma_w
    # 0.05 m/s): the models differ to second order, measured 0.12 bounds here (1.2 at
    # the full size); the bounds agree to 1 %
    builder, shaping, start = _aircraft()
    trim = builder.trim()
    sys = builder({})
    u0 = [trim.elevator, trim.thrust, 0.0]
    y0 = dict(zip(sys.output_labels, sys.output(0.0, trim.state, u0), strict=True))

    def linearised(p):
        lin = control.linearize(builder(p), trim.state, u0)
        return control.ss(lin.A, lin.B, lin.C, lin.D, states=sys.state_labels,
                          inputs=sys.input_labels, outputs=sys.output_labels)

    data = aircraft_gust_record(0, 0.05, 0.002, noise=0.1)
    small = us.FlightData(data.time, {"elevator": data.inputs["elevator"] - trim.elevator,
                                      "thrust": np.zeros(data.time.size)},
                          {k: v - y0[k] for k, v in data.outputs.items()})
    outputs = ["alpha", "q"]
    fit = us.filter_error(builder, start, data, input_noise={"w_gust": shaping}, outputs=outputs)
    ref = us.filter_error(linearised, start, small, input_noise={"w_gust": shaping},
                          outputs=outputs)
    assert fit.success and ref.success, (fit.message, ref.message)
    for k in [*NAMES, "sigma_w"]:
        got = fit.params.get(k, fit.input_noise["w_gust"].get(k))
        want = ref.params.get(k, ref.input_noise["w_gust"].get(k))
        assert abs(got - want) < 0.25 * ref.std[k], k
        assert fit.std[k] == pytest.approx(ref.std[k], rel=0.05), k


def test_a_stationary_start_keeps_a_trial_filter_stable():
    # x' = -x + 2 u + w, the gust w a first-order Gauss-Markov process simulated here
    # with the pole +0.3 (unstable: it grows as exp(0.3 t)), the filter's pole -r
    # estimated. The likelihood pulls r towards -0.3, where the filter has no
    # stationary distribution: the stationary start's term (Eq. 6 of the nonlinear
    # filter: ln det (I + Delta G), Delta the stationary covariance less P) has then
    # no positive determinant, and each such trial is a failed step (the fit, let
    # run, converges at r = 0.019, the stable edge). Without the check the first
    # step went to r = -0.40, and the fit "converged" at r = -0.27.
    def model(p):
        return control.nlsys(lambda t, x, u, q: q["a"] * x + q["b"] * u[0] + u[1], None,
                             params=dict(p), states=["x"], inputs=["u", "w"], outputs=["x"])

    def lag(p):
        return control.ss([[-p["r"]]], [[p["s"]]], [[1.0]], [[0.0]], states=["w_lag"],
                          inputs=["n"], outputs=["w"])

    dt = 0.05
    t = np.arange(0.0, 10.0, dt)
    u = np.sign(np.sin(0.7 * t))
    rng = np.random.default_rng(0)
    gust = np.zeros(t.size)
    for k in range(1, t.size):
        gust[k] = np.exp(0.3 * dt) * gust[k - 1] + 0.3 * np.sqrt(dt) * rng.standard_normal()
    x = control.forced_response(control.ss([[-1.0]], [[2.0, 1.0]], [[1.0]], [[0.0, 0.0]]), t,
                                np.vstack([u, gust])).outputs[0]
    data = us.FlightData(t, {"u": u}, {"x": x + 0.01 * rng.standard_normal(t.size)})
    shaping = us.ShapingFilter(lag, {"r": 0.5, "s": 0.3}, bounds={"r": (None, None)})
    fit = us.filter_error(model, {"a": -0.8, "b": 1.5}, data, input_noise={"w": shaping},
                          options=us.OutputErrorOptions(max_iterations=1))
    assert fit.iterations == 1
    assert all(step.params["r"] > 0.0 for step in fit.history), fit.history
