"""Reading PDDL: the tiny models load exactly; every kind of bad input is a one-line InputError."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from lgp.errors import InputError
from lgp.logic.pddl_reader import load_task, load_task_and_domain
from lgp.logic.strips import Atom, Goal, Task

SUPPORTED = ("(lgp supports :strips, :typing, :equality, :action-costs and :negative-, :disjunctive-, "
             ":existential-, :universal-, :quantified-preconditions)")


def atoms(*texts: str) -> frozenset[Atom]:
    return frozenset(Atom.parse(t) for t in texts)


def test_lab_task(lab: Task) -> None:
    assert (lab.name, lab.domain_name) == ("box-to-shelf", "lab")
    assert lab.objects == (("box", "movable"), ("r", "robot"), ("shelf", "surface"), ("table", "surface"))
    assert lab.init == atoms("handempty(r)", "on(box,table)")
    assert lab.goal == Goal(atoms("on(box,shelf)"))
    assert lab.objects_of("surface") == ("shelf", "table")
    assert lab.objects_of("object") == ("box", "r", "shelf", "table")


def test_lab_vocabulary_and_schemas(model_paths) -> None:
    task, vocabulary, schemas = load_task_and_domain(*model_paths["lab"])
    assert task.domain_name == vocabulary.name == "lab"
    assert vocabulary.predicates == {"handempty": ("robot",), "holding": ("robot", "movable"),
                                     "on": ("movable", "surface")}
    assert vocabulary.requirements == {"strips", "typing"}
    assert [(s.name, s.params) for s in schemas] == [
        ("pick", (("?r", "robot"), ("?o", "movable"), ("?s", "surface"))),
        ("place", (("?r", "robot"), ("?o", "movable"), ("?s", "surface")))]
    assert schemas[1].pre == atoms("holding(?r,?o)")
    assert schemas[1].add == atoms("on(?o,?s)", "handempty(?r)")


def test_blocks_task(blocks: Task) -> None:
    assert (blocks.name, blocks.domain_name) == ("sussman", "blocks")
    assert blocks.init == atoms("on(c,a)", "ontable(a)", "ontable(b)", "clear(c)", "clear(b)")
    assert blocks.goal == Goal(atoms("on(a,b)", "on(b,c)"))
    stack = blocks.action(("stack", "a", "b"))
    assert stack.pre == atoms("holding(a)", "clear(b)")
    assert stack.add == atoms("on(a,b)", "clear(a)")
    assert stack.delete == atoms("holding(a)", "clear(b)", "hand-full()")


def test_names_are_case_insensitive(tmp_path: Path, model_paths) -> None:
    domain, problem = (p.read_text() for p in model_paths["lab"])
    d, p = tmp_path / "d.pddl", tmp_path / "p.pddl"
    d.write_text(domain.replace("(on ?o ?s)", "(ON ?o ?S)").replace("(domain lab)", "(domain LAB)"))
    p.write_text(problem.replace("(on box shelf)", "(On BOX shelf)"))
    task = load_task(d, p)
    assert task.goal == Goal(atoms("on(box,shelf)"))
    assert task.domain_name == "lab"


BROKEN = [
    ("syntax_error_domain.pddl", None, 7, "syntax error: unexpected ':action', expected a predicate name"),
    (None, "undefined_object_problem.pddl", 10, "undefined object shelf2 in the goal"),
    (None, "unknown_predicate_problem.pddl", 9,
     "unknown predicate onn in the initial state (declared: handempty, holding, on)"),
    ("unsupported_requirement_domain.pddl", None, 3,
     f"requirement :conditional-effects is not supported {SUPPORTED}"),
    (None, "wrong_domain_problem.pddl", 3,
     "problem is for domain kitchen, but the domain file defines domain lab"),
]


@pytest.mark.parametrize(("domain", "problem", "line", "message"), BROKEN)
def test_broken_files(domain, problem, line, message, data_dir: Path, model_paths) -> None:
    lab_domain, lab_problem = model_paths["lab"]
    domain_path = data_dir / domain if domain else lab_domain
    problem_path = data_dir / problem if problem else lab_problem
    bad = domain_path if domain else problem_path
    with pytest.raises(InputError) as caught:
        load_task(domain_path, problem_path)
    assert str(caught.value) == f"{bad}:{line}: {message}"
    assert (caught.value.path, caught.value.line, caught.value.reason) == (str(bad), line, message)


# (file to edit, text to replace, replacement, expected line, expected message start)
MUTATIONS = [
    ("domain", "(:action place", "(:action", 16,
     "syntax error: unexpected ':parameters', expected an action name"),
    ("domain", ":precondition (holding ?r ?o)", ":precondition (holding ?r ?o", 18,
     "syntax error: unexpected ':effect', expected a name, ')', '-' or '?'"),
    ("domain", ":strips :typing", ":strips :typing :foo", 3, "unknown requirement :foo"),
    ("domain", ":precondition (holding ?r ?o)", ":precondition (or (holding ?r ?o) (handempty ?r))", 17,
     "'(or ...)' needs requirement :disjunctive-preconditions in (:requirements ...)"),
    ("domain", ":precondition (holding ?r ?o)", ":precondition (holding ?r ?z)", 17,
     "undeclared variable ?z in action place"),
    ("domain", ":precondition (holding ?r ?o)", ":precondition (holding ?r)", 17,
     "predicate holding takes 2 arguments (robot, movable), got 1 in action place: (holding ?r)"),
    ("domain", ":precondition (holding ?r ?o)", ":precondition (grasping ?r ?o)", 17,
     "unknown predicate grasping in action place"),
    ("domain", "(handempty ?r) (not (holding ?r ?o))",
     "(not (holding ?r ?o)) (forall (?x - robot) (handempty ?x))", 18,
     "'(forall ...)' in the effect of action place is not supported (needs :conditional-effects"),
    ("domain", ":precondition (holding ?r ?o)", ":precondition (and (holding ?r ?o) (not (on ?o ?s)))", 17,
     "negative precondition in action place needs requirement :negative-preconditions"),
    ("domain", ":precondition (holding ?r ?o)\n", "", 15, "action place has no :precondition"),
    ("problem", "(on box shelf)", "(on box)", 11, "predicate on takes 2 arguments (movable, surface), got 1"),
    ("problem", "(on box shelf)", "(on r shelf)", 11,
     "object r has type robot, but argument 1 of on must be movable"),
    ("problem", "(on box table))", "(on box table) (not (on box shelf)))", 10,
     "negative literal in the initial state"),
    ("problem", "table shelf - surface)", "table shelf - surface box - surface)", 7,
     "invalid PDDL: duplicate name 'box'"),
    ("problem", "table shelf - surface)", "table shelf - place)", 7,
     "object shelf has undeclared type place"),
]


@pytest.mark.parametrize(("which", "old", "new", "line", "start"), MUTATIONS)
def test_bad_input_is_one_line_input_error(which, old, new, line, start, tmp_path: Path, model_paths) -> None:
    paths = {"domain": tmp_path / "domain.pddl", "problem": tmp_path / "problem.pddl"}
    for (name, path), original in zip(paths.items(), model_paths["lab"]):
        text = original.read_text()
        if name == which:
            assert old in text
            text = text.replace(old, new, 1)
        path.write_text(text)
    with pytest.raises(InputError) as caught:
        load_task(paths["domain"], paths["problem"])
    error = caught.value
    assert str(error).startswith(f"{paths[which]}:{line}: {start}")
    assert "\n" not in str(error) and len(str(error)) < 250


def test_missing_and_unreadable_files(tmp_path: Path, model_paths) -> None:
    domain, problem = model_paths["lab"]
    with pytest.raises(InputError, match=r"nowhere\.pddl: file not found$"):
        load_task(domain, tmp_path / "nowhere.pddl")
    with pytest.raises(InputError, match="is a directory"):
        load_task(tmp_path, problem)
    binary = tmp_path / "binary.pddl"
    binary.write_bytes(b"\xff\xfe(define")
    with pytest.raises(InputError, match="not a UTF-8 text file"):
        load_task(binary, problem)
    empty = tmp_path / "empty.pddl"
    empty.write_text("")
    with pytest.raises(InputError,
                       match=r"empty\.pddl:1: syntax error: unexpected end of file, expected '\('"):
        load_task(empty, problem)


def test_parse_failure_leaves_tracebacklimit_alone(data_dir: Path, model_paths) -> None:
    """pddl sets sys.tracebacklimit = 0 while parsing and does not undo it after an error."""
    before = getattr(sys, "tracebacklimit", "absent")
    with pytest.raises(InputError):
        load_task(data_dir / "syntax_error_domain.pddl", model_paths["lab"][1])
    assert getattr(sys, "tracebacklimit", "absent") == before
