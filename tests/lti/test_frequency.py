"""``with_delay`` and ``frequency_values``: an exact delay at j omega, a Padé delay in time.

References: the closed form ``H(j omega) e^{-j omega tau}`` of a first-order
lag with a delay; python-control's own evaluation of a state space
(``sys(1j * omega)``); and in time, the exact delayed response (the lag
simulated by ``control.forced_response`` on the input shifted by ``tau``,
a whole number of samples), which the Padé state space must follow.
"""

import control
import numpy as np
import pytest

import unsteady_ss as us

LAG = control.tf([5.0], [1.0, 5.0], inputs="elevator", outputs="q", name="lag")


def test_the_frequency_response_is_the_closed_form_and_padé_converges_to_it():
    omega = np.array([0.0, 1.0, 10.0, 40.0])
    g = us.with_delay(LAG, 0.08)
    exact = 5.0 / (1j * omega + 5.0) * np.exp(-1j * omega * 0.08)
    np.testing.assert_allclose(g.frequency_response(omega)[0, 0], exact, rtol=1e-14)
    np.testing.assert_allclose(us.frequency_values(g, omega)[0, 0], exact, rtol=1e-14)
    errors = [np.max(np.abs(us.frequency_values(g.to_statespace(n), omega[:3])[0, 0]
                            - exact[:3])) for n in (2, 4, 6)]
    assert errors[0] > errors[1] > errors[2] and errors[2] < 1e-6  # omega tau <= 0.8


def test_the_padé_state_space_keeps_the_names_and_follows_the_exact_delay_in_time():
    sys = control.ss([[0.0, 1.0], [-4.0, -3.0]], [[0.0], [1.0]], [[1.0, 2.0]], [[0.0]],
                     inputs=["u"], outputs=["y"], states=["x1", "x2"], name="plant")
    dt, tau = 0.01, 0.15  # 15 samples
    timepts = np.arange(0.0, 8.0, dt)
    on = (timepts > 0.5) & (timepts < 3.5)
    u = np.where(on, 1.0 - np.cos(2 * np.pi * (timepts - 0.5) / 3.0), 0.0)  # a smooth pulse
    padé = us.with_delay(sys, tau).to_statespace(8)
    assert padé.input_labels == ["u"] and padé.output_labels == ["y"] and padé.name == "plant"
    assert padé.state_labels[:2] == ["x1", "x2"] and padé.nstates == 10
    shifted = np.concatenate([np.zeros(15), u[:-15]])
    exact = control.forced_response(sys, timepts, shifted).outputs
    approx = control.forced_response(padé, timepts, u).outputs
    assert np.max(np.abs(approx - exact)) < 1e-4 * np.max(np.abs(exact))  # measured 1e-5


def test_a_state_space_is_evaluated_as_python_control_does_and_bad_input_is_named():
    sys = control.rss(6, 2, 3, strictly_proper=False)
    omega = np.linspace(0.1, 30.0, 50)
    np.testing.assert_allclose(us.frequency_values(sys, omega), sys(1j * omega), rtol=1e-10,
                               atol=1e-12)
    frd = control.frd(sys, omega)
    np.testing.assert_allclose(us.frequency_values(frd, omega[5:9]), sys(1j * omega[5:9]),
                               rtol=1e-10, atol=1e-12)
    with pytest.raises(ValueError, match="tau"):
        us.with_delay(LAG, -0.1)
    with pytest.raises(TypeError, match="sys must be"):
        us.with_delay("lag", 0.1)
    with pytest.raises(ValueError, match="continuous-time"):
        us.with_delay(control.tf([1.0], [1.0, 0.5], dt=0.1), 0.1)
    with pytest.raises(TypeError, match="frequency_response"):
        us.frequency_values(object(), omega)
    with pytest.raises(ValueError, match="pade_order"):
        us.with_delay(LAG, 0.1).to_statespace(0)
    with pytest.raises(AttributeError, match="frozen"):
        us.with_delay(LAG, 0.1).delay = 0.2


class _OneOutputTooMany:
    """A model of kernels with one input and output that answers with two outputs."""

    input_labels, output_labels = ["u"], ["y"]

    def frequency_response(self, omega):
        return np.ones((2, 1, np.size(omega)), dtype=complex)


def test_a_response_of_the_wrong_shape_or_at_a_pole_is_refused_naming_the_model():
    with pytest.raises(ValueError, match=r"^frequency_response\(omega\) of _OneOutputTooMany "
                                         r"must be an array of shape \(outputs, inputs, K\) = "
                                         r"\(1, 1, 3\); got \(2, 1, 3\)"):
        us.frequency_values(_OneOutputTooMany(), [0.0, 1.0, 2.0])
    # 1/s at omega = 0: the pencil j omega I - A is exactly singular
    integrator = control.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]], name="integrator")
    with pytest.raises(ValueError, match=r"^integrator has a pole on the imaginary axis at one "
                                         r"of the frequencies of omega"):
        us.frequency_values(integrator, [0.0, 1.0])


def test_a_zero_delay_state_space_is_the_system_itself_and_the_repr_names_both():
    sys = control.ss([[0.0, 1.0], [-4.0, -3.0]], [[0.0], [1.0]], [[1.0, 2.0]], [[0.5]],
                     inputs=["u"], outputs=["y"], states=["x1", "x2"], name="plant")
    g = us.with_delay(sys, 0.0)
    assert repr(g) == "with_delay('plant', 0.0)" and repr(us.with_delay(LAG, 0.08)) == \
        "with_delay('lag', 0.08)"
    same = g.to_statespace(4)  # no Padé states: u(t - 0) is u(t)
    assert same.state_labels == ["x1", "x2"] and same.name == "plant"
    for got, want in zip((same.A, same.B, same.C, same.D), (sys.A, sys.B, sys.C, sys.D),
                         strict=True):
        np.testing.assert_array_equal(got, want)


def test_a_static_gain_has_its_feedthrough_at_every_frequency():
    # no states: H(j omega) = D, complex; with a delay, D e^{-j omega tau} (the closed form)
    gain = control.ss([], [], [], [[2.0, -1.0]], inputs=["a", "b"], outputs=["y"])
    omega = np.array([0.0, 0.5, 30.0])
    values = us.frequency_values(gain, omega)
    assert values.shape == (1, 2, 3) and values.dtype == complex
    np.testing.assert_array_equal(values[0], [[2.0] * 3, [-1.0] * 3])
    delayed = us.frequency_values(us.with_delay(gain, 0.1), omega)
    np.testing.assert_allclose(delayed[0, 0], 2.0 * np.exp(-0.1j * omega), rtol=1e-15)
