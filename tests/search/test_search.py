"""The tree search: symbolic order on tiny domains (exact), the open-node cap, pruning
(an infeasible prefix is refined once and nothing below it ever is), ranking by cost,
budget and seed behaviour on the blocked lab (a point robot, but each of its path programs
takes about 4 s: the solves with the default options and with top_k=2 are shared through
the session's `solved`, see tests/conftest.py)."""

from __future__ import annotations

import time
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from cli_in_process import lgp_cli

import lgp
from lgp.logic.pddl_reader import load_task
from lgp.logic.skeletons import search_space, skeletons
from lgp.search.tree import Frontier

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "models" / "tiny"
BLOCKED = Path(__file__).resolve().parent / "data" / "lab_blocked"


def leaves(task, max_length: int, max_open: int = 10_000, round_trips: int = 0,  # type: ignore
           goal: frozenset = frozenset()) -> list[str]:
    """The complete skeletons in the order the frontier pops them."""
    frontier = Frontier(search_space(task), max_length, max_open, round_trips, goal)
    out = []
    while (node := frontier.pop()) is not None:
        if node.is_leaf:
            out.append(str(frontier.skeleton(node)))
        else:
            frontier.expand(node)
    return out


def test_best_first_order_on_the_sussman_anomaly_with_a_spare_block() -> None:
    task = load_task(TINY / "blocks" / "domain.pddl", TINY / "blocks" / "problem4.pddl")
    found = leaves(task, 8)
    assert found == [
        "unstack(c,a) ; putdown(c) ; pickup(b) ; stack(b,c) ; pickup(a) ; stack(a,b)",
        "unstack(c,a) ; stack(c,d) ; pickup(b) ; stack(b,c) ; pickup(a) ; stack(a,b)",
        # length 8: deeper nodes first, so the skeleton sharing the longest f-optimal prefix comes first
        ("unstack(c,a) ; putdown(c) ; pickup(a) ; stack(a,d) ; pickup(b) ; stack(b,c) ; "
         "unstack(a,d) ; stack(a,b)"),
        ("pickup(b) ; stack(b,d) ; unstack(c,a) ; putdown(c) ; unstack(b,d) ; stack(b,c) ; "
         "pickup(a) ; stack(a,b)"),
    ]
    longer = leaves(task, 10)
    assert Counter(longer) == Counter(map(str, skeletons(task, 10)))  # the same skeletons, each once
    lengths = [s.count(";") + 1 for s in longer]
    assert lengths == sorted(lengths) == [6, 6, 8, 8, 10, 10, 10, 10, 10]


def test_lab_has_one_leaf_and_a_too_short_limit_none() -> None:
    task = load_task(TINY / "lab" / "domain.pddl", TINY / "lab" / "problem.pddl")
    assert leaves(task, 2) == ["pick(r,box,table) ; place(r,box,shelf)"]
    assert leaves(task, 1) == []


def test_one_round_trip_re_places_an_object_in_its_own_region() -> None:
    """With one round trip allowed, the lab's box may be picked and put back on the table (a
    move inside the region that changes no fluent) before it goes to the shelf; never twice,
    and the plain skeleton still comes first."""
    task = load_task(TINY / "lab" / "domain.pddl", TINY / "lab" / "problem.pddl")
    found = leaves(task, 6, round_trips=1)
    assert found == ["pick(r,box,table) ; place(r,box,shelf)",
                     "pick(r,box,table) ; place(r,box,table) ; pick(r,box,table) ; place(r,box,shelf)"]
    assert leaves(task, 8, round_trips=1) == found  # a second round trip is not allowed


def test_the_open_list_cap_drops_the_worst_nodes_and_counts_them() -> None:
    task = load_task(TINY / "blocks" / "domain.pddl", TINY / "blocks" / "problem4.pddl")
    frontier = Frontier(search_space(task), 10, max_open=5)
    while (node := frontier.pop()) is not None:
        if not node.is_leaf:
            frontier.expand(node)
        assert len(frontier) <= 5
    assert frontier.dropped > 0 and frontier.peak <= 6


@pytest.fixture(scope="module")
def blocked():  # type: ignore[no-untyped-def]
    return lgp.load(BLOCKED)


#: the options of `ranked` and of the session's `solved(BLOCKED, **RANKED)`: without round trips
#: (tested on their own above), whose re-placements would be more skeletons to rank, found before
#: the pruned subtree's nodes come up to be skipped; top_k=2: a third solution (4 s more) prunes
#: and skips nothing these tests check
RANKED = {"top_k": 2, "round_trips": 0}


@pytest.fixture(scope="module")
def ranked(blocked):  # type: ignore[no-untyped-def]
    """The tree search's outcome (with its trace) on the blocked lab with the RANKED options."""
    from lgp.search.anytime import tree_search
    from lgp.solver import check_start

    check_start(blocked)
    return tree_search(blocked, lgp.SolveOptions(**RANKED), time.perf_counter())


def test_an_infeasible_prefix_is_refined_once_and_nothing_below_it_ever(ranked) -> None:  # type: ignore[no-untyped-def]
    prefixes = [p for p, _ in ranked.trace]
    assert len(prefixes) == len(set(prefixes))
    pruned = []
    for prefix, feasible in ranked.trace:
        assert not any(prefix[: len(p)] == p for p in pruned), f"{prefix} refined below a pruned prefix"
        if not feasible:
            pruned.append(prefix)
    assert ranked.stats.pruned == len(pruned) >= 2
    # moving the plug onto the table (the box is there) is refuted once, as a prefix: its subtree is skipped
    assert any(len(p) == 2 and str(p[1]) == "place(r,plug,table)" for p in pruned)
    assert ranked.stats.skipped >= 1


def test_the_shortest_skeleton_is_refuted_at_its_place_action(ranked) -> None:  # type: ignore[no-untyped-def]
    first = ranked.failed[0]
    assert str(first.skeleton) == "pick(r,box,table) ; place(r,box,shelf)"
    assert first.status == "infeasible" and first.failed_action == 1
    assert "keyframes infeasible at action 2 (place(r,box,shelf))" in first.reason


def test_solved_skeletons_are_ranked_by_path_cost(ranked) -> None:  # type: ignore[no-untyped-def]
    costs = [s.cost for s in ranked.solved]
    assert len(costs) >= 2 and costs == sorted(costs)
    assert all(s.status == "solved" and s.certificate.ok for s in ranked.solved)
    assert ranked.stats.first_s <= ranked.stats.best_s
    assert {str(s.skeleton) for s in ranked.solved} >= {
        "pick(r,plug,shelf) ; place(r,plug,floor) ; pick(r,box,table) ; place(r,box,shelf)"}


def test_result_lists_solved_then_failed_candidates(solved) -> None:  # type: ignore[no-untyped-def]
    result = solved(BLOCKED, **RANKED)
    assert result.status == "solved" and result.best is result.candidates[0]
    statuses = [c.status for c in result.candidates]
    assert statuses[:2] == ["solved", "solved"] and "infeasible" in statuses[2:]
    assert result.search["first_s"] is not None and result.search["skeletons"] >= 3


@pytest.mark.timing
@pytest.mark.parametrize("budget", [1.0, 2.0])
def test_the_budget_is_kept_within_ten_percent(blocked, budget: float) -> None:  # type: ignore[no-untyped-def]
    lgp.solve(blocked)  # robot, imports loaded
    t0 = time.perf_counter()
    result = lgp.solve(blocked, lgp.SolveOptions(top_k=10, budget_s=budget))
    elapsed = time.perf_counter() - t0
    assert elapsed <= 1.1 * budget + 0.02, elapsed
    assert result.status in ("solved", "budget")


def test_no_time_for_anything_is_a_budget_result(blocked) -> None:  # type: ignore[no-untyped-def]
    result = lgp.solve(blocked, lgp.SolveOptions(budget_s=1e-6))
    assert result.status == "budget" and result.best is None
    assert "budget" in result.reason


def test_the_same_seed_gives_the_same_result_and_another_seed_another_path(blocked, ranked, solved) -> None:  # type: ignore
    """Two searches of the same options and seed (0), computed apart: the session's `lgp.solve`
    and this module's `ranked` (a tree search of another load of the lab) list the same
    candidates, the same best path. Seed 4 finds the first solution's skeleton on another path.
    (Each path program takes 4 s here: seed 4 is asked for one solution only.)"""
    a = solved(BLOCKED, **RANKED)
    again = ranked.solved[:2] + ranked.failed[:2]  # what a Result lists: top_k solved, then top_k failed
    assert [str(x.skeleton) for x in a.candidates] == [str(x.skeleton) for x in again]
    assert [x.status for x in a.candidates] == [x.status for x in again]
    assert np.array_equal(a.best.trajectory.q, ranked.solved[0].trajectory.q)
    first, other = solved(BLOCKED).best, lgp.solve(blocked, lgp.SolveOptions(seed=4)).best
    assert str(first.skeleton) == str(other.skeleton)
    assert not np.array_equal(first.trajectory.q, other.trajectory.q)


def test_a_length_limit_below_the_shortest_plan_is_a_length_limit_not_infeasible(blocked) -> None:  # type: ignore[no-untyped-def]
    result = lgp.solve(blocked, lgp.SolveOptions(max_length=1))
    assert result.status == "length-limit"
    assert result.reason.startswith("no plan of at most 1 actions (--max-length 1) reaches the goal")


def test_a_cached_feasible_prefix_warm_starts_the_skeletons_below_it(blocked) -> None:  # type: ignore[no-untyped-def]
    from lgp.logic.skeletons import Skeleton
    from lgp.search.bounds import PrefixBounds

    bounds = PrefixBounds(blocked, lgp.SolveOptions(), time.perf_counter() + 60)
    sk = next(iter(skeletons(blocked.task, 4)))  # pick box ; place box shelf (refuted)
    prefix = Skeleton(sk.actions[:1], sk.states[:2])
    first = bounds.keyframes(prefix)
    assert first.feasible and bounds.keyframes(prefix) is first  # solved once, then cached
    start = bounds._warm_start(sk.actions)
    assert start.shape == (3, blocked.world.nq)
    assert np.array_equal(start[:2], first.q) and np.array_equal(start[2], first.q[-1])
    assert bounds._warm_start(sk.actions[:1]) is None  # nothing shorter is cached


def test_a_hit_open_node_cap_is_reported(tmp_path: Path) -> None:
    """In the search figures of the result (its JSON) and in what `lgp solve` prints."""
    import json

    out = tmp_path / "r.json"
    proc = lgp_cli("solve", BLOCKED, "--max-open", "2", "--json", out, cwd=tmp_path)
    search = json.loads(out.read_text())["search"]
    assert search["dropped"] > 0 and search["open_peak"] <= 3
    assert "open-node cap hit" in proc.stdout, proc.stdout


def test_bench_prints_the_search_figures(tmp_path: Path) -> None:
    # in this process; `lgp bench` solves in a fresh one
    proc = lgp_cli("bench", BLOCKED, "--repeat", "1", "--seeds", "2", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    head, row = proc.stdout.splitlines()[:2]
    for column in ("solved", "first", "best", "keyframes", "path", "tried", "kf-progs", "pruned", "peak MB",
                   "load", "reload", "seeds 0..1"):
        assert column in head
    cells = row.split()
    assert cells[0] == "lab_blocked" and cells[1] == "2/2" and float(cells[2]) > 0 and float(cells[-3]) > 50
    assert int(cells[-4]) >= 1  # the shortest skeleton is refuted and pruned
    # a fresh process's load, then a load again (parsers built)
    assert float(cells[-2]) > float(cells[-1]) > 0


def test_bench_counts_the_runs_that_fail(tmp_path: Path) -> None:
    """A budget too small to refine anything: no run certified, and the first failure said."""
    from lgp.bench import _line, bench_problem

    r = bench_problem(str(BLOCKED), 1, 0, 1, 0.001, seeds=2)
    assert (r["solved"], r["runs"], r["status"]) == (0, 2, "failed")
    assert r["reason"].startswith("seed 0: budget")
    line = _line(r)
    assert "0/2 none certified" in line and "first failure: seed 0: budget" in line


def test_every_node_bounds_prune_before_expanding_and_refine_each_prefix_once(blocked) -> None:  # type: ignore[no-untyped-def]
    from lgp.search.anytime import tree_search
    from lgp.solver import check_start

    check_start(blocked)
    out = tree_search(blocked, lgp.SolveOptions(top_k=1, prefix_bounds="every-node"), time.perf_counter())
    assert out.solved and out.solved[0].certificate.ok
    prefixes = [p for p, _ in out.trace]
    assert len(prefixes) == len(set(prefixes))
    # every prefix of the solved skeleton was bounded before its node was expanded
    actions = out.solved[0].skeleton.actions
    assert all(actions[:k] in set(prefixes) for k in range(1, len(actions) + 1))
    pruned = [p for p, ok in out.trace if not ok]
    assert pruned
    assert not any(q[: len(p)] == p and q != p for p in pruned for q in prefixes[prefixes.index(p) + 1:])


def test_a_learned_conflict_prunes_siblings_that_repeat_it(solved) -> None:  # type: ignore[no-untyped-def]
    """place(r,box,shelf) fails while the plug still fills the shelf: the conflict (that action,
    the plug unmoved) prunes the skeletons that only move the box around first, unsolved, and
    not the ones that move the plug away. (The default solve: its candidates are the solved
    skeleton, then the failed one; the search tried two.)"""
    result = solved(BLOCKED)
    search = result.search
    tried = [str(s.skeleton) for s in result.candidates[1:] + result.candidates[:1]]
    assert search["conflicts"] >= 1 and search["learned_skips"] >= 1
    # without the conflict, the box's moves to the floor or back onto the table came first (f = 4)
    assert tried == ["pick(r,box,table) ; place(r,box,shelf)",
                     "pick(r,plug,shelf) ; place(r,plug,floor) ; pick(r,box,table) ; place(r,box,shelf)"]
    assert result.status == "solved" and search["skeletons"] == 2


def test_prefixes_that_take_a_place_the_goal_keeps_for_another_object_come_last() -> None:
    """panda_clutter: every 4-action skeleton moves one neighbour of t somewhere, then t to the
    goal region. Parking the neighbour on the goal region (where the goal wants t) is tried after
    every other place of equal length, not first as the order of generation had it; the same
    skeletons are searched either way."""
    from lgp.search.tree import occupies

    task = lgp.load(ROOT / "models" / "panda_clutter").task
    goal = frozenset().union(*(d.pos for d in task.goal.disjuncts))

    def order(with_goal: bool) -> list[str]:
        found = leaves(task, 4, goal=goal if with_goal else frozenset())
        return [s for s in found if s.count(";") == 3]

    plain, ordered = order(False), order(True)
    assert Counter(plain) == Counter(ordered) and len(plain) == 20
    parked = [",goal) ; pick(panda,t," in s for s in ordered]
    assert parked == sorted(parked) and 0 < sum(parked) < len(parked)  # all the parked ones last
    assert ",goal) ; pick(panda,t," in plain[0]  # generation order had one first
    place_n1_goal = next(a for a in task.actions if a.name == "place" and a.args[1:] == ("n1", "goal"))
    place_t_goal = next(a for a in task.actions if a.name == "place" and a.args[1:] == ("t", "goal"))
    assert occupies(place_n1_goal, goal) and not occupies(place_t_goal, goal)
