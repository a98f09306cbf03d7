"""Output error and equation error in the frequency domain.

The data are the Fourier transforms of one or several manoeuvres
(:class:`FrequencyData`, from :func:`fourier_transform`).

**Output error** (:func:`frequency_output_error`): the model is any builder
``params -> model`` whose model python-control or the package evaluates at
``j omega`` (:func:`~unsteady_ss.frequency_values`): a ``StateSpace``, a
``TransferFunction``, a ``FrequencyResponseData``, a
:func:`~unsteady_ss.with_delay` model or any object with
``frequency_response(omega)`` and named signals (a model of exact
non-rational kernels). At each frequency the residual is ``v_k = Z_k -
H(j omega_k; theta) U_k`` (the measured outputs' transforms less the
model's).

**Equation error** (:func:`frequency_equation_error`; Klein and Morelli
2006, Ch. 7, the equation-error form of SIDPAC's ``fdoe``): every state is
measured, and the state equations hold between the transforms, ``j omega
X = A X + B U``; the residual of the chosen state equations is ``v_k = j
omega_k X_k - A(theta) X_k - B(theta) U_k``, linear in the parameters that
enter ``A`` and ``B`` linearly (one Gauss-Newton step is then the least
squares solution, the weights the equations' residual covariance).

For complex Gaussian residuals of covariance ``S`` (circular, independent
between frequencies: the frequencies ``2 pi / T`` apart or more) the
negative log-likelihood of either is ``sum_k v_k^H S^-1 v_k + K log det
S``, minimised over ``S`` by ``S = (1/K) sum_k v_k v_k^H`` and over
``theta`` by Gauss-Newton steps (halved until the cost falls; a step
to values the builder refuses with a ``ValueError`` is halved too) with the
information matrix ``M = 2 Re sum_k J_k^H S^-1 J_k`` (``J_k = d v_k / d
theta``, central differences); the Cramér-Rao bounds are the square
roots of the diagonal of ``M^-1`` (Klein and Morelli 2006, Ch. 6 and 7,
for complex residuals). The manoeuvre must start and end at rest (or the
band lie where the transients of its ends do not matter): ``Y = H U`` and
the transform of ``x'`` being ``j omega X`` are the relations of the
finite transforms then.

The result is an :class:`OutputErrorResult` (:class:`FrequencyOutputErrorResult`,
whose residuals and fits are the complex transforms, by frequency): the
same estimates, bounds, history, save and load. Its fit diagnostics
(:class:`FitDiagnostics`) read the residual's real and imaginary parts as
sequences over frequency (``omega`` in place of time, each part of each
manoeuvre a record of its own, each part's noise variance half the
complex one): a model that misses a feature leaves residuals correlated
between neighbouring frequencies, as it leaves them correlated in time.

References
----------
V. Klein and E. A. Morelli, "Aircraft System Identification", AIAA 2006,
Ch. 6 and 7.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import control
import numpy as np
import scipy.linalg

from .._record import ComplexVector
from .._threads import single_blas_thread
from .._validation import as_finite_scalar, as_instance, as_int, as_names, as_positive_scalar
from ..lti import frequency_values
from ._diagnostics import fit_diagnostics
from ._evaluator import (AFFINE_ATOL, AFFINE_RTOL, FINAL_AFFINE_ATOL, FINAL_AFFINE_RTOL,
                         model_matrices)
from ._fourier import FrequencyData
from ._gauss_newton import fits_to_rounding
from ._result import Iteration, OutputErrorDiagnostics, OutputErrorResult
from ._statistics import correlation, covariance, identifiability, outlier_counts, signal_to_noise

__all__ = ["FREQUENCY_OUTPUT_ERROR_FORMAT", "FrequencyOutputErrorResult", "MAX_HALVINGS",
           "RELATIVE_STEP", "frequency_equation_error", "frequency_output_error"]

#: Format tag of :meth:`FrequencyOutputErrorResult.to_dict`.
FREQUENCY_OUTPUT_ERROR_FORMAT = "unsteady_ss.FrequencyOutputErrorResult/2"

#: Central-difference step of a parameter, relative to ``max(|theta|, 1)``.
RELATIVE_STEP = 1e-6

#: Most halvings of a Gauss-Newton step that raises the cost.
MAX_HALVINGS = 20


class FrequencyOutputErrorResult(OutputErrorResult, format=FREQUENCY_OUTPUT_ERROR_FORMAT):
    """An :class:`OutputErrorResult` of a frequency-domain fit: residuals and fits by frequency.

    The fields are those of :class:`OutputErrorResult`, read for complex
    residuals; the residuals, the fits and the frequencies are by manoeuvre.

    Attributes
    ----------
    params, std : mapping of str to float
        Estimates and their Cramér-Rao bounds by name.
    std_corrected : None
        (No colored-residual correction: the residuals are independent
        between frequencies.)
    corr, cov : ndarray, shape (n, n)
        Correlation and covariance ``M^-1`` of the estimates (order of `names`).
    names : tuple of str
        Parameter order.
    noise_cov : mapping of str to float
        Per output (equation), the residuals' complex variance ``S_ii``
        [output unit^2 s^2].
    residuals : tuple of mapping of str to ndarray of complex
        Per manoeuvre, ``{output: Z - Y}`` at its frequencies (for equation
        error, ``{state: j omega X - A X - B U}``).
    fitted : tuple of mapping of str to ndarray of complex
        Per manoeuvre, the model's transforms ``{output: Y}`` (for equation
        error, ``{state: A X + B U}``).
    initial_states, biases : None
        (Not estimated in the frequency domain.)
    cost_history : tuple of float
        ``K log det S`` at the start and after each step.
    iterations : int
        Gauss-Newton steps taken.
    simulations : int
        Evaluations of the model on every manoeuvre's frequencies.
    success : bool
        Whether the estimate converged and the information matrix is regular.
    message : str
        Why the iteration stopped, or which check failed.
    extra : OutputErrorDiagnostics
        Signal to noise and outliers of the real and imaginary parts,
        builder calls, identifiability at the start.
    state_biases : None
        (Not estimated.)
    history : tuple of Iteration
        The start and each step.
    diagnostics : FitDiagnostics
        The fit of each output, over frequency (module notes).
    omega : tuple of ndarray
        Per manoeuvre, its frequencies [rad/s].

    See Also
    --------
    frequency_output_error, frequency_equation_error : the estimators.
    OutputErrorResult : the time-domain record it extends.

    Examples
    --------
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> r = us.FrequencyOutputErrorResult(
    ...     params={"a": 1.0}, std={"a": 0.1}, std_corrected=None, corr=[[1.0]],
    ...     cov=[[0.01]], names=["a"], noise_cov={"y": 1e-4}, residuals=({"y": [1e-2j]},),
    ...     fitted=({"y": [1.0 + 1j]},), initial_states=None, biases=None,
    ...     cost_history=[-9.2], iterations=0, simulations=1, success=True,
    ...     message="made by hand", omega=([2.0],))
    >>> isinstance(r, us.OutputErrorResult), us.FrequencyOutputErrorResult.from_dict(r.to_dict()) == r
    (True, True)
    """

    residuals: tuple[dict[str, ComplexVector], ...]
    fitted: tuple[dict[str, ComplexVector], ...]
    omega: tuple[np.ndarray, ...] = ()


@single_blas_thread
def frequency_output_error(builder, initial, data, *, outputs=None, max_iterations=30,
                           tolerance=1e-8):
    """Estimate model parameters by maximum-likelihood output error in the frequency domain.

    Parameters
    ----------
    builder : callable
        ``builder(params: dict) -> model``: a continuous-time
        ``control.StateSpace``, ``control.TransferFunction`` or
        ``control.FrequencyResponseData`` (at the data's frequencies), a
        :func:`~unsteady_ss.with_delay` model, or any object with
        ``input_labels``, ``output_labels`` and ``frequency_response(omega)
        -> (outputs, inputs, K)`` complex array; in seconds, its signals
        named as the data's. Checked on the first call only.
    initial : mapping
        Starting values ``{name: value}``; the keys name the estimated parameters.
    data : FrequencyData or sequence of FrequencyData
        The manoeuvres' transforms (:func:`fourier_transform`), each with
        every model input.
    outputs : sequence of str, optional
        The outputs fitted (default: every output of the first manoeuvre).
    max_iterations : int
        Most Gauss-Newton steps (>= 1).
    tolerance : float
        The estimate has converged when the cost changes by less than
        ``tolerance * K`` or the parameters by less than `tolerance`
        relative to ``max(|theta|, 1)`` (> 0).

    Returns
    -------
    FrequencyOutputErrorResult
        With ``success`` False (and the reason) if it did not converge or
        the information matrix is singular; the cost is that of the
        returned estimate.

    Raises
    ------
    TypeError
        For a builder that is not callable or returns no model of these
        kinds, arguments of the wrong type.
    ValueError
        For an empty or non-finite `initial`, an output or input the
        model or the data lack.

    See Also
    --------
    frequency_equation_error : the equation-error form.
    fourier_transform : the data.
    output_error : the time-domain estimator.
    estimate_frequency_response : a nonparametric response.

    Examples
    --------
    A first-order lag ``b / (s + a)`` from a noise-free sweep that starts
    and ends at rest:

    >>> import control, numpy as np
    >>> import unsteady_ss as us
    >>> def lag(p):
    ...     return control.tf([p["b"]], [1.0, p["a"]], inputs="u", outputs="y")
    >>> t = np.arange(0.0, 60.0, 0.02)
    >>> u = us.frequency_sweep(t, (0.2, 8.0), 1.0) * (t < 50.0)
    >>> y = control.forced_response(lag({"a": 2.0, "b": 3.0}), t, u).outputs
    >>> fd = us.fourier_transform(us.FlightData(t, {"u": u}, {"y": y}),
    ...                           np.arange(10, 400) * 2 * np.pi / 60.0)
    >>> res = us.frequency_output_error(lag, {"a": 1.0, "b": 1.0}, fd)
    >>> res.success, round(res.params["a"], 3), round(res.params["b"], 3)
    (True, 2.0, 3.0)
    """
    names, theta, records, max_iterations, tolerance = _checked(
        builder, initial, data, max_iterations, tolerance)
    outs = list(as_names(list(records[0].outputs) if outputs is None else outputs, "outputs",
                         choices=tuple(records[0].outputs), nonempty=True))
    z = np.concatenate([np.stack([rec.outputs[k] for k in outs]) for rec in records], axis=1)
    model = _OutputModel(builder, names, records, outs)
    first = model.build(theta)
    model.check(first)  # the model checked once, at the start
    if isinstance(first, control.StateSpace):  # its matrices, and the affine shortcut
        model = _StateSpaceModel(model, first, theta)
    result = _fit(model, names, theta, z, outs, records, max_iterations, tolerance)
    if getattr(model, "affine", False) and not model.confirm(np.array(list(result.params.values()))):
        model.affine = False  # not affine after all: on from there, building every model
        result = _fit(model, names, np.array(list(result.params.values())), z, outs, records,
                      max_iterations, tolerance)
    return result


@single_blas_thread
def frequency_equation_error(builder, initial, data, *, states=None, max_iterations=30,
                             tolerance=1e-8):
    """Estimate state-equation parameters by equation error in the frequency domain.

    The state equations ``j omega X = A(theta) X + B(theta) U`` between
    the transforms of measured states and inputs (Klein and Morelli 2006,
    Ch. 7; SIDPAC's ``fdoe``, equation-error form), with the complex
    residual covariance of the equations estimated with the parameters.

    Parameters
    ----------
    builder : callable
        ``builder(params: dict) -> control.StateSpace`` (continuous,
        seconds, states and inputs named as the data's signals).
    initial : mapping
        Starting values ``{name: value}``; the keys name the estimated parameters.
    data : FrequencyData or sequence of FrequencyData
        The manoeuvres' transforms, each with every model input and every
        state among its outputs (by the states' names).
    states : sequence of str, optional
        The state equations fitted (default: every state whose equation
        depends on the parameters).
    max_iterations : int
        Most Gauss-Newton steps (>= 1); a model affine in the parameters
        takes one, then one more to confirm.
    tolerance : float
        As for :func:`frequency_output_error` (> 0).

    Returns
    -------
    FrequencyOutputErrorResult
        Its outputs are the fitted states' equations: ``noise_cov`` the
        equation errors' variances, ``residuals`` ``j omega X - A X - B U``.

    Raises
    ------
    TypeError
        For a builder that is not callable or returns no state space,
        arguments of the wrong type.
    ValueError
        For an empty or non-finite `initial`, a state or input the data
        lack, a state that is not the model's.

    See Also
    --------
    frequency_output_error : output error, unbiased by noise on the states.
    least_squares : equation error in the time domain.

    Examples
    --------
    ``x' = a x + b u``, the state measured without noise:

    >>> import control, numpy as np
    >>> import unsteady_ss as us
    >>> def lag(p):
    ...     return control.ss([[p["a"]]], [[p["b"]]], [[1.0]], [[0.0]], inputs="u",
    ...                       outputs="x", states="x")
    >>> t = np.arange(0.0, 60.0, 0.02)
    >>> u = us.frequency_sweep(t, (0.2, 8.0), 1.0) * (t < 50.0)
    >>> x = control.forced_response(lag({"a": -2.0, "b": 3.0}), t, u).outputs
    >>> fd = us.fourier_transform(us.FlightData(t, {"u": u}, {"x": x}),
    ...                           np.arange(10, 400) * 2 * np.pi / 60.0)
    >>> res = us.frequency_equation_error(lag, {"a": -1.0, "b": 1.0}, fd)
    >>> res.success, round(res.params["a"], 3), round(res.params["b"], 3)
    (True, -2.0, 3.0)
    """
    names, theta, records, max_iterations, tolerance = _checked(
        builder, initial, data, max_iterations, tolerance)
    model = _EquationModel(builder, names, records)
    sys = model.build(theta)
    as_instance(sys, "builder(params)", control.StateSpace, "a control.StateSpace")
    labels = list(sys.state_labels)
    for j, rec in enumerate(records):
        lacking = [k for k in labels if k not in rec.outputs]
        lacking += [k for k in sys.input_labels if k not in rec.inputs]
        if lacking:
            raise ValueError(f"data[{j}] lacks the model's states or inputs {lacking} (equation "
                             "error needs every state measured)")
    rows = (list(as_names(states, "states", choices=tuple(labels), nonempty=True))
            if states is not None else model.informed(theta, labels))
    model.prepare(sys, rows)
    z = np.concatenate([1j * rec.omega * np.stack([rec.outputs[k] for k in rows])
                        for rec in records], axis=1)  # the transform of x' (at rest at the ends)
    return _fit(model, names, theta, z, rows, records, max_iterations, tolerance)


def _checked(builder, initial, data, max_iterations, tolerance):
    """The arguments both estimators share, checked: names, start, records, limits."""
    as_instance(builder, "builder", Callable, "callable (params -> model)")
    as_instance(initial, "initial", Mapping, "a nonempty dict of name -> starting value",
                nonempty=True)
    names = list(as_names(initial, "initial (its keys, the parameters)"))
    theta = np.array([as_finite_scalar(initial[k], f"initial[{k!r}]") for k in names])
    records = list(data) if isinstance(data, (list, tuple)) else [data]
    as_instance(records, "data", list, "a FrequencyData or a nonempty sequence of them",
                nonempty=True)
    for k, rec in enumerate(records):
        as_instance(rec, f"data[{k}]" if len(records) > 1 else "data", FrequencyData,
                    "a FrequencyData record (fourier_transform)")
    max_iterations = as_int(max_iterations, "max_iterations", minimum=1)
    tolerance = as_positive_scalar(tolerance, "tolerance")
    return names, theta, records, max_iterations, tolerance


class _OutputModel:
    """``theta ->`` the model's output transforms of every manoeuvre, stacked (outputs, K)."""

    def __init__(self, builder, names, records, outs):
        self.builder, self.names, self.records, self.outs = builder, names, records, outs
        self.builds = self.evaluations = 0
        self.rows = self.inputs = None

    def build(self, theta):
        self.builds += 1
        return self.builder(dict(zip(self.names, theta.tolist())))

    def check(self, sys):
        """Check the first model's kind and signals; keep its output rows and input order."""
        if not isinstance(sys, control.LTI) and not (
                callable(getattr(sys, "frequency_response", None))
                and hasattr(sys, "input_labels") and hasattr(sys, "output_labels")):
            raise TypeError("builder(params) must be a control.LTI system or have "
                            "frequency_response(omega), input_labels and output_labels; got "
                            f"{type(sys).__name__}")
        if isinstance(sys, control.LTI) and not sys.isctime():
            raise ValueError(f"builder(params) must be continuous-time; got dt = {sys.dt!r}")
        labels = list(sys.output_labels)
        missing = [k for k in self.outs if k not in labels]
        if missing:
            raise ValueError(f"outputs {missing} are not outputs of the model ({labels})")
        for j, rec in enumerate(self.records):
            lacking = [k for k in sys.input_labels if k not in rec.inputs]
            if lacking:
                raise ValueError(f"data[{j}] lacks the model inputs {lacking}")
        for rec in self.records:  # the model's response of the right shape, once
            frequency_values(sys, rec.omega[:1])
        self.rows, self.inputs = [labels.index(k) for k in self.outs], list(sys.input_labels)

    def jacobian(self, theta):
        """d(model) / d theta: (parameters, outputs, frequencies)."""
        return _jacobian(self, theta)

    def __call__(self, theta):
        sys = self.build(theta)
        self.evaluations += 1
        columns = []
        for rec in self.records:
            h = frequency_values(sys, rec.omega)[self.rows]  # (outputs, inputs, K)
            u = np.stack([rec.inputs[k] for k in self.inputs])  # (inputs, K)
            columns.append(np.einsum("oik,ik->ok", h, u))
        return np.concatenate(columns, axis=1)


class _EquationModel(_OutputModel):
    """``theta -> A X + B U`` of the fitted state equations, every manoeuvre stacked."""

    def __init__(self, builder, names, records):
        super().__init__(builder, names, records, [])
        self.signals = None

    def informed(self, theta, labels):
        """The state equations whose rows of ``[A B]`` change with some parameter."""
        base = self._rows_ab(self.build(theta))
        changed = np.zeros(base.shape[0], dtype=bool)
        for i in range(theta.size):
            up = theta.copy()
            up[i] += RELATIVE_STEP * max(abs(theta[i]), 1.0)
            changed |= np.any(self._rows_ab(self.build(up)) != base, axis=1)
        rows = [k for k, c in zip(labels, changed) if c]
        if not rows:
            raise ValueError("no state equation of the model depends on the parameters of "
                             f"initial ({self.names})")
        return rows

    @staticmethod
    def _rows_ab(sys):
        return np.hstack([np.asarray(sys.A), np.asarray(sys.B)])

    def prepare(self, sys, rows):
        labels = list(sys.state_labels)
        self.rows, self.inputs = [labels.index(k) for k in rows], list(sys.input_labels)
        self.signals = [np.vstack([np.stack([rec.outputs[k] for k in labels]),
                                   np.stack([rec.inputs[k] for k in self.inputs])])
                        for rec in self.records]  # [X; U] per manoeuvre

    def __call__(self, theta):
        ab = self._rows_ab(self.build(theta))[self.rows]
        self.evaluations += 1
        return np.concatenate([ab @ w for w in self.signals], axis=1)


class _StateSpaceModel:
    """A state-space builder's output transforms from its matrices, with analytic sensitivities.

    ``Y = (C R B + D) U``, ``R = (j omega I - A)^-1``; the sensitivity to
    ``theta_i`` is ``dY = C_i R B U + C R (A_i R B U + B_i U) + D_i U``
    with the matrix derivatives ``M_i`` by forward differences of the
    builder, every parameter and frequency at once from ``X = R B U`` and
    ``W = C R`` of one Schur form of ``A`` (:meth:`_solve`). Affine
    shortcut (as :func:`output_error`'s): once a build agrees with ``M0 +
    sum M_i (theta - theta0)_i`` (``AFFINE_RTOL``, ``AFFINE_ATOL``), the
    matrices are predicted without the builder, and the estimate is built
    for real at the end (:meth:`confirm`).
    """

    def __init__(self, plain, first, theta):
        self.plain, self.names, self.records = plain, plain.names, plain.records
        self.rows = plain.rows
        self.cols = [list(first.input_labels).index(k) for k in plain.inputs]
        self.u = np.concatenate([np.stack([rec.inputs[k] for k in plain.inputs])
                                 for rec in self.records], axis=1)  # (inputs, K), every manoeuvre
        self.shift = 1j * np.concatenate([rec.omega for rec in self.records])
        self.affine, self.base, self.derivs = None, None, None
        a, b, c, d = model_matrices(first)
        self.first = (theta.copy(), (a, b[:, self.cols], c[self.rows], d[np.ix_(self.rows,
                                                                               self.cols)]))
        self.cache = None
        self.evaluations = 0

    @property
    def builds(self):
        return self.plain.builds

    def _built(self, theta):
        if self.first is not None and np.array_equal(theta, self.first[0]):
            return self.first[1]
        a, b, c, d = model_matrices(self.plain.build(theta))
        return a, b[:, self.cols], c[self.rows], d[np.ix_(self.rows, self.cols)]

    def _predicted(self, theta):
        th0, mats0 = self.base
        step = theta - th0
        return tuple(m0 + np.tensordot(step, dm, axes=1) for m0, dm in zip(mats0, self.derivs))

    def matrices(self, theta):
        if self.affine:
            return self._predicted(theta)
        mats = self._built(theta)
        if self.affine is None and self.base is not None and not np.allclose(theta,
                                                                              self.base[0]):
            self.affine = _agree(self._predicted(theta), mats, AFFINE_RTOL, AFFINE_ATOL)
        return mats

    def confirm(self, theta):
        """Whether a real build at `theta` agrees with the affine form."""
        self.first = None
        return _agree(self._predicted(theta), self._built(theta), FINAL_AFFINE_RTOL,
                      FINAL_AFFINE_ATOL)

    def _solve(self, theta):
        """The matrices at `theta`, ``X = R B U`` and ``W = C R`` at every frequency (the last kept).

        One complex Schur form ``A = Z T Z^H`` (``T`` upper triangular) serves
        every frequency of every manoeuvre: ``R = Z (j omega I - T)^-1 Z^H``,
        each solve a triangular substitution over all frequencies at once
        (backward stable, defective or repeated eigenvalues included, as a
        lag-state chain's are). ``X`` is (states, K), ``W`` (states, outputs, K).
        """
        if self.cache is not None and np.array_equal(self.cache[0], theta):
            return self.cache[1:]
        mats = self.matrices(theta)
        a, b, c = mats[0], mats[1], mats[2]
        t, z = scipy.linalg.schur(a, output="complex")
        x = z @ _triangular_solve(t, self.shift, z.conj().T @ (b @ self.u))
        rows = np.broadcast_to((c @ z).T[:, :, None], (a.shape[0],) + c.shape[:1]
                               + self.shift.shape)  # (states, outputs, K)
        w = _triangular_solve(t, self.shift, rows, transpose=True)
        w = (np.conj(z) @ w.reshape(a.shape[0], w[0:1].size)).reshape(w.shape)
        self.cache = (theta.copy(), mats, x, w)
        return mats, x, w

    def __call__(self, theta):
        self.evaluations += 1
        (_, _, c, d), x, _ = self._solve(theta)
        return c @ x + d @ self.u

    def jacobian(self, theta):
        """The analytic sensitivities: (parameters, outputs, frequencies)."""
        mats, x, w = self._solve(theta)
        if self.affine:
            derivs = self.derivs
        else:
            columns = []
            for i in range(theta.size):
                h = RELATIVE_STEP * max(abs(theta[i]), 1.0)
                shifted = theta.copy()
                shifted[i] += h
                columns.append(tuple((m2 - m) / h for m2, m in zip(self._built(shifted), mats)))
            derivs = tuple(np.array([m[k] for m in columns]) for k in range(4))  # (p, ., .)
            if self.affine is None:
                self.base, self.derivs = (theta.copy(), mats), derivs
        da, db, dc, dd = derivs
        # dY = dC X + C R (dA X + dB U) + dD U, every parameter at once
        v = (da @ x + db @ self.u).transpose(2, 1, 0)  # (K, states, p)
        return dc @ x + dd @ self.u + (w.transpose(2, 1, 0) @ v).transpose(2, 1, 0)


def _triangular_solve(t, shift, rhs, transpose=False):
    """Solve ``(s_k I - T) y_k = r_k`` (or with ``T^T``) for every frequency ``k`` at once.

    `t` upper triangular (n, n), `shift` the ``s_k = j omega_k`` (K,), `rhs`
    (n, ..., K): back substitution (forward for ``T^T``), one state at a
    time, vectorised over the frequencies and the other axes.
    """
    n = t.shape[0]
    strict = np.triu(t, 1)
    coefficients, order = (strict.T, range(n)) if transpose else (strict, range(n - 1, -1, -1))
    pivots = shift[None, :] - np.diag(t)[:, None]  # (n, K)
    if not np.all(pivots):  # as frequency_values refuses it: a failed step in a search
        raise ValueError("the model has a pole on the imaginary axis at one of the "
                         "frequencies (its response is infinite there)")
    y = np.zeros(rhs.shape, dtype=complex)
    flat = y.reshape(n, y[0:1].size)  # a view: the solved states, zero where not yet solved
    for i in order:
        y[i] = (rhs[i] + (coefficients[i] @ flat).reshape(rhs.shape[1:])) / pivots[i]
    return y


def _agree(guess, mats, rtol, atol):
    """Whether predicted matrices match built ones (atol relative to each matrix's scale)."""
    return all(np.allclose(g, m, rtol=rtol, atol=atol * max(np.abs(m).max(initial=0.0), 1.0))
               for g, m in zip(guess, mats))


def _point(model, theta, z):
    """Residuals, their ML covariance and the cost at `theta`."""
    v = z - model(theta)
    s = v @ v.conj().T / z.shape[1]  # the ML covariance of circular complex residuals
    return v, s, float(z.shape[1] * np.linalg.slogdet(s)[1])  # -log-likelihood less constants


def _jacobian(model, theta):
    """d(model) / d theta by central differences: (parameters, outputs, frequencies).

    One-sided where the builder refuses one side (a delay at 0: no negative delay).
    """
    columns, here = [], None
    for i in range(theta.size):
        step = RELATIVE_STEP * max(abs(theta[i]), 1.0)
        sides = []
        for sign in (1.0, -1.0):
            shifted = theta.copy()
            shifted[i] += sign * step
            try:
                sides.append((sign, model(shifted)))
            except ValueError:  # refused: the other side alone
                continue
        if len(sides) == 2:
            columns.append((sides[0][1] - sides[1][1]) / (2 * step))
        elif sides:
            here = model(theta) if here is None else here
            columns.append(sides[0][0] * (sides[0][1] - here) / step)
        else:
            raise ValueError(f"the builder refuses {model.names[i]!r} on both sides of "
                             f"{theta[i]!r} (step {step!r}): no derivative")
    return np.array(columns)


def _information(jac, s):
    """``M = 2 Re sum_k J_k^H S^-1 J_k`` (Fisher, complex Gaussian) and ``S^-1``."""
    s_inv = np.linalg.pinv(s)
    flat = jac.reshape(jac.shape[0], -1)  # (parameters, outputs * frequencies)
    weighted = (s_inv @ jac).reshape(flat.shape)
    return 2 * np.real(flat.conj() @ weighted.T), s_inv


def _fit(model, names, theta, z, outs, records, max_iterations, tolerance):
    """Damped Gauss-Newton on the complex likelihood, the noise covariance relaxed each step."""
    count = z.shape[1]
    v, s, cost = _point(model, theta, z)
    history = [Iteration(dict(zip(names, theta.tolist())), cost)]
    start = None
    success, message, iteration = False, f"not converged in {max_iterations} iterations", 0
    for iteration in range(1, max_iterations + 1):
        jac = model.jacobian(theta)
        info, s_inv = _information(jac, s)
        start = identifiability(info, names) if start is None else start
        gradient = 2 * np.real(jac.reshape(jac.shape[0], -1).conj() @ (s_inv @ v).ravel())
        delta = np.linalg.lstsq(info, gradient, rcond=None)[0]  # the Gauss-Newton step
        for _ in range(MAX_HALVINGS):
            try:
                trial = _point(model, theta + delta, z)
            except ValueError:  # the builder refuses these values: a failed step
                trial = (None, None, np.inf)
            if trial[2] <= cost:
                break
            delta = delta / 2
        else:
            iteration -= 1
            message = "no step along the Gauss-Newton direction lowers the cost"
            break
        step = float(np.max(np.abs(delta) / np.maximum(np.abs(theta), 1.0)))
        theta, (v, s, new_cost) = theta + delta, trial
        history.append(Iteration(dict(zip(names, theta.tolist())), new_cost,
                                 dict(zip(names, delta.tolist())), 0.0))
        settled = abs(cost - new_cost) <= tolerance * count or step <= tolerance
        cost = new_cost
        if settled:
            success, message = True, "converged: the cost and the parameters settled"
            break
    jac = model.jacobian(theta)  # at the estimate
    info, _ = _information(jac, s)
    return _result(model, names, theta, jac, info, start or identifiability(info, names), v, s,
                   z, outs, records, history, iteration, success, message)


def _result(model, names, theta, jac, info, start, v, s, z, outs, records, history, iterations,
            success, message):
    """The :class:`FrequencyOutputErrorResult` of an estimate, with its diagnostics."""
    inverse = covariance(info)
    if inverse.singular or np.linalg.matrix_rank(info) < len(names):
        success, message = False, message + "; the information matrix is singular"
    std, corr = correlation(inverse.cov)
    splits = np.cumsum([rec.omega.size for rec in records])[:-1]
    fitted = np.split(z - v, splits, axis=1)
    residuals = np.split(v, splits, axis=1)
    noise = np.real(np.diag(s))
    parts = [(rec.omega, part(m), part(f), part(r))  # real and imaginary parts: records of their own
             for rec, m, f, r in zip(records, np.split(z, splits, axis=1), fitted, residuals)
             for part in (lambda a: np.real(a).T, lambda a: np.imag(a).T)]
    times, measured, fits, res = (list(x) for x in zip(*parts))
    half = noise / 2  # each part's variance
    information = 2 * np.einsum("pik->ip", np.abs(jac) ** 2) / noise[:, None]  # per output
    rms = np.sqrt(sum(np.mean(m ** 2, axis=0) for m in measured) / len(measured))
    outliers = outlier_counts(res, half, fits_to_rounding(half, rms), outs)
    warnings = tuple(f"{k}: {n} residuals beyond 6 noise standard deviations"
                     for k, n in outliers.items() if n)
    return FrequencyOutputErrorResult(
        params=dict(zip(names, theta.tolist())), std=dict(zip(names, std.tolist())),
        std_corrected=None, corr=corr, cov=inverse.cov, names=names,
        noise_cov=dict(zip(outs, noise.tolist())),
        residuals=[dict(zip(outs, r)) for r in residuals],
        fitted=[dict(zip(outs, f)) for f in fitted], initial_states=None, biases=None,
        cost_history=[h.cost for h in history], iterations=iterations,
        simulations=model.evaluations, success=bool(success), message=message,
        extra=OutputErrorDiagnostics(signal_to_noise(fits, half, outs), outliers, model.builds,
                                     False, warnings, start),
        history=history,
        diagnostics=fit_diagnostics(times, measured, fits, res, half, information, outs),
        omega=[rec.omega for rec in records])
