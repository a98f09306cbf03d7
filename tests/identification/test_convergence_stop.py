"""Tests of where output_error stops: the estimate against the exact optimum.

Reference: for a model whose outputs are affine in the parameters (``B``
and ``D`` estimated, ``A`` and ``C`` fixed), ``y = Phi theta + y0`` with the
columns of ``Phi`` simulated once per unit vector, so the maximum-likelihood
estimate under an unknown diagonal noise covariance is the fixed point of
weighted least squares (``numpy.linalg.lstsq`` on rows scaled by the noise
standard deviations, re-estimated from the residuals until they stop
changing): an independent computation of the point the Gauss-Newton
iteration converges to. The stop before a negligible step must land within
1e-3 standard deviations of it.
"""

import control
import numpy as np
import pytest

import unsteady_ss as us

A = np.array([[-0.8, 2.0], [-2.0, -0.8]])
C = np.array([[1.0, 0.0], [0.0, 1.0], [1.0, -0.5]])
NAMES = ["b1", "b2", "d1", "d3"]
TRUE = {"b1": 1.3, "b2": -0.7, "d1": 0.4, "d3": -0.25}
OUTPUTS = ["y1", "y2", "y3"]


def _matrices(p):
    return A, np.array([[p["b1"]], [p["b2"]]]), C, np.array([[p["d1"]], [0.0], [p["d3"]]])


def _builder(p):
    return control.ss(*_matrices(p), inputs=["u"], outputs=OUTPUTS, states=["x1", "x2"])


def _data(seed, noise=(0.02, 0.05, 0.01), n_samples=400, dt=0.05):
    rng = np.random.default_rng(seed)
    t = np.arange(n_samples) * dt
    u = np.sign(np.sin(2 * np.pi * t / 3.1)) + 0.3 * np.sin(5 * t)
    y = us.simulate(*_matrices(TRUE), u[:, None], dt) + rng.normal(size=(n_samples, 3)) * noise
    return us.FlightData(t, {"u": u}, dict(zip(OUTPUTS, y.T, strict=True)))


def _ml_optimum(data):
    """The exact ML estimate: weighted least squares iterated to its fixed point."""
    def response(vec):
        return us.simulate(*_matrices(dict(zip(NAMES, vec, strict=True))),
                           data.inputs["u"][:, None], data.dt)
    y0 = response(np.zeros(4))
    phi = np.stack([response(e) - y0 for e in np.eye(4)], axis=2)  # (N, 3, 4)
    z = np.column_stack([data.outputs[k] for k in OUTPUTS]) - y0
    noise = np.ones(3)
    for _ in range(500):
        w = 1.0 / np.sqrt(noise)
        theta = np.linalg.lstsq((phi * w[None, :, None]).reshape(-1, 4), (z * w).reshape(-1),
                                rcond=None)[0]
        new = np.mean((z - phi @ theta) ** 2, axis=0)
        if np.allclose(new, noise, rtol=1e-15, atol=0):
            break
        noise = new
    return theta


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("start", ["zero", "near", "far"])
def test_the_estimate_is_within_a_thousandth_std_of_the_exact_optimum(seed, start):
    data = _data(seed)
    initial = {"zero": {k: 0.0 for k in NAMES}, "near": {k: 0.8 * v for k, v in TRUE.items()},
               "far": {k: 5 * v + 1 for k, v in TRUE.items()}}[start]
    res = us.output_error(_builder, initial, data)
    assert res.success, res.message
    est = np.array([res.params[k] for k in NAMES])
    std = np.array([res.std[k] for k in NAMES])
    assert np.max(np.abs(est - _ml_optimum(data)) / std) < 1e-3
    assert res.iterations == len(res.history) - 1 == len(res.cost_history) - 1


def test_a_converged_point_at_the_iteration_limit_is_a_success():
    # The run that converges after 3 steps, cut at 3 iterations: the same
    # estimate, and the stop test on its last point says so.
    data = _data(0)
    start = {k: 0.0 for k in NAMES}
    free = us.output_error(_builder, start, data)
    cut = us.output_error(_builder, start, data,
                          options=us.OutputErrorOptions(max_iterations=free.iterations))
    assert cut.success and cut.params == free.params
    short = us.output_error(_builder, start, data,
                            options=us.OutputErrorOptions(max_iterations=free.iterations - 1))
    assert not short.success and short.message == "maximum number of iterations reached"


def test_iterations_count_steps_when_the_information_turns_singular():
    # One output noise-free: its variance collapses to the floor and the
    # information matrix stops being finite / of full rank at some point;
    # the count is that of the steps taken.
    res = us.output_error(_builder, {k: 0.0 for k in NAMES}, _data(4, noise=(0.02, 0.0, 0.01)))
    assert res.iterations == len(res.history) - 1
