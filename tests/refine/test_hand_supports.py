"""A hand keeps only UNDER_CLEARANCE (2 mm) from the body under the object it works on, on the
steps that touch the object (lgp.refinement.pairs `under_hand`): fingers that close on a 5 cm box at
its centre reach within 1.5 cm of the table, so at the scene's default margin (2 cm) a plain
pick-place was answered "no solution" (every skeleton there is failed at its grasp).

panda_pick_place's skeleton: pick(b1, table) at keyframe 1, place(b1, goal) at keyframe 2 (goal
is a region on the table); panda_tower3's stacks b2 on b1 at keyframe 4."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import pytest
import yaml

import lgp
from lgp.refinement import pairs
from lgp.refinement.pairs import UNDER_CLEARANCE, Pair, segment_pairs

MODELS = Path(__file__).resolve().parents[2] / "models"
TABLE = ("obstacle", "table")


@pytest.fixture(scope="module")
def pick_place(loaded) -> tuple[Any, list, list]:  # type: ignore[no-untyped-def]
    problem = loaded("panda_pick_place")
    switches, modes = problem.modes(lgp.read_skeleton("skeletons/panda_pick_place.yaml", problem))
    assert [(s.kind, s.object, s.support) for s in switches] == [("grasp", "b1", "table"),
                                                                 ("release", "b1", "goal")]
    return problem, switches, modes


def _against(found: list[Pair], body: tuple) -> dict[tuple, Pair]:
    return {p.a: p for p in found if p.b == body}


def _hand_and_arm(problem: Any, found: list[Pair], body: tuple) -> tuple[list[Pair], list[Pair]]:
    hand = problem.world.hand("panda")
    against = _against(found, body)
    assert hand and hand <= set(against)
    arm = [p for a, p in against.items() if a[0] == "link" and a not in hand]
    return [against[link] for link in hand], arm


@pytest.mark.parametrize("segment, ahead, behind, ramps", [
    (0, True, False, False),   # the approach step into the grasp
    (1, False, True, True),    # the lift off the table: contact at the grasp, ramping to margin
    (1, True, False, False),   # the set-down into the goal region (on the table)
    (2, False, True, False),   # the retreat from the released box
])
def test_the_hand_keeps_contact_from_the_table_on_the_steps_that_touch_the_box(
        pick_place, segment: int, ahead: bool, behind: bool, ramps: bool) -> None:  # type: ignore[no-untyped-def]
    problem, switches, modes = pick_place
    margin = problem.scene.options.margin
    found = segment_pairs(problem.world, switches, modes, segment, margin, ahead=ahead, behind=behind)
    hand, arm = _hand_and_arm(problem, found, TABLE)
    assert all(p.margin == UNDER_CLEARANCE and p.ramp == (margin if ramps else 0.0) for p in hand)
    assert arm and all(p.margin == margin and p.ramp == 0.0 for p in arm)  # the arm keeps its margin


@pytest.mark.parametrize("segment, ahead, behind", [(0, False, False), (1, False, False), (2, False, False),
                                                    (0, False, True)])
def test_elsewhere_the_hand_keeps_the_margin_from_the_table(pick_place, segment: int, ahead: bool,
                                                            behind: bool) -> None:  # type: ignore[no-untyped-def]
    problem, switches, modes = pick_place
    margin = problem.scene.options.margin
    hand, _ = _hand_and_arm(problem, segment_pairs(problem.world, switches, modes, segment, margin,
                                                   ahead=ahead, behind=behind), TABLE)
    assert all(p.margin == margin and p.ramp == 0.0 for p in hand)


def test_a_stacked_box_lets_the_hand_near_the_box_below_not_the_table(loaded) -> None:  # type: ignore[no-untyped-def]
    problem = loaded("panda_tower3")
    switches, modes = problem.modes(lgp.read_skeleton("skeletons/panda_tower3.yaml", problem))
    assert (switches[3].kind, switches[3].object, switches[3].support) == ("release", "b2", "b1")
    margin = problem.scene.options.margin
    set_down = segment_pairs(problem.world, switches, modes, 3, margin, ahead=True)
    hand, _ = _hand_and_arm(problem, set_down, ("object", "b1"))
    assert all(p.margin == UNDER_CLEARANCE for p in hand)
    table, _ = _hand_and_arm(problem, set_down, TABLE)
    assert all(p.margin == margin for p in table)  # b2 goes onto b1, not onto the table


def test_a_handover_has_no_body_under_it(loaded) -> None:  # type: ignore[no-untyped-def]
    problem = loaded("panda_handover")
    switches, _ = problem.modes(lgp.read_skeleton("skeletons/panda_handover.yaml", problem))
    j = next(i for i, s in enumerate(switches) if s.kind == "handover")
    assert pairs.under_hand(problem.world, switches, j, True, False) == {}  # the switch ahead of segment j


def _default_margin(tmp_path: Path, size: float) -> Path:
    """panda_pick_place without its `margin` option (the scene's default, 2 cm), its box a cube of
    `size` [m] on the table."""
    folder = tmp_path / "pick_place"
    shutil.copytree(MODELS / "panda_pick_place", folder)
    scene = yaml.safe_load((folder / "scene.yaml").read_text())
    del scene["options"]["margin"]
    scene["objects"]["b1"] = {"shape": "box", "size": [size] * 3, "pose": [0.5, -0.2, size / 2]}
    (folder / "scene.yaml").write_text(yaml.safe_dump(scene))
    return folder


@pytest.mark.parametrize("size", [0.05, 0.025])
def test_a_pick_place_at_the_default_margin_is_certified(tmp_path: Path, monkeypatch, size: float) -> None:  # type: ignore[no-untyped-def]
    """Fingers closing on the cube's centre come within 1.5 cm (5 cm cube) and 3 mm (2.5 cm) of the
    table; the arm keeps its margin."""
    problem = lgp.load(_default_margin(tmp_path, size))
    assert problem.scene.options.margin == 0.02
    result = lgp.solve(problem, lgp.SolveOptions(seed=0, budget_s=60))
    assert result.status == "solved" and result.best is not None and result.best.certificate.ok
    monkeypatch.setattr(pairs, "under_hand", lambda *args: {})  # the rule before: margin everywhere
    before = lgp.solve(problem, lgp.SolveOptions(seed=0, budget_s=60))
    assert before.status == "infeasible" and "pick(panda,b1,table)" in before.reason
