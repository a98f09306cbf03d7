"""Shape of the package's code: the checking share, validator visits, exports, longest function.

Prints four figures of the package's structure (not timings):

* **checking share**: the fraction of code lines (tokens other than comments,
  docstrings excluded) that are argument checking, by this classifier: a
  ``raise`` with its guarding ``if`` (a body of at most two statements), a
  statement whose value is a call of a validator (a name starting ``as_``,
  ``check``, ``require_`` or ``validate``, or holding ``check``, or
  ``plausible``), and the whole bodies of functions so named. python-control
  0.10's own library scores 12.5 % by the same rules;
* **validator visits per model build**: calls into ``unsteady_ss._validation``
  from outside it while one unsteady longitudinal model of the Navion is
  built from given fits (and one quasi-steady model), counted with
  ``sys.setprofile``;
* **names exported per layer**: ``len(__all__)`` of ``unsteady_ss`` and of each
  layer's namespace;
* **the longest function** in code lines (docstrings, comments and blank
  lines excluded: the 100-line rule of the architecture test counts these).

Run: ``python benchmarks/code_shape.py [--package DIR]``.
"""

import argparse
import ast
import collections
import importlib
import io
import sys
import tokenize
from pathlib import Path

HERE = Path(__file__).resolve().parent
PACKAGE = HERE.parent / "unsteady_ss"


def is_check_name(name):
    """Whether a function or call name is a validator's (the classifier's rule)."""
    name = name.lstrip("_")
    return (name.startswith(("as_", "check", "require_", "validate")) or "check" in name
            or name == "plausible")


def _call_name(node):
    f = node.func
    return f.id if isinstance(f, ast.Name) else (f.attr if isinstance(f, ast.Attribute) else "")


def code_lines(source):
    """Line numbers that hold a token other than a comment or layout."""
    skip = (tokenize.COMMENT, tokenize.NL, tokenize.NEWLINE, tokenize.INDENT, tokenize.DEDENT,
            tokenize.ENDMARKER)
    lines = set()
    for tok in tokenize.generate_tokens(io.StringIO(source).readline):
        if tok.type not in skip:
            lines.update(range(tok.start[0], tok.end[0] + 1))
    return lines


def docstring_lines(tree):
    """Line numbers of every module, class and function docstring."""
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)) \
                and node.body and isinstance(node.body[0], ast.Expr) \
                and isinstance(node.body[0].value, ast.Constant) \
                and isinstance(node.body[0].value.value, str):
            out.update(range(node.body[0].lineno, node.body[0].end_lineno + 1))
    return out


def checking_lines(tree):
    """Line numbers the classifier counts as checking."""
    found = set()
    for node in ast.walk(tree):
        span = None
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and is_check_name(node.name):
            span = node
        elif isinstance(node, ast.If) and len(node.body) <= 2 \
                and any(isinstance(s, ast.Raise) for s in node.body):
            span = node
        elif isinstance(node, ast.Raise):
            span = node
        elif isinstance(node, (ast.Expr, ast.Assign, ast.AnnAssign, ast.Return)) \
                and isinstance(getattr(node, "value", None), ast.Call) \
                and is_check_name(_call_name(node.value)):
            span = node
        if span is not None:
            found.update(range(span.lineno, span.end_lineno + 1))
    return found


def checking_share(package):
    """``(checking lines, code lines)`` over every module of `package`."""
    checking = total = 0
    for path in sorted(Path(package).rglob("*.py")):
        source = path.read_text(encoding="utf-8")
        tree = ast.parse(source)
        code = code_lines(source) - docstring_lines(tree)
        total += len(code)
        checking += len(code & checking_lines(tree))
    return checking, total


def longest_functions(package, top=3):
    """The `top` longest functions as ``(code lines, 'path:line name')``."""
    found = []
    for path in sorted(Path(package).rglob("*.py")):
        source = path.read_text(encoding="utf-8")
        tree = ast.parse(source)
        code = code_lines(source) - docstring_lines(tree)
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = len(code & set(range(node.lineno, node.end_lineno + 1)))
                found.append((n, f"{path.relative_to(Path(package).parent)}:{node.lineno} "
                                 f"{node.name}"))
    return sorted(found, reverse=True)[:top]


def validator_visits():
    """Calls into ``_validation`` from outside it per unsteady and quasi-steady build."""
    import unsteady_ss as us
    import unsteady_ss._validation as validation

    aircraft = us.navion()
    fits = us.fit_aerodynamics(aircraft)
    us.longitudinal_model(aircraft, "unsteady", fits=fits)  # warm caches

    def count(build):
        calls = collections.Counter()

        def profile(frame, event, arg):
            if event == "call" and frame.f_code.co_filename == validation.__file__ \
                    and frame.f_back.f_code.co_filename != validation.__file__:
                calls[frame.f_code.co_name] += 1

        sys.setprofile(profile)
        try:
            build()
        finally:
            sys.setprofile(None)
        return calls

    return (count(lambda: us.longitudinal_model(aircraft, "unsteady", fits=fits)),
            count(lambda: us.longitudinal_model(aircraft, "quasisteady")))


def exports():
    """``{namespace: len(__all__)}`` of the package and its layers."""
    names = ["unsteady_ss"] + [f"unsteady_ss.{layer}" for layer in
                               ("lti", "aero", "identification", "aircraft", "commands", "paper")]
    return {name: len(getattr(importlib.import_module(name), "__all__", ())) for name in names}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--package", default=str(PACKAGE))
    args = parser.parse_args()
    checking, total = checking_share(args.package)
    print(f"checking share: {checking} of {total} code lines, {checking / total:.1%}")
    unsteady, quasi = validator_visits()
    print(f"validator visits per build: unsteady (fits given) {sum(unsteady.values())}, "
          f"quasi-steady {sum(quasi.values())}")
    for name, n in unsteady.most_common():
        print(f"    {n:3d} {name}")
    print("names exported:", ", ".join(f"{k} {v}" for k, v in exports().items()))
    print("longest functions (code lines):")
    for n, where in longest_functions(args.package):
        print(f"    {n:3d} {where}")


if __name__ == "__main__":
    main()
