"""Execution backends of the evaluator and the collector: this machine (in-process or a fork pool) or Ray.

:func:`run_tasks` runs ``fn(payload, progress)`` for every :class:`Task` and hands each ``(task,
result)`` to ``done`` in the driver process, in completion order; the driver alone writes results
files and indexes, keyed by the task, so their contents do not depend on the backend, the worker
count or the order.

- ``local``: one worker runs the tasks in this process; more fork a pool (:func:`fork_pool`).
- ``ray``: one Ray task per route on a local instance or a cluster (``ray_address``), at most
  ``workers`` in flight.  A task whose worker process dies is rerun by Ray (``max_retries``); a task
  still running ``overrun`` x its deadline + ``grace_s`` after submission is cancelled.  A task that
  cannot finish gives a :class:`TaskFailure` with the reason instead of a result; an exception
  raised by ``fn`` itself is re-raised in the driver, as with the local backend.

Every task runs with one OpenCV thread, whichever backend, so that the pixels never depend on it.
SIGINT and SIGTERM stop the driver (:func:`interrupt_on_sigterm`); workers leave them to it.
"""

from __future__ import annotations

import contextlib
import os
import queue as queue_mod
import signal
import threading
import time
from collections.abc import Callable, Hashable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from mmfnsim.errors import MmfnError
from mmfnsim.parallel import fork_pool

__all__ = ["BACKENDS", "Backend", "BackendError", "Task", "TaskFailure", "interrupt_on_sigterm", "run_tasks"]

BACKENDS = ("local", "ray")
RAY_MISSING = "--backend ray needs Ray, which is not installed (pip install -e \".[ray]\")"


class BackendError(MmfnError):
    """The execution backend cannot run (Ray missing or unreachable, no GPU for the tasks)."""


@dataclass(frozen=True)
class Backend:
    """Where the tasks run; ``workers`` (processes or tasks in flight) is the caller's setting."""

    kind: str = "local"                 # "local" | "ray"
    ray_address: str | None = None      # ray: None starts an instance on this machine; "auto" | "HOST:PORT"
    gpus_per_worker: float = 0.0        # ray: GPU fraction reserved by every task
    overrun: float = 3.0                # ray: a task is cancelled after overrun x its deadline + grace_s
    grace_s: float = 180.0              # ray: set-up allowance (town cache, compiled kernels, a model)
    max_retries: int = 3                # ray: reruns of a task whose worker process died

    def __post_init__(self):
        if self.kind not in BACKENDS:
            raise BackendError(f"unknown backend {self.kind!r}", hint="local or ray")
        if self.gpus_per_worker < 0 or (self.gpus_per_worker and self.kind != "ray"):
            raise BackendError("--gpus-per-worker needs --backend ray and a value >= 0")
        if self.ray_address is not None and self.kind != "ray":
            raise BackendError("--ray-address needs --backend ray")

    def check(self) -> None:
        """Raise :class:`BackendError` now if this backend cannot run here (Ray not installed)."""
        if self.kind == "ray":
            _import_ray()


@dataclass(frozen=True)
class Task:
    """One unit of work: ``payload`` goes to ``fn``; ``deadline_s`` (seconds, None = none) scales the
    Ray cancellation time."""

    key: Hashable
    payload: Any
    deadline_s: float | None = None


@dataclass(frozen=True)
class TaskFailure:
    """Yielded instead of a result when a task was cancelled or lost its worker too often."""

    reason: str


Progress = Callable[[Task, "dict | None"], None]
Done = Callable[[Task, Any], None]


def run_tasks(backend: Backend, workers: int, fn: Callable, tasks: Sequence[Task], done: Done,
              progress: Progress | None = None) -> None:
    """Run ``fn(task.payload, report)`` for every task; ``done(task, result | TaskFailure)`` as each ends.

    ``report(info)`` reaches ``progress(task, info)`` in the driver (local backend only; ``None`` when a
    pool task ends).  ``fn`` must be a module-level function (it is pickled by reference).  An exception
    of ``fn`` or ``done`` stops the run: pending tasks are cancelled, pools and a Ray instance started
    here are shut down.
    """
    if backend.kind == "ray":
        _run_ray(backend, workers, fn, tasks, done)
    elif workers <= 1 or len(tasks) <= 1:
        _run_here(fn, tasks, done, progress)
    else:
        _run_pool(min(workers, len(tasks)), fn, tasks, done, progress)


@contextlib.contextmanager
def interrupt_on_sigterm() -> Iterator[None]:
    """SIGTERM raises KeyboardInterrupt in the main thread (as Ctrl-C does), so the run stops cleanly."""
    def handler(signum, frame):
        raise KeyboardInterrupt(f"signal {signum}")

    previous = signal.signal(signal.SIGTERM, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


@contextlib.contextmanager
def _one_opencv_thread() -> Iterator[None]:
    import cv2

    threads = cv2.getNumThreads()
    cv2.setNumThreads(1)
    try:
        yield
    finally:
        cv2.setNumThreads(threads)


# -- local ----------------------------------------------------------------------------------------
def _run_here(fn: Callable, tasks: Sequence[Task], done: Done, progress: Progress | None) -> None:
    with _one_opencv_thread():
        for task in tasks:
            report = None if progress is None else (lambda info, t=task: progress(t, info))
            done(task, fn(task.payload, report))


_QUEUE = None     # a pool worker's progress queue


def _init_worker(q) -> None:
    """Pool worker set-up: the progress queue; Ctrl-C and SIGTERM are the parent's business."""
    global _QUEUE
    _QUEUE = q
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def _pool_call(fn: Callable, position: int, payload):
    q = _QUEUE
    report = None if q is None else (lambda info: q.put((position, info)))
    try:
        return fn(payload, report)
    finally:
        if q is not None:
            q.put((position, None))


def _run_pool(processes: int, fn: Callable, tasks: Sequence[Task], done: Done, progress: Progress | None) -> None:
    import multiprocessing as mp
    import sys

    ctx = mp.get_context("fork" if sys.platform.startswith("linux") else "spawn")
    q = ctx.Queue() if progress is not None else None
    with fork_pool(processes, _init_worker, (q,)) as pool:
        pending = {i: pool.apply_async(_pool_call, (fn, i, t.payload)) for i, t in enumerate(tasks)}
        while pending:
            if q is None:
                next(iter(pending.values())).wait(0.2)
            else:
                with contextlib.suppress(queue_mod.Empty):
                    position, info = q.get(timeout=0.2)
                    progress(tasks[position], info)
            for i in [i for i, r in pending.items() if r.ready()]:
                done(tasks[i], pending.pop(i).get())       # get() re-raises the task's exception


# -- ray ------------------------------------------------------------------------------------------
def _ray_call(fn: Callable, payload, cwd: str):
    """A Ray task: the driver's working directory where this node has it, one OpenCV thread."""
    if os.path.isdir(cwd):
        os.chdir(cwd)
    with _one_opencv_thread():
        return fn(payload, None)


def _import_ray():
    try:
        import ray
    except ImportError:
        raise BackendError(RAY_MISSING) from None
    return ray


def _connect(ray, backend: Backend, workers: int) -> bool:
    """Start or join Ray; returns True when this call started it (and must shut it down)."""
    if ray.is_initialized():
        return False
    kwargs: dict = {"include_dashboard": False, "logging_level": "WARNING"}
    if backend.ray_address is None:           # workers at the local backend's priority (Ray's default: nice 15)
        kwargs.update(num_cpus=max(workers, os.cpu_count() or 1), _system_config={"worker_niceness": 0})
    main = threading.current_thread() is threading.main_thread()
    handler = signal.getsignal(signal.SIGTERM)
    try:
        ray.init(address=backend.ray_address, **kwargs)
    except (ConnectionError, RuntimeError, ValueError) as err:
        where = backend.ray_address or "a local instance"
        raise BackendError(f"cannot start or reach Ray ({where}): {err}".splitlines()[0],
                           hint="start the head with 'ray start --head', then --ray-address HOST:PORT") from None
    except SystemExit as err:                     # SIGTERM while Ray was starting: its handlers call
        ray.shutdown()                            # sys.exit(15) before the node is up, sys.exit(1) after
        raise KeyboardInterrupt(f"signal {signal.SIGTERM} while Ray was starting (exit {err.code})") from None
    finally:
        if main and callable(handler):
            signal.signal(signal.SIGTERM, handler)    # ray.init replaces it with its own (sys.exit)
    return True


def _slots(ray, backend: Backend, workers: int) -> int:
    """``workers``, or fewer when the cluster has fewer CPUs (or GPU fractions) for tasks in flight."""
    resources = ray.cluster_resources()
    slots = min(workers, max(int(resources.get("CPU", 0)), 1))
    if backend.gpus_per_worker:
        gpus = float(resources.get("GPU", 0.0))
        if gpus < backend.gpus_per_worker:
            raise BackendError(f"--gpus-per-worker {backend.gpus_per_worker:g}, but the Ray cluster has "
                               f"{gpus:g} GPUs")
        slots = min(slots, int(gpus / backend.gpus_per_worker + 1e-9))
    return slots


def _run_ray(backend: Backend, workers: int, fn: Callable, tasks: Sequence[Task], done: Done) -> None:
    ray = _import_ray()
    from ray.exceptions import RayTaskError, TaskCancelledError

    started = _connect(ray, backend, workers)
    pending: dict = {}                       # ObjectRef -> (task, cancel time, limit s)
    try:
        slots = _slots(ray, backend, workers)
        remote = ray.remote(_ray_call).options(num_cpus=1, num_gpus=backend.gpus_per_worker,
                                               max_retries=backend.max_retries, retry_exceptions=False)
        todo = list(tasks)
        cwd = os.getcwd()
        while todo or pending:
            while todo and len(pending) < slots:
                task = todo.pop(0)
                limit = backend.overrun * (task.deadline_s or 0.0) + backend.grace_s
                pending[remote.remote(fn, task.payload, cwd)] = (task, time.monotonic() + limit, limit)
            wait = max(0.05, min(min(c for _, c, _ in pending.values()) - time.monotonic(), 1.0))
            ready, _ = ray.wait(list(pending), num_returns=1, timeout=wait)
            for ref in ready:
                task, _, _ = pending.pop(ref)
                try:
                    result = ray.get(ref)
                except RayTaskError as err:
                    cause = getattr(err, "cause", None)
                    if isinstance(cause, BaseException) and not isinstance(cause, TaskCancelledError):
                        raise cause from None
                    raise
                except ray.exceptions.RayError as err:     # the worker died more than max_retries times
                    first = str(err).strip().splitlines()[0] if str(err).strip() else ""
                    result = TaskFailure(f"the Ray task failed ({type(err).__name__}, {backend.max_retries} "
                                         f"retries): {first}")
                done(task, result)
            now = time.monotonic()
            for ref, (task, cancel_at, limit) in list(pending.items()):
                if now >= cancel_at:
                    ray.cancel(ref, force=True)
                    del pending[ref]
                    done(task, TaskFailure(f"cancelled after {limit:.0f} s of wall time ({backend.overrun:g} x "
                                            f"the route's timeout of {task.deadline_s or 0:.0f} s + "
                                            f"{backend.grace_s:.0f} s)"))
    finally:
        if started:                    # shutdown ends the tasks; a force-cancel racing a task's reply can abort
            ray.shutdown()             # the driver in Ray's core worker ("Tried to complete task that was not pending")
        else:
            for ref in pending:
                with contextlib.suppress(Exception):
                    ray.cancel(ref, force=True)
