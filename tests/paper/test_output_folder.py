"""The main job's output folder is written whole or not at all (issue: no silent answers)."""

import contextlib
import errno
import os
import re
import signal
import socket
import time
from pathlib import Path

import pytest

import _forked as forked
from unsteady_ss import cli
from unsteady_ss._files import write_atomic
from unsteady_ss import _output_folder as output_folder
from unsteady_ss.paper import reproduce as reproduce_module


class _Stop(Exception):
    pass


def _no_work(*args, **kwargs):
    raise AssertionError("the job started computing before checking its arguments")


@pytest.mark.parametrize("runs, error", [(-1, ValueError), ("abc", TypeError), (1.5, TypeError),
                                         (10**9, ValueError), (True, TypeError)])
def test_reproduce_checks_monte_carlo_runs_before_any_work(tmp_path, monkeypatch, runs, error):
    # Regression: monte_carlo_runs=-1 ran the whole 13 s job before failing.
    monkeypatch.setattr(reproduce_module, "_run", _no_work)
    with pytest.raises(error, match="monte_carlo_runs"):
        reproduce_module.reproduce(tmp_path / "out", monte_carlo_runs=runs, log=lambda m: None)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("make_out, match", [
    (lambda p: str(p / "afile" / "sub"), "is a file"),
    (lambda p: "", "out must name a file or folder"),
    (lambda p: "   ", "out must name a file or folder"),
    (lambda p: str(p / "afile"), "out must be a folder"),
    (lambda p: "/proc/unsteady_ss_out", "cannot be written"),
])
def test_cli_refuses_an_output_place_in_one_line_before_any_work(tmp_path, monkeypatch, capsys,
                                                                make_out, match):
    # Regression: --out somefile/sub and unwritable places gave tracebacks after the
    # first figure; --out '' was taken as the current folder.
    (tmp_path / "afile").write_text("not a folder")
    monkeypatch.setattr(reproduce_module, "_run", _no_work)
    assert cli.main(["reproduce", "--out", make_out(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("unsteady-ss: error: ") and match in err[0]


@pytest.mark.parametrize("argv", [["reproduce", "--out", "x", "--monte-carlo", "-1"],
                                  ["reproduce", "--out", "x", "--monte-carlo", "1.5"],
                                  ["nope"], ["reproduce"]])
def test_cli_usage_errors_return_2(tmp_path, monkeypatch, argv):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(reproduce_module, "_run", _no_work)
    assert cli.main(argv) == 2
    assert not (tmp_path / "x").exists()


def test_cli_refuses_arguments_that_are_not_strings():
    with pytest.raises(TypeError, match="argv must be a list of strings"):
        cli.main(["reproduce", "--out", 3])


def _fake_run(names, fail_after=None):
    """A stand-in for the job: writes `names`, or raises after `fail_after` files."""
    def run(out, log, runs):
        for i, name in enumerate(names):
            if fail_after is not None and i == fail_after:
                raise _Stop()
            (out / name).write_text(f"new {name}")
        return {"ok": True}
    return run


def test_an_interrupted_run_into_a_new_folder_leaves_nothing(tmp_path, monkeypatch):
    # Regression: an interrupt left 4-5 files and no results.json, and a rerun was
    # refused as "not empty".
    monkeypatch.setattr(reproduce_module, "_run", _fake_run(["a.png", "results.json"], 1))
    with pytest.raises(_Stop):
        reproduce_module.reproduce(tmp_path / "out", log=lambda m: None)
    assert list(tmp_path.iterdir()) == []


def test_an_interrupted_force_run_keeps_the_earlier_output_whole(tmp_path, monkeypatch):
    out = tmp_path / "out"
    out.mkdir()
    for name in ("a.png", "results.json", "notes.txt"):
        (out / name).write_text(f"old {name}")
    monkeypatch.setattr(reproduce_module, "_run", _interrupting)
    with pytest.raises(KeyboardInterrupt):
        reproduce_module.reproduce(out, force=True, log=lambda m: None)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
    assert {p.name: p.read_text() for p in out.iterdir()} == {
        "a.png": "old a.png", "results.json": "old results.json", "notes.txt": "old notes.txt"}


def _interrupting(out, log, runs):
    (out / "a.png").write_text("new a.png")
    raise KeyboardInterrupt()


def test_a_complete_force_run_replaces_the_output_and_keeps_other_files(tmp_path, monkeypatch):
    # Regression (review): an old monte_carlo.md stayed beside a new results.json
    # that had no Monte-Carlo key. Job files are replaced or removed; others kept.
    out = tmp_path / "out"
    out.mkdir()
    for name in ("fig3.png", "results.json", "monte_carlo.md", "notes.txt"):
        (out / name).write_text(f"old {name}")
    monkeypatch.setattr(reproduce_module, "_run", _fake_run(["fig3.png", "results.json"]))
    reproduce_module.reproduce(out, force=True, log=lambda m: None)
    assert {p.name: p.read_text() for p in out.iterdir()} == {
        "fig3.png": "new fig3.png", "results.json": "new results.json",
        "notes.txt": "old notes.txt"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_the_output_has_the_usual_permissions(tmp_path, monkeypatch):
    # Regression (review): mkdtemp/mkstemp made the folder 700 and files 600.
    monkeypatch.setattr(reproduce_module, "_run", _write_real_files)
    old = os.umask(0o022)
    try:
        reproduce_module.reproduce(tmp_path / "out", log=lambda m: None)
    finally:
        os.umask(old)
    assert (tmp_path / "out").stat().st_mode & 0o777 == 0o755
    assert (tmp_path / "out" / "tables.md").stat().st_mode & 0o777 == 0o644


def _write_real_files(out, log, runs):
    write_atomic(out / "tables.md", "x")
    return {}


def test_job_files_are_what_the_job_writes(produced):
    # JOB_FILES decides what --force replaces: it must list every file a run writes.
    out, _, _ = produced
    written = {p.name for p in out.iterdir()}
    assert written <= set(reproduce_module.JOB_FILES)
    assert set(reproduce_module.JOB_FILES) - written == {"monte_carlo.md"}


def test_checked_output_path_refuses_what_is_not_a_path():
    with pytest.raises(TypeError, match="out must be a path"):
        output_folder.checked_output_path(None, False)


@forked.ONE_SERVER
def test_sigterm_ends_the_command_in_one_line_and_writes_nothing(tmp_path):
    # A real process: SIGTERM during the job must leave no output folder and no
    # staging folder, print one line and exit with 130.
    out = tmp_path / "out"
    proc = forked.popen("import sys; from unsteady_ss import cli; sys.exit(cli.main(sys.argv[1:]))",
                        "reproduce", "--out", out)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not any(
            any(stage.iterdir()) for stage in tmp_path.iterdir()):
        time.sleep(0.05)  # until the job has written its first file into the staging folder
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    assert "unsteady-ss: interrupted; the output folder was left as it was" in err.splitlines()
    assert "Traceback" not in err
    assert list(tmp_path.iterdir()) == []
    assert os.path.exists(tmp_path)


def test_write_atomic_names_a_folder_or_a_missing_folder_and_leaves_nothing(tmp_path):
    # Regression: a folder as the path failed in os.replace naming the
    # temporary file ("Is a directory: '.x.abc.tmp' -> 'x'"), a missing
    # folder in mkstemp naming it too.
    with pytest.raises(ValueError, match="is a folder; give a file name"):
        write_atomic(tmp_path, "x")
    with pytest.raises(ValueError, match="cannot be written: its folder .* does not exist"):
        write_atomic(tmp_path / "missing" / "a.json", "x")
    assert list(tmp_path.iterdir()) == []
    write_atomic(tmp_path / "a.json", "x")  # a file in an existing folder is written whole
    assert (tmp_path / "a.json").read_text(encoding="utf-8") == "x"


def test_write_atomic_that_fails_writing_leaves_the_old_file_and_no_temporary_file(tmp_path):
    # the failure reaches the caller (it is not swallowed), and the file is the old one
    path = tmp_path / "a.json"
    path.write_text("old", encoding="utf-8")
    with pytest.raises(TypeError, match="must be str, not bytes"):
        write_atomic(path, b"new", mode="w")  # fails in the write, after mkstemp
    assert path.read_text(encoding="utf-8") == "old"
    assert list(tmp_path.iterdir()) == [path]


def test_write_atomic_interrupted_after_the_rename_keeps_the_new_file_and_the_interruption(
        tmp_path, monkeypatch):
    # an interruption (Ctrl-C) that lands after os.replace has renamed the temporary file:
    # there is no temporary file left to remove, and the caller gets the KeyboardInterrupt,
    # not a FileNotFoundError from removing one; the file is the new one, whole
    path = tmp_path / "a.json"
    path.write_text("old", encoding="utf-8")
    real_replace = os.replace

    def replace_then_interrupt(src, dst):
        real_replace(src, dst)
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "replace", replace_then_interrupt)
    with pytest.raises(KeyboardInterrupt):
        write_atomic(path, "new")
    assert path.read_text(encoding="utf-8") == "new"
    assert list(tmp_path.iterdir()) == [path]


def test_a_folder_without_write_permission_is_refused_before_any_work(
        tmp_path, monkeypatch, capsys):
    # os.access is the system's answer for this user; root may write anywhere (so the
    # suite may not see a folder of mode 555 refused), so the answer is given by hand
    access = os.access
    monkeypatch.setattr(os, "access", lambda path, mode, **kw: (
        False if Path(path) == tmp_path else access(path, mode, **kw)))
    monkeypatch.setattr(reproduce_module, "_run", _no_work)
    assert cli.main(["reproduce", "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"unsteady-ss: error: out {str(tmp_path / 'out')!r} cannot be written: no "
                   f"write permission in {str(tmp_path)!r}"]
    assert list(tmp_path.iterdir()) == []


def test_a_run_that_cannot_write_its_marker_is_refused_and_leaves_nothing(
        tmp_path, monkeypatch, capsys):
    # a full disk (ENOSPC) after the staging folder was made: the system's reason,
    # in one line, and the half-made box removed
    write_text = Path.write_text

    def full(self, *args, **kwargs):
        if self.name == ".unsteady-ss-run":
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(self))
        return write_text(self, *args, **kwargs)

    monkeypatch.setattr(Path, "write_text", full)
    monkeypatch.setattr(reproduce_module, "_run", _no_work)
    assert cli.main(["reproduce", "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"unsteady-ss: error: out {str(tmp_path / 'out')!r} cannot be written: "
                   f"{os.strerror(errno.ENOSPC)}"]
    assert list(tmp_path.iterdir()) == []


def test_an_output_folder_given_as_a_symbolic_link_is_filled_through_the_link(tmp_path):
    # was: the link replaced by a new folder, the user's file moved out of the
    # linked folder, the old results.json left there, and an OSError after the swap
    real = tmp_path / "real"
    real.mkdir()
    (real / "notes.txt").write_text("keep", encoding="utf-8")
    (real / "results.json").write_text("old", encoding="utf-8")
    link = tmp_path / "link"
    link.symlink_to(real, target_is_directory=True)
    with output_folder.staged_output(link, force=True, owned=("results.json",)) as stage:
        (stage / "results.json").write_text("new", encoding="utf-8")
    assert link.is_symlink() and link.resolve() == real.resolve()
    assert (real / "results.json").read_text(encoding="utf-8") == "new"
    assert (real / "notes.txt").read_text(encoding="utf-8") == "keep"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link", "real"]  # nothing left over


def test_write_atomic_writes_through_a_symbolic_link_and_refuses_other_modes(tmp_path):
    # was: the link replaced by a regular file, the linked file left as it was
    target = tmp_path / "target.json"
    target.write_text("old", encoding="utf-8")
    link = tmp_path / "link.json"
    link.symlink_to(target)
    write_atomic(link, "new")
    assert link.is_symlink() and target.read_text(encoding="utf-8") == "new"
    # was: mode "a" accepted and the file replaced rather than appended to
    with pytest.raises(ValueError, match="mode must be one of 'w', 'wb'; got 'a'"):
        write_atomic(target, "more", mode="a")
    assert target.read_text(encoding="utf-8") == "new"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.json", "target.json"]


@pytest.mark.parametrize("force", [False, True])
def test_the_current_working_folder_is_refused_as_out(tmp_path, monkeypatch, force):
    # was: the folder swapped away under the process, whose working folder
    # was then the deleted old one (os.listdir(".") == [], the files elsewhere)
    run = tmp_path / "run"
    run.mkdir()
    if force:
        (run / "keep.txt").write_text("x", encoding="utf-8")
    monkeypatch.chdir(run)
    with pytest.raises(ValueError, match="is the current working folder"):
        output_folder.checked_output_path(".", force)
    with pytest.raises(ValueError, match="is the current working folder"):
        output_folder.checked_output_path(str(run), force)
    assert os.listdir(".") == (["keep.txt"] if force else [])
    assert output_folder.checked_output_path("sub", force) == run / "sub"  # a subfolder is fine


def test_force_must_be_a_bool(tmp_path, monkeypatch):
    out = tmp_path / "out"
    out.mkdir()
    (out / "results.json").write_text("old", encoding="utf-8")
    monkeypatch.setattr(reproduce_module, "_run", _no_work)
    with pytest.raises(TypeError, match="force must be True or False; got 'no'"):
        reproduce_module.reproduce(out, force="no")  # was: taken as True, the output replaced
    with pytest.raises(TypeError, match="force must be True or False"):
        reproduce_module.reproduce(out, force=1)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


# --- the swap: a folder filled during the run, a failed rename, killed runs, the mode ---------

def _fill_as_folder(out):
    out.mkdir()
    (out / "results.json").write_text("mine results.json")  # a job file name: it was deleted
    (out / "mine.txt").write_text("mine")


def test_a_folder_made_and_filled_during_a_run_without_force_is_refused_and_kept(tmp_path,
                                                                                 monkeypatch):
    # was: `out` absent at the start, made and filled by the user while the job ran,
    # was swapped out as an earlier output: the user's results.json deleted, no error
    out = tmp_path / "out"
    monkeypatch.setattr(reproduce_module, "_run",
                        lambda stage, log, runs: (_fill_as_folder(out), {})[1])
    with pytest.raises(ValueError, match="out .* was filled during the run"):
        reproduce_module.reproduce(out, log=lambda m: None)
    assert {p.name: p.read_text() for p in out.iterdir()} == {
        "results.json": "mine results.json", "mine.txt": "mine"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]  # no staging folder left


@pytest.mark.parametrize("fill", [_fill_as_folder, lambda out: out.write_text("a file")])
def test_a_folder_filled_between_the_check_and_the_rename_is_refused_and_kept(tmp_path,
                                                                              monkeypatch, fill):
    # the re-check at the swap cannot close the race alone: the user fills `out` just
    # before the stage is renamed onto it; the rename must not replace it either
    out = tmp_path / "out"
    real_replace = os.replace

    def replace(src, dst):
        if os.fspath(dst) == os.fspath(out) and not os.path.lexists(out):
            fill(out)
        return real_replace(src, dst)

    with pytest.raises(ValueError, match="out .* was filled during the run"):
        with output_folder.staged_output(out, owned=("results.json",)) as stage:
            (stage / "results.json").write_text("new")
            monkeypatch.setattr(os, "replace", replace)
    monkeypatch.undo()
    before = tmp_path / "expected"
    fill(before)
    if before.is_dir():
        assert {p.name: p.read_text() for p in out.iterdir()} == {
            p.name: p.read_text() for p in before.iterdir()}
    else:
        assert out.read_text() == before.read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["expected", "out"]


def _earlier_output(out):
    out.mkdir()
    for name in ("fig3.png", "results.json", "monte_carlo.md", "notes.txt", "z_notes.txt"):
        (out / name).write_text(f"old {name}")
    return {p.name: p.read_text() for p in out.iterdir()}


@pytest.mark.parametrize("failing", ["stage", "notes.txt", "z_notes.txt"])
def test_a_rename_failing_during_the_swap_puts_the_earlier_output_back(tmp_path, monkeypatch,
                                                                       failing):
    # was: the rename of the stage onto `out` failing after `out` had been moved aside
    # left no `out` at all and the earlier output in a hidden folder beside it
    out = tmp_path / "out"
    expected = _earlier_output(out)
    real_replace = os.replace
    failed = []

    def replace(src, dst):  # fails once: the stage's rename onto `out`, or a kept file's
        moving_stage = os.fspath(dst) == os.fspath(out)
        if not failed and ((failing == "stage" and moving_stage)
                           or os.path.basename(src) == failing):
            failed.append(src)
            raise OSError(5, "Input/output error (simulated)")
        return real_replace(src, dst)

    monkeypatch.setattr(reproduce_module, "_run", _fake_run(["fig3.png", "results.json"]))
    monkeypatch.setattr(os, "replace", replace)
    with pytest.raises(OSError, match="simulated"):
        reproduce_module.reproduce(out, force=True, log=lambda m: None)
    monkeypatch.undo()
    assert failed
    assert {p.name: p.read_text() for p in out.iterdir()} == expected
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


_KILLED_RUN = """
import os, signal, sys
from pathlib import Path
from unsteady_ss import _output_folder as output_folder
out, when = Path(sys.argv[1]), sys.argv[2]
real_replace = os.replace
def replace(src, dst):
    if when == "swap" and os.fspath(dst) == os.fspath(out):
        os.kill(os.getpid(), signal.SIGKILL)  # between the two renames of the swap
    real_replace(src, dst)
    if when == "swapped" and os.fspath(dst) == os.fspath(out):
        os.kill(os.getpid(), signal.SIGKILL)  # the new output in place, its box not yet removed
os.replace = replace
with output_folder.staged_output(out, force=True, owned=("results.json",)) as stage:
    (stage / "results.json").write_text("killed run")
    if when == "run":
        os.kill(os.getpid(), signal.SIGKILL)
"""


@forked.ONE_SERVER
@pytest.mark.parametrize("when", ["run", "swap"])
def test_a_killed_run_s_leftovers_are_cleaned_by_the_next_run(tmp_path, when):
    # was: a run killed (SIGKILL, power cut) left its hidden staging folder for ever;
    # killed between the renames of the swap, `out` was gone and the earlier output hidden
    out = tmp_path / "out"
    expected = _earlier_output(out)
    proc = forked.run(_KILLED_RUN, out, when, timeout=120)
    assert proc.returncode == -signal.SIGKILL, proc.stderr
    assert len(list(tmp_path.iterdir())) == (2 if when == "run" else 1)  # the leftover
    user_folder = tmp_path / ".out.partial-mine"  # a user's folder of that name is kept
    user_folder.mkdir()
    with contextlib.ExitStack() as stack:
        if when == "swap":  # the earlier output is put back, and said so
            stack.enter_context(pytest.warns(RuntimeWarning, match="killed run .* put back"))
        with output_folder.staged_output(out, force=True, owned=("results.json",)) as stage:
            (stage / "results.json").write_text("new")
    assert sorted(p.name for p in tmp_path.iterdir()) == [".out.partial-mine", "out"]
    expected["results.json"] = "new"  # the rest of the earlier output is not in `owned`: kept
    assert {p.name: p.read_text() for p in out.iterdir()} == expected


@forked.ONE_SERVER
def test_a_killed_run_s_earlier_output_is_put_back_before_the_check(tmp_path):
    # the earlier output hidden by a run killed mid-swap is put back first, so a run
    # without force is refused as "not empty" instead of writing a fresh `out`
    out = tmp_path / "out"
    expected = _earlier_output(out)
    proc = forked.run(_KILLED_RUN, out, "swap", timeout=120)
    assert proc.returncode == -signal.SIGKILL, proc.stderr
    assert not out.exists()
    with pytest.raises(ValueError, match="not empty"):
        with pytest.warns(RuntimeWarning, match="put back"):
            with output_folder.staged_output(out, owned=("results.json",)):
                raise AssertionError("a run without force started on a hidden earlier output")
    assert {p.name: p.read_text() for p in out.iterdir()} == expected
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


@forked.ONE_SERVER
def test_a_run_killed_after_its_swap_whose_output_was_moved_away_gets_its_earlier_back(
        tmp_path):
    # killed once the stage was renamed onto `out` (its box, with the earlier output's
    # owned files, not yet removed), and the new output then renamed away by the user: the
    # box holds the earlier output but no stage, and nothing is moved back from one
    out, mine = tmp_path / "out", tmp_path / "mine"
    expected = _earlier_output(out)
    proc = forked.run(_KILLED_RUN, out, "swapped", timeout=120)
    assert proc.returncode == -signal.SIGKILL, proc.stderr
    out.rename(mine)  # the new output, whole: the kept files and the killed run's own
    assert {p.name: p.read_text() for p in mine.iterdir()} == expected | {
        "results.json": "killed run"}
    with pytest.warns(RuntimeWarning, match="killed run .* put back"):
        with output_folder.staged_output(out, force=True, owned=("results.json",)) as stage:
            (stage / "results.json").write_text("new")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine", "out"]
    assert {p.name: p.read_text() for p in out.iterdir()} == {"results.json": "new"}


def test_a_live_run_s_staging_folder_is_not_cleaned(tmp_path):
    out = tmp_path / "out"
    with output_folder.staged_output(out, force=True, owned=("a",)) as outer:
        (outer / "a").write_text("outer")
        with output_folder.staged_output(out, force=True, owned=("a",)) as inner:
            (inner / "a").write_text("inner")
        assert (outer / "a").read_text() == "outer"  # this process is alive: not cleaned
    assert (out / "a").read_text() == "outer"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


@pytest.mark.parametrize("force, filled", [(True, True), (False, False)])
def test_an_existing_folder_keeps_its_mode(tmp_path, monkeypatch, force, filled):
    # was: --force turned a 700 folder (or an empty one given as out) into 755
    out = tmp_path / "out"
    out.mkdir()
    if filled:
        (out / "results.json").write_text("old")
    out.chmod(0o700)
    monkeypatch.setattr(reproduce_module, "_run", _write_real_files)
    old = os.umask(0o022)
    try:
        reproduce_module.reproduce(out, force=force, log=lambda m: None)
    finally:
        os.umask(old)
    assert out.stat().st_mode & 0o7777 == 0o700
    assert (out / "tables.md").read_text() == "x"


_WAITING_RUN = """
import sys
from pathlib import Path
from unsteady_ss import _output_folder as output_folder
with output_folder.staged_output(Path(sys.argv[1]), force=True, owned=("a",)) as stage:
    (stage / "a").write_text("other")
    print("ready", flush=True)
    sys.stdin.read()
"""


@forked.ONE_SERVER
def test_another_live_run_s_staging_folder_is_not_cleaned(tmp_path):
    # the clean-up removes only the boxes of runs that died: a run still going keeps its own
    out = tmp_path / "out"
    proc = forked.popen(_WAITING_RUN, out)
    try:
        assert proc.stdout.readline() == "ready\n"
        with output_folder.staged_output(out, owned=("a",)) as stage:
            (stage / "a").write_text("this")
        assert (out / "a").read_text() == "this"
        assert len(list(tmp_path.iterdir())) == 2  # the other run's box is still there
    finally:
        proc.communicate("", timeout=120)
    assert proc.returncode == 0
    assert (out / "a").read_text() == "other"  # it swapped its output in with force
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_a_failed_roll_back_names_the_folder_holding_the_earlier_output(tmp_path, monkeypatch):
    # nothing silent: if putting the earlier output back fails too, the error says where it is
    out = tmp_path / "out"
    expected = _earlier_output(out)
    real_replace = os.replace

    def replace(src, dst):  # every rename onto `out` fails: the swap's and the roll-back's
        if os.fspath(dst) == os.fspath(out):
            raise OSError(5, "Input/output error (simulated)")
        return real_replace(src, dst)

    monkeypatch.setattr(os, "replace", replace)
    with pytest.raises(OSError, match="putting the earlier output back .* move it back by "
                                      "hand") as info:
        with output_folder.staged_output(out, force=True, owned=("results.json",)) as stage:
            (stage / "results.json").write_text("new")
    monkeypatch.undo()
    held = Path(re.search(r"it is in '([^']*)'", str(info.value)).group(1))
    assert {p.name: p.read_text() for p in held.iterdir()} == expected
    assert not out.exists()


def _user_meddles_after_the_swap(out, monkeypatch, meddle):
    """Patch ``os.replace`` so that `meddle` runs the moment the new output becomes `out`."""
    real_replace = os.replace

    def replace(src, dst):
        real_replace(src, dst)
        if os.fspath(dst) == os.fspath(out) and ".partial-" in os.fspath(src):
            meddle()

    monkeypatch.setattr(os, "replace", replace)


def _user_meddles_before_the_swap(out, monkeypatch, meddle):
    """Patch ``os.replace`` so that `meddle` runs just before the stage's rename onto `out`."""
    real_replace = os.replace

    def replace(src, dst):
        if os.fspath(dst) == os.fspath(out) and os.path.basename(src) == "output":
            meddle()
        return real_replace(src, dst)

    monkeypatch.setattr(os, "replace", replace)


def _remove_and_refill(out):
    for p in out.iterdir():
        p.unlink()
    out.rmdir()
    out.mkdir()
    (out / "mine.txt").write_text("user mine.txt")


@pytest.mark.parametrize("meddle", ["rename", "remove_and_refill"])
def test_a_user_meddling_right_after_the_swap_loses_nothing(tmp_path, monkeypatch, meddle):
    # was (seen as a flaky thread fuzz under load): the files kept from the earlier output
    # were moved into `out` after the swap, so a user renaming or removing `out` in that
    # moment made the move fail; the roll-back then either failed (the earlier output left
    # in a hidden folder) or moved the user's new folder aside and deleted it (mine.txt
    # lost). The reference: the files each party wrote, by name and content.
    out = tmp_path / "out"
    expected = _earlier_output(out)
    renamed = tmp_path / "renamed"
    _user_meddles_after_the_swap(
        out, monkeypatch, (lambda: os.rename(out, renamed)) if meddle == "rename"
        else (lambda: _remove_and_refill(out)))
    with output_folder.staged_output(out, force=True, owned=("fig3.png", "results.json")) as st:
        (st / "results.json").write_text("new")
    monkeypatch.undo()
    expected.update({"results.json": "new"})
    del expected["fig3.png"]  # owned, not written by this run: removed
    if meddle == "rename":  # the new output whole, with the kept files, where the user put it
        assert {p.name: p.read_text() for p in renamed.iterdir()} == expected
        assert sorted(p.name for p in tmp_path.iterdir()) == ["renamed"]
    else:  # the user's own folder, as the user left it
        assert {p.name: p.read_text() for p in out.iterdir()} == {"mine.txt": "user mine.txt"}
        assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_a_folder_made_between_the_renames_of_a_force_swap_gets_the_kept_files(tmp_path,
                                                                              monkeypatch):
    # was (seen in the thread fuzz under load): a user's folder made at `out` while the
    # earlier output was moved aside made both the swap and the roll-back fail; the earlier
    # output was left in a hidden folder, with an obscure OSError. Now the user's folder
    # stays, the run is refused, and the earlier output's kept files join the user's folder
    # (as they would have joined the run's); its job files go, as force allowed.
    out = tmp_path / "out"
    expected = _earlier_output(out)

    def make_folder():  # the user's mkdir and file, just before the stage's rename
        out.mkdir()
        (out / "mine.txt").write_text("user mine.txt")

    _user_meddles_before_the_swap(out, monkeypatch, make_folder)
    with pytest.raises(ValueError, match="filled during the run"):
        with output_folder.staged_output(out, force=True, owned=("fig3.png", "results.json")) \
                as stage:
            (stage / "results.json").write_text("new")
    monkeypatch.undo()
    expected = {n: v for n, v in expected.items() if n not in ("fig3.png", "results.json")}
    assert {p.name: p.read_text() for p in out.iterdir()} == {**expected,
                                                              "mine.txt": "user mine.txt"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_a_file_put_between_the_renames_of_a_force_swap_is_kept(tmp_path, monkeypatch):
    # the same moment, a file put at `out`, over an earlier output of job files only:
    # the file stays, the run is refused, the earlier job files go (force allowed it)
    out = tmp_path / "out"
    out.mkdir()
    (out / "results.json").write_text("old")
    _user_meddles_before_the_swap(out, monkeypatch, lambda: out.write_text("user file"))
    with pytest.raises(ValueError, match="filled during the run"):
        with output_folder.staged_output(out, force=True, owned=("results.json",)) as stage:
            (stage / "results.json").write_text("new")
    monkeypatch.undo()
    assert out.read_text() == "user file"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_a_file_put_between_the_renames_over_user_files_sets_the_earlier_output_beside(
        tmp_path, monkeypatch):
    # and over an earlier output with files of the user's: they cannot join a file, so the
    # earlier output, whole, goes to a visible sibling that the refusal names
    out = tmp_path / "out"
    expected = _earlier_output(out)
    _user_meddles_before_the_swap(out, monkeypatch, lambda: out.write_text("user file"))
    with pytest.raises(ValueError, match="made a file during the run.*earlier output moved"):
        with output_folder.staged_output(out, force=True, owned=("results.json",)) as stage:
            (stage / "results.json").write_text("new")
    monkeypatch.undo()
    assert out.read_text() == "user file"
    aside = [p for p in tmp_path.iterdir() if p.name != "out"]
    assert [p.name.startswith("out.earlier-") for p in aside] == [True]
    assert {p.name: p.read_text() for p in aside[0].iterdir()} == expected


def test_a_folder_made_between_the_renames_holding_a_kept_name_sets_the_earlier_output_beside(
        tmp_path, monkeypatch):
    # the folder the user made at `out` has a file of the name of a kept one (notes.txt):
    # nothing is overwritten, so the earlier output, whole, goes to a visible sibling that
    # the refusal names, and the user's folder stays as the user left it
    out = tmp_path / "out"
    expected = _earlier_output(out)

    def make_folder():
        out.mkdir()
        (out / "notes.txt").write_text("user notes.txt")

    _user_meddles_before_the_swap(out, monkeypatch, make_folder)
    # before: the kept files before the clash in name order had gone into the user's
    # folder, and the refusal said "was made a file"
    with pytest.raises(ValueError, match=r"was made a folder that holds 'notes\.txt' during "
                                         "the run.*earlier output moved to") as info:
        with output_folder.staged_output(out, force=True, owned=("fig3.png", "results.json")) \
                as stage:
            (stage / "results.json").write_text("new")
    monkeypatch.undo()
    assert {p.name: p.read_text() for p in out.iterdir()} == {"notes.txt": "user notes.txt"}
    aside = [p for p in tmp_path.iterdir() if p.name != "out"]
    assert [p.name.startswith("out.earlier-") for p in aside] == [True]
    assert str(aside[0]) in str(info.value)
    assert {p.name: p.read_text() for p in aside[0].iterdir()} == expected


def test_a_folder_renamed_just_before_the_force_swap_is_left_where_the_user_put_it(
        tmp_path, monkeypatch):
    # `out` is filled when the swap looks at it, then renamed by the user before its own
    # rename aside: nothing is left to keep, and the new output goes in as `out` alone
    out = tmp_path / "out"
    expected = _earlier_output(out)
    renamed = tmp_path / "renamed"
    real_replace = os.replace

    def replace(src, dst):
        if os.fspath(src) == os.fspath(out) and os.path.basename(dst) == "earlier":
            real_replace(out, renamed)  # the user's rename, just before
        return real_replace(src, dst)

    monkeypatch.setattr(os, "replace", replace)
    with output_folder.staged_output(out, force=True, owned=("fig3.png", "results.json")) as st:
        (st / "results.json").write_text("new")
    monkeypatch.undo()
    assert {p.name: p.read_text() for p in out.iterdir()} == {"results.json": "new"}
    assert {p.name: p.read_text() for p in renamed.iterdir()} == expected
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out", "renamed"]


@pytest.mark.parametrize("put, now", [(lambda out, tmp: out.write_text("a file"), "a file"),
                                      (lambda out, tmp: out.symlink_to(tmp / "elsewhere"),
                                       "a link")])
def test_a_file_or_a_link_put_as_out_during_the_run_is_refused_and_kept(tmp_path, monkeypatch,
                                                                        put, now):
    # always refused, even with force: the swap would replace the user's file or link
    out = tmp_path / "out"
    (tmp_path / "elsewhere").mkdir()
    monkeypatch.setattr(reproduce_module, "_run",
                        lambda stage, log, runs: (put(out, tmp_path), {})[1])
    with pytest.raises(ValueError, match=f"was filled during the run .* it is now {now};"):
        reproduce_module.reproduce(out, force=True, log=lambda m: None)
    if now == "a file":
        assert out.read_text() == "a file"
    else:
        assert out.is_symlink() and os.readlink(out) == str(tmp_path / "elsewhere")
        assert list((tmp_path / "elsewhere").iterdir()) == []
    assert sorted(p.name for p in tmp_path.iterdir()) == ["elsewhere", "out"]


def test_an_out_below_missing_folders_is_made_with_them(tmp_path, monkeypatch):
    # the check walks up to the nearest folder that exists (tmp_path) and finds it writable
    monkeypatch.setattr(reproduce_module, "_run", _write_real_files)
    out = tmp_path / "a" / "b" / "out"
    reproduce_module.reproduce(out, log=lambda m: None)
    assert {p.name: p.read_text() for p in out.iterdir()} == {"tables.md": "x"}
    assert [p.name for p in (tmp_path / "a" / "b").iterdir()] == ["out"]


def test_a_removed_working_folder_does_not_stop_a_run_into_another_folder(tmp_path,
                                                                          monkeypatch):
    # os.getcwd() fails once the working folder is removed: `out` cannot be it
    gone = tmp_path / "gone"
    gone.mkdir()
    monkeypatch.chdir(gone)
    gone.rmdir()
    out = tmp_path / "out"
    out.mkdir()
    monkeypatch.setattr(reproduce_module, "_run", _write_real_files)
    reproduce_module.reproduce(out, log=lambda m: None)
    assert {p.name: p.read_text() for p in out.iterdir()} == {"tables.md": "x"}


def test_a_parent_folder_that_cannot_be_opened_is_written_unlocked(tmp_path, monkeypatch):
    # the flock needs the folder open for reading; where the OS refuses that (a folder of
    # mode 0o300, for a user other than root), the run still writes its output
    real_open = os.open
    opened = []

    def refusing_open(path, flags, *args, **kwargs):
        if flags & os.O_DIRECTORY:
            opened.append(os.fspath(path))
            raise PermissionError(errno.EACCES, "Permission denied (simulated)", path)
        return real_open(path, flags, *args, **kwargs)

    monkeypatch.setattr(reproduce_module, "_run", _write_real_files)
    monkeypatch.setattr(os, "open", refusing_open)
    reproduce_module.reproduce(tmp_path / "out", log=lambda m: None)
    monkeypatch.undo()
    assert opened and set(opened) == {str(tmp_path)}  # the lock was tried, and refused
    assert {p.name: p.read_text() for p in (tmp_path / "out").iterdir()} == {"tables.md": "x"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_the_box_of_another_user_s_live_run_is_not_cleaned(tmp_path, monkeypatch):
    # os.kill(pid, 0) raises PermissionError for a live process of another user (the
    # tests run as root here, so the OS's answer is simulated): that run lives, its box stays
    out = tmp_path / "out"
    box = tmp_path / ".out.partial-other"
    (box / "output").mkdir(parents=True)
    (box / "output" / "a").write_text("other")
    (box / ".unsteady-ss-run").write_text(f"424242 {socket.gethostname()}\n", encoding="utf-8")
    asked = []

    def kill(pid, sig):
        asked.append((pid, sig))
        raise PermissionError(errno.EPERM, "Operation not permitted (simulated)")

    monkeypatch.setattr(os, "kill", kill)
    with output_folder.staged_output(out, owned=("a",)) as stage:
        (stage / "a").write_text("this")
    monkeypatch.undo()
    assert asked == [(424242, 0)]
    assert (out / "a").read_text() == "this"
    assert (box / "output" / "a").read_text() == "other"
    assert sorted(p.name for p in tmp_path.iterdir()) == [".out.partial-other", "out"]
