"""One BLAS thread for the small-matrix hot loops.

The package's numerical kernels work on matrices of a few to a few tens of
rows, called thousands of times (simulation, Gauss-Newton, vector fitting).
For such sizes OpenBLAS's threads cost more than they give: on a 2-core
machine a 20-state simulation of 1201 samples took 13 ms with two threads
and 1.6 ms with one. The decorator below limits BLAS to one thread for the
duration of a call (``threadpoolctl``, about 10 us per call) and restores
the caller's setting afterwards; :func:`limit_process_blas` sets the limit
for a whole worker process.

The BLAS library's thread count is a setting of the whole process, so calls
that overlap in threads share one limit: the first to start sets it, the
last to return restores the setting found by the first (a lock and a count
of the calls running), and no call undoes the limit while another runs.
The environment (``os.environ``) is never changed. threadpoolctl (3.8 on)
lets only one thread, the first to set a limit, change a pthreads
OpenBLAS's count and silently ignores the others; the calls here are
serialised by the lock instead, so each change is made with that gate
cleared (:func:`_set_limit`), and the gate is left cleared for the caller's
own threadpoolctl limits.
"""

from __future__ import annotations

import functools
import os
import threading

import threadpoolctl

#: Guards the state below: the controller (made on first use), the count of
#: decorated calls running, the thread counts that the first of them found
#: (restored by the last) and the thread count set by :func:`limit_process_blas`.
_LOCK = threading.Lock()
_STATE = {"controller": None, "running": 0, "original": None, "process_threads": None}


def _reset_in_child():
    """In a forked child: a fresh lock and no call running (the calls of the
    parent's threads, and the forking thread's own, do not run on in it)."""
    global _LOCK
    _LOCK = threading.Lock()
    _STATE.update(running=0, original=None)


os.register_at_fork(after_in_child=_reset_in_child)


def _controller():
    """The process's ThreadpoolController (made on first use; call with the lock held)."""
    if _STATE["controller"] is None:
        _STATE["controller"] = threadpoolctl.ThreadpoolController()
    return _STATE["controller"]


def _clear_gate():
    """Clear threadpoolctl's controlling thread of OpenBLAS (threadpoolctl < 3.8 has none)."""
    clear = getattr(threadpoolctl.OpenBLASController, "clear_controlling_thread", None)
    if clear is not None:
        clear(force=True)


def _set_limit(change):
    """Make `change` (a callable setting BLAS's thread count) from any thread: the result.

    Call with the lock held: the gate is cleared before (a thread that set a
    limit earlier would make the change a no-op) and after (this thread
    keeps no control over later changes).
    """
    _clear_gate()
    try:
        return change()
    finally:
        _clear_gate()


def _counts():
    """Each BLAS library's controller and its thread count (reading a count starts no thread)."""
    return [(lib, lib.num_threads) for lib in _controller().select(user_api="blas").lib_controllers]


def _apply(found, targets):
    """Set each library of `found` (:func:`_counts`) to its count in `targets`, where it differs.

    Call with the lock held. A forked process finds OpenBLAS's thread pool
    gone (a fork copies only the forking thread), and a call that sets a
    count, even to the count it has, builds the pool again, whose new
    threads spin for about 0.1 s: so a count already right is not set
    again, and a worker forked with one thread (the Monte-Carlo pool forks
    its workers under the limit) never builds the pool.
    """
    for (lib, now), want in zip(found, targets, strict=True):
        if now != want:
            _set_limit(lambda lib=lib, want=want: lib.set_num_threads(want))


def _enter():
    """A decorated call starts: the first of those running limits BLAS to one thread."""
    with _LOCK:
        if _STATE["running"] == 0:
            found = _counts()
            _STATE["original"] = [n for _, n in found]  # the counts the last call restores
            _apply(found, [1] * len(found))
        _STATE["running"] += 1


def _leave():
    """A decorated call returns: the last of those running restores the setting."""
    with _LOCK:
        _STATE["running"] -= 1
        if _STATE["running"] == 0:
            original, threads = _STATE["original"], _STATE["process_threads"]
            _STATE["original"] = None
            found = _counts()
            # the process's limit (perhaps set while calls ran) from now on, else the setting found
            _apply(found, original if threads is None else [threads] * len(found))


def single_blas_thread(function):
    """Run `function` with BLAS limited to one thread (shared by calls in threads)."""

    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        _enter()
        try:
            return function(*args, **kwargs)
        finally:
            _leave()

    return wrapper


def limit_process_blas(threads=1):
    """Limit BLAS to `threads` threads for the rest of this process's life.

    For a worker process that runs many small estimates side by side with
    other workers (the Monte-Carlo pool's initializer). Decorated calls
    running at the time keep their one thread; the limit holds from the
    last of them on (and after every later one).
    """
    with _LOCK:
        _STATE["process_threads"] = threads
        if _STATE["running"] == 0:
            found = _counts()
            _apply(found, [threads] * len(found))
