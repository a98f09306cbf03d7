"""D- and Ds-optimal choice of an input from a family (:func:`design_input`).

Each candidate input (one manoeuvre or several flown together) drives the
model at the nominal parameters; the output sensitivities of the
estimator (:class:`~unsteady_ss.identification._evaluator.ModelEvaluator`,
the sensitivity equations) give the output-error information matrix
``M = sum_k S_k^T R^-1 S_k`` [FI] (Klein and Morelli 2006, Ch. 6; ``R``
the diagonal of the measurement noise variances), whose inverse bounds
the covariance of the estimates (the Cramér-Rao bounds the estimator
reports for data of that input). The criteria (Klein and Morelli 2006,
Ch. 9; Atkinson and Donev 1992, Ch. 10 and 11):

* **D**: ``log det M`` [D], the volume of the confidence ellipsoid of all
  the parameters, the smaller the larger the criterion;
* **Ds**: ``log det (M_ss - M_sn M_nn^-1 M_ns)`` [DS] for the chosen
  parameters ``s`` (the others ``n`` nuisance), the Schur complement
  whose inverse is the covariance block of ``s``: the volume of their
  ellipsoid when all are estimated together.

The input of the largest criterion is chosen. A criterion is only
meaningful between inputs of equal cost: compare inputs of one amplitude
(or energy) and length, or the largest always wins. A singular ``M`` (a
parameter the input does not excite) gives ``-inf``.

References
----------
V. Klein and E. A. Morelli, "Aircraft System Identification", AIAA 2006,
Ch. 6 and 9.
A. C. Atkinson and A. N. Donev, "Optimum Experimental Designs", Oxford 1992.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

import numpy as np

from .._record import Matrix, Record
from .._validation import as_choice, as_finite_scalar, as_instance, as_names, as_positive_scalar
from ._estimator import as_manoeuvres, first_model
from ._evaluator import ModelEvaluator, used_outputs
from ._gauss_newton import normal_equations
from ._options import OutputErrorOptions
from ._parameters import ParameterLayout, checked_parameter_names
from ._statistics import covariance

__all__ = ["DESIGN_CRITERIA", "InputDesign", "design_input"]

#: The criteria of :func:`~unsteady_ss.design_input`.
DESIGN_CRITERIA = ("D", "Ds")


class InputDesign(Record):
    """The candidates of :func:`design_input`, their criteria and predicted bounds.

    Attributes
    ----------
    criterion : str
        ``"D"`` or ``"Ds"``.
    parameters : tuple of str
        The parameters of the criterion (all for D).
    names : tuple of str
        Every parameter, in the order of the matrices.
    values : dict of str -> float
        The criterion of each candidate (``-inf`` for a singular one).
    best : str
        The candidate of the largest criterion.
    standard_errors : dict of str -> dict of str -> float
        The Cramér-Rao bound ``sqrt((M^-1)_ii)`` of each parameter, per
        candidate (NaN where ``M`` is singular).
    information : dict of str -> ndarray
        ``M`` of each candidate (in the order of `names`).

    See Also
    --------
    design_input : makes it.

    Examples
    --------
    >>> import numpy as np
    >>> from unsteady_ss.identification import InputDesign
    >>> d = InputDesign("D", ("a",), ("a",), {"x": 1.0}, "x", {"x": {"a": 0.6}},
    ...                 {"x": np.eye(1) * 2.7})
    >>> InputDesign.from_dict(d.to_dict()) == d
    True
    """

    criterion: str
    parameters: tuple[str, ...]
    names: tuple[str, ...]
    values: dict[str, float]
    best: str
    standard_errors: dict[str, dict[str, float]]
    information: dict[str, Matrix]


def design_input(builder, params, candidates, noise_std, *, criterion="D", parameters=None):
    """Choose the input of a family that maximises the D or Ds criterion of the estimate.

    Parameters
    ----------
    builder : callable
        ``builder(params: dict) -> control.StateSpace``, as for
        :func:`~unsteady_ss.output_error`.
    params : mapping
        The nominal values ``{name: value}``; its keys are the parameters
        estimated.
    candidates : mapping of str -> FlightData or sequence of FlightData
        The family, by label: each candidate's manoeuvres (their inputs,
        input delays and initial states; their outputs are not used).
    noise_std : mapping of str -> float
        The measured outputs and their noise standard deviations (> 0).
    criterion : {"D", "Ds"}
        ``log det M`` of all the parameters, or the Ds criterion of
        `parameters` (module notes).
    parameters : sequence of str, optional
        The parameters of interest of Ds (some of `params`); not for D.

    Returns
    -------
    InputDesign

    Raises
    ------
    TypeError
        For arguments of the wrong type.
    ValueError
        For an empty family, non-positive noise, unknown parameters or
        outputs, `parameters` with D or without Ds.

    See Also
    --------
    multisine, multistep, frequency_sweep : the inputs of a family.
    output_error : the estimate whose bounds are predicted.

    Examples
    --------
    The gain and the pole of ``k / (s + a)``, from doublets of one
    amplitude and several unit times (the longer carry more energy: a
    fair family compares inputs of one cost):

    >>> import control, numpy as np
    >>> import unsteady_ss as us
    >>> def lag(p):
    ...     return control.ss([[-p["a"]]], [[p["k"]]], [[1.0]], [[0.0]],
    ...                       inputs="u", outputs="y", states="x")
    >>> t = np.arange(0.0, 10.0, 0.05)
    >>> family = {f"{w} s": us.FlightData(t, {"u": us.multistep(t, "doublet", w, 1.0)},
    ...                                   {"y": 0 * t}) for w in (0.2, 1.0, 4.0)}
    >>> design = us.design_input(lag, {"a": 1.0, "k": 2.0}, family, {"y": 0.01})
    >>> design.best, round(design.standard_errors[design.best]["a"], 4)
    ('4.0 s', 0.0012)
    """
    names = checked_parameter_names(builder, params, "params")
    theta = np.array([as_finite_scalar(params[k], f"params[{k!r}]") for k in names])
    as_instance(candidates, "candidates", Mapping, "a nonempty dict of label -> FlightData",
                nonempty=True)
    labels = list(as_names(candidates, "candidates (its keys, the labels)"))
    family = {k: as_manoeuvres(candidates[k], False, f"candidates[{k!r}]") for k in labels}
    as_instance(noise_std, "noise_std", Mapping, "a nonempty dict of output -> standard "
                "deviation", nonempty=True)
    outputs = list(as_names(noise_std, "noise_std (its keys, the outputs)"))
    variance = np.array([as_positive_scalar(noise_std[k], f"noise_std[{k!r}]") ** 2
                         for k in outputs])
    criterion = as_choice(criterion, "criterion", DESIGN_CRITERIA)
    if (criterion == "Ds") != (parameters is not None):
        raise ValueError("parameters must be given with criterion='Ds' (the parameters of "
                         "interest) and only then")
    chosen = names if parameters is None else list(as_names(
        parameters, "parameters", choices=tuple(names), nonempty=True))
    information = _information(builder, names, theta, family, outputs, variance)
    values = {k: _criterion(m, [names.index(p) for p in chosen]) for k, m in
              information.items()}
    bounds = {k: dict(zip(names, np.sqrt(np.diag(covariance(m).cov)).tolist()))
              for k, m in information.items()}
    best = max(labels, key=lambda k: values[k])
    return InputDesign(criterion, tuple(chosen), tuple(names), values, best, bounds,
                       information)


def _information(builder, names, theta, family, outputs, variance):
    """[FI] of every candidate: one evaluator over all the manoeuvres, summed per candidate."""
    first = first_model(builder, names, theta.tolist(), "params", "the nominal values",
                        kind="StateSpace")
    manoeuvres, owner = [], []
    for label, records in family.items():
        for m in records:  # the outputs replaced by the ones measured (their values unused)
            manoeuvres.append(dataclasses.replace(m, outputs={k: np.zeros(m.time.size)
                                                              for k in outputs}, trim=None,
                                                  trim_subtracted=None))
            owner.append(label)
    use = used_outputs(first, manoeuvres, outputs)
    layout = ParameterLayout(names, use, len(manoeuvres))
    known = [m.initial_state_vector(first.state_labels) for m in manoeuvres]
    options = OutputErrorOptions()
    evaluator = ModelEvaluator(builder, layout, theta, first, manoeuvres, options.sensitivity,
                               options.fd_step, known)
    responses = evaluator.responses(layout.pack(theta))
    information = {label: np.zeros((len(names), len(names))) for label in family}
    for label, (y, sens) in zip(owner, responses, strict=True):
        information[label] += normal_equations([np.zeros_like(y)], [sens], variance)[0]  # [FI]
    return information


def _criterion(info, chosen):
    """[D] (all chosen) or [DS]: log det of the Schur complement of the chosen block."""
    rest = [i for i in range(info.shape[0]) if i not in chosen]
    block = info[np.ix_(chosen, chosen)]
    if rest:
        try:
            block = block - info[np.ix_(chosen, rest)] @ np.linalg.solve(
                info[np.ix_(rest, rest)], info[np.ix_(rest, chosen)])  # [DS]
        except np.linalg.LinAlgError:
            return -np.inf
    sign, logdet = np.linalg.slogdet(block)  # [D]
    return float(logdet) if sign > 0 else -np.inf
