"""Run Python scripts each in a fresh process forked from one that has imported the package.

``python _block_runner.py RESULTS.json TIMEOUT SCRIPT...`` imports
``unsteady_ss`` once (its library layers; what every script run here
imports first), then, for each script in turn, forks a child that runs it
as ``python SCRIPT`` would: ``__name__ == "__main__"`` (a spawned worker
re-imports it as a file), ``sys.argv[0]`` and ``sys.path[0]`` the script's,
the script's folder as the working directory, its own namespace, stdout and
stderr to files beside it, and the interpreter's normal exit (threads
joined, ``atexit`` handlers run). A child that outlasts TIMEOUT seconds is
killed. RESULTS.json receives ``{script: {"returncode", "stderr", "cpu",
"wall"}}`` (seconds).

What the fork saves is the import of the package and its dependencies
(about 2.5 s of CPU per script); nothing a script makes or changes is seen
by the next one, which is forked from the same untouched parent.
"""

import json
import os
import runpy
import signal
import sys
import time
import traceback
from pathlib import Path

import unsteady_ss  # noqa: F401  (the import the children share)


def _child(script):
    """Run `script` in this (forked) process; return its exit status."""
    folder = script.parent
    for fd, name in ((1, "stdout.txt"), (2, "stderr.txt")):
        os.dup2(os.open(folder / name, os.O_WRONLY | os.O_CREAT | os.O_TRUNC), fd)
    os.chdir(folder)
    sys.argv = [str(script)]
    sys.path[0] = str(folder)  # as ``python script.py`` sets it
    try:
        runpy.run_path(str(script), {"__annotations__": {}}, run_name="__main__")
    except SystemExit as exc:
        return exc.code
    except BaseException:  # noqa: BLE001 - reported as the interpreter would
        traceback.print_exc()
        return 1
    return 0


def _wait(pid, timeout):
    """``(exit status, CPU seconds)`` of child `pid`, killed after `timeout`
    seconds (status -9); the CPU time is the child's and its waited-for children's."""
    deadline = time.monotonic() + timeout
    while True:
        done, status, usage = os.wait4(pid, os.WNOHANG)
        if not done and time.monotonic() > deadline:
            os.kill(pid, signal.SIGKILL)
            done, status, usage = os.wait4(pid, 0)
        if done:
            return os.waitstatus_to_exitcode(status), usage.ru_utime + usage.ru_stime
        time.sleep(0.02)


def main(argv):
    """Run the scripts of `argv`; in a child, return its exit status (else None)."""
    results_path, timeout, *scripts = argv
    results = {}
    for script in map(Path, scripts):
        sys.stdout.flush()
        sys.stderr.flush()
        pid = os.fork()
        if pid == 0:
            return ("child", _child(script))
        start = time.monotonic()
        returncode, cpu = _wait(pid, float(timeout))
        stderr = (script.parent / "stderr.txt").read_text(encoding="utf-8", errors="replace")
        results[str(script)] = {"returncode": returncode, "stderr": stderr, "cpu": cpu,
                                "wall": time.monotonic() - start}
    Path(results_path).write_text(json.dumps(results), encoding="utf-8")
    return ("parent", 0)


if __name__ == "__main__":
    role, status = main(sys.argv[1:])
    sys.exit(status)  # a child leaves as an interpreter does: threads joined, atexit run
