"""The filter-error method's batched kernels against independent computations.

References, each written here and not taken from the package:
- the sampled model of Eqs. 3-4 and 14 (the transition, the first-order-hold
  input terms over ``r`` fine steps and the process noise of one sample) by
  adaptive quadrature of their defining integrals (``scipy.integrate.quad_vec``;
  the process noise by tests/_kalman_reference.py's quadrature) and
  ``scipy.linalg.expm`` of ``A dt``;
- the innovations' covariance ``B = C P C^T + R`` of the steady-state filter,
  its sensitivities (Eq. 15's Stein equation and what follows, all parameters
  at once) against central differences of ``B`` from
  ``scipy.linalg.solve_discrete_are`` (QZ; the package's filter solves the
  Riccati equation by doubling).
"""

from types import SimpleNamespace

import numpy as np
import scipy.integrate
import scipy.linalg
from _kalman_reference import quadrature_q
from test_filter_error import SP_TRUTH, short_period, short_period_record

from unsteady_ss._threads import single_blas_thread
from unsteady_ss.identification import _filter_error as fem
from unsteady_ss.identification._estimator import checked_request


def foh_by_quadrature(a, h):
    """``int_0^h exp(A (h - s)) ds`` and ``int_0^h exp(A (h - s)) s / h ds`` (``B = I``)."""
    def integrand(s):
        e = scipy.linalg.expm(a * (h - s))
        return np.concatenate([e, e * s / h])

    both = scipy.integrate.quad_vec(integrand, 0.0, h, epsabs=1e-16, epsrel=1e-13)[0]
    n = a.shape[0]
    return both[:n], both[n:]


def test_batched_sampling_against_quadrature():
    # several models and noises in one call: the shared model (two noises) sampled once, a
    # repeated pair given back as kept; r = 3 fine steps a sample (Eq. 14) and r = 1
    a1 = np.array([[-1.2, 1.0], [-6.0, -2.0]])
    a2 = np.array([[-1.3, 1.0], [-5.5, -2.5]])
    ff1, ff2 = np.diag([4e-4, 2.5e-3]), np.array([[1e-3, 2e-4], [2e-4, 4e-3]])
    pairs = [(a1, ff1), (a2, ff1), (a1, ff2), (a2, ff1)]
    dt = 0.05
    noises = {k: quadrature_q(*pairs[k], dt) for k in range(3)}
    for r in (1, 3):
        problem = SimpleNamespace(sampling={})
        got = fem._sampled_all(problem, pairs, dt, r)
        assert len(problem.sampling) == 2  # one sampling per model
        assert got[3][2] is got[1][2]
        holds = [foh_by_quadrature(a, dt / r) for a in (a1, a2)]
        for k, ((a, ff), (phi, terms, q)) in enumerate(zip(pairs, got, strict=True)):
            g1, g2 = holds[k % 2]
            phi_h = scipy.linalg.expm(a * dt / r)
            np.testing.assert_allclose(phi, scipy.linalg.expm(a * dt), rtol=1e-12, atol=1e-14)
            assert len(terms) == r
            for i, (first, second) in enumerate(terms):  # (14)
                power = np.linalg.matrix_power(phi_h, r - 1 - i)
                np.testing.assert_allclose(first, power @ (g1 - g2), rtol=1e-10, atol=1e-15)
                np.testing.assert_allclose(second, power @ g2, rtol=1e-10, atol=1e-15)
            np.testing.assert_allclose(q, noises[(0, 1, 2, 1)[k]], rtol=1e-10, atol=1e-18)


def innovation_cov(theta, f, root, dt):
    """``B`` of the steady-state filter of the short-period model by scipy's DARE (QZ)."""
    sys = short_period(dict(zip(SP_TRUTH, theta, strict=True)))
    a, c = np.asarray(sys.A), np.asarray(sys.C)
    q = quadrature_q(a, np.diag(np.square(f)), dt)
    r = np.diag(np.square(root))
    p = scipy.linalg.solve_discrete_are(scipy.linalg.expm(a * dt).T, c.T, q, r)
    return c @ p @ c.T + r


@single_blas_thread
def test_innovation_covariance_sensitivities_against_differences_of_scipy_dare():
    data = short_period_record(5, duration=4.0)
    start = {k: 0.9 * v for k, v in SP_TRUTH.items()}
    request = checked_request(short_period, start, data, None, None, None, None)
    problem = fem._set_up(request, {"alpha": 0.02, "q": 0.04}, None)
    vector = problem.start
    linear = fem._linearised(problem, vector)
    n, dt = len(SP_TRUTH), data.dt
    split = (n, n + 2)  # the model parameters, F on alpha and q, sqrt R of alpha and q
    scale = 0.0
    diffs = []
    for i in range(vector.size):
        h = 1e-4 * abs(vector[i])
        up, down = vector.copy(), vector.copy()
        up[i] += h
        down[i] -= h
        plus, minus = (innovation_cov(*np.split(v, split), dt) for v in (up, down))
        diffs.append((plus - minus) / (2 * h))
        scale = max(scale, np.max(np.abs(diffs[-1])))
    for i, name in enumerate(problem.all_names):
        got = linear[i][0][1]
        # each entry to the forward differences' truncation of its own size (m_de moves
        # only B's input matrix: no dB at all)
        bound = 2e-5 * np.max(np.abs(diffs[i])) + 1e-12 * scale
        assert np.max(np.abs(got - diffs[i])) <= bound, (name, got, diffs[i])
