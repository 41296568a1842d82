"""The anytime multi-bound tree search (Toussaint & Lopes, ICRA 2017).

Nodes are popped best-first (tree.py). The bounds of a node are evaluated lazily, cheapest
first: the symbolic one (goal still reachable within the length limit) on every node, for
free; the keyframe program of the whole skeleton at a leaf; when that fails, the keyframe
program of the prefix ending at the action it blames, which, if infeasible, prunes every
skeleton below that prefix; the full path and its certificate only for skeletons whose
keyframes are feasible. Certified skeletons are kept ranked by path cost until `top_k` are
found, the tree is exhausted or the budget is spent.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from lgp.logic.skeletons import Skeleton, search_space
from lgp.problem import Problem
from lgp.refinement.driver import Solution, failed_keyframes, refined_path
from lgp.search.bounds import PrefixBounds
from lgp.search.options import SolveOptions
from lgp.search.tree import Frontier


@dataclass
class SearchStats:
    """What the search did; times [s] from the start of the solve."""

    max_length: int = 0
    expanded: int = 0
    skeletons: int = 0
    keyframe_programs: int = 0
    paths: int = 0
    pruned: int = 0
    skipped: int = 0
    conflicts: int = 0  # conflicts learned (lgp.search.bounds)
    learned_skips: int = 0  # of the skipped nodes, those skipped by a conflict, unsolved
    dropped: int = 0
    open_peak: int = 0
    exhausted: bool = False
    first_s: float | None = None
    best_s: float | None = None

    def as_dict(self) -> dict[str, float | int | bool | None]:
        return dict(self.__dict__)


@dataclass
class SearchOutcome:
    """Solved skeletons ranked by cost, the failed ones in the order tried, and why it stopped."""

    solved: list[Solution] = field(default_factory=list)
    failed: list[Solution] = field(default_factory=list)
    stats: SearchStats = field(default_factory=SearchStats)
    out_of_time: bool = False
    trace: list = field(default_factory=list)  # keyframe programs solved, in order: (prefix, feasible)


def tree_search(problem: Problem, options: SolveOptions, t0: float) -> SearchOutcome:
    """Search skeletons of `problem` from time t0 until top_k are certified or the budget ends."""
    deadline = t0 + options.budget_s
    space = search_space(problem.task)
    root_h = space.bound(space.root)
    longest = options.max_length if options.max_length is not None else (root_h or 0) + options.extra_length
    frontier = Frontier(space, longest, options.max_open, options.round_trips)
    bounds = PrefixBounds(problem, options, deadline)
    out = SearchOutcome(stats=SearchStats(max_length=longest))
    while len(out.solved) < options.top_k:
        if time.perf_counter() >= deadline:
            out.out_of_time = True
            break
        node = frontier.pop()
        if node is None:
            out.stats.exhausted = True
            break
        if bounds.pruned_prefix(node.actions) is not None:
            out.stats.skipped += 1
        elif bounds.conflicted(node.actions) is not None:
            out.stats.skipped += 1
            out.stats.learned_skips += 1
        elif not node.is_leaf:
            if options.prefix_bounds == "every-node" and node.actions:
                bound = bounds.keyframes(frontier.skeleton(node))
                if not bound.feasible:
                    continue
            out.stats.expanded += 1
            frontier.expand(node)
        else:
            _record(out, _evaluate(problem, bounds, frontier.skeleton(node), options, deadline), t0)
    _finish(out.stats, frontier, bounds)
    out.trace = bounds.trace
    return out


def _evaluate(problem: Problem, bounds: PrefixBounds, skeleton: Skeleton, options: SolveOptions,
              deadline: float) -> Solution:
    """Keyframes of the whole skeleton; if infeasible, the prefix it blames; else the path."""
    bound = bounds.keyframes(skeleton)
    if bound.feasible:
        return refined_path(problem, bound, options, deadline)
    reason, i = bound.reason(), bound.blame
    if not bound.out_of_time and i is not None and i < len(skeleton) - 1:
        prefix = bounds.keyframes(Skeleton(skeleton.actions[: i + 1], skeleton.states[: i + 2]))
        if not prefix.feasible and not prefix.out_of_time:
            reason += f"; so is its prefix up to action {i + 1}: that subtree is pruned"
        elif prefix.feasible:
            reason += f"; its prefix up to action {i + 1} alone is feasible: the conflict is with later actions"
    return failed_keyframes(bound, reason)


def _record(out: SearchOutcome, sol: Solution, t0: float) -> None:
    out.stats.skeletons += 1
    out.stats.paths += "path" in sol.stages
    now = time.perf_counter() - t0
    if sol.status != "solved":
        out.failed.append(sol)
        out.out_of_time |= sol.status == "budget"
        return
    out.stats.first_s = now if out.stats.first_s is None else out.stats.first_s
    if not out.solved or sol.cost < out.solved[0].cost:
        out.stats.best_s = now
    out.solved.append(sol)
    out.solved.sort(key=lambda s: s.cost)


def _finish(stats: SearchStats, frontier: Frontier, bounds: PrefixBounds) -> None:
    stats.keyframe_programs = sum(bounds.refined.values())
    stats.pruned = len(bounds.pruned)
    stats.conflicts = sum(map(len, bounds.conflicts.values()))
    stats.dropped = frontier.dropped
    stats.open_peak = frontier.peak
