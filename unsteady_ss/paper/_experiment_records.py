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

from dataclasses import fields

from .._frozen import ReadOnlyDict
from .._optional import optional_module
from .._record import Record, not_written
from ..identification import FlightData, MonteCarloResult, OutputErrorResult

__all__ = ["MONTE_CARLO_STUDY_FORMAT", "CaseRun", "MonteCarloStudy", "Table1", "Table1Row",
           "Table2", "Tables", "TablesByOutputs"]

#: The columns of a Table 1 row in ``to_pandas``.
_TABLE1_COLUMNS = ("true", "estimate", "std", "std_corrected")


class Table1Row(Record):
    """One parameter of one case of Table 1: true value, estimate, standard deviation.

    Attributes
    ----------
    true, estimate, std : float
        The true value, the output-error estimate and its Cramér-Rao
        standard deviation (in the parameter's unit: per rad for
        ``CLa_t``, ``Czde``, ``Cmde``; per ``q c/(2U)`` for ``Cmq``).
    std_corrected : float or None
        The standard deviation corrected for coloured residuals (in the
        tables' CSV, not in results.json).

    See Also
    --------
    Table1 : The rows of every case.
    table1 : Compute them.

    Examples
    --------
    >>> from unsteady_ss.paper.experiment import Table1Row
    >>> Table1Row(true=-18.1, estimate=-20.3, std=0.22, std_corrected=0.21).to_dict()
    {'true': -18.1, 'estimate': -20.3, 'std': 0.22}
    """

    true: float
    estimate: float
    std: float
    std_corrected: float | None = not_written(default=None)


class Table1(Record):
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

    See Also
    --------
    table1 : Compute it (with :class:`Table2`).
    Tables.to_pandas : The table as a data frame.

    Notes
    -----
    The fields are the cases of :data:`unsteady_ss.paper.experiment.CASES`,
    in its order (checked by the tests).

    Examples
    --------
    >>> from unsteady_ss.paper.experiment import table1
    >>> row = table1().table1.quasisteady_on_unsteady["Cmq"]
    >>> row.true, round(row.estimate, 1)  # the quasi-steady estimator's bias
    (-18.1, -20.3)
    """

    quasisteady_on_unsteady: dict[str, Table1Row]
    quasisteady_on_quasisteady: dict[str, Table1Row]
    unsteady_on_unsteady: dict[str, Table1Row]
    alpha_dot_on_unsteady: dict[str, Table1Row]


class Table2(Record):
    """Table 2: correlations of the estimates of the paper's case.

    Attributes
    ----------
    parameters : tuple of str
        Row and column order.
    correlation : tuple of tuple of float
        The correlation matrix.

    See Also
    --------
    table1 : Compute it (with :class:`Table1`).
    unsteady_ss.OutputErrorResult : Its ``corr``: the correlations of any estimate.

    Examples
    --------
    >>> from unsteady_ss.paper.experiment import table1
    >>> table2 = table1().table2
    >>> table2.parameters
    ('CLa_t', 'Cmq', 'Czde', 'Cmde')
    >>> [round(r, 2) for r in table2.correlation[1]]
    [0.37, 1.0, 0.57, 0.83]
    """

    parameters: tuple[str, ...]
    correlation: tuple[tuple[float, ...], ...]


class CaseRun(Record):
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

    See Also
    --------
    estimate_case : Run one case.
    Tables : Its ``runs``: the runs behind Table 1.

    Examples
    --------
    >>> from unsteady_ss.paper.experiment import estimate_case
    >>> run = estimate_case("quasisteady_on_quasisteady", duration=10.0)
    >>> run.result.success, run.true["Cmq"], round(run.result.params["Cmq"], 1)
    (True, -18.1, -18.0)
    """

    case: str
    input_kind: str
    seed: int
    true: dict[str, float]
    result: OutputErrorResult
    data: FlightData

    def to_pandas(self):
        """Return the estimates beside the true values (needs pandas, the "pandas" extra).

        Returns
        -------
        pandas.DataFrame
            :meth:`OutputErrorResult.to_pandas` with a first column ``true``.

        See Also
        --------
        Tables.to_pandas : Every case of Table 1.

        Examples
        --------
        >>> from unsteady_ss.paper.experiment import estimate_case
        >>> frame = estimate_case("quasisteady_on_quasisteady", duration=10.0).to_pandas()
        >>> list(frame.columns), list(frame.index)
        (['true', 'estimate', 'std', 'std_corrected'], ['CLa_t', 'Cmq', 'Czde', 'Cmde'])
        """
        frame = self.result.to_pandas()
        frame.insert(0, "true", [self.true.get(k, float("nan")) for k in frame.index])
        return frame


class Tables(Record):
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
        Case -> its run (data and estimate); not written to JSON.

    See Also
    --------
    table1 : Compute it.
    TablesByOutputs : One per measured output set.

    Examples
    --------
    >>> from unsteady_ss.paper.experiment import table1
    >>> tables = table1()
    >>> tables.outputs, list(tables.runs)[0]
    (('u', 'alpha', 'q', 'theta'), 'quasisteady_on_unsteady')
    """

    outputs: tuple[str, ...]
    table1: Table1
    table2: Table2
    runs: dict[str, CaseRun] = not_written()

    def to_pandas(self):
        """Return Table 1 as a ``pandas.DataFrame`` (needs pandas, the "pandas" extra).

        Returns
        -------
        pandas.DataFrame
            Indexed by ``(case, parameter)``; columns ``true``,
            ``estimate``, ``std``, ``std_corrected``.

        See Also
        --------
        TablesByOutputs.to_pandas : Every output set in one frame.

        Examples
        --------
        >>> from unsteady_ss.paper.experiment import table1
        >>> frame = table1().to_pandas()
        >>> frame.shape, frame.index.names
        ((16, 4), FrozenList(['case', 'parameter']))
        """
        pandas = optional_module("pandas")
        rows = {(f.name, name): [getattr(row, c) for c in _TABLE1_COLUMNS]
                for f in fields(self.table1) for name, row in getattr(self.table1, f.name).items()}
        index = pandas.MultiIndex.from_tuples(list(rows), names=["case", "parameter"])
        return pandas.DataFrame(list(rows.values()), index=index, columns=list(_TABLE1_COLUMNS))


class TablesByOutputs(Record):
    """Tables 1 and 2 for each measured output set.

    Attributes
    ----------
    tables : dict of str to Tables
        ``"u,alpha,..."`` (the set joined by commas) -> its :class:`Tables`.

    See Also
    --------
    tables_by_outputs : Compute it.
    Tables : The tables of one set.

    Examples
    --------
    >>> from unsteady_ss.paper.experiment import tables_by_outputs
    >>> by_outputs = tables_by_outputs(output_sets=[("alpha", "q", "a_z")])
    >>> list(by_outputs.tables), list(by_outputs.table1_by_outputs)
    (['alpha,q,a_z'], ['alpha,q,a_z'])
    """

    tables: dict[str, Tables]

    @property
    def table1_by_outputs(self):
        """Set -> its :class:`Table1` (a read-only mapping, keyed as ``tables``)."""
        return ReadOnlyDict({key: t.table1 for key, t in self.tables.items()})

    @property
    def table2_by_outputs(self):
        """Set -> its :class:`Table2` (a read-only mapping, keyed as ``tables``)."""
        return ReadOnlyDict({key: t.table2 for key, t in self.tables.items()})

    def to_pandas(self):
        """Return Table 1 of every set as one ``pandas.DataFrame`` (the "pandas" extra).

        Returns
        -------
        pandas.DataFrame
            Indexed by ``(outputs, case, parameter)``.

        See Also
        --------
        Tables.to_pandas : One set.

        Examples
        --------
        >>> from unsteady_ss.paper.experiment import tables_by_outputs
        >>> frame = tables_by_outputs(output_sets=[("alpha", "q", "a_z")]).to_pandas()
        >>> frame.shape, frame.index.names
        ((16, 4), FrozenList(['outputs', 'case', 'parameter']))
        """
        pandas = optional_module("pandas")
        return pandas.concat({key: t.to_pandas() for key, t in self.tables.items()},
                             names=["outputs"])


#: Format tag of a :class:`MonteCarloStudy`'s JSON form.
MONTE_CARLO_STUDY_FORMAT = "unsteady_ss.paper.MonteCarloStudy/1"


class MonteCarloStudy(Record, format=MONTE_CARLO_STUDY_FORMAT):
    """The Monte-Carlo study: one :class:`~unsteady_ss.MonteCarloResult` per case and input.

    Parameters
    ----------
    results : Mapping
        ``(case, input_kind)`` -> :class:`~unsteady_ss.MonteCarloResult`
        (names without ``"/"``: the JSON key is ``"case/input_kind"``).

    Raises
    ------
    ValueError
        For a key that is not such a pair.

    See Also
    --------
    monte_carlo : the study that returns it.
    unsteady_ss.monte_carlo : the driver of each case and input.

    Notes
    -----
    A record of the core codec with a format tag: ``to_dict`` /
    ``from_dict`` / ``save`` / ``load`` are its lossless JSON, written whole
    or not at all. Two studies are equal when their JSON forms are (a nan
    equals itself).

    Examples
    --------
    >>> from unsteady_ss.paper.experiment import MonteCarloStudy, monte_carlo
    >>> study = monte_carlo([1, 2, 3], cases=("quasisteady_on_quasisteady",), workers=0,
    ...                     progress=False)
    >>> list(study.results), study.failed
    ([('quasisteady_on_quasisteady', '3211')], [])
    >>> MonteCarloStudy.from_dict(study.to_dict()) == study
    True
    """

    # the record's codec refuses keys other than pairs of names without "/"
    results: dict[tuple[str, str], MonteCarloResult]

    @property
    def failed(self):
        """The ``(case, input_kind, seed)`` runs that did not converge (list)."""
        return [(c, k, s) for (c, k), res in self.results.items() for s in res.failed]

    def to_pandas(self):
        """Return the summaries as one ``pandas.DataFrame`` (needs pandas, the "pandas" extra).

        Returns
        -------
        pandas.DataFrame
            Indexed by ``(case, input_kind, parameter)``; the columns of
            :class:`~unsteady_ss.ParameterSummary`.

        Raises
        ------
        ImportError
            If pandas is not installed.

        See Also
        --------
        unsteady_ss.MonteCarloResult.to_pandas : One case and input.

        Examples
        --------
        >>> from unsteady_ss.paper.experiment import monte_carlo
        >>> study = monte_carlo([1, 2, 3], cases=("quasisteady_on_quasisteady",), workers=0,
        ...                     progress=False)
        >>> frame = study.to_pandas()
        >>> frame.index.names, int(frame.loc[("quasisteady_on_quasisteady", "3211", "Cmq"), "n"])
        (FrozenList(['case', 'input_kind', 'parameter']), 3)
        """
        pandas = optional_module("pandas")
        return pandas.concat({key: res.to_pandas() for key, res in self.results.items()},
                             names=["case", "input_kind"])
