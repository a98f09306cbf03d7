"""The notebooks in ``notebooks/`` are stored clean and run without error.

A notebook that runs a study (a Monte-Carlo over seeds) reads its size from one
code cell tagged ``parameters``. The documentation build executes the
notebooks as stored, the full studies; here a cell that sets smaller sizes (`SMALL_STUDIES`) is inserted after that cell, so that every cell
still runs, on fewer seeds: the statistics of the full studies are not what
these tests check (the studies' functions have their own tests).

The notebooks run in two kernels, not eleven (`KERNEL_GROUPS`): each kernel
runs its notebooks one after another, brought back to a new kernel's state
before each (``%reset -f``, the package's modules dropped, settings put
back: `_KERNEL_STATE`; ``test_a_shared_kernel_is_reset_between_notebooks``
checks it), so that a kernel's start and the third-party imports (about
3.5 s of CPU) are made twice, not eleven times; the test of the reset runs
in one of them (before its notebooks), not in a third.

A figure a cell shows is not drawn into the inline backend's PNG here: every
text of it is laid out instead (`_KERNEL_STATE`'s ``lay_out_texts``: its
mathtext parsed, its size measured, as a draw does first), and any error
output fails the notebook. Drawing the PNGs took 45 % of the notebooks' CPU
time (31 of 70 s; laying the texts out takes 6), and an error in it (a label
of bad mathtext) went to an error output that failed nothing: the
documentation build draws the figures, and now such a label fails here
first (``test_a_shown_figure_s_texts_are_laid_out``). The inline backend is
started before the kernel's state is taken, so that the reset keeps what it
set (matplotlib's interactive mode, on: every figure is shown at the end of
its cell, as in a new kernel).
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


#: What a kernel that has run a notebook must be brought back to before the
#: next, taken when it starts (after the imports every notebook makes), in a
#: module of its own that ``%reset`` leaves: the user namespace is emptied by
#: ``%reset -f``, and the package is imported afresh by the next notebook (its
#: modules are dropped from ``sys.modules``: a notebook that used a module it
#: did not import fails as in a new kernel); figures, matplotlib's rcParams,
#: the warning filters, numpy's print and error settings, python-control's
#: defaults, the working directory, ``sys.path`` and the environment are put back;
#: numpy's legacy global generator is seeded afresh from the operating system,
#: as a new kernel's is.
_KERNEL_STATE = """\
import copy, os, sys, warnings
import control, matplotlib, matplotlib.pyplot, numpy

rc, filters = copy.deepcopy(dict(matplotlib.rcParams)), list(warnings.filters)
printoptions, err = numpy.get_printoptions(), numpy.geterr()
cwd, path, environ = os.getcwd(), list(sys.path), dict(os.environ)
main = {k: v for k, v in vars(sys.modules["__main__"]).items() if k.startswith("__")}


def lay_out_texts(fig):  # in place of the PNG of `fig`: its texts laid out, nothing drawn
    renderer = fig.canvas.get_renderer()
    for text in fig.findobj(matplotlib.text.Text):
        text.get_window_extent(renderer)


def reset():
    for name, value in main.items():  # %reset -f removed __spec__ & co.
        vars(sys.modules["__main__"]).setdefault(name, value)
    matplotlib.pyplot.close("all")
    for name in [m for m in sys.modules if m.split(".")[0] == "unsteady_ss"]:
        del sys.modules[name]
    matplotlib.rcParams.update(rc)
    warnings.filters[:] = filters
    warnings._filters_mutated()
    numpy.set_printoptions(**printoptions)
    numpy.seterr(**err)
    numpy.random.seed()
    control.reset_defaults()
    os.chdir(cwd)
    sys.path[:] = path
    os.environ.clear()
    os.environ.update(environ)
"""
_KERNEL_START = f"""\
import sys, types
import matplotlib.figure, matplotlib_inline.backend_inline  # its PNG printer set up, then replaced
sys.modules["_notebook_test_kernel"] = types.ModuleType("_notebook_test_kernel")
exec({_KERNEL_STATE!r}, sys.modules["_notebook_test_kernel"].__dict__)
get_ipython().display_formatter.formatters["image/png"].for_type(
    matplotlib.figure.Figure, sys.modules["_notebook_test_kernel"].lay_out_texts)
del sys, types, matplotlib, matplotlib_inline
"""
_KERNEL_RESET = """\
%reset -f
import _notebook_test_kernel
_notebook_test_kernel.reset()
del _notebook_test_kernel
"""
#: The notebooks share kernels: ``test_notebook_executes`` runs each in the
#: kernel of its group (one xdist work unit each, so one kernel per group),
#: reset as `_KERNEL_RESET` says. A kernel's start and the imports cost about
#: 3.5 s of CPU; the groups are of about equal run time.
KERNEL_GROUPS = {"a": ("02_", "09_", "04_", "11_", "08_", "06_"),
                 "b": ("05_", "01_", "07_", "03_", "10_")}


def _kernel_group(path):
    (group,) = [g for g, prefixes in KERNEL_GROUPS.items() if path.name.startswith(prefixes)]
    return group


def _execute(nb, km):
    """Run every cell of `nb` in the kernel of `km` (raises CellExecutionError, also for
    an error output of a cell that ran on)."""
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError

    client = NotebookClient(nb, km=km, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(NOTEBOOK_DIR)}})
    try:
        client.execute()
    finally:
        if client.kc is not None:
            client.kc.stop_channels()
    for cell in nb.cells:  # an error the cell survived: one in showing its figure
        for output in cell.get("outputs", ()):
            if output.output_type == "error":
                raise CellExecutionError.from_cell_and_msg(cell, output)
    return nb


@pytest.fixture(scope="session")
def notebook_kernels():
    """``group -> started kernel manager`` (`KERNEL_GROUPS`), each kernel
    started on first use, with `_KERNEL_START` run, in ``notebooks/``."""
    # Some jupyter_core 5.x releases emit a DeprecationWarning ("Jupyter is
    # migrating its paths to use standard platformdirs ...") that
    # `filterwarnings = error` would turn into a failure. The versions in the
    # project venv (jupyter_core 5.9.1, jupyter_client 8.10) emit none; as a
    # guard we opt in to the platformdirs paths with the environment variable
    # the warning asks for (set before nbclient / jupyter_client are imported
    # here, for the session of the kernels), rather than filtering warnings.
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("JUPYTER_PLATFORM_DIRS", "1")
        from jupyter_client.manager import AsyncKernelManager
        from jupyter_core.utils import run_sync

        kernels = {}

        def kernel(group):
            if group not in kernels:
                km = AsyncKernelManager(kernel_name="python3")
                run_sync(km.start_kernel)(cwd=str(NOTEBOOK_DIR))
                kernels[group] = km
                _execute(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(_KERNEL_START)]), km)
            return kernels[group]

        yield kernel
        for km in kernels.values():
            run_sync(km.shutdown_kernel)(now=True)


def _with_reset(nb):
    """`nb` with the cell `_KERNEL_RESET` first."""
    nb.cells.insert(0, nbformat.v4.new_code_cell(_KERNEL_RESET, metadata={"tags": ["injected-reset"]}))
    return nb


def test_every_notebook_is_in_one_kernel_group():
    assert sorted(p.name for p in NOTEBOOKS) == sorted(
        p.name for g in KERNEL_GROUPS for p in NOTEBOOKS if _kernel_group(p) == g)


@pytest.mark.xdist_group("notebook-kernel-b")  # in the kernel of group b, before its notebooks
def test_a_shared_kernel_is_reset_between_notebooks(notebook_kernels):
    # Against a new kernel's state: what one notebook makes or changes is gone
    # for the next; a name the next uses without making it is a NameError, a
    # package module it did not import is not there.
    km = notebook_kernels("b")
    cell = nbformat.v4.new_code_cell
    _execute(_with_reset(nbformat.v4.new_notebook(cells=[cell(
        "import os, sys, warnings\nimport matplotlib.pyplot as plt\nimport numpy as np\n"
        "import unsteady_ss.paper.figures\nleak = 1\nplt.figure()\n"
        "plt.rcParams['lines.linewidth'] = 9.0\nwarnings.simplefilter('ignore')\n"
        "np.set_printoptions(precision=2)\nos.environ['LEAK'] = '1'\nos.chdir('/')\n"
        "np.random.seed(0)\n")])), km)
    _execute(_with_reset(nbformat.v4.new_notebook(cells=[cell(
        "import os, sys, warnings\nimport matplotlib.pyplot as plt\nimport numpy as np\n"
        "assert 'leak' not in dir() and not plt.get_fignums()\n"
        "assert plt.rcParams['lines.linewidth'] != 9.0 and np.get_printoptions()['precision'] == 8\n"
        "assert ('ignore', None, Warning, None, 0) not in warnings.filters\n"
        "assert 'LEAK' not in os.environ and os.getcwd().endswith('notebooks')\n"
        "left = [m for m in sys.modules if m.startswith('unsteady_ss')]\n"
        "assert sys.modules['__main__'].__spec__ is None and __name__ == '__main__'\n"
        "assert not left, left\n"
        # seeded afresh: not the state of seed(0) (numpy's own RandomState(0))
        "assert not np.array_equal(np.random.get_state()[1],\n"
        "                          np.random.RandomState(0).get_state()[1])\n")])), km)
    from nbclient.exceptions import CellExecutionError

    with pytest.raises(CellExecutionError, match="NameError"):
        _execute(_with_reset(nbformat.v4.new_notebook(cells=[cell("print(leak)")])), km)


@pytest.mark.xdist_group("notebook-kernel-b")
def test_a_shown_figure_s_texts_are_laid_out(notebook_kernels):
    # A label that fails only when drawn (bad mathtext) fails the notebook, as
    # matplotlib's own draw of the same figure fails (the reference, here with
    # Agg). A good figure is shown at the cell's end without plt.show(), as in
    # a new kernel (was: after the first reset matplotlib's interactive mode
    # was put back to its value before the inline backend had started, off,
    # and such figures were never shown), laid out, without a PNG.
    import io

    import matplotlib.pyplot as plt
    from nbclient.exceptions import CellExecutionError

    figure = "import matplotlib.pyplot as plt\nplt.plot([0, 1])\nplt.title(r'{}')\n"
    fig = plt.figure()
    plt.title(r"$\alpha_{t$")
    with pytest.raises(ValueError, match="alpha"):
        fig.savefig(io.BytesIO(), format="png")
    plt.close(fig)
    km, cell = notebook_kernels("b"), nbformat.v4.new_code_cell
    with pytest.raises(CellExecutionError, match="ValueError"):
        _execute(_with_reset(nbformat.v4.new_notebook(cells=[cell(
            figure.format(r"$\alpha_{t$") + "plt.show()\n")])), km)
    for _ in range(2):  # in the notebook after a reset too
        nb = _execute(_with_reset(nbformat.v4.new_notebook(cells=[cell(
            figure.format(r"$\alpha_t$"))])), km)
        shown = [o for o in nb.cells[-1].outputs if o.output_type == "display_data"]
        assert len(shown) == 1 and set(shown[0].data) == {"text/plain"}, nb.cells[-1].outputs
        assert shown[0].data["text/plain"].startswith("<Figure size")


@pytest.mark.parametrize("path", [pytest.param(p, marks=pytest.mark.xdist_group(
    f"notebook-kernel-{_kernel_group(p)}")) for p in NOTEBOOKS], ids=lambda p: p.name)
def test_notebook_executes(path, notebook_kernels):
    nb = _with_reset(_with_small_study(nbformat.read(path, as_version=4), path.name))
    _execute(nb, notebook_kernels(_kernel_group(path)))
