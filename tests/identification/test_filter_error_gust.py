"""filter_error with coloured noise on an input (a gust through a Dryden filter).

References, each written here and not taken from the package:
- the model in series with the shaping filter as block matrices (the
  textbook series connection), its noise ``pi B_f B_f^T`` (the intensity
  ``pi`` of the package's turbulence filters, MIL-F-8785C's spectrum with a
  one-sided input PSD of 1), ``Q`` by quadrature, the steady-state Kalman
  filter by iterating the textbook covariance recursion (prediction, gain,
  update; Maybeck, *Stochastic Models, Estimation and Control* I, 1979,
  Ch. 5) and its innovations step by step;
- records of turbulence from us.turbulence, which samples the Dryden
  autocorrelation of MIL-F-8785C exactly (no shaping filter: the filter's
  intensity convention is tested against the spectrum's variance
  ``sigma_w^2``), the responses by control.forced_response, white process
  noise by the exact discrete recursion.
"""

from types import SimpleNamespace

import control
import numpy as np
import pytest
import scipy.linalg
from _kalman_reference import (
    quadrature_q,
    stationary_covariance,
    textbook_filter,
    textbook_time_varying_cost,
)

import unsteady_ss as us

DT = 0.02
SP_TRUTH = {"z_alpha": -1.2, "m_alpha": -6.0, "m_q": -2.0, "m_de": -8.0}
SP_SIGMA = np.array([0.002, 0.004])
GUST_U, GUST_L = 50.0, 150.0  # airspeed and scale length [m/s, m] of the short-period case


def gust_short_period(p):
    """A short-period model (alpha, q) whose gust raises the aerodynamic angle by w / U."""
    a = np.array([[p["z_alpha"], 1.0], [p["m_alpha"], p["m_q"]]])
    b = np.column_stack([[-0.1, p["m_de"]], a[:, 0] / GUST_U])
    return control.ss(a, b, np.eye(2), np.zeros((2, 2)), states=["alpha", "q"],
                      inputs=["elevator", "w_gust"], outputs=["alpha", "q"])


def dryden(p):
    return us.dryden_filter(p["sigma_w"], GUST_L, GUST_U)


def gust_record(seed, sigma_w=1.0, duration=20.0, f_q=0.0):
    """Exact Dryden samples through the model, white noise F_q on q (optional), sensor noise."""
    t = np.arange(0.0, duration, DT)
    de = us.multistep(t, "3211", 0.4, 0.02, start=1.0)
    w = us.turbulence(t, sigma_w, GUST_L, GUST_U, seed=seed).outputs[0]
    y = control.forced_response(gust_short_period(SP_TRUTH), t, np.vstack([de, w])).outputs
    rng = np.random.default_rng(seed + 100)
    if f_q:
        a = np.asarray(gust_short_period(SP_TRUTH).A)
        phi = scipy.linalg.expm(a * DT)
        chol = np.linalg.cholesky(quadrature_q(a, np.diag([0.0, f_q**2]), DT))
        x = np.zeros((t.size, 2))
        for k in range(1, t.size):
            x[k] = phi @ x[k - 1] + chol @ rng.standard_normal(2)
        y = y + x.T
    z = y.T + SP_SIGMA * rng.standard_normal((t.size, 2))
    return us.FlightData(t, {"elevator": de}, {"alpha": z[:, 0], "q": z[:, 1]})


def test_gust_filter_against_the_textbook_filter_on_the_series_model():
    # x_a = (alpha, q, lag1, lag2): A_a = [[A, b_w C_f], [0, A_f]], B_a = [b_elevator; 0],
    # the filter's noise pi B_f B_f^T plus white noise F_q^2 on q (Eq. 12 written out)
    data = gust_record(4, f_q=0.05)
    shaping = us.ShapingFilter(dryden, {"sigma_w": 0.5}, intensity=np.pi,
                               initial_state="estimated")
    fit = us.filter_error(gust_short_period, {k: 0.8 * v for k, v in SP_TRUTH.items()}, data,
                          process_noise={"q": 0.01}, input_noise={"w_gust": shaping})
    assert fit.success, fit.message
    assert fit.filter_states == ("alpha", "q", "w_gust_lag1", "w_gust_lag2")
    starts = {f"x0[{k}] of manoeuvre 0" for k in ("w_gust_lag1", "w_gust_lag2")}
    assert set(fit.std) == {*SP_TRUTH, "sigma_w", "F[q]", "R[alpha]", "R[q]", *starts}
    a, b, c, gg = series_matrices(fit, fit.process_noise["q"])
    r = np.diag([fit.noise_cov["alpha"], fit.noise_cov["q"]])
    u = data.inputs["elevator"][:, None]
    z = np.column_stack([data.outputs["alpha"], data.outputs["q"]])
    x0 = [0.0, 0.0, *fit.input_noise_states[0].values()]  # the gust filter's estimated start
    k, s, cost = textbook_filter(a, b, c, np.zeros((2, 1)), gg, r, u, z, DT, x0)
    np.testing.assert_allclose(np.asarray(fit.kalman_gain), k, rtol=1e-7, atol=1e-12)
    np.testing.assert_allclose(np.asarray(fit.innovation_cov), s, rtol=1e-7)
    assert fit.cost == pytest.approx(cost, rel=1e-9, abs=1e-6)
    # the start minimises the likelihood: the innovations are affine in it (nu_0 - Z x0), so
    # the textbook filter's from 0 and from each unit start give the weighted least squares
    nu0 = textbook_filter(a, b, c, np.zeros((2, 1)), gg, r, u, z, DT, innovations=True)[3]
    unit = [nu0 - textbook_filter(a, b, c, np.zeros((2, 1)), gg, r, u, z, DT, np.eye(4)[i],
                                  innovations=True)[3] for i in (2, 3)]
    white = np.linalg.cholesky(np.linalg.inv(s)).T  # rows: nu^T B^-1 nu = |white nu|^2
    zz = np.column_stack([(white @ m.T).T.ravel() for m in unit])
    best = np.linalg.lstsq(zz, (white @ nu0.T).T.ravel(), rcond=None)[0]
    bound = [fit.std[k] for k in sorted(starts)]  # converged to 1e-3 of its bound
    assert np.all(np.abs(np.subtract(x0[2:], best)) < 1e-3 * np.array(bound)), (x0, best, bound)


def series_matrices(fit, q_noise=0.0):
    """The model in series with its Dryden filter at the estimate, as block matrices (Eq. 11
    written out), and ``F F^T``: the filter's ``pi B_f B_f^T`` plus ``F_q^2`` on q."""
    model = gust_short_period(fit.params)
    filt = dryden(fit.input_noise["w_gust"])
    a_m, b_m = np.asarray(model.A), np.asarray(model.B)
    a_f, b_f, c_f = (np.asarray(m, float) for m in (filt.A, filt.B, filt.C))
    a = np.block([[a_m, b_m[:, [1]] @ c_f], [np.zeros((2, 2)), a_f]])
    b = np.vstack([b_m[:, [0]], np.zeros((2, 1))])
    c = np.hstack([np.eye(2), np.zeros((2, 2))])
    gg = np.zeros((4, 4))
    gg[1, 1] = q_noise**2
    gg[2:, 2:] = np.pi * b_f @ b_f.T
    return a, b, c, gg


def test_stationary_gust_start_is_the_time_varying_filters_likelihood():
    # the default start: the gust filter's state drawn from its stationary distribution, the
    # model's known (zero). Its likelihood is that of the time-varying Kalman filter started
    # with the prediction covariance P0 = blockdiag(0, X), X the filter's stationary covariance
    # (the discrete Lyapunov recursion iterated), written step by step in the test
    data = [gust_record(5, duration=12.0), gust_record(6, duration=8.0)]  # each starts so
    shaping = us.ShapingFilter(dryden, {"sigma_w": 0.5}, intensity=np.pi)
    assert shaping.initial_state == "stationary"
    fit = us.filter_error(gust_short_period, {k: 0.8 * v for k, v in SP_TRUTH.items()}, data,
                          input_noise={"w_gust": shaping})
    assert fit.success, fit.message
    assert fit.input_noise_states is None and not any(k.startswith("x0") for k in fit.std)
    r = np.diag([fit.noise_cov["alpha"], fit.noise_cov["q"]])

    def cost(sigma_w):
        moved = SimpleNamespace(params=fit.params, input_noise={"w_gust": {"sigma_w": sigma_w}})
        a, b, c, gg = series_matrices(moved)
        p0 = np.zeros((4, 4))
        p0[2:, 2:] = stationary_covariance(a[2:, 2:], gg[2:, 2:], DT)
        return sum(textbook_time_varying_cost(
            a, b, c, np.zeros((2, 1)), gg, r, d.inputs["elevator"][:, None],
            np.column_stack([d.outputs["alpha"], d.outputs["q"]]), DT, p0) for d in data)

    sigma, std = fit.input_noise["w_gust"]["sigma_w"], fit.std["sigma_w"]
    assert fit.cost == pytest.approx(cost(sigma), rel=1e-9, abs=1e-6)
    # the estimate is the exact likelihood's optimum: its slope in sigma_w is nil there (a
    # step of one bound raises J by about 1/2; the slope at 1e-2 bound off is 1e-2 per bound)
    h = 1e-3 * std
    slope = (cost(sigma + h) - cost(sigma - h)) / (2 * h) * std
    assert abs(slope) < 1e-2, slope


def navion_record(seed, model, sigma_w=1.5):
    """The Navion (quasi-steady, alpha and q) through exact Dryden samples, MIL-F-8785C's
    L = 533 m at its 1524 m; two 3211 elevator inputs; sensor noise 0.1 and 0.2 deg(/s)."""
    t = np.arange(0.0, 30.0, DT)
    de = (us.multistep(t, "3211", 0.5, np.radians(2.0), start=1.0)
          + us.multistep(t, "3211", 0.5, -np.radians(2.0), start=12.0))
    w = us.turbulence(t, sigma_w, 533.0, model.aircraft.condition.airspeed,
                      seed=seed).outputs[0]
    y = control.forced_response(model.statespace(["alpha", "q"], gust=True), t,
                                np.vstack([de, w])).outputs
    rng = np.random.default_rng(1000 + seed)
    z = y.T + np.radians([0.1, 0.2]) * rng.standard_normal((t.size, 2))
    return us.FlightData(t, {"elevator": de}, {"alpha": z[:, 0], "q": z[:, 1]})


def test_navion_in_dryden_turbulence_against_output_error():
    # 8 seeds: sigma_w and the derivatives within 3 bounds of the truth, the filter-error
    # scatter near its bounds (50 seeds measured: 0.98-1.14), output error's well above
    # (50 seeds: 3.4-4.5); the spread of a scatter/CRB ratio over 8 seeds is ~0.27.
    # A wrong noise intensity (1 for pi) would give sigma_w sqrt(pi) times the truth.
    model = us.LongitudinalModel(us.navion(), "quasisteady")
    names = ["Cmq", "Cmde", "CLa_t", "Czde"]
    truth = model.values(names)
    start = {k: 0.8 * v for k, v in truth.items()}
    gust = us.ShapingFilter(us.DrydenFilterBuilder(model.aircraft, 533.0), {"sigma_w": 1.0})
    fe_builder, oe_builder = model.builder(names, gust=True), model.builder(names)
    fits, oes = [], []
    for seed in range(8):
        data = navion_record(seed, model)
        fits.append(us.filter_error(fe_builder, start, data, input_noise={"w_gust": gust}))
        oes.append(us.output_error(oe_builder, start, data))
    assert all(f.success for f in fits), [f.message for f in fits]
    for fit in fits:
        assert abs(fit.input_noise["w_gust"]["sigma_w"] - 1.5) < 3 * fit.std["sigma_w"]
        for name in names:
            assert abs(fit.params[name] - truth[name]) < 3 * fit.std[name], name
    oe_ratios = []
    for name in names:
        fe = np.std([f.params[name] for f in fits], ddof=1) / np.mean([f.std[name] for f in fits])
        oe = np.std([r.params[name] for r in oes], ddof=1) / np.mean([r.std[name] for r in oes])
        assert 0.5 < fe < 1.7, (name, fe)  # these seeds: 0.64-0.94
        oe_ratios.append(oe)
    assert min(oe_ratios) > 1.5 and np.mean(oe_ratios) > 2.5, oe_ratios  # 2.05-4.04, mean 3.0


def test_gust_input_noise_refused_by_name():
    data = gust_record(0, duration=4.0)
    start = {k: 0.8 * v for k, v in SP_TRUTH.items()}
    good = us.ShapingFilter(dryden, {"sigma_w": 0.5})
    feedthrough = us.ShapingFilter(lambda p: control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.1]],
                                                        states=["lag"]), {})
    clash = us.ShapingFilter(lambda p: dryden({"sigma_w": p["m_q"]}), {"m_q": 0.5})
    for kwargs, error, match in [
        ({}, ValueError, "at least one noise source"),
        ({"input_noise": [good]}, TypeError, "input_noise"),
        ({"input_noise": {"w_gust": dryden}}, TypeError, "ShapingFilter"),
        ({"input_noise": {"elevator_x": good}}, ValueError, "input_noise"),
        ({"input_noise": {"w_gust": feedthrough}}, ValueError, "without feedthrough"),
        ({"input_noise": {"w_gust": clash}}, ValueError, "named apart"),
    ]:
        with pytest.raises(error, match=match):
            us.filter_error(gust_short_period, start, data, **kwargs)
    with pytest.raises(ValueError, match="ShapingFilter.intensity"):
        us.ShapingFilter(dryden, {"sigma_w": 0.5}, intensity=-1.0)
    with pytest.raises(ValueError, match="ShapingFilter.initial_state"):
        us.ShapingFilter(dryden, {"sigma_w": 0.5}, initial_state="random")
    with pytest.raises(ValueError, match="ShapingFilter.bounds"):
        us.ShapingFilter(dryden, {"sigma_w": 0.5}, bounds={"L": (0.0, 1.0)})


def _biased_gust_fit():
    """A stationary-start gust fit with an output bias on alpha (0.01 planted)."""
    d = gust_record(5, duration=12.0)
    d = us.FlightData(d.time, dict(d.inputs), {"alpha": d.outputs["alpha"] + 0.01,
                                               "q": d.outputs["q"]})
    shaping = us.ShapingFilter(dryden, {"sigma_w": 0.5}, intensity=np.pi)
    return us.filter_error(gust_short_period, {k: 0.8 * v for k, v in SP_TRUTH.items()}, d,
                           input_noise={"w_gust": shaping},
                           estimate=us.Nuisance(output_bias=["alpha"]))


@pytest.fixture(scope="module")
def biased_gust_fit():
    return _biased_gust_fit()


def test_stationary_gust_start_with_an_output_bias_recovers_the_bias(biased_gust_fit):
    # Eq. 17's gradient skips the bias (the filter's matrices do not move with it); the
    # reference is the truth the record was made with
    fit = biased_gust_fit
    assert fit.success, fit.message
    assert abs(fit.biases[0]["alpha"] - 0.01) < 3 * fit.std["bias[alpha] of manoeuvre 0"]
    for name, value in SP_TRUTH.items():
        assert abs(fit.params[name] - value) < 3 * fit.std[name], name


def test_stationary_gust_start_with_a_bias_per_manoeuvre_recovers_each_bias():
    # two manoeuvres, alpha biased by +0.01 and -0.01: each bias moves its own manoeuvre's
    # innovations alone, so Eq. 17's gradient of the other manoeuvre has no sensitivity of it;
    # the references are the values the records were made with
    records = []
    for seed, bias in ((5, 0.01), (6, -0.01)):
        d = gust_record(seed, duration=6.0)
        records.append(us.FlightData(d.time, dict(d.inputs),
                                     {"alpha": d.outputs["alpha"] + bias, "q": d.outputs["q"]}))
    shaping = us.ShapingFilter(dryden, {"sigma_w": 0.5}, intensity=np.pi)
    fit = us.filter_error(lambda p: gust_short_period({**SP_TRUTH, **p}), {"m_de": -6.4},
                          records, input_noise={"w_gust": shaping},
                          estimate=us.Nuisance(output_bias=["alpha"]))
    assert fit.success, fit.message
    for j, bias in enumerate((0.01, -0.01)):
        assert abs(fit.biases[j]["alpha"] - bias) < 3 * fit.std[f"bias[alpha] of manoeuvre {j}"]
    assert abs(fit.params["m_de"] - SP_TRUTH["m_de"]) < 3 * fit.std["m_de"]


def test_eq_17s_cache_is_cleared_when_full_and_the_estimate_is_the_same(biased_gust_fit,
                                                                        monkeypatch):
    # caches of 2 entries (the sampling's and the filters' too): Eq. 17's terms cleared on the
    # way (never more than 2 kept) and the cost finds the term of the vector it was computed
    # at, so the estimate is bit for bit the default's
    from unsteady_ss.identification import _filter_error

    reference = biased_gust_fit
    sizes, cost = [], _filter_error._cost

    def counting(problem, vector, result):
        sizes.append(len(problem.start_terms))
        return cost(problem, vector, result)

    monkeypatch.setattr(_filter_error, "SAMPLING_CACHE", 2)
    monkeypatch.setattr(_filter_error, "_cost", counting)
    fit = _biased_gust_fit()
    assert max(sizes) == 2 and len(sizes) > 2
    assert dict(fit.params) == dict(reference.params) and fit.cost == reference.cost
