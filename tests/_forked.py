"""``python -c CODE ARG...`` in a process forked from one that has imported the package.

The tests of what happens across processes (two runs of the main job on one
output folder, a run killed by ``SIGKILL``, a reader that crashes the
interpreter) need processes of their own: their own pid, memory, signals and
exit status. A fresh interpreter per process imports the package again
(about 2.5 s of CPU each, a third of a second of it compiling when no
bytecode is cached). `popen` and `run` fork them instead from the standard
library's forkserver, which imports ``unsteady_ss`` once per test process
(the preload the package's own Monte-Carlo pool gives it) and forks every
later child from that single-threaded server.

A child runs `code` as ``python -c code *args`` would: ``__name__ ==
"__main__"`` in a namespace of its own, ``sys.argv == ["-c", *args]``, the
caller's working directory, environment and umask at the call, stdin,
stdout and stderr three pipes to the caller (text), a traceback on stderr and
exit status 1 for an uncaught exception, ``SystemExit``'s code, ``-N`` when
signal N ended it. ``test_forked.py`` checks each of these.
"""

from __future__ import annotations

import multiprocessing
import os
import subprocess
import sys
import traceback

import pytest

_CONTEXT = multiprocessing.get_context("forkserver")
#: What the server imports once, before it forks the children (read when it
#: starts, once per test process; the package's Monte-Carlo pool sets the same).
PRELOAD = ("unsteady_ss",)
#: Mark of the tests that fork here: one xdist work unit, so that one worker
#: starts a server (the other may never need one).
ONE_SERVER = pytest.mark.xdist_group("forkserver")


def _child(code, args, cwd, environ, umask, stdin, stdout, stderr):
    """In the forked child: the pipes onto fds 0-2, the caller's state, then `code`."""
    for stream in (sys.stdout, sys.stderr):
        if stream is not None:
            stream.flush()
    if sys.stdin is not None:
        sys.stdin.close()  # multiprocessing's /dev/null (it may hold fd 0)
    for fd, end in ((0, stdin), (1, stdout), (2, stderr)):
        os.dup2(end.fileno(), fd)
        end.close()
    sys.stdin = open(0, encoding="utf-8", closefd=False)
    sys.stdout = open(1, "w", encoding="utf-8", closefd=False)
    sys.stderr = open(2, "w", encoding="utf-8", closefd=False, buffering=1)
    os.chdir(cwd)
    os.environ.clear()
    os.environ.update(environ)
    os.umask(umask)
    sys.argv = ["-c", *args]
    try:
        exec(compile(code, "<string>", "exec"), {"__name__": "__main__", "__builtins__": __builtins__})
    except SystemExit:
        raise
    except BaseException as exc:  # noqa: BLE001 - reported as the interpreter would:
        traceback.print_exception(type(exc), exc, exc.__traceback__.tb_next)  # code's frames
        sys.exit(1)
    finally:
        sys.stdout.flush()
        sys.stderr.flush()


class ForkedProcess:
    """A running child of `popen`: ``stdin``/``stdout``/``stderr`` text pipes, ``returncode``."""

    def __init__(self, code, args):
        ends = [_CONTEXT.Pipe(duplex=False) for _ in range(3)]  # (read, write) each
        child_ends = (ends[0][0], ends[1][1], ends[2][1])
        mask = os.umask(0o022)
        os.umask(mask)
        _CONTEXT.set_forkserver_preload(list(PRELOAD))
        self._process = _CONTEXT.Process(target=_child, args=(
            code, [str(a) for a in args], os.getcwd(), dict(os.environ), mask, *child_ends))
        self._process.start()
        for end in child_ends:
            end.close()
        self.stdin = open(os.dup(ends[0][1].fileno()), "w", encoding="utf-8")
        self.stdout, self.stderr = (open(os.dup(ends[k][0].fileno()), encoding="utf-8")
                                    for k in (1, 2))
        for end in (ends[0][1], ends[1][0], ends[2][0]):
            end.close()
        self.pid = self._process.pid
        self.returncode = None

    def communicate(self, input="", timeout=None):
        """Send `input`, close stdin, read stdout and stderr to their ends, wait: ``(out, err)``."""
        if not self.stdin.closed:
            if input:
                self.stdin.write(input)
            self.stdin.close()
        out, err = self.stdout.read(), self.stderr.read()
        self.wait(timeout)
        self.stdout.close()
        self.stderr.close()
        return out, err

    def send_signal(self, signum):
        """Send the signal `signum` to the child."""
        os.kill(self.pid, signum)

    def wait(self, timeout=None):
        """The exit status, after the child has ended (TimeoutError if it outlasts `timeout`)."""
        self._process.join(timeout)
        if self._process.exitcode is None:
            self._process.kill()
            self._process.join()
            raise TimeoutError(f"the forked child {self.pid} outlasted {timeout} s")
        self.returncode = self._process.exitcode
        return self.returncode


def popen(code, *args):
    """Start ``python -c code *args`` forked (a `ForkedProcess`, its pipes open)."""
    return ForkedProcess(code, args)


def run(code, *args, timeout=None):
    """Run ``python -c code *args`` forked to its end, stdin empty (``subprocess.run``'s record)."""
    proc = popen(code, *args)
    out, err = proc.communicate(timeout=timeout)
    return subprocess.CompletedProcess(["-c", code, *args], proc.returncode, out, err)
