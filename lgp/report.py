"""Human-readable report of a result, as `lgp solve` prints it."""

from __future__ import annotations

import math
import sys
from typing import Any, TextIO

from lgp.problem import Problem
from lgp.solver import Result, Solution


def print_result(problem: Problem, result: Result, file: TextIO | None = None) -> None:
    """The status (and the limit that ended the search), the skeleton, its stages, its
    certificate, the times and the candidates; to `file` (standard output by default)."""
    out = file or sys.stdout

    def say(line: str) -> None:
        print(line, file=out)

    say(f"problem   {problem.name} ({problem.path})")
    say(f"status    {result.status}" + (f": {result.reason}" if result.reason else ""))
    best = result.best
    shown = best if best is not None else (result.candidates[0] if result.candidates else None)
    if shown is not None:
        say(f"skeleton  {shown.skeleton}" + ("" if best is not None else f" (first tried: {shown.status})"))
        if best is not None:
            say(f"cost      {shown.cost:.6g}")
        for line in _goal_and_costs(problem, shown):
            say(line)
        for name, st in shown.stages.items():
            say(f"  {name:<10} {st.status}, {st.iterations} iterations, {_cost(st.cost)}"
                f"violation {st.violation:.1e}, {st.time_s * 1e3:.0f} ms")
    if best is not None and best.certificate is not None:
        say(f"certificate {best.certificate.summary()}")
        for c in best.certificate.checks:
            say(f"  {'ok  ' if c.ok else 'FAIL'} {c.name}: {c.detail}")
    times = result.times | (shown.times if shown else {})
    say("times     " + ", ".join(f"{k.removesuffix('_s')} {v * 1e3:.0f} ms" for k, v in times.items()))
    if result.search:
        say("search    " + _search_line(result.search))
    costs = _has_costs(problem)
    for i, cand in enumerate(result.candidates[:6]):
        cost = f" cost {cand.cost:.4g}" if cand.status == "solved" else ""
        cost += f" action cost {cand.action_cost:g}" if costs else ""
        why = f" — {cand.reason}" if cand.reason else ""
        say(f"  candidate {i}: {cand.status}{cost} {cand.skeleton}{why}")


def _has_costs(problem: Problem) -> bool:
    return any(a.cost for a in problem.task.actions)


def _goal_and_costs(problem: Problem, shown: Solution) -> list[str]:
    """'goal met  (on b red)' when the goal has alternatives (the first disjunct that holds in
    s_T), 'action cost 3 ...' when the domain has action costs."""
    lines = []
    met = shown.skeleton.goal_met(problem.task.goal) if problem.task.goal.alternatives else None
    if met is not None:
        lines.append(f"goal met  {met.pddl()}")
    if _has_costs(problem):
        lines.append(f"action cost {shown.action_cost:g} (certified skeletons are ranked by cost + "
                     "action_cost_weight × action cost)")
    return lines


def _cost(cost: float) -> str:
    return "" if math.isnan(cost) else f"cost {cost:.4g}, "


def _search_line(s: dict[str, Any]) -> str:
    first = "-" if s["first_s"] is None else f"{s['first_s']:.2f} s"
    best = "-" if s["best_s"] is None else f"{s['best_s']:.2f} s"
    cap = f", open-node cap hit: {s['dropped']} dropped" if s["dropped"] else ""
    exhausted = ", tree exhausted" if s["exhausted"] else ""
    return (f"{s['symbolic_states']} symbolic states, {s['skeletons']} skeletons tried "
            f"({s['keyframe_programs']} keyframe programs, {s['paths']} paths), {s['pruned']} infeasible "
            f"prefixes pruned ({s['skipped']} open nodes skipped), {s['expanded']} nodes expanded, open peak "
            f"{s['open_peak']}{cap}, lengths ≤ {s['max_length']}; first solution {first}, best {best}"
            + exhausted)
