"""The result of a Monte-Carlo study: the per-seed table, the summaries, their JSON form.

:func:`~unsteady_ss.identification.monte_carlo` returns a
:class:`MonteCarloResult`: one :class:`MonteCarloRun` per seed (success,
estimates, Cramér-Rao standard deviations, message) and, derived from them,
one :class:`ParameterSummary` per parameter over the converged runs: the
mean, the sample standard deviation (the scatter), the mean Cramér-Rao
standard deviation (what the estimator claims) and, against a given truth,
the bias. It is a :class:`~unsteady_ss._record.Record` with a format tag:
``to_dict`` / ``from_dict`` / ``save`` / ``load`` are the core codec's
lossless JSON (non-finite numbers tagged), which reads back equal; the
summary is written for readers and, on reading, derived again from the runs.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping
from dataclasses import field

import numpy as np

from .._optional import optional_module
from .._record import Record, not_written
from .._validation import as_int, require_distinct

__all__ = ["MONTE_CARLO_FORMAT", "MonteCarloResult", "MonteCarloRun", "ParameterSummary"]

#: Format tag of the JSON form (checked by :meth:`MonteCarloResult.from_dict`).
MONTE_CARLO_FORMAT = "unsteady_ss.MonteCarloResult/1"


class MonteCarloRun(Record):
    """One seed's estimate: a row of a Monte-Carlo study's table.

    Attributes
    ----------
    seed : int
        The seed handed to the estimate function (>= 0).
    success : bool
        Whether the estimate converged and passed its checks.
    params, std : Mapping of str to float
        The estimates and their Cramér-Rao standard deviations, by name
        (read-only), in the parameters' units.
    message : str
        Why the estimation stopped.

    Raises
    ------
    TypeError, ValueError
        For a seed that is not an integer >= 0, a standard deviation < 0
        (nan stands for one not known), or fields not of their types.

    See Also
    --------
    MonteCarloResult : the table of runs and their summaries.
    monte_carlo : the driver that makes one per seed.

    Examples
    --------
    >>> from unsteady_ss import MonteCarloRun
    >>> run = MonteCarloRun(7, True, {"Cmq": -14.9}, {"Cmq": 0.4}, "converged")
    >>> run.seed, run.params["Cmq"], run.std["Cmq"]
    (7, -14.9, 0.4)
    """

    seed: int
    success: bool
    params: dict[str, float]
    std: dict[str, float]
    message: str

    def __post_init__(self):
        as_int(self.seed, "seed", minimum=0)  # the seeds of numpy's generators
        stds = self.std.items() if isinstance(self.std, Mapping) else ()
        for name, std in stds:  # (values not numbers are refused by their annotation)
            if isinstance(std, numbers.Real) and not isinstance(std, bool) and std < 0:
                raise ValueError(f"std[{name!r}] must be >= 0 (or nan); got {float(std)!r} for "
                                 f"seed {self.seed}")


class ParameterSummary(Record):
    """One parameter over the converged runs of a study: its scatter against its bound.

    Attributes
    ----------
    mean : float
        Mean estimate (nan without a converged run), in the parameter's unit.
    sample_std : float
        Sample standard deviation of the estimates, ``ddof=1`` (nan with
        fewer than two): the scatter.
    mean_cr_std : float
        Mean Cramér-Rao standard deviation (nan without a converged run):
        what the estimator claims.
    n : int
        Converged runs.
    true : float or None
        The true value, when the study was given one.
    bias : float or None
        ``mean - true``, when the study was given a true value.

    See Also
    --------
    MonteCarloResult : ``summary``, one per parameter.
    monte_carlo : the driver of the study.

    Examples
    --------
    >>> from unsteady_ss import MonteCarloResult, MonteCarloRun
    >>> runs = [MonteCarloRun(s, True, {"a": a}, {"a": 0.1}, "") for s, a in
    ...         enumerate([0.9, 1.1, 1.0])]
    >>> s = MonteCarloResult(runs, truth={"a": 1.0}).summary["a"]
    >>> s.n, [round(x, 12) for x in (s.mean, s.sample_std, s.mean_cr_std, s.bias)]
    (3, [1.0, 0.1, 0.1, 0.0])
    """

    mean: float
    sample_std: float
    mean_cr_std: float
    n: int
    true: float | None = None
    bias: float | None = None


def _summary(runs, names, truth):
    """``{name: ParameterSummary}`` over the converged `runs`."""
    good = [r for r in runs if r.success]
    out = {}
    for name in names:
        est = np.array([r.params[name] for r in good])
        crs = np.array([r.std[name] for r in good])
        mean = float(est.mean()) if est.size else math.nan
        true = None if truth is None or name not in truth else float(truth[name])
        out[name] = ParameterSummary(
            mean=mean, sample_std=float(est.std(ddof=1)) if est.size > 1 else math.nan,
            mean_cr_std=float(crs.mean()) if crs.size else math.nan, n=int(est.size),
            true=true, bias=None if true is None else
            (float(est.mean() - true) if est.size else math.nan))
    return out


class MonteCarloResult(Record, format=MONTE_CARLO_FORMAT):
    """Estimates over noise seeds: the per-seed table and the scatter against the bound.

    Parameters
    ----------
    runs : sequence of MonteCarloRun
        One per seed, in the order of the seeds; every run names the same
        parameters.
    truth : Mapping of str to float, optional
        True values of some or all parameters (for the bias).

    Attributes
    ----------
    parameters : tuple of str
        The parameters, in the order of the first run's estimates.
    summary : Mapping of str to ParameterSummary
        Per parameter, over the converged runs (derived from `runs` and
        `truth`; written to JSON for readers, derived again on reading).

    Raises
    ------
    ValueError
        If two runs have the same seed, a run names other parameters than
        the first (its estimates or its standard deviations), or `truth`
        a parameter that the runs do not have.

    See Also
    --------
    monte_carlo : the driver that returns it.

    Notes
    -----
    A record of the core codec, frozen all the way down: two results are
    equal when their lossless JSON forms are (so a nan equals itself, as it
    reads back).

    Examples
    --------
    >>> runs = [MonteCarloRun(1, True, {"a": 1.0}, {"a": 0.5}, "converged"),
    ...         MonteCarloRun(2, True, {"a": 2.0}, {"a": 0.5}, "converged")]
    >>> mc = MonteCarloResult(runs, {"a": 1.0})
    >>> mc.summary["a"].mean, mc.summary["a"].bias
    (1.5, 0.5)
    >>> MonteCarloResult.from_dict(mc.to_dict()) == mc
    True
    """

    runs: tuple[MonteCarloRun, ...]
    truth: dict[str, float] | None = None
    parameters: tuple[str, ...] = not_written(init=False)
    summary: dict[str, ParameterSummary] = field(init=False)

    def __post_init__(self):
        runs = tuple(self.runs) if hasattr(self.runs, "__iter__") else ()
        if hasattr(self.runs, "__iter__") and not isinstance(self.runs, (str, bytes, Mapping)):
            object.__setattr__(self, "runs", runs)  # an iterator is read once: keep what it gave
        if not all(isinstance(run, MonteCarloRun) for run in runs):
            return  # refused, naming the run, when the fields are frozen (runs comes first)
        names = tuple(runs[0].params) if runs else ()
        require_distinct([run.seed for run in runs], "runs (their seeds)", " (each run is the "
                         "estimate of one seed; a repeated seed repeats its noise)")
        for i, run in enumerate(runs):
            if set(run.params) != set(names) or set(run.std) != set(names):
                raise ValueError(f"runs[{i}] names other parameters than runs[0]: "
                                 f"{sorted(run.params)} (std {sorted(run.std)}) for seed "
                                 f"{run.seed}, not {sorted(names)} for seed {runs[0].seed}; the "
                                 "estimate must return the same parameters for every seed")
        unknown = sorted(set(self.truth) - set(names)) if isinstance(self.truth, Mapping) else ()
        if unknown:
            raise ValueError(f"truth names {unknown}, which the estimates do not have "
                             f"({sorted(names)})")
        object.__setattr__(self, "parameters", names)
        object.__setattr__(self, "summary", _summary(runs, names, self.truth))

    @property
    def seeds(self):
        """The seeds, in order (list of int)."""
        return [r.seed for r in self.runs]

    @property
    def failed(self):
        """The seeds whose estimate did not converge (list of int)."""
        return [r.seed for r in self.runs if not r.success]

    def __repr__(self):
        return (f"MonteCarloResult({len(self.runs)} seeds, parameters={list(self.parameters)}, "
                f"failed={len(self.failed)})")

    def to_pandas(self, per_seed=False):
        """Return the summary (or the per-seed table) as a ``pandas.DataFrame``.

        Needs pandas (the "pandas" extra).

        Parameters
        ----------
        per_seed : bool
            False (default): one row per parameter, the columns of
            :class:`ParameterSummary`; True: one row per seed (index
            ``seed``), columns ``success``, ``message``, then each
            parameter's estimate and ``std[<name>]``.

        Returns
        -------
        pandas.DataFrame

        Raises
        ------
        ImportError
            If pandas is not installed.

        See Also
        --------
        ParameterSummary : the columns of the summary table.

        Examples
        --------
        >>> from unsteady_ss import MonteCarloResult, MonteCarloRun
        >>> runs = [MonteCarloRun(1, True, {"a": 1.0}, {"a": 0.5}, "converged"),
        ...         MonteCarloRun(2, False, {"a": 9.0}, {"a": 0.5}, "diverged")]
        >>> mc = MonteCarloResult(runs)
        >>> mc.to_pandas()[["mean", "n"]]
                   mean  n
        parameter
        a           1.0  1
        >>> mc.to_pandas(per_seed=True)["success"].tolist()
        [True, False]
        """
        pandas = optional_module("pandas")
        if per_seed:
            rows = [{"success": r.success, "message": r.message, **dict(r.params),
                     **{f"std[{k}]": v for k, v in r.std.items()}} for r in self.runs]
            return pandas.DataFrame(rows, index=pandas.Index(self.seeds, name="seed"))
        columns = ("mean", "sample_std", "mean_cr_std", "n", "true", "bias")
        return pandas.DataFrame(
            {c: [getattr(self.summary[k], c) for k in self.parameters] for c in columns},
            index=pandas.Index(list(self.parameters), name="parameter"))
