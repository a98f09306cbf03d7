"""Shared fixtures of the paper tests: one run of the main job for all of them.

The tests of the main job check its files, its records, their documents and
their schema, and the numbers of every study but one: the filter-error
Monte-Carlo, whose numbers ``test_filter_error_study.py`` checks against
independent computations. So the run here makes that study on
`MAIN_JOB_FILTER_ERROR_RUNS` seeds per case, not the job's own
``FILTER_ERROR_RUNS`` (the documentation build runs the full study, in
notebook 10). The records several test modules check (gusts, lateral modes,
frequency domain) are this run's, not computed again.
"""

import contextlib
import functools

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402

from unsteady_ss.paper import reproduce as reproduce_module  # noqa: E402
from unsteady_ss.paper.filter_error import filter_error_results  # noqa: E402

#: Seeds per case of the filter-error Monte-Carlo in the run of `produced`.
MAIN_JOB_FILTER_ERROR_RUNS = 4

# The figures the run of `produced` drew, by file name (closed, kept for inspection).
_FIGURES = {}
_FIGURE = reproduce_module._figure


@contextlib.contextmanager
def _keeping(path, *grid, **options):
    """The main job's own figure context, the figure kept after it is saved and closed."""
    with _FIGURE(path, *grid, **options) as axes:
        figure = np.atleast_1d(axes).flat[0].figure
        yield axes
    FigureCanvasAgg(figure)  # closing left it a bare canvas: the tests measure text with a renderer
    _FIGURES[path.name] = figure


@pytest.fixture(scope="session")
def produced(tmp_path_factory):
    """``(folder, Results record, log messages)`` of one ``reproduce`` run (its figures kept)."""
    out = tmp_path_factory.mktemp("out")
    messages = []
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(reproduce_module, "_figure", _keeping)
        patch.setattr(reproduce_module, "filter_error_results",
                      functools.partial(filter_error_results, MAIN_JOB_FILTER_ERROR_RUNS))
        results = reproduce_module.reproduce(out, force=True, log=messages.append)
    assert results.filter_error.runs == MAIN_JOB_FILTER_ERROR_RUNS  # the study the job made
    return out, results, messages


@pytest.fixture(scope="session")
def main_job_gust_loads(produced):
    """``(GustLoadsResults, {model: TunedGustSweep})``: ``gust_loads_results()``
    as the run of `produced` made it (``results.gust_loads`` and the sweeps it holds)."""
    record = produced[1].gust_loads
    assert record.sweeps is not None  # the sweeps the job drew, kept beside what it wrote
    return record, record.sweeps


@pytest.fixture(scope="session")
def main_job_figures(produced):
    """Every figure of the run of `produced`, by file name: one main job for both."""
    return dict(_FIGURES)
