"""Sphinx configuration of the unsteady_ss documentation.

Build: ``python -m sphinx -W --keep-going -b html docs docs/_build/html``
(``pip install ".[docs]"`` first). The API reference and the copies of the
notebooks are generated here at every build: ``api.rst`` and one page per
layer (``api_aircraft.rst``, ... ``api_paper.rst``), from
``unsteady_ss.__all__``, each layer's ``__all__`` and the ``paper`` modules'
``__all__``, so that every public name appears without a hand-kept list;
each layer's page opens with the guide of the layer's ``__init__``
docstring. The notebooks and the gallery are executed at build time
(myst-nb). A constant is documented by the ``#:`` comment of the module that
defines it.

The build works offline, as CI's machine does (no network but the package
registries):

* **Cross-references to Python, numpy, scipy, matplotlib, python-control
  and pandas** (intersphinx) read small local inventories,
  ``_inventories/*.inv``, written by ``_inventories/make_inventories.py``:
  no PyPI package we found ships these projects' ``objects.inv``
  (``intersphinx-registry`` has their URLs only; Debian's doc packages cover
  Python and scipy, not numpy, matplotlib or python-control), and they
  cannot be downloaded at build time. Each lists the external names these pages
  refer to, at the URL its project's documentation gives it online (the
  base URLs of ``intersphinx_mapping`` below), so the links work on a
  machine with a browser and a network. A name the docs start to use is
  added there; ``nitpicky`` below fails the build until it is.
* **Math** is rendered by MathJax 3, bundled by the ``sphinx-mathjax-offline``
  package into ``_static/mathjax`` of the build, not loaded from a CDN.

``nitpicky = True``: every cross-reference must resolve (with ``-W``, a
broken one fails the build).
"""

import functools
import importlib
import inspect
import pkgutil
import shutil
from pathlib import Path

import matplotlib
from sphinx.errors import PycodeError
from sphinx.pycode import ModuleAnalyzer
from sphinx.util.inspect import object_description
from sphinx.util.nodes import make_refnode

matplotlib.use("Agg")

import unsteady_ss  # noqa: E402
from unsteady_ss import cli  # noqa: E402

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
PACKAGE = Path(unsteady_ss.__file__).resolve().parent

project = "unsteady_ss"
author = "unsteady_ss developers"
copyright = "unsteady_ss developers"  # noqa: A001 (Sphinx's name)
release = version = unsteady_ss.__version__

extensions = [
    "myst_nb",
    "numpydoc",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.intersphinx",
    "sphinx.ext.mathjax",
    "sphinx-mathjax-offline",  # MathJax in _static/mathjax: math renders offline
]
templates_path = ["_templates"]
exclude_patterns = ["_build", "**.ipynb_checkpoints", "generated/README.md", "_inventories"]
source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}

autosummary_generate = True
autodoc_default_options = {"members": False}  # members: the class template
numpydoc_show_class_members = False  # autodoc documents them (the class template)
numpydoc_class_members_toctree = False
numpydoc_attributes_as_param_list = True
# The types of Parameters and Returns are links, but only the names of
# numpydoc_xref_aliases (numpydoc's own: None, bool, ndarray, ...; below:
# the package's classes and the other projects' types): the rest of a type's
# words ("float, shape (n,)", "optional") stay text
numpydoc_xref_param_type = True
numpydoc_xref_ignore = "all"
# The types are the numpydoc Parameters' (the package's convention); the
# annotations of a record's fields (``Annotated[numpy.ndarray, NDim(2)]``)
# are the codec's, not a reader's
autodoc_typehints = "none"

nitpicky = True
# What cannot be a link: names that no documentation indexes.
nitpick_ignore = []

_INVENTORIES = HERE / "_inventories"
# {name: (online base URL, local inventory)}; the inventories are written by
# _inventories/make_inventories.py (see the module docstring)
intersphinx_mapping = {
    "python": ("https://docs.python.org/3/", str(_INVENTORIES / "python.inv")),
    "numpy": ("https://numpy.org/doc/stable/", str(_INVENTORIES / "numpy.inv")),
    "scipy": ("https://docs.scipy.org/doc/scipy/", str(_INVENTORIES / "scipy.inv")),
    "matplotlib": ("https://matplotlib.org/stable/", str(_INVENTORIES / "matplotlib.inv")),
    "control": ("https://python-control.readthedocs.io/en/stable/",
                str(_INVENTORIES / "control.inv")),
    "pandas": ("https://pandas.pydata.org/docs/", str(_INVENTORIES / "pandas.inv")),
}
intersphinx_timeout = 1  # local files only: nothing to wait for

myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3
nb_execution_mode = "force"  # the notebooks are stored without outputs
nb_execution_timeout = 900
nb_execution_raise_on_error = True
nb_merge_streams = True

html_theme = "alabaster"
html_title = "unsteady_ss"
html_static_path = []

#: The other projects' types that the docstrings name by their short names.
EXTERNAL_TYPES = {
    "StateSpace": "control.StateSpace", "TimeResponseData": "control.TimeResponseData",
    "FrequencyResponseData": "control.FrequencyResponseData",
    "ControlPlot": "control.ControlPlot", "LinearICSystem": "control.LinearICSystem",
    "TimeResponseList": "control.TimeResponseList",
    "Axes": "matplotlib.axes.Axes", "Figure": "matplotlib.figure.Figure",
    "Line2D": "matplotlib.lines.Line2D", "DataFrame": "pandas.DataFrame",
    "Series": "pandas.Series", "Path": "pathlib.Path", "Generator": "numpy.random.Generator",
    "Executor": "concurrent.futures.Executor", "Mapping": "collections.abc.Mapping",
}

#: The private modules whose docstrings a public docstring cites (their
#: equations): shown in full on their layer's page.
MODULE_NOTES = {"identification": ("unsteady_ss.identification._reconstruction",
                                   "unsteady_ss.identification._filter_error"),
                "aircraft": ("unsteady_ss.aircraft._lateral", "unsteady_ss.aircraft._lateral_modes")}

#: The layers, in the order of their pages (the API reference's table of contents).
LAYERS = ("aircraft", "aero", "identification", "lti", "core", "commands", "paper")
#: The title of each layer's page (before its namespace).
LAYER_TITLES = {"aircraft": "Aircraft and their models", "aero": "Unsteady aerodynamics",
                "identification": "System identification", "lti": "The LTI toolkit",
                "commands": "The commands for your own aircraft and data",
                "paper": "The paper's reproduction"}
#: The names of the private core modules that a user meets without importing
#: them (documented on the core page): the types records are made of, the
#: codec's schema and validator, the reading of a ``time_base`` argument.
CORE_NAMES = ("unsteady_ss._record.Record", "unsteady_ss._frozen.ReadOnlyDict",
              "unsteady_ss._record.Encoding", "unsteady_ss._record.NDim",
              "unsteady_ss._record.json_schema", "unsteady_ss._record.validate",
              "unsteady_ss._record.not_written", "unsteady_ss._timebase.as_time_base")


def _paper_modules():
    paper = importlib.import_module("unsteady_ss.paper")
    return [importlib.import_module(info.name)
            for info in pkgutil.iter_modules(paper.__path__, "unsteady_ss.paper.")
            if not info.name.rsplit(".", 1)[1].startswith("_")]  # private helpers: no API


def _layer_of_module(module):
    """``"aero"`` of ``unsteady_ss.aero._x``; ``"core"`` of ``unsteady_ss._timebase``."""
    part = module.split(".")[1]
    return "core" if part.startswith("_") else part


def _layer_of(name):
    """The layer that defines the public name ``unsteady_ss.<name>``."""
    obj = getattr(unsteady_ss, name)
    if inspect.isclass(obj) or inspect.isroutine(obj):
        return _layer_of_module(obj.__module__)
    return _layer_of_module(_constant_comments()[(name, id(obj))][0])  # a constant


def _guide(module):
    """reST of a layer's ``__init__`` docstring: its text, then its modules as a list.

    The docstring's ``Modules`` section is a two-column plain-text list
    (``name  what it holds``, continuation lines indented): it becomes a
    bullet list.
    """
    lines = inspect.getdoc(module).splitlines()
    summary, body = lines[0], lines[1:]
    heading = next((i for i, line in enumerate(body) if line.startswith("Modules")), len(body))
    text, entries = body[:heading], []
    for line in body[heading + 2:]:
        if line[:1].strip() and line.strip():
            name, _, what = line.partition(" ")
            entries.append([f"``{name}``", what.strip()])
        elif line.strip() and entries:
            entries[-1].append(line.strip())
        elif not line.strip():
            break
    rest = body[heading + 2 + sum(len(e) - 1 for e in entries) + len(entries):]
    out = [summary, "", *text]
    if entries:
        out += ["", f".. rubric:: {body[heading]}", ""]
        out += [f"* {e[0]}: {' '.join(e[1:])}" for e in entries]
    return out + ["", *rest, ""]


def _autosummary(module, names):
    return [f".. currentmodule:: {module}", "", ".. autosummary::",
            "   :toctree: generated", "", *(f"   {name}" for name in names), ""]


def _title(text, char):
    return [text, char * len(text), ""]


def _layer_page(layer, top_names):
    """reST of one layer's page: the guide, the names of ``unsteady_ss``, the layer's own."""
    if layer == "core":
        return _core_page(top_names)
    if layer == "paper":
        return _paper_page()
    module = importlib.import_module(f"unsteady_ss.{layer}")
    own = sorted(set(module.__all__) - set(unsteady_ss.__all__))
    lines = [*_title(f"{LAYER_TITLES[layer]}: ``unsteady_ss.{layer}``", "="),
             f".. py:module:: unsteady_ss.{layer}", "", ".. currentmodule:: unsteady_ss", "",
             *_guide(module)]
    if top_names:
        lines += [*_title("Names of the package namespace", "-"),
                  f"Importable from ``unsteady_ss`` (and from ``unsteady_ss.{layer}``).", "",
                  *_autosummary("unsteady_ss", top_names)]
    if own:
        lines += [*_title("Names of the layer only", "-"),
                  f"Importable from ``unsteady_ss.{layer}``: the layer's own tools and constants.",
                  "", *_autosummary(f"unsteady_ss.{layer}", own)]
    for path in MODULE_NOTES.get(layer, ()):
        lines += [*_title(f"Notes of ``{path}``", "-"), f".. automodule:: {path}",
                  "   :no-members:", ""]
    if layer == "commands":  # the command line that runs them
        lines += [*_title("``unsteady_ss.cli``", "-"), ".. automodule:: unsteady_ss.cli",
                  "   :no-members:", "", *_autosummary("unsteady_ss.cli", sorted(cli.__all__))]
    return lines + _defaults_section(layer)


def _in_paper_module_all(where):
    """Whether ``unsteady_ss.paper.<module>.<name>`` is in its module's ``__all__`` (documented)."""
    module, name = where.rsplit(".", 1)
    return (module.startswith("unsteady_ss.paper.") and not module.split(".")[-1].startswith("_")
            and name in importlib.import_module(module).__all__)


def _defaults_section(layer):
    """The ``#:`` constants of a layer's private modules: the defaults its docstrings cite."""
    exported = set(unsteady_ss.__all__)
    if layer not in ("core", "paper"):
        exported |= set(importlib.import_module(f"unsteady_ss.{layer}").__all__)
    paths = sorted(where for (name, _), (where, _) in _constant_comments().items()
                   if _layer_of_module(where) == layer and name not in exported
                   and not name.startswith("_")
                   and not _in_paper_module_all(where))
    if not paths:
        return []
    lines = [*_title("Defaults and tolerances", "-"),
             "The constants of the layer's private modules that its functions use as",
             "defaults, limits and tolerances (each defined once, where it is used).", ""]
    for path in paths:
        lines += [f".. autodata:: {path}", "   :no-value:", ""]
    return lines


def _core_page(top_names):
    lines = [*_title("Core: the private modules beneath the layers", "="),
             ".. currentmodule:: unsteady_ss", "",
             "The private modules every layer builds on (``unsteady_ss/_*.py``):",
             "the argument validators, the defaults and tolerances, the time bases, the",
             "thread limits, read-only mappings and the record codec. A user meets",
             "them through the names below: the time base of a model, and the types",
             "every record and result is made of.", ""]
    lines += [*_title("Time bases", "-"), "Importable from ``unsteady_ss`` and ``unsteady_ss.lti``.",
              "", *_autosummary("unsteady_ss", top_names)]
    lines += [*_title("Records, and the reading of a time base", "-"),
              "Not imported by a user: the base class of every record (``to_dict``,",
              "``from_dict``, ``save``, ``load``), the read-only mapping that",
              "records hold, the codec's schema and validator (of a published",
              "document such as ``results.json``), and how a factory reads its",
              "``time_base`` argument.", "",
              ".. automodule:: unsteady_ss._record", "   :no-members:", ""]
    for path in CORE_NAMES:
        module, name = path.rsplit(".", 1)
        lines += _autosummary(module, [name])
    return lines + _defaults_section("core")


def _paper_page():
    top = [getattr(unsteady_ss, name) for name in unsteady_ss.__all__]
    paper = importlib.import_module("unsteady_ss.paper")
    lines = [*_title(f"{LAYER_TITLES['paper']}: ``unsteady_ss.paper``", "="),
             ".. py:module:: unsteady_ss.paper", "",
             *_guide(paper)]
    for m in _paper_modules():
        # a paper module's re-export of a name of the package namespace is left out
        names = sorted(n for n in getattr(m, "__all__", ())
                       if not any(getattr(m, n) is obj for obj in top))
        lines += [*_title(f"``{m.__name__}``", "-"), f".. automodule:: {m.__name__}",
                  "   :no-members:", ""]
        if names:
            lines += _autosummary(m.__name__, names)
    return lines + _defaults_section("paper")


def _xref_aliases():
    """``{type word: target}``: each documented class by its short and its full name."""
    aliases = dict(EXTERNAL_TYPES) | {full: full for full in EXTERNAL_TYPES.values()}
    documented = {f"unsteady_ss.{n}": getattr(unsteady_ss, n) for n in unsteady_ss.__all__}
    for layer in ("aero", "aircraft", "identification", "lti", "commands"):
        module = importlib.import_module(f"unsteady_ss.{layer}")
        documented |= {f"unsteady_ss.{layer}.{n}": getattr(module, n) for n in module.__all__
                       if n not in unsteady_ss.__all__}
    top = {id(obj) for obj in documented.values()}
    for m in _paper_modules():
        documented |= {f"{m.__name__}.{n}": getattr(m, n) for n in getattr(m, "__all__", ())
                       if id(getattr(m, n)) not in top}
    documented |= {path: getattr(importlib.import_module(path.rsplit(".", 1)[0]),
                                 path.rsplit(".", 1)[1]) for path in CORE_NAMES}
    short = {}
    for full, obj in documented.items():
        if inspect.isclass(obj):
            aliases[full] = full
            short.setdefault(full.rsplit(".", 1)[1], []).append(full)
    # a short name that two classes share links to neither
    return aliases | {name: fulls[0] for name, fulls in short.items() if len(fulls) == 1}


def _write(path, lines):
    text = "\n".join(lines)
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def _write_api():
    """``api.rst`` and ``api_<layer>.rst``: every public name, on its layer's page."""
    by_layer = {layer: [] for layer in LAYERS}
    for name in sorted(unsteady_ss.__all__):
        by_layer[_layer_of(name)].append(name)
    _write(HERE / "api.rst", [
        *_title("API reference", "="), ".. py:module:: unsteady_ss", "",
        "One page per layer, from the top down: each layer imports only the layers",
        "below it (``paper`` imports ``aircraft``, which imports ``aero`` and",
        "``identification``; all of them import ``lti`` and the core). Every name of the",
        "library layers is importable from ``unsteady_ss`` itself",
        "(``from unsteady_ss import longitudinal_model``); a layer's own tools from",
        "its namespace (``from unsteady_ss.identification import Covariance``); the",
        "``paper`` layer from its modules. Generated by ``docs/conf.py`` from the",
        "``__all__`` lists at each build.", "",
        ".. toctree::", "   :maxdepth: 2", "", *(f"   api_{layer}" for layer in LAYERS), ""])
    for layer in LAYERS:
        _write(HERE / f"api_{layer}.rst", _layer_page(layer, by_layer[layer]))


def _copy_notebooks():
    target = HERE / "notebooks"
    target.mkdir(exist_ok=True)
    for notebook in sorted((ROOT / "notebooks").glob("*.ipynb")):
        shutil.copyfile(notebook, target / notebook.name)


@functools.cache
def _constant_comments():
    """``{(name, id(value)): (where, doc lines)}`` of the constants with a ``#:`` comment.

    The constants of ``unsteady_ss.__all__`` are documented where they are
    defined, by ``#:`` comments in the layer's module; autodoc looks for
    them in ``unsteady_ss/__init__.py`` only, which re-exports them, and
    would show the docstring of the value's type instead (a ``ReadOnlyDict``,
    a ``Path``).
    """
    found = {}
    for info in pkgutil.walk_packages(unsteady_ss.__path__, "unsteady_ss."):
        module = importlib.import_module(info.name)
        try:
            comments = ModuleAnalyzer.for_module(info.name).find_attr_docs()
        except PycodeError:  # a module without source: no comments
            continue
        for (scope, name), lines in comments.items():
            if scope == "" and name in vars(module):
                found.setdefault((name, id(vars(module)[name])),
                                 (f"{info.name}.{name}", list(lines)))
    return found


#: A constant's value is shown when its description is at most this long.
VALUE_CHARS = 300


def _value_text(obj):
    """The value of a constant as shown: a path of the package relative to it."""
    if isinstance(obj, Path) and obj.resolve().is_relative_to(PACKAGE):
        # not the build machine's absolute path: where it is in any installation
        return f"``unsteady_ss/{obj.resolve().relative_to(PACKAGE).as_posix()}`` (in the package)"
    text = object_description(obj)
    return f"``{text}``" if len(text) <= VALUE_CHARS and "`" not in text else None


def _constant_docstring(app, what, name, obj, options, lines):
    """Give a re-exported constant the ``#:`` comment of the module that defines it, and its value."""
    if what != "data" or not name.startswith("unsteady_ss."):
        return
    found = _constant_comments().get((name.rsplit(".", 1)[1], id(obj)))
    # a comment that continues the one before ("... and as an ExponentialModel")
    # says less than the value's own docstring: that is kept
    if found and found[0] != name and not found[1][0].startswith("..."):
        lines[:] = [*found[1], ""]
    value = _value_text(obj)
    if value:
        lines += [f"**Value:** {value}", ""]


def _defined_in_package(obj):
    """Whether a class member is the package's own (not a builtin's or stdlib's)."""
    # a property's getter, a cached_property's function, a classmethod's function
    target = next((getattr(obj, a) for a in ("fget", "func", "__func__") if hasattr(obj, a)), obj)
    return (getattr(inspect.unwrap(target), "__module__", None) or "").startswith("unsteady_ss")


def _skip_foreign_member(app, what, name, obj, skip, options):
    """Leave out the members a class inherits from Python (tuple's ``count``, ...).

    The class template documents inherited members (a record's ``save`` and
    ``to_dict`` are its base class's), but only the package's own.
    """
    if what == "class" and (inspect.isroutine(obj) or isinstance(obj, property | functools.cached_property)) \
            and not _defined_in_package(obj):
        return True
    return None


def _same_object(path, documented):
    """Whether the dotted ``path`` names the very object documented as ``documented``."""
    def find(dotted):
        parts = dotted.split(".")
        for i in range(len(parts), 0, -1):
            try:
                obj = importlib.import_module(".".join(parts[:i]))
            except ImportError:
                continue
            try:
                return functools.reduce(getattr, parts[i:], obj)
            except AttributeError:
                return None
        return None
    found = find(path)
    return found is not None and found is find(documented)


def _resolve_short_name(app, env, node, contnode):
    """Resolve a package reference by the documented object it unambiguously means.

    Two forms that Python's domain does not resolve by itself:

    * a re-exported name by another of its import paths: a layer's
      ``unsteady_ss.identification.output_error`` is the documented
      ``unsteady_ss.output_error`` (checked to be the same object);
    * a short name, ``Covariance`` or ``SAVGOL_WINDOW``, written in a module
      whose documented namespace is another (``unsteady_ss``): the one
      documented object whose dotted name ends in it, as Python's domain does
      for a reference written ``.Covariance``. Two candidates: unresolved
      (the build fails, the docstring must say which).
    """
    if node.get("refdomain") != "py":
        return None
    target = node["reftarget"]
    head = target.split(".", 1)[0]
    domain = env.get_domain("py")
    if "." in target and head != "unsteady_ss" and not any(
            name.endswith("." + head) for name in domain.objects):
        return None  # another project's name: intersphinx's
    allowed = set(domain.objtypes_for_role(node["reftype"]) or ())
    parts = target.split(".")
    for start in range(len(parts)):
        tail = ".".join(parts[start:])
        matches = [name for name, entry in domain.objects.items()
                   if (name == tail or name.endswith("." + tail)) and entry.objtype in allowed
                   and not entry.aliased]
        if start and head == "unsteady_ss":
            matches = [name for name in matches if _same_object(target, name)]
        if len(matches) == 1:
            entry = domain.objects[matches[0]]
            return make_refnode(app.builder, node["refdoc"], entry.docname, entry.node_id,
                                contnode, matches[0])
        if matches:
            return None
    return None


def setup(app):
    """Connect the constants' docstrings (before numpydoc reads them), the member filter and
    the references by short names."""
    app.connect("autodoc-process-docstring", _constant_docstring, priority=100)
    app.connect("autodoc-skip-member", _skip_foreign_member)
    app.connect("missing-reference", _resolve_short_name, priority=900)  # after intersphinx


_write_api()
_copy_notebooks()
numpydoc_xref_aliases = _xref_aliases()
