"""Every public callable documents every parameter (numpydoc), like python-control's docstring test.

The public names: ``unsteady_ss.__all__`` and the ``__all__`` of every
module of the ``paper`` layer (the API reference of ``docs/`` lists the same). For each function,
class and public method defined in the package, the names of its
signature (``*args`` and ``**kwargs`` as ``*args`` / ``**kwargs``, or
without the stars) must each appear in its ``Parameters`` section (a
dataclass may document its fields under ``Attributes`` instead), and no
documented parameter may be missing from the signature. The main public
functions (:data:`NEED_EXAMPLES`) must also carry an ``Examples`` section,
which ``tests/test_doctests.py`` runs.
"""

import importlib
import inspect
import pkgutil
import re
import warnings
from pathlib import Path

import pytest
from numpydoc.docscrape import FunctionDoc

import unsteady_ss

#: The package's main public functions: each shows its use in an Examples section.
NEED_EXAMPLES = (
    "unsteady_ss.wagner", "unsteady_ss.fit_exponentials", "unsteady_ss.compare_models",
    "unsteady_ss.frequency_response_data", "unsteady_ss.impulse_response_data",
    "unsteady_ss.plunge_tail_lift_model", "unsteady_ss.time_base_of",
    "unsteady_ss.ExponentialModel.to_statespace", "unsteady_ss.StateSpaceDescription.of",
    "unsteady_ss.read_aircraft",
    "unsteady_ss.output_error", "unsteady_ss.duhamel", "unsteady_ss.fit_wing_tail_constants",
    "unsteady_ss.tail_downwash_singularity", "unsteady_ss.turbulence_psd",
    "unsteady_ss.dryden_filter", "unsteady_ss.short_period_model",
    "unsteady_ss.handling_qualities",
)
# longitudinal_model and modes_table show their use in the examples of
# compare_models and frequency_response_data; their own examples would take
# longitudinal_model over the 100-line limit of tests/test_architecture.py.


def _modules():
    """The curated namespace and every module of the ``paper`` layer.

    The library layers' modules keep helpers in their ``__all__`` for the
    other layers; what users reach is re-exported by ``unsteady_ss``. The
    ``paper`` layer is used by its modules (``figures``, ``plotting``, ...).
    """
    yield unsteady_ss
    for layer in ("lti", "aero", "identification", "aircraft"):  # names the layers share
        yield importlib.import_module(f"unsteady_ss.{layer}")
    paper = importlib.import_module("unsteady_ss.paper")
    yield paper
    for info in pkgutil.walk_packages(paper.__path__, "unsteady_ss.paper."):
        yield importlib.import_module(info.name)


def _public_callables():
    """``{qualified name: object}`` of every public function, class and public method."""
    found = {}
    for module in _modules():
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name)
            if not (inspect.isfunction(obj) or inspect.isclass(obj)):
                continue  # constants (callable instances such as JONES_WAGNER included)
            if not obj.__module__.startswith("unsteady_ss"):
                continue
            key = f"{obj.__module__}.{obj.__qualname__}"
            found[key] = obj
            if inspect.isclass(obj):
                found.update(_public_methods(obj))
    return found


def _public_methods(cls):
    """``{qualified name: function}`` of the public methods `cls` has, inherited ones too.

    Through the MRO (the package's classes only): a method is named by the
    class that defines it, so ``Record.to_dict`` is checked once, whichever
    record class reaches it, and an override where it is written.
    """
    found, seen = {}, set()
    for owner in cls.__mro__:
        if not owner.__module__.startswith("unsteady_ss"):
            continue
        for attr, member in vars(owner).items():
            if attr in seen or (attr.startswith("_") and attr != "__call__"):
                continue
            seen.add(attr)
            if isinstance(member, (classmethod, staticmethod)):
                member = member.__func__
            if inspect.isfunction(member):
                found[f"{owner.__module__}.{owner.__qualname__}.{attr}"] = member
    return found


PUBLIC = _public_callables()


def _signature_names(obj):
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return None
    names = []
    method = "." in obj.__qualname__ and not inspect.isclass(obj)
    for i, p in enumerate(sig.parameters.values()):
        if method and i == 0 and p.name in ("self", "cls"):
            continue
        prefix = {p.VAR_POSITIONAL: "*", p.VAR_KEYWORD: "**"}.get(p.kind, "")
        names.append((prefix, p.name))
    return names


def _documented(obj):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # numpydoc warns of unknown sections
        doc = FunctionDoc(obj) if not inspect.isclass(obj) else FunctionDoc(obj, role="class")
    names = set()
    sections = ["Parameters", "Other Parameters"]
    if inspect.isclass(obj):
        sections.append("Attributes")
    for section in sections:
        for param in doc[section]:
            for name in param.name.split(","):
                names.add(name.strip().lstrip("*"))
    return names, doc


def _parameter_problems(name, obj):
    sig = _signature_names(obj)
    if sig is None:
        return []
    if not (obj.__doc__ or "").strip():
        return [f"{name}: no docstring"]
    documented, doc = _documented(obj)
    if inspect.isclass(obj) and not sig:
        return []
    missing = [p + n for p, n in sig if n not in documented]
    extra = [] if inspect.isclass(obj) else sorted(documented - {n for _, n in sig})
    problems = [f"{name}: parameter {m} not documented" for m in missing]
    problems += [f"{name}: documents {e}, which is not a parameter" for e in extra]
    return problems


def test_the_checker_finds_missing_and_extra_parameters():
    def good(a, b=1, *args, **kwargs):
        """Summary.

        Parameters
        ----------
        a, b : int
            Numbers.
        *args : object
            More.
        **kwargs : object
            Options.
        """

    def bad(a, c):
        """Summary.

        Parameters
        ----------
        a : int
        b : int
        """

    assert _parameter_problems("good", good) == []
    assert _parameter_problems("bad", bad) == ["bad: parameter c not documented",
                                               "bad: documents b, which is not a parameter"]
    assert _parameter_problems("none", lambda x: x) == ["none: no docstring"]


def test_public_callables_were_found():
    assert "unsteady_ss.aircraft._analysis.compare_models" in PUBLIC
    assert "unsteady_ss._record.Record.to_dict" in PUBLIC  # inherited by every record
    assert "unsteady_ss.lti._exponential.ExponentialModel.to_statespace" in PUBLIC
    assert len(PUBLIC) > 100


@pytest.mark.parametrize("name", sorted(PUBLIC))
def test_every_parameter_is_documented(name):
    assert _parameter_problems(name, PUBLIC[name]) == []


#: The first words a summary of a function or method may have: imperative verbs,
#: capitalised ("Return ...", "Build ...", not "Returns ...", "The ...", "Real modal
#: realisation ...", "Validated ..." or a formula). The verbs the package uses; a new
#: one is added here when a summary needs it.
IMPERATIVE_VERBS = frozenset({
    "Build", "Check", "Choose", "Classify", "Compare", "Compute", "Delay", "Design",
    "Estimate", "Find", "Fit", "Generate", "Give", "Interconnect", "Invert", "Make", "Mark",
    "Plot", "Predict", "Read", "Realise", "Reduce", "Refuse", "Return", "Run", "Shift",
    "Simulate", "Solve", "Split", "Tabulate", "Write", "Yield"})


def _sections(obj):
    _, doc = _documented(obj)
    return bool(doc["Examples"]), bool(doc["See Also"]), doc["Summary"]


@pytest.mark.parametrize("name", sorted(PUBLIC))
def test_every_public_callable_has_examples_and_see_also(name):
    examples, see_also, _ = _sections(PUBLIC[name])
    assert examples, f"{name} has no Examples section"
    assert see_also, f"{name} has no See Also section"


@pytest.mark.parametrize("name", sorted(PUBLIC))
def test_summary_is_one_imperative_line(name):
    obj = PUBLIC[name]
    _, _, summary = _sections(obj)
    assert len(summary) == 1, f"{name}: the summary is {len(summary)} lines"
    if inspect.isclass(obj):
        return
    first = summary[0].split()[0]
    assert first in IMPERATIVE_VERBS, (f"{name}: summary starts {first!r}, not an imperative "
                                       "verb of IMPERATIVE_VERBS")


@pytest.mark.parametrize("summary", ["Real modal realisation as a control.StateSpace.",
                                     "``z_{k+1} = Phi z_k``, for all samples.",
                                     "Validated sigma and tau.", "Returns the gain.",
                                     "return the gain.", "The gain."])
def test_the_summary_rule_refuses_what_is_no_imperative(summary):
    # Reference: summaries the package had (issue 21's audit) and the usual slips.
    assert summary.split()[0] not in IMPERATIVE_VERBS


#: Provenance and history, which live in git and the issues, not in the code a user
#: reads: issue numbers, and who found what where ("a user's review", "review of the
#: change", "the closing notes of the issue", "in session 12").
PROVENANCE = re.compile(r"\bissues? \d+|\breview(s|ers?|ed)?\b|\bclosing notes?\b"
                        r"|\bsessions?\b", re.IGNORECASE)


def test_no_issue_numbers_or_history_in_the_package_text():
    root = Path(unsteady_ss.__file__).parent
    hits = [f"{p.relative_to(root)}:{k}" for p in sorted(root.rglob("*.py"))
            for k, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1)
            if PROVENANCE.search(line)]
    assert hits == []


@pytest.mark.parametrize("line, history", [
    ("see the closing notes of the issue", True), ("(9e-9, review of the change)", True),
    ("up to twice, in a review", True), ("a user's review", True), ("issue 21", True),
    ("found in session 41", True), ("a reviewer's loops", True),
    ("the peak factor (up to twice)", False), ("the previous value", False)])
def test_the_history_pattern_finds_provenance(line, history):
    # Reference: the phrasings issue 21's audit found in the package, and plain text.
    assert bool(PROVENANCE.search(line)) == history


def documented_parameter_count():
    """Documented parameters of the public callables (the issue's count)."""
    return sum(len(_signature_names(obj) or ()) for obj in PUBLIC.values())


@pytest.mark.parametrize("name", NEED_EXAMPLES)
def test_main_functions_have_examples(name):
    obj = unsteady_ss
    for part in name.split(".")[1:]:
        obj = getattr(obj, part)
    if isinstance(obj, classmethod):
        obj = obj.__func__
    _, doc = _documented(obj)
    assert doc["Examples"], f"{name} has no Examples section"


def _listed_paper_modules():
    """The module names of the ``Modules`` section of ``unsteady_ss.paper``'s docstring."""
    paper = importlib.import_module("unsteady_ss.paper")
    section = paper.__doc__.split("Modules\n-------\n", 1)[1]
    return {line.split()[0] for line in section.splitlines() if line.strip()}


def test_the_paper_module_list_names_every_public_module_and_no_other():
    # Reference: the modules of the paper folder (pkgutil), public ones only; the list
    # lacked gust_figures, gust_plotting, identifiability and results (issue 21's audit).
    paper = importlib.import_module("unsteady_ss.paper")
    public = {info.name for info in pkgutil.iter_modules(paper.__path__)
              if not info.name.startswith("_")}
    listed = _listed_paper_modules()
    assert sorted(public - listed) == [], "public modules the list does not name"
    assert sorted(listed - public) == [], "names in the list that are no public module"
