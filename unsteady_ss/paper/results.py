"""``results.json``: its records, its schema and its writer, all from one definition.

The document is a :class:`Results` record. Its schema :data:`RESULTS_SCHEMA`
and the JSON the main job writes (:func:`results_document`) are both
derived from the records' fields and annotations, in the plain encoding
of :mod:`unsteady_ss._record` (numbers; null for a non-finite value), so a
field added to a figure's record appears in both, and a field cannot be
written without being in the schema. Files are written atomically
(``unsteady_ss._files.write_atomic``): complete or absent. Tables 1
and 2 are the experiment's records
(:class:`~unsteady_ss.paper.experiment.Table1`,
:class:`~unsteady_ss.paper.experiment.Table2`).
"""

from __future__ import annotations

import json

from .._frozen import ReadOnlyDict
from .._record import Record, json_schema, save_json, to_json, validate
from .._validation import as_instance
from ..aircraft import AERODYNAMICS, LongitudinalModel, Mode, fit_aerodynamics, navion
from ._experiment_records import Table1, Table2
from .filter_error import FilterErrorResults
from .figures import ConstantsTable, Fig3Data, Fig5Data, Fig6Data, JonesFehlnerIndicialData
from .identifiability import UnsteadyIdentifiability
from .gust_figures import GustResults
from .gust_loads import GustLoadsResults
from .lateral import LateralResults
from .frequency_domain import FrequencyDomainResults

__all__ = [
    "RESULTS_SCHEMA",
    "RESULTS_SCHEMA_VERSION",
    "ModesComplete",
    "MonteCarloRow",
    "NELSON_NAVION_MODES",
    "Results",
    "modes_complete",
    "monte_carlo_rows",
    "results_document",
    "validate_results",
    "write_results",
]

# Version 2: fig6 holds one entry per longitudinal model under "models" (was:
# the keys "unsteady" and "quasisteady" beside "omega"; values unchanged).
# Version 3: a mode is a Mode record (eigenvalue as {"real", "imag"}, with its
# time constant and rigid-body share), fig6's models are ChannelResponse
# records (modes under "modes", with "aerodynamics" and "feedthrough").
#: Version of the layout of results.json (raise it when a key changes meaning).
RESULTS_SCHEMA_VERSION = 3


class MonteCarloRow(Record):
    """One parameter of a Monte-Carlo study (bias against scatter).

    Attributes
    ----------
    true, mean, bias, sample_std, mean_cr_std : float
        Over the converged runs (nan when too few).
    n : int
        Converged runs.

    See Also
    --------
    monte_carlo_rows : The rows of a study.
    unsteady_ss.ParameterSummary : The summary each row is written from.

    Examples
    --------
    >>> from unsteady_ss.paper.experiment import monte_carlo
    >>> from unsteady_ss.paper.results import monte_carlo_rows
    >>> study = monte_carlo([1, 2, 3], cases=("quasisteady_on_quasisteady",), workers=0,
    ...                     progress=False)
    >>> rows = monte_carlo_rows(study)
    >>> row = rows["quasisteady_on_quasisteady/3211"]["Cmq"]
    >>> row.n, row.true, abs(row.bias) < 3 * row.mean_cr_std
    (3, -18.1, True)
    """

    true: float
    mean: float
    bias: float
    sample_std: float
    mean_cr_std: float
    n: int


#: The Navion's longitudinal eigenvalues at sea level and 176 ft/s [1/s]:
#: R. C. Nelson, Flight Stability and Automatic Control, 2nd ed. (1998),
#: Ch. 4, the roots of the 4x4 matrix of his App. B derivatives.
NELSON_NAVION_MODES = {"short period": -2.51 + 2.59j, "phugoid": -0.017 + 0.213j}


class ModesComplete(Record):
    """Short period and phugoid of the complete Navion, per aerodynamics option.

    Attributes
    ----------
    aircraft : str
        The aircraft's name (``navion("complete")``).
    models : dict of str to dict of str to Mode
        Aerodynamics option -> ``"short period"``, ``"phugoid"``: the
        modes of :meth:`unsteady_ss.LongitudinalModel.modes`.
    published : dict of str to Mode
        :data:`NELSON_NAVION_MODES`, for comparison (:meth:`unsteady_ss.Mode.of`).

    See Also
    --------
    modes_complete : Compute it.
    unsteady_ss.Mode : Each mode.

    Examples
    --------
    >>> from unsteady_ss.paper.results import modes_complete
    >>> modes = modes_complete()
    >>> round(modes.models["quasisteady_alpha_dot"]["short period"].damping_ratio, 3)
    0.757
    >>> modes.published["short period"].eigenvalue  # Nelson (1998)
    (-2.51+2.59j)
    """

    aircraft: str
    models: dict[str, dict[str, Mode]]
    published: dict[str, Mode]


def modes_complete(aircraft=None, *, fits=None):
    """Compute the :class:`ModesComplete` record of the complete Navion.

    Parameters
    ----------
    aircraft : Aircraft, optional
        Default :func:`unsteady_ss.navion` ``("complete")``.
    fits : AerodynamicFits, optional
        Its fits (else made here).

    Returns
    -------
    ModesComplete
        The short period and phugoid of each aerodynamics option, beside
        :data:`NELSON_NAVION_MODES`.

    See Also
    --------
    unsteady_ss.LongitudinalModel.modes : The modes of one model.
    NELSON_NAVION_MODES : The published modes beside them.

    Examples
    --------
    >>> from unsteady_ss.paper.results import modes_complete
    >>> modes = modes_complete()
    >>> modes.aircraft, sorted(modes.models["unsteady"])
    ('Navion (complete)', ['phugoid', 'short period'])
    """
    aircraft = navion("complete") if aircraft is None else aircraft
    fits = fit_aerodynamics(aircraft) if fits is None else fits
    models = {}
    for aerodynamics in AERODYNAMICS:
        table = LongitudinalModel(aircraft, aerodynamics, fits).modes()
        models[aerodynamics] = {m.name: m for m in table if m.name in NELSON_NAVION_MODES}
    return ModesComplete(aircraft.name, models,
                         {k: Mode.of(k, v) for k, v in NELSON_NAVION_MODES.items()})


class Results(Record, kw_only=True):
    """The whole of ``results.json``.

    Attributes
    ----------
    schema_version : int
        :data:`RESULTS_SCHEMA_VERSION`.
    fig3 : Fig3Data
    constants : ConstantsTable
    jones_fehlner_indicial : JonesFehlnerIndicialData
        Without its ``constants`` (written as ``constants``).
    fig5 : Fig5Data
    fig6 : Fig6Data
    table1 : Table1
    table2 : Table2
    monte_carlo : dict or None
        ``"case/input"`` -> parameter -> :class:`MonteCarloRow`; left out
        when the study was not run.
    modes_complete : ModesComplete or None
        The complete Navion's modes for every aerodynamics option.
    table1_by_outputs : dict of str to Table1, or None
        Table 1 per measured output set (``"alpha,q,a_z"``, ...).
    table2_by_outputs : dict of str to Table2, or None
        Table 2 per measured output set.
    unsteady_identifiability : UnsteadyIdentifiability or None
        Can the data identify the lag rates b and h?
        (:mod:`unsteady_ss.paper.identifiability`).
    gust : GustResults or None
        The gust study: Küssner fits, the Navion's gust
        responses, RMS in turbulence, discrete-gust peaks
        (:mod:`unsteady_ss.paper.gust_figures`); the main job writes it.
    gust_loads : GustLoadsResults or None
        The Navion under the gust rules: CS-23 (Pratt's formula beside the
        models' response) and the CS-25 tuned-gust sweep
        (:mod:`unsteady_ss.paper.gust_loads`); the main job writes it.
    lateral : LateralResults or None
        The Navion's lateral modes beside Nelson's published roots and the
        closed-form approximations (:mod:`unsteady_ss.paper.lateral`); the
        main job writes it.
    frequency_domain : FrequencyDomainResults or None
        The Navion in the frequency domain: measured responses, equivalent
        systems and their Levels, frequency- against time-domain
        estimates, input design (:mod:`unsteady_ss.paper.frequency_domain`).
    filter_error : FilterErrorResults or None
        Output error against filter error in Dryden turbulence and white
        process noise: Monte-Carlo error and scatter against the CRB
        (:mod:`unsteady_ss.paper.filter_error`); the main job writes it.

    See Also
    --------
    write_results : Write it as results.json.
    RESULTS_SCHEMA : Its schema, derived from its fields.
    unsteady_ss.paper.reproduce.reproduce : The main job, which makes it.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.results import RESULTS_SCHEMA, Results
    >>> [f.name for f in dataclasses.fields(Results)][:6]
    ['schema_version', 'fig3', 'constants', 'jones_fehlner_indicial', 'fig5', 'fig6']
    >>> RESULTS_SCHEMA["modes_complete?"]["published"]["*"]["eigenvalue"]
    {'real': 'number', 'imag': 'number'}
    """

    schema_version: int = RESULTS_SCHEMA_VERSION
    fig3: Fig3Data
    constants: ConstantsTable
    jones_fehlner_indicial: JonesFehlnerIndicialData
    fig5: Fig5Data
    fig6: Fig6Data
    table1: Table1
    table2: Table2
    monte_carlo: dict[str, dict[str, MonteCarloRow]] | None = None
    modes_complete: ModesComplete | None = None
    table1_by_outputs: dict[str, Table1] | None = None
    table2_by_outputs: dict[str, Table2] | None = None
    unsteady_identifiability: UnsteadyIdentifiability | None = None
    gust: GustResults | None = None
    gust_loads: GustLoadsResults | None = None
    lateral: LateralResults | None = None
    frequency_domain: FrequencyDomainResults | None = None
    filter_error: FilterErrorResults | None = None


#: The schema of results.json, derived from :class:`Results`: a dict lists
#: the required keys (``"key?"`` an optional one; extra keys are allowed), a
#: one-element list is "a list of", ``{"*": X}`` a nonempty object of X;
#: ``"number"`` is a JSON number or null (a non-finite value), ``"int"`` and
#: ``"str"`` as named.
RESULTS_SCHEMA = json_schema(Results)


def monte_carlo_rows(study):
    """Return the Monte-Carlo study of results.json from :func:`~unsteady_ss.paper.experiment.monte_carlo`.

    Parameters
    ----------
    study : MonteCarloStudy
        One :class:`~unsteady_ss.MonteCarloResult` per case and input,
        with Table 1's true values.

    Returns
    -------
    Mapping
        ``"case/input_kind"`` -> parameter -> :class:`MonteCarloRow` (the
        ``monte_carlo`` field of :class:`Results`: a table keyed by names),
        read-only at both levels.

    See Also
    --------
    unsteady_ss.paper.experiment.monte_carlo : The study.
    MonteCarloRow : One row.

    Examples
    --------
    >>> from unsteady_ss.paper.experiment import monte_carlo
    >>> from unsteady_ss.paper.results import monte_carlo_rows
    >>> study = monte_carlo([1, 2, 3], cases=("quasisteady_on_quasisteady",), workers=0,
    ...                     progress=False)
    >>> rows = monte_carlo_rows(study)
    >>> list(rows), sorted(rows["quasisteady_on_quasisteady/3211"])
    (['quasisteady_on_quasisteady/3211'], ['CLa_t', 'Cmde', 'Cmq', 'Czde'])
    """
    return ReadOnlyDict({f"{case}/{kind}": ReadOnlyDict({
        name: MonteCarloRow(true=s.true, mean=s.mean, bias=s.bias, sample_std=s.sample_std,
                            mean_cr_std=s.mean_cr_std, n=s.n)
        for name, s in result.summary.items()})
        for (case, kind), result in study.results.items()})


def validate_results(data, schema=None, path="results", *, strict=False):
    """Check a results.json document against :data:`RESULTS_SCHEMA`.

    Parameters
    ----------
    data : object
        The parsed document.
    schema : optional
        Another schema of the same form (default :data:`RESULTS_SCHEMA`).
    path : str
        Name of the document in the messages.
    strict : bool
        Also report keys the schema does not name.

    Returns
    -------
    list of str
        One message per violation (empty: valid).

    Raises
    ------
    TypeError
        If `strict` is not a bool.

    See Also
    --------
    results_document : The document of a Results record, checked.
    unsteady_ss._record.validate : The validator of any schema.

    Examples
    --------
    >>> from unsteady_ss.paper.results import validate_results
    >>> validate_results({"schema_version": 3})[:2]
    ["results: missing key 'fig3'", "results: missing key 'constants'"]
    """
    return validate(data, RESULTS_SCHEMA if schema is None else schema, path, strict=strict)


def results_document(results):
    """Return the JSON data of a :class:`Results` record, checked against the schema.

    Parameters
    ----------
    results : Results

    Returns
    -------
    dict
        Plain JSON data (non-finite numbers as None).

    Raises
    ------
    TypeError
        If `results` is not a :class:`Results`.
    RuntimeError
        If the data do not follow :data:`RESULTS_SCHEMA` (a bug of this
        package, not of the user's input).

    See Also
    --------
    write_results : Write the document as results.json.
    validate_results : Check a document read back (a user's results.json).
    unsteady_ss.paper.reproduce.reproduce : The main job, which makes the record.

    Examples
    --------
    The record comes from the main job (``unsteady-ss reproduce``); anything
    else is refused before a document is made:

    >>> from unsteady_ss.paper.results import results_document
    >>> results_document({"schema_version": 3})
    Traceback (most recent call last):
    ...
    TypeError: results must be a Results; got dict
    """
    as_instance(results, "results", Results)
    document = to_json(results, Results)
    problems = validate_results(json.loads(json.dumps(document, allow_nan=False)), strict=True)
    if problems:
        raise RuntimeError("results.json does not follow its schema: " + "; ".join(problems[:5]))
    return document


def write_results(path, results):
    """Write a :class:`Results` record as JSON, atomically.

    Parameters
    ----------
    path : path-like
    results : Results

    Raises
    ------
    TypeError, RuntimeError
        As :func:`results_document`; nothing is written then.

    See Also
    --------
    results_document : The document, checked against the schema.
    validate_results : Check a results.json read back.

    Examples
    --------
    The main job writes its record this way; a file is written whole or not
    at all, so a refused record leaves no file behind:

    >>> import pathlib, tempfile
    >>> from unsteady_ss.paper.results import write_results
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "results.json"
    >>> write_results(path, {"schema_version": 3})
    Traceback (most recent call last):
    ...
    TypeError: results must be a Results; got dict
    >>> path.exists()
    False
    """
    save_json(path, results_document(results), indent=Results.record_encoding.indent)
