"""Where a study's cases run: in this process, a pool of local processes, or a Dask cluster.

Every engine takes the same batches of ``(index, values)`` cases and yields the rows
of each batch as it finishes (in any order: the runner sorts by case index), so the
table does not depend on the engine.  The cases were drawn before (sampling.py):
workers only compute.

* ``local``: one after another in this process (no start-up cost; the reference);
* ``processes``: ``concurrent.futures.ProcessPoolExecutor`` with ``workers``
  processes (default: the cores), started with ``spawn`` (a fork of a process that
  has started BLAS or numba threads may hang);
* ``dask``: a ``dask.distributed`` client, given (``client=``) or connected to
  ``scheduler`` (``tcp://HOST:PORT``); the context is scattered to the workers once.
  Dask is the optional extra ``rotorsim[dask]``.
"""
from __future__ import annotations

import math
import os

from ..errors import InputError, Problem
from .case import run_batch


def default_workers() -> int:
    """The cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:       # not on Linux
        return max(1, os.cpu_count() or 1)


def batches(items: list, n_workers: int, size: int | None = None) -> list[list]:
    """``items`` cut in batches: ``size`` each, or about 4 per worker, at most 50 cases each
    (small enough that progress and resuming move often, large enough that a task's
    overhead, a few ms on Dask, is small beside its cases)."""
    if not items:
        return []
    if size is None:
        size = max(1, min(50, math.ceil(len(items) / (4 * max(1, n_workers)))))
    return [items[i:i + size] for i in range(0, len(items), size)]


def run_local(context, work):
    for batch in work:
        yield run_batch(context, batch)


#: how many times a broken process pool (a worker killed from outside: kill -9, the kernel's
#: out-of-memory killer) is started again for the batches it lost
POOL_RESTARTS = 2


def _spawn_pool(workers: int):
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor
    return ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"))


def run_processes(context, work, workers: int, make_pool=_spawn_pool):
    """Each batch on a pool of ``workers`` processes; the batches of a pool broken by a
    killed worker are submitted again to a new pool (at most :data:`POOL_RESTARTS` times),
    then :class:`InputError` at ``--workers`` (the finished rows are journalled: ``--resume``)."""
    from concurrent.futures import as_completed
    from concurrent.futures.process import BrokenProcessPool
    pending = dict(enumerate(work))
    for attempt in range(POOL_RESTARTS + 1):
        pool = make_pool(workers)
        broken = False
        try:
            futures = {pool.submit(run_batch, context, batch): i for i, batch in pending.items()}
            for f in as_completed(futures):
                try:
                    rows = f.result()
                except BrokenProcessPool:
                    broken = True
                    continue
                del pending[futures[f]]
                yield rows
        finally:
            pool.shutdown(wait=True, cancel_futures=True)
        if not broken or not pending:
            return
    raise InputError([Problem("--workers", workers, f"worker processes that finish their cases (the pool "
                              f"broke {POOL_RESTARTS + 1} times: a worker was killed, by a signal or the "
                              f"out-of-memory killer; {sum(len(b) for b in pending.values())} cases are "
                              "not done; the finished ones are journalled in --out: run again with --resume, "
                              "fewer --workers or a larger memory)", "study")])


def dask_client(scheduler: str | None, timeout_s: float | None = None, key: str = "--scheduler"):
    """A client of the Dask scheduler at ``scheduler``; InputError when Dask is missing, the address
    is not one, or no Dask scheduler answers there within ``timeout_s`` (rotorsim/study/scheduler.py)."""
    from .scheduler import DEFAULT_TIMEOUT_S, connect
    return connect(scheduler, DEFAULT_TIMEOUT_S if timeout_s is None else timeout_s, key)


def run_dask(context, work, client=None, scheduler: str | None = None):
    own = client is None
    if own:
        client = dask_client(scheduler)
    from dask.distributed import as_completed
    try:
        shared = client.scatter(context, broadcast=True)
        futures = [client.submit(run_batch, shared, batch, pure=False) for batch in work]
        try:
            for f in as_completed(futures):
                yield f.result()
        finally:
            client.cancel(futures)
    finally:
        if own:
            client.close()


def dask_workers(client) -> int:
    """How many worker threads the cluster has (for the time estimate)."""
    try:
        return max(1, sum(client.nthreads().values()))
    except Exception:   # an old or odd scheduler: estimate as one worker
        return 1
