"""The model at a parameter vector: builder calls, responses and output sensitivities.

:class:`ModelEvaluator` turns the estimator's parameter vector
(:class:`~unsteady_ss.identification._parameters.ParameterLayout`) into each
manoeuvre's simulated outputs (biases added) and their sensitivities to
every entry of the vector.

Sensitivities (``sensitivity="equations"``) follow from the sensitivity
equations of the state-space model, integrated with it as one augmented
system (:func:`~unsteady_ss.lti.simulate_with_sensitivities`);
the matrix derivatives are forward differences of the builder's matrices.
``sensitivity="finite_difference"`` takes central differences of simulated
outputs instead.

State-equation constants ``x' = A x + B u + b``
(:attr:`ParameterLayout.state_biases`) enter the simulation as one more
input, the constant 1, with ``b`` as its column of ``B`` (exact for the
first-order hold: a constant is linear between samples); their
sensitivities are those of that column, ``B_b = e_i``, in the same
augmented simulation.

Affine shortcut: matrices affine in the parameters (as the aircraft models
are in their derivatives) need the builder only p + 3 times: once at the
start, p times for the forward-difference matrix derivatives, once to
confirm that ``M(theta) = M0 + sum dM_i (theta - theta0)_i`` predicts a new
build, and once more at the final estimate (:meth:`ModelEvaluator.confirm_final`).
Until confirmed, and for models that are not affine, every evaluation builds.
A builder that states its matrix derivatives (an optional method
``matrix_derivatives(params) -> (sys, (dA, dB, dC, dD))``, the parameters
first) gives them in one call instead of the p forward differences, and
the model with them (:func:`~unsteady_ss.output_error` asks it for the
first model): p + 3 calls become 3. Where such a model is not affine,
each evaluation after the failed confirmation is that one call, not a
build and then the call.

Partly affine models (an unsteady model's lag constants multiply its lift
slopes, while its other derivatives enter alone): where the confirming
build fails, the forward-difference derivatives at the next point that
has moved every parameter (by :data:`AFFINE_MIN_MOVE`) are compared with
those at the start, each to the same tolerances (:data:`AFFINE_RTOL`,
:data:`AFFINE_ATOL`). A parameter whose derivative matrices agree enters
``M(theta) = F(theta_rest) + sum dM_i theta_i`` with a constant ``dM_i``:
from then on it costs no derivative build, and each evaluation builds
``1 + (the others)`` times. The final estimate confirms that form once
more with one build (the confirmed parameters moved back to their
starting values, the others kept).

A manoeuvre with input delays is simulated on a grid ``r`` times finer
than its samples, :data:`STREAM_SAMPLES` samples at a time
(:func:`strided_simulation`, :func:`strided_sensitivities`), and only the
rows at the samples are kept.

Every model the builder returns must be a continuous-time
``control.StateSpace`` with the first model's inputs, outputs and number of
states; a model that breaks this contract is an error of the builder and
always reaches the caller (:func:`check_model`). Only for a *trial* vector
(``trial=True``) do the builder's own refusal of the parameters and an
overflow of the model's response raise :class:`ModelRefused`, which the
Gauss-Newton search counts as a failed step.
"""

from __future__ import annotations

import numpy as np

from .._timebase import require_seconds
from .._validation import as_names
from ..lti import simulate, simulate_with_sensitivities_trusted

__all__ = [
    "AFFINE_ATOL",
    "AFFINE_MIN_MOVE",
    "AFFINE_RTOL",
    "BUILDER_REFUSALS",
    "EvaluatorBase",
    "FINAL_AFFINE_ATOL",
    "FINAL_AFFINE_RTOL",
    "ModelEvaluator",
    "ModelRefused",
    "SENSITIVITIES",
    "SIMULATION_OVERFLOWS",
    "STREAM_SAMPLES",
    "check_model",
    "model_matrices",
    "stated_derivatives",
    "strided_sensitivities",
    "strided_simulation",
    "used_outputs",
]

#: The ways of computing output sensitivities: the sensitivity equations
#: (one augmented simulation per manoeuvre) or central differences of
#: simulated outputs (two simulations per parameter).
SENSITIVITIES = ("equations", "finite_difference")

#: What the user's builder raises to refuse parameters it cannot build a
#: model for (e.g. a physically impossible value). For a trial vector it is
#: a failed step, damped further; anywhere else it reaches the caller.
#: (``np.linalg.LinAlgError`` is a ``ValueError``; listed for the reader.)
BUILDER_REFUSALS = (ValueError, ArithmeticError, np.linalg.LinAlgError)

#: What the simulator raises when a trial model's response overflows: its
#: own ``FloatingPointError``, or a ``ValueError`` for non-finite numbers
#: (as when already the transition matrix ``exp(A dt)`` of a wildly
#: unstable trial overflows, or the builder's matrices are not finite). The
#: simulator sees only matrices whose shapes the builder contract fixed, and
#: the start vector has run the same code, so these are numerical failures
#: of the trial model.
SIMULATION_OVERFLOWS = (FloatingPointError, ValueError)

#: A new build confirms the affine form when each matrix agrees with the
#: prediction to AFFINE_RTOL relative and AFFINE_ATOL times the matrix's
#: largest entry (at least 1) absolute. Forward differences of affine
#: matrices reproduce them to rounding (~1e-10 relative at fd_step 1e-6); a
#: nonlinear dependence leaves an error of order fd_step times the step.
AFFINE_RTOL = 1e-8
#: Absolute tolerance of that comparison, per unit of the matrix's scale.
AFFINE_ATOL = 1e-10

#: A parameter's derivative matrices are compared between the start and a
#: point that moved every system parameter by at least this, relative to
#: ``max(|theta_i|, 1)``: a derivative's dependence on a parameter that did
#: not move would not show. A dependence of unit scale changes a
#: derivative by this much, a thousand times AFFINE_RTOL, over such a move
#: (an unsteady model's lag constants by 5e-2 over a 5 % move); rounding
#: changes it by ~1e-10.
AFFINE_MIN_MOVE = 1e-5

#: The build at the final estimate, further from the point of the affine
#: form than the confirming build, is compared ten times more loosely: the
#: rounding of the derivatives grows with the distance travelled.
FINAL_AFFINE_RTOL = 1e-7
#: Absolute tolerance of the final comparison, per unit of the matrix's scale.
FINAL_AFFINE_ATOL = 1e-9


#: A manoeuvre simulated on a grid finer than its samples (input delays)
#: runs this many samples at a time (``r`` times as many grid points), each
#: piece started from the state and state sensitivities where the last one
#: ended, and keeps only the rows at the samples: memory bounded by the
#: piece, not the record (2e4 samples at r = 100 held 2e6 rows of every
#: sensitivity at once: a peak of 975 MB, 265 MB in pieces of this size,
#: in about the same time).
STREAM_SAMPLES = 1000


def _pieces(n_fine, stride):
    """``(lo, hi)`` of the pieces of a fine grid of `n_fine` points, inclusive.

    Each starts at a sample (a multiple of `stride`) where the last ended
    (the shared point is the last one's end state and the next one's start).
    """
    step = STREAM_SAMPLES * stride
    return [(lo, min(lo + step, n_fine - 1)) for lo in range(0, max(n_fine - 1, 1), step)]


def _kept(rows, lo, hi, n_fine, stride):
    """The rows of a piece ``[lo, hi]`` at the samples (its end once, as the next one's start).

    A copy: a view would keep the piece's whole grid alive.
    """
    return rows[0:hi - lo + (hi == n_fine - 1):stride].copy()


def strided_simulation(a, b, c, d, u, dt, x0, stride):
    """:func:`~unsteady_ss.lti.simulate` on the fine grid, piece by piece: the rows at the samples.

    The states ride along as extra outputs (``C`` stacked on the identity),
    so each piece starts from the state where the last ended.
    """
    n, q = a.shape[0], c.shape[0]
    c_aug = np.vstack([c, np.eye(n)])
    d_aug = np.vstack([d, np.zeros((n, d.shape[1]))])
    x = np.zeros(n) if x0 is None else np.asarray(x0, float)
    kept = []
    for lo, hi in _pieces(u.shape[0], stride):
        y = simulate(a, b, c_aug, d_aug, u[lo:hi + 1], dt, x)
        kept.append(_kept(y[:, :q], lo, hi, u.shape[0], stride))
        x = y[-1, q:].copy()  # not a view, which would keep the piece alive
    return np.concatenate(kept)


def strided_sensitivities(a, b, c, d, derivs, u, dt, x0, n_x0, stride):
    """:func:`~unsteady_ss.lti.simulate_with_sensitivities` piece by piece: the rows at the samples.

    The states and the state sensitivities ride along as extra outputs.
    A piece's sensitivities start from rest; the state sensitivities ``X``
    reached at its start (``n x P``, and ``dx/dx0`` for the estimated
    initial states) add ``sum_k X[k, i] dy/dx(start)_k``, the responses to
    each start state, which the piece computes for all ``n`` states.
    """
    n, q, p_model = a.shape[0], c.shape[0], len(derivs)
    c_aug = np.vstack([c, np.eye(n)])
    d_aug = np.vstack([d, np.zeros((n, d.shape[1]))])
    derivs = [(da, db, np.vstack([dc, np.zeros((n, n))]), np.vstack([dd, np.zeros((n, dd.shape[1]))]))
              for da, db, dc, dd in derivs]
    x = np.zeros(n) if x0 is None else np.asarray(x0, float)
    # state sensitivities at the piece's start: model parameters from rest, initial states e_i
    reached = np.hstack([np.zeros((n, p_model)), np.eye(n)[:, :n_x0]])
    outs, sens = [], []
    for lo, hi in _pieces(u.shape[0], stride):
        y, s, x, reached = _sensitivity_piece(a, b, c_aug, d_aug, derivs, u, dt, x, reached,
                                              (lo, hi), stride)
        outs.append(y[:, :q])
        sens.append(s[:, :q])
    sens = np.concatenate(sens)
    return np.concatenate(outs), [sens[:, :, i] for i in range(sens.shape[2])]


def _sensitivity_piece(a, b, c, d, derivs, u, dt, x, reached, piece, stride):
    """One piece of :func:`strided_sensitivities`: its rows at the samples, outputs and
    sensitivities ``(rows, q + n, P)``, and the state and state sensitivities at its end.

    The piece's whole grid is freed on return.
    """
    lo, hi = piece
    n, p_model = a.shape[0], len(derivs)
    y, s = simulate_with_sensitivities_trusted(a, b, c, d, derivs, u[lo:hi + 1], dt, x, n)
    # the rows kept and the last one, (rows, q + n, p_model + n): combined there only
    kept = np.stack([_kept(column, lo, hi, u.shape[0], stride) for column in s], axis=2)
    end = np.stack([column[-1] for column in s], axis=1)

    def combined(part):  # plus the responses to the start state's sensitivities
        total = part[..., p_model:] @ reached
        total[..., :p_model] += part[..., :p_model]
        return total

    q = c.shape[0] - n
    return _kept(y, lo, hi, u.shape[0], stride), combined(kept), y[-1, q:].copy(), \
        combined(end)[q:]


class ModelRefused(Exception):
    """The builder refused a trial vector, or the trial model's response overflowed."""


def model_matrices(model):
    """``(A, B, C, D)`` of a state-space model as float arrays."""
    return (np.asarray(model.A, float), np.asarray(model.B, float), np.asarray(model.C, float),
            np.asarray(model.D, float))


def check_model(model, reference=None, kind="StateSpace"):
    """Raise unless `model` keeps the builder contract (`kind`: "NonlinearIOSystem" for one).

    Parameters
    ----------
    model : object
        What the builder returned.
    reference : control.StateSpace, optional
        The first model: `model` must have its inputs, outputs and states,
        in the same order.

    Raises
    ------
    TypeError
        If `model` is not a state-space model.
    ValueError
        If it is not continuous-time, runs in half-chord time (the data are
        in seconds; :func:`unsteady_ss.time_base_of`), names a signal twice
        (inputs, outputs and states are found by name), or differs from
        `reference` (signals, their order, or the states' names).
    """
    if not hasattr(model, "output_labels") or not hasattr(model, "A" if kind == "StateSpace"
                                                             else "updfcn"):
        raise TypeError(f"builder must return a control.{kind}")
    if not model.isctime():  # dt None: a static gain, as python-control makes it
        raise ValueError("builder must return a continuous-time model (time in seconds); "
                         f"got dt = {model.dt!r}")
    require_seconds(model, "the builder's model")
    for what, size in (("input", model.ninputs), ("output", model.noutputs),
                       ("state", model.nstates)):
        labels = list(getattr(model, f"{what}_labels"))
        if len(labels) != size or len(set(labels)) != size:  # python-control merges repeats
            raise ValueError(f"builder must return a model that names each of its {what}s "
                             f"once; got {size} {what}s named {labels}")
        first = None if reference is None else list(getattr(reference, f"{what}_labels"))
        if first is not None and labels != first:
            raise ValueError(f"builder must return models with the same {what}s in the same "
                             "order (the data's signals, initial states and state-equation "
                             f"constants go by them); got {labels} after {first}")


def stated_derivatives(derivs, shapes):
    """A builder's stated ``(dA, dB, dC, dD)`` as float arrays, refused unless of `shapes`
    (the output-error and the frequency-domain evaluators')."""
    mats = [np.asarray(m, dtype=float) for m in derivs]
    if [m.shape for m in mats] != list(shapes):
        raise ValueError("builder.matrix_derivatives(params) must return (sys, (dA, dB, dC, dD)) "
                         "with shapes (parameters,) + those of sys.A, B, C, D; got "
                         f"{[m.shape for m in mats]}")
    return mats


def used_outputs(model, manoeuvres, outputs=None):
    """The outputs in the likelihood, checked against the data and the model.

    Parameters
    ----------
    model : control.StateSpace
        The first model.
    manoeuvres : list of FlightData
        The data.
    outputs : list of str, optional
        The outputs asked for, distinct names (checked by the caller);
        default: every output measured in the first manoeuvre (a model
        output that only a later manoeuvre measures is then refused, as it
        would be left out).

    Returns
    -------
    list of str

    Raises
    ------
    ValueError
        For a model input the data lack, an input of the data the model
        does not take (unless it is 0 throughout: a control held at trim),
        or an output the data or the model lack.
    """
    use = list(manoeuvres[0].outputs) if outputs is None else list(outputs)
    for j, m in enumerate(manoeuvres):
        missing_in = [k for k in model.input_labels if k not in m.inputs]
        if missing_in:
            raise ValueError(f"data lack the model inputs {missing_in} (data[{j}])")
        extra_in = [k for k in m.inputs if k not in model.input_labels
                    and np.any(m.inputs[k] != 0.0)]  # one held at 0 (at trim) drives nothing
        if extra_in:  # an input that drives the aircraft but not the model biases the fit
            raise ValueError(f"data[{j}] has the inputs {extra_in}, which the model does not "
                             f"take (its inputs are {list(model.input_labels)}); drop them from "
                             "the data or add them to the model")
        missing_out = [k for k in use if k not in m.outputs]
        if missing_out:
            raise ValueError(f"data lack the outputs {missing_out} (data[{j}])")
        unused = [k for k in m.outputs if outputs is None and k not in use
                  and k in model.output_labels]
        if unused:
            raise ValueError(f"data[{j}] measures the model outputs {unused}, which data[0] "
                             f"does not: by default only data[0]'s outputs {use} are used; "
                             "name the outputs to use (outputs=...)")
    as_names(use, "outputs" if outputs is not None else "data[0]'s outputs (the default outputs)",
             choices=tuple(model.output_labels), nonempty=True)
    return use


def _agree(guess, mats, rtol, atol):
    """Whether predicted matrices match built ones (atol relative to each matrix's scale).

    The test of ``np.allclose``, ``|g - m| <= atol + rtol |m|``, on finite
    matrices (a NaN fails it), without its generic handling of infinities.
    """
    for g, m in zip(guess, mats, strict=True):
        size = np.abs(m)
        if not np.all(np.abs(g - m) <= atol * max(size.max(initial=0.0), 1.0) + rtol * size):
            return False
    return True


def _outputs(stride):
    """The outputs at the samples of a grid `stride` times finer: ``f(a, b, c, d, u, dt, x0)``."""
    if stride == 1:
        return simulate
    return lambda a, b, c, d, u, dt, x0: strided_simulation(a, b, c, d, u, dt, x0, stride)


def _with_sensitivities(stride):
    """The outputs and sensitivities at the samples of a grid `stride` times finer."""
    if stride == 1:  # arrays this evaluator made: the simulator need not check them
        return simulate_with_sensitivities_trusted
    return lambda *args: strided_sensitivities(*args, stride)


class EvaluatorBase:
    """What every evaluator of a builder keeps about its problem (the linear and nonlinear ones).

    Sets ``layout``, ``fd_step``, the counts ``simulations`` (0) and
    ``builds`` (1: the first model), ``measured`` (each manoeuvre's outputs
    in the order of ``layout.outputs``), and the builder, the first model,
    the rows of the measured outputs among its outputs, each manoeuvre's
    stride of input delays, the rows of the state-equation constants and
    the known initial states (None where not given).
    """

    def __init__(self, builder, layout, first_model, manoeuvres, fd_step, known_states):
        self.layout = layout
        self.fd_step = fd_step
        self.simulations = 0
        self.builds = 1
        self.measured = [np.column_stack([m.outputs[k] for k in layout.outputs])
                         for m in manoeuvres]
        self._builder = builder
        self._reference = first_model
        self._index = [list(first_model.output_labels).index(k) for k in layout.outputs]
        self._strides = [m.refinement for m in manoeuvres]
        states = list(first_model.state_labels)
        self._sb_rows = [states.index(k) for k in layout.state_biases]
        self._known = (list(known_states) if known_states is not None
                       else [None] * len(manoeuvres))

    def _called(self, function, theta, trial):
        """`function` (the builder or its ``matrix_derivatives``) at `theta`, counted as a
        build; a trial's refusal raised as :class:`ModelRefused`."""
        try:
            out = function(dict(zip(self.layout.names, theta, strict=True)))
        except BUILDER_REFUSALS as exc:
            if trial:
                raise ModelRefused(str(exc)) from exc
            raise
        self.builds += 1
        return out


class ModelEvaluator(EvaluatorBase):
    """Responses and output sensitivities of the model at parameter vectors.

    Parameters
    ----------
    builder : callable
        ``builder(params: dict) -> control.StateSpace``.
    layout : ParameterLayout
        The parameter vector.
    theta : ndarray
        The system parameters `first_model` was built at.
    first_model : control.StateSpace
        The model at `theta`, already checked (:func:`check_model`); it
        serves the first evaluation at `theta` instead of a new build.
    manoeuvres : list of FlightData
        The data (their inputs drive the model; their outputs are in
        :attr:`measured`).
    sensitivity : {"equations", "finite_difference"}
        How output sensitivities are computed.
    fd_step : float
        Relative step of the finite differences (of matrices or outputs).

    Attributes
    ----------
    measured : list of ndarray (N_j, n_out)
        Each manoeuvre's measured outputs, in the order of ``layout.outputs``.
    simulations, builds : int
        Simulations run and builder calls made (the first model counts one).
    affine : bool or None
        Whether the matrices are confirmed affine in the parameters (None:
        not yet tested).
    """

    def __init__(self, builder, layout, theta, first_model, manoeuvres, sensitivity, fd_step,
                 known_states=None, first_derivatives=None):
        super().__init__(builder, layout, first_model, manoeuvres, fd_step, known_states)
        self.sensitivity = sensitivity
        self.affine = None
        # the first model (and its stated derivatives, if asked with it) serve once at theta
        self._first = (np.array(theta, float), model_matrices(first_model), first_derivatives)
        # the inputs on each manoeuvre's simulation grid (finer by m.refinement for
        # input delays), and the constant 1 that drives the state-equation constants
        self._inputs = [self._model_inputs(m, first_model.input_labels, layout.n_sb)
                        for m in manoeuvres]
        self._dts = [m.dt / m.refinement for m in manoeuvres]
        self._base = None  # (theta0, matrices at theta0) of the affine form
        self._derivs = None  # forward-difference matrix derivatives at theta0
        self._constant = None  # per system parameter, its derivatives confirmed constant
        self._last = None  # (theta, matrices) of the last build at an evaluated vector
        self._stacks = None  # the affine form's derivatives stacked per matrix, once confirmed
        self._kept = (None, None)  # (derivatives, the simulator's form of them): reused when affine

    def responses(self, vector, *, trial=False):
        """Outputs and sensitivities of every manoeuvre at `vector`.

        Parameters
        ----------
        vector : ndarray, shape (layout.n_total,)
            The whole parameter vector.
        trial : bool
            A trial step: the builder's refusal of the parameters
            (:data:`BUILDER_REFUSALS`) or an overflow of the response raise
            :class:`ModelRefused` instead of propagating.

        Returns
        -------
        list of (ndarray (N, n_out), ndarray (N, n_out, n_total))
            Per manoeuvre, the outputs (biases included) and their
            sensitivities to the vector.
        """
        theta = self.layout.system(vector)
        equations = self.sensitivity == "equations"
        (a, b, c, d), own = self._evaluated(theta, trial, equations)
        c, d = c[self._index], d[self._index]
        derivs = self._restricted(own, (a, b, c, d)) if equations else []
        results = []
        for j, (u, dt) in enumerate(zip(self._inputs, self._dts, strict=True)):
            x0, bias = self.layout.unpack(vector, j)
            x0 = self._known[j] if x0 is None else x0
            mats = self._constant_column((a, b, c, d), self.layout.state_bias_values(vector, j))
            r = self._strides[j]  # the simulation grid r times finer than the samples
            if self.sensitivity == "equations":
                y, sens = self._simulated(trial, _with_sensitivities(r), *mats, derivs, u, dt,
                                          x0, self.layout.n_x0)
                self.simulations += 1
            else:
                y, sens = self._output_differences(theta, (a, b, c, d),
                                                   self.layout.state_bias_values(vector, j), u,
                                                   dt, x0, trial, _outputs(r))
            results.append((y + bias, self.layout.embed(j, sens, y.shape[0])))
        return results

    def outputs(self, vector):
        """The outputs of every manoeuvre at `vector` (biases added), without sensitivities.

        Each manoeuvre is simulated as :meth:`responses` simulates it (its
        delayed inputs on the finer grid, its known initial state or the
        estimated one, the state-equation constants as one more input).

        Parameters
        ----------
        vector : ndarray, shape (layout.n_total,)
            The whole parameter vector.

        Returns
        -------
        list of ndarray (N_j, n_out)
        """
        a, b, c, d = self._matrices(self.layout.system(vector), trial=False)
        c, d = c[self._index], d[self._index]
        results = []
        for j, (u, dt) in enumerate(zip(self._inputs, self._dts, strict=True)):
            x0, bias = self.layout.unpack(vector, j)
            x0 = self._known[j] if x0 is None else x0
            mats = self._constant_column((a, b, c, d), self.layout.state_bias_values(vector, j))
            results.append(_outputs(self._strides[j])(*mats, u, dt, x0) + bias)
            self.simulations += 1
        return results

    @staticmethod
    def _model_inputs(manoeuvre, labels, n_sb):
        """A manoeuvre's (delayed) inputs on its simulation grid, the constant 1 appended."""
        u = manoeuvre.model_inputs(labels)
        return np.column_stack([u, np.ones((u.shape[0], 1))]) if n_sb else u

    def _constant_column(self, mats, values=None):
        """``(A, B, C, D)`` with the column of the constant input (``b``, or 0) when estimated.

        `values` are the state-equation constants (order of
        ``layout.state_biases``); None gives a zero column (a derivative).
        """
        if not self.layout.n_sb:
            return mats
        a, b, c, d = mats
        column = np.zeros((b.shape[0], 1))
        if values is not None:
            column[self._sb_rows, 0] = values  # x' = A x + B u + b
        return a, np.hstack([b, column]), c, np.hstack([d, np.zeros((d.shape[0], 1))])

    def _state_bias_derivative(self, a, b, c, d, i):
        """The matrix derivatives for the i-th state-equation constant: ``B_b = e_i`` (last column)."""
        da, db, dc, dd = self._constant_column((np.zeros_like(a), np.zeros_like(b),
                                                np.zeros_like(c), np.zeros_like(d)))
        db[self._sb_rows[i], -1] = 1.0
        return da, db, dc, dd

    def matrices(self, vector, *, trial=False, derivatives=False):
        """The model's matrices at `vector` (every output), and their derivatives if asked.

        For an estimator that runs its own recursion on the matrices (the
        filter-error method; it may give no manoeuvres): the builder
        contract, the affine shortcut and :meth:`confirm_final` hold as for
        :meth:`responses`.

        Parameters
        ----------
        vector : ndarray, shape (layout.n_total,)
            The whole parameter vector.
        trial : bool
            A trial step: the builder's refusal raises :class:`ModelRefused`.
        derivatives : bool
            Also return the forward-difference derivatives.

        Returns
        -------
        tuple of ndarray, or (tuple of ndarray, list of tuple of ndarray)
            ``(A, B, C, D)``; with `derivatives` also ``(dA, dB, dC, dD)``
            per system parameter.
        """
        mats, derivs = self._evaluated(self.layout.system(vector), trial, derivatives)
        return (mats, derivs) if derivatives else mats

    def confirm_final(self, vector):
        """Build the final estimate for real once the affine shortcut was in use.

        The shortcut never called the builder after its confirmation: this
        build lets the builder's own checks apply and confirms the affine
        form once more.

        Returns
        -------
        str or None
            Why the estimate fails (the builder refuses it, or the model is
            not affine after all), or None.
        """
        if not self.affine:
            return None if self._constant is None else self._confirm_constant(vector)
        theta = self.layout.system(vector)
        try:
            final = self._build(theta, trial=True)
        except ModelRefused as exc:
            return f"the builder refuses the final estimate: {exc}"
        if not _agree(self._predicted(theta), final, FINAL_AFFINE_RTOL, FINAL_AFFINE_ATOL):
            return ("the model is not affine in the parameters after all; rerun with "
                    "sensitivity='finite_difference'")
        return None

    def _confirm_constant(self, vector):
        """Confirm the constant derivatives of a partly affine model at the final estimate.

        One build with the confirmed parameters back at their starting
        values (the others kept) must match the final model plus the
        constant derivatives times that move.
        """
        theta, start = self.layout.system(vector), self._base[0]
        moved = np.where(self._constant, start, theta)
        if np.array_equal(moved, theta):
            return None
        try:
            final = (self._last[1] if np.array_equal(self._last[0], theta)
                     else self._build(theta, trial=True))
            shifted = self._build(moved, trial=True)
        except ModelRefused as exc:
            return f"the builder refuses the final estimate or its check of the affine form: {exc}"
        delta = moved - theta
        guess = tuple(m + sum(dm[k] * delta[i] for i, dm in enumerate(self._derivs)
                              if self._constant[i]) for k, m in enumerate(final))
        if not _agree(guess, shifted, FINAL_AFFINE_RTOL, FINAL_AFFINE_ATOL):
            names = [k for k, c in zip(self.layout.names, self._constant, strict=True) if c]
            return (f"the model is not affine in {names} after all; rerun with "
                    "sensitivity='finite_difference'")
        return None

    def _step(self, value):
        """The finite-difference step for a parameter of this value."""
        return self.fd_step * max(abs(value), 1.0)

    def _build(self, theta, trial):
        """The builder's matrices at `theta`, the contract checked."""
        if self._first is not None and np.array_equal(theta, self._first[0]):
            mats = self._first[1]
            self._first = None  # the first model, built to check the signals, serves once
            return mats
        model = self._called(self._builder, theta, trial)
        check_model(model, self._reference)
        return model_matrices(model)

    def _predicted(self, theta):
        """The matrices at `theta` from the affine form."""
        th0, mats0 = self._base
        if self._stacks is None:  # the derivatives of each matrix as one (p, ...) array
            self._stacks = [np.stack([dm[k] for dm in self._derivs]) for k in range(4)]
        delta = theta - th0
        return tuple(m0 + np.tensordot(delta, stack, axes=1)
                     for m0, stack in zip(mats0, self._stacks, strict=True))

    def _evaluated(self, theta, trial, derivatives):
        """The matrices at `theta` and, if asked, their derivatives (else None).

        A builder that states its derivatives gives both in one call, except
        while the affine form waits for its confirming build (a build alone:
        once confirmed, the derivatives are the start's).
        """
        if self.affine:
            return self._predicted(theta), self._derivs if derivatives else None
        pending = self._derivs is not None and self.affine is None
        stated = self._stated(theta, trial) if derivatives and not pending else None
        mats = self._matrices(theta, trial, None if stated is None else stated[0])
        if not derivatives:
            return mats, None
        return mats, self._derivatives(theta, mats, trial, None if stated is None else stated[1])

    def _restricted(self, derivs, mats):
        """The derivatives as the simulator takes them: the outputs used, the constant input's
        column, the state-equation constants' own (the same list object kept once affine)."""
        if derivs is not self._kept[0]:
            a, b, c, d = mats
            own = [self._constant_column((da, db, dc[self._index], dd[self._index]))
                   for da, db, dc, dd in derivs]
            own += [self._state_bias_derivative(a, b, c, d, i) for i in range(self.layout.n_sb)]
            self._kept = (derivs, own)
        return self._kept[1]

    def _matrices(self, theta, trial, built=None):
        """The model's matrices at `theta`, built (`built`: those the builder's stated
        derivatives came with); once the affine form is confirmed its callers predict them."""
        mats = self._build(theta, trial) if built is None else built
        self._last = (theta.copy(), mats)
        if self._derivs is not None and self.affine is None \
                and not np.allclose(theta, self._base[0]):
            self.affine = _agree(self._predicted(theta), mats, AFFINE_RTOL, AFFINE_ATOL)
        return mats

    def _derivatives(self, theta, mats, trial, stated=None):
        """Derivatives of the matrices, per system parameter.

        The builder's own where it states them (`stated`, else asked of
        :meth:`_stated`), else forward differences of builds. A parameter
        whose derivatives are confirmed constant (:meth:`_classify`) keeps
        those of the start, without a build.
        """
        if self.affine:
            return self._derivs
        if stated is None:  # the builder's own, if it states them
            stated = (self._stated(theta, trial) or (None, None))[1]
        derivs = []
        for i in range(theta.size if stated is None else 0):
            if self._constant is not None and self._constant[i]:
                derivs.append(self._derivs[i])
                continue
            h = self._step(theta[i])
            shifted = theta.copy()
            shifted[i] += h
            shifted_mats = self._build(shifted, trial)
            derivs.append(tuple((m2 - m) / h for m2, m in zip(shifted_mats, mats, strict=True)))
        derivs = derivs if stated is None else stated
        if self.affine is None:
            self._base, self._derivs = (theta.copy(), mats), derivs
        elif self._constant is None:
            self._classify(theta, derivs)
        return derivs

    def _stated(self, theta, trial):
        """The matrices and the builder's derivatives at `theta` (its ``matrix_derivatives``),
        or None without it.

        One builder call, counted as a build (none at the first model's
        vector if they came with it); the model it returns is checked as a
        build's is. ``(A, B, C, D)`` and per system parameter ``(dA, dB, dC, dD)``.
        """
        method = getattr(self._builder, "matrix_derivatives", None)
        if not callable(method):
            return None
        first = self._first
        if first is not None and first[2] is not None and np.array_equal(theta, first[0]):
            self._first = None  # asked with the first model: serves once
            mats, stated = first[1], first[2]
        else:
            model, stated = self._called(method, theta, trial)
            check_model(model, self._reference)
            mats = model_matrices(model)
        stated = stated_derivatives(stated, [(theta.size,) + m.shape for m in mats])
        return mats, [tuple(m[i] for m in stated) for i in range(theta.size)]

    def _classify(self, theta, derivs):
        """Mark the parameters whose derivative matrices at `theta` are those of the start.

        Only once every system parameter has moved by :data:`AFFINE_MIN_MOVE`
        from the start (else at a later point): a derivative's dependence on
        a parameter that has not moved would not show.
        """
        start = self._base[0]
        if np.any(np.abs(theta - start) < AFFINE_MIN_MOVE * np.maximum(np.abs(start), 1.0)):
            return
        self._constant = np.array([_agree(new, old, AFFINE_RTOL, AFFINE_ATOL)
                                   for new, old in zip(derivs, self._derivs, strict=True)])

    def _simulated(self, trial, function, *args):
        """Run the simulator; for a trial, its overflow raises ModelRefused.

        An unstable trial model is an expected event of the search, so the
        floating-point warnings of its overflowing arithmetic are silenced:
        the simulator's own check of the result reports the overflow.
        """
        if not trial:
            return function(*args)
        try:
            with np.errstate(over="ignore", invalid="ignore"):
                return function(*args)
        except SIMULATION_OVERFLOWS as exc:
            raise ModelRefused(str(exc)) from exc

    def _output_differences(self, theta, plain, values, u, dt, x0, trial, simulate):
        """Outputs and their central-difference sensitivities for one manoeuvre.

        The sensitivities to the state-equation constants are exact: the
        response to the constant input through ``e_i`` from rest.
        `simulate` is the simulator of the manoeuvre's grid (:func:`_outputs`).
        """
        a, b, c, d = self._constant_column(plain, values)
        y = self._simulated(trial, simulate, a, b, c, d, u, dt, x0)
        self.simulations += 1
        sens = []
        for i in range(theta.size):
            h = self._step(theta[i])
            plus, minus = theta.copy(), theta.copy()
            plus[i] += h
            minus[i] -= h
            ya = self._simulated(trial, simulate, *self._constant_column(
                self._selected(plus, trial), values), u, dt, x0)
            yb = self._simulated(trial, simulate, *self._constant_column(
                self._selected(minus, trial), values), u, dt, x0)
            self.simulations += 2
            sens.append((ya - yb) / (2 * h))
        for i in range(self.layout.n_sb):
            _, db, _, dd = self._state_bias_derivative(*plain, i)
            sens.append(self._simulated(trial, simulate, a, db, c, dd, u, dt, None))
            self.simulations += 1
        for i in range(self.layout.n_x0):
            e = np.zeros(a.shape[0])
            e[i] = 1.0
            sens.append(self._simulated(trial, simulate, a, np.zeros_like(b), c, np.zeros_like(d),
                                        np.zeros_like(u), dt, e))
            self.simulations += 1
        return y, sens

    def _selected(self, theta, trial):
        """The matrices at `theta`, C and D restricted to the outputs used."""
        a, b, c, d = self._matrices(theta, trial)
        return a, b, c[self._index], d[self._index]
