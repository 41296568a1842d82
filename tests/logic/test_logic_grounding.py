"""Grounding: type-respecting instantiation, equality, static pruning."""

from __future__ import annotations

import pytest

from lgp.logic.grounding import Schema, ground
from lgp.logic.pddl_reader import load_task
from lgp.logic.skeletons import StateGraph, skeletons
from lgp.logic.strips import Atom, Task
from lgp.logic.type_hierarchy import TypeHierarchy

TYPES = TypeHierarchy.from_mapping({"thing": None, "movable": "thing", "cup": "movable", "robot": None})
OBJECTS = {"mug": "cup", "box": "movable", "rock": "thing", "r": "robot"}


def signatures(actions) -> list[str]:
    return [str(a) for a in actions]


def test_type_hierarchy() -> None:
    assert TYPES.is_subtype("cup", "thing") and TYPES.is_subtype("cup", "object")
    assert not TYPES.is_subtype("thing", "cup") and not TYPES.is_subtype("robot", "thing")
    assert list(TYPES.ancestors("cup")) == ["cup", "movable", "thing", "object"]


def test_parameters_range_over_subtypes() -> None:
    schema = Schema("lift", (("?r", "robot"), ("?o", "movable")), add=frozenset({Atom("up", ("?o",))}))
    assert signatures(ground([schema], OBJECTS, TYPES, frozenset())) == ["lift(r,box)", "lift(r,mug)"]
    anything = Schema("look", (("?x", "object"),))
    assert signatures(ground([anything], OBJECTS, TYPES, frozenset())) == [
        "look(box)", "look(mug)", "look(r)", "look(rock)"]


def test_equality_is_decided_statically() -> None:
    swap = Schema("swap", (("?a", "thing"), ("?b", "thing")), unequal=frozenset({("?a", "?b")}))
    same = Schema("same", (("?a", "movable"), ("?b", "thing")), equal=frozenset({("?a", "?b")}))
    fixed = Schema("fix", (("?a", "thing"),), equal=frozenset({("?a", "rock")}))
    assert len(ground([swap], OBJECTS, TYPES, frozenset())) == 3 * 2
    assert signatures(ground([same, fixed], OBJECTS, TYPES, frozenset())) == [
        "fix(rock)", "same(box,box)", "same(mug,mug)"]


def test_static_preconditions_prune_only_impossible_actions() -> None:
    init = frozenset({Atom("near", ("r", "box")), Atom("heavy", ("rock",))})
    push = Schema("push", (("?r", "robot"), ("?o", "thing")),
                  pre=frozenset({Atom("near", ("?r", "?o"))}), pre_neg=frozenset({Atom("heavy", ("?o",))}),
                  add=frozenset({Atom("moved", ("?o",))}))
    assert signatures(ground([push], OBJECTS, TYPES, init)) == ["push(r,box)"]
    unpruned = ground([push], OBJECTS, TYPES, init, prune_static=False)
    assert signatures(unpruned) == ["push(r,box)", "push(r,mug)", "push(r,rock)"]
    assert [a for a in unpruned if a.applicable(init)] == list(ground([push], OBJECTS, TYPES, init))


def test_fluent_preconditions_are_not_pruned() -> None:
    schema = Schema("flip", (("?o", "cup"),), pre=frozenset({Atom("up", ("?o",))}),
                    delete=frozenset({Atom("up", ("?o",))}))
    assert signatures(ground([schema], OBJECTS, TYPES, frozenset())) == ["flip(mug)"]


def test_schema_rejects_undeclared_variables() -> None:
    with pytest.raises(ValueError, match=r"\?z"):
        Schema("bad", (("?x", "thing"),), pre=frozenset({Atom("p", ("?z",))}))


def test_lab_grounds_to_exactly_four_actions(lab: Task) -> None:
    assert signatures(lab.actions) == ["pick(r,box,shelf)", "pick(r,box,table)", "place(r,box,shelf)",
                                       "place(r,box,table)"]
    pick = lab.action("pick(r,box,table)")
    assert pick.pre == {Atom.parse("handempty(r)"), Atom.parse("on(box,table)")}
    assert pick.add == {Atom.parse("holding(r,box)")}
    assert pick.delete == {Atom.parse("handempty(r)"), Atom.parse("on(box,table)")}
    assert pick.pre_neg == frozenset()


def test_blocks_grounding_drops_self_stacking(blocks: Task) -> None:
    assert len(blocks.actions) == 3 + 3 + 6 + 6
    assert "stack(a,a)" not in signatures(blocks.actions)
    assert blocks.action("pickup(a)").pre_neg == {Atom("hand-full", ())}


def test_reach_static_pruning_and_constants(reach: Task) -> None:
    # drive(r,home,home) fails (not (= ?from ?to)); drive(r,kitchen,lab) the static (not (closed lab));
    # return(r,lab) the static (road lab home). home is a domain constant.
    assert signatures(reach.actions) == ["drive(r,home,kitchen)", "drive(r,kitchen,home)",
                                         "drive(r,lab,kitchen)", "return(r,home)", "return(r,kitchen)"]
    assert reach.object_types["home"] == "location"


@pytest.mark.parametrize("model", ["reach", "blocks"])
def test_pruning_changes_neither_the_state_graph_nor_the_skeletons(model: str, model_paths, request) -> None:
    task = request.getfixturevalue(model)
    everything = load_task(*model_paths[model], prune_static=False)
    if model == "reach":
        assert signatures(everything.actions) == [
            "drive(r,home,kitchen)", "drive(r,home,lab)", "drive(r,kitchen,home)", "drive(r,kitchen,lab)",
            "drive(r,lab,home)", "drive(r,lab,kitchen)", "return(r,home)", "return(r,kitchen)",
            "return(r,lab)"]
    assert set(task.actions) <= set(everything.actions)
    assert set(StateGraph.build(everything).states) == set(StateGraph.build(task).states)
    assert [str(s) for s in skeletons(everything)] == [str(s) for s in skeletons(task)]

