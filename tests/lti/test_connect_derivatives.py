"""connect_named_derivatives: the interconnection's chain rule against central differences.

References: central differences of connect_named itself (an independent
computation of the same derivative, the connection made again at each side),
and control.interconnect for the connected model where it applies (no
algebraic loop).
"""

import control
import numpy as np

from unsteady_ss.lti import NamedBlock, connect_named, connect_named_derivatives

INPUTS, OUTPUTS = ["r", "d"], ["y", "e", "z"]


def _blocks(theta):
    """Three blocks, nonlinear in theta (2,), with an algebraic loop if `loop`."""
    t0, t1 = theta
    plant = NamedBlock(np.array([[-1.0 - t0**2, 0.5], [t1, -2.0]]),
                       np.array([[1.0, 0.0], [np.sin(t0), 1.0]]),
                       np.array([[1.0, t0 * t1], [0.0, 1.0]]),
                       np.array([[0.0, 0.1 * t1], [0.0, 0.0]]),
                       ("x1", "x2"), ("u", "d"), ("y", "z"), "plant")
    lag = NamedBlock(np.array([[-3.0 * np.exp(t1)]]), np.array([[1.0]]), np.array([[t0]]),
                     np.array([[0.2 + t0 * t1]]), ("x3",), ("e",), ("v",), "lag")
    error = NamedBlock.static(np.array([1.0, -1.0]), ("r", "y"), "e", "error")
    sum_ = NamedBlock.static(np.array([1.0, 0.5 * t0]), ("v", "z"), "u", "sum")
    return [plant, lag, error, sum_]


def _derivatives(theta, h=1e-6):
    """The blocks' derivatives by central differences (the kernel's inputs)."""
    out = []
    for j in range(4):
        per = [[], [], [], []]
        for i in range(2):
            step = np.zeros(2)
            step[i] = h
            hi, lo = _blocks(theta + step)[j], _blocks(theta - step)[j]
            for m, name in zip(per, "ABCD"):
                m.append((np.asarray(getattr(hi, name)) - np.asarray(getattr(lo, name))) / (2 * h))
        out.append(tuple(np.array(m) for m in per))
    return out


def test_the_derivatives_are_the_central_differences_of_the_connection_through_a_loop():
    theta = np.array([0.7, -0.3])
    sys, derivs = connect_named_derivatives(_blocks(theta), _derivatives(theta), INPUTS,
                                            OUTPUTS, "loop")
    plain = connect_named(_blocks(theta), INPUTS, OUTPUTS, "loop")
    for name in "ABCD":
        np.testing.assert_array_equal(getattr(sys, name), getattr(plain, name))
    h = 1e-5
    for i in range(2):
        step = np.zeros(2)
        step[i] = h
        hi = connect_named(_blocks(theta + step), INPUTS, OUTPUTS, "loop")
        lo = connect_named(_blocks(theta - step), INPUTS, OUTPUTS, "loop")
        for k, name in enumerate("ABCD"):
            fd = (getattr(hi, name) - getattr(lo, name)) / (2 * h)
            np.testing.assert_allclose(derivs[k][i], fd, rtol=1e-7, atol=1e-8)
            assert derivs[k][i].shape == getattr(sys, name).shape


def test_without_a_loop_the_connected_model_is_control_interconnects():
    theta = np.array([0.4, 0.2])
    blocks = _blocks(theta)
    blocks[0] = blocks[0]._replace(D=np.zeros((2, 2)))  # no feedthrough: no algebraic loop
    blocks[1] = blocks[1]._replace(D=np.zeros((1, 1)))
    derivs = [tuple(np.zeros((2,) + np.shape(getattr(b, m))) for m in "ABCD") for b in blocks]
    sys, (da, db, dc, dd) = connect_named_derivatives(blocks, derivs, INPUTS, OUTPUTS, "chain")
    ref = control.interconnect([b.to_statespace() for b in blocks], inplist=INPUTS,
                               outlist=OUTPUTS)
    assert [s.split("_", 1)[1] for s in ref.state_labels] == list(sys.state_labels)
    for name in "ABCD":  # interconnect keeps the blocks' order: "plant_x1", ...
        np.testing.assert_allclose(getattr(sys, name), getattr(ref, name), atol=1e-13)
    assert not (da.any() or db.any() or dc.any() or dd.any())  # constant blocks: no change
