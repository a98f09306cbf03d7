"""Start values for output error from equation-error regression of the state equations.

A builder's model ``x' = A(theta) x + B(theta) u`` is regressed on measured
states: each state equation whose entries depend on the parameters is fitted
by least squares (:func:`least_squares`) with the measured, smoothed states
and inputs as regressors and the smoothed derivative of its state
(:func:`smooth_derivative`) as the response (Klein & Morelli, *Aircraft
System Identification*, AIAA 2006, Ch. 5, equation error). The entries that
do not depend on the parameters are held at the builder's values (moved to
the response side), as output error holds the parameters it does not
estimate; each equation has a bias per manoeuvre (trim offsets, sensor
biases).

The parameters are then found from the estimated entries without knowing
the model's formulas: the builder is evaluated at the start and at a small
step of each parameter, which gives ``dA/dtheta, dB/dtheta``; the entries
are matched in weighted least squares (each equation's estimates weighted by
the inverse of their covariance), by Gauss-Newton steps until the entries
the model predicts agree with its own (one step when A and B are affine in
the parameters, as aerodynamic derivatives are).

The filters are the same on both sides of each equation: a linear
Savitzky-Golay filter ``F`` gives ``(F x)' = A F x + B F u`` from ``x' = A x
+ B u``, so that smoothing biases nothing; the half window at each end of a
manoeuvre is left out (the filter's end polynomials are not the same filter).
"""

from __future__ import annotations

import warnings

import numpy as np
import scipy.linalg

from .._record import Record
from .._validation import as_choice, as_finite_scalar
from ._estimator import as_manoeuvres
from ._evaluator import BUILDER_REFUSALS, check_model, model_matrices
from ._parameters import checked_parameter_names
from ._regression import RegressionFit, collinear_groups, fit_columns
from ._smoothing import (SAVGOL_ORDER, SAVGOL_WINDOW, SMOOTHING_METHODS, checked_savgol_window,
                         smoothed)

__all__ = ["MAPPING_ITERATIONS", "MAPPING_RTOL", "PARAMETER_STEP", "RegressionStart",
           "regression_start"]

#: Relative step of each parameter (of ``max(|theta|, 1)``) for
#: ``dA/dtheta``: exact for affine entries whatever its size; 1e-4 keeps a
#: plausible value plausible and the rounding of the difference near 1e-12.
PARAMETER_STEP = 1e-4

#: The mapping stops when a Gauss-Newton step moves every parameter by less
#: than this share of ``max(|theta|, 1)`` (affine entries: after one step).
MAPPING_RTOL = 1e-9

#: Most Gauss-Newton steps of the mapping (entries far from affine).
MAPPING_ITERATIONS = 20

#: An entry depends on a parameter when its change is above this share of
#: the largest change the parameter makes (the rest is rounding).
DEPENDENCE_RTOL = 1e-9


class RegressionStart(Record, format="unsteady_ss.RegressionStart/2"):
    """Start values from equation-error regression, with the regressions behind them.

    Attributes
    ----------
    params : dict of str to float
        ``{name: value}`` of the builder's parameters: ``output_error``'s
        `initial`.
    standard_errors : dict of str to float
        Their standard errors from the regressions' (white residuals:
        optimistic for smoothed data; a guide, not a Cramer-Rao bound).
    equations : dict of str to RegressionFit
        Per regressed state equation (keyed by its state), the fit of its
        entries that depend on the parameters (regressors named by the
        states and inputs, biases ``"1"`` or ``"1[k]"`` per manoeuvre).
    coefficients : dict of (str, str) to float
        ``{(state, signal): entry}``: the regressed entries of A and B.
    model_coefficients : dict of (str, str) to float
        The same entries of the builder's model at ``params``.
    iterations : int
        Gauss-Newton steps of the mapping.

    See Also
    --------
    regression_start : makes it.
    unsteady_ss.output_error : takes ``params`` as its start.

    Examples
    --------
    >>> import numpy as np, control, unsteady_ss as us
    >>> def builder(p):                      # x' = -a x + b u
    ...     return control.ss([[-p["a"]]], [[p["b"]]], [[1.0]], [[0.0]],
    ...                       states=["x"], inputs=["u"], outputs=["x"])
    >>> t = np.arange(0.0, 5.0, 0.01)
    >>> u = us.multistep(t, "doublet", unit=0.5, amplitude=1.0, start=0.5)
    >>> x = control.forced_response(builder({"a": 2.0, "b": 3.0}), t, u).outputs
    >>> start = us.regression_start(builder, {"a": 1.0, "b": 1.0},
    ...                             us.FlightData(t, {"u": u}, {"x": x}))
    >>> {k: round(v, 2) for k, v in start.params.items()}, start.coefficients[("x", "x")] < 0
    ({'a': 2.0, 'b': 3.0}, True)
    """

    params: dict[str, float]
    standard_errors: dict[str, float]
    equations: dict[str, RegressionFit]
    coefficients: dict[tuple[str, str], float]
    model_coefficients: dict[tuple[str, str], float]
    iterations: int


def regression_start(builder, initial, data, *, method="savgol", window=SAVGOL_WINDOW,
                     order=SAVGOL_ORDER):
    """Return start values for output error from equation-error regression of the state equations.

    Parameters
    ----------
    builder : callable
        ``builder(params) -> control.StateSpace``, as for
        :func:`~unsteady_ss.output_error`; the states of the equations that
        depend on the parameters, and every state they involve, must be
        measured as outputs of the same name (e.g. a quasi-steady
        longitudinal model: ``u, alpha, q, theta``; lag states are not
        measured).
    initial : mapping
        ``{name: value}``: the parameters to start and the point at which
        the builder's dependence on them is taken (any plausible values:
        for entries affine in the parameters the result does not depend on
        them).
    data : FlightData or sequence of FlightData
        Uniformly sampled manoeuvres measuring those states, with the
        model's inputs.
    method : {"savgol", "fourier"}
        The smoother of :func:`smooth_derivative` (default ``"savgol"``,
        the one linear filter of both sides: module notes).
    window, order : int
        Its Savitzky-Golay window and order; also, the half window is left
        out at each end of a manoeuvre (both methods).

    Returns
    -------
    RegressionStart
        ``params`` (for ``output_error``), their standard errors, and the
        regressions.

    Raises
    ------
    ValueError, TypeError
        For a builder that refuses `initial` or does not depend on a
        parameter's state equations, states or inputs the data do not
        measure, too short a record, or parameters the regressed entries
        do not determine (naming them).

    Warns
    -----
    RuntimeWarning
        If the mapping to the regressed entries does not converge in
        :data:`MAPPING_ITERATIONS` steps (a start far from them): the start
        does not reproduce them.

    See Also
    --------
    unsteady_ss.output_error : the estimator it starts.
    unsteady_ss.least_squares : the regression of each equation.
    unsteady_ss.smooth_derivative : the state derivatives.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> from unsteady_ss import experiment
    >>> data = experiment.simulate_flight_data(aerodynamics="quasisteady", input_kind="3211",
    ...                                        duration=10.0)
    >>> builder = us.LongitudinalModel(us.navion(), "quasisteady").builder(
    ...     ["CLa_t", "Cmq", "Czde", "Cmde"])
    >>> guess = {"CLa_t": 1.0, "Cmq": -5.0, "Czde": -0.1, "Cmde": -0.5}
    >>> start = us.regression_start(builder, guess, data)
    >>> {k: round(v, 1) for k, v in start.params.items()}     # truth 3.88, -18.1, -0.51, -1.42
    {'CLa_t': 3.8, 'Cmq': -19.0, 'Czde': -0.5, 'Cmde': -1.4}
    >>> result = us.output_error(builder, start.params, data)
    >>> result.success, result.iterations                     # from `guess`: 7 iterations
    (True, 2)
    """
    names = checked_parameter_names(builder, initial)
    names = tuple(names)
    theta = np.array([as_finite_scalar(initial[k], k) for k in names])
    manoeuvres = as_manoeuvres(data)
    method = as_choice(method, "method", SMOOTHING_METHODS)
    order, window = checked_savgol_window(order, window)
    model = _built(builder, names, theta, "initial")
    jacobian = _jacobian(builder, names, theta, model)
    rows, dependent = _structure(model, names, jacobian)
    signals = _signals(model, rows, dependent, manoeuvres, window)
    equations = _regressions(model, rows, dependent, signals, manoeuvres, method, window, order)
    return _mapped(builder, names, theta, model, jacobian, rows, dependent, equations)


def _built(builder, names, theta, what):
    """``builder(dict(zip(names, theta)))`` checked; its refusal as a ValueError naming `what`."""
    try:
        model = builder(dict(zip(names, map(float, theta), strict=True)))
    except BUILDER_REFUSALS as exc:
        raise ValueError(f"builder refused {what} "
                         f"{dict(zip(names, map(float, theta), strict=True))}: {exc}") from exc
    check_model(model)
    return model


def _stacked(model):
    """``[A B]`` of a model."""
    a, b, _, _ = model_matrices(model)
    return np.hstack([a, b])


def _jacobian(builder, names, theta, model):
    """``d[A B]/dtheta_k`` by one-sided differences (the other side if the builder refuses)."""
    base = _stacked(model)
    slopes = []
    for k, name in enumerate(names):
        step = PARAMETER_STEP * max(abs(theta[k]), 1.0)
        for h in (step, -step):
            moved = theta.copy()
            moved[k] += h
            try:
                other = _built(builder, names, moved, "a step of")
            except ValueError:
                continue
            check_model(other, model)
            slopes.append((_stacked(other) - base) / h)
            break
        else:
            raise ValueError(f"builder refused {name} within {step:g} of {float(theta[k])!r} on "
                             "either side: its dependence cannot be taken there")
    return np.array(slopes)


def _structure(model, names, jacobian):
    """The states whose equations depend on the parameters, and the dependent entries."""
    scale = np.max(np.abs(jacobian.reshape(len(names), -1)), axis=1)
    silent = [k for k, s in zip(names, scale, strict=True) if not s > 0.0]
    if silent:
        raise ValueError(f"the state equations do not depend on {silent} (A and B the same "
                         "at a step of them): equation error cannot start them")
    dependent = np.any(np.abs(jacobian) > DEPENDENCE_RTOL * scale[:, None, None], axis=0)
    rows = [i for i in range(model.nstates) if dependent[i].any()]
    return rows, dependent


def _signals(model, rows, dependent, manoeuvres, window):
    """Check that the data measure every state the regressed equations involve."""
    a_b = _stacked(model)
    states, inputs = list(model.state_labels), list(model.input_labels)
    labels = states + inputs
    used = sorted({j for i in rows for j in np.flatnonzero(dependent[i] | (a_b[i] != 0.0))}
                  | set(rows))
    for k, m in enumerate(manoeuvres):
        where = "data" if len(manoeuvres) == 1 else f"data[{k}]"
        missing = [labels[j] for j in used if j < len(states) and labels[j] not in m.outputs]
        missing += [labels[j] for j in used if j >= len(states) and labels[j] not in m.inputs]
        if missing:
            raise ValueError(f"{where} must measure {missing} (states as outputs of the same "
                             f"name, inputs as inputs): the state equations of "
                             f"{[states[i] for i in rows]} involve them")
        if m.time.size < 2 * window + 4:
            raise ValueError(f"{where} has {m.time.size} samples: too few for a window of "
                             f"{window} (at least {2 * window + 4})")
    return used


def _regressions(model, rows, dependent, used, manoeuvres, method, window, order):
    """One least-squares fit per regressed state equation (its dependent entries and biases)."""
    a_b = _stacked(model)
    states, labels = list(model.state_labels), list(model.state_labels) + list(model.input_labels)
    edge = window // 2
    z, zdot, bias = [], [], []
    for k, m in enumerate(manoeuvres):
        inputs = m.model_inputs(list(model.input_labels))[::m.refinement]
        raw = {labels[j]: (m.outputs[labels[j]] if j < len(states)
                           else inputs[:, j - len(states)]) for j in used}
        smooth = {s: smoothed(m.time, np.asarray(v, float), method, window, order)
                  for s, v in raw.items()}
        keep = slice(edge, m.time.size - edge)
        z.append(np.column_stack([smooth[labels[j]].value[keep] if j in used
                                  else np.zeros(m.time.size - 2 * edge)
                                  for j in range(len(labels))]))
        zdot.append(np.column_stack([smooth[states[i]].derivative[keep] for i in rows]))
        column = np.zeros((m.time.size - 2 * edge, len(manoeuvres)))
        column[:, k] = 1.0
        bias.append(column)
    z, zdot, bias = np.vstack(z), np.vstack(zdot), np.vstack(bias)
    bias_names = ["1"] if len(manoeuvres) == 1 else [f"1[{k}]" for k in range(len(manoeuvres))]
    equations = {}
    for r, i in enumerate(rows):
        free = np.flatnonzero(dependent[i])
        fixed = np.flatnonzero(~dependent[i])
        y = zdot[:, r] - z[:, fixed] @ a_b[i, fixed]
        X = np.hstack([z[:, free], bias])
        regressors = [labels[j] for j in free] + bias_names
        groups = collinear_groups(X, regressors)
        if groups:
            raise ValueError(f"the data do not separate the regressors {groups} of the state "
                             f"equation of {states[i]!r} (linearly dependent): excite the "
                             "model more, or estimate fewer parameters")
        equations[states[i]] = fit_columns(X, y, regressors)
    return equations


def _whitening(rows, dependent, equations, states):
    """The inverse Cholesky factors of the regressed entries' covariances, as one block matrix."""
    blocks = []
    for i in rows:
        n_free = int(dependent[i].sum())
        cov = np.asarray(equations[states[i]].covariance)[:n_free, :n_free]
        blocks.append(scipy.linalg.solve_triangular(np.linalg.cholesky(cov), np.eye(n_free),
                                                    lower=True))
    return scipy.linalg.block_diag(*blocks)


def _mapped(builder, names, theta, model, jacobian, rows, dependent, equations):
    """The parameters whose entries match the regressed ones (weighted Gauss-Newton)."""
    states, labels = list(model.state_labels), list(model.state_labels) + list(model.input_labels)
    entries = [(i, j) for i in rows for j in np.flatnonzero(dependent[i])]
    estimated = np.array([equations[states[i]].params[labels[j]] for i, j in entries])
    whiten = _whitening(rows, dependent, equations, states)
    index = tuple(np.array(entries).T)
    for iteration in range(1, MAPPING_ITERATIONS + 1):
        slopes = whiten @ jacobian[(slice(None),) + index].T  # (entries, parameters)
        groups = collinear_groups(slopes, names)
        if groups:
            raise ValueError(f"the regressed entries do not determine the parameters {groups} "
                             "together (their effects on A and B are linearly dependent): "
                             "estimate fewer of them")
        residual = whiten @ (estimated - _stacked(model)[index])
        delta = scipy.linalg.lstsq(slopes, residual)[0]
        theta = theta + delta
        model = _built(builder, names, theta, "the regression's values")
        if np.all(np.abs(delta) <= MAPPING_RTOL * np.maximum(np.abs(theta), 1.0)):
            break
        jacobian = _jacobian(builder, names, theta, model)
    else:  # stacklevel 3: the user's call of regression_start
        warnings.warn(f"regression_start: the parameters' mapping to the regressed entries did "
                      f"not converge in {MAPPING_ITERATIONS} iterations (the last step "
                      f"{np.abs(delta).max():.3g}); the start does not reproduce them: start "
                      "the parameters nearer", RuntimeWarning, stacklevel=3)
    covariance = np.linalg.inv(slopes.T @ slopes)
    se = np.sqrt(np.diag(covariance))
    key = lambda i, j: (states[i], labels[j])  # noqa: E731
    return RegressionStart(
        dict(zip(names, map(float, theta), strict=True)),
        dict(zip(names, map(float, se), strict=True)), equations,
        {key(i, j): float(c) for (i, j), c in zip(entries, estimated, strict=True)},
        {key(i, j): float(_stacked(model)[i, j]) for i, j in entries}, iteration)
