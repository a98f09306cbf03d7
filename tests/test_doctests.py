"""The Examples sections of the package's docstrings run as doctests.

Every module of the package is searched (``doctest.DocTestFinder``); each
module with examples is one test, run with ``ELLIPSIS`` and
``NORMALIZE_WHITESPACE`` and matplotlib's Agg backend. A test here rather
than ``pytest --doctest-modules``: the suite keeps one collection root
(``tests/``), and a module without examples costs nothing.
"""

import doctest
import importlib
import pkgutil

import matplotlib
import pytest

matplotlib.use("Agg")

import unsteady_ss  # noqa: E402

FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def _modules_with_examples():
    names = ["unsteady_ss"] + [info.name for info in
                               pkgutil.walk_packages(unsteady_ss.__path__, "unsteady_ss.")]
    found = []
    for name in names:
        module = importlib.import_module(name)
        tests = [t for t in doctest.DocTestFinder().find(module) if t.examples]
        if tests:
            found.append(name)
    return found


MODULES = _modules_with_examples()


def test_examples_were_found():
    assert {"unsteady_ss.aircraft._analysis", "unsteady_ss.aero._wagner_function",
            "unsteady_ss.lti._exponential", "unsteady_ss._timebase"} <= set(MODULES)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_run(name):
    module = importlib.import_module(name)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    report = []
    for test in doctest.DocTestFinder().find(module):
        runner.run(test, out=report.append)
    failed, attempted = runner.summarize(verbose=False)
    assert attempted > 0
    assert failed == 0, "".join(report)
