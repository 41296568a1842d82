"""Disjunctive and quantified goals solved by the tree search, certified with the disjunct met
named (certificate, result JSON, report), and action costs changing the ranking."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

import lgp
from lgp.io.result_json import result_dict
from lgp.logic.strips import Atom, Condition
from lgp.report import print_result
from lgp.solver import Result
from lgp.verify.certificate import certify

REPO = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parent / "data"


@pytest.fixture(scope="module")
def dual() -> tuple[lgp.Problem, Result]:
    problem = lgp.load(REPO / "models" / "gantry_dual")
    return problem, lgp.solve(problem, lgp.SolveOptions(seed=0, budget_s=60.0))


def test_gantry_dual_is_solved_by_search_and_names_the_disjunct(dual: tuple[lgp.Problem, Result]) -> None:
    """Red is full: the search certifies a plan into green, and the certificate checks (on b green)."""
    problem, result = dual
    assert problem.task.goal.alternatives == (Condition(frozenset({Atom("on", ("b", "red"))})),
                                              Condition(frozenset({Atom("on", ("b", "green"))})))
    assert result.status == "solved", result.reason
    best = result.best
    assert best is not None and best.certificate is not None and best.certificate.ok
    assert str(best.skeleton) == "pick(g,b,left) ; place(g,b,green)"
    goal = {c.name: c for c in best.certificate.checks}["goal"]
    assert goal.ok and goal.detail == "the goal disjunct (on b green) holds at the last keyframe"
    data = result_dict(problem, result, lgp.SolveOptions(seed=0))
    assert (data["goal_met"], data["action_cost"]) == ("(on b green)", 0.0)
    assert data["ranking_cost"] == data["cost"]
    assert [c["goal_met"] for c in data["candidates"]] == ["(on b green)"]
    out = io.StringIO()
    print_result(problem, result, out)
    assert "\ngoal met  (on b green)\n" in out.getvalue()
    assert "action cost" not in out.getvalue()  # the gantry domain has no action costs


def _recertify(problem: lgp.Problem, result: Result, s_T: frozenset[Atom],
               claim: Condition) -> dict[str, str]:
    """The failed checks of the best trajectory certified against a changed s_T and claim."""
    best = result.best
    assert best is not None and best.trajectory is not None
    switches, _ = problem.modes(best.skeleton)
    states = list(best.skeleton.states[:-1]) + [s_T]
    cert = certify(problem.world, problem.refinement, best.trajectory, states, switches, problem.tolerances,
                   goal=claim)
    return {c.name: c.detail for c in cert.failures()}


def test_certificate_fails_when_the_claimed_disjunct_does_not_hold(dual: tuple[lgp.Problem, Result]) -> None:
    problem, result = dual
    assert result.best is not None
    s_T = result.best.skeleton.states[-1]
    on_red, on_green = Atom("on", ("b", "red")), Atom("on", ("b", "green"))
    failed = _recertify(problem, result, s_T, Condition(frozenset({on_red})))
    assert failed == {"goal": "keyframe 2 (point 20): the claimed goal (on b red) does not hold in s_T"}
    failed = _recertify(problem, result, s_T | {on_red}, Condition(frozenset({on_red})))
    assert failed["goal"].startswith("keyframe 2 (point 20): on(b,red) not true geometrically: ")
    failed = _recertify(problem, result, s_T - {on_green}, Condition(neg=frozenset({on_green})))
    assert failed == {"goal": "keyframe 2 (point 20): on(b,green) must be false but holds geometrically"}


def test_quantified_goal_solved_and_certified() -> None:
    """exists a surface but the table, forall robots an empty hand (tests/logic/data/seed_lab_tray)."""
    problem = lgp.load(DATA / "seed_lab_tray")
    result = lgp.solve(problem, lgp.SolveOptions(seed=0, budget_s=60.0))
    assert result.status == "solved", result.reason
    best = result.best
    assert best is not None and best.certificate is not None and best.certificate.ok
    support = best.skeleton.actions[-1].args[-1]
    assert support in ("shelf", "tray")
    assert result_dict(problem, result)["goal_met"] == f"(and (handempty r) (on box {support}))"


def test_action_cost_weight_changes_the_ranking() -> None:
    """gantry_dual with unit action costs (tests/logic/data/gantry_costs): a round trip that
    shifts b inside `left` (4 actions) has the shorter path; weight 0 ranks it first, weight 1
    the 2-action plan (path cost + 1 × action cost)."""
    problem = lgp.load(DATA / "gantry_costs")
    ranked = {}
    for weight in (0.0, 1.0):
        options = lgp.SolveOptions(seed=0, budget_s=60.0, top_k=2, action_cost_weight=weight)
        result = lgp.solve(problem, options)
        solved = [c for c in result.candidates if c.status == "solved"]
        assert len(solved) == 2, result.reason
        ranked[weight] = [(len(s.skeleton), s.action_cost) for s in solved]
        costs = [s.cost + weight * s.action_cost for s in solved]
        assert costs == sorted(costs)
        data = result_dict(problem, result, options)
        assert data["ranking_cost"] == pytest.approx(costs[0])
        assert data["action_cost"] == solved[0].action_cost
    assert ranked == {0.0: [(4, 4.0), (2, 2.0)], 1.0: [(2, 2.0), (4, 4.0)]}
    assert solved[0].cost > solved[1].cost  # the shorter plan's path is the longer one
    out = io.StringIO()
    print_result(problem, result, out)
    assert "\naction cost 2 (certified skeletons are ranked by" in out.getvalue()
