"""IPOPT's acceptable stop in NlpOptions (acceptable_tol, acceptable_iter, acceptable_violation,
acceptable_change): each is validated where the options are built (OptionError naming it) and
reaches IPOPT, which shows in IPOPT's run: from one loose setting that stops early at the
acceptable level, tightening any one of the four alone changes where IPOPT stops.

The program is panda_pick_place's keyframe program (real kinematics, distances and IPOPT);
measured: the loose setting stops after 8 iterations 2e-5 from feasible, the tightened ones
after 10-15."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import pytest

import lgp
from lgp.errors import OptionError
from lgp.refinement.layout import Layout
from lgp.refinement.nlp import NlpOptions, NlpResult, solve_program
from lgp.refinement.options import RefineOptions
from lgp.refinement.program import Program, build_program

ACCEPTABLE = ("acceptable_tol", "acceptable_iter", "acceptable_violation", "acceptable_change")
#: every acceptable test as loose as the options allow, the optimality test out of reach
LOOSE = NlpOptions(tol=1e-14, max_iter=100, acceptable_iter=1, acceptable_tol=1e20,
                   acceptable_violation=1.0, acceptable_change=1e20)
#: each option tightened alone
TIGHT = {"acceptable_tol": 1e-9, "acceptable_iter": 3, "acceptable_violation": 1e-14,
         "acceptable_change": 0.0}


# ---- validation ----------------------------------------------------------------------------------


def test_the_defaults_and_the_loose_extremes_are_valid() -> None:
    assert NlpOptions().acceptable_iter > 0  # the acceptable stop is on by default
    NlpOptions(acceptable_iter=0, acceptable_change=0.0)  # 0: IPOPT's acceptable stop off / exact
    RefineOptions(nlp=LOOSE)


@pytest.mark.parametrize("name", ACCEPTABLE)
@pytest.mark.parametrize("value", [math.nan, -1.0, math.inf, "1e-3", None, True])
def test_a_bad_value_is_an_option_error_naming_it(name: str, value: Any) -> None:
    with pytest.raises(OptionError, match=rf"^{name} = "):
        NlpOptions(**{name: value})


@pytest.mark.parametrize("name, value", [("acceptable_tol", 0.0), ("acceptable_violation", 0.0),
                                         ("acceptable_violation", 2.0), ("acceptable_iter", 2.5),
                                         ("acceptable_iter", -1), ("acceptable_iter", 10**7)])
def test_values_outside_their_range_are_refused(name: str, value: Any) -> None:
    with pytest.raises(OptionError, match=rf"^{name} = "):
        NlpOptions(**{name: value})


def test_a_replaced_option_is_validated_too() -> None:
    """The refinement builds its IPOPT options with dataclasses.replace: checked there as well."""
    with pytest.raises(OptionError, match="acceptable_tol"):
        replace(NlpOptions(), acceptable_tol=math.nan)


# ---- IPOPT gets them -------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def program(loaded) -> Program:  # type: ignore[no-untyped-def]
    problem = loaded("panda_pick_place")
    skeleton = lgp.read_skeleton("skeletons/panda_pick_place.yaml", problem)
    switches, modes = problem.modes(skeleton)
    return build_program(problem.world, Layout(len(skeleton), 1, 0), modes, switches)


@pytest.fixture(scope="module")
def loose(program: Program) -> NlpResult:
    return solve_program(program, LOOSE)


def test_the_loose_setting_stops_at_the_acceptable_level(loose: NlpResult) -> None:
    assert loose.status == "Solved_To_Acceptable_Level" and loose.success
    assert loose.iterations < LOOSE.max_iter


@pytest.mark.parametrize("name", ACCEPTABLE)
def test_tightening_one_option_changes_where_ipopt_stops(program: Program, loose: NlpResult,
                                                         name: str) -> None:
    tight = solve_program(program, replace(LOOSE, **{name: TIGHT[name]}))
    assert tight.success
    assert (tight.status, tight.iterations) != (loose.status, loose.iterations)
    assert tight.iterations > loose.iterations  # a stricter stop comes later, never sooner
    assert tight.violation <= loose.violation


def test_no_acceptable_iterations_turn_the_acceptable_stop_off(program: Program) -> None:
    res = solve_program(program, replace(LOOSE, acceptable_iter=0))
    assert res.status != "Solved_To_Acceptable_Level"
