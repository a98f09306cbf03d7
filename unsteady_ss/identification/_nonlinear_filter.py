"""The filter-error method for a nonlinear model: a steady-state extended Kalman filter.

For a builder that returns a ``control.NonlinearIOSystem``,
:func:`~unsteady_ss.filter_error` maximises the likelihood of the
innovations of the stochastic model (Jategaonkar, *Flight Vehicle System
Identification*, 2nd ed., AIAA 2015, Sec. 5.8, the filter-error method for
nonlinear systems)::

    x' = f(x, u) + b + F w,    z_k = g(x_k, u_k) + c + v_k                  (1)

(``w`` unit-intensity white noise, ``F`` diagonal on the named states,
``v_k`` white of diagonal covariance ``R``; ``b`` the state-equation
constants and ``c`` the output biases, zero unless estimated) through a
filter whose gain is fixed over the record::

    nu_k = z_k - c - g(x~_k, u_k)                                           (2)
    x^_k = x~_k + K nu_k                                                    (3)
    x~_{k+1} = x^_k propagated by f + b over one sample (Runge-Kutta 4,
               inputs linear between samples: Eq. 1 of ``_nonlinear``)     (4)

from the manoeuvre's initial state ``x~_0`` (known from the data, zero at
rest, or estimated). The nuisance parameters are :func:`~unsteady_ss.output_error`'s
(:class:`~unsteady_ss.identification.Nuisance`, laid out by the same
``ParameterLayout``), as in the linear filter (Eq. 13 of
:mod:`._filter_error`). Known input delays give inputs linear between the
points of a grid ``r`` times finer (``FlightData.model_inputs``): Eq. 4
then takes ``r`` Runge-Kutta steps of ``dt / r``, the output and the
update (Eqs. 2-3) stay at the samples.

The gain ``K`` and the innovations' covariance ``B`` are those of the
steady-state Kalman filter of the model *linearised at the manoeuvre's
initial state and first input* (the trim the record starts from):
``A = df/dx``, ``C = dg/dx`` by central differences (step
:func:`~unsteady_ss.identification._nonlinear.fd_steps` with
:data:`LINEARISATION_STEP`), ``Phi = exp(A dt)``, ``Q`` by Van Loan's
method, ``P`` from the discrete algebraic Riccati equation (every column at
once: :func:`~._nonlinear.riccati_columns`), ``B = C P C^T + R``, ``K = P C^T
B^-1`` (Eqs. 3-5 of :mod:`._filter_error`). Around the trim that is the
linear filter; far from it the gain is suboptimal but the innovations stay
those of the nonlinear model, and the likelihood
``J = 1/2 sum nu^T B^-1 nu + N/2 ln det B`` is the linear method's Eq. 8.

Coloured process noise on an input (``input_noise``, a
:class:`~unsteady_ss.ShapingFilter` on an unmeasured model input ``u_j``,
e.g. the gust ``w_gust`` through the Dryden filter): the filter's states
``x_f`` are integrated beside the model's, its output driving the input::

    x' = f(x, u with u_j = C_f x_f) + b + F w,   x_f' = A_f x_f + B_f n     (5)

(``n`` white of intensity ``s``, Eq. 10 of :mod:`._filter_error`), the
same Runge-Kutta steps (Eq. 4) on the states ``(x, x_f)``, the outputs
``g(x, u with u_j = C_f x_f)``; the linearisation and the gain are those of
Eq. 5, its noise ``F F^T`` has the fixed part ``s B_f B_f^T`` on the
filter's states (Eq. 12 there). The filter's parameters (``sigma_w``,
``L``) are estimated with the model's, by the same differences. The
filter's start (``ShapingFilter.initial_state``) as in the linear filter:
zero, estimated per manoeuvre (nuisance entries ``x0[state] of manoeuvre
j``, Eq. 16 there), or stationary, the likelihood then Eq. 8 plus the
exact start term of the linearised filter (Eq. 17 there)::

    J_0 = 1/2 ln det (I + Delta G) - 1/2 g^T (I + Delta G)^-1 Delta g       (6)

``G = sum Z_k^T B^-1 Z_k``, ``g = sum Z_k^T B^-1 nu_k``, ``Z_k = C A~^k``,
``A~ = Phi (I - K C)``, ``Delta`` the filter block's stationary covariance
less ``P`` (zero on the model's states, known); its gradient by the same
differences, its curvature (``O(1)`` against Eq. 9's ``O(N)``) left out
of the scoring.

Parameters: the model's, ``F_ii`` and ``sqrt(R_ii)``, by Fisher scoring
with Levenberg-Marquardt damping (Eq. 9 of :mod:`._filter_error`), the
sensitivities of ``nu`` and ``B`` by forward differences while iterating
and central ones at the estimate (for the Cramér-Rao bounds), step
``fd_steps(vector, options.fd_step)``. Every perturbed filter runs as one
column of a single integration (:class:`~._nonlinear.Columns`); a trial
step is filtered together with its own forward differences, so that an
accepted step costs one integration. A manoeuvre filters once the columns
that differ only in another manoeuvre's initial state or biases.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import scipy.linalg

from ..lti import prefix_recursion
from ._estimator import first_model, history_entry, start_report
from ._evaluator import BUILDER_REFUSALS, model_matrices, used_outputs
from ._filter_checks import (
    FILTER_FAILS_AT_START,
    SIMULATION_NOT_FINITE,
    filter_covariance,
    innovation_diagnostics,
    innovation_verdict,
    lost_noise,
)
from ._gauss_newton import (
    EXACT_FIT,
    filter_damped_step,
    filter_exact_fit,
    filter_stop,
    free_parameters,
    innovation_cost,
)
from ._nonlinear import (
    Columns,
    check_nonlinear,
    fd_steps,
    held_inputs,
    is_nonlinear,
    riccati_columns,
    rk4_step,
)
from ._parameters import (
    ParameterLayout,
    bias_outputs,
    parse_bounds,
    refuse_clashes,
    state_bias_states,
)
from ._shaping import checked_process_noise, shaping_filters

__all__ = ["LINEARISATION_STEP", "START_NOISE_FLOOR", "builds_nonlinear",
           "nonlinear_filter_error"]

#: Relative step of the central differences of the linearisation (the
#: Jacobians ``df/dx``, ``dg/dx`` at the initial state): ``eps^(1/3)``,
#: their optimum for smooth functions.
LINEARISATION_STEP = 6e-6

#: The start of ``sqrt(R_ii)`` is at least this share of the output's RMS
#: (a noise-free record's white-noise level is rounding).
START_NOISE_FLOOR = 1e-6


def builds_nonlinear(builder, initial):
    """Whether `builder` builds a nonlinear system at `initial` (a probe: False on any failure).

    The linear path then reports what is wrong.
    """
    try:
        return is_nonlinear(builder(dict(initial)))
    except Exception:  # noqa: BLE001  (any refusal is the linear path's to report)
        return False


class _Problem:
    """The checked request: the layout of the vector, its start and bounds, the data.

    The vector is ``ParameterLayout``'s (the model parameters and the
    shaping filters', the state-equation constants, each manoeuvre's
    initial state and output biases, as for
    :func:`~unsteady_ss.output_error`), then ``F_ii``, then ``sqrt(R_ii)``.
    The filter runs on the model's states and the shaping filters' (Eq. 5);
    the inputs (without those the filters drive) and their times are on
    each manoeuvre's finer grid of input delays (every ``r``-th point a
    sample).
    """

    def __init__(self, request, states, f0, outputs, first, shaping):
        self.builder, self.names, self.states, self.outputs = (request.builder, request.names,
                                                               states, outputs)
        self.options, self.manoeuvres, self.first = request.options, request.manoeuvres, first
        self.units, (self.shaping, filters, started) = request.units, shaping
        self.filter_names = [k for _, sh in self.shaping for k in sh.initial]
        model_states = list(first.state_labels)
        labels = [*model_states, *(s for f in filters for s in f.state_labels)]
        self.state_labels, self.n_model_states = labels, first.nstates
        self.gust_rows = [list(first.input_labels).index(k) for k, _ in self.shaping]
        self.rest_rows = [i for i in range(first.ninputs) if i not in self.gust_rows]
        estimate = request.estimate
        biased, shared = state_bias_states(estimate.state_bias, model_states)
        x0_model = model_states if estimate.initial_state else []
        bounds = [parse_bounds(list(sh.initial), sh.bounds, f"input_noise[{k!r}].bounds")
                  for k, sh in self.shaping]
        self.layout = ParameterLayout(
            [*self.names, *self.filter_names], outputs, len(self.manoeuvres),
            initial_states=[*x0_model, *started["estimated"]],
            bias_outputs=bias_outputs(estimate.output_bias, outputs),
            low=np.concatenate([request.low, *(b[0] for b in bounds)]),
            high=np.concatenate([request.high, *(b[1] for b in bounds)]),
            state_biases=biased, state_bias_shared=shared)
        self.n_model, self.n_layout = len(self.names), self.layout.n_total
        self.n_x0_model, self.filter_starts = len(x0_model), list(started["estimated"])
        self.x0_rows = [labels.index(s) for s in self.layout.initial_states]
        self.stationary = [labels.index(s) for s in started["stationary"]]
        self.filter_rows = list(range(first.nstates, len(labels)))
        self.state_index = [labels.index(s) for s in states]
        self.sb_rows = [labels.index(s) for s in biased]
        self.output_index = [list(first.output_labels).index(o) for o in outputs]
        inputs = [first.input_labels[i] for i in self.rest_rows]
        self.u = [m.model_inputs(inputs) for m in self.manoeuvres]
        self.z = [np.column_stack([m.outputs[k] for k in outputs]) for m in self.manoeuvres]
        self.known = [m.initial_state_vector(model_states) for m in self.manoeuvres]
        self.times = [m.time[0] + (m.dt / m.refinement) * np.arange(u.shape[0])
                      for m, u in zip(self.manoeuvres, self.u, strict=True)]
        starts = ([np.concatenate([np.zeros(first.nstates) if x is None else x,
                                   np.zeros(len(self.filter_starts))])
                   if x0_model else np.zeros(len(self.filter_starts)) for x in self.known]
                  if self.layout.n_x0 else None)  # estimated: start there
        eta = [v for _, sh in self.shaping for v in sh.initial.values()]
        head = self.layout.pack(np.concatenate([request.theta, eta]), initial_states=starts)
        self.start = np.concatenate([head, f0, np.zeros(len(outputs))])
        n_noise = len(states) + len(outputs)
        self.low = np.concatenate([self.layout.lower, np.full(n_noise, -np.inf)])
        self.high = np.concatenate([self.layout.upper, np.full(n_noise, np.inf)])
        self.vectorised, self.filters = True, {}

    @property
    def all_names(self):
        """A name for every entry of the vector."""
        return [*self.layout.labels, *(f"F[{s}]" for s in self.states),
                *(f"R[{o}]" for o in self.outputs)]

    def relevant(self, j):
        """The entries of the vector that manoeuvre `j`'s filter depends on."""
        layout = self.layout
        own = range(layout.offset(j), layout.offset(j) + layout.n_own)
        return [*range(layout.n_head), *own, *range(self.n_layout, self.start.size)]


def _set_up(request, process_noise, input_noise):
    """Check the noise arguments against the model and lay out the vector (params, F, sqrt R)."""
    first = first_model(request.builder, request.names, request.theta, kind="NonlinearIOSystem")
    shaping = shaping_filters(input_noise, request.names, first.input_labels,
                              first.state_labels)
    labels = [*first.state_labels, *(s for f in shaping[1] for s in f.state_labels)]
    states, f0 = checked_process_noise(process_noise, shaping[0], labels)
    use = used_outputs(_without(first, shaping[0]), request.manoeuvres, request.outputs)
    problem = _Problem(request, states, f0, use, first, shaping)
    refuse_clashes(problem.all_names, request.names, "initial")
    refuse_clashes(problem.all_names, problem.filter_names, "input_noise")
    problem.start[-len(use):] = _start_noise(problem)
    return problem


def _without(model, shaping):
    """`model`'s signals without the inputs the shaping filters drive (what the data carry)."""
    driven = [k for k, _ in shaping]
    return SimpleNamespace(input_labels=[k for k in model.input_labels if k not in driven],
                           output_labels=list(model.output_labels))


def _start_noise(problem):
    """Start values of ``sqrt(R_ii)``: the smaller of half the RMS of the simulated model's
    residuals and the record's own white-noise level.

    The level is the difference-based estimate (T. Gasser, L. Sroka and C.
    Jennen-Steinmetz, Biometrika 73, 1986): white noise of variance ``s^2``
    gives second differences of variance ``6 s^2``, and a signal smooth at
    the sample rate adds little; their median absolute value over ``0.6745
    sqrt(6)`` ignores the few samples at the input's steps. A start far
    above the noise costs a halving of ``sqrt(R)`` per Fisher-scoring step
    (a model with process noise fits much closer than its simulation). A
    level below :data:`START_NOISE_FLOOR` of the output's RMS is no level
    (noise-free data: rounding): the start is then half the simulated
    residuals, as the linear filter's; a start at rounding would let the
    filter follow the data whatever the model, its innovations too
    insensitive to the model for the iteration to move it. The floor keeps
    ``R`` positive.
    """
    vector = problem.start.copy()
    vector[problem.n_layout:problem.n_layout + len(problem.states)] = 0.0  # K = 0: simulated
    vector[-len(problem.outputs):] = 1.0
    result = _evaluate(problem, [vector], simulated=True)
    if result is None or result[0][0] is None:
        raise ValueError(SIMULATION_NOT_FINITE)
    residuals = np.concatenate([nu for nu, _ in result[0][0]])
    simulated = 0.5 * np.sqrt(np.mean(residuals**2, axis=0))
    second = np.concatenate([z[2:] - 2.0 * z[1:-1] + z[:-2] for z in problem.z])
    level = np.median(np.abs(second), axis=0) / (0.6745 * np.sqrt(6.0))
    floor = START_NOISE_FLOOR * np.sqrt(np.mean(np.concatenate(problem.z) ** 2, axis=0))
    level = np.where(level < floor, simulated, level)  # noise-free: no level to start from
    return np.maximum(np.minimum(simulated, level), floor + 1e-300)


def _models(problem, vectors):
    """The model of each column (one build per distinct parameter set), or None if refused."""
    built, models = {}, []
    for vector in vectors:
        key = vector[:problem.n_model].tobytes()
        if key not in built:
            try:
                model = problem.builder(dict(zip(problem.names, vector[:problem.n_model],
                                                 strict=True)))
            except BUILDER_REFUSALS:
                return None
            check_nonlinear(model, problem.first)
            built[key] = model
        models.append(built[key])
    return models


def _linearised(columns, x0, u0, index):
    """``A`` ``(m, n, n)`` and ``C`` ``(m, n_out, n)`` of every column at ``(x0, u0)``."""
    n, m = x0.shape
    steps = fd_steps(x0[:, 0], LINEARISATION_STEP)
    a, c = np.empty((m, n, n)), np.empty((m, len(index), n))
    for i, h in enumerate(steps):
        plus, minus = x0.copy(), x0.copy()
        plus[i] += h
        minus[i] -= h
        a[:, :, i] = ((columns.rhs(0.0, plus, u0) - columns.rhs(0.0, minus, u0)) / (2 * h)).T
        c[:, :, i] = ((columns.out(0.0, plus, u0) - columns.out(0.0, minus, u0))[index]
                      / (2 * h)).T
    return a, c


def _gains(a, c, ff, r2, dt):
    """Per column ``Phi``, ``P``, the gain ``K`` ``(n, n_out)`` and ``B`` (Eqs. 3-5 of
    ``_filter_error``).

    `a`, `c` the linearisation ``(m, n, n)``, ``(m, n_out, n)``; `ff` the
    columns' ``F F^T``, `r2` their ``R`` diagonals.
    """
    m, n, _ = a.shape
    blocks = np.zeros((m, 2 * n, 2 * n))
    blocks[:, :n, :n], blocks[:, :n, n:], blocks[:, n:, n:] = -a, ff, np.swapaxes(a, 1, 2)
    van_loan = scipy.linalg.expm(blocks * dt)
    phi = np.swapaxes(van_loan[:, n:, n:], 1, 2)  # exp(A dt)
    q = phi @ van_loan[:, :n, n:]  # Q = int exp(A s) F F^T exp(A^T s) ds
    q = 0.5 * (q + np.swapaxes(q, 1, 2))
    noisy = np.any(ff, axis=(1, 2))
    p = np.zeros((m, n, n))
    if noisy.any():
        p[noisy] = riccati_columns(phi[noisy], c[noisy], q[noisy], r2[noisy])
    c_t = np.swapaxes(c, 1, 2)
    innovations = c @ p @ c_t + r2[:, :, None] * np.eye(r2.shape[1])
    return phi, p, p @ c_t @ np.linalg.inv(innovations), innovations


def _nuisance(problem, vectors, j):
    """Manoeuvre `j`'s initial states ``(n, m)``, constants ``(n, m)`` (None: none) and output
    biases ``(n_out, m)`` of the columns `vectors` ``(m, size)``.

    The initial state: the model's known (zero at rest) or estimated, the
    shaping filters' zero (or stationary: Eq. 6) or estimated.
    """
    layout, n = problem.layout, len(problem.state_labels)
    known = np.zeros(n)
    if problem.known[j] is not None:
        known[:problem.n_model_states] = problem.known[j]
    x0 = np.repeat(known[:, None], len(vectors), axis=1)
    b = np.zeros((n, len(vectors))) if problem.sb_rows else None
    bias = np.empty((len(problem.outputs), len(vectors)))
    for col, vector in enumerate(vectors):
        estimated, bias[:, col] = layout.unpack(vector, j)
        if estimated is not None:
            x0[problem.x0_rows, col] = estimated
        if b is not None:  # x' = f(x, u) + b (Eq. 1 of _nonlinear)
            b[problem.sb_rows, col] = layout.state_bias_values(vector, j)
    return x0, b, bias


def _filtered(problem, columns, j, gains, x0, b, bias):
    """Eqs. 2-4 of manoeuvre `j` for every column: the innovations ``(N, n_out, m)``.

    Between samples the state is propagated over the ``r`` steps of the
    grid of input delays (``FlightData.refinement``), `b` the state-equation
    constants, `bias` the output biases subtracted in Eq. 2.
    """
    z, times, r = problem.z[j], problem.times[j], problem.manoeuvres[j].refinement
    h = problem.manoeuvres[j].dt / r
    m = gains.shape[0]
    inputs, mids = held_inputs(problem.u[j], m)
    x = x0
    nus = np.empty((z.shape[0], z.shape[1], m))
    index = np.asarray(problem.output_index)
    gain = np.ascontiguousarray(np.moveaxis(gains, 0, -1))  # (n, n_out, m)
    for k in range(z.shape[0]):
        nu = z[k][:, None] - bias - columns.out(times[k * r], x, inputs[k * r]).take(
            index, axis=0)  # (2)
        nus[k] = nu
        if k + 1 < z.shape[0]:
            x = x + np.einsum("iom,om->im", gain, nu)  # (3)
            for i in range(k * r, (k + 1) * r):  # (4)
                x = rk4_step(columns, times[i], h, x, inputs[i], mids[i], inputs[i + 1], b)
    return nus


class _Series:
    """The model's columns in series with their shaping filters (Eq. 5): states ``(x, x_f)``,
    the inputs without those the filters drive (a :class:`~._nonlinear.Columns` to the
    integrator)."""

    def __init__(self, problem, columns, filters):
        self.columns, (self.a_f, self.c_f, _) = columns, filters
        self.n, self.gust, self.rest = problem.n_model_states, problem.gust_rows, problem.rest_rows

    def _inputs(self, x, u):
        """The model's inputs: the data's, and the filters' outputs ``C_f x_f`` (Eq. 5)."""
        full = np.empty((len(self.gust) + len(self.rest), x.shape[1]))
        full[self.rest] = u
        full[self.gust] = np.einsum("mgf,fm->gm", self.c_f, x[self.n:])
        return full

    def keep_batch(self, t, x, u):
        """Whether the model's columns stay batched (:meth:`~._nonlinear.Columns.keep_batch`)."""
        return self.columns.keep_batch(t, x[:self.n], self._inputs(x, u))

    def rhs(self, t, x, u):
        """``(x', x_f')`` of every column (Eq. 5)."""
        return np.vstack([self.columns.rhs(t, x[:self.n], self._inputs(x, u)),
                          np.einsum("mij,jm->im", self.a_f, x[self.n:])])  # (5)

    def out(self, t, x, u):
        """The model's outputs of every column (Eq. 5)."""
        return self.columns.out(t, x[:self.n], self._inputs(x, u))


def _filter_matrices(problem, vectors):
    """Per column the shaping filters' ``A_f``, ``C_f`` (rows: the driven inputs) and their
    noise ``s B_f B_f^T`` (Eq. 12 of ``_filter_error``), or None if a builder refuses."""
    m, out = len(vectors), []
    for vector in vectors:
        eta = vector[problem.n_model:problem.layout.n_model]
        key = eta.tobytes()
        if key not in problem.filters:
            blocks, at = [], 0
            for _, sh in problem.shaping:
                try:
                    blocks.append(model_matrices(sh.builder(dict(zip(
                        sh.initial, eta[at:at + len(sh.initial)], strict=True))))[:3])
                except BUILDER_REFUSALS:
                    return None
                at += len(sh.initial)
            a = scipy.linalg.block_diag(*(bl[0] for bl in blocks))
            c = scipy.linalg.block_diag(*(bl[2] for bl in blocks))
            b = scipy.linalg.block_diag(*(np.sqrt(sh.intensity) * bl[1]
                                          for bl, (_, sh) in zip(blocks, problem.shaping,
                                                                 strict=True)))
            problem.filters[key] = (a, c, b @ b.T)
        out.append(problem.filters[key])
    return tuple(np.array([f[i] for f in out]).reshape(m, *out[0][i].shape) for i in range(3))


def _noises(problem, vectors, filters, simulated=False):
    """The columns' ``F F^T`` ``(m, n, n)`` (the shaping filters' part included) and ``R``
    diagonals ``(m, n_out)``; `simulated`: ``F F^T = 0`` (the gain 0)."""
    n, n_f, n_x = problem.n_layout, len(problem.states), len(problem.state_labels)
    ff = np.zeros((len(vectors), n_x, n_x))
    if not simulated:
        if filters is not None:
            rows = problem.filter_rows
            ff[:, rows[0]:, rows[0]:] = filters[2]  # (12) of _filter_error
        ff[:, problem.state_index, problem.state_index] += vectors[:, n:n + n_f] ** 2  # F F^T
    return ff, vectors[:, n + n_f:] ** 2


def _columns(problem, models, filters):
    """The integrator's columns: the models', in series with their shaping filters if any."""
    columns = Columns(models, vectorised=problem.vectorised)
    return columns if filters is None else _Series(problem, columns, filters)


def _manoeuvre(problem, models, filters, vectors, j, simulated):
    """Manoeuvre `j`'s innovations ``(N, n_out, m)``, ``B`` ``(m, n_out, n_out)`` and Eq. 6's
    terms ``(m,)``.

    Columns alike in what the manoeuvre depends on (another manoeuvre's
    initial state or bias perturbed) are filtered once.
    """
    _, first, inverse = np.unique(vectors[:, problem.relevant(j)], axis=0, return_index=True,
                                  return_inverse=True)
    inverse = inverse.reshape(-1)
    vectors = vectors[first]
    filters = None if filters is None else tuple(f[first] for f in filters)
    columns = _columns(problem, [models[i] for i in first], filters)
    x0, b, bias = _nuisance(problem, vectors, j)
    u0 = np.repeat(problem.u[j][0][:, None], len(vectors), axis=1)
    if problem.vectorised:
        problem.vectorised = columns.keep_batch(0.0, x0, u0)
    a, c = _linearised(columns, x0, u0, problem.output_index)
    ff, r2 = _noises(problem, vectors, filters, simulated)
    phi, p, gains, innovations = _gains(a, c, ff, r2, problem.manoeuvres[j].dt)
    nus = _filtered(problem, columns, j, gains, x0, b, bias)
    terms = (_start_terms(problem, a, c, (phi, p, gains, innovations), ff, nus)
             if problem.stationary and not simulated else np.zeros(len(vectors)))
    return nus[:, :, inverse], innovations[inverse], terms[inverse]


def _start_terms(problem, a, c, filter_, ff, nus):
    """Eq. 6 (Eq. 17 of ``_filter_error``) of every column: the stationary start's term.

    ``Delta`` the stationary covariance of the shaping filters' states
    started so (the Lyapunov equation of their block of ``A`` and ``F
    F^T``) less ``P``, zero on the model's states; ``G`` by the Stein
    equation ``G = A~^T G A~ + C^T B^-1 C`` less its tail beyond the
    record; ``g`` by one backward recursion.
    """
    phi, p, gains, innovations = filter_
    f, n = problem.stationary, nus.shape[0]
    terms = np.empty(len(phi))
    for col in range(len(phi)):
        closed = phi[col] - phi[col] @ gains[col] @ c[col]
        delta = -p[col]
        delta[np.ix_(f, f)] += scipy.linalg.solve_continuous_lyapunov(
            a[col][np.ix_(f, f)], -ff[col][np.ix_(f, f)])
        inv = np.linalg.inv(innovations[col])
        whole = scipy.linalg.solve_discrete_lyapunov(closed.T, c[col].T @ inv @ c[col])
        tail = np.linalg.matrix_power(closed, n)
        gram = whole - tail.T @ whole @ tail
        drive = (nus[:, :, col] @ (inv @ c[col]))[::-1].T[:, :, None]  # the last first
        back = prefix_recursion(closed.T, drive, np.zeros((closed.shape[0], 1)))[:, -1, 0]
        g = closed.T @ back + drive[:, -1, 0]
        m = np.eye(closed.shape[0]) + delta @ gram
        sign, logdet = np.linalg.slogdet(m)
        if sign <= 0.0:
            raise np.linalg.LinAlgError("Eq. 6: the innovations' covariance is not positive")
        terms[col] = 0.5 * logdet - 0.5 * g @ np.linalg.solve(m, delta @ g)  # (6)
    return terms


def _evaluate(problem, vectors, simulated=False):
    """Per column the innovations and ``B`` of every manoeuvre (None for a failed column), and
    the columns' Eq. 6 terms; None when the builder (or a shaping filter's) refuses a column.

    `simulated`: the gain 0 (``F F^T = 0``).
    """
    models = _models(problem, vectors)
    vectors = np.array(vectors)
    filters = _filter_matrices(problem, vectors) if problem.shaping else None
    if models is None or (problem.shaping and filters is None):
        return None
    per = []
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        for j in range(len(problem.manoeuvres)):
            try:
                per.append(_manoeuvre(problem, models, filters, vectors, j, simulated))
            except (ValueError, np.linalg.LinAlgError):
                return [None] * len(vectors), np.zeros(len(vectors))
    out = []
    for col in range(len(vectors)):
        result = [(nus[:, :, col], innovations[col]) for nus, innovations, _ in per]
        out.append(result if all(np.all(np.isfinite(nu)) for nu, _ in result) else None)
    return out, sum(terms for _, _, terms in per)


def _perturbed(vector, fd_step, central):
    """The columns of one point: the vector, then ``+h_i`` (and ``-h_i``) of each entry."""
    steps = fd_steps(vector, fd_step)
    plus = vector + np.diag(steps)
    columns = [vector, *plus]
    if central:
        columns += list(vector - np.diag(steps))
    return columns, steps


def _scoring(results, terms, steps, central):
    """Eq. 9 of ``_filter_error``, the gradient of Eq. 8 (with Eq. 6's) and each manoeuvre's
    innovation sensitivities ``(N, n_out, p)`` from the columns' results.

    `results` per column (:func:`_perturbed`'s order), per manoeuvre ``(nu, B)``;
    `terms` the columns' Eq. 6 terms (their curvature left out).
    """
    p = steps.size
    info, grad, sensitivities = np.zeros((p, p)), np.zeros(p), []
    width = (2.0 if central else 1.0) * steps
    grad += (terms[1:1 + p] - (terms[1 + p:] if central else terms[0])) / width  # (6)
    for j, (nu, innovation) in enumerate(results[0]):
        ups = [results[1 + i][j] for i in range(p)]
        downs = [results[1 + p + i][j] for i in range(p)] if central else [results[0][j]] * p
        s = np.stack([(up[0] - down[0]) / w for up, down, w in zip(ups, downs, width,
                                                                   strict=True)], axis=2)
        sensitivities.append(s)
        db = np.stack([(up[1] - down[1]) / w for up, down, w in zip(ups, downs, width,
                                                                    strict=True)])
        inv = np.linalg.inv(innovation)
        weighted = np.einsum("ij,kjp->kip", inv, s)
        info += np.einsum("kiq,kip->qp", s, weighted)  # (9), first term
        grad += np.einsum("ki,kip->p", nu, weighted)
        white = nu @ inv
        dbb = np.einsum("ij,pjk->pik", inv, db)
        n_k = nu.shape[0]
        grad += -0.5 * np.einsum("ki,pij,kj->p", white, db, white) + 0.5 * n_k * np.einsum(
            "pii->p", dbb)
        info += 0.5 * n_k * np.einsum("pij,qji->pq", dbb, dbb)  # (9), second term
    return info, grad, sensitivities


def _point(problem, vector, central=False):
    """The filter at `vector` with its differences: (result, cost, scoring) or None."""
    columns, steps = _perturbed(vector, problem.options.fd_step, central)
    evaluated = _evaluate(problem, columns)
    if evaluated is None or evaluated[0][0] is None:
        return None
    results, terms = evaluated
    cost = innovation_cost(results[0]) + terms[0]
    if any(r is None for r in results[1:]):
        return results[0], cost, None
    return results[0], cost, _scoring(results, terms, steps, central)


def nonlinear_filter_error(request, process_noise, input_noise):
    """The filter-error estimate of a nonlinear model (module notes): the result's fields.

    `request` holds :func:`~unsteady_ss.filter_error`'s other arguments,
    checked as :func:`~unsteady_ss.output_error`'s (``checked_request``);
    the noise arguments are checked here, once.

    Returns
    -------
    dict
        The fields of a :class:`~unsteady_ss.FilterErrorResult`.
    """
    problem = _set_up(request, process_noise, input_noise)
    opts = problem.options
    vector = problem.start
    point = _point(problem, vector)
    if point is None or point[2] is None:
        raise ValueError(FILTER_FAILS_AT_START)
    result, cost, scoring = point
    labels = problem.all_names
    history, steps = [cost], [history_entry(labels, vector, cost, None, None)]
    report = start_report(scoring[0], labels, opts.check_identifiability)  # as output_error's
    damping, message, iterations = 0.0, None, 0
    while message is None and iterations < opts.max_iterations:
        info, grad, _ = scoring
        lost, stop = lost_noise(info, labels, problem.n_layout)
        if stop:
            message = lost
            break
        free = free_parameters(vector, problem.low, problem.high, grad)
        step = filter_damped_step(vector, cost, info, grad, free, damping, problem.low,
                                  problem.high, lambda trial: _trial(problem, trial))
        if step is None:
            message = "stopped: no damped step lowers the cost"
            break
        new, cost, (result, _, scoring), used, damping = step
        iterations += 1
        delta, vector = new - vector, new
        history.append(cost)
        steps.append(history_entry(labels, vector, cost, delta, used))
        head = slice(0, problem.n_layout)  # noise-free data: F and R fall without end
        message = filter_stop(history, delta, vector, info, damping, opts.ftol, opts.xtol,
                              exact=filter_exact_fit(result, problem.z, delta[head],
                                                     vector[head], opts.xtol), lost=lost)
        if message is None and scoring is None:
            message = "stopped: the filter fails beside the estimate"
    return _result(problem, vector, cost, (history, steps), message, iterations, report)


def _trial(problem, vector):
    """A trial's ``(cost, (result, cost, scoring))``, filtered with its forward differences
    (:func:`_point`), or None where the filter fails."""
    point = _point(problem, vector)
    return None if point is None else (point[1], point)


def _result(problem, vector, cost, histories, message, iterations, report):
    """The fields of the :class:`~unsteady_ss.FilterErrorResult` at `vector`, after
    ``output_error``'s checks of the result on the innovations (``_filter_checks``)."""
    n, n_f, layout = problem.n_layout, len(problem.states), problem.layout
    success = message is not None and message.startswith("converged")
    exact = message == EXACT_FIT  # noise-free data: F and R not identified
    message = message or f"stopped: {problem.options.max_iterations} iterations"
    point = _point(problem, vector, central=True)
    if point is None:  # the builder refuses a column beside the estimate: no central bounds
        point = (_point(problem, vector)[0], None, None)
    result, _, scoring = point
    cov = np.full((vector.size, vector.size), np.nan)
    if scoring is None:
        success, message = False, "stopped: the filter fails beside the estimate"
    elif success:
        try:
            cov = filter_covariance(scoring[0], n, exact)
        except np.linalg.LinAlgError:
            success, message = False, "singular information matrix at the estimate"
    diagnostics, noise = innovation_diagnostics(
        [m.time for m in problem.manoeuvres], problem.z, result,
        None if scoring is None else scoring[2], layout.reported, problem.outputs,
        layout.bias_outputs)
    success, message, warnings, std, corr = innovation_verdict(
        problem, result, cov, noise, diagnostics, vector, success, message, exact)
    gain, innovation = _filter_of(problem, vector)
    f, r2 = np.abs(vector[n:n + n_f]), vector[n + n_f:] ** 2
    history, steps = histories
    estimates = dict(zip(problem.all_names, map(float, vector), strict=True))
    starts = layout.initial_state_estimates(vector)
    return {"params": {k: v for k, v in layout.reported_params(vector).items()
                       if k not in problem.filter_names},
            "std": dict(zip(problem.all_names, map(float, std), strict=True)),
            "process_noise": dict(zip(problem.states, map(float, f), strict=True)),
            "input_noise": {k: {q: estimates[q] for q in sh.initial} for k, sh in problem.shaping},
            "noise_cov": dict(zip(problem.outputs, map(float, r2), strict=True)),
            "innovation_cov": innovation, "kalman_gain": gain,
            "filter_states": tuple(problem.state_labels), "corr": corr,
            "success": bool(success), "message": message, "iterations": iterations,
            "cost": float(cost), "cost_history": tuple(map(float, history)),
            "history": tuple(steps), "identifiability": report, "warnings": tuple(warnings),
            "initial_states": (None if not problem.n_x0_model
                               else [x[:problem.n_x0_model] for x in starts]),
            "input_noise_states": (None if not problem.filter_starts else [
                dict(zip(problem.filter_starts, x[problem.n_x0_model:].tolist(), strict=True))
                for x in starts]),
            "biases": layout.bias_estimates(vector),
            "state_biases": layout.state_bias_estimates(vector),
            "diagnostics": diagnostics}


def _filter_of(problem, vector):
    """``K`` and ``B`` of the first manoeuvre's linearisation at `vector`."""
    vectors = vector[None, :]
    filters = _filter_matrices(problem, vectors) if problem.shaping else None
    columns = _columns(problem, _models(problem, vectors), filters)
    x0, _, _ = _nuisance(problem, vectors, 0)
    a, c = _linearised(columns, x0, problem.u[0][0][:, None], problem.output_index)
    _, _, gains, innovations = _gains(a, c, *_noises(problem, vectors, filters),
                                      problem.manoeuvres[0].dt)
    return gains[0], innovations[0]
