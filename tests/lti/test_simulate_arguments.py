"""`simulate` refuses what it cannot simulate, naming the argument (issue: no silent answers)."""

import control
import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.lti import (
    foh_matrices,
    simulate_with_sensitivities,
    simulate_with_sensitivities_trusted,
)

SYS = control.ss([[-1.0, 0.0], [1.0, -2.0]], [[1.0], [0.0]], [[0.0, 1.0]], [[0.0]])
U = np.zeros((50, 1))
U[3:6] = 1.0


def _run(**changes):
    args = {"a": SYS.A, "b": SYS.B, "c": SYS.C, "d": SYS.D, "u": U, "dt": 0.05, "x0": None}
    args.update(changes)
    return us.simulate(**args)


@pytest.mark.parametrize("dt, error, match", [
    (0.0, ValueError, "dt must be > 0"),
    (-0.025, ValueError, "dt must be > 0"),
    (1j, TypeError, "dt must be a real number"),
    (True, TypeError, "dt must be a real number"),
    (np.nan, ValueError, "dt must be finite"),
    ("0.1", TypeError, "dt must be a real number"),
    ([0.1], TypeError, "dt must be a real number"),
])
def test_simulate_refuses_a_bad_sample_interval(dt, error, match):
    # Regression: dt = 0 returned zeros and dt < 0 nonsense (max |q| 18248).
    with pytest.raises(error, match=match):
        _run(dt=dt)


@pytest.mark.parametrize("changes, error, match", [
    ({"u": None}, TypeError, "u must be real numbers"),
    ({"u": np.zeros((50, 2))}, ValueError, r"u must have shape \(N, 1\)"),
    ({"u": np.full((5, 1), np.nan)}, ValueError, "u must be finite"),
    ({"x0": [1.0, 2.0, 3.0]}, ValueError, "x0 must have one value per state"),
    ({"x0": [np.inf, 0.0]}, ValueError, "x0 must be finite"),
    ({"a": np.ones((2, 3))}, ValueError, r"a must be square; got shape \(2, 3\)"),
    ({"a": np.eye(3)}, ValueError, r"b must have shape \(3, 1\)"),
    ({"c": np.ones((1, 3))}, ValueError, r"c must have shape \(1, 2\)"),
    ({"a": [[1.0, np.nan], [0.0, 1.0]]}, ValueError, "a must be finite"),
    ({"d": "x"}, TypeError, "d must be real numbers"),
])
def test_simulate_refuses_inconsistent_matrices_and_inputs(changes, error, match):
    with pytest.raises(error, match=match):
        _run(**changes)


def test_simulate_matches_the_closed_form_of_a_first_order_lag():
    # x' = -x + u with u = 1 from t = 0 (first-order hold of a constant):
    # y = 1 - exp(-t) exactly.
    t = 0.05 * np.arange(60)
    y = us.simulate([[-1.0]], [[1.0]], [[1.0]], [[0.0]], np.ones(60), 0.05)
    assert np.max(np.abs(y[:, 0] - (1 - np.exp(-t)))) < 1e-14


def test_simulate_of_a_static_gain_and_a_1d_input():
    gain = control.ss([], [], [], [[3.0]])
    assert np.array_equal(us.simulate(gain.A, gain.B, gain.C, gain.D, [1.0, 2.0], 0.1)[:, 0],
                          [3.0, 6.0])


def _sensitivity_args(**changes):
    a, b, c, d = (np.asarray(m, dtype=float) for m in (SYS.A, SYS.B, SYS.C, SYS.D))
    args = {"a": a, "b": b, "c": c, "d": d,
            "derivs": [(np.ones_like(a), np.zeros_like(b), np.zeros_like(c), np.zeros_like(d))],
            "u": U, "dt": 0.05, "x0": None, "n_x0": 1}
    args.update(changes)
    return args


@pytest.mark.parametrize("changes, error, match", [
    ({"dt": 0.0}, ValueError, "dt must be > 0"),  # gave all-zero outputs and sensitivities
    ({"dt": -0.05}, ValueError, "dt must be > 0"),  # ran the model backwards
    ({"dt": np.nan}, ValueError, "dt must be finite"),
    ({"n_x0": 3}, ValueError, "n_x0 must be <= 2"),  # a numpy broadcasting error
    ({"n_x0": -1}, ValueError, "n_x0 must be >= 0"),
    ({"n_x0": True}, TypeError, "n_x0 must be an integer"),
    ({"u": None}, TypeError, "u must be real numbers"),
    ({"u": np.zeros((50, 2))}, ValueError, r"u must have shape \(N, 1\) .*; got \(50, 2\)"),
    ({"u": np.full((50, 1), np.nan)}, ValueError, "u must be finite"),
    ({"a": [[np.nan, 0.0], [1.0, -2.0]]}, ValueError, "a must be finite"),
    ({"d": "x"}, TypeError, "d must be real numbers"),
    ({"c": np.ones((1, 3))}, ValueError, r"c must have shape \(1, 2\)"),
    ({"x0": np.zeros(3)}, ValueError, r"x0 must have one value per state \(2\); got 3"),
    ({"derivs": [(np.eye(3), SYS.B, SYS.C, SYS.D)]}, ValueError, r"derivs\[0\] must be"),
    # a generator would be used up by the checks before the simulation
    ({"derivs": iter([])}, TypeError, "derivs must be a list of .*; got list_iterator"),
])
def test_simulate_with_sensitivities_refuses_bad_arguments_naming_them(changes, error, match):
    with pytest.raises(error, match=match):
        simulate_with_sensitivities(**_sensitivity_args(**changes))


def test_simulate_with_sensitivities_reads_array_likes_as_simulate_does():
    # lists and a 1-D single input, as simulate takes them: the same numbers as
    # the float arrays give (and as the kernel, which checks nothing, gives them)
    args = _sensitivity_args()
    y, sens = simulate_with_sensitivities(**{**args, "a": args["a"].tolist(),
                                             "u": U[:, 0].tolist(), "x0": [0.0, 0.0]})
    y_kernel, sens_kernel = simulate_with_sensitivities_trusted(**{**args,
                                                                   "x0": np.zeros(2)})
    assert np.array_equal(y, y_kernel)
    assert all(np.array_equal(s, k) for s, k in zip(sens, sens_kernel, strict=True))


def test_simulate_with_sensitivities_of_valid_arguments_matches_simulate():
    # the output equals simulate's (a second implementation); dy/dx0_1 is the
    # free response from x0 = e_1, also by simulate
    y, sens = simulate_with_sensitivities(**_sensitivity_args())
    a, b, c, d = (np.asarray(m, dtype=float) for m in (SYS.A, SYS.B, SYS.C, SYS.D))
    assert np.allclose(y, us.simulate(a, b, c, d, U, 0.05), rtol=1e-12, atol=1e-15)
    free = us.simulate(a, b, c, d, np.zeros_like(U), 0.05, x0=[1.0, 0.0])
    assert np.allclose(sens[1], free, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("changes, error, match", [
    ({"dt": 0.0}, ValueError, "dt must be > 0"),
    ({"dt": -0.1}, ValueError, "dt must be > 0"),  # gave exp(-A |dt|), a backward step
    ({"dt": np.nan}, ValueError, "dt must be finite"),  # a FloatingPointError 'overflows'
    ({"a": [[-1.0]]}, ValueError, "a must be square"),  # a numpy broadcasting error
    ({"b": [[1.0, 0.0]]}, ValueError, "a must be square"),
    ({"a": [[np.inf, 0.0], [0.0, -1.0]]}, ValueError, "a must be finite"),
])
def test_foh_matrices_refuses_bad_arguments_naming_them(changes, error, match):
    args = {"a": SYS.A, "b": SYS.B, "dt": 0.05}
    args.update(changes)
    with pytest.raises(error, match=match):
        foh_matrices(**args)


def test_foh_matrices_of_a_first_order_lag_match_the_closed_form():
    # x' = -x + u: Phi = e^{-dt}, G1 = 1 - e^{-dt}, G2 = (dt - 1 + e^{-dt}) / dt
    # (the integral of e^{-(dt - tau)} tau / dt over one interval, by hand)
    dt = 0.3
    phi, g1, g2 = foh_matrices([[-1.0]], [[1.0]], dt)
    e = np.exp(-dt)
    assert np.allclose([phi[0, 0], g1[0, 0], g2[0, 0]], [e, 1 - e, (dt - 1 + e) / dt],
                       rtol=1e-13)


def test_foh_matrices_of_a_stack_equal_each_model_sampled_alone():
    # reference: the same function called once per model (the 2-D path), and
    # the lags' closed forms e^{-k dt}, (1 - e^{-k dt}) / k
    rng = np.random.default_rng(3)
    stack = rng.normal(size=(4, 3, 3)) - 2 * np.eye(3)
    b = rng.normal(size=(3, 2))
    for shared in (b, np.array([b * (i + 1) for i in range(4)])):
        phi, g1, g2 = foh_matrices(stack, shared, 0.05)
        for i, a in enumerate(stack):
            alone = foh_matrices(a, shared if shared.ndim == 2 else shared[i], 0.05)
            for batched, single in zip((phi[i], g1[i], g2[i]), alone, strict=True):
                assert np.array_equal(batched, single)
    phi, g1, _ = foh_matrices([[[-1.0]], [[-2.0]]], [[1.0]], 0.1)
    assert np.allclose(phi.ravel(), np.exp([-0.1, -0.2]), rtol=1e-14)
    assert np.allclose(g1.ravel(), [1 - np.exp(-0.1), (1 - np.exp(-0.2)) / 2], rtol=1e-13)


@pytest.mark.parametrize("a, b", [
    (np.zeros((2, 1, 2, 2)), np.zeros((2, 1))),  # four dimensions
    (np.zeros((2, 2, 2)), np.zeros((3, 2, 1))),  # stacks of different k
    (np.zeros((2, 2, 2)), np.zeros((2, 3, 1))),  # n differs
])
def test_foh_matrices_refuses_stacks_of_the_wrong_shapes(a, b):
    with pytest.raises(ValueError, match="a must be square .* or a stack"):
        foh_matrices(a, b, 0.05)
