"""One problem and seed -> one record: the result JSON of `lgp solve --json` plus "path" and "seed".

This runs in a worker process (local or on a Dask worker), so it imports the solver lazily and
never raises: bad input and crashes of the solver's Python code become status "error". A crash
that takes the process with it (a segfault in a native library, the OOM killer) is the caller's
to record (`error_record`).

Test-only hook: `LGP_BATCH_TEST_CRASH=NAME[:SIGNAL]` in the environment of `lgp batch` makes the
worker solving problem NAME die before it solves: by `os._exit(9)`, or by SIGNAL (e.g. SIGSEGV)
sent to itself. It exists so the tests can check that a dead worker costs one record, not the
batch; the batch reads it once and passes it to its workers (so it also works on a cluster).
"""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path
from typing import Any

#: the test-only crash hook (see the module docstring)
CRASH_ENV = "LGP_BATCH_TEST_CRASH"
#: modules a worker process needs: imported once in the process that forks the workers
PRELOAD = ("lgp.problem", "lgp.solver", "lgp.io.result_json", "pddl")


def problem_name(path: str) -> str:
    """The name lgp.load gives a problem: its folder, or a problem file's stem."""
    p = Path(path)
    return p.parent.name if p.name == "problem.pddl" else (p.stem if p.suffix == ".pddl" else p.name)


def solve_one(path: str, budget: float, seed: int, crash: str | None = None) -> dict[str, Any]:
    """The record of one problem and seed; bad input and solver exceptions become status "error"."""
    t0 = time.perf_counter()
    _maybe_crash(path, crash)
    try:
        data = _solve(path, budget, seed)
    except Exception as e:  # noqa: BLE001 — one broken problem must not end the batch
        from lgp.errors import LgpError

        reason = str(e) if isinstance(e, LgpError) else f"internal error: {e!r}"
        data = error_record(path, seed, reason)
    data["path"] = path
    data["seed"] = seed
    data.setdefault("times", {})["wall_s"] = time.perf_counter() - t0
    return data


def error_record(path: str, seed: int, reason: str, wall_s: float | None = None) -> dict[str, Any]:
    """The record of a problem that produced no result: status "error" and why."""
    record: dict[str, Any] = {"problem": problem_name(path), "path": path, "seed": seed, "status": "error",
                              "reason": reason, "certified": False, "times": {}}
    if wall_s is not None:
        record["times"]["wall_s"] = wall_s
    return record


def _solve(path: str, budget: float, seed: int) -> dict[str, Any]:
    import lgp
    from lgp.io.result_json import result_dict

    t0 = time.perf_counter()
    problem = lgp.load(path)
    t_load = time.perf_counter() - t0
    options = lgp.SolveOptions(budget_s=budget, seed=seed)
    result = lgp.solve(problem, options)
    result.times["load_s"] = t_load
    result.times["total_s"] = time.perf_counter() - t0
    return result_dict(problem, result, options)


def _maybe_crash(path: str, crash: str | None) -> None:
    """The test-only hook: die now if `crash` names this problem."""
    if not crash:
        return
    name, _, how = crash.partition(":")
    if name != problem_name(path):
        return
    if how:
        os.kill(os.getpid(), signal.Signals[how])
        time.sleep(5)  # a signal that does not kill at once: still never solve
    os._exit(9)
