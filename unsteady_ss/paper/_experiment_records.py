"""The records of the paper's experiment: runs, Tables 1 and 2, the Monte-Carlo study.

:func:`~unsteady_ss.paper.experiment.estimate_case` returns a
:class:`CaseRun` (the data, the true values and the estimate),
:func:`~unsteady_ss.paper.experiment.table1` a :class:`Tables` (Tables 1
and 2 of one measured output set, with the runs behind them),
:func:`~unsteady_ss.paper.experiment.tables_by_outputs` a
:class:`TablesByOutputs` and :func:`~unsteady_ss.paper.experiment.monte_carlo`
a :class:`MonteCarloStudy`. Each is frozen and has ``to_pandas()``
(pandas optional); :class:`Table1` and :class:`Table2` are the records
written to ``results.json``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields

from .._frozen import ReadOnlyDict
from .._optional import optional_module
from ..identification import (
    FlightData,
    MonteCarloResult,
    OutputErrorResult,
    check_format,
    load_json,
    save_json,
)
from ._records import not_written, record

__all__ = ["MONTE_CARLO_STUDY_FORMAT", "CaseRun", "MonteCarloStudy", "Table1", "Table1Row",
           "Table2", "Tables", "TablesByOutputs"]

#: The columns of a Table 1 row in ``to_pandas``.
_TABLE1_COLUMNS = ("true", "estimate", "std", "std_corrected")


@record
class Table1Row:
    """One parameter of one case of Table 1.

    Attributes
    ----------
    true, estimate, std : float
        The true value, the output-error estimate and its Cramér-Rao
        standard deviation.
    std_corrected : float or None
        The standard deviation corrected for coloured residuals (in the
        tables' CSV, not in results.json).
    """

    true: float
    estimate: float
    std: float
    std_corrected: float | None = not_written(default=None)


@record
class Table1:
    """Table 1: parameter -> :class:`Table1Row` for each estimation case.

    Attributes
    ----------
    quasisteady_on_unsteady : dict of str to Table1Row
        The paper's case: the quasi-steady estimator on unsteady data.
    quasisteady_on_quasisteady : dict of str to Table1Row
        The reference case.
    unsteady_on_unsteady : dict of str to Table1Row
        The unsteady estimator on unsteady data.
    alpha_dot_on_unsteady : dict of str to Table1Row
        The textbook quasi-steady estimator with the alpha-dot derivatives
        (``"quasisteady_alpha_dot"``) on unsteady data.

    Notes
    -----
    The fields are the cases of :data:`unsteady_ss.paper.experiment.CASES`,
    in its order (checked by the tests).
    """

    quasisteady_on_unsteady: dict[str, Table1Row]
    quasisteady_on_quasisteady: dict[str, Table1Row]
    unsteady_on_unsteady: dict[str, Table1Row]
    alpha_dot_on_unsteady: dict[str, Table1Row]


@record
class Table2:
    """Table 2: correlations of the estimates of the paper's case.

    Attributes
    ----------
    parameters : tuple of str
        Row and column order.
    correlation : tuple of tuple of float
        The correlation matrix.
    """

    parameters: tuple[str, ...]
    correlation: tuple[tuple[float, ...], ...]


@record
class CaseRun:
    """One case of Table 1 as run: the data, the true values, the estimate.

    Attributes
    ----------
    case : str
        A key of :data:`~unsteady_ss.paper.experiment.CASES`.
    input_kind : str
        The elevator input.
    seed : int
        The seed of the measurement noise.
    true : dict of str to float
        The true values of the estimated parameters.
    result : OutputErrorResult
        The estimate.
    data : FlightData
        The simulated flight data it was estimated from.
    """

    case: str
    input_kind: str
    seed: int
    true: dict[str, float]
    result: OutputErrorResult
    data: FlightData

    def to_pandas(self):
        """The estimates beside the true values (needs pandas, the "pandas" extra).

        Returns
        -------
        pandas.DataFrame
            :meth:`OutputErrorResult.to_pandas` with a first column ``true``.
        """
        frame = self.result.to_pandas()
        frame.insert(0, "true", [self.true.get(k, float("nan")) for k in frame.index])
        return frame


@record
class Tables:
    """Tables 1 and 2 of one measured output set, and the runs behind them.

    Attributes
    ----------
    outputs : tuple of str
        The measured outputs.
    table1 : Table1
        Every case of :data:`~unsteady_ss.paper.experiment.CASES`.
    table2 : Table2
        The correlations of the paper's case.
    runs : dict of str to CaseRun
        Case -> its run (data and estimate).
    """

    outputs: tuple[str, ...]
    table1: Table1
    table2: Table2
    runs: dict[str, CaseRun] = not_written()

    def to_pandas(self):
        """Table 1 as a ``pandas.DataFrame`` (needs pandas, the "pandas" extra).

        Returns
        -------
        pandas.DataFrame
            Indexed by ``(case, parameter)``; columns ``true``,
            ``estimate``, ``std``, ``std_corrected``.
        """
        pandas = optional_module("pandas")
        rows = {(f.name, name): [getattr(row, c) for c in _TABLE1_COLUMNS]
                for f in fields(self.table1) for name, row in getattr(self.table1, f.name).items()}
        index = pandas.MultiIndex.from_tuples(list(rows), names=["case", "parameter"])
        return pandas.DataFrame(list(rows.values()), index=index, columns=list(_TABLE1_COLUMNS))


@record
class TablesByOutputs:
    """Tables 1 and 2 for each measured output set.

    Attributes
    ----------
    tables : dict of str to Tables
        ``"u,alpha,..."`` (the set joined by commas) -> its :class:`Tables`.
    """

    tables: dict[str, Tables]

    @property
    def table1_by_outputs(self):
        """Set -> its :class:`Table1` (dict)."""
        return {key: t.table1 for key, t in self.tables.items()}

    @property
    def table2_by_outputs(self):
        """Set -> its :class:`Table2` (dict)."""
        return {key: t.table2 for key, t in self.tables.items()}

    def to_pandas(self):
        """Table 1 of every set as one ``pandas.DataFrame`` (the "pandas" extra).

        Returns
        -------
        pandas.DataFrame
            Indexed by ``(outputs, case, parameter)``.
        """
        pandas = optional_module("pandas")
        return pandas.concat({key: t.to_pandas() for key, t in self.tables.items()},
                             names=["outputs"])


#: Format tag of a :class:`MonteCarloStudy`'s JSON form.
MONTE_CARLO_STUDY_FORMAT = "unsteady_ss.paper.MonteCarloStudy/1"


@dataclass(frozen=True, eq=False)
class MonteCarloStudy:
    """The Monte-Carlo study: one :class:`~unsteady_ss.MonteCarloResult` per case and input.

    Parameters
    ----------
    results : Mapping
        ``(case, input_kind)`` -> :class:`~unsteady_ss.MonteCarloResult`
        (names without ``"/"``: the JSON key is ``"case/input_kind"``).

    See Also
    --------
    monte_carlo : the study that returns it.
    unsteady_ss.monte_carlo : the driver of each case and input.

    Notes
    -----
    Two studies are equal when their JSON forms are (a nan equals itself).
    """

    results: Mapping

    def __post_init__(self):
        for key in self.results:
            if (not isinstance(key, tuple) or len(key) != 2
                    or not all(isinstance(part, str) and part and "/" not in part
                               for part in key)):  # the JSON key is "case/input_kind"
                raise ValueError(f"results: keys must be (case, input_kind) pairs of names "
                                 f"without '/'; got {key!r}")
        object.__setattr__(self, "results", ReadOnlyDict(self.results))

    @property
    def failed(self):
        """The ``(case, input_kind, seed)`` runs that did not converge (list)."""
        return [(c, k, s) for (c, k), res in self.results.items() for s in res.failed]

    def __eq__(self, other):
        if not isinstance(other, MonteCarloStudy):
            return NotImplemented
        return self.to_dict() == other.to_dict()

    __hash__ = None

    def to_pandas(self):
        """The summaries as one ``pandas.DataFrame`` (needs pandas, the "pandas" extra).

        Returns
        -------
        pandas.DataFrame
            Indexed by ``(case, input_kind, parameter)``; the columns of
            :class:`~unsteady_ss.ParameterSummary`.
        """
        pandas = optional_module("pandas")
        return pandas.concat({key: res.to_pandas() for key, res in self.results.items()},
                             names=["case", "input_kind"])

    def to_dict(self):
        """The strict-JSON form: ``{"format", "results": {"case/input_kind": ...}}``.

        Returns
        -------
        dict
        """
        return {"format": MONTE_CARLO_STUDY_FORMAT,
                "results": {f"{c}/{k}": res.to_dict() for (c, k), res in self.results.items()}}

    @classmethod
    def from_dict(cls, data):
        """The study from :meth:`to_dict`'s form, checked.

        Parameters
        ----------
        data : dict
            As :meth:`to_dict` returns it (or ``json.load`` reads it).

        Returns
        -------
        MonteCarloStudy
        """
        check_format(data, MONTE_CARLO_STUDY_FORMAT, cls.__name__)
        if not isinstance(data.get("results"), dict):
            raise ValueError(f"data['results'] must be a dict; got "
                             f"{type(data.get('results')).__name__}")
        results = {}
        for key, value in data["results"].items():
            parts = key.split("/")
            if len(parts) != 2 or not all(parts):
                raise ValueError(f"data: the key {key!r} must be 'case/input_kind'")
            results[tuple(parts)] = MonteCarloResult.from_dict(value)
        return cls(results)

    def save(self, path):
        """Write the study as JSON to `path`, whole or not at all.

        Parameters
        ----------
        path : str or os.PathLike
            The file to write.
        """
        save_json(path, self.to_dict())

    @classmethod
    def load(cls, path):
        """Read a study written by :meth:`save`.

        Parameters
        ----------
        path : str or os.PathLike
            The file to read.

        Returns
        -------
        MonteCarloStudy
        """
        return cls.from_dict(load_json(path))
