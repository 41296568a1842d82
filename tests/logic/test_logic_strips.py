"""The STRIPS model on hand-computed examples."""

from __future__ import annotations

import pytest

from lgp.logic.strips import Action, Atom, Goal, PlanCheck, Task, states_along, successor, validate_plan


def atoms(*texts: str) -> frozenset[Atom]:
    return frozenset(Atom.parse(t) for t in texts)


PICK = Action("pick", ("r", "box", "table"), pre=atoms("handempty(r)", "on(box,table)"),
              add=atoms("holding(r,box)"), delete=atoms("handempty(r)", "on(box,table)"))
PLACE = Action("place", ("r", "box", "shelf"), pre=atoms("holding(r,box)"),
               add=atoms("on(box,shelf)", "handempty(r)"), delete=atoms("holding(r,box)"))
S0 = atoms("handempty(r)", "on(box,table)", "light(on)")


def test_atom_text_round_trip() -> None:
    atom = Atom("on", ("box", "table"))
    assert str(atom) == "on(box,table)"
    assert Atom.parse("on(box,table)") == atom
    assert Atom.parse(" on( box , table ) ") == atom
    assert Atom.parse("hand-full()") == Atom("hand-full", ()) == Atom.parse("hand-full")
    assert str(Atom("hand-full", ())) == "hand-full()"


@pytest.mark.parametrize("bad", ["", "on(box,", "on(box,,table)", "on box", "(x)", "on(a b)"])
def test_atom_parse_rejects_malformed(bad: str) -> None:
    with pytest.raises(ValueError):
        Atom.parse(bad)


def test_atoms_are_ordered_by_predicate_then_args() -> None:
    assert sorted(atoms("on(b,a)", "clear(z)", "on(a,c)")) == [Atom("clear", ("z",)), Atom("on", ("a", "c")),
                                                                 Atom("on", ("b", "a"))]


def test_action_text_and_signature() -> None:
    assert str(PICK) == "pick(r,box,table)"
    assert PICK.signature == ("pick", "r", "box", "table")


def test_successor_hand_computed() -> None:
    s1 = successor(S0, PICK)
    assert s1 == atoms("holding(r,box)", "light(on)")
    assert successor(s1, PLACE) == atoms("on(box,shelf)", "handempty(r)", "light(on)")


def test_successor_deletes_then_adds() -> None:
    toggle = Action("touch", (), pre=atoms("p()"), add=atoms("p()", "q()"), delete=atoms("p()", "r()"))
    assert successor(atoms("p()", "r()", "z()"), toggle) == atoms("p()", "q()", "z()")


def test_successor_rejects_inapplicable_action() -> None:
    with pytest.raises(ValueError, match=r"place\(r,box,shelf\) is not applicable: missing holding\(r,box\)"):
        successor(S0, PLACE)


def test_negative_preconditions() -> None:
    grab = Action("grab", ("a",), pre=atoms("clear(a)"), pre_neg=atoms("hand-full()"),
                  add=atoms("hand-full()"))
    assert grab.applicable(atoms("clear(a)"))
    assert not grab.applicable(atoms("clear(a)", "hand-full()"))
    assert not grab.applicable(atoms())
    assert grab.violations(atoms("hand-full()")) == "missing clear(a); must be false: hand-full()"


def test_states_along() -> None:
    states = states_along(S0, [PICK, PLACE])
    assert states == (S0, atoms("holding(r,box)", "light(on)"),
                      atoms("on(box,shelf)", "handempty(r)", "light(on)"))
    assert states_along(S0, []) == (S0,)
    with pytest.raises(ValueError):
        states_along(S0, [PLACE])


def test_goal_with_negative_literals() -> None:
    goal = Goal(pos=atoms("on(box,shelf)"), neg=atoms("holding(r,box)"))
    assert goal.satisfied(atoms("on(box,shelf)"))
    assert not goal.satisfied(atoms("on(box,shelf)", "holding(r,box)"))
    assert goal.violations(atoms("holding(r,box)")) == "missing on(box,shelf); must be false: holding(r,box)"
    assert Goal().satisfied(frozenset())


def _task() -> Task:
    return Task("t", "lab", (("box", "movable"), ("r", "robot")), (PLACE, PICK), S0,
                Goal(atoms("on(box,shelf)")))


def test_task_lookup_and_applicable_actions() -> None:
    task = _task()
    assert task.action(("pick", "r", "box", "table")) is PICK
    assert task.action("place(r,box,shelf)") is PLACE
    assert task.applicable_actions(S0) == (PICK,)
    assert task.applicable_actions(atoms("holding(r,box)", "handempty(r)", "on(box,table)")) == (PICK, PLACE)
    assert task.object_types["box"] == "movable"
    with pytest.raises(KeyError,
                       match=r"no action pick\(r,box,shelf\).*close matches: .*pick\(r,box,table\)"):
        task.action(("pick", "r", "box", "shelf"))


def test_validate_plan_reports_first_failure() -> None:
    task = _task()
    assert validate_plan(task, [PICK, PLACE]) == PlanCheck(True, None, "plan is valid")
    assert validate_plan(task, [PLACE]) == PlanCheck(
        False, 0, "step 0: place(r,box,shelf) is not applicable: missing holding(r,box)")
    assert validate_plan(task, [PICK]) == PlanCheck(False, 1, "goal not reached: missing on(box,shelf)")
    assert validate_plan(task, [PICK, PLACE, PLACE]).step == 2
    stranger = Action("pick", ("r", "box", "table"), pre=atoms(), add=atoms("on(box,shelf)"))
    assert "is not an action of task t" in validate_plan(task, [stranger]).reason
