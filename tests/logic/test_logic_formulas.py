"""or / imply / exists / forall compiled to STRIPS, and :action-costs: the exact ground actions,
goals and skeletons of tiny tasks, the requirement each construct needs, the size caps."""

from __future__ import annotations

from pathlib import Path

import pytest

from lgp.errors import InputError, LgpError, OptionError
from lgp.logic.conditions import (
    MAX_DISJUNCTS,
    AllOf,
    AnyOf,
    Literal,
    Quantified,
    TooLarge,
    compile_condition,
)
from lgp.logic.pddl_reader import load_task
from lgp.logic.skeletons import Skeleton, skeletons
from lgp.logic.strips import Atom, Condition, Goal, Task, validate_plan

DATA = Path(__file__).resolve().parent / "data"
REPO = Path(__file__).resolve().parents[2]


def atoms(*texts: str) -> frozenset[Atom]:
    return frozenset(Atom.parse(t) for t in texts)


def cond(pos: tuple[str, ...] = (), neg: tuple[str, ...] = ()) -> Condition:
    return Condition(atoms(*pos), atoms(*neg))


DOORS_DOMAIN = """(define (domain doors)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions
                 :existential-preconditions)
  (:types room key)
  (:predicates (at ?r - room) (link ?a ?b - room) (open ?a ?b - room) (fits ?k - key ?r - room)
               (has ?k - key))
  (:action go
    :parameters (?a ?b - room)
    :precondition (and (at ?a) (link ?a ?b)
                       (or (open ?a ?b) (exists (?k - key) (and (has ?k) (fits ?k ?b)))))
    :effect (and (at ?b) (not (at ?a))))
  (:action take
    :parameters (?k - key)
    :precondition (not (has ?k))
    :effect (has ?k)))
"""

DOORS_PROBLEM = """(define (problem vault)
  (:domain doors)
  (:objects hall lab vault - room k1 k2 - key)
  (:init (at hall) (link hall lab) (link lab hall) (link lab vault) (link vault lab) (open hall lab)
         (fits k1 vault) (fits k2 vault))
  (:goal (or (at vault) (and (has k1) (has k2)))))
"""


def write(tmp_path: Path, domain: str, problem: str) -> tuple[Path, Path]:
    d, p = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    d.write_text(domain)
    p.write_text(problem)
    return d, p


@pytest.fixture()
def doors(tmp_path: Path) -> Task:
    return load_task(*write(tmp_path, DOORS_DOMAIN, DOORS_PROBLEM))


def test_disjunctive_precondition_is_one_action_with_alternatives(doors: Task) -> None:
    """go(a,b): the static link and open atoms and the existential over keys are decided per
    ground action: open(hall,lab) makes go(hall,lab) plain; go(lab,vault) needs either key; no
    key fits the hall or the lab and no door is open towards them: go(lab,hall), go(vault,lab)
    are never applicable and are not grounded."""
    got = {str(a): (a.pre, a.pre_neg, a.alternatives) for a in doors.actions}
    assert got == {
        "go(hall,lab)": (atoms("at(hall)", "link(hall,lab)"), frozenset(), ()),
        "go(lab,vault)": (atoms("at(lab)", "link(lab,vault)"), frozenset(),
                          (cond(("has(k1)",)), cond(("has(k2)",)))),
        "take(k1)": (frozenset(), atoms("has(k1)"), ()),
        "take(k2)": (frozenset(), atoms("has(k2)"), ()),
    }


def test_disjunctive_goal_has_alternatives_in_the_order_written(doors: Task) -> None:
    assert doors.goal == Goal(alternatives=(cond(("at(vault)",)), cond(("has(k1)", "has(k2)"))))
    assert doors.goal.disjuncts == (cond(("at(vault)",)), cond(("has(k1)", "has(k2)")))
    assert str(doors.goal) == "at(vault) | (has(k1) & has(k2))"


def test_skeletons_of_a_disjunctive_task_and_the_disjunct_each_meets(doors: Task) -> None:
    found = [(str(s), s.goal_met(doors.goal).pddl()) for s in skeletons(doors, 3)]  # type: ignore[union-attr]
    both, vault = "(and (has k1) (has k2))", "(at vault)"
    assert found == [
        ("take(k1) ; take(k2)", both),
        ("take(k2) ; take(k1)", both),
        ("go(hall,lab) ; take(k1) ; go(lab,vault)", vault),
        ("go(hall,lab) ; take(k1) ; take(k2)", both),
        ("go(hall,lab) ; take(k2) ; go(lab,vault)", vault),
        ("go(hall,lab) ; take(k2) ; take(k1)", both),
        ("take(k1) ; go(hall,lab) ; go(lab,vault)", vault),
        ("take(k1) ; go(hall,lab) ; take(k2)", both),
        ("take(k2) ; go(hall,lab) ; go(lab,vault)", vault),
        ("take(k2) ; go(hall,lab) ; take(k1)", both),
    ]


def test_action_lookup_and_plan_validation_with_alternatives(doors: Task) -> None:
    """A skeleton names go(lab,vault) once, whichever key opens the door."""
    plan = Skeleton.of(doors, ["go(hall,lab)", "take(k2)", "go(lab,vault)"])
    assert plan.states[-1] == (doors.init - atoms("at(hall)")) | atoms("at(vault)", "has(k2)")
    go = doors.action("go(lab,vault)")
    assert doors.action(("go", "lab", "vault")) is go
    check = validate_plan(doors, [doors.action("go(hall,lab)"), go])
    assert (check.valid, check.step) == (False, 1)
    assert check.reason == ("step 1: go(lab,vault) is not applicable: none of 2 alternatives holds: "
                            "(has(k1)) | (has(k2))")
    with pytest.raises(LgpError, match="goal not reached: none of 2 alternatives holds"):
        Skeleton.of(doors, ["take(k1)"])


def test_goal_violations_and_met() -> None:
    goal = Goal(atoms("clear(a)"), alternatives=(cond(("on(a,b)",)), cond(neg=("on(a,c)",))))
    state = atoms("clear(a)", "on(a,c)")
    assert not goal.satisfied(state)
    assert goal.met(state) is None
    assert goal.violations(state) == "none of 2 alternatives holds: (on(a,b)) | (not on(a,c))"
    assert goal.met(atoms("clear(a)")) == cond(("clear(a)",), ("on(a,c)",))
    assert goal.met(atoms("clear(a)", "on(a,b)")) == cond(("clear(a)", "on(a,b)"))  # the first that holds
    assert goal.atoms() == atoms("clear(a)", "on(a,b)", "on(a,c)")


LAB = REPO / "models" / "tiny" / "lab" / "domain.pddl"
LAB_REQUIREMENTS = "(:requirements :strips :typing)"
LAB_ALL = ("(:requirements :strips :typing :negative-preconditions :disjunctive-preconditions :equality "
           ":quantified-preconditions)")


def lab_goal(tmp_path: Path, goal: str, requirements: str = LAB_ALL, objects: str = "table shelf") -> Task:
    domain = LAB.read_text().replace(LAB_REQUIREMENTS, requirements)
    problem = f"""(define (problem p) (:domain lab)
  (:objects r - robot box - movable {objects} - surface)
  (:init (handempty r) (on box table))
  (:goal {goal}))
"""
    return load_task(*write(tmp_path, domain, problem))


NNF = [
    ("(not (and (on box table) (handempty r)))", [cond(neg=("on(box,table)",)), cond(neg=("handempty(r)",))]),
    ("(imply (on box table) (handempty r))", [cond(neg=("on(box,table)",)), cond(("handempty(r)",))]),
    ("(not (imply (on box table) (handempty r)))", [cond(("on(box,table)",), ("handempty(r)",))]),
    ("(not (exists (?s - surface) (on box ?s)))", [cond(neg=("on(box,shelf)", "on(box,table)"))]),
    ("(not (forall (?s - surface) (on box ?s)))",
     [cond(neg=("on(box,shelf)",)), cond(neg=("on(box,table)",))]),
    ("(and (or (on box table) (on box shelf)) (not (on box table)))",
     [cond(("on(box,shelf)",), ("on(box,table)",))]),
    ("(exists (?s - surface) (and (on box ?s) (not (= ?s table))))", [cond(("on(box,shelf)",))]),
    ("(or (on box shelf) (on box shelf) (and (on box shelf) (handempty r)))", [cond(("on(box,shelf)",))]),
    ("(forall (?s - surface) (or (= ?s table) (not (on box ?s))))", [cond(neg=("on(box,shelf)",))]),
    ("(exists (?s - surface) (forall (?s - surface) (on box ?s)))",
     [cond(("on(box,shelf)", "on(box,table)"))]),
]


@pytest.mark.parametrize(("goal", "disjuncts"), NNF)
def test_goal_compiles_to_its_dnf(goal: str, disjuncts: list[Condition], tmp_path: Path) -> None:
    """Negation pushed inward, imply as ¬a ∨ b, quantifiers expanded over the surfaces (shelf,
    table: sorted), equalities decided, repeated and contradictory disjuncts dropped."""
    assert lab_goal(tmp_path, goal).goal.disjuncts == tuple(disjuncts)


def test_quantified_variables_shadow_and_range_over_their_type() -> None:
    """∃x p(x) ∧ ∀x q(x): the inner x is its own; over no object ∀ is true and ∃ false."""
    members = {"t": ["a", "b"], "none": []}.__getitem__
    p, q = (Literal(Atom(name, ("?x",))) for name in ("p", "q"))
    f = Quantified(False, (("?x", "t"),), AllOf((p, Quantified(True, (("?x", "t"),), q))))
    assert compile_condition(f, {}, members, "f") == [cond(("p(a)", "q(a)", "q(b)")),
                                                      cond(("p(b)", "q(a)", "q(b)"))]
    assert compile_condition(Quantified(True, (("?x", "none"),), p), {}, members, "f") == [Condition()]
    assert compile_condition(Quantified(False, (("?x", "none"),), p), {}, members, "f") == []


def test_goal_false_in_every_state_is_refused(tmp_path: Path) -> None:
    with pytest.raises(InputError, match=r"problem\.pddl:4: the goal is false in every state"):
        lab_goal(tmp_path, "(exists (?s - surface) (and (on box ?s) (not (= ?s table))))", objects="table")
    with pytest.raises(InputError, match=r"problem\.pddl:4: the goal is false in every state"):
        lab_goal(tmp_path, "(or)")
    assert lab_goal(tmp_path, "(and)").goal == Goal()


def test_problem_may_declare_the_goal_requirements(tmp_path: Path) -> None:
    """The seed-lab domain declares none of them; its tray problem does (tests/logic/data)."""
    folder = DATA / "seed_lab_tray"
    task = load_task(REPO / "models" / "seed_lab" / "domain.pddl", folder / "problem.pddl")
    either = (cond(("on(box,shelf)",)), cond(("on(box,tray)",)))
    assert task.goal == Goal(atoms("handempty(r)"), alternatives=either)
    assert [str(s) for s in skeletons(task, 2)] == ["pick(r,box,table) ; place(r,box,shelf)",
                                                     "pick(r,box,table) ; place(r,box,tray)"]


MISSING = [
    ("(or (on box shelf) (on box table))", ":strips :typing :negative-preconditions", 4,
     "'(or ...)' in the goal needs requirement :disjunctive-preconditions in (:requirements ...)"),
    ("(imply (on box shelf) (handempty r))", ":strips :typing :negative-preconditions", 4,
     "'(imply ...)' in the goal needs requirement :disjunctive-preconditions in (:requirements ...)"),
    ("(not (and (on box shelf) (handempty r)))", ":strips :typing :negative-preconditions", 4,
     "'(not ...)' of a compound formula in the goal needs requirement :disjunctive-preconditions"),
    ("(exists (?s - surface) (on box ?s))", ":strips :typing :universal-preconditions", 4,
     "'(exists ...)' in the goal needs requirement :existential-preconditions in (:requirements ...)"),
    ("(forall (?s - surface) (on box ?s))", ":strips :typing :existential-preconditions", 4,
     "'(forall ...)' in the goal needs requirement :universal-preconditions in (:requirements ...)"),
    ("(exists (?s - surface) (not (= ?s table)))", ":strips :typing :quantified-preconditions", 4,
     "'(= ...)' in the goal needs requirement :equality in (:requirements ...)"),
    ("(not (on box table))", ":strips :typing", 4, "negative goal needs requirement :negative-preconditions"),
]


@pytest.mark.parametrize(("goal", "requirements", "line", "message"), MISSING)
def test_goal_construct_needs_its_requirement(goal: str, requirements: str, line: int, message: str,
                                              tmp_path: Path) -> None:
    with pytest.raises(InputError) as caught:
        lab_goal(tmp_path, goal, f"(:requirements {requirements})")
    assert str(caught.value).startswith(f"{tmp_path / 'problem.pddl'}:{line}: {message}")


def test_goal_constructs_allowed_by_their_requirements(tmp_path: Path) -> None:
    """:quantified-preconditions allows both quantifiers; (not atom) is allowed by
    :disjunctive-preconditions too (PDDL's (not <GD>))."""
    goal = "(and (exists (?s - surface) (on box ?s)) (forall (?x - robot) (handempty ?x)))"
    task = lab_goal(tmp_path, goal, "(:requirements :strips :typing :quantified-preconditions)")
    assert task.goal.disjuncts == (cond(("handempty(r)", "on(box,shelf)")),
                                   cond(("handempty(r)", "on(box,table)")))
    task = lab_goal(tmp_path, "(not (on box table))",
                    "(:requirements :strips :typing :disjunctive-preconditions)")
    assert task.goal == Goal(neg=atoms("on(box,table)"))


PRECONDITIONS = [
    ("(or (holding ?r ?o) (handempty ?r))", ":strips :typing", 17,
     "'(or ...)' needs requirement :disjunctive-preconditions in (:requirements ...)"),
    ("(exists (?x - robot) (handempty ?x))", ":strips :typing", 17,
     "'(exists ...)' needs requirement :existential-preconditions in (:requirements ...)"),
    ("(forall (?x - surface) (not (on ?o ?x)))", ":strips :typing :existential-preconditions", 17,
     "'(forall ...)' needs requirement :universal-preconditions in (:requirements ...)"),
    ("(not (and (handempty ?r) (on ?o ?s)))", ":strips :typing :negative-preconditions", 17,
     ("'(not ...)' of a compound formula in the precondition of action place needs requirement "
      ":disjunctive-preconditions")),
    ("(and (holding ?r ?o) (not (on ?o ?s)))", ":strips :typing :equality", 17,
     "negative precondition in action place needs requirement :negative-preconditions"),
    ("(exists (?x - robot) (holding ?z ?o))", ":strips :typing :existential-preconditions", 17,
     "undeclared variable ?z in action place"),
]


@pytest.mark.parametrize(("pre", "requirements", "line", "message"), PRECONDITIONS)
def test_precondition_construct_needs_its_requirement(pre: str, requirements: str, line: int, message: str,
                                                      tmp_path: Path) -> None:
    domain = LAB.read_text().replace(LAB_REQUIREMENTS, f"(:requirements {requirements})")
    domain = domain.replace(":precondition (holding ?r ?o)", f":precondition {pre}")
    problem = REPO / "models" / "tiny" / "lab" / "problem.pddl"
    d = tmp_path / "domain.pddl"
    d.write_text(domain)
    with pytest.raises(InputError) as caught:
        load_task(d, problem)
    assert str(caught.value).startswith(f"{d}:{line}: {message}")


def test_quantified_precondition_compiles_per_ground_action(tmp_path: Path) -> None:
    """place(r,o,s) only where nothing else stands: ∀x (x = s ∨ ¬on(o, x)) over the surfaces."""
    domain = LAB.read_text().replace(LAB_REQUIREMENTS, LAB_ALL).replace(
        ":precondition (holding ?r ?o)",
        ":precondition (and (holding ?r ?o) (forall (?x - surface) (or (= ?x ?s) (not (on ?o ?x)))))")
    problem = (REPO / "models" / "tiny" / "lab" / "problem.pddl").read_text()
    task = load_task(*write(tmp_path, domain, problem))
    place = task.action("place(r,box,shelf)")
    assert (place.pre, place.pre_neg) == (atoms("holding(r,box)"), atoms("on(box,table)"))
    assert place.alternatives == ()


BIG_OBJECTS = " ".join(f"s{i}" for i in range(14))


def test_goal_past_the_disjunct_cap_is_refused(tmp_path: Path) -> None:
    """⋀ over 15 surfaces of (on(box,s) ∨ holding(r,box)): 2^15 disjuncts."""
    with pytest.raises(InputError) as caught:
        lab_goal(tmp_path, "(forall (?s - surface) (or (on box ?s) (holding r box)))",
                 objects=f"table {BIG_OBJECTS}")
    assert str(caught.value).endswith(f"the goal has more than {MAX_DISJUNCTS} disjuncts in disjunctive "
                                      "normal form")
    assert caught.value.line == 4


def test_precondition_past_the_caps_is_refused(tmp_path: Path) -> None:
    domain = LAB.read_text().replace(LAB_REQUIREMENTS, LAB_ALL).replace(
        ":precondition (holding ?r ?o)",
        ":precondition (forall (?x - surface) (or (on ?o ?x) (holding ?r ?o)))")
    problem = f"""(define (problem p) (:domain lab)
  (:objects r - robot box - movable table {BIG_OBJECTS} - surface)
  (:init (handempty r) (on box table))
  (:goal (on box s1)))
"""
    with pytest.raises(InputError, match=r"problem\.pddl:2: the precondition of place\(r,box,s0\) has more "
                                         f"than {MAX_DISJUNCTS} disjuncts"):
        load_task(*write(tmp_path, domain, problem))
    many = " ".join(f"s{i}" for i in range(70))
    expanded = domain.replace("(forall (?x - surface) (or (on ?o ?x) (holding ?r ?o)))",
                              "(forall (?x ?y ?z - surface) (or (on ?o ?x) (on ?o ?y) (on ?o ?z)))")
    with pytest.raises(InputError, match="has more than 100000 literals once its quantifiers are expanded"):
        load_task(*write(tmp_path, expanded, problem.replace(BIG_OBJECTS, many)))


def test_task_past_the_ground_action_cap_counting_alternatives_is_refused(tmp_path: Path) -> None:
    """200 place actions, each with 200 alternatives (∃ a surface the box is on): 40000 > 20000."""
    pre = ":precondition (and (holding ?r ?o) (exists (?x - surface) (on ?o ?x)))"
    domain = LAB.read_text().replace(LAB_REQUIREMENTS, LAB_ALL).replace(":precondition (holding ?r ?o)", pre)
    surfaces = " ".join(f"s{i}" for i in range(199))
    problem = f"""(define (problem p) (:domain lab)
  (:objects r - robot box - movable table {surfaces} - surface)
  (:init (handempty r) (on box table))
  (:goal (on box s1)))
"""
    with pytest.raises(InputError) as caught:
        load_task(*write(tmp_path, domain, problem))
    assert str(caught.value).endswith("problem.pddl:2: the task compiles to 40200 ground actions counting "
                                      "each disjunct of a precondition (place(r,box,s0): 200); lgp grounds "
                                      "at most 20000")


def test_compile_condition_raises_too_large_naming_it() -> None:
    members = {"t": [f"o{i}" for i in range(14)]}.__getitem__
    f = Quantified(True, (("?x", "t"),), AnyOf((Literal(Atom("p", ("?x",))), Literal(Atom("q", ("?x",))))))
    with pytest.raises(TooLarge, match="^the thing has more than"):
        compile_condition(f, {}, members, "the thing")


COSTS_DOMAIN = """(define (domain lab)
  (:requirements :strips :typing :action-costs)
  (:types robot movable surface)
  (:predicates (handempty ?r - robot) (holding ?r - robot ?o - movable) (on ?o - movable ?s - surface))
  (:functions (total-cost) - number)
  (:action pick
    :parameters (?r - robot ?o - movable ?s - surface)
    :precondition (and (handempty ?r) (on ?o ?s))
    :effect (and (holding ?r ?o) (not (handempty ?r)) (not (on ?o ?s)) (increase (total-cost) 2)))
  (:action place
    :parameters (?r - robot ?o - movable ?s - surface)
    :precondition (holding ?r ?o)
    :effect (and (on ?o ?s) (handempty ?r) (not (holding ?r ?o)) (increase (total-cost) 0.5)
                 (increase (total-cost) 1))))
"""
COSTS_PROBLEM = """(define (problem p) (:domain lab)
  (:objects r - robot box - movable table shelf - surface)
  (:init (handempty r) (on box table) (= (total-cost) 0))
  (:goal (on box shelf))
  (:metric minimize (total-cost)))
"""


def test_action_costs(tmp_path: Path) -> None:
    task = load_task(*write(tmp_path, COSTS_DOMAIN, COSTS_PROBLEM))
    assert {str(a): a.cost for a in task.actions} == {
        "pick(r,box,shelf)": 2.0, "pick(r,box,table)": 2.0,
        "place(r,box,shelf)": 1.5, "place(r,box,table)": 1.5}
    assert task.init == atoms("handempty(r)", "on(box,table)")  # (= (total-cost) 0) is no fluent
    (plan,) = skeletons(task, 2)
    assert plan.action_cost == 3.5


def test_actions_cost_nothing_without_action_costs(lab: Task) -> None:
    assert {a.cost for a in lab.actions} == {0.0}


COST_ERRORS = [
    ("domain", ":action-costs)", ")", 5,
     "'(:functions ...)' needs requirement :action-costs in (:requirements ...)"),
    ("domain", "(:functions (total-cost) - number)", "", 9,
     "'(increase ...)' in the effect of action pick: (total-cost) is not declared"),
    ("domain", "(increase (total-cost) 2)", "(increase (total-cost) (total-cost))", 9,
     ("'(increase (total-cost) (total-cost))' in the effect of action pick is not supported (lgp reads "
      "only (increase (total-cost) N) with a constant N ≥ 0)")),
    ("domain", "(:functions (total-cost) - number)",
     "(:functions (total-cost) (fuel ?r - robot) - number)", 5,
     "'(:functions ...)' needs requirement :numeric-fluents, which is not supported"),
    ("problem", "(:metric minimize (total-cost))", "(:metric maximize (total-cost))", 5,
     "(:metric maximize (total-cost)) is not supported (lgp supports only (:metric minimize (total-cost)))"),
]


@pytest.mark.parametrize(("which", "old", "new", "line", "message"), COST_ERRORS)
def test_action_cost_errors(which: str, old: str, new: str, line: int, message: str, tmp_path: Path) -> None:
    texts = {"domain": COSTS_DOMAIN, "problem": COSTS_PROBLEM}
    assert old in texts[which]
    texts[which] = texts[which].replace(old, new, 1)
    paths = write(tmp_path, texts["domain"], texts["problem"])
    with pytest.raises(InputError) as caught:
        load_task(*paths)
    bad = paths[0] if which == "domain" else paths[1]
    assert str(caught.value).startswith(f"{bad}:{line}: {message}")


def test_increase_needs_action_costs(tmp_path: Path) -> None:
    domain = COSTS_DOMAIN.replace(" :action-costs)", ")").replace("(:functions (total-cost) - number)", "")
    d, _ = write(tmp_path, domain, COSTS_PROBLEM)
    with pytest.raises(InputError) as caught:
        load_task(d, tmp_path / "problem.pddl")
    assert str(caught.value) == (f"{d}:9: '(increase ...)' in the effect of action pick needs requirement "
                                 ":action-costs in (:requirements ...)")


def test_metric_needs_action_costs(tmp_path: Path, model_paths) -> None:  # type: ignore[no-untyped-def]
    domain, problem = model_paths["lab"]
    p = tmp_path / "problem.pddl"
    p.write_text(problem.read_text().replace("(:goal (on box shelf)))",
                                             "(:goal (on box shelf)) (:metric minimize (total-cost)))"))
    message = r"problem\.pddl:11: \(:metric \.\.\.\) needs requirement :action-costs"
    with pytest.raises(InputError, match=message):
        load_task(domain, p)


def test_action_cost_weight_is_checked() -> None:
    from lgp.search.options import SolveOptions

    assert SolveOptions().action_cost_weight == 1.0
    assert SolveOptions(action_cost_weight=0).action_cost_weight == 0
    for bad in (-1.0, float("nan"), float("inf"), "1", True, None):
        with pytest.raises(OptionError, match="action_cost_weight"):
            SolveOptions(action_cost_weight=bad)  # type: ignore[arg-type]


def test_gantry_dual_or_goal_matches_its_old_hand_compilation() -> None:
    """Every skeleton (≤ 4 actions) of the (or ...) goal, with accept-red/green appended, is a
    plan of the hand-compiled domain (tests/logic/data/gantry_dual_compiled), and every
    hand-compiled skeleton (≤ 5) without its accept step is a plan of the (or ...) goal."""
    new = load_task(REPO / "models" / "domains" / "gantry" / "domain.pddl",
                    REPO / "models" / "gantry_dual" / "problem.pddl")
    compiled = DATA / "gantry_dual_compiled"
    old = load_task(compiled / "domain.pddl", compiled / "problem.pddl")
    accept = {"(on b red)": "accept-red(b)", "(on b green)": "accept-green(b)"}
    ours = list(skeletons(new, 4))
    assert len(ours) == 6
    for s in ours:
        met = s.goal_met(new.goal)
        assert met is not None
        Skeleton.of(old, [str(a) for a in s.actions] + [accept[met.pddl()]])
    theirs = list(skeletons(old, 5))
    assert len(theirs) >= len(ours)
    for s in theirs:
        assert s.actions[-1].name.startswith("accept-")
        assert validate_plan(new, [new.action(a.signature) for a in s.actions[:-1]]).valid
