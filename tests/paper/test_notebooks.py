"""The notebooks in ``notebooks/`` are stored clean and run without error.

A notebook that runs a study (a Monte-Carlo over seeds) reads its size from one
code cell tagged ``parameters``. The documentation build executes the
notebooks as stored, the full studies; here a cell that sets smaller sizes (`SMALL_STUDIES`) is inserted after that cell, so that every cell
still runs, on fewer seeds: the statistics of the full studies are not what
these tests check (the studies' functions have their own tests).
"""

import ast
from pathlib import Path

import nbformat
import pytest

NOTEBOOK_DIR = Path(__file__).resolve().parents[2] / "notebooks"
NOTEBOOKS = sorted(NOTEBOOK_DIR.glob("*.ipynb"))
#: Per notebook with a ``parameters`` cell: the sizes its test run uses in
#: place of the stored ones (each at least 2 seeds: the studies' scatter
#: needs two runs).
SMALL_STUDIES = {
    "04_parameter_estimation.ipynb": {"MC_SEEDS": 3, "MORE_SEEDS": 3},
    "07_unsteady_identifiability.ipynb": {"SEEDS": 2, "STUDY_SEEDS": 2},
    "10_filter_error.ipynb": {"RUNS": 4},
    "11_frequency_domain.ipynb": {"SCATTER_SEEDS": 3},
}


def _parameters_cells(nb):
    return [i for i, cell in enumerate(nb.cells)
            if cell.cell_type == "code" and "parameters" in cell.metadata.get("tags", ())]


def _stored_sizes(cell):
    """The names the ``parameters`` cell assigns, with their stored values."""
    return {target.id: ast.literal_eval(node.value) for node in ast.parse(cell.source).body
            if isinstance(node, ast.Assign) for target in node.targets}


def _with_small_study(nb, name):
    """`nb` with the cell of `SMALL_STUDIES` [name] inserted after its ``parameters`` cell."""
    sizes = SMALL_STUDIES.get(name)
    if sizes is None:
        return nb
    (index,) = _parameters_cells(nb)
    source = "\n".join(f"{key} = {value!r}" for key, value in sizes.items())
    nb.cells.insert(index + 1, nbformat.v4.new_code_cell(source, metadata={"tags": ["injected-parameters"]}))
    return nb


def test_notebooks_exist():
    assert NOTEBOOKS, f"no notebooks found in {NOTEBOOK_DIR}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_stored_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    dirty = [
        i for i, cell in enumerate(nb.cells)
        if cell.cell_type == "code" and (cell.get("outputs") or cell.get("execution_count") is not None)
    ]
    assert not dirty, f"{path.name}: code cells {dirty} have outputs or execution counts; clear them"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_small_study_overrides_the_parameters_cell(path):
    # One parameters cell exactly where a small study is set, none elsewhere;
    # it assigns every size the test run replaces, and the test run's sizes
    # are smaller than the stored (the documentation's) ones.
    nb = nbformat.read(path, as_version=4)
    cells = _parameters_cells(nb)
    if path.name not in SMALL_STUDIES:
        assert not cells, f"{path.name}: a parameters cell, but no entry in SMALL_STUDIES"
        return
    assert len(cells) == 1, f"{path.name}: {len(cells)} cells tagged parameters; expected 1"
    stored = _stored_sizes(nb.cells[cells[0]])
    small = SMALL_STUDIES[path.name]
    assert set(small) <= set(stored), f"{path.name}: the parameters cell lacks {set(small) - set(stored)}"
    assert all(2 <= small[k] < stored[k] for k in small), (small, stored)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_executes(path, monkeypatch):
    # Some jupyter_core 5.x releases emit a DeprecationWarning ("Jupyter is
    # migrating its paths to use standard platformdirs ...") that
    # `filterwarnings = error` would turn into a failure. The versions in the
    # project venv (jupyter_core 5.9.1, jupyter_client 8.10) emit none; as a
    # guard we opt in to the platformdirs paths with the environment variable
    # the warning asks for (test-scoped via monkeypatch, set before nbclient /
    # jupyter_client are imported here), rather than filtering warnings.
    monkeypatch.setenv("JUPYTER_PLATFORM_DIRS", "1")
    from nbclient import NotebookClient

    nb = _with_small_study(nbformat.read(path, as_version=4), path.name)
    client = NotebookClient(nb, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    client.execute()  # raises CellExecutionError on the first failing cell
