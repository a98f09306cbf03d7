"""Shared fixtures of the paper tests: one run of the main job for all of them."""

import matplotlib
import pytest

matplotlib.use("Agg")

from unsteady_ss.paper import reproduce as reproduce_module  # noqa: E402


@pytest.fixture(scope="session")
def produced(tmp_path_factory):
    """``(folder, Results record, log messages)`` of one ``reproduce`` run."""
    out = tmp_path_factory.mktemp("out")
    messages = []
    results = reproduce_module.reproduce(out, force=True, log=messages.append)
    return out, results, messages
