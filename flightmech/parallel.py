"""Running independent tasks locally, on local processes, or on a Dask distributed cluster.

:func:`map_tasks` applies a top-level (picklable) function to a list of tasks and yields the
results in the order of the tasks, whatever order they finish in, so a computation whose tasks
are deterministic (a Monte Carlo chunk draws from its own seed) gives the same results, bit for
bit, on one process, on ``workers`` local processes (:class:`concurrent.futures
.ProcessPoolExecutor` with the ``spawn`` start method: nothing of the parent's state is inherited,
so it behaves alike on every platform) and on an existing Dask distributed cluster given by the
address of its scheduler (``dask`` imported only then: the ``dask`` extra,
``pip install 'flightmech[dask]'``).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from typing import Any, TypeVar

from .errors import InputError, Problem

T = TypeVar("T")
R = TypeVar("R")

WINDOW = 2
"""Tasks in flight per worker: bounds the results held while the next ones are computed."""


def map_tasks(
    fn: Callable[[T], R],
    tasks: Sequence[T],
    *,
    workers: int = 1,
    scheduler: str | None = None,
) -> Iterator[R]:
    """``fn(task)`` of each task, in task order.

    Parameters
    ----------
    fn : callable
        A module-level function (it is pickled by reference).
    tasks : sequence
        Picklable tasks.
    workers : int
        Local processes; 1 runs in this process.
    scheduler : str, optional
        Address of a Dask distributed scheduler; then ``workers`` is ignored.

    Raises
    ------
    InputError
        (``kind="parameter"``) workers below 1, dask not installed, a scheduler that cannot be
        reached.
    """
    if scheduler is not None:
        yield from _dask(fn, tasks, scheduler)
    elif workers == 1 or len(tasks) <= 1:
        for t in tasks:
            yield fn(t)
    elif workers > 1:
        yield from _processes(fn, tasks, workers)
    else:
        raise InputError(
            Problem(f"expected 1 or more workers, got {workers}", "workers", kind="parameter")
        )


def _processes(fn, tasks, workers: int) -> Iterator[Any]:
    """The pool's results in task order. Each worker is given one task at first; while they
    start (about a second: the interpreter and the imports) the parent computes the next tasks
    itself, and once a worker has returned a result it only gathers, keeping ``WINDOW`` tasks in
    flight per worker."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    ctx = multiprocessing.get_context("spawn")
    n = len(tasks)
    with ProcessPoolExecutor(max_workers=min(workers, n - 1), mp_context=ctx) as pool:
        futures = {i: pool.submit(fn, tasks[i]) for i in range(1, min(n, 1 + workers))}
        nxt = 1 + len(futures)
        local = {0: fn(tasks[0])}
        started = False
        for i in range(n):
            while i not in local and not started and nxt < n:
                started = any(f.done() for f in futures.values())
                if not started:  # the workers are still starting: take the next task here
                    local[nxt] = fn(tasks[nxt])
                    nxt += 1
            if i in local:
                result = local.pop(i)
            else:
                result, started = futures.pop(i).result(), True
            while started and len(futures) < WINDOW * workers and nxt < n:
                futures[nxt] = pool.submit(fn, tasks[nxt])
                nxt += 1
            yield result


def _dask(fn, tasks, address: str) -> Iterator[Any]:
    try:
        from distributed import Client
    except ImportError:
        raise InputError(
            Problem(
                "dask.distributed is not installed (expected pip install 'flightmech[dask]')",
                "scheduler",
                kind="parameter",
            )
        ) from None
    try:
        client = Client(address, timeout=10, set_as_default=False)
    except (OSError, TimeoutError) as exc:
        raise InputError(
            Problem(
                f"cannot reach the Dask scheduler (expected a running scheduler at {address}: "
                f"{exc})",
                "scheduler",
                kind="parameter",
            )
        ) from None
    try:
        futures = client.map(fn, list(tasks), pure=False)
        for f in futures:
            yield f.result()
    finally:
        client.close()
