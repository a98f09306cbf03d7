"""Races on the main job's output folder, fuzzed: writers at once, and a user meddling meanwhile.

The folder writer of ``unsteady-ss reproduce --out DIR``
(``unsteady_ss._output_folder.staged_output``) is driven directly, with
payloads of two small files so that a try takes milliseconds: one to three
writers (threads of this process, or other processes), each with or without
``force``, start together on one output folder that hypothesis prepares
(absent, empty, or an earlier output with a file of the user's, of a drawn
mode), while the user, in another thread, makes and fills the folder,
renames it away, changes its mode or puts a file in its place. After every
try:

* nothing of the user's is replaced unless a writer had ``force``, and a
  user's file that no job writes is never lost;
* the folder is complete or absent: its job files are all of one writer, or
  all of the earlier output, or all of the user's;
* a folder that existed keeps its mode (the user's ``chmod`` counts);
* no staging folder is left beside it;
* each writer succeeded or refused cleanly (a ``ValueError`` naming the
  folder); any other exception is obscure.

The reference is the bookkeeping of the try itself: which contents exist
(the writers' tags, the earlier output's, the user's) and what each party did.
The counts go to ``tests/_fuzz_counts.py`` (category ``output_folder``).
"""

from __future__ import annotations

import os
import threading
import time
import traceback
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

import _forked as forked
from _fuzz_counts import record, write_report
from unsteady_ss._files import current_umask
from unsteady_ss import _output_folder as output_folder

CATEGORY = "output_folder"
OWNED = ("fig.png", "results.json")  # the files the "job" writes
USER_ACTIONS = ("none", "fill", "fill_empty", "rename", "chmod", "file", "remove_then_fill")


def fuzz(examples):
    """`examples` tries, the same on every run; no shrinking (a race rarely replays)."""
    return settings(max_examples=examples, deadline=None, derandomize=True, database=None,
                    suppress_health_check=list(HealthCheck),
                    phases=(Phase.explicit, Phase.reuse, Phase.generate))


@pytest.fixture(scope="module", autouse=True)
def _report():
    yield
    write_report()


def _contents(folder):
    """``{name: text}`` of a folder's files (None if it is no folder)."""
    if folder.is_symlink() or not folder.is_dir():
        return None
    return {p.name: p.read_text() for p in folder.iterdir() if p.is_file()}


def _write_as(stage, tag, pause):
    for name in OWNED:
        (stage / name).write_text(f"{tag} {name}")
        time.sleep(pause)


def _writer(out, tag, force, pause, go, outcomes):
    go.wait(10)
    try:
        with output_folder.staged_output(out, force=force, owned=OWNED) as stage:
            _write_as(stage, tag, pause)
        outcomes[tag] = "done"
    except ValueError as exc:
        outcomes[tag] = ("refused", str(exc))
    except Exception as exc:  # judged: obscure
        where = traceback.extract_tb(exc.__traceback__)[-1]
        outcomes[tag] = ("error", f"{type(exc).__name__}: {exc} (in {where.name}, line "
                                  f"{where.lineno})")


def _user(out, action, delay, go, log):
    """The user's meddling with `out` after `delay` s; `log` gets what was there before."""
    go.wait(10)
    time.sleep(delay)
    try:
        if action in ("fill", "fill_empty", "remove_then_fill"):
            if action == "remove_then_fill" and out.is_dir():
                for p in out.iterdir():
                    p.unlink()
                out.rmdir()
            out.mkdir()  # a folder of the user's own: not made if one is there
            if action != "fill_empty":
                (out / "mine.txt").write_text("user mine.txt")
                (out / "results.json").write_text("user results.json")
        elif action == "rename":
            os.rename(out, out.with_name("renamed"))
        elif action == "chmod":
            out.chmod(0o700)
        elif action == "file":
            out.write_text("user file")
        log["done"] = True
    except OSError as exc:  # the folder was not there (yet, or any more) to act on
        log["failed"] = repr(exc)


def _expected_sets(tags, earlier, user_fill):
    """The complete states the job files of `out` may be in."""
    sets = [{n: f"{t} {n}" for n in OWNED} for t in tags]
    if earlier:
        sets.append({n: f"old {n}" for n in OWNED})
    if user_fill:  # the user's folder; or the user's file written into the job's, after its swap
        sets += [{**s, "results.json": "user results.json"} for s in sets]
        sets.append({"results.json": "user results.json"})
    return sets


def _judge(tmp, out, start, actions, writers, outcomes, log, initial_mode):
    """Every rule of the module docstring; returns the list of faults found."""
    faults = []
    force = any(f for _, f in writers)
    left = [p.name for p in tmp.iterdir() if ".partial-" in p.name]
    if left:
        faults.append(f"staging folders left: {left}")
    for tag, outcome in outcomes.items():
        if isinstance(outcome, tuple) and outcome[0] == "error":
            faults.append(f"writer {tag}: obscure {outcome[1]}")
        if isinstance(outcome, tuple) and outcome[0] == "refused" and str(out) not in outcome[1]:
            faults.append(f"writer {tag}: a refusal that does not name the folder: {outcome[1]}")
    now = _contents(out)
    acted = log.get("done", False)
    user_filled = acted and actions in ("fill", "remove_then_fill")
    removing = actions == "remove_then_fill"  # the user's deletions, even if cut short
    if out.is_file() and not out.is_symlink():
        if not (acted and actions == "file" and out.read_text() == "user file"):
            faults.append("out is a file the user did not write")
    elif now is not None:
        job = {n: v for n, v in now.items() if n in OWNED}
        sets = _expected_sets([t for t, _ in writers], start == "earlier", user_filled)
        # a user deleting the folder's files may have listed the earlier folder and then
        # deleted some of the new one's, swapped in meanwhile, before an unlink failed:
        # then a part of one complete set is left (never files of two sets)
        if job and not any(job == s or (removing and job.items() <= s.items()) for s in sets):
            faults.append(f"out holds a mixture: {job}")
        if user_filled and not force and now.get("results.json") != "user results.json":
            faults.append("the user's results.json was replaced without force")
        if user_filled and now.get("mine.txt") != "user mine.txt" and actions != "rename":
            faults.append("the user's mine.txt was lost")
        if start == "earlier" and not (acted and actions == "rename") and not removing \
                and now.get("notes.txt") != "old notes.txt":
            faults.append("the earlier output's notes.txt was lost")
        mode = out.stat().st_mode & 0o777
        allowed = {initial_mode} if initial_mode is not None else {0o777 & ~current_umask()}
        if acted and actions == "chmod":
            allowed.add(0o700)
        if (acted and actions in ("fill", "fill_empty", "rename")) or removing:
            allowed.add(0o777 & ~current_umask())
        if mode not in allowed:
            faults.append(f"out has the mode {oct(mode)}, not one of {sorted(map(oct, allowed))}")
    renamed = _contents(out.with_name("renamed"))
    if renamed is not None:
        job = {n: v for n, v in renamed.items() if n in OWNED}
        if job and job not in _expected_sets([t for t, _ in writers], start == "earlier", False):
            faults.append(f"the renamed folder holds a mixture: {job}")
    if start == "earlier" and now is None and renamed is None and not (
            acted and actions in ("file", "remove_then_fill")):
        faults.append("the earlier output is gone")
    return faults


def _prepare(out, start, mode):
    if start == "absent":
        return None
    out.mkdir()
    if start == "earlier":
        for name in (*OWNED, "notes.txt"):
            (out / name).write_text(f"old {name}")
    out.chmod(mode)
    return mode


@fuzz(250)
@given(start=st.sampled_from(["absent", "empty", "earlier"]),
       mode=st.sampled_from([0o700, 0o750, 0o755]),
       writers=st.lists(st.booleans(), min_size=1, max_size=3),
       action=st.sampled_from(USER_ACTIONS),
       delay=st.sampled_from([0.0, 0.0005, 0.002, 0.005]),
       pause=st.sampled_from([0.0, 0.001, 0.003]))
def test_writers_in_threads_and_a_meddling_user_leave_the_folder_whole(
        tmp_path_factory, start, mode, writers, action, delay, pause):
    tmp = tmp_path_factory.mktemp("race")
    out = tmp / "out"
    initial_mode = _prepare(out, start, mode)
    if start == "earlier" and not any(writers) and action == "none":
        writers = [True, *writers[1:]]  # an earlier output is replaced with force only
    tagged = [(f"w{k}", force) for k, force in enumerate(writers)]
    go, outcomes, log = threading.Barrier(len(tagged) + 1), {}, {}
    threads = [threading.Thread(target=_writer, args=(out, tag, force, pause, go, outcomes))
               for tag, force in tagged]
    threads.append(threading.Thread(target=_user, args=(out, action, delay, go, log)))
    for t in threads:
        t.start()
    for t in threads:
        t.join(30)
    faults = _judge(tmp, out, start, action, tagged, outcomes, log, initial_mode)
    for tag, _ in tagged:
        outcome = outcomes.get(tag)
        if faults:
            record(CATEGORY, "obscure" if any("obscure" in f for f in faults) else "silent_bad",
                   action)
        elif outcome == "done":
            record(CATEGORY, "correct", action)
        else:
            record(CATEGORY, "refusals", action)
    assert faults == [], f"{start=}, {writers=}, {action=}, {delay=}: {faults}; {outcomes}"


_PROCESS_WRITER = """
import sys, time
from pathlib import Path
from unsteady_ss import _output_folder as output_folder
out, tag, force = Path(sys.argv[1]), sys.argv[2], sys.argv[3] == "1"
print("ready", flush=True)
sys.stdin.readline()
try:
    with output_folder.staged_output(out, force=force, owned=("fig.png", "results.json")) as stage:
        for name in ("fig.png", "results.json"):
            (stage / name).write_text(f"{tag} {name}")
            time.sleep(0.002)
    print("done")
except ValueError as exc:
    print("refused", exc)
"""


@forked.ONE_SERVER
@fuzz(3)
@given(start=st.sampled_from(["absent", "earlier"]),
       writers=st.lists(st.booleans(), min_size=2, max_size=2),
       action=st.sampled_from(["none", "fill", "chmod"]))
def test_writers_in_processes_leave_the_folder_whole(tmp_path_factory, start, writers, action):
    # other processes: each has its own pid in its staging folder's marker, so none
    # takes another's live staging folder for a killed run's
    tmp = tmp_path_factory.mktemp("race_processes")
    out = tmp / "out"
    initial_mode = _prepare(out, start, 0o750)
    if start == "earlier":
        writers = [True, *writers[1:]]
    tagged = [(f"p{k}", force) for k, force in enumerate(writers)]
    procs = [forked.popen(_PROCESS_WRITER, out, tag, "1" if force else "0")
             for tag, force in tagged]
    for proc in procs:
        assert proc.stdout.readline() == "ready\n"
    go, log = threading.Barrier(1), {}
    user = threading.Thread(target=_user, args=(out, action, 0.01, go, log))
    for proc in procs:
        proc.stdin.write("go\n")
        proc.stdin.flush()
    user.start()
    outcomes = {}
    for (tag, _), proc in zip(tagged, procs):
        stdout, stderr = proc.communicate(timeout=60)
        outcomes[tag] = ("done" if stdout.startswith("done") else
                         ("refused", stdout) if stdout.startswith("refused") else
                         ("error", stderr.strip().splitlines()[-1:]))
    user.join(30)
    faults = _judge(tmp, out, start, action, tagged, outcomes, log, initial_mode)
    for tag, _ in tagged:
        record(CATEGORY, "silent_bad" if faults else "correct" if outcomes[tag] == "done"
               else "refusals", f"process {action}")
    assert faults == [], f"{start=}, {writers=}, {action=}: {faults}; {outcomes}"
