"""`lgp batch PATH...`: find the problems, skip the ones already answered, solve the rest.

A task is one problem and one seed. Its answer is the newest record of that (path, seed) in
the results file; a task with one is not solved again, except with `--retry-failed` when that
record is "error" or "budget" (outcomes that another run may change; "infeasible" and
"unreachable" are verdicts and stay). The summary counts this run (`k/n solved (m already in
FILE, e errors)`) and the exit code covers the whole batch, earlier records included: 0 only if
every task's newest record is "solved".
"""

from __future__ import annotations

import os
import sys
from collections import Counter
from collections.abc import Iterator
from typing import Any

from lgp.batch.discovery import discover
from lgp.batch.results_file import Key, ResultsFile, locked, newest
from lgp.batch.worker import CRASH_ENV
from lgp.errors import InputError

#: statuses that --retry-failed solves again
RETRIED = ("error", "budget")


def run_batch(problems: list[str], out: str, jobs: int, budget: float, seed: int, *, seeds: int = 1,
              retry_failed: bool = False, scheduler: str | None = None) -> int:
    """Solve every (problem, seed) under `problems` not yet answered in `out`. Exit 0 if every task
    of the batch is solved (earlier records included), 1 otherwise; bad input raises InputError."""
    if jobs < 1 or seeds < 1 or budget < 0:
        raise InputError(None, "--jobs and --seeds must be ≥ 1, --budget ≥ 0")
    found = discover(problems)
    for line in found.messages():
        _say(f"skipped {line}")
    if not found.problems:
        raise InputError(None, f"no problem found in {' '.join(problems)}")
    tasks = [(str(p), s) for p in found.problems for s in range(seed, seed + seeds)]
    with locked(out) as results:
        records, notes = results.read()
        for line in notes:
            _say(line)
        wanted = set(tasks)
        answered = {k: r for k, r in newest(records).items() if k in wanted}
        kept = {k: r for k, r in answered.items() if not (retry_failed and r["status"] in RETRIED)}
        todo = [t for t in tasks if t not in kept]
        run = _records(todo, jobs, budget, scheduler)
        statuses = _solve_all(run, len(todo), results)
    _summary(statuses, kept, out, retry_failed)
    return 0 if statuses["solved"] + _count(kept, "solved") == len(tasks) else 1


def _records(todo: list[Key], jobs: int, budget: float, scheduler: str | None) -> Iterator[dict[str, Any]]:
    """The records of the tasks, from this machine's processes or from the Dask cluster."""
    crash = os.environ.get(CRASH_ENV) or None  # test-only (lgp.batch.worker)
    if scheduler:
        from lgp.batch.cluster import run_cluster

        return run_cluster(todo, scheduler, budget, crash, _say)
    from lgp.batch.local import run_local

    return run_local(todo, jobs, budget, crash, _say)


def _solve_all(run: Iterator[dict[str, Any]], total: int, results: ResultsFile) -> Counter[str]:
    """Append each record as it arrives, one progress tick each; the statuses of this run."""
    from tqdm import tqdm

    statuses: Counter[str] = Counter()
    with tqdm(total=total, unit="problem", file=sys.stderr, disable=total == 0) as bar:
        for record in run:
            results.append(record)
            statuses[record["status"]] += 1
            bar.set_postfix_str(f"{record.get('problem', '?')}: {record['status']}")
            bar.update()
    return statuses


def _summary(statuses: Counter[str], kept: dict[Key, dict[str, Any]], out: str, retry_failed: bool) -> None:
    """`k/n solved (m already in FILE, e errors)`, then what earlier records leave unsolved."""
    n = sum(statuses.values())
    print(f"{statuses['solved']}/{n} solved ({len(kept)} already in {out}, {statuses['error']} errors)")
    others = ", ".join(f"{v} {k}" for k, v in sorted(statuses.items()) if k not in ("solved", "error"))
    if others:
        print(f"not solved in this run: {others}")
    earlier = Counter(r["status"] for r in kept.values() if r["status"] != "solved")
    if earlier:
        retryable = not retry_failed and earlier.keys() & set(RETRIED)
        hint = "; --retry-failed solves error and budget again" if retryable else ""
        counts = ", ".join(f"{v} {k}" for k, v in sorted(earlier.items()))
        print("not solved in earlier records: " + counts + hint)


def _count(records: dict[Key, dict[str, Any]], status: str) -> int:
    return sum(r["status"] == status for r in records.values())


def _say(line: str) -> None:
    """One line on stderr, above the progress bar if one is shown (tqdm.write keeps it whole)."""
    from tqdm import tqdm

    tqdm.write(line, file=sys.stderr)
