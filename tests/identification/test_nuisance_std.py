"""The standard deviations of estimated output biases and initial states.

Regression (a new user's review): an estimated vane offset had no standard
deviation anywhere in the result (``biases`` held the estimate only). The
reference: the Cramér-Rao bounds written out here, ``sqrt(diag(M^-1))`` with
``M = sum_k S_k^T R^-1 S_k``, the sensitivities ``S`` by central differences
of ``control.forced_response`` (every parameter, the initial states and the
bias), ``R`` the result's own noise variances.
"""

import control
import numpy as np
import pytest

import unsteady_ss as us

TRUTH = {"za": -1.2, "ma": -6.0, "mq": -2.5, "mde": -8.0}
T = np.arange(0.0, 15.0, 0.02)
DE = us.multistep(T, "3211", 0.4, 0.035, start=1.0)


def builder(p):
    return control.ss([[p["za"], 1.0], [p["ma"], p["mq"]]], [[0.0], [p["mde"]]], np.eye(2),
                      np.zeros((2, 1)), inputs=["elevator"], outputs=["alpha", "q"],
                      states=["alpha", "q"])


def _outputs(theta):
    p = dict(zip(TRUTH, theta[:4]))
    y = control.forced_response(builder(p), T, DE, X0=theta[4:6]).outputs.T
    return y + np.array([theta[6], 0.0])  # the vane's offset on alpha


def test_bias_and_initial_state_bounds_against_the_written_out_information_matrix():
    rng = np.random.default_rng(1)
    clean = _outputs(np.array([*TRUTH.values(), 0.002, -0.01, 0.007]))
    noisy = clean + np.array([2e-4, 5e-4]) * rng.standard_normal(clean.shape)
    data = us.FlightData(T, {"elevator": DE}, {"alpha": noisy[:, 0], "q": noisy[:, 1]})
    res = us.output_error(builder, {k: 0.8 * v for k, v in TRUTH.items()}, data,
                          estimate=us.Nuisance(output_bias=["alpha"], initial_state=True))
    assert res.success
    theta = np.array([*res.params.values(), *res.initial_states[0], res.biases[0]["alpha"]])
    steps = 1e-6 * np.maximum(np.abs(theta), 1e-2)
    sens = np.stack([(_outputs(theta + h * e) - _outputs(theta - h * e)) / (2 * h)
                     for h, e in zip(steps, np.eye(theta.size))], axis=-1)  # (N, 2, 7)
    r = np.array([res.noise_cov["alpha"], res.noise_cov["q"]])
    info = np.einsum("kip,kiq,i->pq", sens, sens, 1.0 / r)
    std = np.sqrt(np.diag(np.linalg.inv(info)))
    assert res.biases_std[0]["alpha"] == pytest.approx(std[6], rel=1e-4)
    np.testing.assert_allclose(res.initial_states_std[0], std[4:6], rtol=1e-4)
    np.testing.assert_allclose([res.std[k] for k in TRUTH], std[:4], rtol=1e-4)
    # the estimate of the offset lies within a few of its bounds of the truth
    assert abs(res.biases[0]["alpha"] - 0.007) < 4 * res.biases_std[0]["alpha"]


def test_a_fit_without_nuisance_has_none():
    data = us.FlightData(T, {"elevator": DE}, dict(zip(("alpha", "q"),
                                                       _outputs(np.array([*TRUTH.values(), 0.0,
                                                                          0.0, 0.0])).T)))
    res = us.output_error(builder, {k: 0.9 * v for k, v in TRUTH.items()}, data)
    assert res.biases is None and res.biases_std is None and res.initial_states_std is None
