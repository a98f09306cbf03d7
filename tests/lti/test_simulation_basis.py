"""Tests of the block-diagonal simulator (issue 15, item 1).

References: the closed-form response of a scalar mode ``z' = lam z + b u``
to an input linear in time (for which the first-order hold is exact),

    z(t) = e^{lam t} z0 + b [alpha (e^{lam t} - 1) / lam
                             + beta (e^{lam t} - 1 - lam t) / lam^2],

for ``u = alpha + beta t`` (integration by parts, by hand), the double
integrator's polynomial response, and the dense first-order-hold
recursion run step by step with ``scipy.linalg.expm`` (a second method).
"""

import numpy as np
import pytest
from scipy import linalg

from unsteady_ss.lti import _simulation as sim
from unsteady_ss.lti._simulation import block_diagonal_basis, foh_matrices, simulate


@pytest.fixture(autouse=True, params=["block basis", "prefix recursion"])
def path(request, monkeypatch):
    """Every test on both paths of simulate (long and short records)."""
    monkeypatch.setattr(sim, "PREFIX_MAX_WORK", 0 if request.param == "block basis" else 1e30)
    return request.param


def _modal_closed_form(lam, b, z0, alpha, beta, t):
    e = np.exp(lam * t)
    return e * z0 + b * (alpha * (e - 1) / lam + beta * (e - 1 - lam * t) / lam**2)


def _dense_reference(a, b, c, d, u, dt, x0):
    """x_{k+1} = Phi x_k + (G1 - G2) u_k + G2 u_{k+1}, step by step (expm)."""
    phi, g1, g2 = foh_matrices(a, b, dt)
    x, out = np.array(x0, float), []
    for k in range(u.shape[0]):
        out.append(c @ x + d @ u[k])
        if k + 1 < u.shape[0]:
            x = phi @ x + (g1 - g2) @ u[k] + g2 @ u[k + 1]
    return np.array(out)


def _real_modal_system(rng):
    """A real 5-state A = V diag(lam) V^{-1} with a complex pair, and V."""
    lam = np.array([-1.0, -3.0, -0.5 + 2.0j, -0.5 - 2.0j, -7.0])
    w = rng.normal(size=(5, 5)) + 1j * rng.normal(size=(5, 5))
    w[:, 3] = w[:, 2].conj()
    w[:, [0, 1, 4]] = w[:, [0, 1, 4]].real
    return (w @ np.diag(lam) @ np.linalg.inv(w)).real, w, lam


def test_simulate_equals_the_closed_form_modal_response_to_a_ramp():
    rng = np.random.default_rng(3)
    a, w, lam = _real_modal_system(rng)
    b = rng.normal(size=(5, 1))
    c = rng.normal(size=(3, 5))
    d = rng.normal(size=(3, 1))
    x0 = rng.normal(size=5)
    dt, alpha, beta = 0.01, 0.3, -0.7
    t = np.arange(2000) * dt
    y = simulate(a, b, c, d, (alpha + beta * t)[:, None], dt, x0)
    w_inv = np.linalg.inv(w)
    z = np.array([_modal_closed_form(lam[i], (w_inv @ b)[i, 0], (w_inv @ x0)[i], alpha, beta, t)
                  for i in range(5)])
    exact = (c @ w @ z).real.T + (alpha + beta * t)[:, None] @ d.T
    assert np.max(np.abs(y - exact)) < 1e-12 * np.max(np.abs(exact))


def test_defective_double_integrator_and_a_close_pair_are_exact():
    # x1' = x2, x2' = u (a Jordan block at 0), x3' = -x3 + u, x4' = -(1 + 1e-5) x4 + u
    # (eigenvalues 1e-5 apart: one cluster). u = 1: x1 = t^2/2 + x2(0) t + x1(0),
    # x2 = t + x2(0); x3, x4 from the closed form above.
    a = np.zeros((4, 4))
    a[0, 1], a[2, 2], a[3, 3] = 1.0, -1.0, -(1 + 1e-5)
    a[2, 3] = 0.3  # couple the close pair so the cluster is not already diagonal
    b = np.array([[0.0], [1.0], [1.0], [1.0]])
    x0 = np.array([0.2, -0.1, 0.0, 0.5])
    dt = 0.02
    t = np.arange(3000) * dt
    y = simulate(a, b, np.eye(4), np.zeros((4, 1)), np.ones((t.size, 1)), dt, x0)
    assert np.allclose(y[:, 0], t**2 / 2 + x0[1] * t + x0[0], rtol=1e-12, atol=1e-12)
    assert np.allclose(y[:, 1], t + x0[1], rtol=1e-12, atol=1e-12)
    ref = _dense_reference(a, b, np.eye(4), np.zeros((4, 1)), np.ones((t.size, 1)), dt, x0)
    assert np.max(np.abs(y - ref)) < 1e-11 * np.max(np.abs(ref))


def test_two_inputs_and_an_initial_state_match_the_dense_recursion():
    rng = np.random.default_rng(8)
    a, _, _ = _real_modal_system(rng)
    b, c, d = rng.normal(size=(5, 2)), rng.normal(size=(2, 5)), rng.normal(size=(2, 2))
    u = rng.normal(size=(400, 2))
    x0 = rng.normal(size=5)
    y = simulate(a, b, c, d, u, 0.05, x0)
    ref = _dense_reference(a, b, c, d, u, 0.05, x0)
    assert np.max(np.abs(y - ref)) < 1e-12 * np.max(np.abs(ref))


def test_a_long_free_decay_is_flushed_to_zero_not_left_subnormal(path):
    # A pulse, then 40000 samples of free decay (several filter chunks): the
    # fast mode sinks below the smallest normal number; the result agrees
    # with the dense recursion and the tail holds no subnormal values.
    a = np.array([[-70.0, 0.0], [0.0, -2.0]])
    b = np.array([[1.0], [1.0]])
    n = 40000
    u = np.zeros((n, 1))
    u[:50] = 1.0
    dt = 0.01
    y = simulate(a, b, np.eye(2), np.zeros((2, 1)), u, dt)
    if path == "block basis":  # flushed after the first chunk
        tail = np.abs(y[sim.SIM_CHUNK:, 0])
        assert not np.any((tail > 0) & (tail < np.finfo(float).tiny))
    ref = _dense_reference(a, b, np.eye(2), np.zeros((2, 1)), u[:3000], dt, np.zeros(2))
    assert np.max(np.abs(y[:3000] - ref)) < 1e-12 * np.max(np.abs(ref))
    # slow mode, exactly: u = 1 up to t1 = 49 dt, a ramp down to 0 at t2 = 50 dt,
    # then free decay z(t) = z(t2) e^{-2 (t - t2)}
    t1, t2 = 49 * dt, 50 * dt
    z1 = _modal_closed_form(-2.0, 1.0, 0.0, 1.0, 0.0, t1)
    z2 = _modal_closed_form(-2.0, 1.0, z1, 1.0, -1.0 / dt, dt)
    t = np.arange(n) * dt
    exact = z2 * np.exp(-2.0 * (t[50:] - t2))
    normal = exact > sim.FLUSH_BELOW
    assert np.allclose(y[50:, 1][normal], exact[normal], rtol=1e-10, atol=0)
    assert np.all(np.abs(y[50:, 1][~normal]) < 2 * sim.FLUSH_BELOW)


def test_short_records_take_the_prefix_path_and_agree_with_the_basis(monkeypatch):
    # The default dispatch: up to n N log2(N) = PREFIX_MAX_WORK no basis is
    # built; one sample more and the basis is used; the two paths agree.
    rng = np.random.default_rng(5)
    a, _, _ = _real_modal_system(rng)
    b, c, d = rng.normal(size=(5, 1)), rng.normal(size=(2, 5)), rng.normal(size=(2, 1))
    monkeypatch.setattr(sim, "PREFIX_MAX_WORK", 5 * 1499 * np.log2(1499))  # the fixture's undone
    u = rng.normal(size=(1499, 1))
    assert sim.uses_prefix(5, 1499) and not sim.uses_prefix(5, 1500)
    calls = []
    kernel = sim.block_diagonal_basis  # what simulate calls once its arguments are checked
    monkeypatch.setattr(sim, "block_diagonal_basis", lambda m: calls.append(m) or kernel(m))
    short = simulate(a, b, c, d, u, 0.01)
    assert not calls
    longer = simulate(a, b, c, d, np.vstack([u, u[:1]]), 0.01)
    assert len(calls) == 1
    assert np.max(np.abs(longer[:u.shape[0]] - short)) < 1e-12 * np.max(np.abs(short))


@pytest.mark.parametrize("seed", range(6))
def test_block_diagonal_basis_decouples_random_matrices(seed):
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(9, 9))
    v, v_inv, ranges = block_diagonal_basis(a)
    assert np.allclose(v @ v_inv, np.eye(9), atol=1e-10)
    blk = v_inv @ a @ v
    mask = np.zeros_like(blk, dtype=bool)
    for lo, hi in ranges:
        mask[lo:hi, lo:hi] = True
    assert ranges[0][0] == 0 and ranges[-1][1] == 9
    assert np.max(np.abs(blk[~mask])) < 1e-10 * np.max(np.abs(a))
    assert np.allclose(np.sort_complex(linalg.eigvals(blk)), np.sort_complex(linalg.eigvals(a)))


def test_an_ill_conditioned_split_falls_back_to_one_triangular_block():
    # eigenvalues -1 and -1.01 with a coupling of 1e5: decoupling would need a
    # basis of condition ~ 1e14 > MAX_BASIS_CONDITION, so no split is made
    a = np.array([[-1.0, 1e5], [0.0, -1.01]])
    assert block_diagonal_basis(a)[2] == [(0, 2)]
    b = np.array([[0.0], [1.0]])
    u = np.ones((500, 1))
    y = simulate(a, b, np.eye(2), np.zeros((2, 1)), u, 0.01)
    ref = _dense_reference(a, b, np.eye(2), np.zeros((2, 1)), u, 0.01, np.zeros(2))
    assert np.max(np.abs(y - ref)) < 1e-12 * np.max(np.abs(ref))


def test_a_defective_complex_pair_runs_in_the_complex_schur_cluster():
    # [[R, I], [0, R]] with R of eigenvalues -0.5 +- 2j: a repeated, defective
    # complex pair (one cluster of four, not triangular in real arithmetic)
    r = np.array([[-0.5, 2.0], [-2.0, -0.5]])
    a = np.block([[r, np.eye(2)], [np.zeros((2, 2)), r]])
    assert block_diagonal_basis(a)[2] == [(0, 4)]
    rng = np.random.default_rng(11)
    b, c, d = rng.normal(size=(4, 1)), rng.normal(size=(3, 4)), rng.normal(size=(3, 1))
    u = np.sin(0.01 * np.arange(3000))[:, None]
    x0 = rng.normal(size=4)
    y = simulate(a, b, c, d, u, 0.01, x0)
    ref = _dense_reference(a, b, c, d, u, 0.01, x0)
    assert np.max(np.abs(y - ref)) < 1e-12 * np.max(np.abs(ref))


def test_long_record_sensitivities_match_the_closed_form_and_the_short_path(monkeypatch):
    # x' = -a x + b u, y = c x + d u, u = 1, x(0) = x0 (by hand):
    #   x = x0 e^{-at} + (b/a)(1 - e^{-at}),
    #   dy/da = c [-t x0 e^{-at} - (b/a^2)(1 - e^{-at}) + (b/a) t e^{-at}],
    #   dy/db = c (1 - e^{-at}) / a,  dy/dc = x,  dy/dd = 1,  dy/dx0 = c e^{-at}.
    monkeypatch.setattr(sim, "PREFIX_MAX_WORK", 0)  # the long-record path
    a, b, c, d, x0 = 0.8, 1.5, 3.0, -0.2, 0.4
    mats = (np.array([[-a]]), np.array([[b]]), np.array([[c]]), np.array([[d]]))
    one, zero = np.ones((1, 1)), np.zeros((1, 1))
    derivs = [(-one, zero, zero, zero), (zero, one, zero, zero), (zero, zero, one, zero),
              (zero, zero, zero, one)]
    dt = 0.005
    t = np.arange(4000) * dt
    u = np.ones((t.size, 1))
    y, sens = sim.simulate_with_sensitivities(*mats, derivs, u, dt, np.array([x0]), 1)
    e = np.exp(-a * t)
    x = x0 * e + b / a * (1 - e)
    expected = [c * (-t * x0 * e - b / a**2 * (1 - e) + b / a * t * e), c * (1 - e) / a, x,
                np.ones_like(t), c * e]
    assert np.allclose(y[:, 0], c * x + d, rtol=1e-12, atol=1e-14)
    for got, ref in zip(sens, expected, strict=True):
        assert np.allclose(got[:, 0], ref, rtol=1e-10, atol=1e-12)
    monkeypatch.setattr(sim, "PREFIX_MAX_WORK", 1e30)  # the prefix path, same record
    y_short, sens_short = sim.simulate_with_sensitivities(*mats, derivs, u, dt, np.array([x0]), 1)
    assert np.allclose(y, y_short, rtol=1e-12, atol=1e-14)
    for got, ref in zip(sens, sens_short, strict=True):
        assert np.allclose(got, ref, rtol=1e-10, atol=1e-12)
