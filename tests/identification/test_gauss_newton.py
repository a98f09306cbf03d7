"""Tests of the likelihood, the damped Gauss-Newton step and the convergence test.

References: for a model linear in the parameters, ``y = X theta``, one
undamped Gauss-Newton step lands on the weighted least-squares solution,
computed independently by ``numpy.linalg.lstsq`` on rows scaled by
``R^-1/2`` (and with a parameter held at its bound, by ``lstsq`` on the
other columns); the normal equations against a brute-force sum over every
sample and output; the likelihood and noise estimate against their
formulas on the concatenated residuals; the damping sequence
0, 1e-3, 1e-2, ... written out by hand.
"""

import numpy as np
import pytest

from unsteady_ss.identification._gauss_newton import (
    CONVERGED,
    DAMPING_RESET,
    EXACT_FIT,
    FIRST_DAMPING,
    MAX_STEP_ATTEMPTS,
    RESIDUAL_LIMIT,
    VARIANCE_FLOOR,
    Point,
    Step,
    converged_at_point,
    convergence,
    damped_step,
    fits_to_rounding,
    free_parameters,
    is_singular,
    less_damping,
    measure,
    more_damping,
    negative_log_likelihood,
    noise_variance,
    normal_equations,
    signal_rms,
    solve_damped,
)

RNG = np.random.default_rng(42)
N, N_OUT, P = 200, 2, 3
X = RNG.normal(size=(N, N_OUT, P))  # the sensitivities of y = X theta
THETA_TRUE = np.array([1.0, -2.0, 0.5])
Z = X @ THETA_TRUE + RNG.normal(size=(N, N_OUT)) * [0.1, 0.3]
INF = np.full(P, np.inf)


def linear_point(theta, *, trial=False):
    """The Point of the linear model y = X theta against Z."""
    return measure(np.asarray(theta, float), [(X @ theta, X)], [Z], trial=trial)


def weighted_lstsq(noise, columns=slice(None), offset=0.0):
    """min sum v^T R^-1 v by numpy.linalg.lstsq on rows scaled by R^-1/2."""
    w = 1 / np.sqrt(noise)
    a = (X[:, :, columns] * w[None, :, None]).reshape(-1, X[:, :, columns].shape[2])
    return np.linalg.lstsq(a, ((Z - offset) * w).reshape(-1), rcond=None)[0]


def test_normal_equations_against_a_brute_force_sum():
    s2 = RNG.normal(size=(50, N_OUT, P))
    v = [RNG.normal(size=(N, N_OUT)), RNG.normal(size=(50, N_OUT))]
    s = [X, s2]
    r = np.array([0.5, 2.0])
    info, grad = normal_equations(v, s, r)
    want_info, want_grad = np.zeros((P, P)), np.zeros(P)
    for vj, sj in zip(v, s, strict=True):
        for k in range(vj.shape[0]):
            for o in range(N_OUT):
                want_info += np.outer(sj[k, o], sj[k, o]) / r[o]
                want_grad -= sj[k, o] * vj[k, o] / r[o]
    assert np.allclose(info, want_info, rtol=1e-12)
    assert np.allclose(grad, want_grad, rtol=1e-12)


def test_noise_and_likelihood_against_their_formulas():
    v = [RNG.normal(size=(30, N_OUT)), 2 * RNG.normal(size=(20, N_OUT))]
    every = np.concatenate(v)  # all 50 samples
    r = noise_variance(v)
    assert np.allclose(r, np.mean(every**2, axis=0), rtol=1e-14)
    cost = negative_log_likelihood(v, r)
    assert cost == pytest.approx(0.5 * np.sum(every**2 / r) + 0.5 * 50 * np.sum(np.log(r)),
                                 rel=1e-14)
    # at the re-estimated R the weighted sum is N n_out: J = N n_out / 2 + N/2 ln det R
    assert cost == pytest.approx(50 * N_OUT / 2 + 25 * np.sum(np.log(r)), rel=1e-13)
    assert np.all(noise_variance([np.zeros((5, 2))]) == VARIANCE_FLOOR)


def test_measure_rejects_a_trial_whose_residuals_reach_the_limit():
    huge = [(np.full((N, N_OUT), RESIDUAL_LIMIT), X)]
    assert measure(np.zeros(P), huge, [np.zeros((N, N_OUT))], trial=True) is None
    nan = [(np.full((N, N_OUT), np.nan), X)]
    assert measure(np.zeros(P), nan, [np.zeros((N, N_OUT))], trial=True) is None
    point = linear_point(THETA_TRUE)
    assert point.cost == negative_log_likelihood(point.residuals, point.noise)


def test_one_gauss_newton_step_solves_linear_least_squares():
    point = linear_point(np.zeros(P))
    info, grad = normal_equations(point.residuals, point.sensitivities, point.noise)
    step = damped_step(point, info, grad, -INF, INF, 0.0, linear_point)
    assert step is not None and step.damping == 0.0
    # weighted by the noise estimate of the start point, as the step is
    assert np.allclose(step.point.vector, weighted_lstsq(point.noise), rtol=1e-10)
    assert np.allclose(step.delta, step.point.vector - point.vector)
    # the Newton decrement g^T M^-1 g
    assert step.decrement == pytest.approx(grad @ np.linalg.solve(info, grad), rel=1e-10)


def test_a_parameter_held_at_its_bound_by_the_gradient():
    point0 = linear_point(np.zeros(P))
    free_solution = weighted_lstsq(point0.noise)
    bound = free_solution[0] + 0.5  # the optimum lies below: the bound holds
    lower = np.array([bound, -np.inf, -np.inf])
    point = linear_point(np.array([bound, 0.0, 0.0]))
    info, grad = normal_equations(point.residuals, point.sensitivities, point.noise)
    assert grad[0] > 0  # descent pushes theta_0 below its bound
    assert list(free_parameters(point.vector, lower, INF, grad)) == [False, True, True]
    step = damped_step(point, info, grad, lower, INF, 0.0, linear_point)
    want = weighted_lstsq(point.noise, slice(1, None), X[:, :, 0] * bound)
    assert step.point.vector[0] == bound
    assert np.allclose(step.point.vector[1:], want, rtol=1e-10)


def test_solve_damped_against_the_explicit_inverse():
    a = RNG.normal(size=(4, 4))
    info = a @ a.T + 4 * np.eye(4)
    grad = RNG.normal(size=4)
    free = np.array([True, False, True, True])
    step = solve_damped(info, grad, free, 0.3)
    sub = info[np.ix_(free, free)]
    want = -np.linalg.inv(sub + 0.3 * np.diag(np.diag(sub))) @ grad[free]
    assert step[1] == 0.0 and np.allclose(step[free], want, rtol=1e-12)


def test_damping_sequence_and_giving_up():
    # by hand: the damping grows 0 -> 1e-3 -> 1e-2 ..., and shrinks tenfold
    # after a success, to 0 at or below DAMPING_RESET
    seq = [0.0]
    for _ in range(MAX_STEP_ATTEMPTS - 1):
        seq.append(more_damping(seq[-1]))
    assert seq == pytest.approx([0.0] + [10.0**k for k in range(-3, 8)], rel=1e-12)  # to 1e7
    assert less_damping(1e-2) == pytest.approx(1e-3) and less_damping(DAMPING_RESET) == 0.0
    # from the first damping, successes divide by 10 down to DAMPING_RESET
    # (1e-6: three of them, by hand) and the next returns to 0, although
    # 1e-5 / 10 rounds to just above 1e-6
    shrinking = [FIRST_DAMPING]
    while shrinking[-1] > 0.0:
        shrinking.append(less_damping(shrinking[-1]))
    assert shrinking == pytest.approx([1e-3, 1e-4, 1e-5, 1e-6, 0.0], rel=1e-12)
    point = linear_point(np.zeros(P))
    info, grad = normal_equations(point.residuals, point.sensitivities, point.noise)
    tried = []

    def refuse(vec):
        tried.append(vec)
        return None

    assert damped_step(point, info, grad, -INF, INF, 0.0, refuse) is None
    assert len(tried) == MAX_STEP_ATTEMPTS
    free = np.ones(P, bool)
    for vec, lam in zip(tried, seq, strict=True):
        assert np.allclose(vec, point.vector + solve_damped(info, grad, free, lam), rtol=1e-14)


def test_a_refused_trial_is_damped_and_the_next_accepted():
    point = linear_point(np.zeros(P))
    info, grad = normal_equations(point.residuals, point.sensitivities, point.noise)
    calls = []

    def twice_refused(vec):
        calls.append(vec)
        return None if len(calls) <= 2 else linear_point(vec, trial=True)

    step = damped_step(point, info, grad, -INF, INF, 0.0, twice_refused)
    # tried at 0, 1e-3, then accepted at 1e-2: the next iteration starts at 1e-3
    assert len(calls) == 3 and step.damping == pytest.approx(1e-3)
    want = point.vector + solve_damped(info, grad, np.ones(P, bool), 1e-2)
    assert np.allclose(step.point.vector, want, rtol=1e-14)


def _point(vector, noise, n_samples=100):
    residuals = [np.zeros((n_samples, len(noise)))]
    return Point(np.asarray(vector, float), [], [], residuals, np.asarray(noise, float), 0.0)


@pytest.mark.parametrize(("costs", "delta", "decrement", "damping", "noise", "expected"), [
    ([10.0, 10.0 - 1e-9], [1e-8, 0.0], 1.0, 0.0, [1.0, 1.0], CONVERGED),  # small f and x
    ([10.0, 9.0], [1e-8, 0.0], 1e-7, 0.0, [1.0, 1.0], CONVERGED),  # decrement < ftol N n_out
    ([10.0, 9.0], [1e-8, 0.0], 1.0, 0.0, [1.0, 1.0], None),  # cost still falling
    ([10.0, 9.0], [1e-8, 0.0], 1.0, 0.0, [1e-30, 1e-30], EXACT_FIT),  # noise-free fit
    ([10.0, 10.0], [1e-3, 0.0], 1e-7, 0.0, [1.0, 1.0], CONVERGED),  # tiny step in std
    ([10.0, 10.0], [1e-3, 0.0], 1e-7, 1e-3, [1.0, 1.0], None),  # damped: not tiny
    ([10.0, 10.0], [1e-3, 0.0], 1e-5, 0.0, [1.0, 1.0], None),  # step too large
])
def test_convergence_cases(costs, delta, decrement, damping, noise, expected):
    # ftol 1e-8, xtol 1e-6; N n_out = 200, so ftol N n_out = 2e-6; signal RMS 1
    point = _point([1.0, 2.0], noise)
    step = Step(point, np.array(delta), decrement, damping)
    assert convergence(costs, step, np.ones(2), 1e-8, 1e-6) == expected


@pytest.mark.parametrize(("scale", "ftol", "expected"), [
    (1e-4, 1e-8, True),  # step 1e-4 std: d^T M d = 2e-8 < 1e-6 and < ftol N n_out = 2e-6
    (1e-2, 1e-8, False),  # step 1e-2 std: d^T M d = 2e-4, above 1e-6
    (1e-4, 1e-12, False),  # tiny in std, but the predicted decrease is above ftol N n_out
])
def test_convergence_at_a_point_from_the_predicted_step(scale, ftol, expected):
    # M = diag(4, 9), the gradient chosen so that the Gauss-Newton step
    # d = -M^-1 g is `scale` standard deviations (1/2, 1/3) in each
    # parameter: its decrement -g^T d = d^T M d = 2 scale^2, by hand.
    info = np.diag([4.0, 9.0])
    step = scale * np.array([0.5, 1.0 / 3.0])
    grad = -info @ step
    point = _point([1.0, 2.0], [1.0, 1.0])  # N n_out = 200
    assert converged_at_point(point, info, grad, np.full(2, -np.inf), np.full(2, np.inf),
                              ftol) is expected


def test_convergence_at_a_point_ignores_a_parameter_held_at_its_bound():
    # The first parameter sits at its lower bound and the gradient pushes it
    # down (its step would be -1e3 std): held there, the free step is tiny.
    info = np.eye(2)
    grad = np.array([1e3, -1e-5])
    point = _point([0.0, 2.0], [1.0, 1.0])
    assert converged_at_point(point, info, grad, np.array([0.0, -np.inf]), np.full(2, np.inf),
                              1e-8)
    assert not converged_at_point(point, info, grad, np.full(2, -np.inf), np.full(2, np.inf),
                                  1e-8)


def test_singular_information_and_rounding_level():
    assert is_singular(np.array([[1.0, 2.0], [2.0, 4.0]]))
    assert is_singular(np.array([[1.0, np.nan], [0.0, 1.0]]))
    assert not is_singular(np.eye(2))
    # audit: the rank is that of the unit-diagonal matrix, the same in any
    # units: a parameter 1e9 times smaller in its units (diagonal 1e-18 of
    # the other's) is identified; one the outputs ignore (diagonal 0) is not
    x = np.random.default_rng(1).normal(size=(40, 2)) * [1.0, 1e-9]
    assert not is_singular(x.T @ x)
    assert is_singular(np.diag([1.0, 0.0]))
    z = [np.column_stack([np.full(10, 3.0), np.zeros(10)]), np.column_stack([np.full(30, 3.0),
                                                                              np.zeros(30)])]
    rms = signal_rms(z)
    assert rms[0] == pytest.approx(3.0, rel=1e-15) and 0 < rms[1] <= 1e-299
    assert list(fits_to_rounding(np.array([(2.9e-10) ** 2, 1.0]), np.array([3.0, 3.0]))) == [
        True, False]
