"""Nonlinear models for the estimators: a builder that returns a ``control.NonlinearIOSystem``.

A builder may return a python-control nonlinear system (``control.nlsys``,
continuous time, named states, inputs and outputs) instead of a
``control.StateSpace``; :func:`~unsteady_ss.output_error` and
:func:`~unsteady_ss.filter_error` then take this path
(:class:`NonlinearEvaluator` and :mod:`._nonlinear_filter`).

Integration: the classical fourth-order Runge-Kutta method on the data's
own sample grid (the finer grid of input delays), the inputs linear between
samples (first-order hold, as the linear simulator's), so that the stage
at the half step sees ``(u_k + u_{k+1})/2``::

    k1 = f(t_k, x_k, u_k) + b
    k2 = f(t_k + h/2, x_k + h/2 k1, (u_k + u_{k+1})/2) + b
    k3 = f(t_k + h/2, x_k + h/2 k2, (u_k + u_{k+1})/2) + b
    k4 = f(t_k + h, x_k + h k3, u_{k+1}) + b
    x_{k+1} = x_k + h/6 (k1 + 2 k2 + 2 k3 + k4)                          (1)

(``b`` the estimated state-equation constants, ``x' = f(x, u) + b``); the
outputs ``y_k = g(t_k, x_k, u_k)`` follow for the whole record at once. Its
global error is of order ``h^4``: the sample rates of flight data (50-100
Hz) resolve an aircraft's modes far below a relative 1e-6.

Sensitivities: central differences of simulated outputs,
``dy/dtheta_i = (y(theta + h_i e_i) - y(theta - h_i e_i)) / (2 h_i)`` with
the step rule :func:`fd_steps`, ``h_i = fd_step max(|theta_i|, 1)``
(``OutputErrorOptions.fd_step``), for every model parameter, estimated
initial state and state-equation constant; output biases are exact.
``options.sensitivity`` does not apply (no sensitivity equations for a
general nonlinear model).

Vectorisation: the ``2 p + 1`` perturbed models are integrated together, one
column each, when they share their update and output functions and differ
only in ``sys.params`` (numbers or arrays of numbers), and those functions
broadcast over columns (states ``(n, m)``, inputs ``(n_u, m)``, each
parameter stacked on a last axis of length ``m``); the first batch is
checked against the models evaluated one by one (to 1e-12), and a model that
fails the check is integrated one column at a time, with the same results.
The filter's Riccati equations of all columns are solved together as well
(:func:`riccati_columns`, batched doubling).
"""

from __future__ import annotations

import control
import numpy as np
import scipy.linalg

from ._evaluator import (
    SIMULATION_OVERFLOWS,
    EvaluatorBase,
    ModelRefused,
    check_model,
)

__all__ = ["BATCH_RTOL", "Columns", "NonlinearEvaluator", "RICCATI_MAX_DOUBLINGS",
           "RICCATI_RTOL", "check_nonlinear", "fd_steps", "held_inputs", "is_nonlinear",
           "riccati_columns", "rk4_step", "simulate_columns"]

#: The batched evaluation of the update and output functions must match the
#: models' own, one by one, to this relative tolerance (rounding only).
BATCH_RTOL = 1e-12
#: ... at the first state and input and at a second point moved off them by this
#: share of ``1 + |value|``: a term that vanishes at the first (a product with a
#: state or an input at trim) must match too.
BATCH_PROBE = 1e-3

#: Doublings of the Riccati iteration at most: each squares the
#: contraction, so 60 reach any filter whose closed loop is not within
#: 1e-16 of the unit circle.
RICCATI_MAX_DOUBLINGS = 60
#: The doubling stops when its last change is below this share of ``P``.
RICCATI_RTOL = 1e-14


def is_nonlinear(model):
    """Whether `model` is a ``control.NonlinearIOSystem`` that is not a ``control.StateSpace``."""
    return isinstance(model, control.NonlinearIOSystem) and not isinstance(
        model, control.StateSpace)


def check_nonlinear(model, first):
    """Refuse a build after the `first` that is no nonlinear system or differs from it in its
    signals (:func:`~._evaluator.check_model`): the builder's contract at every trial."""
    if not is_nonlinear(model):
        raise TypeError("builder must return a control.NonlinearIOSystem each time (its "
                        f"first model was one); got {type(model).__name__}")
    check_model(model, first, kind="NonlinearIOSystem")


def fd_steps(values, fd_step):
    """The difference step of each entry: ``fd_step max(|value|, 1)`` (the one rule)."""
    return fd_step * np.maximum(np.abs(values), 1.0)


def _stacked(systems):
    """The systems' ``params`` stacked on a last axis of length m when they share their
    functions (a scalar becomes ``(m,)``, an array of shape ``s`` ``s + (m,)``), else None."""
    first = systems[0]
    keys = list(first.params)
    if not all(s.updfcn is first.updfcn and s.outfcn is first.outfcn and list(s.params) == keys
               for s in systems):
        return None
    try:
        return {k: np.moveaxis(np.array([np.asarray(s.params[k], float) for s in systems]), 0, -1)
                for k in keys}
    except (TypeError, ValueError):  # a parameter that is not numbers of one shape
        return None


#: What a nonlinear model's own functions raise when they cannot run at all
#: (a parameter missing from their ``params``, a wrong signature), whatever
#: the values: the builder is refused. A ``ValueError`` or arithmetic error
#: stays a refusal of the values, as a trial step's.
MODEL_FAILURES = (TypeError, IndexError, KeyError, AttributeError)


class Columns:
    """Models evaluated together, one column each (module notes: vectorisation).

    Parameters
    ----------
    systems : list of control.NonlinearIOSystem
        One per column, checked to share the first's signals.
    vectorised : bool
        Try the batched evaluation (when the systems allow it).
    """

    def __init__(self, systems, vectorised=True):
        self.systems = systems
        self.params = _stacked(systems) if vectorised else None
        self.n_outputs = systems[0].noutputs
        self._updfcn, self._outfcn = systems[0].updfcn, systems[0].outfcn

    def keep_batch(self, t, x, u):
        """Keep the batched evaluation only if it matches the models one by one at `x`, `u`
        and at a point moved off them (:data:`BATCH_PROBE`).

        The models' own functions are called first (:meth:`_check_functions`:
        a builder whose functions cannot run is refused whatever the batch).

        Returns
        -------
        bool
            Whether the batch is evaluated together.
        """
        params, self.params = self.params, None
        single = self._check_functions(t, x, u)
        if params is None:
            return False
        moved = (x + BATCH_PROBE * (1.0 + np.abs(x)), u + BATCH_PROBE * (1.0 + np.abs(u)))
        try:
            with np.errstate(all="ignore"):
                single += (self.rhs(t, *moved), self.out(t, *moved))
                self.params = params
                batched = (self.rhs(t, x, u), self.out(t, x, u), self.rhs(t, *moved),
                           self.out(t, *moved))
        except (ValueError, ArithmeticError, *MODEL_FAILURES):  # functions of one column only
            self.params = None
            return False
        if not all(np.shape(a) == np.shape(b) and np.allclose(a, b, rtol=BATCH_RTOL, atol=0.0,
                                                              equal_nan=True)
                   for a, b in zip(batched, single, strict=True)):
            self.params = None
        return self.params is not None

    def _check_functions(self, t, x, u):
        """``(f, g)`` of the models one by one at `x`, `u`, or TypeError if they cannot run."""
        try:
            return self.rhs(t, x, u), self.out(t, x, u)
        except MODEL_FAILURES as exc:
            raise TypeError(f"builder must return systems whose updfcn and outfcn take the "
                            f"state, the input and the system's params; they "
                            f"raise {type(exc).__name__}: {exc} (does a function read a "
                            "parameter its system's params lack?)") from exc

    def rhs(self, t, x, u):
        """``f(t, x, u)`` of every column: `x` ``(n, m)``, `u` ``(n_u, m)``."""
        if self.params is not None:
            return np.asarray(self._updfcn(t, x, u, self.params), float)
        return np.column_stack([np.asarray(s.updfcn(t, x[:, j], u[:, j], s.params),
                                           float).reshape(-1)
                                for j, s in enumerate(self.systems)])

    def out(self, t, x, u):
        """``g(t, x, u)`` of every column (the states when a model has no output function)."""
        if self._outfcn is None:
            return x[:self.n_outputs]
        if self.params is not None:
            return np.asarray(self._outfcn(t, x, u, self.params), float)
        return np.column_stack([np.asarray(s.outfcn(t, x[:, j], u[:, j], s.params),
                                           float).reshape(-1)
                                for j, s in enumerate(self.systems)])

    def out_record(self, times, x, u):
        """The outputs of a whole record, ``(N, n_out, m)``, from states ``(N, n, m)``.

        Batched, every sample of every column is one column of a single
        call (the parameters tiled over the samples); else column by
        column and sample by sample.
        """
        n_samples, n, m = x.shape
        if self.systems[0].outfcn is None:
            return x[:, :self.n_outputs].copy()
        if self.params is None:
            return self._out_one_by_one(times, x, u)
        flat = x.transpose(1, 0, 2).reshape(n, n_samples * m)
        inputs = np.repeat(u.T, m, axis=1)
        params = {k: np.tile(v, (1,) * (v.ndim - 1) + (n_samples,))
                  for k, v in self.params.items()}
        y = np.asarray(self.systems[0].outfcn(np.repeat(times, m), flat, inputs, params), float)
        return y.reshape(-1, n_samples, m).transpose(1, 0, 2)

    def _out_one_by_one(self, times, x, u):
        """:meth:`out_record` for models evaluated one column and one sample at a time."""
        n_samples, _, m = x.shape
        return np.stack([np.stack([np.asarray(s.outfcn(times[k], x[k, :, j], u[k], s.params),
                                              float).reshape(-1) for k in range(n_samples)])
                         for j, s in enumerate(self.systems)], axis=2)


def rk4_step(columns, t, h, x, u_now, u_mid, u_next, b=None):
    """Eq. 1: one Runge-Kutta step of every column from ``x`` ``(n, m)`` over ``[t, t + h]``.

    `u_now`, `u_mid`, `u_next` are the inputs ``(n_u, m)`` at the step's
    start, middle and end (linear between the ends); `b` the constants added
    to ``f`` (``(n, m)``, or None for none).
    """
    k1 = columns.rhs(t, x, u_now)
    if b is not None:
        k1 = k1 + b
    k2 = columns.rhs(t + 0.5 * h, x + (0.5 * h) * k1, u_mid)
    if b is not None:
        k2 = k2 + b
    k3 = columns.rhs(t + 0.5 * h, x + (0.5 * h) * k2, u_mid)
    if b is not None:
        k3 = k3 + b
    k4 = columns.rhs(t + h, x + h * k3, u_next)
    if b is not None:
        k4 = k4 + b
    return x + (h / 6.0) * (k1 + k4 + 2.0 * (k2 + k3))  # (1)


def held_inputs(u, m):
    """The inputs ``(N, n_u)`` of every column at the samples and the half steps (FOH).

    Returns two lists of ``(n_u, m)`` arrays: at the samples (N) and at the
    midpoints between them (N - 1).
    """
    every = np.repeat(np.asarray(u, float)[:, :, None], m, axis=2)
    return list(every), list(0.5 * (every[:-1] + every[1:]))


def simulate_columns(columns, times, u, x0, b=0.0):
    """Integrate every column over the record (Eq. 1): the outputs ``(N, n_out, m)``.

    Parameters
    ----------
    columns : Columns
    times : ndarray (N,)
        The uniform grid.
    u : ndarray (N, n_u)
        The inputs on it (the same for every column).
    x0 : ndarray (n, m)
        Each column's initial state.
    b : ndarray (n, m) or float
        Constants added to the state equations (0: none).

    Raises
    ------
    FloatingPointError
        If a response is not finite (the model diverges).
    """
    n, m = x0.shape
    h = float(times[1] - times[0])
    inputs, mids = held_inputs(u, m)
    b = None if np.isscalar(b) and b == 0.0 else b
    states = np.empty((times.size, n, m))
    states[0] = x = np.asarray(x0, float)
    for k in range(times.size - 1):
        x = rk4_step(columns, times[k], h, x, inputs[k], mids[k], inputs[k + 1], b)
        states[k + 1] = x
    y = columns.out_record(times, states, u)
    if not np.all(np.isfinite(y)):
        raise FloatingPointError("the nonlinear model's response is not finite (it diverges)")
    return y


def riccati_columns(phi, c, q, r2):
    """``P`` of every column's steady-state Kalman filter, by structure-preserving doubling.

    The a priori covariance ``P = Phi P Phi^T - Phi P C^T (C P C^T +
    R)^-1 C P Phi^T + Q`` (what ``scipy.linalg.solve_discrete_are(Phi^T,
    C^T, Q, R)`` solves) of the columns ``phi`` ``(m, n, n)``, ``c`` ``(m,
    n_out, n)``, ``q`` ``(m, n, n)`` and ``R = diag(r2)``, ``r2`` ``(m,
    n_out)``, all at once: E. K.-W. Chu, H.-Y. Fan and W.-W. Lin, "A
    structure-preserving doubling algorithm for discrete-time algebraic
    Riccati equations", Linear Algebra Appl. 396, 2005, Eq. 2.6, each column
    kept at the doubling where its change falls below :data:`RICCATI_RTOL`;
    a column not converged in :data:`RICCATI_MAX_DOUBLINGS` is solved by
    scipy (QZ).
    """
    a, h = np.swapaxes(phi, 1, 2), q
    g = (np.swapaxes(c, 1, 2) / r2[:, None, :]) @ c  # C^T R^-1 C
    eye = np.eye(phi.shape[1])
    p, open_ = np.empty_like(q), np.ones(phi.shape[0], bool)
    try:
        for _ in range(RICCATI_MAX_DOUBLINGS):
            w = eye + g @ h
            wa, wg = np.linalg.solve(w, a), np.linalg.solve(w, g)
            h_new = h + np.swapaxes(a, 1, 2) @ h @ wa
            a, g = a @ wa, g + a @ wg @ np.swapaxes(a, 1, 2)
            done = open_ & (np.max(np.abs(h_new - h), axis=(1, 2))
                            <= RICCATI_RTOL * np.max(np.abs(h_new), axis=(1, 2)))
            p[done] = 0.5 * (h_new[done] + np.swapaxes(h_new[done], 1, 2))
            open_ &= ~done
            if not open_.any():
                return p
            h = h_new
    except np.linalg.LinAlgError:  # a singular step in some column: scipy for every one
        open_[:] = True
    for j in np.flatnonzero(open_):
        p[j] = scipy.linalg.solve_discrete_are(phi[j].T, c[j].T, q[j], np.diag(r2[j]))
    return p


class NonlinearEvaluator(EvaluatorBase):
    """Responses and output sensitivities of a nonlinear model at parameter vectors.

    The interface of :class:`~unsteady_ss.identification._evaluator.ModelEvaluator`
    (same constructor, :meth:`responses`, :meth:`outputs`,
    :meth:`confirm_final`, the attributes ``measured``, ``simulations``
    (one per column integrated), ``builds``, ``affine`` (False)); the
    models integrated by Eq. 1, the sensitivities by central differences
    (module notes). `sensitivity` is not used.
    """

    def __init__(self, builder, layout, theta, first_model, manoeuvres, sensitivity, fd_step,
                 known_states=None):
        super().__init__(builder, layout, first_model, manoeuvres, fd_step, known_states)
        self.affine = False
        self._first = (np.array(theta, float), first_model)
        self._inputs = [m.model_inputs(first_model.input_labels) for m in manoeuvres]
        self._times = [m.time[0] + np.arange(u.shape[0]) * (m.dt / m.refinement)
                       for m, u in zip(manoeuvres, self._inputs, strict=True)]
        self._vectorised = None  # decided on the first batch

    def confirm_final(self, vector):
        """Nothing to confirm (no affine shortcut): None."""
        return None

    def _build(self, theta, trial):
        """The builder's model at `theta`, the contract checked."""
        if self._first is not None and np.array_equal(theta, self._first[0]):
            model, self._first = self._first[1], None
            return model
        model = self._called(self._builder, theta, trial)
        check_nonlinear(model, self._reference)
        return model

    def _columns_of(self, vector, j, perturb):
        """Manoeuvre `j`'s columns: models, initial states (n, m), constants (n, m), widths.

        `perturb`: after the vector's own column, the columns ``+h``, ``-h``
        of every model parameter (:attr:`_models`), state-equation constant
        and estimated initial state; `widths` are their ``2 h``.
        """
        layout = self.layout
        x0, _ = layout.unpack(vector, j)
        x0 = self._known[j] if x0 is None else x0
        x0 = np.zeros(self._reference.nstates) if x0 is None else np.asarray(x0, float)
        b = np.zeros(x0.size)
        b[self._sb_rows] = layout.state_bias_values(vector, j)
        models, starts, constants, widths = [self._models[0]], [x0], [b], []
        if perturb:
            models += self._models[1:]
            starts += [x0] * (len(self._models) - 1)
            constants += [b] * (len(self._models) - 1)
            widths += list(2 * fd_steps(layout.system(vector), self.fd_step))
            for rows, own in ((self._sb_rows, constants), (range(layout.n_x0), starts)):
                base = own[0]
                for i, h in zip(rows, fd_steps(base[list(rows)], self.fd_step), strict=True):
                    for sign in (1.0, -1.0):
                        shifted = base.copy()
                        shifted[i] += sign * h
                        models.append(self._models[0])
                        starts.append(shifted if own is starts else x0)
                        constants.append(shifted if own is constants else b)
                    widths.append(2 * h)
        return models, np.column_stack(starts), np.column_stack(constants), widths

    def _simulate(self, models, j, x0, b, trial):
        """Integrate the columns of manoeuvre `j`: outputs used ``(N_j, n_out, m)``."""
        columns = Columns(models, vectorised=self._vectorised is not False)
        u, times = self._inputs[j], self._times[j]
        if self._vectorised is None:
            self._vectorised = columns.keep_batch(
                times[0], x0, np.repeat(u[0][:, None], x0.shape[1], axis=1))
        self.simulations += len(models)
        try:
            with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
                y = simulate_columns(columns, times, u, x0, b if self._sb_rows else 0.0)
        except SIMULATION_OVERFLOWS as exc:
            if trial:
                raise ModelRefused(str(exc)) from exc
            raise FloatingPointError(str(exc)) from exc
        return y[::self._strides[j]][:, self._index]

    def responses(self, vector, *, trial=False):
        """Outputs and sensitivities of every manoeuvre at `vector` (see ``ModelEvaluator``).

        Returns
        -------
        list of (ndarray (N, n_out), ndarray (N, n_out, n_total))
        """
        theta = self.layout.system(vector)
        steps = fd_steps(theta, self.fd_step)
        self._models = [self._build(theta, trial)]
        for i, h in enumerate(steps):
            for sign in (1.0, -1.0):
                shifted = theta.copy()
                shifted[i] += sign * h
                self._models.append(self._build(shifted, trial))
        results = []
        for j in range(len(self._inputs)):
            models, x0, b, widths = self._columns_of(vector, j, perturb=True)
            y = self._simulate(models, j, x0, b, trial)
            sens = [(y[:, :, 1 + 2 * i] - y[:, :, 2 + 2 * i]) / w for i, w in enumerate(widths)]
            _, bias = self.layout.unpack(vector, j)
            results.append((y[:, :, 0] + bias, self.layout.embed(j, sens, y.shape[0])))
        return results

    def outputs(self, vector):
        """The outputs of every manoeuvre at `vector` (biases added), without sensitivities."""
        self._models = [self._build(self.layout.system(vector), trial=False)]
        results = []
        for j in range(len(self._inputs)):
            models, x0, b, _ = self._columns_of(vector, j, perturb=False)
            _, bias = self.layout.unpack(vector, j)
            results.append(self._simulate(models, j, x0, b, trial=False)[:, :, 0] + bias)
        return results
