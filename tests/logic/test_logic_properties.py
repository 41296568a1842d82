"""Property tests on random small STRIPS tasks, checked against the definitions and brute force."""

from __future__ import annotations

from collections.abc import Iterator

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lgp.logic.skeletons import StateGraph, shortest_plan_length, skeletons
from lgp.logic.strips import Action, Atom, Goal, State, Task, successor, validate_plan

ATOMS = [Atom("p", (str(i),)) for i in range(4)] + [Atom("q", ())]
atom_sets = st.frozensets(st.sampled_from(ATOMS), max_size=3)
SETTINGS = settings(max_examples=60, deadline=None, database=None,
                    suppress_health_check=[HealthCheck.too_slow])


@st.composite
def actions(draw, index: int) -> Action:
    name = draw(st.sampled_from(["a", "b"]))
    return Action(name, (str(index),), draw(atom_sets), draw(atom_sets), draw(atom_sets), draw(atom_sets))


@st.composite
def tasks(draw) -> Task:
    count = draw(st.integers(1, 5))
    acts = tuple(draw(actions(i)) for i in range(count))
    init = draw(st.frozensets(st.sampled_from(ATOMS), max_size=5))
    goal = Goal(draw(atom_sets), draw(st.frozensets(st.sampled_from(ATOMS), max_size=1)))
    return Task("random", "random", (), acts, init, goal)


def brute_force(task: Task, max_length: int) -> list[tuple[Action, ...]]:
    """Every loop-free, goal-first action sequence of length ≤ max_length, in (length, signatures) order."""
    found: list[tuple[Action, ...]] = []

    def extend(s: State, visited: frozenset[State], prefix: tuple[Action, ...]) -> None:
        if task.goal.satisfied(s):
            found.append(prefix)
            return
        if len(prefix) == max_length:
            return
        for a in task.actions:
            if a.applicable(s) and (t := successor(s, a)) not in visited:
                extend(t, visited | {t}, prefix + (a,))

    extend(task.init, frozenset({task.init}), ())
    return sorted(found, key=lambda p: (len(p), [a.signature for a in p]))


def replay(task: Task, plan: list[Action]) -> tuple[bool, int | None]:
    s = task.init
    for t, a in enumerate(plan):
        if not (a.pre <= s and not a.pre_neg & s):
            return False, t
        s = (s - a.delete) | a.add
    return (True, None) if task.goal.satisfied(s) else (False, len(plan))


@SETTINGS
@given(atom_sets, atom_sets, atom_sets, atom_sets, st.frozensets(st.sampled_from(ATOMS)))
def test_successor_deletes_then_adds(pre, pre_neg, add, delete, s) -> None:
    a = Action("a", (), pre, pre_neg, add, delete)
    assert a.applicable(s) == (pre <= s and not (pre_neg & s))
    if a.applicable(s):
        t = successor(s, a)
        assert t == (s - delete) | add
        assert add <= t and not (delete - add) & t


@SETTINGS
@given(tasks(), st.frozensets(st.sampled_from(ATOMS)))
def test_applicable_actions_are_exactly_the_applicable_ones_in_signature_order(task, s) -> None:
    expected = sorted((a for a in task.actions if a.pre <= s and not a.pre_neg & s),
                      key=lambda a: a.signature)
    assert list(task.applicable_actions(s)) == expected


@SETTINGS
@given(tasks(), st.data())
def test_validate_plan_matches_replay(task, data) -> None:
    plan = data.draw(st.lists(st.sampled_from(task.actions), max_size=5))
    check = validate_plan(task, plan)
    assert (check.valid, check.step) == replay(task, plan)


def skeleton_properties(task: Task, found: list) -> Iterator[str]:
    for skeleton in found:
        assert validate_plan(task, skeleton.actions).valid
        assert len(set(skeleton.states)) == len(skeleton.states), "loop"
        assert not any(task.goal.satisfied(s) for s in skeleton.states[:-1]), "goal-reaching proper prefix"
        yield str(skeleton)


@SETTINGS
@given(tasks())
def test_skeletons_equal_brute_force(task) -> None:
    found = list(skeletons(task, max_length=5))
    assert [s.actions for s in found] == brute_force(task, 5)
    names = list(skeleton_properties(task, found))
    assert len(set(names)) == len(names)
    assert [len(s) for s in found] == sorted(len(s) for s in found)


@SETTINGS
@given(tasks())
def test_unbounded_enumeration_terminates_and_is_complete(task) -> None:
    graph = StateGraph.build(task)
    found = list(skeletons(task))
    assert [s.actions for s in found] == brute_force(task, len(graph))
    assert list(skeletons(task, max_states=1)) == found
    shortest = len(found[0]) if found else None
    assert graph.shortest_plan_length == shortest_plan_length(task) == shortest


@SETTINGS
@given(tasks())
def test_goal_distances_are_exact(task) -> None:
    graph = StateGraph.build(task)
    for i, s in enumerate(graph.states):
        d = graph.goal_distance(s)
        assert d == shortest_plan_length_from(task, s)
        if d:
            nearest = min(graph.distances[j] if graph.distances[j] is not None else 99
                          for _, j in graph.edges[i])
            assert nearest == d - 1


def shortest_plan_length_from(task: Task, s: State) -> int | None:
    from dataclasses import replace

    return shortest_plan_length(replace(task, init=s))


names = st.text(alphabet="abcxyz019-_", min_size=1, max_size=6)


@SETTINGS
@given(names, st.lists(names, max_size=3))
def test_atom_text_round_trip(predicate, args) -> None:
    atom = Atom(predicate, tuple(args))
    assert Atom.parse(str(atom)) == atom
