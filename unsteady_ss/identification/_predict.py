"""Validation on other manoeuvres: the identified model's prediction and its fit statistics.

:func:`predict` simulates the model at an output-error estimate on
manoeuvres that were not used to estimate it, with the estimator's own
simulation (:meth:`~unsteady_ss.identification._evaluator.ModelEvaluator.outputs`),
and measures the fit of each output by Theil's inequality coefficient,
the coefficient of determination and the RMS error.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import control
import numpy as np

from .._optional import optional_module
from .._record import Record, not_written
from .._validation import as_instance
from ._estimator import as_manoeuvres, first_model
from ._evaluator import (
    SIMULATION_OVERFLOWS,
    ModelEvaluator,
    used_outputs,
)
from ._nonlinear import NonlinearEvaluator, is_nonlinear
from ._options import OutputErrorOptions
from ._parameters import ParameterLayout
from ._result import OutputErrorResult

__all__ = ["Prediction", "predict"]


class Prediction(Record):
    """The identified model's response on manoeuvres and its fit to each measured output.

    Attributes
    ----------
    outputs : tuple of str
        The outputs predicted (those of the estimate), in order.
    theil : tuple of mapping of str to float
        Per manoeuvre, Theil's inequality coefficient of each output,
        ``U = sqrt(mean e^2) / (sqrt(mean z^2) + sqrt(mean y^2))`` with ``e
        = z - y`` (``z`` measured, ``y`` predicted) [-]: 0 for a perfect
        prediction, 1 at worst; NaN when both are zero throughout.
    r_squared : tuple of mapping of str to float
        Per manoeuvre, ``R^2 = 1 - sum e^2 / sum (z - mean z)^2`` of each
        output [-]: 1 for a perfect prediction, negative when worse than the
        measured mean; NaN when the measured output is constant.
    rms_error : tuple of mapping of str to float
        Per manoeuvre, ``sqrt(mean e^2)`` of each output, in its units.
    responses : tuple of control.TimeResponseData
        Per manoeuvre, the predicted outputs at the sample times, with the
        recorded inputs that drive the model (not written to JSON).

    See Also
    --------
    predict : makes it.
    OutputErrorResult : the estimate it predicts with.

    Examples
    --------
    >>> from unsteady_ss import Prediction
    >>> p = Prediction(outputs=["q"], theil=[{"q": 0.1}], r_squared=[{"q": 0.95}],
    ...                rms_error=[{"q": 0.002}], responses=())
    >>> p.theil[0]["q"], float(p.to_pandas().loc[(0, "q"), "r_squared"])
    (0.1, 0.95)
    """

    outputs: tuple[str, ...]
    theil: tuple[dict[str, float], ...]
    r_squared: tuple[dict[str, float], ...]
    rms_error: tuple[dict[str, float], ...]
    responses: tuple = not_written()

    def to_pandas(self):
        """Return the statistics as a ``pandas.DataFrame`` (needs pandas, the "pandas" extra).

        Returns
        -------
        pandas.DataFrame
            Indexed by ``(manoeuvre, output)``, columns ``theil``,
            ``r_squared`` and ``rms_error``.

        Raises
        ------
        ImportError
            If pandas is not installed.

        See Also
        --------
        predict : makes the prediction.

        Examples
        --------
        >>> from unsteady_ss import Prediction
        >>> p = Prediction(outputs=["q"], theil=[{"q": 0.0}], r_squared=[{"q": 1.0}],
        ...                rms_error=[{"q": 0.0}], responses=())
        >>> p.to_pandas().columns.tolist()
        ['theil', 'r_squared', 'rms_error']
        """
        pandas = optional_module("pandas")
        index = [(j, k) for j in range(len(self.theil)) for k in self.outputs]
        return pandas.DataFrame(
            {"theil": [self.theil[j][k] for j, k in index],
             "r_squared": [self.r_squared[j][k] for j, k in index],
             "rms_error": [self.rms_error[j][k] for j, k in index]},
            index=pandas.MultiIndex.from_tuples(index, names=["manoeuvre", "output"]))


def predict(result, builder, data):
    """Predict manoeuvres with an identified model and measure the fit of each output.

    Parameters
    ----------
    result : OutputErrorResult
        The estimate (:func:`output_error`); the model is built at its
        system parameters.
    builder : callable
        ``builder(params: dict) -> control.StateSpace``, the builder the
        estimate was made with (it must have the estimate's outputs).
    data : FlightData or sequence of FlightData
        The manoeuvres to predict; each must have the model's inputs and
        measure the estimate's outputs.

    Returns
    -------
    Prediction
        Per manoeuvre, the response (``control.TimeResponseData``) and per
        output Theil's U, R^2 and the RMS error.

    Raises
    ------
    TypeError
        If `result` is not an OutputErrorResult, `builder` not callable,
        `data` not FlightData, or the builder's model not a state-space model.
    ValueError
        If the builder refuses ``result.params``, its model lacks an output
        of the estimate or a state of its state-equation constants, a
        manoeuvre (``data[j]``) lacks a model input or an output, or the
        response overflows.

    Notes
    -----
    Each manoeuvre is simulated as :func:`output_error` simulates it: its
    own known input delays (``FlightData.input_delays``) and its own known
    initial state (``FlightData.initial_state``; at rest when not given).
    Of the estimate's nuisance parameters only those of the model apply to
    a new manoeuvre: state-equation constants shared by all manoeuvres
    (``Nuisance(state_bias=True)``) are added. Those of one manoeuvre of
    the estimate are not: its initial states (``result.initial_states``),
    its output biases (``result.biases``) and per-manoeuvre state-equation
    constants (``state_bias="per_manoeuvre"``) describe that record only,
    and predict uses none of them (give a new manoeuvre's initial state in
    its FlightData; remove a sensor's offset from its outputs).

    See Also
    --------
    output_error : the estimate.
    Prediction : what is returned.

    Examples
    --------
    >>> import control
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> def builder(p):
    ...     return control.ss([[-2.0]], [[2.0]], [[p["k"]]], [[0.0]],
    ...                       inputs=["u"], outputs=["y"], states=["x"])
    >>> t = np.arange(200) * 0.05
    >>> def flight(u):  # the aircraft: k = 1.5, noise-free
    ...     y = control.forced_response(builder({"k": 1.5}), t, u).outputs
    ...     return us.FlightData(t, {"u": u}, {"y": y})
    >>> fit = us.output_error(builder, {"k": 1.0}, flight(np.sign(np.sin(t))))
    >>> check = us.predict(fit, builder, flight(np.where(t < 2.0, 1.0, 0.0)))  # another input
    >>> round(fit.params["k"], 6), check.theil[0]["y"] < 1e-6, round(check.r_squared[0]["y"], 6)
    (1.5, True, 1.0)
    """
    as_instance(result, "result", OutputErrorResult, "an OutputErrorResult (from output_error)")
    as_instance(builder, "builder", Callable, "callable")
    manoeuvres = as_manoeuvres(data, distinct=False)
    outputs = list(result.noise_cov)
    layout, vector, model = _model(result, builder, outputs, len(manoeuvres))
    use = used_outputs(model, manoeuvres, outputs)
    known = []
    for j, m in enumerate(manoeuvres):
        try:
            known.append(m.initial_state_vector(model.state_labels))
        except ValueError as exc:
            raise ValueError(f"data[{j}]: {exc}") from exc
    options = OutputErrorOptions()
    evaluator = (NonlinearEvaluator if is_nonlinear(model) else ModelEvaluator)(
        builder, layout, layout.system(vector), model, manoeuvres, options.sensitivity,
        options.fd_step, known)
    try:
        predicted = evaluator.outputs(vector)
    except SIMULATION_OVERFLOWS as exc:
        raise ValueError(f"result.params: the model's response to data overflows ({exc})"
                         ) from exc
    statistics = [_statistics(y, evaluator.measured[j], use)
                  for j, y in enumerate(predicted)]
    responses = tuple(control.TimeResponseData(
        m.time, y.T, inputs=np.array([m.inputs[k] for k in model.input_labels]),
        output_labels=use, input_labels=list(model.input_labels))
        for m, y in zip(manoeuvres, predicted, strict=True))
    return Prediction(outputs=use, theil=[s[0] for s in statistics],
                      r_squared=[s[1] for s in statistics],
                      rms_error=[s[2] for s in statistics], responses=responses)


def _model(result, builder, outputs, n_manoeuvres):
    """The layout, the vector and the checked model of the estimate's model parameters."""
    shared = result.state_biases if isinstance(result.state_biases, Mapping) else {}
    per_manoeuvre = result.state_biases if isinstance(result.state_biases, tuple) else ()
    constants = {f"state_bias[{s}]" for s in shared} | {
        f"state_bias[{s}] of manoeuvre {j}" for j, m in enumerate(per_manoeuvre) for s in m}
    names = [k for k in result.names if k not in constants]
    theta = np.array([result.params[k] for k in names], float)
    model = first_model(builder, names, theta.tolist(), "result.params", "the estimate",
                        ": the builder of another estimate?", kind="either")
    missing = [k for k in outputs if k not in model.output_labels]
    if missing:
        raise ValueError(f"builder must return a model with the estimate's outputs; it lacks "
                         f"{missing} (its outputs are {list(model.output_labels)})")
    lacking = [s for s in shared if s not in model.state_labels]
    if lacking:
        raise ValueError(f"builder must return a model with the states of the estimate's "
                         f"state-equation constants (result.state_biases); it lacks {lacking}")
    layout = ParameterLayout(names, outputs, n_manoeuvres, state_biases=list(shared))
    return layout, np.concatenate([theta, list(shared.values())]), model


def _statistics(predicted, measured, outputs):
    """Theil's U, R^2 and the RMS error of each output: three ``{output: float}``."""
    error = measured - predicted
    rms_error = np.sqrt(np.mean(error ** 2, axis=0))
    scale = np.sqrt(np.mean(measured ** 2, axis=0)) + np.sqrt(np.mean(predicted ** 2, axis=0))
    spread = np.sum((measured - measured.mean(axis=0)) ** 2, axis=0)
    theil = np.divide(rms_error, scale, out=np.full(scale.shape, np.nan), where=scale > 0)
    explained = np.divide(np.sum(error ** 2, axis=0), spread, out=np.full(spread.shape, np.nan),
                          where=spread > 0)
    r_squared = np.where(spread > 0, 1.0 - explained, np.nan)
    return tuple(dict(zip(outputs, v.tolist(), strict=True)) for v in (theil, r_squared,
                                                                         rms_error))
