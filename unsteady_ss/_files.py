"""Files written whole or not at all."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from ._validation import as_choice

__all__ = ["current_umask", "write_atomic"]


def current_umask():
    """The process's file-mode creation mask (set back at once after reading it)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def write_atomic(path, data, mode="w"):
    """Write `data` to a temporary file beside `path`, then rename it to `path`.

    A reader sees the old file or the complete new one, never a part; if
    writing fails (or is interrupted) the temporary file is removed. The
    file keeps the mode of the one it replaces (a new file: ``0o666`` less
    the umask, as ``open`` would give it).

    Parameters
    ----------
    path : path-like
        The file (its folder must exist); a symbolic link stands for the
        file it links to, which is replaced.
    data : str or bytes
        The content (UTF-8 text for ``mode="w"``).
    mode : {"w", "wb"}
        Text or binary.

    Raises
    ------
    ValueError
        If `path` is a folder, or its folder does not exist.
    """
    as_choice(mode, "mode", ("w", "wb"))  # an "a" would silently replace, not append
    path = Path(path)
    if path.is_symlink():  # write the file it links to (os.replace would replace the link)
        path = path.resolve()
    if path.is_dir():  # os.replace would fail naming the temporary file
        raise ValueError(f"path {str(path)!r} is a folder; give a file name")
    if not path.parent.is_dir():  # mkstemp would fail naming the temporary file
        raise ValueError(f"path {str(path)!r} cannot be written: its folder "
                         f"{str(path.parent)!r} does not exist")
    try:  # keep the mode of a file replaced; a new one gets 0o666 less the umask
        mode_bits = path.stat().st_mode & 0o777
    except OSError:
        mode_bits = 0o666 & ~current_umask()
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.chmod(tmp, mode_bits)
        with os.fdopen(fd, mode, **({"encoding": "utf-8"} if "b" not in mode else {})) as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
