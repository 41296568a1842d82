"""Named configurations and the `at` fluent as input: each mistake is one InputError naming the
file, the line and the key (or the PDDL object); a start that is not the configuration s_0 says
is refused before any solve (the seed's Problem 2: a refinement must start where s_0 holds)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

import lgp
from lgp.errors import InputError

from .conftest import replace_once

Q1 = "    q1: [2.0, 1.0]\n"
Q1_LINE = 12  # of models/seed_problem1/scene.yaml


def load_error(folder: Path) -> InputError:
    with pytest.raises(InputError) as err:
        lgp.load(folder)
    assert "\n" not in str(err.value)
    return err.value


@pytest.mark.parametrize("entry, message", [
    ("    q1: [2.0]\n", "configurations.arm.q1: 1 values; arm has 2 joints (j1, j2)"),
    ("    q1: [2.0, 1.0, 0.0]\n", "configurations.arm.q1: 3 values; arm has 2 joints (j1, j2)"),
    ("    q1: [7.0, 1.0]\n", "configurations.arm.q1.0: j1 = 7 is outside its limits [0, 6.283]"),
    ("    q1: [2.0, -0.5]\n", "configurations.arm.q1.1: j2 = -0.5 is outside its limits [0, 6.283]"),
    ("    q1: [2.0, .nan]\n", "configurations.arm.q1: element 2 is nan; expected finite numbers"),
    ("    q1: [2.0, .inf]\n", "configurations.arm.q1: element 2 is inf; expected finite numbers"),
    ("    q1: []\n", "configurations.arm.q1: expected a list of joint values [rad or m], got []"),
    ("    q1: 2.0\n", "configurations.arm.q1: expected a list of joint values [rad or m], got 2.0"),
])
def test_a_bad_configuration_names_file_line_and_key(copied: Callable[[str], Path], entry: str,
                                                     message: str) -> None:
    folder = copied("seed_problem1")
    replace_once(folder / "scene.yaml", Q1, entry)
    err = load_error(folder)
    assert Path(err.path).name == "scene.yaml" and err.line == Q1_LINE, (err.path, err.line, err.reason)
    assert err.reason.startswith(message), err.reason


def test_a_configuration_of_an_unknown_robot(copied: Callable[[str], Path]) -> None:
    folder = copied("seed_problem1")
    replace_once(folder / "scene.yaml", "configurations:\n  arm:\n", "configurations:\n  arms:\n")
    err = load_error(folder)
    assert err.line == 11 and err.reason == "configurations.arms: no robot 'arms' in the scene's robots (arm)"


def test_a_configuration_name_yaml_reads_as_a_boolean(copied: Callable[[str], Path]) -> None:
    folder = copied("seed_problem1")
    replace_once(folder / "scene.yaml", Q1, "    yes: [2.0, 1.0]\n")
    err = load_error(folder)
    assert err.line == 11 and err.reason == ("configurations.arm: configuration name True is not a name "
                                             "(YAML reads unquoted on/off/yes/no as booleans: quote it)")


def test_a_pddl_configuration_missing_from_the_scene(copied: Callable[[str], Path]) -> None:
    """q4 is a conf object of the problem: the ground moves name at(arm,q4), which the scene lacks."""
    folder = copied("seed_problem1")
    replace_once(folder / "problem.pddl", "q_start q1 q2 q3 - conf", "q_start q1 q2 q3 q4 - conf")
    err = load_error(folder)
    assert Path(err.path).name == "scene.yaml" and err.line == 10, (err.path, err.line)
    assert "PDDL object 'q4' (in at(arm,q4)) is no configuration of arm" in err.reason, err.reason
    assert "q1, q2, q3, q_start" in err.reason


def test_a_goal_configuration_missing_from_the_scene(copied: Callable[[str], Path]) -> None:
    folder = copied("seed_problem1")
    replace_once(folder / "scene.yaml", "    q3: [5.5, 2.5]\n", "")
    err = load_error(folder)
    assert "PDDL object 'q3' (in at(arm,q3)) is no configuration of arm" in err.reason, err.reason


def test_an_undeclared_predicate_without_meaning_is_refused(copied: Callable[[str], Path]) -> None:
    folder = copied("seed_problem1")
    refinement = folder.parent / "domains" / "moves" / "refinement.yaml"
    replace_once(refinement, "symbolic: [went]\n", "")
    err = load_error(folder)
    assert Path(err.path).resolve() == refinement and err.line == 8, (err.path, err.line)
    assert err.reason == ("fluents: predicate went has no geometric meaning: give it one under 'fluents' "
                          "(on, holding, handempty, at) or list it under 'symbolic' (symbolic-only)")


@pytest.mark.parametrize("old, new, line, message", [
    ("symbolic: [went]", "symbolic: [gone]", 9, "symbolic.0: the domain has no predicate 'gone'"),
    ("symbolic: [went]", "symbolic: [went, at]", 9, "symbolic.1: at has a meaning under 'fluents'"),
    ("symbolic: [went]", "symbolic: went", 9, "symbolic: expected a list of predicate names, got 'went'"),
    ("configuration_tolerance: 0.001", "configuration_tolerance: 0", 10,
     "configuration_tolerance: 0 is not a finite number in (0, 1] rad or m"),
    ('moveto: {switch: move, robot: "?r"}', 'moveto: {switch: move, robot: "?r", object: "?to"}', 4,
     "actions.moveto.object: unknown key 'object' (keys: switch, robot) (a move changes no object's mode)"),
    ('moveto: {switch: move, robot: "?r"}', "moveto: {switch: move}", 4,
     "actions.moveto: missing 'robot' (the parameter naming the robot that moves)"),
])
def test_a_bad_declaration_names_its_line(copied: Callable[[str], Path], old: str, new: str, line: int,
                                          message: str) -> None:
    folder = copied("seed_problem1")
    refinement = folder.parent / "domains" / "moves" / "refinement.yaml"
    replace_once(refinement, old, new)
    err = load_error(folder)
    assert Path(err.path).resolve() == refinement and err.line == line, (err.path, err.line, err.reason)
    assert err.reason.startswith(message), err.reason


def test_a_start_that_is_not_the_configuration_s0_says_is_refused(copied: Callable[[str], Path]) -> None:
    """s_0 = {at(arm, q_start)}; the scene's start 0.01 rad off q_start (10x the tolerance) is
    no refinement of s_0: refused before any program is built, naming the fluent."""
    folder = copied("seed_problem1")
    replace_once(folder / "scene.yaml", "    start: [0.5, 0.5]", "    start: [0.51, 0.5]")
    problem = lgp.load(folder)
    with pytest.raises(InputError) as err:
        lgp.solve(problem)
    assert Path(err.value.path).name == "scene.yaml"
    assert "start: at(arm,q_start) not true geometrically: j1 is 0.51, q_start has 0.5" in err.value.reason, \
        err.value.reason
