"""FilterErrorResult.fit_statistics against numpy and an independent information matrix.

References, written for the tests and not taken from the package: the table's columns by
numpy from the result's own estimates, bounds and correlations; the Cramér-Rao bounds again
from the innovations of the textbook steady-state Kalman filter (tests/_kalman_reference.py),
their sensitivities by central differences, the Fisher information of Gaussian innovations
``M_ij = sum_k dnu_k/dth_i^T B^-1 dnu_k/dth_j + N/2 tr(B^-1 dB/dth_i B^-1 dB/dth_j)``
(Maine & Iliff 1986, Ch. 5); the output-error table of the same numbers, which must be the
same function's.
"""

import numpy as np
from _kalman_reference import textbook_filter
from test_filter_error import DT, builder, record

import unsteady_ss as us

FIT = us.filter_error(builder, {"a": -0.5, "b": 1.0}, record(0), process_noise={"x": 0.1})


def _innovations(theta, data):
    """The textbook filter's innovations (N,) and B at ``theta = (a, b, F, sqrt R)``."""
    a, b, f, sigma = theta
    u, z = data.inputs["u"][:, None], data.outputs["x"][:, None]
    _, s, _, nu = textbook_filter(np.array([[a]]), np.array([[b]]), np.eye(1), np.zeros((1, 1)),
                                  np.array([[f * f]]), np.array([[sigma * sigma]]), u, z, DT,
                                  innovations=True)
    return nu[:, 0], s[0, 0]


def test_the_table_is_the_results_numbers_by_numpy():
    assert FIT.success, FIT.message
    table = FIT.fit_statistics()
    names = ["a", "b", "F[x]", "R[x]"]
    assert table.index.tolist() == names
    estimate = np.array([FIT.params["a"], FIT.params["b"], FIT.process_noise["x"],
                         np.sqrt(FIT.noise_cov["x"])])
    std = np.array([FIT.std[k] for k in names])
    np.testing.assert_allclose(table["estimate"].to_numpy().ravel(), estimate, rtol=1e-15)
    np.testing.assert_allclose(table["std"].to_numpy().ravel(), std, rtol=1e-15)
    np.testing.assert_allclose(table["std_percent"].to_numpy().ravel(),
                               100 * std / np.abs(estimate), rtol=1e-14)
    np.testing.assert_allclose(table["t_ratio"].to_numpy().ravel(), estimate / std, rtol=1e-14)
    np.testing.assert_allclose(table["correlation"].loc[names, names].to_numpy(),
                               np.asarray(FIT.corr), rtol=1e-15)


def test_the_bounds_are_the_innovations_information():
    data = record(0)
    theta = np.array([FIT.params["a"], FIT.params["b"], FIT.process_noise["x"],
                      np.sqrt(FIT.noise_cov["x"])])
    nu0, _ = _innovations(theta, data)
    d_nu, d_b = [], []
    for i in range(4):
        h = 1e-6 * max(abs(theta[i]), 1e-3)
        up, down = theta.copy(), theta.copy()
        up[i] += h
        down[i] -= h
        (nu_p, b_p), (nu_m, b_m) = _innovations(up, data), _innovations(down, data)
        d_nu.append((nu_p - nu_m) / (2 * h))
        d_b.append((b_p - b_m) / (2 * h))
    d_nu, d_b = np.array(d_nu), np.array(d_b)
    b = _innovations(theta, data)[1]
    info = d_nu @ d_nu.T / b + 0.5 * nu0.size * np.outer(d_b, d_b) / b**2
    std = np.sqrt(np.diag(np.linalg.inv(info)))
    table = FIT.fit_statistics()
    # measured: the package's bounds within 5e-6 of these (the differences' error)
    np.testing.assert_allclose(table["std"].to_numpy().ravel(), std, rtol=1e-4)


def test_it_is_the_output_error_tables_function():
    # An output-error result of the same estimates, bounds and correlations (a, b) gives the
    # same rows: one function makes both tables.
    rows = ["a", "b"]
    block = np.asarray(FIT.corr)[:2, :2]
    std = np.array([FIT.std[k] for k in rows])
    oe = us.OutputErrorResult(
        params={k: FIT.params[k] for k in rows}, std={k: FIT.std[k] for k in rows},
        std_corrected=None, corr=block, cov=block * np.outer(std, std), names=rows,
        noise_cov=dict(FIT.noise_cov), residuals=(), fitted=(), initial_states=None,
        biases=None, cost_history=[FIT.cost], iterations=FIT.iterations, simulations=1,
        success=True, message="made from the filter-error fit")
    fe = FIT.fit_statistics()
    fe = fe.loc[rows, [c for c in fe.columns if c[0] != "correlation" or c[1] in rows]]
    assert fe.equals(oe.fit_statistics())


def test_a_failed_fit_has_nan_bounds_in_its_table():
    # std NaN unless success (the result's rule): the table carries them, not 0 or inf
    failed = us.filter_error(builder, {"a": -0.5, "b": 1.0}, record(0), process_noise={"x": 0.1},
                             options=us.OutputErrorOptions(max_iterations=1))
    assert not failed.success and failed.message == "stopped: 1 iterations"
    assert np.isnan(failed.fit_statistics()["std"].to_numpy()).all()
