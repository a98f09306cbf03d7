"""Exact frequency responses: pure delays (:func:`with_delay`) and models evaluated at ``j omega``.

A transport delay ``e^{-tau s}`` has no finite state space; in the
frequency domain it is exact. :func:`with_delay` wraps a ``control.LTI``
model (state space or transfer function) with a delay ``tau`` on every
input: its :meth:`DelayedSystem.frequency_response` is
``H(j omega) e^{-j omega tau}`` exactly, and
:meth:`DelayedSystem.to_statespace` realises the delay by a Padé
approximation (``control.pade``) of each input for time-domain use, the
model's signal names kept.

:func:`frequency_values` is the one evaluation of a model at ``j omega``
that the frequency-domain estimators use: a ``control.StateSpace`` by one
batched solve of ``(j omega I - A) X = B`` over all frequencies (python-
control's own evaluation loops over them), a ``control.TransferFunction``
and a ``control.FrequencyResponseData`` by python-control, and any other
object by its ``frequency_response(omega)`` (the protocol of
:class:`DelayedSystem`: an array ``(outputs, inputs, frequencies)``, with
``input_labels`` and ``output_labels``).
"""

from __future__ import annotations

import control
import numpy as np

from .._defaults import PADE_ORDER
from .._validation import as_float_array, as_int, as_positive_scalar, as_statespace

__all__ = ["DelayedSystem", "MAX_PADE_ORDER", "frequency_values", "with_delay"]

#: Highest Padé order of :meth:`DelayedSystem.to_statespace` (python-control's
#: coefficients lose accuracy above about 20).
MAX_PADE_ORDER = 20


class DelayedSystem:
    """A ``control.LTI`` model whose every input is delayed by ``tau`` seconds, exactly.

    Made by :func:`with_delay`.

    Attributes
    ----------
    sys : control.StateSpace or control.TransferFunction
        The model without the delay (continuous time).
    delay : float
        ``tau`` [s], >= 0.
    input_labels, output_labels : list of str
        The model's signal names.

    See Also
    --------
    with_delay : makes it.
    frequency_values : evaluates it, or any model, at ``j omega``.

    Examples
    --------
    >>> import control, numpy as np
    >>> import unsteady_ss as us
    >>> g = us.with_delay(control.tf([2.0], [1.0, 1.0], inputs="u", outputs="y"), 0.1)
    >>> h = g.frequency_response([1.0])  # 2/(1 + j) e^{-0.1 j}
    >>> bool(np.isclose(h[0, 0, 0], 2 / (1 + 1j) * np.exp(-0.1j)))
    True
    """

    __slots__ = ("sys", "delay")

    def __init__(self, sys, delay):
        object.__setattr__(self, "sys", sys)
        object.__setattr__(self, "delay", delay)

    def __setattr__(self, name, value):
        raise AttributeError(f"a DelayedSystem is frozen; make another with with_delay "
                             f"(setting {name!r})")

    def __repr__(self):
        return f"with_delay({self.sys.name!r}, {self.delay!r})"

    @property
    def input_labels(self):
        """The inputs' names (those of `sys`)."""
        return list(self.sys.input_labels)

    @property
    def output_labels(self):
        """The outputs' names (those of `sys`)."""
        return list(self.sys.output_labels)

    def frequency_response(self, omega):
        """Return ``H(j omega) e^{-j omega tau}``, exactly, at each frequency.

        Parameters
        ----------
        omega : array_like, shape (K,)
            Frequencies [rad/s], finite.

        Returns
        -------
        ndarray of complex, shape (outputs, inputs, K)

        Raises
        ------
        TypeError, ValueError
            For `omega` not finite real numbers.

        See Also
        --------
        to_statespace : the Padé realisation for time-domain use.

        Examples
        --------
        >>> import control
        >>> import unsteady_ss as us
        >>> g = us.with_delay(control.tf([1.0], [1.0, 1.0]), 0.5)
        >>> g.frequency_response([0.0, 2.0]).shape
        (1, 1, 2)
        """
        omega = as_float_array(omega, "omega", ndim=1)
        return _values(self.sys, omega) * np.exp(-1j * omega * self.delay)

    def to_statespace(self, pade_order=PADE_ORDER):
        """Return the model with each input's delay a Padé approximation (``control.pade``).

        Parameters
        ----------
        pade_order : int
            Order of each input's Padé approximation, 1 to
            :data:`MAX_PADE_ORDER` (default 6).

        Returns
        -------
        control.StateSpace
            The model's states, then ``<input>_delay_1 .. n`` of each input;
            the model's inputs, outputs and name.

        Raises
        ------
        TypeError, ValueError
            For a `pade_order` not an integer in range.

        See Also
        --------
        frequency_response : the exact delay.

        Examples
        --------
        >>> import control
        >>> import unsteady_ss as us
        >>> g = us.with_delay(control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], inputs="u",
        ...                              outputs="y", states="x"), 0.2)
        >>> g.to_statespace(2).state_labels
        ['x', 'u_delay_1', 'u_delay_2']
        """
        order = as_int(pade_order, "pade_order", minimum=1, maximum=MAX_PADE_ORDER)
        sys = self.sys if isinstance(self.sys, control.StateSpace) else control.ss(self.sys)
        m = sys.ninputs
        if self.delay == 0:
            pade = control.ss([], [], [], [[1.0]])
        else:
            pade = control.ss(control.tf(*control.pade(self.delay, order)))
        ad, bd = np.kron(np.eye(m), pade.A), np.kron(np.eye(m), pade.B)  # one delay per input
        cd, dd = np.kron(np.eye(m), pade.C), np.kron(np.eye(m), pade.D)
        a, b, c, d = (np.asarray(x) for x in (sys.A, sys.B, sys.C, sys.D))
        n, k = a.shape[0], ad.shape[0]
        big_a = np.block([[a, b @ cd], [np.zeros((k, n)), ad]])  # x' = A x + B u(t - tau)
        big_b = np.vstack([b @ dd, bd])
        big_c = np.hstack([c, d @ cd])
        states = list(sys.state_labels) + [f"{u}_delay_{i + 1}" for u in sys.input_labels
                                           for i in range(pade.nstates)]
        return control.ss(big_a, big_b, big_c, d @ dd, inputs=list(sys.input_labels),
                          outputs=list(sys.output_labels), states=states, name=sys.name)


def with_delay(sys, tau):
    """Delay every input of a model by ``tau`` seconds, exactly in the frequency domain.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
        Continuous time, signals named.
    tau : float
        The delay [s], >= 0.

    Returns
    -------
    DelayedSystem
        ``H(s) e^{-tau s}``: exact at ``j omega``
        (:meth:`~DelayedSystem.frequency_response`), a Padé state space for
        time-domain use (:meth:`~DelayedSystem.to_statespace`).

    Raises
    ------
    TypeError
        For `sys` not a state space or transfer function, `tau` not a number.
    ValueError
        For a discrete-time `sys`, `tau` negative or not finite.

    See Also
    --------
    frequency_output_error : estimates ``tau`` with the model's parameters.
    control.pade : the Padé approximation of the time-domain form.

    Examples
    --------
    A first-order lag with 50 ms of delay: its phase at 10 rad/s is the
    lag's ``-atan(10/5)`` less ``0.5`` rad of the delay:

    >>> import control, numpy as np
    >>> import unsteady_ss as us
    >>> g = us.with_delay(control.tf([5.0], [1.0, 5.0], inputs="elevator", outputs="q"), 0.05)
    >>> phase = np.angle(g.frequency_response([10.0])[0, 0, 0])
    >>> bool(np.isclose(phase, -np.arctan(2.0) - 0.5))
    True
    >>> g.to_statespace().nstates  # the lag and a sixth-order Padé delay
    7
    """
    as_statespace(sys, "sys", types=(control.StateSpace, control.TransferFunction),
                  what="a continuous-time control.StateSpace or control.TransferFunction")
    return DelayedSystem(sys, as_positive_scalar(tau, "tau", allow_zero=True))


def frequency_values(sys, omega):
    """Return a model's frequency response at ``omega`` as an array (outputs, inputs, K).

    Parameters
    ----------
    sys : control.LTI or object
        A ``control.StateSpace``, ``control.TransferFunction`` or
        ``control.FrequencyResponseData`` (continuous time), or any object
        with ``frequency_response(omega)`` returning that array (a
        :class:`DelayedSystem`, a model of exact non-rational kernels).
    omega : array_like, shape (K,)
        Frequencies [rad/s].

    Returns
    -------
    ndarray of complex, shape (outputs, inputs, K)

    Raises
    ------
    TypeError
        For a `sys` of neither kind.
    ValueError
        For `omega` not finite, an array of another shape, a
        ``FrequencyResponseData`` without these frequencies, or a state
        space with a pole at one of them.

    See Also
    --------
    with_delay : a model of the second kind.
    frequency_output_error : evaluates its models so.

    Examples
    --------
    >>> import control, numpy as np
    >>> import unsteady_ss as us
    >>> sys = control.ss([[-2.0]], [[1.0]], [[3.0]], [[0.0]])
    >>> complex(us.frequency_values(sys, [2.0])[0, 0, 0])  # 3/(2 + 2j)
    (0.75-0.75j)
    """
    omega = as_float_array(omega, "omega", ndim=1)
    if not isinstance(sys, control.LTI) and not callable(getattr(sys, "frequency_response",
                                                                 None)):
        raise TypeError("sys must be a control.LTI or have frequency_response(omega); got "
                        f"{type(sys).__name__}")
    values = np.asarray(_values(sys, omega))
    shape = (len(sys.output_labels), len(sys.input_labels), omega.size)
    if values.shape != shape:
        raise ValueError(f"frequency_response(omega) of {type(sys).__name__} must be an array "
                         f"of shape (outputs, inputs, K) = {shape}; got {values.shape}")
    return values


def _values(sys, omega):
    """The response of a trusted model at trusted frequencies (the kernel)."""
    if isinstance(sys, control.StateSpace):
        a, b, c, d = (np.asarray(x, dtype=float) for x in (sys.A, sys.B, sys.C, sys.D))
        if a.shape[0] == 0:
            return np.repeat(d[:, :, None], omega.size, axis=2).astype(complex)
        pencil = 1j * omega[:, None, None] * np.eye(a.shape[0]) - a  # (K, n, n)
        try:
            x = np.linalg.solve(pencil, np.broadcast_to(b, (omega.size,) + b.shape))
        except np.linalg.LinAlgError:
            raise ValueError(f"{sys.name} has a pole on the imaginary axis at one of the "
                             "frequencies of omega (its response is infinite there)") from None
        return np.einsum("on,kni->oik", c, x) + d[:, :, None]
    if isinstance(sys, control.FrequencyResponseData):
        return np.asarray(sys.eval(omega, squeeze=False))
    if isinstance(sys, control.LTI):
        # quiet: a tiny omega's powers underflow to 0 harmlessly (a pole gives inf)
        return np.asarray(sys(1j * omega, squeeze=False, warn_infinite=False))
    return sys.frequency_response(omega)
