"""Files written whole or not at all, and text files read whole (UTF-8, TOML)."""

from __future__ import annotations

import os
import tempfile
import tomllib
from pathlib import Path

from ._validation import as_choice

__all__ = ["current_umask", "load_toml", "read_text", "write_atomic"]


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


def read_text(path, encoding="utf-8-sig"):
    """Return the UTF-8 text of the file `path`, or raise ValueError naming it.

    The one reading of the text readers' files (the caller has checked the
    path, :func:`~unsteady_ss._validation.as_readable_file`): a file that
    cannot be read gives the system's reason; one that is not UTF-8, the
    byte where it stops being so. `encoding` ``"utf-8-sig"`` drops a
    byte-order mark (which some Windows editors write); ``"utf-8"`` keeps
    it, for a format that has none (JSON).
    """
    try:
        raw = Path(path).read_bytes()
    except OSError as exc:
        raise ValueError(f"path {str(path)!r} cannot be read: {exc.strerror or exc}") from exc
    try:
        return raw.decode(as_choice(encoding, "encoding", ("utf-8-sig", "utf-8")))
    except UnicodeDecodeError as exc:
        raise ValueError(f"path {str(path)!r}: not UTF-8 text ({exc.reason} at byte {exc.start}: "
                         f"{raw[exc.start]:#04x}); save the file as UTF-8") from exc


def load_toml(path):
    """Return the TOML document of the file `path` as a dict, or raise ValueError naming it.

    Read by :func:`read_text`; a file that is no TOML gives where it stops
    being TOML, one nested too deeply for ``tomllib`` (which recurses) says so.
    """
    text = read_text(path)
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"path {str(path)!r} is not valid TOML: {exc}") from exc
    except RecursionError:
        raise ValueError(f"path {str(path)!r} is nested too deeply for TOML to be read") from None
