"""Frequency and impulse responses of one channel: the kernels and the check of a model."""

from __future__ import annotations

import control
import numpy as np

from .._defaults import FEEDTHROUGH_RTOL
from .._timebase import require_seconds
from .._validation import as_choice, as_instance, as_statespace

__all__ = ["channel_frequency_response", "channel_impulse_response", "channel_peak_gain",
           "checked_system", "impulse_without_feedthrough", "signal_index"]

# Multiples of each eigenvalue's modulus at which channel_peak_gain looks for the gain:
# off the mode's own frequency, where even an undamped mode's gain is finite.
_GAIN_FREQUENCY_FACTORS = (0.5, 2.0)


def signal_index(sys, signal, kind, name=None):
    """Index of the input or output named `signal` of `sys`.

    Parameters
    ----------
    sys : control.StateSpace
        The model.
    signal : str
        A signal name of `sys`.
    kind : {"input", "output"}
        Which of its signals `signal` names.
    name : str, optional
        The argument name, for the messages (default `kind`).

    Returns
    -------
    int
        The row of ``sys.C`` (output) or column of ``sys.B`` (input).

    Raises
    ------
    TypeError
        If `signal` is not a str.
    ValueError
        If `sys` has no such signal (the message lists those it has).
    """
    labels = list(sys.input_labels if kind == "input" else sys.output_labels)
    name = kind if name is None else name
    as_instance(signal, name, str, "a signal name (str)")
    if kind == "input" and signal.endswith("_gust") and signal not in labels:
        raise ValueError(f"{name} {signal!r} is a gust input, which the model was built "
                         f"without: build it with gust=True (its inputs: {labels})")
    as_choice(signal, name, labels)
    return labels.index(signal)


def checked_system(sys, name="sys", *, seconds=True):
    """`sys` if it is a continuous-time ``control.StateSpace`` (in seconds), or raise.

    The one check of a bare state space that the analyses, the modes and the
    short-period reduction take (a :class:`~unsteady_ss.LongitudinalModel`
    is resolved before it); the reduction keeps any time base
    (``seconds=False``).
    """
    # strict: eigenvalues, reductions, rad/s, not of e^{A T}
    as_statespace(sys, name, what="a LongitudinalModel or a control.StateSpace", strict=True)
    return require_seconds(sys, name) if seconds else sys


def channel_frequency_response(sys, i, j, omega):
    """``H_ij(i omega)`` of `sys` as a SISO ``control.FrequencyResponseData`` (kernel)."""
    response = np.asarray(sys[i, j](1j * omega, squeeze=False))[0, 0]  # that channel only
    return control.FrequencyResponseData(response, omega, inputs=[sys.input_labels[j]],
                                         outputs=[sys.output_labels[i]], name=sys.name)


def channel_impulse_response(sys, i, j, t):
    """Impulse response of the channel ``(i, j)`` of `sys` without its feedthrough.

    Built on that channel alone (``B[:, j]``, ``C[i]``, ``D = 0``): the
    regular part ``C e^{At} B`` of its impulse response, named like `sys`.
    """
    channel = control.ss(sys.A, sys.B[:, [j]], sys.C[[i], :], np.zeros((1, 1)),
                         inputs=[sys.input_labels[j]], outputs=[sys.output_labels[i]],
                         states=sys.state_labels, name=sys.name)
    return control.impulse_response(channel, t)


def channel_peak_gain(sys, i, j):
    """Largest ``|H_ij(i omega)|`` of `sys` about its own frequencies (the eigenvalues' moduli).

    The scale of :data:`~unsteady_ss._defaults.FEEDTHROUGH_RTOL`: the size of
    the terms whose sum is the channel's feedthrough. At half and twice each
    modulus, off the resonances (a lightly damped mode's peak is no size of
    those terms; an undamped one's is infinite); a frequency where ``i omega
    I - A`` is singular is left out. ``|D_ij|`` for a channel of no states.
    """
    a, b, c = np.asarray(sys.A), np.asarray(sys.B)[:, j], np.asarray(sys.C)[i]
    d = float(np.asarray(sys.D)[i, j])
    moduli = np.abs(np.linalg.eigvals(a)) if a.size else np.zeros(0)
    omega = np.unique(np.multiply.outer(moduli, _GAIN_FREQUENCY_FACTORS))
    gains = [abs(d)]
    for w in omega[omega > 0.0]:
        try:
            gains.append(abs(c @ np.linalg.solve(1j * w * np.eye(a.shape[0]) - a, b) + d))
        except np.linalg.LinAlgError:
            continue
    return max(gains)


def impulse_without_feedthrough(sys, i, j, t):
    """The impulse response of channel ``(i, j)``, refused if it has a feedthrough.

    A feedthrough within :data:`~unsteady_ss._defaults.FEEDTHROUGH_RTOL` of
    the channel's peak gain is rounding (the gust models' cancel
    analytically) and taken as none.
    """
    d = float(np.asarray(sys.D)[i, j])
    if d != 0 and abs(d) > FEEDTHROUGH_RTOL * channel_peak_gain(sys, i, j):
        raise ValueError(
            f"output {sys.output_labels[i]!r} has a direct feedthrough from "
            f"{sys.input_labels[j]!r} (D = {d:.3g}): its impulse response holds a Dirac delta "
            "at t = 0 that no sampled response can show; use a step or a pulse instead")
    return channel_impulse_response(sys, i, j, t)
