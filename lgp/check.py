"""`lgp check PROBLEM`: is a problem well posed, and how big is it, without solving it.

It loads the problem (every file checked, the robots built), runs the start check (the scene's
start configuration is what s_0 says), asks whether a goal support floats, and explores the
symbolic state graph within a small budget (goal states are not expanded: a skeleton ends at its
first goal state). It prints the grounded sizes and the shortest plan's length, so a new problem
can be debugged before any optimiser runs. Exit codes as `lgp solve`: 0 fine, 1 the goal cannot
be reached (symbolically, or a goal support floats), 2 bad input.
"""

from __future__ import annotations

import sys
import time
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

#: states the symbolic exploration may visit before it stops with "≥ N (capped)"
CHECK_MAX_STATES = 20_000
#: wall time the symbolic exploration may take [s]
CHECK_BUDGET_S = 10.0


@dataclass(frozen=True)
class CheckReport:
    """What `lgp check` found. `states`: states reached (a lower bound when `capped`);
    `plan_length`: the shortest plan's length (None: unreachable, or undecided when capped);
    `floating`: why a goal support floats ('' if none does); `objects`: how many of each
    declared type (constants included)."""

    name: str
    path: str
    objects: dict[str, int]
    ground_actions: int
    init_fluents: int
    states: int
    capped: bool
    plan_length: int | None
    floating: str
    seconds: float

    @property
    def reachable(self) -> bool | None:
        """True / False when decided; None when the exploration was capped before a goal state."""
        if self.plan_length is not None:
            return True
        return None if self.capped else False

    @property
    def exit_code(self) -> int:
        """0 fine (or undecided within the cap), 1 the goal cannot be reached."""
        return 1 if self.floating or self.reachable is False else 0

    def lines(self) -> list[str]:
        """The report, one `key value` line each."""
        states = f"≥ {self.states} (capped; " if self.capped else f"{self.states} ("
        types = ", ".join(f"{n} {t}" for t, n in self.objects.items())
        return [f"problem          {self.name} ({self.path})",
                "start            ok: the scene's start configuration is s_0",
                f"objects          {sum(self.objects.values())} ({types})",
                f"ground actions   {self.ground_actions}",
                f"fluents in s_0   {self.init_fluents}",
                f"reachable states {states}goal states not expanded)",
                f"shortest plan    {self._plan()}",
                f"goal supports    {self.floating or 'ok: every support of the goal lies on a body'}",
                f"verdict          {self._verdict()} ({self.seconds * 1e3:.0f} ms, nothing solved)"]

    def _plan(self) -> str:
        if self.plan_length is not None:
            return f"{self.plan_length} actions"
        if self.capped:
            return f"undecided: no goal state within {self.states} states (raise --max-states)"
        return "none: the goal is unreachable from s_0"

    def _verdict(self) -> str:
        if self.exit_code:
            return "no solution possible"
        return "ok" if self.reachable else "ok so far (reachability undecided)"


def check_problem(path: str | Path, max_states: int = CHECK_MAX_STATES,
                  budget_s: float = CHECK_BUDGET_S) -> CheckReport:
    """Load `path` and check it; bad input (the start included) raises lgp.InputError."""
    from lgp.logic.skeletons import StateGraph
    from lgp.option_checks import number
    from lgp.problem import load
    from lgp.refinement.driver import check_start, floating_goal
    from lgp.resources import Limits

    number("max_states", max_states, 1, integer=True)
    number("budget_s", budget_s, 0.0)
    t0 = time.perf_counter()
    problem = load(path)
    check_start(problem)
    floating = floating_goal(problem)
    task = problem.task
    graph = StateGraph.build(task, max_states, limits=Limits(deadline=time.perf_counter() + budget_s))
    types = dict(sorted(Counter(t for _, t in task.objects).items()))
    return CheckReport(problem.name, problem.path, types, len(task.actions), len(task.init),
                       len(graph), graph.truncated, graph.goal_depth, floating, time.perf_counter() - t0)


def run_check(path: str | Path, max_states: int = CHECK_MAX_STATES, file: TextIO | None = None) -> int:
    """`lgp check`: print the report of `path`; its exit code (bad input raises InputError)."""
    report = check_problem(path, max_states)
    for line in report.lines():
        print(line, file=file or sys.stdout)
    return report.exit_code
