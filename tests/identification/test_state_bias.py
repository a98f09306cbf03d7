"""Constants in the state equations (``output_error(..., state_bias=...)``).

The short-period model ``alpha' = z0 + z_alpha alpha + (1 + z_q) q + z_de de``,
``q' = m0 + m_alpha alpha + m_q q + m_de de`` (Jategaonkar, "Flight Vehicle
System Identification", 2nd ed., AIAA 2015, Sec. 4.17 / FVSysID test case 2)
with 8 parameters, two manoeuvres starting from different known states. The
data are simulated independently by ``control.forced_response`` with the
constant as an extra input of 1 (python-control interpolates the input
linearly, as the estimator's first-order hold does).
"""

import control
import numpy as np
import pytest

from unsteady_ss import FlightData, Nuisance, OutputErrorOptions, output_error

TRUE = {"z_alpha": -1.2, "z_q": -0.02, "z_de": -0.15, "m_alpha": -8.0, "m_q": -2.5,
        "m_de": -11.0}
Z0, M0 = 0.004, -0.03  # the constants [rad/s], [rad/s^2]
START = {k: 0.8 * v for k, v in TRUE.items()}
X0S = [{"alpha": 0.02, "q": -0.01}, {"alpha": -0.01, "q": 0.03}]
DT = 0.02


def short_period(p):
    """The short-period model without constants (states and outputs alpha, q)."""
    a = [[p["z_alpha"], 1.0 + p["z_q"]], [p["m_alpha"], p["m_q"]]]
    b = [[p["z_de"]], [p["m_de"]]]
    return control.ss(a, b, np.eye(2), np.zeros((2, 1)), states=["alpha", "q"],
                      inputs=["elevator"], outputs=["alpha", "q"])


def _elevator(kind, t):
    if kind == "doublet":
        return np.where(t < 1, 0.02, np.where(t < 2, -0.02, 0.0))
    return 0.015 * np.sign(np.sin(1.7 * t)) * (t < 5)


def _data(noise=0.0, rng=None, constants=(Z0, M0), kinds=("doublet", "3211")):
    """Two manoeuvres by control.forced_response, with the constants as an input of 1."""
    t = np.arange(0, 8 + DT / 2, DT)
    sys = short_period(TRUE)
    aug = control.ss(sys.A, np.hstack([sys.B, np.array(constants)[:, None]]), sys.C,
                     np.zeros((2, 2)))
    out = []
    for kind, x0 in zip(kinds, X0S, strict=True):
        u = _elevator(kind, t)
        y = control.forced_response(aug, t, np.vstack([u, np.ones_like(t)]),
                                    X0=[x0["alpha"], x0["q"]]).outputs
        z = {"alpha": y[0], "q": y[1]}
        if noise:
            z = {k: v + rng.normal(0, noise * np.std(v), v.size) for k, v in z.items()}
        out.append(FlightData(t, {"elevator": u}, z, initial_state=x0))
    return out


def test_state_bias_recovers_the_short_period_model_to_1e6():
    res = output_error(short_period, START, _data(), estimate=Nuisance(state_bias=True))
    assert res.success, res.message
    truth = {**TRUE, "state_bias[alpha]": Z0, "state_bias[q]": M0}
    assert res.names == tuple(truth)
    for k, v in truth.items():
        assert res.params[k] == pytest.approx(v, rel=1e-6, abs=1e-9), k
    assert res.state_biases == {"alpha": pytest.approx(Z0, abs=1e-9),
                                "q": pytest.approx(M0, abs=1e-9)}
    assert set(res.std) == set(truth) and res.corr.shape == (8, 8)
    # without the constants the same data are not fitted
    plain = output_error(short_period, START, _data())
    assert max(plain.noise_cov.values()) > 1e6 * max(res.noise_cov.values())


def test_state_bias_finite_differences_agree_with_the_sensitivity_equations():
    data = _data(noise=0.05, rng=np.random.default_rng(3))
    eq = output_error(short_period, START, data, estimate=Nuisance(state_bias=True))
    fd = output_error(short_period, START, data, estimate=Nuisance(state_bias=True),
                      options=OutputErrorOptions(sensitivity="finite_difference"))
    for k in eq.params:
        assert fd.params[k] == pytest.approx(eq.params[k], rel=1e-5, abs=1e-8)
        assert fd.std[k] == pytest.approx(eq.std[k], rel=1e-4)


def test_state_bias_per_manoeuvre_and_subset():
    constants = [(Z0, M0), (-0.002, 0.05)]
    data = [_data(constants=c, kinds=(k,) * 2)[j]
            for j, (c, k) in enumerate(zip(constants, ("doublet", "3211"), strict=True))]
    res = output_error(short_period, START, data, estimate=Nuisance(state_bias="per_manoeuvre"))
    assert res.success, res.message
    for j, (z0, m0) in enumerate(constants):
        assert res.state_biases[j]["alpha"] == pytest.approx(z0, abs=1e-9)
        assert res.params[f"state_bias[q] of manoeuvre {j}"] == pytest.approx(m0, abs=1e-9)
    only_q = output_error(short_period, START, _data(constants=(0.0, M0)),
                          estimate=Nuisance(state_bias=["q"]))
    assert only_q.state_biases == {"q": pytest.approx(M0, abs=1e-9)}
    assert "state_bias[alpha]" not in only_q.params


def test_state_bias_crb_matches_the_monte_carlo_scatter():
    # 40 noisy realisations (5 % noise): the sample scatter of each estimate
    # against the mean Cramér-Rao bound (white noise: they should agree to
    # the sampling error of a 40-sample standard deviation, about 11 %)
    rng = np.random.default_rng(1978)
    runs = [output_error(short_period, START, _data(noise=0.05, rng=rng),
                         estimate=Nuisance(state_bias=True),
                         options=OutputErrorOptions(colored_residuals=False)) for _ in range(40)]
    assert all(r.success for r in runs)
    names = runs[0].names
    est = np.array([[r.params[k] for k in names] for r in runs])
    crb = np.array([[r.std[k] for k in names] for r in runs]).mean(axis=0)
    ratio = crb / est.std(axis=0, ddof=1)
    assert np.all((ratio > 0.7) & (ratio < 1.4)), dict(zip(names, ratio.round(3), strict=True))
    # and the estimates are unbiased to their scatter
    truth = np.array([*TRUE.values(), Z0, M0])
    assert np.all(np.abs(est.mean(axis=0) - truth) < 4 * est.std(axis=0) / np.sqrt(40))


def test_state_bias_is_validated():
    data = _data()
    with pytest.raises(ValueError, match=r"state_bias \(states of the model\) must be one of "
                                         r"'alpha', 'q'; got 'w'"):
        output_error(short_period, START, data, estimate=Nuisance(state_bias=["w"]))
    with pytest.raises(ValueError, match="state_bias must be True, False, 'per_manoeuvre'"):
        output_error(short_period, START, data, estimate=Nuisance(state_bias="shared"))
    with pytest.raises(TypeError, match="state_bias must be"):
        output_error(short_period, START, data, estimate=Nuisance(state_bias=None))
