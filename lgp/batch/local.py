"""Solving a batch's tasks on this machine: one fresh process per task, `jobs` at a time.

Why one process per task and not a `ProcessPoolExecutor`: when one pool worker dies (a
segfault, the OOM killer, `os._exit`) the pool is broken and every task in it fails with
`BrokenProcessPool`, with no way to tell which task killed it. A process of its own per task
makes the culprit certain (its exit code or signal) and spares the others. The processes fork
from a `forkserver` that has already imported the solver (`worker.PRELOAD`), so a task starts in
milliseconds, not in the ~0.5 s of importing CasADi and Pinocchio.

A task whose process dies is run once more (the cause may be transient: memory); dying twice
gives it an "error" record naming the exit code or signal. A task still running at
`2 × budget + 60 s` is killed and recorded as an error. Each worker holds the read end of a
"lifeline" pipe from the batch: if the batch itself dies (`kill -9`) the pipe closes and the
worker exits, so no orphan keeps a core busy.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import threading
import time
from collections import Counter, deque
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from typing import Any, Literal

from lgp.batch.worker import PRELOAD, error_record, problem_name, solve_one

#: how often a task may kill its worker before it is recorded as an error
MAX_DEATHS = 2

Task = tuple[str, int]


@dataclass
class _Running:
    """A worker process solving one task."""

    task: Task
    process: Any  # multiprocessing.context.ForkServerProcess
    result: Connection
    lifeline: Connection
    started: float
    deadline: float

    def stop(self) -> None:
        """Kill the worker if it still runs, and release its pipes."""
        if self.process.is_alive():
            self.process.kill()
        self.process.join(5)
        self.result.close()
        self.lifeline.close()


def hard_limit(budget: float) -> float:
    """Wall time [s] after which a worker is killed: the solve keeps its budget within 10 %."""
    return 2 * budget + 60


def run_local(tasks: list[Task], jobs: int, budget: float, crash: str | None,
              note: Callable[[str], None]) -> Iterator[dict[str, Any]]:
    """The record of every task, in the order they finish; `note` hears about retried deaths."""
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(list(PRELOAD))
    queue: deque[Task] = deque(tasks)
    deaths: Counter[Task] = Counter()
    running: list[_Running] = []
    try:
        while queue or running:
            while queue and len(running) < jobs:
                running.append(_start(context, queue.popleft(), budget, crash))
            _wait_any(running)
            for worker in list(running):
                record = _outcome(worker, deaths, queue, note)
                if record is not False:
                    running.remove(worker)
                    worker.stop()
                    if record is not None:
                        yield record
    finally:
        for worker in running:
            worker.stop()


def _start(context: Any, task: Task, budget: float, crash: str | None) -> _Running:
    """A new worker process solving task."""
    result_reader, result_writer = context.Pipe(duplex=False)
    lifeline_reader, lifeline_writer = context.Pipe(duplex=False)
    path, seed = task
    process = context.Process(target=_work, args=(result_writer, lifeline_reader, path, budget, seed, crash),
                              name=f"lgp-batch {problem_name(path)}", daemon=True)
    process.start()
    result_writer.close()  # the worker's ends: kept open here, a dead worker would never read as EOF
    lifeline_reader.close()
    now = time.monotonic()
    return _Running(task, process, result_reader, lifeline_writer, now, now + hard_limit(budget))


def _wait_any(running: list[_Running]) -> None:
    """Block until some worker sent its result, exited, or passed its deadline."""
    timeout = max(0.0, min(w.deadline for w in running) - time.monotonic())
    wait([w.result for w in running] + [w.process.sentinel for w in running], timeout)


def _outcome(worker: _Running, deaths: Counter[Task], queue: deque[Task],
             note: Callable[[str], None]) -> dict[str, Any] | None | Literal[False]:
    """What became of a worker: its record, None (it died and its task is queued again), or
    False (still working)."""
    path, seed = worker.task
    if worker.result.poll():
        try:
            record: dict[str, Any] = worker.result.recv()
            return record
        except (EOFError, OSError):  # died before or while sending
            pass
    elif worker.process.is_alive():
        if time.monotonic() < worker.deadline:
            return False
        wall = time.monotonic() - worker.started
        return error_record(path, seed, f"worker killed after {wall:.0f} s: over the hard limit of "
                                        f"2 × budget + 60 s", wall)
    worker.process.join(5)
    deaths[worker.task] += 1
    how = _death(worker.process.exitcode)
    if deaths[worker.task] < MAX_DEATHS:
        note(f"{problem_name(path)} (seed {seed}): worker {how}; solving it once more in a new one")
        queue.append(worker.task)
        return None
    return error_record(path, seed, f"worker {how} ({deaths[worker.task]} times, no result)",
                        time.monotonic() - worker.started)


def _death(exitcode: int | None) -> str:
    """How a worker process ended, in words: `killed by SIGSEGV`, `exited with code 9`."""
    if exitcode is None:
        return "vanished"
    if exitcode < 0:
        try:
            return f"killed by {signal.Signals(-exitcode).name}"
        except ValueError:
            return f"killed by signal {-exitcode}"
    return f"exited with code {exitcode}"


def _work(result: Connection, lifeline: Connection, path: str, budget: float, seed: int,
          crash: str | None) -> None:
    """A worker process: solve, send the record, exit; exit early if the batch is gone."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the batch's to handle: it stops its workers
    threading.Thread(target=_watch, args=(lifeline,), daemon=True).start()
    record = solve_one(path, budget, seed, crash)
    result.send(record)
    result.close()


def _watch(lifeline: Connection) -> None:
    """Exit this process when the batch that started it is gone (its end of the lifeline closes)."""
    try:
        lifeline.recv()
    except (EOFError, OSError):
        pass
    os._exit(3)
