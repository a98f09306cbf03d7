"""``tests/_forked.py`` against ``python -c``: the same code gives the same process behaviour.

The reference is a real ``python -c`` (``subprocess``) run of the same
code, made without importing the package (milliseconds): its arguments,
``__name__``, working directory, environment, umask, standard streams and
exit status must be those of the forked child. What only the forked child
has is checked on its own: it is a process of its own, it starts with the
package imported, and nothing one child changes reaches the next.
"""

import os
import signal
import subprocess
import sys

import pytest

import _forked as forked

pytestmark = forked.ONE_SERVER

_FACTS = """
import os, sys
print(__name__, sys.argv, os.getcwd(), os.environ.get("FORKED_CHECK"), oct(os.umask(0)))
print("read " + sys.stdin.readline().strip(), file=sys.stderr)
sys.exit(int(sys.argv[1]))
"""


def _python_c(code, *args, input=""):
    done = subprocess.run([sys.executable, "-c", code, *args], input=input, capture_output=True,
                          text=True, timeout=60)
    return done.returncode, done.stdout, done.stderr


def _in_forked_child(code, *args, input=""):
    proc = forked.popen(code, *args)
    out, err = proc.communicate(input, timeout=60)
    return proc.returncode, out, err


@pytest.mark.parametrize("code, args", [
    (_FACTS, ("3", "two words")),
    (_FACTS, ("0",)),
    ("raise KeyError('broken')", ()),
    ("import os, signal\nos.kill(os.getpid(), signal.SIGKILL)", ()),
    ("import sys\nsys.exit('a message')", ()),
])
def test_a_forked_child_behaves_as_python_c(tmp_path, monkeypatch, code, args):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("FORKED_CHECK", "set by the caller")
    old = os.umask(0o027)
    try:
        expected = _python_c(code, *args, input="a line\n")
        got = _in_forked_child(code, *args, input="a line\n")
    finally:
        os.umask(old)
    assert got == expected
    assert expected[0] in (3, 0, 1, -signal.SIGKILL)  # each way out was taken


def test_a_forked_child_is_a_process_of_its_own_with_the_package_imported():
    code = ("import os, sys\nprint(os.getpid(), 'unsteady_ss' in sys.modules, 'leak' in sys.modules,"
            " os.environ.get('LEAK'))\nsys.modules['leak'] = sys\nos.environ['LEAK'] = '1'\n")
    first, second = (forked.run(code, timeout=60) for _ in range(2))
    pids = set()
    for done in (first, second):
        pid, preloaded, leaked_module, leaked_env = done.stdout.split()
        assert done.returncode == 0 and done.stderr == ""
        assert (preloaded, leaked_module, leaked_env) == ("True", "False", "None")
        pids.add(int(pid))
    assert len(pids) == 2 and os.getpid() not in pids
