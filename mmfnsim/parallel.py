"""Worker pools that fork safely (the evaluator, the collector and the training cache use them).

OpenCV keeps a thread pool once a parallel function ran.  A process forked while that pool's
threads wait on their condition variable inherits the variable but not the threads, and its first
``cv2.setNumThreads`` then blocks for ever in ``pthread_cond_destroy``.  :func:`fork_pool` therefore
shrinks the parent's pool to one thread (no worker threads) before forking, restores it after,
and gives every worker one OpenCV thread.
"""

from __future__ import annotations

import multiprocessing as mp
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager

__all__ = ["fork_pool"]


def _init(initializer: Callable | None, initargs: tuple) -> None:
    import cv2

    cv2.setNumThreads(1)
    if initializer is not None:
        initializer(*initargs)


@contextmanager
def fork_pool(processes: int, initializer: Callable | None = None, initargs: tuple = ()) -> Iterator:
    """A ``multiprocessing`` Pool (fork on Linux, spawn elsewhere) with one OpenCV thread per worker."""
    import cv2

    ctx = mp.get_context("fork" if sys.platform.startswith("linux") else "spawn")
    threads = cv2.getNumThreads()
    cv2.setNumThreads(1)
    try:
        with ctx.Pool(processes, initializer=_init, initargs=(initializer, initargs)) as pool:
            yield pool
    finally:
        cv2.setNumThreads(threads)
