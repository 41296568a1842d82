"""What the viewer accepts: a result dict (lgp.io.result_json), a `Result` of `lgp.solve`, or a `Solution`.

A Result or a Solution holds no robot or scene, so the problem it solves comes with it. A failed
Result shows its best attempt: the failed candidate with a trajectory (IPOPT converged, the
certificate refused it) of the lowest cost, if any.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

from lgp.viz.errors import VizError


def result_data(result: Any, problem: Any = None) -> dict[str, Any]:
    """The result dict of `result` (a dict, Result or Solution), with the goal atoms of `problem`
    (``"goal"``, e.g. ["on(box,shelf)"]) when it is given; a failed Result becomes its best attempt's."""
    if isinstance(result, dict):
        data = result
    else:
        data = _solver_data(problem, _as_result(result, problem))
    if problem is not None and "goal" not in data:
        data = data | {"goal": goal_atoms(problem)}
    return data


def _as_result(result: Any, problem: Any) -> Any:
    """`result` (a Result, or a Solution) as a Result; a VizError for anything else or without `problem`."""
    from lgp.solver import Result, Solution

    if not isinstance(result, (Result, Solution)):
        raise VizError(f"cannot show a {type(result).__name__}: expected a Result, Solution or result dict")
    if problem is None:
        raise VizError(f"a {type(result).__name__} holds no scene: pass the problem it solves "
                       "(e.g. write_html(result, path, problem=problem))")
    return result if isinstance(result, Result) else solution_result(problem, result)


def _solver_data(problem: Any, result: Any) -> dict[str, Any]:
    """The result dict of a Result, of its best attempt when it has no solution."""
    from lgp.io.result_json import result_dict

    if result.best is None:
        attempt = best_attempt(result)
        if attempt is not None:
            return attempt_data(problem, result, attempt)
    return result_dict(problem, result)


def solution_result(problem: Any, sol: Any) -> Any:
    """A Result holding the one Solution `sol` (as its best when solved, else as its one candidate)."""
    from lgp.solver import Result

    solved = sol.status == "solved"
    status = "solved" if solved else sol.status
    return Result(problem.name, status, sol.reason, sol if solved else None, [sol], dict(sol.times))


def best_attempt(result: Any) -> Any:
    """The failed candidate of `result` with a trajectory and the lowest cost (None if none has one)."""
    tried = [c for c in result.candidates if c.trajectory is not None and c.status != "solved"]
    return min(tried, key=lambda c: c.cost if math.isfinite(c.cost) else math.inf, default=None)


def attempt_note(attempt: Any) -> str:
    """One line on a failed attempt: its skeleton, its status and why it failed."""
    return f"{attempt.skeleton}: {attempt.status}" + (f": {attempt.reason}" if attempt.reason else "")


def attempt_data(problem: Any, result: Any, attempt: Any) -> dict[str, Any]:
    """The result dict of `result` drawn with the trajectory of its failed candidate `attempt`;
    ``"attempt"`` says which it is (the status stays the result's)."""
    from lgp.io.result_json import result_dict

    shown = dataclasses.replace(result, best=attempt)
    return result_dict(problem, shown) | {"status": result.status, "certified": False,
                                          "attempt": attempt_note(attempt)}


def goal_atoms(problem: Any) -> list[str]:
    """The positive goal atoms of `problem`'s task, as ``"on(box,shelf)"``."""
    return [str(a) for a in sorted(problem.task.goal.pos)]
