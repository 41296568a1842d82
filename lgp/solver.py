"""The API: refine one skeleton into a certified trajectory, or solve a problem by searching
for skeletons (lgp.search) and ranking the certified ones by cost.

`refine(problem, skeleton)`: the keyframe program first (all keyframes jointly, a lower
bound on the path), then the full path warm-started from it, then the certificate.
`solve(problem)`: the tree search, or the one skeleton given, within a time budget.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from lgp.logic.skeletons import Skeleton
from lgp.problem import Problem
from lgp.refinement.driver import (
    Solution,
    check_start,
    floating_goal,
    refine,
    refine_within,
)
from lgp.refinement.runs import decode
from lgp.refinement.stage import limits_of
from lgp.resources import active
from lgp.search.anytime import SearchOutcome, stage_limit, tree_search
from lgp.search.events import Event, Progress, quiet
from lgp.search.options import SolveOptions

__all__ = ["STATUSES", "Event", "Result", "Solution", "SolveOptions", "as_skeleton", "check_start", "decode",
           "floating_goal", "refine", "solve"]


#: the statuses of a Result
STATUSES = ("solved", "infeasible", "unreachable", "budget", "capped", "length-limit", "error")


@dataclass
class Result:
    """The outcome of `solve`. `status`: solved (certified) | infeasible (every skeleton there is
    was tried and failed) | unreachable (no goal state is symbolically reachable) | budget (the
    time ran out) | capped (a memory cap: the state cap, the open-list cap or `max_memory_gb`) |
    length-limit (every skeleton up to the length limit failed or none reaches the goal within
    it; longer ones may exist) | error; `reason` names the limit and its value.
    `candidates`: the certified skeletons ranked by cost, then the failed ones in the order
    tried (at most top_k of each); `search`: what the tree search did."""

    problem: str
    status: str
    reason: str
    best: Solution | None
    candidates: list[Solution]
    times: dict[str, float]
    search: dict[str, Any] = field(default_factory=dict)

    def __repr__(self) -> str:
        best = "" if self.best is None else f", best={self.best!r}"
        short = self.reason[:80] + ("…" if len(self.reason) > 80 else "")
        why = f", reason={short!r}" if self.reason else ""
        return (f"Result({self.problem!r}, status={self.status!r}{why}{best}, "
                f"candidates={len(self.candidates)}, total_s={self.times.get('total_s', math.nan):.3f})")


def solve(problem: Problem | str | Path, options: SolveOptions | None = None,
          skeleton: Skeleton | Sequence[str] | str | Path | None = None,
          progress: Progress = quiet) -> Result:
    """The tree search (or the one skeleton given) until top_k skeletons are certified, the
    tree is exhausted or a limit (budget, memory, length) ends it. `problem`: a Problem or its
    folder; `skeleton`: a Skeleton, action texts (["pick(r,box,table)", ...]) or a skeleton
    file; `progress`: called with each search Event (lgp.search.events)."""
    if not isinstance(problem, Problem):
        from lgp.problem import load

        problem = load(problem)
    options = options or SolveOptions()
    if skeleton is not None and not isinstance(skeleton, Skeleton):
        skeleton = as_skeleton(problem, skeleton)
    t0 = time.perf_counter()
    with active(limits_of(options, t0 + options.budget_s)):
        return _solve(problem, options, skeleton, t0, progress)


def as_skeleton(problem: Problem, actions: Sequence[str] | str | Path) -> Skeleton:
    """The skeleton of action texts (each 'pick(r,box,table)' or 'pick r box table'), or of a
    skeleton file; LgpError naming the action that is not one or not applicable."""
    from lgp.problem.skeleton_file import read_skeleton

    if isinstance(actions, (str, Path)):
        return read_skeleton(actions, problem)
    return Skeleton.of(problem.task, list(actions))


def _solve(problem: Problem, options: SolveOptions, skeleton: Skeleton | None, t0: float,
           progress: Progress) -> Result:
    check_start(problem)
    floats = floating_goal(problem)
    if floats:
        return Result(problem.name, "infeasible", floats, None, [], {"total_s": time.perf_counter() - t0})
    if skeleton is not None:
        sol = refine_within(problem, skeleton, options, t0 + options.budget_s)
        out = SearchOutcome([sol] if sol.status == "solved" else [], [] if sol.status == "solved" else [sol])
        out.limit = stage_limit(sol.status)
    else:
        out = tree_search(problem, options, t0, progress)
    return _result(problem, out, time.perf_counter() - t0, options, searched=skeleton is None)


def _result(
    problem: Problem, out: SearchOutcome, total: float, options: SolveOptions, searched: bool
) -> Result:
    ranked = out.solved[: options.top_k] + out.failed[: options.top_k]
    search = out.stats.as_dict() if searched else {}
    times = {"total_s": total}
    if out.solved:
        return Result(problem.name, "solved", "", out.solved[0], ranked, times, search)
    status, reason = verdict(out, options, searched)
    return Result(problem.name, status, reason, None, ranked, times, search)


def verdict(out: SearchOutcome, options: SolveOptions, searched: bool = True) -> tuple[str, str]:
    """The status and reason of a search that certified nothing: which limit ended it, and its value."""
    tried = _tried(out)
    stats = out.stats
    symbolic = f"in the symbolic search after {stats.symbolic_states} states"
    after = f"after {len(out.failed)} skeleton(s); " + tried
    if out.limit == "budget":
        where = symbolic if out.where == "symbolic" else \
            (after if out.failed else "before any skeleton was refined")
        return "budget", f"budget of {options.budget_s:g} s spent {where}"
    if out.limit == "memory":
        where = symbolic if out.where == "symbolic" else (after if out.failed else "in program construction")
        return "capped", f"memory cap of {options.max_memory_gb:g} GB (max_memory_gb) reached {where}"
    if out.limit == "states":
        return "capped", (f"symbolic state graph capped at {options.max_states} states (max_states) before a "
                          "goal state was reached: goal reachability undecided")
    if out.limit == "open":
        return "capped", (f"open list capped at {options.max_open} nodes (max_open): {stats.dropped} nodes "
                          "dropped unsearched; " + (tried or "no skeleton was refined"))
    if out.limit == "unreachable":
        return "unreachable", "the goal is symbolically unreachable from the initial state"
    if out.limit == "length" or not searched:
        return _length_verdict(out, options, tried, searched)
    again = f", {stats.revisits} of their paths again with other seeds" if stats.revisits else ""
    return "infeasible", f"every skeleton there is was tried ({len(out.failed)}{again}) and failed; " + tried


def _length_verdict(out: SearchOutcome, options: SolveOptions, tried: str, searched: bool) -> tuple[str, str]:
    if not searched:  # the one skeleton given failed: nothing was searched beyond it
        first = out.failed[0]
        return first.status if first.status in ("infeasible", "uncertified") else "infeasible", first.reason
    L, d0 = out.stats.max_length, out.stats.shortest
    limit = f"--max-length {L}" if options.max_length is not None else \
        f"the shortest plan's {d0} + extra_length {options.extra_length}"
    if d0 is None:
        return "length-limit", (f"no plan of at most {L} actions ({limit}) reaches the goal; "
                                "longer ones were not searched")
    return "length-limit", (f"every skeleton of at most {L} actions ({limit}) failed "
                            f"({len(out.failed)} tried); longer ones were not searched; " + tried)


def _tried(out: SearchOutcome) -> str:
    if not out.failed:
        return ""
    first = out.failed[0]
    return f"first tried: {first.skeleton}: {first.reason}"
