"""Solving a batch's tasks on a Dask distributed cluster (`lgp batch --scheduler ADDRESS`).

The same `worker.solve_one` runs on the cluster's workers; only the batch (the Dask client)
writes the results file, so the file's rules (lock, repair, one fsync'd line per record) are
the same as on one machine. The workers must import this same `lgp` (the `cluster` extra
installed) and see the problem folders at the same absolute paths (one machine, or a shared
file system). Run each worker with `--nthreads 1`: one solve per process, as locally.

A worker that dies running a task is the scheduler's to handle: it runs the task again on
another worker, and after `distributed.scheduler.allowed-failures` deaths (Dask's default: 3)
gives up with `KilledWorker`, which becomes the task's "error" record. Losing the scheduler, or
any other failure of the cluster itself, ends the batch (exit 2) with what it finished kept.
"""

from __future__ import annotations

import uuid
from collections.abc import Callable, Iterator
from typing import Any

from lgp.batch.worker import error_record, problem_name, solve_one
from lgp.errors import LgpError

Task = tuple[str, int]
#: seconds to wait for the scheduler to answer
CONNECT_TIMEOUT_S = 20


def run_cluster(tasks: list[Task], address: str, budget: float, crash: str | None,
                note: Callable[[str], None]) -> Iterator[dict[str, Any]]:
    """The record of every task, in the order they finish on the cluster at `address`."""
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise LgpError("--scheduler needs Dask's distributed: pip install 'lgp[cluster]'") from None
    try:
        client = Client(address, timeout=CONNECT_TIMEOUT_S, set_as_default=False)
    except (OSError, TimeoutError) as e:
        raise LgpError(f"cannot reach the Dask scheduler at {address}: {e}") from None
    with client:
        workers = len(client.scheduler_info(n_workers=-1).get("workers", {}))
        note(f"Dask scheduler {address}: {workers} workers")
        futures = {client.submit(solve_one, path, budget, seed, crash, pure=False,
                                 key=f"lgp-{problem_name(path)}-seed{seed}-{uuid.uuid4().hex[:8]}"):
                   (path, seed) for path, seed in tasks}
        for future in as_completed(futures, loop=client.loop):
            yield _record(future, futures[future])


def _record(future: Any, task: Task) -> dict[str, Any]:
    """The record a finished future holds; a task that kept killing workers is an "error" record."""
    from distributed import KilledWorker

    path, seed = task
    try:
        record: dict[str, Any] = future.result()
        return record
    except KilledWorker as e:
        return error_record(path, seed, f"its Dask workers died running it (KilledWorker: {e})")
    except Exception as e:  # noqa: BLE001 — solve_one raises nothing: this is the cluster failing
        raise LgpError(f"the Dask cluster failed on {problem_name(path)} (seed {seed}): {e!r}; "
                       "the records written so far are kept") from None
