"""The main job's output folder: staged aside, swapped in whole, never half-written.

Every file of a run is written into a temporary sibling of the output
folder; only when the run is complete is that folder swapped in. An
interrupted run (an error, Ctrl-C, ``SIGTERM``) removes its staging folder
and leaves the output folder as it was: either absent, or the previous,
complete output. The output folder is checked again at the swap (a folder
another program filled meanwhile is refused, not replaced), a failed swap
is rolled back, and what a killed run (``SIGKILL``) left is cleaned up by
the next run into the same folder.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import glob
import os
import shutil
import signal
import socket
import stat
import tempfile
import threading
import warnings
from pathlib import Path

from ._validation import as_path

__all__ = ["checked_output_path", "staged_output"]

#: In the box (the hidden sibling ``.<out>.partial-*`` that a run makes):
#: the process that made it (``"<pid> <host>"``), the staged output, and the
#: earlier output while the swap lasts. Only boxes with the marker are ever
#: removed by another run.
_MARKER, _STAGE, _EARLIER = ".unsteady-ss-run", "output", "earlier"
_BOX_INFIX = ".partial-"
#: The errors of a rename onto `out` that another program occupied (a folder with files, a file).
_OCCUPIED = (errno.ENOTEMPTY, errno.EEXIST, errno.ENOTDIR, errno.EISDIR)


def checked_output_path(out, force):
    """Return `out` as an absolute Path that the job may fill, or refuse it naming `out`.

    Parameters
    ----------
    out : str or path-like
        The output folder: absent, an empty folder, or (with `force`) a
        folder with an earlier output; a symbolic link stands for the
        folder it links to. Not the current working folder.
    force : bool
        Whether a non-empty folder may be replaced (a bool: the caller's
        face, :func:`unsteady_ss.paper.reproduce.reproduce`, checked it).

    Returns
    -------
    pathlib.Path
        The folder (a link resolved), absolute.

    Raises
    ------
    TypeError
        If `out` is not a path.
    ValueError
        If `out` is a file, the working folder, not empty (without
        `force`), or cannot be created or written.

    See Also
    --------
    staged_output : The staging folder that is swapped in as `out`.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from unsteady_ss._output_folder import checked_output_path
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     _ = (Path(tmp) / "keep.txt").write_text("x")
    ...     print(checked_output_path(Path(tmp) / "new", force=False).name)
    ...     try:
    ...         checked_output_path(tmp, force=False)
    ...     except ValueError as exc:
    ...         print(str(exc).split("; ")[1])
    new
    use --force to replace its output
    """
    path = _target(as_path(out, "out"))
    if path.exists() and not path.is_dir():
        raise ValueError(f"out must be a folder; got the file {str(out)!r}")
    if path.is_dir() and _is_working_folder(path):
        raise ValueError(f"out {str(out)!r} is the current working folder: the output is "
                         "swapped in as a new folder, which would leave this process (and "
                         "your shell) in the deleted old one; give a subfolder, or run from "
                         "another folder")
    if not force and _now(path)[0] == "filled":  # (a folder renamed meanwhile: absent)
        raise ValueError(f"out {str(out)!r} is not empty; use --force to replace its output")
    ancestor = _nearest_existing(path.parent)
    if not ancestor.is_dir():
        raise ValueError(f"out {str(out)!r} cannot be created: {str(ancestor)!r} is a file")
    if not os.access(ancestor, os.W_OK | os.X_OK):
        raise ValueError(f"out {str(out)!r} cannot be written: no write permission in "
                         f"{str(ancestor)!r}")
    return path


def _target(path):
    """`path` absolute (``~`` expanded); a symbolic link: the folder it links to."""
    path = path.expanduser().absolute()
    # fill the folder it links to: the swap would replace the link
    return path.resolve() if path.is_symlink() else path


def _nearest_existing(path):
    """`path`, or its nearest ancestor that exists (a folder is created below it)."""
    while not path.exists():
        path = path.parent
    return path


def _is_working_folder(path):
    """Whether `path` is the process's current working folder."""
    try:
        return os.path.samefile(path, os.getcwd())
    except OSError:  # the working folder was removed
        return False


@contextlib.contextmanager
def staged_output(out, *, force=False, owned=()):
    """Yield a staging folder; on success swap it in as `out`, else remove it.

    Files of an earlier output whose names are in `owned` (the files the job
    may write) are replaced or, if this run does not write them, removed, so
    that no stale output stays beside the new one; any other file of the
    folder is kept (moved into the new folder). A new folder gets the usual
    permissions (``0o777`` less the umask), a folder replaced keeps its
    mode. ``SIGTERM`` is turned into ``KeyboardInterrupt`` while the run
    lasts (in the main thread), so that the staging folder is removed on
    either signal.

    `out` is checked again at the swap: a folder made or filled while the
    run lasted is refused, not replaced, unless `force`; a file or a link
    put there is always refused. A rename of the swap that fails puts the earlier output
    back; a folder another program made as `out` between the swap's renames is kept
    (the run refused) and gets the earlier output's files not in `owned`. The staging folders (hidden siblings of `out`, marked with the
    process that made them) of runs that were killed are removed when the
    next run into `out` starts; an earlier output such a run had moved
    aside is put back first (with a :class:`RuntimeWarning`).

    Parameters
    ----------
    out : str or os.PathLike
        The output folder.
    force : bool
        Replace an earlier output there.
    owned : iterable of str
        Names of the files the job may write.

    Yields
    ------
    pathlib.Path
        The staging folder to write into.

    Raises
    ------
    ValueError, TypeError
        If `out` cannot take the output (checked before any work), or, at
        the swap, `out` was filled during the run (without `force`), or
        made a file or a link; `out` is then left as it is and the run's
        output discarded.
    OSError
        If a rename of the swap fails (the earlier output is put back; if
        that fails too, the message names the hidden folder holding it).

    Warns
    -----
    RuntimeWarning
        When the earlier output of a killed run is put back as `out`.

    See Also
    --------
    checked_output_path : The checks of `out`, before any work.
    unsteady_ss.paper.reproduce.reproduce : The main job, which writes through it.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from unsteady_ss._output_folder import staged_output
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     out = Path(tmp) / "out"
    ...     with staged_output(out, owned=["a.txt"]) as stage:
    ...         _ = (stage / "a.txt").write_text("done")
    ...         print(out.exists())  # not yet: the stage is swapped in at the end
    ...     print(sorted(p.name for p in out.iterdir()))
    False
    ['a.txt']
    """
    owned = set(owned)
    target = checked_output_path(out, force)
    with _swap_lock(target.parent):
        if _recover_dead_runs(target, owned):  # an earlier output is back: check it as such
            target = checked_output_path(out, force)
    with _termination_as_interrupt():
        box = None
        try:
            with _signals_blocked():  # a signal now would leave a box (with no marker)
                box = _new_box(target, out)
            yield box / _STAGE
            with _swap_lock(target.parent):
                _swap_in(box, target, out, force, owned)
        except BaseException:
            if box is not None and not (box / _EARLIER).exists():  # else: see _roll_back
                shutil.rmtree(box, ignore_errors=True)
            raise


@contextlib.contextmanager
def _swap_lock(folder):
    """Hold an exclusive lock on `folder` (``flock``) while a run swaps or cleans up there.

    Runs into one folder, in threads or processes, then swap one at a time:
    a second run's swap would otherwise move the first's new output aside
    between the first's two renames (and its roll-back fail). A folder that
    cannot be opened for reading is left unlocked.
    """
    try:
        fd = os.open(folder, os.O_RDONLY | os.O_DIRECTORY)
    except OSError:
        yield
        return
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # releases the lock


def _new_box(target, out):
    """Make the box of a run beside `target`: the marker and the (empty) staging folder."""
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        box = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}{_BOX_INFIX}"))
    except OSError as exc:
        raise ValueError(f"out {str(out)!r} cannot be written: {exc.strerror or exc}") from exc
    try:
        (box / _MARKER).write_text(f"{os.getpid()} {socket.gethostname()}\n", encoding="utf-8")
        (box / _STAGE).mkdir()  # 0o777 less the umask
    except OSError as exc:
        shutil.rmtree(box, ignore_errors=True)
        raise ValueError(f"out {str(out)!r} cannot be written: {exc.strerror or exc}") from exc
    return box


def _swap_in(box, target, out, force, owned):
    """Replace `target` by the box's stage; keep the old folder's files not in `owned`.

    `target` is looked at once (:func:`_now`): a folder renamed or removed by
    the user meanwhile is taken as absent, not met as a FileNotFoundError.
    """
    stage = box / _STAGE
    with _signals_blocked():
        now, mode = _now(target)
        if now in ("link", "file") or (now == "filled" and not force):
            raise _filled_during_run(target, out)
        if mode is not None:  # a folder replaced keeps its mode
            stage.chmod(mode)
        try:
            if now != "filled" or not _replace_keeping(stage, box / _EARLIER, target, owned):
                os.replace(stage, target)  # onto nothing or an empty folder, else it fails
        except OSError as exc:
            if exc.errno not in _OCCUPIED or (box / _EARLIER).exists():
                raise
            raise _filled_during_run(target, out) from exc
        shutil.rmtree(box)


def _now(target):
    """What `target` is now: ``"absent"``, ``"link"``, ``"file"``, ``"empty"`` or ``"filled"``
    (a folder), and a folder's mode (else None)."""
    try:
        info = os.lstat(target)
        if stat.S_ISLNK(info.st_mode) or not stat.S_ISDIR(info.st_mode):
            return ("link" if stat.S_ISLNK(info.st_mode) else "file"), None
        with os.scandir(target) as entries:
            filled = any(True for _ in entries)
    except (FileNotFoundError, NotADirectoryError):  # renamed or removed meanwhile (or a file
        # stands for one of its folders: refused by the caller)
        return "absent", None
    return ("filled" if filled else "empty"), stat.S_IMODE(info.st_mode)


def _filled_during_run(target, out):
    """The ValueError for an `out` that another program filled while the run lasted."""
    now = ("a link" if target.is_symlink() else "a folder with files" if target.is_dir()
           else "a file")
    return ValueError(f"out {str(out)!r} was filled during the run (by another program?): it "
                      f"is now {now}; it was left as it is and this run's output discarded; "
                      "use --force to replace a folder's output, or give another folder")


def _replace_keeping(stage, earlier, target, owned):
    """Swap `stage` in as `target` by renames; on any failure put the earlier output back.

    The files kept from the earlier output are moved into the stage before it
    is renamed onto `target`, so that the rename is the swap's last step: once
    the new output is in place, nothing of the run touches `target` again (a
    user may rename or remove it at once and lose nothing).

    Returns False, having changed nothing, if `target` was gone before its rename.
    """
    try:
        os.replace(target, earlier)
    except FileNotFoundError:  # renamed or removed since it was looked at: nothing to keep
        return False
    kept = []  # the names moved into the stage so far
    try:
        _move_kept(earlier, stage, owned, kept)
        os.replace(stage, target)
    except BaseException as exc:
        _roll_back(stage, earlier, target, kept, exc)
        raise
    return True


def _move_kept(earlier, stage, owned, kept):
    """Move the files of `earlier` not in `owned` (nor in `stage`) into `stage`, into `kept`."""
    for entry in sorted(earlier.iterdir()):
        if entry.name not in owned and not os.path.lexists(stage / entry.name):
            os.replace(entry, stage / entry.name)
            kept.append(entry.name)


def _roll_back(stage, earlier, target, kept, error):
    """Put the earlier output back as `target` (its kept files back from the stage); name it
    if that fails."""
    try:
        for name in reversed(kept):
            os.replace(stage / name, earlier / name)
        try:
            os.replace(earlier, target)
        except OSError as exc:
            if exc.errno not in _OCCUPIED:
                raise
            taken = _give_kept(earlier, target, kept)
            if taken is not None:  # set the earlier output beside what took its place
                aside = tempfile.mkdtemp(dir=target.parent, prefix=f"{target.name}.earlier-")
                os.replace(earlier, aside)
                raise ValueError(f"out {str(target)!r} was made {taken} during the run (by "
                                 f"another program?): it was left as it is, this run's output "
                                 f"discarded, and the earlier output moved to {aside!r}") \
                    from error
    except OSError as exc:
        raise OSError(f"the swap of the new output into {str(target)!r} failed ({error}), and "
                      f"so did putting the earlier output back ({exc}): it is in "
                      f"{str(earlier)!r}; move it back by hand") from exc


def _give_kept(earlier, target, kept):
    """Move the `kept` files of `earlier` into the folder another program made as `target`
    between the swap's renames (that folder replaced the earlier output, as this run's
    would have), `earlier` then removed; return None, or what took the place of `target`
    if they cannot all go (nothing moved then). Nothing is overwritten; with no kept
    files, what took the place of `target` may be a file too."""
    if kept and (target.is_symlink() or not target.is_dir()):
        return "a link" if target.is_symlink() else "a file"
    clash = [name for name in kept if os.path.lexists(target / name)]
    if clash:
        return f"a folder that holds {clash[0]!r}"
    for name in kept:
        os.replace(earlier / name, target / name)
    shutil.rmtree(earlier)
    return None


def _recover_dead_runs(target, owned):
    """Remove the boxes of killed runs into `target`; return whether an earlier output is back."""
    restored = False
    boxes = sorted(target.parent.glob(f".{glob.escape(target.name)}{_BOX_INFIX}*"))
    for box in boxes:
        if not _run_died(box):
            continue
        earlier = box / _EARLIER
        if earlier.is_dir() and not os.path.lexists(target):  # killed between the renames
            _take_back_kept(box / _STAGE, earlier, owned)
            os.replace(earlier, target)
            restored = True
        shutil.rmtree(box, ignore_errors=True)
    if restored:
        warnings.warn(f"an earlier output in {str(target)!r} that a killed run had moved aside "
                      "was put back", RuntimeWarning,
                      stacklevel=4)  # the `with staged_output(...)`: past the generator
    return restored


def _take_back_kept(stage, earlier, owned):
    """Move the files a killed run had moved from `earlier` into its `stage` back."""
    if stage.is_dir():
        for entry in sorted(stage.iterdir()):
            if entry.name not in owned and not os.path.lexists(earlier / entry.name):
                os.replace(entry, earlier / entry.name)


def _run_died(box):
    """Whether `box` is a box of this package's whose run (on this host) no longer lives."""
    try:
        pid, host = (box / _MARKER).read_text(encoding="utf-8").split()
        pid = int(pid)
    except (OSError, ValueError):  # no marker: not a box of this package's, or a user's folder
        return False
    if host != socket.gethostname() or pid <= 0 or pid == os.getpid():
        return False
    try:
        os.kill(pid, 0)  # POSIX: signal 0 only asks whether the process exists
    except ProcessLookupError:
        return True
    except OSError:  # it exists, but is another user's
        return False
    return False


@contextlib.contextmanager
def _termination_as_interrupt():
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


@contextlib.contextmanager
def _signals_blocked():
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    signals = {signal.SIGINT, signal.SIGTERM}
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, signals)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)
