"""Every Python block of the README and of the user guide runs, as written, as a script of its own.

The pages read: ``README.md`` (its five-minute tour) and every page of the
user guide, ``docs/guide/*.md`` (the worked examples moved there from the
README).

Each block is written to a file and run as ``python block.py`` would run it
(as a user who pastes it into a script, so that ``__name__`` is
``"__main__"`` and the process pool's ``spawn`` workers re-import it), each
in a temporary folder of its own holding a copy of the repository's
``examples/``. Each block runs in a fresh process: a block that imports the
package (all of them, today) in a process forked from one interpreter that
has imported ``unsteady_ss`` and nothing of its own (``tests/_block_runner.py``:
the import, 2.5 s of CPU, is made once, not once per block); any other block
in a fresh interpreter. A block preceded by the line
``<!-- readme-test: skip -->`` is not run (only the MPI recipe of the
cluster page is: CI has no MPI library; use it only for a block that cannot
run in CI, and say why beside it).
"""

import ast
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
GUIDE = sorted((ROOT / "docs" / "guide").glob("*.md"))
SKIP_MARKER = "<!-- readme-test: skip -->"
_BLOCK = re.compile(r"^```python\n(.*?)^```\s*$", re.S | re.M)


def readme_blocks(text):
    """``(line_number, code, skipped)`` of every ```python block of `text`."""
    blocks = []
    for match in _BLOCK.finditer(text):
        before = text[:match.start()].rstrip().splitlines()
        skipped = bool(before) and before[-1].strip() == SKIP_MARKER
        blocks.append((text.count("\n", 0, match.start()) + 1, match.group(1), skipped))
    return blocks


def page_blocks(path):
    """``(page, line_number, code, skipped)`` of every ```python block of the page `path`."""
    page = path.relative_to(ROOT).as_posix()
    return [(page, *block) for block in readme_blocks(path.read_text(encoding="utf-8"))]


BLOCKS = [block for path in (README, *GUIDE) for block in page_blocks(path)]


def test_the_block_finder_sees_every_block_and_the_marker():
    text = "a\n```python\nx = 1\n```\n<!-- readme-test: skip -->\n```python\ny = 2\n```\n"
    assert readme_blocks(text) == [(2, "x = 1\n", False), (6, "y = 2\n", True)]
    skipped = [(page, code) for page, _, code, skipped in BLOCKS if skipped]
    assert [page for page, _ in skipped] == ["docs/guide/cluster.md"]  # MPI's recipe alone
    assert "MPIPoolExecutor" in skipped[0][1]


def test_the_tour_and_the_guide_examples_are_among_the_blocks_run():
    pages = [page for page, *_ in BLOCKS]
    assert pages.count("README.md") >= 4  # the five-minute tour
    codes = {page: "".join(code for p, _, code, _ in BLOCKS if p == page) for page in pages}
    assert "us.regression_start(" in codes["docs/guide/identification.md"]
    assert "us.read_flight_data(" in codes["docs/guide/records-as-recorded.md"]


def imports_the_package(code):
    """Whether `code` imports ``unsteady_ss`` (or a module of it) at its top level."""
    for node in ast.parse(code).body:
        if isinstance(node, ast.Import) and any(
                alias.name.split(".")[0] == "unsteady_ss" for alias in node.names):
            return True
        if isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] == "unsteady_ss":
            return True
    return False


def test_the_package_import_finder():
    assert imports_the_package("import numpy as np\nimport unsteady_ss as us\n")
    assert imports_the_package("from unsteady_ss.paper.gust_loads import transport_loads\n")
    assert not imports_the_package("import numpy\nimport unsteady_ss_other\n")
    assert not imports_the_package("def f():\n    import unsteady_ss\n")  # not at the top


def _script(folder, page, line, code):
    """`code` written to a script in `folder` beside a copy of ``examples/``."""
    folder.mkdir(parents=True)
    shutil.copytree(ROOT / "examples", folder / "examples")
    script = folder / f"block_{Path(page).stem}_{line}.py"
    script.write_text(code, encoding="utf-8")
    return script


#: Seconds a block may run.
BLOCK_TIMEOUT = 600
_ENV = {"MPLBACKEND": "Agg", "PYTHONWARNINGS": "error"}
FORKED = [(page, line) for page, line, code, skipped in BLOCKS
          if not skipped and imports_the_package(code)]


#: The runner's own checks (``test_a_forked_block_is_a_fresh_main_script``),
#: run first in the same run as the blocks: ``name -> code``.
RUNNER_CHECKS = {
    "checks": (
        "import sys, os, pathlib\n"
        "here = pathlib.Path(__file__).resolve()\n"
        "assert __name__ == '__main__' and sys.modules['__main__'].__file__ == __file__\n"
        "assert pathlib.Path(sys.argv[0]).resolve() == here and len(sys.argv) == 1\n"
        "assert pathlib.Path(sys.path[0]).resolve() == here.parent\n"
        "assert pathlib.Path.cwd().resolve() == here.parent\n"
        "assert set(globals()) - {'sys', 'os', 'pathlib', 'here'} == {\n"
        "    '__name__', '__doc__', '__package__', '__loader__', '__spec__', '__file__',\n"
        "    '__cached__', '__builtins__', '__annotations__'}\n"
        "os.environ['LEAK'] = '1'\n"
        "sys.modules['leak'] = sys\n"
        "print('ran')\n"),
    "leak": "import os, sys\nassert 'LEAK' not in os.environ and 'leak' not in sys.modules\n",
    "failing": "import unsteady_ss\nraise KeyError('broken')\n",
    "exiting": "import sys\nsys.exit(3)\n",
}


@pytest.fixture(scope="session")
def forked_block_runs(tmp_path_factory):
    """``{key: (returncode, stderr, stdout)}`` of every block of `FORKED` (key
    ``(page, line)``) and of every script of `RUNNER_CHECKS` (key ``("runner",
    name)``), each run in a process of its own forked by one ``tests/_block_runner.py``."""
    base = tmp_path_factory.mktemp("blocks")
    codes = {(page, line): code for page, line, code, _ in BLOCKS}
    codes.update({("runner", name): code for name, code in RUNNER_CHECKS.items()})
    keys = [("runner", name) for name in RUNNER_CHECKS] + FORKED
    scripts = {key: _script(base / f"{Path(key[0]).stem}_{key[1]}", *key, codes[key])
               for key in keys}
    results = base / "results.json"
    run = subprocess.run(
        [sys.executable, str(Path(__file__).with_name("_block_runner.py")), str(results),
         str(BLOCK_TIMEOUT), *map(str, scripts.values())],
        cwd=base, env={**os.environ, **_ENV}, capture_output=True, text=True,
        timeout=BLOCK_TIMEOUT * len(scripts) + 60)
    assert run.returncode == 0, f"the block runner failed:\n{run.stderr[-3000:]}"
    ran = json.loads(results.read_text(encoding="utf-8"))
    return {key: (ran[str(script)]["returncode"], ran[str(script)]["stderr"],
                  (script.parent / "stdout.txt").read_text(encoding="utf-8"))
            for key, script in scripts.items()}


def test_a_forked_block_is_a_fresh_main_script(forked_block_runs):
    # The runner's children against what ``python script.py`` gives: run as
    # __main__ from the script's file, argv and path[0] the script's, its
    # folder the working directory, no name of the runner or of an earlier
    # script; a failing script's exit status and traceback reach the report,
    # and one script's changes to the process do not reach the next (nor the
    # blocks, run after these in the same run).
    ran = {name: forked_block_runs["runner", name] for name in RUNNER_CHECKS}
    assert [ran[name][0] for name in ("checks", "leak", "failing", "exiting")] == [0, 0, 1, 3]
    assert ran["checks"][1] == ""
    assert ran["checks"][2] == "ran\n"
    assert "KeyError: 'broken'" in ran["failing"][1]


@pytest.mark.parametrize("page,line,code,skipped", BLOCKS,
                         ids=[f"{b[0]}:line{b[1]}" for b in BLOCKS])
def test_readme_block_runs_as_a_script(forked_block_runs, tmp_path, page, line, code, skipped):
    if skipped:
        pytest.skip(f"{page} block at line {line} is marked {SKIP_MARKER}")
    if (page, line) in FORKED:
        returncode, stderr, _ = forked_block_runs[page, line]
    else:
        script = _script(tmp_path / "block", page, line, code)
        run = subprocess.run([sys.executable, script.name], cwd=script.parent,
                             env={**os.environ, **_ENV}, capture_output=True, text=True,
                             timeout=BLOCK_TIMEOUT)
        returncode, stderr = run.returncode, run.stderr
    assert returncode == 0, f"{page} block at line {line} failed:\n{stderr[-3000:]}"
