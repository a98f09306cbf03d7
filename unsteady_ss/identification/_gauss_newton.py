"""The likelihood, the damped Gauss-Newton step and the convergence test.

For residuals ``v_k = z_k - y_k(theta)`` of Gaussian output noise with a
diagonal covariance ``R`` the negative log-likelihood is
``J = 1/2 sum_k v_k^T R^-1 v_k + N/2 ln det R`` (:func:`negative_log_likelihood`),
minimised over ``R`` by ``R = diag(sum v v^T / N)`` (:func:`noise_variance`).
The Gauss-Newton (modified Newton-Raphson) step solves
``(M + lambda diag M) d = -g`` with the information matrix
``M = sum S^T R^-1 S`` and gradient ``g = -sum S^T R^-1 v``
(:func:`normal_equations`), on the parameters not held at a bound, and is
projected on the bounds; the Levenberg-Marquardt damping ``lambda`` grows
tenfold after each failed step (:func:`more_damping`) and shrinks tenfold
after an accepted one (:func:`less_damping`). See Jategaonkar, "Flight
Vehicle System Identification", 2nd ed., AIAA 2015, Ch. 4.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

__all__ = [
    "CONVERGED",
    "CONVERGED_AT_POINT",
    "DAMPING_FACTOR",
    "DAMPING_RESET",
    "DAMPING_RTOL",
    "EXACT_FIT",
    "EXACT_FIT_RATIO",
    "FILTER_SCALE_FLOOR",
    "FIRST_DAMPING",
    "MAX_STEP_ATTEMPTS",
    "Point",
    "RESIDUAL_LIMIT",
    "STALLED_STEPS",
    "Step",
    "TINY_DECREMENT",
    "VARIANCE_FLOOR",
    "converged_at_point",
    "convergence",
    "damped_step",
    "filter_damped_step",
    "filter_exact_fit",
    "filter_stop",
    "fits_to_rounding",
    "free_parameters",
    "innovation_cost",
    "is_singular",
    "less_damping",
    "measure",
    "more_damping",
    "negative_log_likelihood",
    "noise_variance",
    "normal_equations",
    "signal_rms",
    "solve_damped",
    "unit_diagonal",
]

#: Damping after the first failed step: small beside the diagonal of M, so
#: the step stays close to the Gauss-Newton one.
FIRST_DAMPING = 1e-3

#: The damping grows by this factor after a failed step and shrinks by it
#: after an accepted one (Levenberg-Marquardt).
DAMPING_FACTOR = 10.0

#: After an accepted step a damping at or below this returns to 0 (a pure
#: Gauss-Newton step): it no longer changes the step noticeably.
DAMPING_RESET = 1e-6
#: The dampings are FIRST_DAMPING times powers of DAMPING_FACTOR, rounded
#: on the way (1e-5 / 10 = 1.0000000000000002e-06): one within this
#: relative distance of DAMPING_RESET counts as at it.
DAMPING_RTOL = 1e-9

#: Failed steps in one iteration before the search gives up: the last one
#: tried is damped by at least 1e7 (from 0: 0, 1e-3, ..., 1e7), a scaled
#: gradient step some 1e-7 of the Gauss-Newton one, so its failure too
#: means no descent is left.
MAX_STEP_ATTEMPTS = 12

#: A trial whose residuals reach this size comes from a wildly unstable
#: model: a failed step (their squares would overflow the likelihood).
RESIDUAL_LIMIT = 1e100

#: Floor of a noise variance (and of a signal RMS): keeps ``ln det R`` and
#: ``R^-1`` finite on noise-free data, whose residuals can be exactly zero.
VARIANCE_FLOOR = 1e-300

#: An output whose residual RMS is below this fraction of its signal RMS is
#: reproduced to rounding (noise-free data): 1e-10 is a million times the
#: double-precision epsilon, well above the simulator's rounding.
EXACT_FIT_RATIO = 1e-10

#: The filter-error method's scale of an entry near 0: a step is small below ``xtol``
#: of ``max(|value|, FILTER_SCALE_FLOOR)`` (the noise entries ``F_ii``, ``sqrt(R_ii)``
#: are small numbers), and differences step relative to it.
FILTER_SCALE_FLOOR = 1e-3

#: A step with ``d^T M d`` below this is below 1e-3 standard deviations in
#: every direction: further steps change nothing the data can resolve.
TINY_DECREMENT = 1e-6
#: Successive steps whose cost changes are all below ``ftol`` end a
#: filter-error iteration: a process noise ``F_ii`` at 0 drifts on at an
#: unchanged cost (the cost is even in it, its steps do not shrink); three
#: make a chance stall of a converging iteration unlikely.
STALLED_STEPS = 3

#: Message of convergence by the cost and step tests.
CONVERGED = ("converged: cost change below ftol and the last step below xtol "
             "(or 1e-3 standard deviations)")
#: Message of convergence found before a step: the Gauss-Newton step from
#: the point would change nothing the data resolve.
CONVERGED_AT_POINT = ("converged: the Gauss-Newton step from the estimate is below 1e-3 standard "
                      "deviations and its Newton decrement below ftol N n_out")
#: Message of convergence on noise-free data, fitted to rounding.
EXACT_FIT = "converged: the model reproduces the data to rounding"


@dataclass(frozen=True, eq=False)
class Point:
    """The model at one parameter vector, with its residuals and noise estimate.

    Attributes
    ----------
    vector : ndarray (n_total,)
        The parameter vector.
    fitted : list of ndarray (N_j, n_out)
        Each manoeuvre's model outputs.
    sensitivities : list of ndarray (N_j, n_out, n_total)
        Their derivatives with respect to the vector.
    residuals : list of ndarray (N_j, n_out)
        Measured minus fitted outputs.
    noise : ndarray (n_out,)
        The noise variances that minimise the likelihood at these residuals.
    cost : float
        The negative log-likelihood at `noise`.
    """

    vector: np.ndarray
    fitted: list
    sensitivities: list
    residuals: list
    noise: np.ndarray
    cost: float


def measure(vector, responses, measured, *, trial=False):
    """The :class:`Point` of model responses against measured outputs.

    Parameters
    ----------
    vector : ndarray
        The parameter vector.
    responses : list of (ndarray, ndarray)
        Per manoeuvre, the outputs and their sensitivities.
    measured : list of ndarray
        Per manoeuvre, the measured outputs.
    trial : bool
        For a trial step: None if a residual reaches :data:`RESIDUAL_LIMIT`.

    Returns
    -------
    Point or None
    """
    residuals = [z - y for z, (y, _) in zip(measured, responses, strict=True)]
    if trial and not all(np.all(np.abs(v) < RESIDUAL_LIMIT) for v in residuals):
        return None
    noise = noise_variance(residuals)
    return Point(vector, [y for y, _ in responses], [s for _, s in responses], residuals, noise,
                 negative_log_likelihood(residuals, noise))


def noise_variance(residuals):
    """``diag(sum v v^T / N)`` over all manoeuvres, floored at :data:`VARIANCE_FLOOR`."""
    n_samples = sum(v.shape[0] for v in residuals)
    r = sum(np.sum(v**2, axis=0) for v in residuals) / n_samples
    return np.maximum(r, VARIANCE_FLOOR)


def negative_log_likelihood(residuals, noise):
    """``1/2 sum v^T R^-1 v + N/2 ln det R`` for diagonal ``R = diag(noise)``."""
    n_samples = sum(v.shape[0] for v in residuals)
    total = 0.0
    for v in residuals:
        total += 0.5 * np.sum(v**2 / noise)
    return total + 0.5 * n_samples * np.sum(np.log(noise))


def signal_rms(measured):
    """RMS of each measured output over all manoeuvres (floored, never 0)."""
    n_samples = sum(z.shape[0] for z in measured)
    return np.sqrt(sum(np.sum(z**2, axis=0) for z in measured) / n_samples) + VARIANCE_FLOOR


def fits_to_rounding(noise, rms):
    """Per output, whether the residual RMS is below :data:`EXACT_FIT_RATIO` of the signal's."""
    return np.sqrt(noise) <= EXACT_FIT_RATIO * rms


def normal_equations(residuals, sensitivities, noise):
    """The information matrix ``sum S^T R^-1 S`` and gradient ``-sum S^T R^-1 v``.

    Parameters
    ----------
    residuals : list of ndarray (N_j, n_out)
    sensitivities : list of ndarray (N_j, n_out, n_total)
    noise : ndarray (n_out,)
        The diagonal of ``R``.

    Returns
    -------
    info : ndarray (n_total, n_total)
    grad : ndarray (n_total,)

    Notes
    -----
    ``R`` is diagonal, so both are sums over the outputs ``j`` of
    ``S_j^T S_j / r_j`` and ``-S_j^T v_j / r_j``, with ``S_j = s[:, j, :]``
    a strided view that BLAS reads in place (its symmetric product by
    ``syrk``): no weighted copy of the sensitivities is made.
    """
    n_total = sensitivities[0].shape[2]
    info = np.zeros((n_total, n_total))
    grad = np.zeros(n_total)
    for v, s in zip(residuals, sensitivities, strict=True):
        for j, r in enumerate(noise):
            s_j = s[:, j, :]
            info += (s_j.T @ s_j) / r  # sum_k S_k^T R^-1 S_k
            grad -= (s_j.T @ v[:, j]) / r  # -sum_k S_k^T R^-1 v_k
    return info, grad


def unit_diagonal(info):
    """The information matrix scaled to unit diagonal, and the scale.

    ``D^-1 M D^-1`` with ``D = diag(sqrt(diag M))`` (`info` symmetrised
    first): the correlation form, the same whatever the parameters' units.
    A parameter the outputs do not depend on (a zero diagonal entry) keeps
    the scale 1 and a zero row and column.

    Parameters
    ----------
    info : ndarray (n, n)
        The information matrix ``M`` (finite).

    Returns
    -------
    scaled : ndarray (n, n)
    scale : ndarray (n,)
        The diagonal of ``D`` (1 where ``M`` has a zero diagonal entry).
    """
    info = 0.5 * (info + info.T)
    scale = np.sqrt(np.clip(np.diag(info), 0.0, None))
    dead = ~(scale > 0)  # outputs do not depend on these at all
    scale = np.where(dead, 1.0, scale)
    scaled = info / np.outer(scale, scale)
    scaled[dead, :] = scaled[:, dead] = 0.0
    return scaled, scale


def is_singular(info):
    """Whether the information matrix is not finite or not of full rank.

    The rank is that of the matrix scaled to unit diagonal
    (:func:`unit_diagonal`), so that a parameter in other units (its
    diagonal entry 1e-18 of another's) does not count as unidentified.
    """
    if not np.all(np.isfinite(info)):
        return True
    return np.linalg.matrix_rank(unit_diagonal(info)[0], hermitian=True) < info.shape[0]


def free_parameters(vector, lower, upper, grad):
    """Mask of the parameters not held at a bound by the gradient (projection)."""
    return ~(((vector <= lower) & (grad > 0)) | ((vector >= upper) & (grad < 0)))


def solve_damped(info, grad, free, damping):
    """The step solving ``(M + damping diag M) d = -g`` on the free parameters (0 elsewhere)."""
    step = np.zeros(grad.size)
    sub = info[np.ix_(free, free)]
    sub = sub + damping * np.diag(np.diag(sub))
    step[free] = np.linalg.solve(sub, -grad[free])
    return step


def more_damping(damping):
    """The damping after a failed step."""
    return FIRST_DAMPING if damping == 0 else DAMPING_FACTOR * damping


def less_damping(damping):
    """The damping after an accepted step."""
    return damping / DAMPING_FACTOR if damping > DAMPING_RESET * (1.0 + DAMPING_RTOL) else 0.0


class Step(NamedTuple):
    """An accepted step."""

    point: Point  #: the model at the new vector
    delta: np.ndarray  #: new vector minus old (after the projection on the bounds)
    decrement: float  #: Newton decrement ``-g^T d``, the predicted decrease of ``sum v^T R^-1 v``
    damping: float  #: the damping for the next iteration


def damped_step(point, info, grad, lower, upper, damping, evaluate):
    """The first damped step from `point` that lowers the cost.

    The cost is compared at the current noise estimate. A step that
    `evaluate` rejects (returns None: the model is refused or overflows)
    fails like one that raises the cost; each failure multiplies the damping
    (:func:`more_damping`), up to :data:`MAX_STEP_ATTEMPTS` tries.

    Parameters
    ----------
    point : Point
        The current point.
    info, grad : ndarray
        The normal equations at `point` (:func:`normal_equations`).
    lower, upper : ndarray
        Bounds of the vector.
    damping : float
        The damping to start with.
    evaluate : callable
        ``evaluate(vector) -> Point or None``.

    Returns
    -------
    Step or None
        None if no damping gave a lower cost.
    """
    free = free_parameters(point.vector, lower, upper, grad)
    for _attempt in range(MAX_STEP_ATTEMPTS):
        step = solve_damped(info, grad, free, damping)
        trial = np.clip(point.vector + step, lower, upper)
        new = evaluate(trial)
        if new is not None and (negative_log_likelihood(new.residuals, point.noise) < point.cost
                                or np.allclose(trial, point.vector)):
            # Newton decrement g^T M^-1 g: the predicted decrease of
            # sum v^T R^-1 v, which is N * n_out at the current R
            return Step(new, trial - point.vector, float(-grad[free] @ step[free]),
                        less_damping(damping))
        damping = more_damping(damping)
    return None


def converged_at_point(point, info, grad, lower, upper, ftol):
    """Whether the undamped Gauss-Newton step from `point` is negligible.

    The stopping test of Newton's method on the *predicted* step (Boyd &
    Vandenberghe, "Convex Optimization", 2004, Algorithm 9.5): the Newton
    decrement ``-g^T d = d^T M d`` of the projected step is at most
    :data:`TINY_DECREMENT` (the step is below 1e-3 standard deviations in
    every direction) and at most ``ftol N n_out`` (the predicted decrease
    of the cost, relative to its weighted residual sum ``N n_out``). The
    same two tests as :func:`convergence` on a step already taken, checked
    before the step: the trial simulation it would cost changes nothing
    the data can resolve, so the point is the estimate.

    Parameters
    ----------
    point : Point
        The current point.
    info, grad : ndarray
        The normal equations at `point` (:func:`normal_equations`).
    lower, upper : ndarray
        Bounds of the vector.
    ftol : float
        The cost tolerance.

    Returns
    -------
    bool
    """
    free = free_parameters(point.vector, lower, upper, grad)
    step = solve_damped(info, grad, free, 0.0)
    decrement = float(-grad[free] @ step[free])
    n_samples = sum(v.shape[0] for v in point.residuals)
    return decrement <= min(TINY_DECREMENT, ftol * n_samples * point.noise.size)


def convergence(costs, step, rms, ftol, xtol):
    """Why the iteration has converged after `step`, or None.

    Both must hold: every parameter step below `xtol` times
    ``max(|theta_i|, 1)`` or the whole step below :data:`TINY_DECREMENT`
    (``d^T M d``, undamped steps only), and either the relative change of the
    cost below `ftol`, the Newton decrement below ``ftol N n_out``, or every
    output fitted to rounding (:func:`fits_to_rounding`).

    Parameters
    ----------
    costs : list of float
        The cost history, the new point's cost last.
    step : Step
        The step just accepted.
    rms : ndarray (n_out,)
        The measured outputs' RMS (:func:`signal_rms`).
    ftol, xtol : float
        The tolerances.

    Returns
    -------
    str or None
    """
    new = step.point
    n_samples = sum(v.shape[0] for v in new.residuals)
    small_f = (abs(costs[-2] - costs[-1]) <= ftol * max(abs(costs[-1]), 1.0)
               or step.decrement <= ftol * n_samples * new.noise.size)
    small_x = np.all(np.abs(step.delta) <= xtol * np.maximum(np.abs(new.vector), 1.0))
    # the step in standard deviations: d^T M d = decrement (Gauss-Newton)
    tiny_step = step.damping == 0.0 and step.decrement <= TINY_DECREMENT
    exact_fit = np.all(fits_to_rounding(new.noise, rms))
    if not ((small_x or tiny_step) and (small_f or exact_fit)):
        return None
    return EXACT_FIT if exact_fit and not small_f else CONVERGED


def innovation_cost(result):
    """The filter-error likelihood (Eq. 8 of ``_filter_error``) of ``[(nu, B), ...]`` per manoeuvre.

    ``J = sum over manoeuvres of 1/2 sum_k nu_k^T B^-1 nu_k + N/2 ln det B``,
    each manoeuvre with its own ``B`` (manoeuvres of other sample intervals
    differ); shared by the linear and the nonlinear filter-error paths.
    """
    total = 0.0
    for nu, innovation in result:
        inv = np.linalg.inv(innovation)
        total += (0.5 * np.einsum("ki,ij,kj->", nu, inv, nu)
                  + 0.5 * nu.shape[0] * np.linalg.slogdet(innovation)[1])
    return total


def filter_damped_step(vector, cost, info, grad, free, damping, lower, upper, evaluate):
    """The filter-error method's first damped step from `vector` that lowers its `cost`.

    A singular damped system, or a trial that `evaluate` rejects or that
    raises the cost, multiplies the damping (:func:`more_damping`), up to
    :data:`MAX_STEP_ATTEMPTS` tries; a trial equal to `vector` (every free
    entry at a bound) is taken.

    Parameters
    ----------
    vector : ndarray
        The current vector; `cost` its cost.
    info, grad : ndarray
        The information matrix and gradient at `vector`.
    free : ndarray of bool
        The entries free to move (:func:`free_parameters`).
    damping : float
        The damping to start with.
    lower, upper : ndarray
        Bounds of the vector.
    evaluate : callable
        ``evaluate(trial) -> (cost, payload) or None``.

    Returns
    -------
    tuple or None
        ``(trial, cost, payload, damping used, next damping)``, or None if
        no damping gave a lower cost.
    """
    for _attempt in range(MAX_STEP_ATTEMPTS):
        try:
            delta = solve_damped(info, grad, free, damping)
        except np.linalg.LinAlgError:
            damping = more_damping(damping)
            continue
        trial = np.clip(vector + delta, lower, upper)
        new = evaluate(trial)
        if new is not None and (new[0] < cost or np.allclose(trial, vector)):
            return trial, new[0], new[1], damping, less_damping(damping)
        damping = more_damping(damping)
    return None


def filter_exact_fit(result, measured, delta, vector, xtol):
    """Tell whether a filter-error step ends on noise-free data (innovations fitted to rounding).

    Every output's innovation RMS (over all manoeuvres) below
    :data:`EXACT_FIT_RATIO` of its signal RMS (:func:`fits_to_rounding`, as
    :func:`convergence` tests the residuals), and every step of `delta`
    below `xtol` of ``max(|vector|, FILTER_SCALE_FLOOR)``. The caller passes the model's
    and the nuisance entries only: on noise-free data the likelihood has no
    minimum in ``F`` and ``R`` (``ln det B`` falls without end as both go
    to 0, each scoring step halving them), while the innovations, zero at
    the model that reproduces the data whatever the gain, fix the rest.

    Parameters
    ----------
    result : sequence of (ndarray, ndarray)
        Per manoeuvre the innovations ``(N_j, n_out)`` and their covariance.
    measured : sequence of ndarray
        Per manoeuvre the measured outputs ``(N_j, n_out)``.
    delta, vector : ndarray
        The last step and the vector it led to (the entries tested).
    xtol : float
        The step tolerance.

    Returns
    -------
    bool
    """
    innovations = [nu for nu, _ in result]
    variance = noise_variance(innovations)
    return bool(_small_filter_step(delta, vector, xtol)
                and np.all(fits_to_rounding(variance, signal_rms(measured))))


def _small_filter_step(delta, vector, xtol):
    """Whether every entry of the step `delta` (to `vector`) is below `xtol` of its scale."""
    return bool(np.all(np.abs(delta) <= xtol * np.maximum(np.abs(vector), FILTER_SCALE_FLOOR)))


def filter_stop(history, delta, vector, info, damping, ftol, xtol, *, exact=False, lost=None):
    """The filter-error method's convergence message after a step, or None to go on.

    Converged when the cost change is below `ftol` and the step `delta`
    (to `vector`) below `xtol`, or below 1e-3 standard deviations
    (:data:`TINY_DECREMENT` of ``d^T M d``, undamped), or the cost has not
    changed over :data:`STALLED_STEPS` steps (an ``F_ii`` drifting at 0:
    its scoring step is ``-2 alpha / (beta F)``, it never shrinks); or on
    noise-free data, `exact` (:func:`filter_exact_fit`): :data:`EXACT_FIT`.
    `lost`: the message of a step taken from an information matrix singular
    in the noise entries only (noise-free data's, on the way to the exact
    fit), the verdict if it converges without the exact fit (data that do
    not separate ``F`` and ``R``).
    """
    if exact:
        return EXACT_FIT
    changes = np.abs(np.diff(history[-STALLED_STEPS - 1:]))
    cost = history[-1]
    small_f = changes[-1] <= ftol * max(abs(cost), 1.0)
    small_x = _small_filter_step(delta, vector, xtol)
    tiny = damping == 0.0 and float(delta @ info @ delta) <= TINY_DECREMENT
    stalled = changes.size == STALLED_STEPS and np.all(changes <= ftol * max(abs(cost), 1.0))
    if small_f and (small_x or tiny or stalled):
        return lost or ("converged: cost change below ftol and the last step below xtol (or "
                        f"1e-3 standard deviations, or the cost unchanged over {STALLED_STEPS} "
                        "steps)")
    return None
