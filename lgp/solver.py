"""The API: refine one skeleton into a certified trajectory, or solve a problem by searching
for skeletons (lgp.search) and ranking the certified ones by cost.

`refine(problem, skeleton)`: the keyframe program first (all keyframes jointly, a lower
bound on the path), then the full path warm-started from it, then the certificate.
`solve(problem)`: the tree search, or the one skeleton given, within a time budget.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

from lgp.logic.skeletons import Skeleton
from lgp.problem import Problem
from lgp.refinement.driver import Solution, check_start, decode, floating_goal, refine, refine_within
from lgp.search.anytime import SearchOutcome, tree_search
from lgp.search.options import SolveOptions

__all__ = ["Result", "Solution", "SolveOptions", "check_start", "decode", "floating_goal", "refine", "solve"]


@dataclass
class Result:
    """The outcome of `solve`: `status` is solved | infeasible | unreachable | budget | error;
    `candidates`: the certified skeletons ranked by cost, then the failed ones in the order
    tried (at most top_k of each); `search`: what the tree search did."""

    problem: str
    status: str
    reason: str
    best: Solution | None
    candidates: list[Solution]
    times: dict[str, float]
    search: dict[str, Any] = field(default_factory=dict)


def solve(problem: Problem, options: SolveOptions | None = None, skeleton: Skeleton | None = None) -> Result:
    """The tree search (or the one skeleton given) until top_k skeletons are certified, the
    tree is exhausted or the budget is spent."""
    options = options or SolveOptions()
    t0 = time.perf_counter()
    check_start(problem)
    floats = floating_goal(problem)
    if floats:
        return Result(problem.name, "infeasible", floats, None, [], {"total_s": time.perf_counter() - t0})
    if skeleton is None and not problem.goal_reachable():
        return Result(problem.name, "unreachable", "the goal is symbolically unreachable from the initial state",
                      None, [], {"total_s": time.perf_counter() - t0})
    if skeleton is not None:
        sol = refine_within(problem, skeleton, options, t0 + options.budget_s)
        out = SearchOutcome([sol] if sol.status == "solved" else [], [] if sol.status == "solved" else [sol])
        out.out_of_time = sol.status == "budget"
    else:
        out = tree_search(problem, options, t0)
    return _result(problem, out, time.perf_counter() - t0, options.top_k, searched=skeleton is None)


def _result(problem: Problem, out: SearchOutcome, total: float, top_k: int, searched: bool) -> Result:
    ranked = out.solved[:top_k] + out.failed[:top_k]
    search = out.stats.as_dict() if searched else {}
    if out.solved:
        return Result(problem.name, "solved", "", out.solved[0], ranked, {"total_s": total}, search)
    status = "budget" if out.out_of_time else "infeasible"
    if not out.failed:
        reason = ("budget spent before any skeleton was refined" if status == "budget"
                  else f"no skeleton reaches the goal within {out.stats.max_length} actions")
    else:
        first = out.failed[0]
        reason = f"every skeleton tried ({len(out.failed)}) failed; first: {first.skeleton}: {first.reason}"
        if status == "budget":
            reason = f"budget spent after {len(out.failed)} skeletons; " + reason
    return Result(problem.name, status, reason, None, ranked, {"total_s": total}, search)
