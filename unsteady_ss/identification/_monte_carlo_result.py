"""The result of a Monte-Carlo study: the per-seed table, the summaries, their JSON form.

:func:`~unsteady_ss.identification.monte_carlo` returns a
:class:`MonteCarloResult`: one :class:`MonteCarloRun` per seed (success,
estimates, Cramér-Rao standard deviations, message) and, derived from them,
one :class:`ParameterSummary` per parameter over the converged runs: the
mean, the sample standard deviation (the scatter), the mean Cramér-Rao
standard deviation (what the estimator claims) and, against a given truth,
the bias. ``to_dict`` / ``from_dict`` / ``save`` / ``load`` give it a
strict-JSON form (non-finite numbers tagged) that reads back equal.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field

import numpy as np

from .._frozen import ReadOnlyDict
from .._optional import optional_module
from ._json_ready import check_format, from_json_ready, load_json, save_json, to_json_ready

__all__ = ["MONTE_CARLO_FORMAT", "MonteCarloResult", "MonteCarloRun", "ParameterSummary"]

#: Format tag of the JSON form (checked by :meth:`MonteCarloResult.from_dict`).
MONTE_CARLO_FORMAT = "unsteady_ss.MonteCarloResult/1"
#: The fields of each run in the JSON form.
RUN_FIELDS = ("seed", "success", "params", "std", "message")


@dataclass(frozen=True, eq=False)
class MonteCarloRun:
    """One seed's estimate.

    Attributes
    ----------
    seed : int
        The seed handed to the estimate function.
    success : bool
        Whether the estimate converged and passed its checks.
    params, std : Mapping of str to float
        The estimates and their Cramér-Rao standard deviations, by name.
    message : str
        Why the estimation stopped.
    """

    seed: int
    success: bool
    params: Mapping
    std: Mapping
    message: str

    def __post_init__(self):
        object.__setattr__(self, "params", ReadOnlyDict(self.params))
        object.__setattr__(self, "std", ReadOnlyDict(self.std))


@dataclass(frozen=True, eq=False)
class ParameterSummary:
    """One parameter over the converged runs of a study.

    Attributes
    ----------
    mean : float
        Mean estimate (nan without a converged run).
    sample_std : float
        Sample standard deviation of the estimates, ``ddof=1`` (nan with
        fewer than two).
    mean_cr_std : float
        Mean Cramér-Rao standard deviation (nan without a converged run).
    n : int
        Converged runs.
    true : float or None
        The true value, when the study was given one.
    bias : float or None
        ``mean - true``, when the study was given a true value.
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
    return ReadOnlyDict(out)


@dataclass(frozen=True, eq=False)
class MonteCarloResult:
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
        Per parameter, over the converged runs.

    See Also
    --------
    monte_carlo : the driver that returns it.

    Notes
    -----
    Two results are equal when their JSON forms are (so a nan equals itself,
    as it reads back).
    """

    runs: tuple
    truth: Mapping | None = None
    parameters: tuple = field(init=False)
    summary: Mapping = field(init=False)

    def __post_init__(self):
        runs = tuple(self.runs)
        object.__setattr__(self, "runs", runs)
        if self.truth is not None:
            object.__setattr__(self, "truth", ReadOnlyDict(self.truth))
        names = tuple(runs[0].params) if runs else ()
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

    def __eq__(self, other):
        if not isinstance(other, MonteCarloResult):
            return NotImplemented
        return self.to_dict() == other.to_dict()

    __hash__ = None

    def __repr__(self):
        return (f"MonteCarloResult({len(self.runs)} seeds, parameters={list(self.parameters)}, "
                f"failed={len(self.failed)})")

    def to_pandas(self, per_seed=False):
        """The summary (or the per-seed table) as a ``pandas.DataFrame`` (the "pandas" extra).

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

    def to_dict(self):
        """The strict-JSON form (what :meth:`save` writes).

        Returns
        -------
        dict
            ``{"format", "runs": [{"seed", "success", "params", "std",
            "message"}], "truth", "summary": {name: {...}}}``; non-finite
            numbers tagged as :func:`~unsteady_ss.identification.to_json_ready`
            does. The summary is written for readers; :meth:`from_dict`
            derives it again from the runs.
        """
        runs = [{"seed": r.seed, "success": r.success, "params": dict(r.params),
                 "std": dict(r.std), "message": r.message} for r in self.runs]
        summary = {k: asdict(s) for k, s in self.summary.items()}
        return {"format": MONTE_CARLO_FORMAT, "runs": to_json_ready(runs),
                "truth": None if self.truth is None else to_json_ready(dict(self.truth)),
                "summary": to_json_ready(summary)}

    @classmethod
    def from_dict(cls, data):
        """The result from :meth:`to_dict`'s form, checked.

        Parameters
        ----------
        data : dict
            As :meth:`to_dict` returns it (or ``json.load`` reads it).

        Returns
        -------
        MonteCarloResult

        Raises
        ------
        ValueError
            For another document, a run whose fields or values are not
            those written, or a summary that does not follow from the runs.
        """
        check_format(data, MONTE_CARLO_FORMAT, cls.__name__)
        if not isinstance(data.get("runs"), list):
            raise ValueError(f"data['runs'] must be a list; got {type(data.get('runs')).__name__}")
        truth = from_json_ready(data.get("truth"))
        if truth is not None and not _numbers(truth):
            raise ValueError(f"data['truth'] must map names to numbers; got {truth!r}")
        runs = [_run(i, entry) for i, entry in enumerate(from_json_ready(data["runs"]))]
        names = set(runs[0].params) if runs else set()
        for i, run in enumerate(runs):
            if set(run.params) != names or set(run.std) != names:
                raise ValueError(f"data['runs'][{i}] names other parameters than data['runs'][0]")
        result = cls(runs, truth)
        if result.to_dict()["summary"] != data.get("summary"):
            raise ValueError("data['summary'] does not follow from data['runs'] and "
                             "data['truth'] (a damaged or edited file?)")
        return result

    def save(self, path):
        """Write the result as JSON to `path`, whole or not at all.

        Parameters
        ----------
        path : str or os.PathLike
            The file to write.
        """
        save_json(path, self.to_dict())

    @classmethod
    def load(cls, path):
        """Read a result written by :meth:`save`.

        Parameters
        ----------
        path : str or os.PathLike
            The file to read.

        Returns
        -------
        MonteCarloResult
        """
        return cls.from_dict(load_json(path))


def _is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _numbers(mapping):
    """Whether `mapping` maps str to numbers."""
    return isinstance(mapping, Mapping) and all(
        isinstance(k, str) and _is_number(v) for k, v in mapping.items())


def _run(index, entry):
    """The :class:`MonteCarloRun` of ``data["runs"][index]``, checked."""
    where = f"data['runs'][{index}]"
    if not isinstance(entry, Mapping) or set(entry) != set(RUN_FIELDS):
        found = sorted(entry) if isinstance(entry, Mapping) else type(entry).__name__
        raise ValueError(f"{where} must have the fields {sorted(RUN_FIELDS)}; got {found}")
    seed = entry["seed"]
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"{where}.seed must be an integer >= 0; got {seed!r}")
    if not isinstance(entry["success"], bool):
        raise ValueError(f"{where}.success must be true or false; got {entry['success']!r}")
    for part in ("params", "std"):
        if not _numbers(entry[part]):
            raise ValueError(f"{where}.{part} must map names to numbers; got {entry[part]!r}")
    if not isinstance(entry["message"], str):
        raise ValueError(f"{where}.message must be a string; got {entry['message']!r}")
    return MonteCarloRun(seed, entry["success"], entry["params"], entry["std"], entry["message"])
