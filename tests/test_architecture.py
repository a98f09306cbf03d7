"""The package's layering rule, checked on its source.

Layers (docs/architecture.md): ``cli -> {paper, commands} -> {aircraft ->
aero, identification} -> lti -> core``. Each module may import only its own
layer and the layers below it; ``identification`` never imports ``aero`` or
``aircraft``, ``aircraft`` never imports ``identification``, and ``paper``
and ``commands`` (the commands for a user's own files) never import each
other; the
top-level ``unsteady_ss/__init__.py`` (the curated public namespace) imports
the library layers but not ``paper`` (loaded lazily). :data:`ALLOWED` is the
true shape: every edge it allows is also used.

Layer namespaces: the modules of the library layers (``lti``, ``aero``,
``identification``, ``aircraft``) are private (a leading underscore) behind
their package's ``__init__``; a module of another layer imports the package
(``from ..aero import wagner``), never one of its modules. The ``paper``
layer's public modules (``experiment``, ``figures``, ...) are its chapters
and may be imported by name; its helpers are private too. The architecture
tree of ``docs/architecture.md`` names exactly the modules that exist.
Also checked: no import cycle between modules, no import inside a function
(imports are at module level, so a cycle cannot be dodged), no use of
another module's private names, no function longer than 100 lines.

The imports are read from the source with :mod:`ast`, not by importing the
package, so an edge is seen whether or not it is executed. The checkers are
tested on small made-up packages first: each must flag what it is for.
"""

from __future__ import annotations

import ast
import importlib
import inspect
from pathlib import Path

import pytest

import unsteady_ss

PACKAGE = "unsteady_ss"
ROOT = Path(unsteady_ss.__file__).resolve().parent

#: Layer -> the layers its modules may import (its own included).
ALLOWED = {
    "core": {"core"},
    "lti": {"core", "lti"},
    "aero": {"core", "lti", "aero"},
    "identification": {"core", "lti", "identification"},
    "aircraft": {"core", "lti", "aero", "aircraft"},
    "paper": {"core", "lti", "aero", "identification", "aircraft", "paper"},
    "commands": {"core", "identification", "aircraft", "commands"},
    "cli": {"cli", "paper", "commands"},
    "facade": {"facade", "lti", "aero", "identification", "aircraft"},
}
SUBPACKAGES = ("lti", "aero", "aircraft", "identification", "commands", "paper")
#: The layers whose modules are all private helpers behind the package.
LIBRARY_LAYERS = ("lti", "aero", "aircraft", "identification", "commands")
MAX_FUNCTION_LINES = 100


def layer_of(module):
    """The layer of a dotted module name inside the package."""
    parts = module.split(".")
    if parts == [PACKAGE]:
        return "facade"
    if parts[1] in SUBPACKAGES:
        return parts[1]
    if parts[1] == "cli":
        return "cli"
    return "core"


def module_name(path, root=ROOT, package=PACKAGE):
    rel = path.relative_to(root).with_suffix("")
    parts = [package, *rel.parts]
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def parse_package(root=ROOT, package=PACKAGE):
    """``{module: ast.Module}`` for every ``.py`` file under `root`."""
    return {module_name(p, root, package): ast.parse(p.read_text(encoding="utf-8"), str(p))
            for p in sorted(root.rglob("*.py"))}


def _resolve(module, node, is_package):
    """Absolute name of the module an ``ImportFrom`` node imports from."""
    if node.level == 0:
        return node.module
    base = module.split(".")
    if not is_package:
        base = base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def imports_of(module, tree, modules):
    """``[(imported module, [names], lineno, in_function)]`` of one module's imports.

    ``from pkg import name`` where ``pkg.name`` is itself a module counts as
    an import of that module.
    """
    is_package = any(m.startswith(module + ".") for m in modules)
    found = []

    def visit(node, in_function):
        for child in ast.iter_child_nodes(node):
            inside = in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef,
                                                       ast.Lambda))
            if isinstance(child, ast.Import):
                for alias in child.names:
                    found.append((alias.name, [], child.lineno, in_function))
            elif isinstance(child, ast.ImportFrom):
                source = _resolve(module, child, is_package)
                names = [a.name for a in child.names]
                found.append((source, names, child.lineno, in_function))
                for name in names:
                    if f"{source}.{name}" in modules:
                        found.append((f"{source}.{name}", [], child.lineno, in_function))
            visit(child, inside)

    visit(tree, False)
    return found


def internal_edges(trees):
    """``{module: {imported package module: first line}}`` (module-level imports)."""
    edges = {}
    for module, tree in trees.items():
        targets = edges.setdefault(module, {})
        for source, _, lineno, _ in imports_of(module, tree, trees):
            if source == PACKAGE or source.startswith(PACKAGE + "."):
                # importing a submodule runs its package __init__ first
                parts = source.split(".")
                for k in range(2, len(parts) + 1):
                    prefix = ".".join(parts[:k])
                    if prefix in trees and prefix != module and not module.startswith(prefix + "."):
                        targets.setdefault(prefix, lineno)
                if source == PACKAGE:
                    targets.setdefault(PACKAGE, lineno)
    return edges


def layer_violations(edges):
    """Edges that go to a layer the importing module may not use."""
    bad = []
    for module, targets in edges.items():
        here = layer_of(module)
        for target, lineno in targets.items():
            there = layer_of(target)
            if there == "facade" or there not in ALLOWED[here] - {"facade"}:
                bad.append(f"{module}:{lineno} imports {target} ({here} -> {there})")
    return bad


def layer_edges(edges):
    """``{layer: {layers its modules import}}`` (its own included), as used."""
    used = {}
    for module, targets in edges.items():
        here = layer_of(module)
        used.setdefault(here, {here})
        used[here].update(layer_of(t) for t in targets)
    return used


def namespace_violations(edges):
    """Imports of another layer's private module (outside it, only its package or,
    for ``paper``, its public modules)."""
    bad = []
    for module, targets in edges.items():
        here = layer_of(module)
        for target, lineno in targets.items():
            parts = target.split(".")
            there = layer_of(target)
            if there == here or len(parts) < 3 or there not in SUBPACKAGES:
                continue
            if there in LIBRARY_LAYERS or parts[2].startswith("_"):
                bad.append(f"{module}:{lineno} imports {target}: import {'.'.join(parts[:2])} "
                           "(the layer's namespace) instead")
    return bad


def public_helper_modules(trees):
    """Modules of the library layers whose names have no leading underscore."""
    return [m for m in trees
            if layer_of(m) in LIBRARY_LAYERS and len(m.split(".")) > 2
            and not m.split(".")[-1].startswith("_")]


def cycles(edges):
    """Import cycles between modules (each as a list of module names)."""
    found, state, stack = [], {}, []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for nxt in edges.get(node, {}):
            if state.get(nxt) == "open":
                found.append(stack[stack.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt)
        stack.pop()
        state[node] = "done"

    for node in sorted(edges):
        if node not in state:
            visit(node)
    return found


def function_level_imports(trees):
    return [f"{module}:{lineno} imports {source} inside a function"
            for module, tree in trees.items()
            for source, _, lineno, inside in imports_of(module, tree, trees) if inside]


def private_name_uses(trees):
    """``from other_module import _name`` and ``other_module._name`` uses."""
    bad = []
    for module, tree in trees.items():
        aliases = {}
        for source, names, lineno, _ in imports_of(module, tree, trees):
            if source == "__future__" or source == module:
                continue
            for name in names:
                if name.startswith("_") and not name.startswith("__"):
                    bad.append(f"{module}:{lineno} imports the private {source}.{name}")
        is_package = any(m.startswith(module + ".") for m in trees)
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                for alias in node.names:  # "import a.b.c" binds "a"
                    bound = alias.asname or alias.name.split(".")[0]
                    aliases[bound] = alias.name if alias.asname else bound
            elif isinstance(node, ast.ImportFrom):
                source = _resolve(module, node, is_package)
                for alias in node.names:
                    aliases[alias.asname or alias.name] = f"{source}.{alias.name}"
        for node in ast.walk(tree):
            root = _chain_root(node.value) if isinstance(node, ast.Attribute) else None
            if (root is not None and node.attr.startswith("_") and not node.attr.startswith("__")
                    and aliases.get(root, "").split(".")[0] == PACKAGE):
                bad.append(f"{module}:{node.lineno} uses the private {ast.unparse(node)}")
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                    and node.func.id in ("getattr", "setattr") and len(node.args) >= 2
                    and isinstance(node.args[1], ast.Constant)
                    and isinstance(node.args[1].value, str)
                    and node.args[1].value.startswith("_") and not node.args[1].value.startswith("__")
                    and _chain_root(node.args[0]) in aliases
                    and aliases[_chain_root(node.args[0])].split(".")[0] == PACKAGE):
                bad.append(f"{module}:{node.lineno} reaches the private {node.args[1].value} "
                           "by getattr")
    return bad


def _chain_root(node):
    """The name at the root of an attribute chain ``a.b.c`` (None if not a chain)."""
    while isinstance(node, ast.Attribute):
        node = node.value
    return node.id if isinstance(node, ast.Name) else None


def dynamic_imports(trees):
    """``importlib.import_module`` / ``__import__`` calls outside the top-level namespace.

    A layer that loads another module by name escapes the import check; only
    the facade (``unsteady_ss/__init__.py``, which loads ``paper`` lazily) may.
    """
    bad = []
    for module, tree in trees.items():
        if module in (PACKAGE, f"{PACKAGE}._optional"):  # the facade; optional packages
            continue
        for node in ast.walk(tree):
            if isinstance(node, ast.Call):
                func = node.func
                called = (func.attr if isinstance(func, ast.Attribute)
                          else func.id if isinstance(func, ast.Name) else "")
                if called in ("import_module", "__import__"):
                    bad.append(f"{module}:{node.lineno} loads a module by name ({called})")
    return bad


def _code_line_numbers(tree, source):
    """Line numbers holding code: not blank, not a comment, not in a docstring."""
    docs = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)) \
                and node.body and isinstance(node.body[0], ast.Expr) \
                and isinstance(node.body[0].value, ast.Constant) \
                and isinstance(node.body[0].value.value, str):
            docs.update(range(node.body[0].lineno, node.body[0].end_lineno + 1))
    return {k for k, line in enumerate(source.splitlines(), 1)
            if line.strip() and not line.strip().startswith("#") and k not in docs}


def long_functions(trees, limit=MAX_FUNCTION_LINES, sources=None):
    """Functions of more than `limit` code lines (docstrings, comments, blanks not counted)."""
    found = []
    for module, tree in trees.items():
        source = (sources or {}).get(module) or ast.unparse(tree)
        code = _code_line_numbers(tree, source) if sources else None
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                span = set(range(node.lineno, node.end_lineno + 1))
                n = len(span & code) if code is not None else len(span)
                if n > limit:
                    found.append(f"{module}:{node.lineno} {node.name} has {n} code lines")
    return found


# --- the checkers catch what they are for (made-up packages) -----------------

def _fake_package(tmp_path, files):
    root = tmp_path / PACKAGE
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    return parse_package(root)


def test_layer_check_flags_an_upward_and_a_sideways_edge(tmp_path):
    trees = _fake_package(tmp_path, {
        "__init__.py": "", "_validation.py": "", "lti/__init__.py": "",
        "lti/blocks.py": "from ..aero import wagner\n",  # lti -> aero: upward
        "aero/__init__.py": "", "aero/wagner.py": "from .._validation import as_int\n",
        "identification/__init__.py": "",
        "identification/estimator.py": "from ..aircraft.units import FOOT\n",  # sideways
        "aircraft/__init__.py": "", "aircraft/units.py": "FOOT = 0.3048\n",
    })
    bad = layer_violations(internal_edges(trees))
    assert any("unsteady_ss.lti.blocks" in b and "lti -> aero" in b for b in bad)
    assert any("identification -> aircraft" in b for b in bad)
    assert not any("aero.wagner" in b.split(" imports")[0] for b in bad)


def test_layer_check_flags_an_import_of_the_facade_from_a_layer(tmp_path):
    trees = _fake_package(tmp_path, {
        "__init__.py": "from .lti.blocks import x\n", "lti/__init__.py": "",
        "lti/blocks.py": "import unsteady_ss\nx = 1\n",
    })
    bad = layer_violations(internal_edges(trees))
    assert any("lti -> facade" in b for b in bad)


def test_cycle_check_finds_a_two_module_cycle(tmp_path):
    trees = _fake_package(tmp_path, {
        "__init__.py": "", "lti/__init__.py": "",
        "lti/exponential.py": "from .blocks import y\nx = 1\n",
        "lti/blocks.py": "from .exponential import x\ny = 2\n",
    })
    found = cycles(internal_edges(trees))
    assert any({"unsteady_ss.lti.exponential", "unsteady_ss.lti.blocks"} <= set(c) for c in found)


def test_function_import_private_name_and_length_checks_flag_their_cases(tmp_path):
    body = "\n".join(f"    y = {i}" for i in range(MAX_FUNCTION_LINES))
    trees = _fake_package(tmp_path, {
        "__init__.py": "", "_validation.py": "def _describe(v):\n    return v\n",
        "lti/__init__.py": "",
        "lti/blocks.py": ("from .._validation import _describe\n"
                          "from .. import _validation\n"
                          "def f():\n    from . import exponential\n    return _validation._describe(1)\n"
                          f"def g():\n{body}\n"),
        "lti/exponential.py": "",
    })
    assert any("inside a function" in b for b in function_level_imports(trees))
    private = private_name_uses(trees)
    assert any("imports the private unsteady_ss._validation._describe" in b for b in private)
    assert any("uses the private _validation._describe" in b for b in private)
    assert [b for b in long_functions(trees) if " g has " in b]
    # docstrings, comments and blank lines do not count: 100 code lines (def included) pass
    doc = '    """' + "\n".join(["line"] * 150) + '"""\n'
    source = f"def h():\n{doc}" + "\n".join(f"    y = {i}  # note" for i in range(99)) + "\n"
    h = ast.parse(source)
    assert long_functions({"m": h}, sources={"m": source}) == []
    more = source + "    y = 100\n"
    assert long_functions({"m": ast.parse(more)}, sources={"m": more}) == [
        "m:1 h has 101 code lines"]


def test_private_names_through_chains_and_getattr_and_dynamic_imports_are_flagged(tmp_path):
    # Review finding: unsteady_ss.lti.blocks._X, lti.blocks._X, getattr(mod, "_X") and
    # importlib.import_module("unsteady_ss.paper") inside a layer went unseen.
    trees = _fake_package(tmp_path, {
        "__init__.py": "import importlib\ndef __getattr__(n):\n    return importlib.import_module(n)\n",
        "lti/__init__.py": "", "lti/blocks.py": "_X = 1\n",
        "aero/__init__.py": "",
        "aero/wagner.py": ("import importlib\nimport unsteady_ss.lti.blocks\nfrom .. import lti\n"
                           "a = unsteady_ss.lti.blocks._X\nb = lti.blocks._X\n"
                           "c = getattr(lti.blocks, '_X')\n"
                           "def f():\n    return importlib.import_module('unsteady_ss.paper')\n"),
    })
    private = private_name_uses(trees)
    assert sum("unsteady_ss.aero.wagner" in b for b in private) == 3
    dynamic = dynamic_imports(trees)
    assert len(dynamic) == 1 and dynamic[0].startswith("unsteady_ss.aero.wagner:8")


# --- the package itself ------------------------------------------------------

TREES = parse_package()
EDGES = internal_edges(TREES)
SOURCES = {module_name(p): p.read_text(encoding="utf-8") for p in sorted(ROOT.rglob("*.py"))}


def test_package_has_every_layer():
    assert {layer_of(m) for m in TREES} == set(ALLOWED)


def test_package_imports_follow_the_layers():
    assert layer_violations(EDGES) == []


def test_allowed_table_is_the_true_shape():
    # every allowed edge is used: the table documents the package, not a wish
    assert layer_edges(EDGES) == ALLOWED


def test_other_layers_import_only_a_layer_namespace():
    assert namespace_violations(EDGES) == []


def test_library_layer_modules_are_private():
    assert public_helper_modules(TREES) == []


def test_namespace_check_flags_a_private_module_of_another_layer(tmp_path):
    trees = _fake_package(tmp_path, {
        "__init__.py": "", "lti/__init__.py": "from ._blocks import x\n", "lti/_blocks.py": "x = 1\n",
        "aero/__init__.py": "", "aero/_wagner.py": "from ..lti._blocks import x\nfrom ..lti import x\n",
        "aero/helpers.py": "", "paper/__init__.py": "", "paper/figures.py": "",
        "paper/_records.py": "", "cli.py": "from .paper import figures\nfrom .paper._records import y\n",
    })
    edges = internal_edges(trees)
    bad = namespace_violations(edges)
    assert any(b.startswith("unsteady_ss.aero._wagner:1 imports unsteady_ss.lti._blocks") for b in bad)
    assert any(b.startswith("unsteady_ss.cli:2 imports unsteady_ss.paper._records") for b in bad)
    assert not any("paper.figures" in b for b in bad)
    assert public_helper_modules(trees) == ["unsteady_ss.aero.helpers"]
    assert layer_edges(edges)["aero"] == {"aero", "lti"}


ARCHITECTURE_PAGE = Path(__file__).resolve().parents[1] / "docs" / "architecture.md"
TREE_FENCE = "```text\nunsteady_ss/\n"


def architecture_tree(text):
    """The module paths that the architecture tree of `text` (the docs page) names."""
    assert text.count(TREE_FENCE) == 1, "the page holds one ```text block opening with unsteady_ss/"
    block = text.split(TREE_FENCE, 1)[1].split("```", 1)[0]
    found, folder = set(), None
    for line in block.splitlines():
        stripped = line.strip()
        if not stripped:
            continue
        indent = len(line) - len(line.lstrip())
        first = stripped.split()[0]
        if indent == 2 and first.endswith("/"):
            folder = first.rstrip("/")
            words = stripped.split()[1:]
        else:
            if indent == 2:
                folder = None
            words = stripped.split()
        for word in words:
            word = word.strip("(),;")
            if word.endswith(".py"):
                found.add(word if folder is None else f"{folder}/{word}")
    return found


def test_the_tree_reader_sees_folders_and_shared_lines_and_misses_what_is_absent():
    page = ("# Architecture\n\n" + TREE_FENCE + "  __init__.py  the namespace\n"
            "  lti/         toolkit\n    _blocks.py  blocks\n    a.py  b.py  two on a line\n"
            "  cli.py       the command line\n```\n\n```text\nnot/a.py\n```\n")
    assert architecture_tree(page) == {"__init__.py", "lti/_blocks.py", "lti/a.py", "lti/b.py",
                                       "cli.py"}
    modules = {"__init__.py", "lti/_blocks.py", "lti/a.py", "lti/b.py", "cli.py", "lti/c.py"}
    assert architecture_tree(page) != modules  # a module without its line is caught
    with pytest.raises(AssertionError, match="one ```text block"):
        architecture_tree("# Architecture\n\nno tree\n")


def test_architecture_page_tree_names_every_module():
    modules = {str(p.relative_to(ROOT)) for p in ROOT.rglob("*.py")}
    assert architecture_tree(ARCHITECTURE_PAGE.read_text(encoding="utf-8")) == modules


def test_package_has_no_import_cycle():
    assert cycles(EDGES) == []


def test_package_has_no_function_level_import():
    assert function_level_imports(TREES) == []


def test_package_uses_no_private_name_of_another_module():
    assert private_name_uses(TREES) == []


def test_package_loads_no_module_by_name_outside_the_namespace():
    assert dynamic_imports(TREES) == []


def test_package_functions_are_at_most_100_code_lines():
    assert long_functions(TREES, sources=SOURCES) == []


def _commented_constants():
    """Names assigned at module level right under a ``#:`` documentation comment."""
    out = set()
    for module, tree in TREES.items():
        path = ROOT.parent.joinpath(*module.split("."))
        path = path / "__init__.py" if path.is_dir() else path.with_suffix(".py")
        lines = path.read_text(encoding="utf-8").splitlines()
        for node in tree.body:
            if (isinstance(node, (ast.Assign, ast.AnnAssign)) and node.lineno >= 2
                    and lines[node.lineno - 2].lstrip().startswith("#:")):
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                out.update(t.id for t in targets if isinstance(t, ast.Name))
    return out


@pytest.mark.parametrize("module", ["unsteady_ss", *(f"unsteady_ss.{p}" for p in SUBPACKAGES)])
def test_namespace_all_is_sorted_and_documented(module):
    # functions and classes need a docstring; constants a "#:" comment
    mod = importlib.import_module(module)
    names = list(getattr(mod, "__all__", []))
    assert names == sorted(names)
    commented = _commented_constants()
    undocumented = []
    for name in names:
        obj = getattr(mod, name)
        if inspect.isroutine(obj) or inspect.isclass(obj):
            if not (inspect.getdoc(obj) or "").strip():
                undocumented.append(name)
        elif name not in commented:
            undocumented.append(name)
    assert undocumented == []


def test_dir_of_the_package_lists_the_lazily_loaded_names_and_each_loads():
    # the reference: the module or attribute each lazy name stands for, imported directly
    listed = dir(unsteady_ss)
    assert listed == sorted(listed) and {"paper", "jones_elliptic_wing", "navion"} <= set(listed)
    for name, (module_name, attribute) in unsteady_ss._LAZY.items():
        module = importlib.import_module(module_name)
        assert name in listed
        assert getattr(unsteady_ss, name) is (module if attribute is None else getattr(module, attribute))
