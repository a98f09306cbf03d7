"""The one-BLAS-thread decorator under threads.

Reference: threadpoolctl's own reading of the BLAS library's thread count
(``ThreadpoolController().select(user_api="blas").info()``), independent of
the decorator's bookkeeping.
"""

import threading

import pytest
from threadpoolctl import ThreadpoolController

from unsteady_ss._threads import single_blas_thread

CONTROLLER = ThreadpoolController()
BLAS = CONTROLLER.select(user_api="blas")


def _threads():
    return {info["num_threads"] for info in BLAS.info()}


@pytest.fixture
def two_threads():
    """BLAS at two threads for the test (the caller's setting, to be restored)."""
    if not BLAS.info():
        pytest.skip("no BLAS library that threadpoolctl controls")
    with CONTROLLER.limit(limits=2, user_api="blas"):
        yield


def test_overlapping_calls_in_threads_keep_one_thread_and_restore_the_callers(two_threads):
    # audit: each call saved the limit it found and restored it on return, so
    # of two overlapping calls in threads the first to return undid the
    # other's limit (the second ran on two threads), and the last to return
    # restored the limit of one thread for good
    first_in, second_in, first_out = threading.Event(), threading.Event(), threading.Event()
    seen = {}

    @single_blas_thread
    def first():
        first_in.set()
        second_in.wait(10)

    @single_blas_thread
    def second():
        second_in.set()
        first_out.wait(10)
        seen["second, after the first returned"] = _threads()

    a = threading.Thread(target=first)
    b = threading.Thread(target=lambda: (first_in.wait(10), second()))
    a.start()
    b.start()
    a.join(10)
    first_out.set()
    b.join(10)
    assert seen == {"second, after the first returned": {1}}
    assert _threads() == {2}  # the caller's setting, back once no call runs


def test_a_call_returns_with_the_callers_setting_and_an_error_too(two_threads):
    @single_blas_thread
    def inside():
        return _threads()

    @single_blas_thread
    def failing():
        raise RuntimeError("raised inside")

    assert inside() == {1} and _threads() == {2}
    with pytest.raises(RuntimeError, match="raised inside"):
        failing()
    assert _threads() == {2}
