"""A textbook steady-state Kalman filter, written for the tests (not taken from the package).

The process noise of one sample by quadrature (``scipy.integrate.quad_vec``
of ``exp(A s) G G^T exp(A^T s)``), the prediction covariance by iterating
the textbook covariance recursion (prediction, gain, update; Maybeck,
*Stochastic Models, Estimation and Control* I, 1979, Ch. 5) to convergence,
the input linear between samples (its first-order-hold matrices by one
matrix exponential), and the innovations and their likelihood step by step.
"""

import numpy as np
import scipy.integrate
import scipy.linalg


def quadrature_q(a, gg, dt):
    """``int_0^dt exp(A s) G G^T exp(A^T s) ds`` by adaptive quadrature."""
    return scipy.integrate.quad_vec(lambda s: scipy.linalg.expm(a * s) @ gg
                                    @ scipy.linalg.expm(a.T * s), 0.0, dt,
                                    epsabs=1e-16, epsrel=1e-12)[0]


def textbook_filter(a, b, c, d, gg, r, u, z, dt, x0=None, innovations=False):
    """``(K, B, J)``: the steady-state gain, the innovations' covariance and the cost.

    ``z_k = C x_k + D u_k + v_k``, ``E[v v^T] = r``; ``gg = F F^T``; `u`
    (N, m) and `z` (N, p) the samples; `x0` the filter's start (default
    zero); `innovations`: also return them, (N, p).
    """
    n, m = a.shape[0], b.shape[1]
    phi, q = scipy.linalg.expm(a * dt), quadrature_q(a, gg, dt)
    p = np.eye(n)
    for _ in range(20000):  # the prediction covariance to convergence
        s = c @ p @ c.T + r
        k = p @ c.T @ np.linalg.inv(s)
        p_new = phi @ (p - k @ c @ p) @ phi.T + q
        if np.max(np.abs(p_new - p)) < 1e-16:
            break
        p = p_new
    s = c @ p @ c.T + r
    k = p @ c.T @ np.linalg.inv(s)
    big = np.zeros((n + 2 * m,) * 2)  # the first-order hold: u linear between samples
    big[:n, :n], big[:n, n:n + m], big[n:n + m, n + m:] = a * dt, b * dt, np.eye(m)
    e = scipy.linalg.expm(big)
    g1, g2 = e[:n, n:n + m], e[:n, n + m:]
    x, nus = np.zeros(n) if x0 is None else np.asarray(x0, float), []
    for i in range(z.shape[0]):
        nus.append(z[i] - c @ x - d @ u[i])
        if i + 1 < z.shape[0]:
            x = phi @ (x + k @ nus[-1]) + (g1 - g2) @ u[i] + g2 @ u[i + 1]
    nus = np.array(nus)
    cost = (0.5 * np.einsum("ki,ij,kj->", nus, np.linalg.inv(s), nus)
            + 0.5 * z.shape[0] * np.linalg.slogdet(s)[1])
    return (k, s, cost, nus) if innovations else (k, s, cost)


def textbook_time_varying_cost(a, b, c, d, gg, r, u, z, dt, p0):
    """``J`` of the time-varying Kalman filter started at ``x = 0`` with prediction covariance
    `p0`: ``1/2 sum nu_k^T S_k^-1 nu_k + 1/2 sum ln det S_k``, step by step (Maybeck 1979,
    Ch. 5)."""
    n, m = a.shape[0], b.shape[1]
    phi, q = scipy.linalg.expm(a * dt), quadrature_q(a, gg, dt)
    big = np.zeros((n + 2 * m,) * 2)
    big[:n, :n], big[:n, n:n + m], big[n:n + m, n + m:] = a * dt, b * dt, np.eye(m)
    e = scipy.linalg.expm(big)
    g1, g2 = e[:n, n:n + m], e[:n, n + m:]
    x, p, cost = np.zeros(n), np.array(p0, float), 0.0
    for i in range(z.shape[0]):
        s = c @ p @ c.T + r
        k = p @ c.T @ np.linalg.inv(s)
        nu = z[i] - c @ x - d @ u[i]
        cost += 0.5 * nu @ np.linalg.solve(s, nu) + 0.5 * np.linalg.slogdet(s)[1]
        x, p = x + k @ nu, (np.eye(n) - k @ c) @ p
        if i + 1 < z.shape[0]:
            x = phi @ x + (g1 - g2) @ u[i] + g2 @ u[i + 1]
            p = phi @ p @ phi.T + q
    return cost


def stationary_covariance(a, gg, dt):
    """The stationary covariance of ``x' = A x + F w`` by iterating ``X = Phi X Phi^T + Q``."""
    phi, q = scipy.linalg.expm(a * dt), quadrature_q(a, gg, dt)
    x = q.copy()
    for _ in range(200000):
        x_new = phi @ x @ phi.T + q
        if np.max(np.abs(x_new - x)) <= 1e-15 * np.max(np.abs(x_new)):
            return x_new
        x = x_new
    raise RuntimeError("the stationary covariance did not converge")
