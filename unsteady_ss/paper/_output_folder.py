"""The main job's output folder: staged aside, swapped in whole, never half-written.

Every file of a run is written into a temporary sibling of the output
folder; only when the run is complete is that folder swapped in. An
interrupted run (an error, Ctrl-C, ``SIGTERM``) removes its staging folder
and leaves the output folder as it was: either absent, or the previous,
complete output.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import tempfile
import threading
import uuid
from pathlib import Path

from .._files import current_umask
from .._validation import as_path

__all__ = ["checked_output_path", "staged_output"]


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
    >>> from unsteady_ss.paper._output_folder import checked_output_path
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
    path = as_path(out, "out").expanduser().absolute()
    if path.is_symlink():  # fill the folder it links to: the swap would replace the link
        path = path.resolve()
    if path.exists() and not path.is_dir():
        raise ValueError(f"out must be a folder; got the file {str(out)!r}")
    if path.is_dir() and _is_working_folder(path):
        raise ValueError(f"out {str(out)!r} is the current working folder: the output is "
                         "swapped in as a new folder, which would leave this process (and "
                         "your shell) in the deleted old one; give a subfolder, or run from "
                         "another folder")
    if path.is_dir() and any(path.iterdir()) and not force:
        raise ValueError(f"out {str(out)!r} is not empty; use --force to replace its output")
    ancestor = path.parent
    while not ancestor.exists():
        ancestor = ancestor.parent
    if not ancestor.is_dir():
        raise ValueError(f"out {str(out)!r} cannot be created: {str(ancestor)!r} is a file")
    if not os.access(ancestor, os.W_OK | os.X_OK):
        raise ValueError(f"out {str(out)!r} cannot be written: no write permission in "
                         f"{str(ancestor)!r}")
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
    folder is kept (moved into the new folder). The folder gets the usual
    permissions (``0o777`` less the umask). ``SIGTERM`` is turned into
    ``KeyboardInterrupt`` while the run lasts (in the main thread), so that
    the staging folder is removed on either signal.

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
        If `out` cannot take the output (checked before any work).

    See Also
    --------
    checked_output_path : The checks of `out`, before any work.
    unsteady_ss.paper.reproduce.reproduce : The main job, which writes through it.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from unsteady_ss.paper._output_folder import staged_output
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     out = Path(tmp) / "out"
    ...     with staged_output(out, owned=["a.txt"]) as stage:
    ...         _ = (stage / "a.txt").write_text("done")
    ...         print(out.exists())  # not yet: the stage is swapped in at the end
    ...     print(sorted(p.name for p in out.iterdir()))
    False
    ['a.txt']
    """
    target = checked_output_path(out, force)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        stage = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}.partial-"))
        stage.chmod(0o777 & ~current_umask())
    except OSError as exc:
        raise ValueError(f"out {str(out)!r} cannot be written: {exc.strerror or exc}") from exc
    with _termination_as_interrupt():
        try:
            yield stage
            _swap_in(stage, target, set(owned))
        except BaseException:
            shutil.rmtree(stage, ignore_errors=True)
            raise


def _swap_in(stage, target, owned):
    """Replace `target` by `stage` with renames; keep the old folder's files not in `owned`."""
    with _signals_blocked():
        if not target.exists() or not any(target.iterdir()):
            os.replace(stage, target)  # onto nothing or onto an empty folder
            return
        old = target.with_name(f".{target.name}.old-{uuid.uuid4().hex[:8]}")
        os.replace(target, old)
        os.replace(stage, target)
        for entry in old.iterdir():
            if entry.name not in owned and not (target / entry.name).exists():
                os.replace(entry, target / entry.name)
        shutil.rmtree(old)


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
