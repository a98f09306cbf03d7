"""filter_error against independent computations.

References, each written for the tests (here and in tests/_kalman_reference.py) and not
taken from the package:
- the process noise of one sample, Eq. 4, by quadrature (scipy.integrate.quad_vec);
- the steady-state Kalman filter by iterating the textbook covariance
  recursion (prediction, gain, update; Maybeck, *Stochastic Models,
  Estimation and Control* I, 1979, Ch. 5) to convergence;
- the innovations and their likelihood by a step-by-step Kalman filter;
- records simulated by the exact discrete recursion of the stochastic model
  (the deterministic part by control.forced_response, the noise by a
  recursion in closed form), so that the truth is known.
"""

import control
import numpy as np
import pytest
import scipy.linalg
from _kalman_reference import quadrature_q, textbook_filter

import unsteady_ss as us
import unsteady_ss.identification._filter_error as filter_error_module

DT = 0.05
TRUTH = {"a": -1.0, "b": 2.0}
F_TRUE, SIGMA_V = 0.3, 0.02


def builder(p):
    return control.ss([[p["a"]]], [[p["b"]]], [[1.0]], [[0.0]], states=["x"], inputs=["u"],
                      outputs=["x"])


def record(seed, duration=60.0, f=F_TRUE, sigma_v=SIGMA_V, dt=DT):
    """x' = a x + b u + F w, sampled exactly: the noise's response in closed form."""
    t = np.arange(0.0, duration, dt)
    u = np.sign(np.sin(0.7 * t))
    x = control.forced_response(control.ss(TRUTH["a"], TRUTH["b"], 1.0, 0.0), t, u).outputs
    rng = np.random.default_rng(seed)
    phi = np.exp(TRUTH["a"] * dt)
    q = f**2 * (1.0 - phi**2) / (-2.0 * TRUTH["a"])  # Eq. 4 of a scalar system
    w = np.sqrt(q) * rng.standard_normal(t.size)
    noise = np.zeros(t.size)
    for k in range(1, t.size):
        noise[k] = phi * noise[k - 1] + w[k]
    z = x + noise + sigma_v * rng.standard_normal(t.size)
    return us.FlightData(t, {"u": u}, {"x": z})


def short_period(p):
    """A two-state short-period model (alpha, q), outputs alpha and q."""
    a = [[p["z_alpha"], 1.0], [p["m_alpha"], p["m_q"]]]
    return control.ss(a, [[-0.1], [p["m_de"]]], np.eye(2), np.zeros((2, 1)),
                      states=["alpha", "q"], inputs=["elevator"], outputs=["alpha", "q"])


SP_TRUTH = {"z_alpha": -1.2, "m_alpha": -6.0, "m_q": -2.0, "m_de": -8.0}
SP_F = np.array([0.02, 0.05])  # on alpha and q
SP_SIGMA = np.array([0.002, 0.004])


def short_period_record(seed, duration=20.0):
    t = np.arange(0.0, duration, 0.02)
    de = us.multistep(t, "3211", 0.4, 0.02, start=1.0)
    sys = short_period(SP_TRUTH)
    det = control.forced_response(sys, t, de).outputs
    phi = scipy.linalg.expm(sys.A * 0.02)
    q = quadrature_q(np.asarray(sys.A), np.diag(SP_F**2), 0.02)
    rng = np.random.default_rng(seed)
    chol = np.linalg.cholesky(q)
    x = np.zeros((t.size, 2))
    for k in range(1, t.size):
        x[k] = phi @ x[k - 1] + chol @ rng.standard_normal(2)
    z = det.T + x + SP_SIGMA * rng.standard_normal((t.size, 2))
    return us.FlightData(t, {"elevator": de}, {"alpha": z[:, 0], "q": z[:, 1]})


def sys_filter(sys, f_diag, r_diag, data, outputs, dt):
    """The textbook filter (tests/_kalman_reference.py) of a model's measured outputs."""
    a, b, c, d = (np.asarray(m, float) for m in (sys.A, sys.B, sys.C, sys.D))
    index = [list(sys.output_labels).index(o) for o in outputs]
    u = np.column_stack([data.inputs[k] for k in sys.input_labels])
    z = np.column_stack([data.outputs[o] for o in outputs])
    return textbook_filter(a, b, c[index], d[index], np.diag(f_diag**2), np.diag(r_diag), u, z,
                           dt)


def test_first_order_system_in_process_noise():
    fit = us.filter_error(builder, {"a": -0.5, "b": 1.0}, record(0), process_noise={"x": 0.1})
    assert fit.success, fit.message
    for name, value in TRUTH.items():
        assert abs(fit.params[name] - value) < 3 * fit.std[name], name
    assert abs(fit.process_noise["x"] - F_TRUE) < 3 * fit.std["F[x]"]
    assert abs(np.sqrt(fit.noise_cov["x"]) - SIGMA_V) < 3 * fit.std["R[x]"]
    assert set(fit.std) == {"a", "b", "F[x]", "R[x]"}


def test_a_parameter_of_b_alone_is_estimated_with_the_noise():
    # a fixed at its truth, b estimated: no entry moves the filter's Phi (the sensitivity
    # equations skip the model's input terms); the references are the record's truth
    fit = us.filter_error(lambda p: builder({"a": TRUTH["a"], **p}), {"b": 1.0},
                          record(0, duration=30.0), process_noise={"x": 0.1})
    assert fit.success, fit.message
    assert abs(fit.params["b"] - TRUTH["b"]) < 3 * fit.std["b"]
    assert abs(fit.process_noise["x"] - F_TRUE) < 3 * fit.std["F[x]"]
    assert abs(np.sqrt(fit.noise_cov["x"]) - SIGMA_V) < 3 * fit.std["R[x]"]


def test_filter_at_the_estimate_against_the_textbook_filter():
    data = short_period_record(3)
    start = {k: 0.8 * v for k, v in SP_TRUTH.items()}
    fit = us.filter_error(short_period, start, data, process_noise={"alpha": 0.01, "q": 0.01})
    assert fit.success, fit.message
    sys = short_period(fit.params)
    f = np.array([fit.process_noise["alpha"], fit.process_noise["q"]])
    r = np.array([fit.noise_cov["alpha"], fit.noise_cov["q"]])
    k, s, cost = sys_filter(sys, f, r, data, ["alpha", "q"], 0.02)
    np.testing.assert_allclose(np.asarray(fit.kalman_gain), k, rtol=1e-7, atol=1e-12)
    np.testing.assert_allclose(np.asarray(fit.innovation_cov), s, rtol=1e-7)
    assert fit.cost == pytest.approx(cost, rel=1e-9, abs=1e-6)
    # and the estimates within three bounds of the truth
    for name, value in SP_TRUTH.items():
        assert abs(fit.params[name] - value) < 3 * fit.std[name], name
    for i, state in enumerate(("alpha", "q")):
        assert abs(fit.process_noise[state] - SP_F[i]) < 3 * fit.std[f"F[{state}]"], state


def test_monte_carlo_bounds_against_scatter_and_output_error():
    # in process noise the output-error bounds are too narrow; the filter-error ones not
    fits = [us.filter_error(builder, {"a": -0.5, "b": 1.0}, record(s, 40.0),
                            process_noise={"x": 0.1}) for s in range(16)]
    oes = [us.output_error(builder, {"a": -0.5, "b": 1.0}, record(s, 40.0)) for s in range(16)]
    assert all(f.success for f in fits)
    for name in ("a", "b"):
        fem = np.array([f.params[name] for f in fits])
        ratio = fem.std(ddof=1) / np.mean([f.std[name] for f in fits])
        assert 0.5 < ratio < 1.6, (name, ratio)  # 16 seeds: spread 0.18
        oe = np.array([r.params[name] for r in oes])
        oe_ratio = oe.std(ddof=1) / np.mean([r.std[name] for r in oes])
        assert oe_ratio > 2.0, (name, oe_ratio)
    f_values = np.array([f.process_noise["x"] for f in fits])
    assert abs(f_values.mean() - F_TRUE) < 3 * f_values.std(ddof=1) / np.sqrt(16)


def test_without_process_noise_it_agrees_with_output_error():
    data = record(5, f=1e-9)
    fit = us.filter_error(builder, {"a": -0.5, "b": 1.0}, data, process_noise={"x": 0.01})
    oe = us.output_error(builder, {"a": -0.5, "b": 1.0}, data)
    assert fit.process_noise["x"] < 3 * fit.std["F[x]"] or fit.process_noise["x"] < 1e-3
    for name in TRUTH:  # the same estimate, to a small share of its bound
        assert fit.params[name] == pytest.approx(oe.params[name], abs=0.2 * oe.std[name]), name


def test_manoeuvres_of_other_sample_intervals_each_have_their_own_filter():
    # the likelihood is the sum of the textbook filters' likelihoods, each manoeuvre at
    # its own sample interval (its own Q, P, K and B)
    data = [record(9, 30.0), record(10, 30.0, dt=0.1)]
    fit = us.filter_error(builder, {"a": -0.5, "b": 1.0}, data, process_noise={"x": 0.1})
    assert fit.success, fit.message
    total = sum(sys_filter(builder(fit.params), np.array([fit.process_noise["x"]]),
                           np.array([fit.noise_cov["x"]]), m, ["x"], m.dt)[2] for m in data)
    assert fit.cost == pytest.approx(total, rel=1e-9)
    for name, value in TRUTH.items():
        assert abs(fit.params[name] - value) < 3 * fit.std[name], name


def test_several_manoeuvres_and_save_load(tmp_path):
    data = [record(7, 30.0), record(8, 30.0)]
    fit = us.filter_error(builder, {"a": -0.5, "b": 1.0}, data, process_noise={"x": 0.1})
    assert fit.success, fit.message
    for name, value in TRUTH.items():
        assert abs(fit.params[name] - value) < 3 * fit.std[name], name
    path = tmp_path / "fit.json"
    fit.save(path)
    assert us.FilterErrorResult.load(path) == fit


@pytest.mark.parametrize(("kwargs", "error", "match"), [
    ({"process_noise": {"y": 0.1}}, ValueError, "process_noise"),
    ({"process_noise": {"x": 0.0}}, ValueError, "nonzero"),
    ({"process_noise": [0.1]}, TypeError, "process_noise"),
    ({"process_noise": {"x": 0.1}, "options": 3}, TypeError, "options"),
    ({"process_noise": {"x": 0.1}, "outputs": ["y"]}, ValueError, "outputs"),
])
def test_bad_arguments_refused_by_name(kwargs, error, match):
    with pytest.raises(error, match=match):
        us.filter_error(builder, {"a": -0.5, "b": 1.0}, record(0, 5.0), **kwargs)


def test_states_no_output_sees_are_left_out_of_the_filter():
    # the paper's Navion: u and theta are decoupled from alpha and q (two poles at 0,
    # which would leave the Riccati equation without a stabilising solution). Data:
    # the full 4-state model sampled exactly, white process noise on q (Eq. 4 by
    # quadrature on the full A), measured alpha and q.
    model = us.LongitudinalModel(us.navion(), "quasisteady")
    builder = model.builder(["Cmq", "Cmde"])
    sys = model.statespace(["alpha", "q"])
    dt, f_q = 0.025, 0.05
    t = np.arange(0.0, 15.0, dt)
    de = us.multistep(t, "3211", 0.6, np.radians(2.0), start=1.0)
    det = control.forced_response(sys, t, de).outputs
    a = np.asarray(sys.A)
    iq = list(sys.state_labels).index("q")
    ff = np.zeros_like(a)
    ff[iq, iq] = f_q**2
    q = quadrature_q(a, ff, dt)
    phi = scipy.linalg.expm(a * dt)
    rng = np.random.default_rng(11)
    vals, vecs = np.linalg.eigh(q)
    root = vecs * np.sqrt(np.clip(vals, 0.0, None))
    x = np.zeros((t.size, a.shape[0]))
    for k in range(1, t.size):
        x[k] = phi @ x[k - 1] + root @ rng.standard_normal(a.shape[0])
    noisy = det.T + x @ np.asarray(sys.C).T
    noisy += np.array([np.radians(0.05), np.radians(0.1)]) * rng.standard_normal(noisy.shape)
    data = us.FlightData(t, {"elevator": de}, {"alpha": noisy[:, 0], "q": noisy[:, 1]})
    fit = us.filter_error(builder, {"Cmq": -15.0, "Cmde": -1.1}, data,
                          process_noise={"q": 0.02})
    assert fit.success, fit.message
    assert fit.filter_states == ("alpha", "q")
    assert np.asarray(fit.kalman_gain).shape == (2, 2)
    truth = model.values(["Cmq", "Cmde"])
    for name in ("Cmq", "Cmde"):
        assert abs(fit.params[name] - truth[name]) < 3 * fit.std[name], name
    assert abs(fit.process_noise["q"] - f_q) < 3 * fit.std["F[q]"]
    with pytest.raises(ValueError, match="no measured output sees the states"):
        us.filter_error(builder, {"Cmq": -15.0, "Cmde": -1.1}, data, process_noise={"u": 0.1})


def _nan_builder(p):
    sys = builder(p)
    return control.ss(sys.A, sys.B * np.nan, sys.C, sys.D, states=["x"], inputs=["u"],
                      outputs=["x"])


@pytest.mark.parametrize("make, a", [(builder, 20.0), (builder, 40.0), (_nan_builder, -0.5)])
def test_start_whose_simulation_is_not_finite_is_refused_naming_initial(make, a):
    # x' = a x + u over 20 s: e^(20 a) overflows the simulation (a = 40) or the square of
    # its residuals (a = 20), so the measurement noise has no start; a model with NaN in B
    # is the same. Before: TypeError "'NoneType' object is not iterable", or an overflow
    # RuntimeWarning.
    with pytest.raises(ValueError, match=r"^initial: the model's simulation .* not finite"):
        us.filter_error(make, {"a": a, "b": 1.0}, record(0, duration=20.0),
                        process_noise={"x": 0.1})


def test_start_where_the_filter_fails_is_refused_naming_initial():
    # a = 14: the simulation is finite (e^280, its residuals' square 1e243), the filter at
    # that measurement noise overflows in its Riccati doubling; refused without a warning
    # (pytest turns warnings into errors)
    with pytest.raises(ValueError, match=r"^initial: the filter fails at the start values"):
        us.filter_error(builder, {"a": 14.0, "b": 1.0}, record(0, duration=20.0),
                        process_noise={"x": 0.1})


class _PinnedAtTheStart:
    """The first-order builder, refusing every parameter vector but the start; it states its
    derivatives (dA/da = 1, dB/db = 1), so that no forward difference asks it elsewhere."""

    def __init__(self, start):
        self.start = dict(start)

    def __call__(self, p):
        if dict(p) != self.start:
            raise ValueError("only the start is built")
        return builder(p)

    def matrix_derivatives(self, p):
        sys = builder(p)
        d = [np.zeros((2, *np.shape(m))) for m in (sys.A, sys.B, sys.C, sys.D)]
        d[0][0, 0, 0] = d[1][1, 0, 0] = 1.0
        return sys, tuple(d)


def test_a_builder_refusing_every_step_stops_without_success_at_the_start():
    # every damped trial is refused (ModelRefused): after the last damping no step lowers
    # the cost; the estimate stays at the start, unsuccessful
    start = {"a": -0.5, "b": 1.0}
    fit = us.filter_error(_PinnedAtTheStart(start), start, record(0, duration=20.0),
                          process_noise={"x": 0.1})
    assert not fit.success
    assert fit.message == "stopped: no damped step lowers the cost"
    assert fit.iterations == 0 and dict(fit.params) == start


def test_a_final_estimate_the_builder_refuses_is_no_success():
    # the affine shortcut predicts the matrices once confirmed, so the search reaches
    # a = -1 (the truth) unasked; the final build is refused there
    def refusing(p):
        if p["a"] < -0.95:
            raise ValueError("a below -0.95 refused")
        return builder(p)

    fit = us.filter_error(refusing, {"a": -0.5, "b": 1.0}, record(0, duration=20.0),
                          process_noise={"x": 0.1})
    plain = us.filter_error(builder, {"a": -0.5, "b": 1.0}, record(0, duration=20.0),
                            process_noise={"x": 0.1})
    assert plain.success and fit.params == pytest.approx(dict(plain.params), rel=1e-9)
    assert not fit.success
    assert fit.message == "the builder refuses the final estimate: a below -0.95 refused"


def test_where_the_sensitivity_equations_fail_the_filters_differences_serve(monkeypatch):
    # Eq. 15's Stein equation without a finite solution (LAPACK's singular system, or
    # not finite) is made to happen at every point: the forward differences of the whole
    # filter then give the scoring; the estimate is the sensitivity equations' (the
    # reference, a second method) to the differences' truncation
    data = record(0, duration=20.0)
    start = {"a": -0.5, "b": 1.0}
    plain = us.filter_error(builder, start, data, process_noise={"x": 0.1})
    monkeypatch.setattr(filter_error_module, "_filter_parts", lambda *args: None)
    fit = us.filter_error(builder, start, data, process_noise={"x": 0.1})
    assert plain.success and fit.success, fit.message
    for name in ("a", "b"):
        assert abs(fit.params[name] - plain.params[name]) < 1e-3 * plain.std[name]
        assert fit.std[name] == pytest.approx(plain.std[name], rel=1e-3)


def test_a_filter_failing_beside_the_start_stops_without_success(monkeypatch):
    # the sensitivity equations fail (as above) and so does the filter a forward step away
    # (every evaluation with the stepped matrices of the differences): no scoring, no step
    real = filter_error_module._evaluate

    def failing_beside(problem, vector, only=None, **kw):
        return None if kw.get("model") is not None else real(problem, vector, only, **kw)

    monkeypatch.setattr(filter_error_module, "_filter_parts", lambda *args: None)
    monkeypatch.setattr(filter_error_module, "_evaluate", failing_beside)
    start = {"a": -0.5, "b": 1.0}
    fit = us.filter_error(builder, start, record(0, duration=20.0), process_noise={"x": 0.1})
    assert not fit.success
    assert fit.message == "stopped: the filter fails beside the estimate"
    assert fit.iterations == 0 and dict(fit.params) == start
    assert all(np.isnan(v) for v in fit.std.values())


def test_a_singular_information_matrix_at_the_estimate_is_no_success(monkeypatch):
    # LAPACK's verdict on the inverse made singular (np.linalg.inv raises for an exactly
    # singular matrix only): the converged estimate is kept, without success or bounds
    def singular(*args):
        raise np.linalg.LinAlgError("Singular matrix")

    data, start = record(0, duration=20.0), {"a": -0.5, "b": 1.0}
    plain = us.filter_error(builder, start, data, process_noise={"x": 0.1})
    monkeypatch.setattr(filter_error_module, "filter_covariance", singular)
    fit = us.filter_error(builder, start, data, process_noise={"x": 0.1})
    assert plain.success, plain.message
    assert not fit.success
    assert fit.message == "singular information matrix at the estimate"
    assert dict(fit.params) == dict(plain.params) and np.isnan(fit.std["a"])
