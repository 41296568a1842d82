"""The anytime multi-bound tree search (Toussaint & Lopes, ICRA 2017).

Nodes are popped best-first (tree.py). The bounds of a node are evaluated lazily, cheapest
first: the symbolic one (goal still reachable within the length limit) on every node, for
free; the keyframe program of the whole skeleton at a leaf; when that fails, the keyframe
program of the prefix ending at the action it blames, which, if infeasible, prunes every
skeleton below that prefix; the full path and its certificate only for skeletons whose
keyframes are feasible. Certified skeletons are kept ranked by path cost (plus
`action_cost_weight` × their action costs, `ranking_cost`) until `top_k` are found, the tree
is exhausted or the budget is spent.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

from lgp.logic.skeletons import SearchSpace, Skeleton, StateGraph, space_of
from lgp.problem import Problem
from lgp.refinement.driver import Solution, failed_keyframes, refined_path
from lgp.refinement.stage import UNCONVERGED, limits_of
from lgp.resources import Limits
from lgp.search.bounds import PrefixBounds
from lgp.search.events import Event, Progress, quiet
from lgp.search.options import SolveOptions
from lgp.search.tree import Frontier


@dataclass
class SearchStats:
    """What the search did; times [s] from the start of the solve."""

    max_length: int = 0
    shortest: int | None = None  # d(s_0): actions of a shortest plan, when the symbolic search reached a goal
    symbolic_states: int = 0  # states the symbolic search explored
    expanded: int = 0
    skeletons: int = 0
    keyframe_programs: int = 0
    paths: int = 0
    pruned: int = 0
    skipped: int = 0
    conflicts: int = 0  # conflicts learned (lgp.search.bounds)
    learned_skips: int = 0  # of the skipped nodes, those skipped by a conflict, unsolved
    revisits: int = 0  # failed skeletons solved again after the tree was exhausted (`_revisit`)
    dropped: int = 0
    open_peak: int = 0
    exhausted: bool = False
    first_s: float | None = None
    best_s: float | None = None

    def as_dict(self) -> dict[str, float | int | bool | None]:
        return dict(self.__dict__)


@dataclass
class SearchOutcome:
    """Solved skeletons ranked by cost, the failed ones in the order tried, and why it stopped:
    `limit` is what ended the search before top_k skeletons were certified: "budget" (the
    deadline), "memory" (the memory cap), "states" (the symbolic state cap), "open" (the
    open-list cap dropped nodes), "length" (skeletons longer than the length limit may exist),
    "unreachable" (no goal state is reachable at all), None (every skeleton there is was tried)."""

    solved: list[Solution] = field(default_factory=list)
    failed: list[Solution] = field(default_factory=list)
    stats: SearchStats = field(default_factory=SearchStats)
    limit: str | None = None
    where: str = ""  # the phase a limit was hit in: "symbolic" or "" (the tree)
    trace: list = field(default_factory=list)  # keyframe programs solved, in order: (prefix, feasible)


def tree_search(
    problem: Problem, options: SolveOptions, t0: float, progress: Progress = quiet
) -> SearchOutcome:
    """Search skeletons of `problem` from time t0 until top_k are certified or a limit ends it;
    each step reported to `progress` (lgp.search.events)."""
    deadline = t0 + options.budget_s
    limits = limits_of(options, deadline)
    out, space = _symbolic(problem, options, limits)
    report = _Reporter(progress, t0, out)
    report("symbolic", "", f"{out.stats.symbolic_states} states, shortest plan {out.stats.shortest}, "
                           f"lengths ≤ {out.stats.max_length}")
    if space is None:
        return out
    goal = frozenset().union(*(d.pos for d in problem.task.goal.disjuncts))
    frontier = Frontier(space, out.stats.max_length, options.max_open, options.round_trips, goal)
    bounds = PrefixBounds(problem, options, deadline, report)
    while len(out.solved) < options.top_k and out.limit is None:
        kind = limits.hit()
        if kind is not None:
            out.limit = kind
            break
        node = frontier.pop()
        if node is None:
            out.stats.exhausted = True
            out.limit = "open" if frontier.dropped else _beyond(space, out.stats.max_length, options)
            if not out.solved and options.revisits:
                _revisit(problem, bounds, out, options, deadline, report, t0)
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
            skeleton = frontier.skeleton(node)
            sol = _evaluate(problem, bounds, skeleton, options, deadline, report)
            _record(out, sol, t0, options.action_cost_weight)
            report("verdict", str(skeleton), sol.status + (f": {sol.reason}" if sol.reason else ""))
    _finish(out.stats, frontier, bounds)
    report("done", "", out.limit or ("top_k certified" if out.solved else "tree exhausted"))
    out.trace = bounds.trace
    return out


def _symbolic(
    problem: Problem, options: SolveOptions, limits: Limits
) -> tuple[SearchOutcome, SearchSpace | None]:
    """The state graph, explored once, breadth-first, within the limits and down to the length
    limit; its search space, or None (with the outcome's limit) when no goal state was reached."""
    graph = StateGraph.build(problem.task, options.max_states, limits=limits, max_length=options.max_length,
                             extra_length=options.extra_length)
    stats = SearchStats(shortest=graph.goal_depth, symbolic_states=len(graph))
    out = SearchOutcome(stats=stats)
    if graph.goal_depth is None:
        out.limit, out.where = _SYMBOLIC_STOP[graph.stop], "symbolic"
        stats.max_length = options.max_length if options.max_length is not None else 0
        return out, None
    stats.max_length = options.max_length if options.max_length is not None else \
        graph.goal_depth + options.extra_length
    return out, space_of(problem.task, graph)  # past a cap, on states generated on the fly


#: a symbolic search that reached no goal state, by why its exploration stopped
_SYMBOLIC_STOP = {None: "unreachable", "depth": "length", "states": "states", "budget": "budget",
                  "memory": "memory"}


def _beyond(space: SearchSpace, longest: int, options: SolveOptions) -> str | None:
    """After the tree is exhausted: "length" if a skeleton longer than the limit may exist."""
    if space.longest is None:
        return "length"
    return None if space.longest + 2 * options.round_trips <= longest else "length"


def stage_limit(status: str) -> str | None:
    """The SearchOutcome.limit a failed Solution's status means (None: none)."""
    return {"budget": "budget", "capped": "memory"}.get(status)


class _Reporter:
    """Events of one search, with its elapsed time, skeletons tried and best cost."""

    def __init__(self, progress: Progress, t0: float, out: SearchOutcome) -> None:
        self.progress, self.t0, self.out = progress, t0, out

    def __call__(self, kind: str, skeleton: str, detail: str = "") -> None:
        best = self.out.solved[0].cost if self.out.solved else math.nan
        elapsed = time.perf_counter() - self.t0
        self.progress(Event(kind, elapsed, skeleton, detail, self.out.stats.skeletons, best))


def _evaluate(problem: Problem, bounds: PrefixBounds, skeleton: Skeleton, options: SolveOptions,
              deadline: float, report: _Reporter) -> Solution:
    """Keyframes of the whole skeleton; if infeasible, the prefix it blames (if that is
    feasible, the skeleton's keyframes once more from the prefix's); else the path."""
    bound = bounds.keyframes(skeleton)
    if bound.feasible:
        report("path", str(skeleton))
        return refined_path(problem, bound, options, deadline)
    reason, i = bound.reason(), bound.blame
    if not bound.stopped and i is not None and i < len(skeleton) - 1:
        prefix = bounds.keyframes(Skeleton(skeleton.actions[: i + 1], skeleton.states[: i + 2]))
        if not prefix.feasible and not prefix.stopped:
            reason += f"; so is its prefix up to action {i + 1}: that subtree is pruned"
        elif prefix.feasible:
            again = bounds.again_from_prefix(skeleton)
            if again.feasible:
                report("path", str(skeleton))
                return refined_path(problem, again, options, deadline)
            reason += f"; its prefix up to action {i + 1} alone is feasible, and from its keyframes " \
                "the skeleton's are not: the conflict is with later actions"
    return failed_keyframes(bound, reason)


def revisit_seed(seed: int, k: int) -> int:
    """The seed of the k-th revisit (k ≥ 1) of the skeletons whose paths failed."""
    return (seed + REVISIT_SEED_STRIDE * k) % 2**32


#: revisit k solves with seed + k × this (a prime: far from the seeds a user tries in a row)
REVISIT_SEED_STRIDE = 7919


def _revisit(problem: Problem, bounds: PrefixBounds, out: SearchOutcome, options: SolveOptions,
             deadline: float, report: _Reporter, t0: float) -> None:
    """After the tree is exhausted with nothing certified: the skeletons whose keyframes were
    feasible but whose paths failed are solved again, in the order tried, each revisit with
    another seed (`revisit_seed`: other warm-start noise, another OMPL path and another keyframe
    restart), up to `options.revisits` rounds, until one is certified or a limit is hit. A failed
    path is IPOPT's local verdict, and with feasible keyframes not the skeleton's: it is not a
    reason to answer "infeasible" while the budget lasts. So are the skeletons whose keyframe
    program stopped unconverged within NEAR_MISS of feasible: their keyframes first, with that
    seed (measured: panda_clutter_wall's skeleton at seeds 0 and 2 stopped 0.7-1.0 mm short at
    300 iterations; with each of the next three revisit seeds, feasible)."""
    limits = limits_of(options, deadline)
    tried = [sol.skeleton for sol in out.failed if "path" in sol.stages or _near_miss(sol)]
    for k in range(1, options.revisits + 1):
        seed = revisit_seed(options.seed, k)
        for skeleton in tried:
            kind = limits.hit()
            if kind is not None:
                out.limit = kind
                return
            report("revisit", str(skeleton), f"round {k}")
            out.stats.revisits += 1
            bound = bounds.keyframes(skeleton)
            bound = bound if bound.feasible else bounds.again_with_seed(skeleton, seed)
            if not bound.feasible:
                continue
            sol = refined_path(problem, bound, replace(options, seed=seed), deadline)
            if sol.status == "solved" or stage_limit(sol.status):
                _record(out, sol, t0, options.action_cost_weight, new=False)
                report("verdict", str(skeleton), sol.status + (f": {sol.reason}" if sol.reason else ""))
                return


#: [m or rad] a keyframe program stopped unconverged this close to feasible is revisited
NEAR_MISS = 5e-3


def _near_miss(sol: Solution) -> bool:
    """Whether a skeleton failed at a keyframe program that stopped unconverged (the iteration
    limit, a failed restoration) within NEAR_MISS of feasible: IPOPT's local verdict."""
    res = sol.stages.get("keyframes")
    return "path" not in sol.stages and res is not None and not res.success and \
        res.status in UNCONVERGED and res.violation < NEAR_MISS


def ranking_cost(sol: Solution, action_cost_weight: float) -> float:
    """What certified skeletons are ranked by: path cost + weight × Σ action costs."""
    return sol.cost + action_cost_weight * sol.action_cost if action_cost_weight else sol.cost


def _record(out: SearchOutcome, sol: Solution, t0: float, action_cost_weight: float = 1.0,
            new: bool = True) -> None:
    """Keep a skeleton's Solution (`new`: a skeleton not tried before, counted as tried)."""
    out.stats.skeletons += new
    out.stats.paths += "path" in sol.stages
    now = time.perf_counter() - t0
    if sol.status != "solved":
        out.failed.append(sol)
        out.limit = out.limit or stage_limit(sol.status)
        return
    out.stats.first_s = now if out.stats.first_s is None else out.stats.first_s
    def rank(s: Solution) -> float:
        return ranking_cost(s, action_cost_weight)

    if not out.solved or rank(sol) < rank(out.solved[0]):
        out.stats.best_s = now
    out.solved.append(sol)
    out.solved.sort(key=rank)


def _finish(stats: SearchStats, frontier: Frontier, bounds: PrefixBounds) -> None:
    stats.keyframe_programs = sum(bounds.refined.values()) + bounds.apart_checks
    stats.pruned = len(bounds.pruned)
    stats.conflicts = sum(map(len, bounds.conflicts.values()))
    stats.dropped = frontier.dropped
    stats.open_peak = frontier.peak
