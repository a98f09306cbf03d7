"""Filter error on the lateral builder: a record with process noise on r, sampled exactly.

Reference: the truth the record is simulated from (the Navion's preset, the
complete aircraft of Nelson 1998, App. B). The record's process noise
(white, on r' with intensity F) is sampled exactly: the one-sample
covariance Q = int_0^dt e^(A s) F F^T e^(A^T s) ds by Van Loan's matrix
exponential (Van Loan 1978), written here; the input response by
python-control (inputs linear between samples, as the estimator's sampling).
"""

import control
import numpy as np
import pytest
from scipy.linalg import expm

import unsteady_ss as us

MODEL = us.LateralModel(us.navion("complete"))
DT, F_TRUE = 0.02, 0.005
SIGMA = {"beta": 2e-4, "p": 5e-4, "r": 5e-4, "phi": 2e-4, "a_y": 0.02}
NAMES = ["cy_beta", "cl_beta", "cn_beta", "cl_p", "cn_r", "cl_delta_a", "cn_delta_r"]


def _record(seed):
    t = np.arange(0.0, 12.0, DT)
    aileron = us.multistep(t, "doublet", 1.0, np.radians(2.0), start=1.0)
    rudder = us.multistep(t, "doublet", 1.5, np.radians(3.0), start=5.0)
    sys = MODEL.statespace()
    y = control.forced_response(sys, t, np.vstack([aileron, rudder])).outputs
    a, c = np.asarray(sys.A), np.asarray(sys.C)
    n = a.shape[0]
    f = np.zeros((n, 1))
    f[sys.state_labels.index("r"), 0] = F_TRUE
    van_loan = expm(np.block([[-a, f @ f.T], [np.zeros((n, n)), a.T]]) * DT)
    phi = van_loan[n:, n:].T
    q = phi @ van_loan[:n, n:]
    rng = np.random.default_rng(seed)
    # Q has rank one (noise on r only): w_k = sqrt(Q_rr) e_k Q[:, r]/Q_rr
    r = sys.state_labels.index("r")
    shocks = np.sqrt(q[r, r]) * rng.standard_normal(t.size)
    x = np.zeros((n, t.size))
    for k in range(t.size - 1):
        x[:, k + 1] = phi @ x[:, k] + q[:, r] / q[r, r] * shocks[k]
    z = y + c @ x
    outputs = {k: z[sys.output_labels.index(k)] + rng.normal(0.0, s, t.size)
               for k, s in SIGMA.items()}
    return us.FlightData(t, {"aileron": aileron, "rudder": rudder}, outputs)


def test_filter_error_recovers_the_lateral_derivatives_and_the_process_noise():
    # (seeds 1-6, tried when this was written: worst filter-error estimate 1.4-2.1
    # bounds from the truth, F[r] 0.0045-0.0055; output error 15-36 of its bounds)
    data = _record(21)
    truth = MODEL.values(NAMES)
    start = {k: v * (1.3 if i % 2 else 0.8) for i, (k, v) in enumerate(truth.items())}
    fe = us.filter_error(MODEL.builder(NAMES), start, data, process_noise={"r": 0.01},
                         outputs=list(SIGMA))
    assert fe.success, fe.message
    for k in NAMES:
        assert fe.params[k] == pytest.approx(truth[k], abs=4 * fe.std[k]), k
    assert fe.process_noise["r"] == pytest.approx(F_TRUE, abs=4 * fe.std["F[r]"])
    assert fe.std["F[r]"] < 0.2 * F_TRUE
    for k, s in SIGMA.items():  # R is the measurement noise's variance
        assert np.sqrt(fe.noise_cov[k]) == pytest.approx(s, rel=0.2), k
    # output error on the same record takes the turbulence for measurement noise:
    # some estimate lies far outside its (too narrow) bounds
    oe = us.output_error(MODEL.builder(NAMES), start, data, outputs=list(SIGMA))
    assert max(abs(oe.params[k] - truth[k]) / oe.std[k] for k in NAMES) > 5


def _side_gust(seed, t, length, sigma, airspeed):
    """A Dryden side gust (MIL-F-8785C) by random-phase spectral synthesis, written here: an
    independent realisation, not the package's filter."""
    rng = np.random.default_rng(seed)
    n, dt = 2 ** 16, t[1] - t[0]
    omega = 2 * np.pi * np.fft.rfftfreq(n, dt)
    x = length * omega / airspeed
    psd = sigma ** 2 * length / (np.pi * airspeed) * (1 + 3 * x ** 2) / (1 + x ** 2) ** 2
    amp = np.sqrt(psd * (omega[1] - omega[0]))
    amp[0] = 0.0
    phases = (rng.standard_normal(omega.size) + 1j * rng.standard_normal(omega.size)) / np.sqrt(2)
    return (np.fft.irfft(amp * phases, n) * n / np.sqrt(2))[:t.size]


def test_the_lateral_builder_takes_the_side_gust_for_a_dryden_filter_on_it():
    # a record flown in side turbulence (sigma_v = 1 m/s); the builder with gust=True and
    # DrydenFilterBuilder(gust="v_gust") estimate it without a wrapper of the user's (a
    # lateral review had to write one: the builder had no gust input, the filter drove w_gust)
    aircraft = MODEL.aircraft
    t = np.arange(0.0, 30.0, DT)
    aileron = us.multistep(t, "3211", 0.4, np.radians(3.0), start=1.0)
    rudder = us.multistep(t, "doublet", 1.0, np.radians(4.0), start=8.0)
    gust = _side_gust(1000, t, 533.4, 1.0, aircraft.condition.airspeed)
    truth_sys = MODEL.statespace(["beta", "p", "r", "phi", "a_y"], gust=True)
    y = control.forced_response(truth_sys, t, np.vstack([aileron, rudder, gust])).outputs
    noise = {"beta": np.radians(0.1), "p": np.radians(0.2), "r": np.radians(0.1),
             "phi": np.radians(0.2), "a_y": 0.05}
    rng = np.random.default_rng(0)
    data = us.FlightData(t, {"aileron": aileron, "rudder": rudder},
                         {k: y[i] + rng.normal(0.0, s, t.size) for i, (k, s) in
                          enumerate(noise.items())})
    names = ["cn_beta", "cl_p", "cn_r", "cn_delta_r"]
    truth = MODEL.values(names)
    builder = MODEL.builder(names, gust=True)
    assert builder(truth).input_labels == ["aileron", "rudder", "v_gust"]
    filter_builder = us.DrydenFilterBuilder(aircraft, 533.4, gust="v_gust")
    assert filter_builder.names == ("sigma_v",)
    fit = us.filter_error(builder, {k: 0.8 * v for k, v in truth.items()}, data,
                          input_noise={"v_gust": us.ShapingFilter(filter_builder,
                                                                  {"sigma_v": 0.5})})
    assert fit.success, fit.message
    for k in names:
        assert abs(fit.params[k] - truth[k]) < 3 * fit.std[k], k
    sigma_v = fit.input_noise["v_gust"]["sigma_v"]
    assert abs(sigma_v - 1.0) < 3 * fit.std["sigma_v"]
    with pytest.raises(ValueError,
                       match=r"roll_yaw' has neither gust nor heading .*give gust=False$"):
        MODEL.builder(structure="roll_yaw", gust=True)
    with pytest.raises(ValueError, match="gust must be one of"):
        us.DrydenFilterBuilder(aircraft, 533.4, gust="u_gust")
