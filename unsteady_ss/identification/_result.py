"""The result of the output-error estimator, and its JSON form.

:meth:`OutputErrorResult.to_dict` gives a JSON-ready dict (arrays as tagged
nested lists, non-finite floats as tagged strings, so that strict JSON
holds them; :mod:`~unsteady_ss.identification._json_ready`) from which
:meth:`OutputErrorResult.from_dict` rebuilds an equal
result, every field with its type (ndarray, dict, list, float, int, bool,
str, None); :meth:`~OutputErrorResult.save` and
:meth:`~OutputErrorResult.load` do the same through a file.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np

from .._optional import optional_module
from ._json_ready import check_format, from_json_ready, load_json, save_json, to_json_ready

__all__ = ["OutputErrorResult", "RESULT_FORMAT"]

#: Format tag of the saved JSON, checked on loading.
RESULT_FORMAT = "unsteady_ss.OutputErrorResult/1"

@dataclass(frozen=True, eq=False)  # __eq__ below; __hash__ = None stays
class OutputErrorResult:
    """Result of :func:`output_error`.

    Attributes
    ----------
    params : dict
        Estimates by name.
    std : dict
        Cramér-Rao standard deviations by name.
    std_corrected : dict or None
        Standard deviations with the colored-residual correction.
    corr : ndarray
        Correlation matrix of the estimates (order of `names`).
    cov : ndarray
        Their covariance ``M^-1``.
    names : list of str
        Parameter order.
    noise_cov : dict
        Estimated noise variance of each output.
    residuals : list of dict
        Per manoeuvre, ``{output: z - y}``.
    fitted : list of dict
        Per manoeuvre, ``{output: y(theta_hat)}``.
    initial_states : list of ndarray or None
        Estimated initial states per manoeuvre.
    biases : list of dict or None
        Estimated output biases per manoeuvre.
    cost_history : list of float
        Negative log-likelihood after each accepted iteration.
    iterations : int
        Gauss-Newton steps taken (``len(history) - 1``).
    simulations : int
        Model simulations used (an augmented sensitivity run counts one).
    success : bool
        Whether the estimate converged and passed the checks of the result.
    message : str
        Why the iteration stopped, or which check failed.
    extra : dict
        ``"signal_to_noise"`` (output -> fitted RMS over noise std),
        ``"outliers"`` (output -> samples beyond 6 std), ``"builds"`` (calls
        of the builder), ``"affine_model"`` (whether the matrices were
        confirmed affine in the parameters), ``"warnings"`` and
        ``"identifiability"`` (at the start: ``condition``, ``rank``,
        ``size`` and the unidentified ``combinations``).
    state_biases : dict or list of dict or None
        Estimated constants of the state equations ``{state: value}``
        (shared), a list of such dicts (one per manoeuvre), or None.
    history : list of dict
        One entry per iteration, the start first: ``"params"`` (the whole
        vector by label), ``"cost"``, ``"step"`` (the accepted step by
        label; None at the start) and ``"damping"`` (of that step).

    Notes
    -----
    ``params``, ``std``, ``std_corrected``, ``corr``, ``cov`` and ``names``
    hold the system parameters and any state-equation constants (named
    ``"state_bias[<state>]"``, ``"... of manoeuvre <j>"`` when estimated per
    manoeuvre); initial states and output biases are in ``initial_states``
    and ``biases``.
    """

    params: dict
    std: dict
    std_corrected: dict | None
    corr: np.ndarray
    cov: np.ndarray
    names: list
    noise_cov: dict
    residuals: list
    fitted: list
    initial_states: list | None
    biases: list | None
    cost_history: list
    iterations: int
    simulations: int
    success: bool
    message: str
    extra: dict = field(default_factory=dict)
    state_biases: dict | list | None = None
    history: list = field(default_factory=list)

    def __eq__(self, other):
        """Whether `other` is a result with exactly the same fields (NaN equal to NaN).

        Fields are compared in their JSON form (:meth:`to_dict`): arrays by
        dtype, shape and values, so a result and the one :meth:`load` reads
        back compare equal (the generated comparison raised numpy's
        "truth value of an array is ambiguous").
        """
        if not isinstance(other, OutputErrorResult):
            return NotImplemented
        return self.to_dict() == other.to_dict()

    __hash__ = None  # mutable fields (dicts, arrays): not hashable

    def to_dict(self):
        """A JSON-ready dict of every field (:func:`to_json_ready`), with a format tag.

        Returns
        -------
        dict
        """
        body = {f.name: to_json_ready(getattr(self, f.name)) for f in fields(self)}
        return {"format": RESULT_FORMAT, **body}

    @classmethod
    def from_dict(cls, data):
        """The result that :meth:`to_dict` gave `data` for.

        Parameters
        ----------
        data : dict
            From :meth:`to_dict` (or its JSON read back).

        Returns
        -------
        OutputErrorResult

        Raises
        ------
        ValueError
            For a dict of another format, or with fields missing or unknown.
        """
        check_format(data, RESULT_FORMAT, cls.__name__)
        names = {f.name for f in fields(cls)}
        given = set(data) - {"format"}
        if given != names:
            raise ValueError(f"data must have the fields {sorted(names)}; missing "
                             f"{sorted(names - given)}, unknown {sorted(given - names)}")
        return cls(**{k: from_json_ready(data[k]) for k in names})

    def save(self, path):
        """Write the result to a JSON file (whole or not at all).

        Parameters
        ----------
        path : path-like
            The file.
        """
        save_json(path, self.to_dict())

    @classmethod
    def load(cls, path):
        """Read a result written by :meth:`save`.

        Parameters
        ----------
        path : path-like
            The file.

        Returns
        -------
        OutputErrorResult
        """
        return cls.from_dict(load_json(path))

    def to_pandas(self):
        """The estimates as a ``pandas.DataFrame`` (needs pandas, the "pandas" extra).

        Returns
        -------
        pandas.DataFrame
            Indexed by parameter name (:attr:`names`), columns ``estimate``,
            ``std`` and ``std_corrected`` (NaN without the correction).

        Raises
        ------
        ImportError
            If pandas is not installed.
        """
        pandas = optional_module("pandas")
        corrected = self.std_corrected or {}
        return pandas.DataFrame(
            {"estimate": [self.params[k] for k in self.names],
             "std": [self.std[k] for k in self.names],
             "std_corrected": [corrected.get(k, float("nan")) for k in self.names]},
            index=pandas.Index(list(self.names), name="parameter"))

