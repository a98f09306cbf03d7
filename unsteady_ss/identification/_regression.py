"""Equation-error regression: ordinary least squares and stepwise regression.

The regressions of Klein & Morelli, *Aircraft System Identification*, AIAA
2006, Ch. 5: a measured (or differentiated) response ``y`` is modelled as
``y = X theta + v`` over N samples with p regressors (the columns of X),
estimated by least squares. The statistics are theirs:

* the fit-error variance ``s^2 = v^T v / (N - p)`` and the covariance of
  the estimates ``s^2 (X^T X)^-1``, which holds for white
  residuals: residuals correlated in time (the smoothed derivatives of a
  regression start are) make it optimistic, and no colored-residual
  correction is applied;
* ``R^2 = 1 - v^T v / sum (y - mean y)^2``;
* the predicted sum of squares ``PRESS = sum (v_i / (1 - h_ii))^2``, the
  leave-one-out prediction error, from the leverages ``h_ii`` (the
  diagonal of ``X (X^T X)^-1 X^T``);
* the partial F of a regressor, ``(SSE_without - SSE_with) / s^2_with``,
  which decides in stepwise regression (Ch. 5) whether it enters
  (above ``F_in``) or leaves (below ``F_out``).

The matrix is refused when its columns are (numerically) linearly
dependent: the rank is that of ``X^T X`` scaled to unit diagonal (the
correlation form; a regressor in other units counts the same), and the
message names the regressors of each dependency.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from .._record import Matrix, Record
from .._validation import as_finite_scalar, as_float_array, as_names
from ._gauss_newton import unit_diagonal

__all__ = ["COLLINEAR_SHARE", "F_IN", "F_OUT", "RegressionFit", "StepwiseRegression",
           "StepwiseStep", "collinear_groups", "fit_columns", "least_squares",
           "stepwise_regression"]

#: The default partial F to enter and to leave a stepwise model: 4 is the
#: 95 % point of F(1, N - p) for the hundreds of samples of a manoeuvre
#: (3.84 as N grows): a regressor enters when it is significant at about
#: 5 %, the common choice for one regressor at a time; ``F_OUT <= F_IN``
#: keeps the steps from cycling.
F_IN = 4.0
#: The default partial F to leave a stepwise model (the same 4 as :data:`F_IN`).
F_OUT = 4.0

#: A regressor is named in a linear dependency when its weight in the null
#: vector (of unit length, in the unit-diagonal scaling) is above this share.
COLLINEAR_SHARE = 0.1


class RegressionFit(Record, format="unsteady_ss.RegressionFit/2"):
    """An ordinary least-squares fit ``y = X theta + v`` and its statistics.

    Attributes
    ----------
    names : tuple of str
        The regressors (columns of X), in order.
    params : dict of str to float
        ``{name: theta}``, the estimates (a start for
        :func:`~unsteady_ss.output_error` when the names are a builder's).
    standard_errors : dict of str to float
        ``sqrt(diag(s^2 (X^T X)^-1))``: the white-residual standard errors.
    covariance : Matrix
        ``s^2 (X^T X)^-1``, in the order of `names`.
    t_ratios : dict of str to float
        ``estimate / standard error`` (white; infinite for an exact fit).
    fit_error : float
        ``s``, the residual standard deviation, in the units of y.
    r_squared : float
        The coefficient of determination (NaN for a constant y).
    press : float
        The predicted sum of squares (leave-one-out), in the units of y
        squared.
    samples : int
        N.
    residuals : ndarray
        ``y - X theta``.

    See Also
    --------
    least_squares : makes it.
    stepwise_regression : chooses the regressors first.

    Examples
    --------
    >>> import numpy as np
    >>> from unsteady_ss import least_squares
    >>> x = np.linspace(0.0, 1.0, 5)
    >>> fit = least_squares(np.column_stack([np.ones(5), x]), 1.0 + 2.0 * x, names=["1", "x"])
    >>> round(fit.params["x"], 12), round(fit.r_squared, 12)
    (2.0, 1.0)
    """

    names: tuple[str, ...]
    params: dict[str, float]
    standard_errors: dict[str, float]
    covariance: Matrix
    t_ratios: dict[str, float]
    fit_error: float
    r_squared: float
    press: float
    samples: int
    residuals: np.ndarray


class StepwiseStep(Record):
    """One step of a stepwise regression.

    Attributes
    ----------
    action : str
        ``"start"`` (the regressors always in), ``"enter"`` or ``"remove"``.
    regressor : str
        The regressor that entered or left (``""`` at the start).
    partial_f : float
        Its partial F (NaN at the start).
    selected : tuple of str
        The regressors in the model after the step.
    r_squared : float
        R^2 after the step (0 for a model of no regressor).
    press : float
        PRESS after the step.
    fit_error : float
        ``s`` after the step.

    See Also
    --------
    stepwise_regression : records them in ``result.steps``.

    Examples
    --------
    >>> import numpy as np
    >>> from unsteady_ss import stepwise_regression
    >>> rng = np.random.default_rng(3)
    >>> X = rng.normal(size=(100, 2))
    >>> step = stepwise_regression(X, X[:, 1] + rng.normal(0.0, 0.1, 100), ["a", "b"]).steps[1]
    >>> step.action, step.regressor, step.selected, round(step.r_squared, 2)
    ('enter', 'b', ('b',), 0.99)
    """

    action: str
    regressor: str
    partial_f: float
    selected: tuple[str, ...]
    r_squared: float
    press: float
    fit_error: float


class StepwiseRegression(Record, format="unsteady_ss.StepwiseRegression/2"):
    """The model a stepwise regression chose, its fit and its steps.

    Attributes
    ----------
    selected : tuple of str
        The regressors chosen, in the order of the candidates.
    fit : RegressionFit
        The least-squares fit on `selected`.
    steps : tuple of StepwiseStep
        Every step, the start first.
    f_in, f_out : float
        The partial F thresholds used.

    See Also
    --------
    stepwise_regression : makes it.

    Examples
    --------
    >>> import numpy as np
    >>> from unsteady_ss import stepwise_regression
    >>> rng = np.random.default_rng(1)
    >>> X = rng.normal(size=(200, 3))
    >>> y = 2.0 * X[:, 0] + rng.normal(0.0, 0.1, 200)
    >>> stepwise_regression(X, y, ["a", "b", "c"]).selected
    ('a',)
    """

    selected: tuple[str, ...]
    fit: RegressionFit
    steps: tuple[StepwiseStep, ...]
    f_in: float
    f_out: float

    @property
    def params(self):
        """``{name: estimate}`` of the selected regressors (``fit.params``, read-only:
        ``dict(...)`` makes a copy to change)."""
        return self.fit.params


def _regression_arguments(X, y, names):
    """Checked ``(X, y, names)``: a finite (N, p) matrix, N > p, y of N, p distinct names."""
    y = as_float_array(y, "y", ndim=1)
    X = as_float_array(X, "X")
    if X.ndim == 1:
        X = X[:, None]
    if X.ndim != 2 or X.shape[0] != y.size:
        raise ValueError(f"X must be a matrix of one row per sample of y ({y.size}); "
                         f"got shape {X.shape}")
    if names is None:
        names = tuple(f"x{k}" for k in range(X.shape[1]))
    names = tuple(as_names(names, "names", nonempty=True))
    if len(names) != X.shape[1]:
        raise ValueError(f"names must name each of the {X.shape[1]} columns of X; "
                         f"got {len(names)} names")
    if X.shape[0] <= X.shape[1]:
        raise ValueError(f"X must have more rows (samples) than columns: got {X.shape[0]} "
                         f"samples for {X.shape[1]} regressors")
    return X, y, names


def collinear_groups(X, names):
    """The groups of regressors that are linearly dependent (an empty list if none).

    Each group is the names with a weight above :data:`COLLINEAR_SHARE` in a
    null vector of ``X^T X`` scaled to unit diagonal (numerically null: below
    the rank tolerance of ``numpy.linalg.matrix_rank``).
    """
    scaled, _ = unit_diagonal(X.T @ X)
    values, vectors = np.linalg.eigh(scaled)
    tol = max(values.max(), 1.0) * scaled.shape[0] * np.finfo(float).eps
    return [[names[i] for i in np.flatnonzero(np.abs(v) > COLLINEAR_SHARE)]
            for v in vectors[:, values <= tol].T]


def least_squares(X, y, names=None):
    """Fit ``y = X theta`` by least squares, with the statistics of equation-error regression.

    Parameters
    ----------
    X : array_like, shape (N, p)
        The regressors, one column each, finite; a column of ones for a
        bias. More samples than columns, and linearly independent columns.
    y : array_like, shape (N,)
        The response (e.g. a state derivative by :func:`smooth_derivative`).
    names : sequence of str, optional
        The regressors' names (default ``x0, x1, ...``).

    Returns
    -------
    RegressionFit
        Estimates, standard errors (``s^2 (X^T X)^-1`` with ``s^2`` the
        fit-error variance: white residuals assumed), t-ratios, R^2, the
        fit error ``s``, PRESS.

    Raises
    ------
    ValueError, TypeError
        For arrays that are not finite or do not match, names that do not
        match the columns, or linearly dependent columns (naming them).

    See Also
    --------
    stepwise_regression : choose the regressors by partial F.
    smooth_derivative : the derivatives a regression fits.
    scipy.linalg.lstsq : the solver.

    Examples
    --------
    >>> import numpy as np
    >>> from unsteady_ss import least_squares
    >>> rng = np.random.default_rng(0)
    >>> x = rng.normal(size=400)
    >>> fit = least_squares(np.column_stack([np.ones(400), x]),
    ...                     0.5 - 3.0 * x + rng.normal(0.0, 0.1, 400), names=["1", "x"])
    >>> round(fit.params["x"], 1), round(fit.fit_error, 2)
    (-3.0, 0.1)
    >>> least_squares(np.column_stack([x, 2.0 * x]), x, names=["a", "b"])
    Traceback (most recent call last):
    ...
    ValueError: X has linearly dependent columns: ['a', 'b'] (leave one of each group out)
    """
    X, y, names = _regression_arguments(X, y, names)
    groups = collinear_groups(X, names)
    if groups:
        raise ValueError(f"X has linearly dependent columns: "
                         f"{', '.join(map(str, groups))} (leave one of each group out)")
    return fit_columns(X, y, names)


def fit_columns(X, y, names):
    """:func:`least_squares` on checked, independent columns (the kernel)."""
    n, p = X.shape
    theta = scipy.linalg.lstsq(X, y)[0]
    residuals = y - X @ theta
    sse = float(residuals @ residuals)
    variance = sse / (n - p)
    q, r = np.linalg.qr(X)
    r_inv = scipy.linalg.solve_triangular(r, np.eye(p))
    xtx_inv = r_inv @ r_inv.T
    leverage = np.sum(q**2, axis=1)
    covariance = variance * xtx_inv
    se = np.sqrt(np.diag(covariance))
    spread = float(np.sum((y - y.mean()) ** 2))
    r2 = 1.0 - sse / spread if spread > 0.0 else float("nan")
    with np.errstate(divide="ignore", invalid="ignore"):
        press = float(np.sum((residuals / (1.0 - leverage)) ** 2))
        t = np.where(se > 0.0, theta / se, np.copysign(np.inf, theta))
    named = lambda values: {k: float(v) for k, v in zip(names, values, strict=True)}  # noqa: E731
    return RegressionFit(names, named(theta), named(se), covariance, named(t),
                         float(np.sqrt(variance)), r2, press, n, residuals)


def stepwise_regression(X, y, names, *, f_in=F_IN, f_out=F_OUT, always=()):
    """Choose regressors by forward-backward stepwise regression (partial F), then fit them.

    Starting from the regressors in `always`, each step first tries to
    remove the selected regressor of the smallest partial F, if it is below
    `f_out` (never one of `always`); else it adds the candidate of the
    largest partial F, if above `f_in`; it stops when neither applies
    (Klein & Morelli, *Aircraft System Identification*, Ch. 5). A
    candidate linearly dependent on the selected ones never enters.

    Parameters
    ----------
    X : array_like, shape (N, p)
        Candidate regressors, one column each (module notes of
        :func:`least_squares`).
    y : array_like, shape (N,)
        The response.
    names : sequence of str
        The candidates' names, one per column.
    f_in, f_out : float
        Partial F to enter and to leave (default :data:`F_IN`,
        :data:`F_OUT`), positive, ``f_out <= f_in`` (no cycling).
    always : sequence of str, optional
        Regressors kept in the model whatever their F (e.g. a bias column),
        among `names`, linearly independent.

    Returns
    -------
    StepwiseRegression
        ``selected``, the least-squares ``fit`` on them, every step
        (regressor, partial F, R^2, PRESS, s) and the thresholds.

    Raises
    ------
    ValueError, TypeError
        As :func:`least_squares`; for thresholds that are not positive or
        ``f_out > f_in``, or `always` names that are not candidates or are
        linearly dependent.

    See Also
    --------
    least_squares : the fit of a chosen set.

    Examples
    --------
    >>> import numpy as np
    >>> from unsteady_ss import stepwise_regression
    >>> rng = np.random.default_rng(2)
    >>> X = np.column_stack([np.ones(300), rng.normal(size=(300, 4))])
    >>> y = 1.0 + 0.5 * X[:, 2] - 2.0 * X[:, 4] + rng.normal(0.0, 0.2, 300)
    >>> result = stepwise_regression(X, y, ["1", "a", "b", "c", "d"], always=["1"])
    >>> result.selected, [s.regressor for s in result.steps]
    (('1', 'b', 'd'), ['', 'd', 'b'])
    >>> round(result.params["d"], 1)
    -2.0
    """
    X, y, names = _regression_arguments(X, y, names)
    f_in = as_finite_scalar(f_in, "f_in")
    f_out = as_finite_scalar(f_out, "f_out")
    if not 0.0 < f_out <= f_in:
        raise ValueError(f"f_in and f_out must be positive with f_out <= f_in (else the steps "
                         f"can cycle); got f_in={f_in!r}, f_out={f_out!r}")
    always = tuple(as_names(always, "always", choices=names))
    kept = [names.index(k) for k in always]
    if kept and collinear_groups(X[:, kept], always):
        raise ValueError(f"always names linearly dependent regressors: "
                         f"{collinear_groups(X[:, kept], always)}")
    selected, steps = _steps(X, y, names, f_in, f_out, kept)
    chosen = tuple(names[i] for i in sorted(selected))
    result = fit_columns(X[:, sorted(selected)], y, chosen) if selected else None
    if result is None:
        raise ValueError("no regressor entered the model (every partial F below f_in) and "
                         "always is empty: there is nothing to fit; lower f_in or name a "
                         "regressor in always")
    return StepwiseRegression(chosen, result, tuple(steps), f_in, f_out)


def _sse(X, y, columns):
    """The residual sum of squares of y on the columns (y's own for none)."""
    if not columns:
        return float(y @ y)
    residuals = y - X[:, columns] @ scipy.linalg.lstsq(X[:, columns], y)[0]
    return float(residuals @ residuals)


def _step_record(action, regressor, partial_f, X, y, names, columns):
    """A :class:`StepwiseStep` after the step (the model's R^2, PRESS and s)."""
    columns = sorted(columns)
    selected = tuple(names[i] for i in columns)
    if not columns:
        return StepwiseStep(action, regressor, partial_f, selected, 0.0, float(y @ y),
                            float(np.sqrt(y @ y / y.size)))
    result = fit_columns(X[:, columns], y, selected)
    return StepwiseStep(action, regressor, partial_f, selected,
                        result.r_squared, result.press, result.fit_error)


def _partial_f(sse_without, sse_with, n, p_with, floor):
    """``(SSE_without - SSE_with) / s^2_with`` with ``s^2_with = SSE_with / (n - p_with)``.

    An SSE at or below `floor` is an exact fit (rounding): a regressor that an exact fit
    needs has F infinite, one added to an exact fit F = 0 (it lowers nothing).
    """
    if sse_with <= floor:
        return float("inf") if sse_without > floor else 0.0
    return (sse_without - sse_with) / (sse_with / (n - p_with))


def _steps(X, y, names, f_in, f_out, kept):
    """The forward-backward steps: the selected column indices and the step records."""
    n, p = X.shape
    floor = (n * np.finfo(float).eps) ** 2 * float(y @ y)  # an SSE of rounding: an exact fit
    selected = list(kept)
    steps = [_step_record("start", "", float("nan"), X, y, names, selected)]
    for _ in range(4 * p + 4):  # F_OUT <= F_IN ends it sooner; a guard against rounding
        sse = _sse(X, y, selected)
        removable = [i for i in selected if i not in kept]
        if removable:
            f = {i: _partial_f(_sse(X, y, [j for j in selected if j != i]), sse, n,
                               len(selected), floor) for i in removable}
            worst = min(f, key=f.get)
            if f[worst] < f_out:
                selected.remove(worst)
                steps.append(_step_record("remove", names[worst], f[worst], X, y, names,
                                          selected))
                continue
        candidates = [i for i in range(p) if i not in selected and len(selected) + 1 < n
                      and not collinear_groups(X[:, selected + [i]], [names[j] for j in
                                                                      selected + [i]])]
        if not candidates:
            break
        f = {i: _partial_f(sse, _sse(X, y, selected + [i]), n, len(selected) + 1, floor)
             for i in candidates}
        best = max(f, key=f.get)
        if not f[best] > f_in:
            break
        selected.append(best)
        steps.append(_step_record("enter", names[best], f[best], X, y, names, selected))
    return selected, steps
