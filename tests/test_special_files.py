"""Every reader refuses a path that is not a regular file, naming the path and what it is.

Before the check, ``/dev/zero`` was read until memory ran out and a named
pipe without a writer blocked ``open`` for ever (found by the file fuzz).
What each path is comes from the system (``/dev/zero`` is the character
device of POSIX; ``os.mkfifo`` and ``socket.bind`` make the others), not
from the package. A pipe is refused, not read: the text reader reads a
file twice and MAT / HDF5 files seek, which a stream does not allow.
"""

import errno
import os
import re
import socket
import stat
import tempfile
import threading
from pathlib import Path

import pytest

import unsteady_ss as us

COLUMNS = {"t": "time", "a": "alpha", "e": "elevator"}

#: Every public reader, by name: a function of the path.
READERS = {
    "read_flight_data": lambda p: us.read_flight_data(p, COLUMNS, inputs=["elevator"]),
    "FlightData.load": us.FlightData.load,
    "OutputErrorResult.load": us.OutputErrorResult.load,
    "MonteCarloResult.load": us.MonteCarloResult.load,
    "read_aircraft": us.read_aircraft,
}
#: The suffixes by which read_flight_data picks its format.
SUFFIXES = (".csv", ".txt", ".mat", ".h5")


def _cases():
    """``(reader, suffix)``: read_flight_data in each format, the others once."""
    return [("read_flight_data", s) for s in SUFFIXES] + [
        (name, ".json") for name in READERS if name != "read_flight_data"]


def _refused(reader, path, what):
    with pytest.raises(ValueError, match=f"^path {re.escape(repr(str(path)))} is {what}, "
                                         "not a regular file"):
        READERS[reader](path)


@pytest.mark.skipif(not os.path.exists("/dev/zero")
                    or not stat.S_ISCHR(os.stat("/dev/zero").st_mode),
                    reason="no character device /dev/zero here")
@pytest.mark.parametrize("reader, suffix", _cases())
def test_a_character_device_is_refused_not_read_without_end(tmp_path, reader, suffix):
    # a link with the format's suffix to /dev/zero: the check follows links
    link = tmp_path / f"record{suffix}"
    link.symlink_to("/dev/zero")
    _refused(reader, link, "a character device")
    _refused(reader, Path("/dev/zero"), "a character device")


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no named pipes here")
@pytest.mark.parametrize("reader, suffix", _cases())
def test_a_named_pipe_is_refused_without_waiting_for_a_writer(tmp_path, reader, suffix):
    fifo = tmp_path / f"record{suffix}"
    os.mkfifo(fifo)
    outcome = []

    def read():
        try:
            READERS[reader](fifo)
        except Exception as exc:  # judged below, in the test's thread
            outcome.append(exc)

    worker = threading.Thread(target=read, daemon=True)
    worker.start()
    worker.join(timeout=10)
    if worker.is_alive():  # blocked in open: a writer's open and close lets it go
        os.close(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK))
        worker.join(timeout=10)
        pytest.fail(f"{reader} blocked on a named pipe without a writer")
    assert len(outcome) == 1 and isinstance(outcome[0], ValueError), outcome
    assert str(outcome[0]).startswith(f"path {str(fifo)!r} is a named pipe (FIFO), not a "
                                      "regular file; write what it streams to a file first")


@pytest.mark.skipif(not hasattr(socket, "AF_UNIX"), reason="no Unix sockets here")
@pytest.mark.parametrize("reader, suffix", _cases())
def test_a_socket_is_refused(reader, suffix):
    with tempfile.TemporaryDirectory(dir="/tmp") as folder:  # a short path: 108 bytes at most
        path = Path(folder) / f"s{suffix}"
        with socket.socket(socket.AF_UNIX) as sock:
            sock.bind(str(path))
            _refused(reader, path, "a socket")


@pytest.mark.parametrize("reader, suffix", _cases())
def test_a_folder_is_refused_as_a_folder(tmp_path, reader, suffix):
    folder = tmp_path / f"record{suffix}"
    folder.mkdir()
    _refused(reader, folder, "a folder")


@pytest.mark.parametrize("reader, suffix", _cases())
def test_a_missing_file_is_refused_naming_it(tmp_path, reader, suffix):
    path = tmp_path / f"missing{suffix}"
    reason = os.strerror(errno.ENOENT)  # the system's wording
    with pytest.raises(ValueError, match=f"^path {re.escape(repr(str(path)))} cannot be read: "
                                         f"{re.escape(reason)}$"):
        READERS[reader](path)


@pytest.mark.parametrize("reader", sorted(READERS))
def test_a_path_with_a_nul_byte_or_of_bytes_is_refused(reader):
    # the system cannot look a NUL byte up (os.stat raises ValueError itself)
    with pytest.raises(ValueError, match=r"^path 'a\\x00b\.json' cannot be read: .*null"):
        READERS[reader]("a\x00b.json")
    with pytest.raises(TypeError, match=r"^path must be a path \(str or os\.PathLike\); got bytes"):
        READERS[reader](b"record.json")


@pytest.mark.parametrize("reader", [name for name in READERS if name != "read_flight_data"])
def test_a_regular_file_that_cannot_be_read_is_refused_with_the_systems_reason(
        tmp_path, monkeypatch, reader):
    # A file of mode 000 gives a user EACCES on reading; root reads any file (so the
    # suite may not see it), so the system's refusal is given by hand, at the one read
    # of the JSON and TOML readers (unsteady_ss._files.read_text).
    path = tmp_path / "record.json"
    path.write_text("{}", encoding="utf-8")  # a regular file: the path check lets it by
    reason = os.strerror(errno.EACCES)

    def refused(self):
        raise PermissionError(errno.EACCES, reason, str(self))

    monkeypatch.setattr(Path, "read_bytes", refused)
    with pytest.raises(ValueError, match=f"^path {re.escape(repr(str(path)))} cannot be read: "
                                         f"{re.escape(reason)}$"):
        READERS[reader](path)
