"""Skeleton enumeration and the state graph on the tiny models (exact expected values)."""

from __future__ import annotations

import inspect
from collections import Counter
from dataclasses import replace
from itertools import islice

import pytest

from lgp.errors import LgpError
from lgp.logic.skeletons import Skeleton, StateGraph, goal_reachable, shortest_plan_length, skeletons
from lgp.logic.strips import Atom, Goal, Task, states_along, validate_plan

SUSSMAN = "unstack(c,a) ; putdown(c) ; pickup(b) ; stack(b,c) ; pickup(a) ; stack(a,b)"


def texts(found) -> list[str]:
    return [str(s) for s in found]


def test_lab_has_exactly_one_skeleton(lab: Task) -> None:
    found = list(skeletons(lab))
    assert texts(found) == ["pick(r,box,table) ; place(r,box,shelf)"]
    assert len(found[0]) == 2
    assert found[0].states == states_along(lab.init, found[0].actions)
    assert found[0].signatures == (("pick", "r", "box", "table"), ("place", "r", "box", "shelf"))


def test_lab_state_graph(lab: Task) -> None:
    graph = StateGraph.build(lab)
    assert len(graph) == 3 and not graph.truncated
    assert graph.shortest_plan_length == 2
    assert graph.goal_distance(lab.init) == 2
    holding = frozenset({Atom("holding", ("r", "box"))})
    assert graph.goal_distance(holding) == 1
    assert graph.goal_distance(frozenset({Atom("nonsense", ())})) is None
    assert [str(a) for a, _ in graph.edges[0]] == ["pick(r,box,table)"]


def test_sussman_has_one_loop_free_skeleton(blocks: Task) -> None:
    """In 4-operator blocksworld every detour re-enters an earlier (configuration, hand) state."""
    assert shortest_plan_length(blocks) == 6
    assert texts(skeletons(blocks)) == [SUSSMAN]
    graph = StateGraph.build(blocks)
    assert len(graph) == 22 and graph.shortest_plan_length == 6


def test_sussman_with_a_spare_block(blocks4: Task) -> None:
    found = list(skeletons(blocks4, max_length=10))
    assert Counter(map(len, found)) == {6: 2, 8: 2, 10: 5}
    assert texts(found[:5]) == [
        SUSSMAN,
        "unstack(c,a) ; stack(c,d) ; pickup(b) ; stack(b,c) ; pickup(a) ; stack(a,b)",
        ("pickup(b) ; stack(b,d) ; unstack(c,a) ; putdown(c) ; unstack(b,d) ; stack(b,c) ; "
         "pickup(a) ; stack(a,b)"),
        ("unstack(c,a) ; putdown(c) ; pickup(a) ; stack(a,d) ; pickup(b) ; stack(b,c) ; "
         "unstack(a,d) ; stack(a,b)"),
        ("pickup(d) ; stack(d,b) ; unstack(c,a) ; putdown(c) ; unstack(d,b) ; putdown(d) ; "
         "pickup(b) ; stack(b,c) ; pickup(a) ; stack(a,b)"),
    ]
    assert all(validate_plan(blocks4, s.actions).valid for s in found)


def test_reach_skeletons(reach: Task) -> None:
    assert texts(skeletons(reach)) == ["drive(r,home,kitchen) ; drive(r,kitchen,home)",
                                       "drive(r,home,kitchen) ; return(r,kitchen)"]


def test_max_length_and_laziness(blocks4: Task) -> None:
    assert inspect.isgenerator(skeletons(blocks4))
    assert texts(skeletons(blocks4, max_length=5)) == []
    assert len(list(skeletons(blocks4, max_length=6))) == 2
    assert len(list(islice(skeletons(blocks4), 3))) == 3


def test_fallback_without_distances_gives_the_same_sequence(blocks4: Task, reach: Task) -> None:
    assert StateGraph.build(blocks4, max_states=10).truncated
    for task in (blocks4, reach):
        exact = texts(skeletons(task, max_length=10))
        assert texts(skeletons(task, max_length=10, max_states=10)) == exact


def test_truncated_graph_refuses_distances(blocks4: Task) -> None:
    graph = StateGraph.build(blocks4, max_states=10)
    assert len(graph) == 10
    with pytest.raises(LgpError, match="truncated at 10 states"):
        graph.goal_distance(blocks4.init)
    with pytest.raises(LgpError, match="undecided after 10 states"):
        shortest_plan_length(blocks4, max_states=10)


def test_goal_already_true_gives_the_empty_skeleton(lab: Task) -> None:
    done = replace(lab, goal=Goal(frozenset({Atom("on", ("box", "table"))})))
    assert list(skeletons(done)) == [Skeleton((), (lab.init,))]
    assert str(Skeleton((), (lab.init,))) == "(empty)"
    assert shortest_plan_length(done) == 0


def test_unreachable_goal(lab: Task) -> None:
    contradiction = frozenset({Atom("holding", ("r", "box")), Atom("handempty", ("r",))})
    impossible = replace(lab, goal=Goal(contradiction))
    assert not goal_reachable(impossible)
    assert shortest_plan_length(impossible) is None
    assert list(skeletons(impossible)) == []
    assert list(skeletons(impossible, max_states=1)) == []
    assert StateGraph.build(impossible).shortest_plan_length is None
    assert goal_reachable(lab)


def test_skeleton_needs_one_more_state_than_actions(lab: Task) -> None:
    with pytest.raises(ValueError):
        Skeleton((lab.actions[0],), (lab.init,))
