"""The main job's output folder is written whole or not at all (issue: no silent answers)."""

import os
import signal
import subprocess
import sys
import time

import pytest

from unsteady_ss import cli
from unsteady_ss._files import write_atomic
from unsteady_ss.paper import _output_folder as output_folder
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


def test_sigterm_ends_the_command_in_one_line_and_writes_nothing(tmp_path):
    # A real process: SIGTERM during the job must leave no output folder and no
    # staging folder, print one line and exit with 130.
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-c", "import sys; from unsteady_ss import cli; "
                             "sys.exit(cli.main(sys.argv[1:]))", "reproduce", "--out", str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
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
