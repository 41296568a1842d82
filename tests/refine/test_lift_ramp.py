"""On the step that lifts an object off after its grasp, its bound against the other objects
ramps from contact at the grasp keyframe to the scene's margin at the next path point
(lgp.refinement.pairs `Pair.ramp`, `lifted`; lgp.refinement.program `_ramped`), so the lifted
object cannot hug a neighbour's corner between check points; the set-down step before a
release keeps its contact-level bound, with no ramp.

gantry_tight's skeleton: pick(b) at keyframe 1, place(b) at 2, pick(a) at 3, place(a) at 4, 10
steps per action. The rows are read from the real candidate rows of its path program."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import pytest
import yaml

import lgp
from lgp.refinement.layout import Layout
from lgp.refinement.pairs import CONTACT, Pair, lifted, segment_pairs
from lgp.refinement.program import CONTACT_CLEARANCE, candidates

MODELS = Path(__file__).resolve().parents[2] / "models"
GANTRY = "gantry_tight"
A, B, C = ("object", "a"), ("object", "b"), ("object", "c")
SUBSTEPS = 4  # check points at 0.2, 0.4, 0.6, 0.8 of every step


@pytest.fixture(scope="module")
def gantry(loaded) -> tuple[Any, list, list]:  # type: ignore[no-untyped-def]
    problem = loaded(GANTRY)
    skeleton = lgp.read_skeleton(f"skeletons/{GANTRY}.yaml", problem)
    switches, modes = problem.modes(skeleton)
    assert [(s.kind, s.object) for s in switches] == [("grasp", "b"), ("release", "b"),
                                                       ("grasp", "a"), ("release", "a")]
    return problem, switches, modes


@pytest.fixture(scope="module")
def margin(gantry) -> float:  # type: ignore[no-untyped-def]
    m = float(gantry[0].scene.options.margin)
    assert m > 2 * CONTACT_CLEARANCE  # else the ramp would hide under the contact clearance
    return m


@pytest.fixture(scope="module")
def rows(gantry) -> tuple[Layout, dict[float, float]]:  # type: ignore[no-untyped-def]
    """The bound [m] of the a–b distance row at each check point (index + alpha) that has one."""
    problem, switches, modes = gantry
    layout = Layout(len(switches), problem.scene.options.steps, SUBSTEPS)
    cands = candidates(problem.world, layout, modes, switches)
    checks = layout.check_points()
    out: dict[float, float] = {}
    for key, m in zip(cands.keys, cands.margins):
        if {key[0], key[1]} == {A, B}:
            c = checks[key[2]]
            out[round(c.index + c.alpha, 6)] = float(m)
    return layout, out


def _pair(pairs: list[Pair], a: tuple, b: tuple) -> Pair:
    return next(p for p in pairs if {p.a, p.b} == {a, b})


# ---- the pairs ---------------------------------------------------------------------------------


def test_the_object_grasped_at_a_keyframe_is_lifted_on_the_first_step_after_it(gantry) -> None:  # type: ignore[no-untyped-def]
    _, switches, _ = gantry
    assert lifted(switches, 1, behind=True) == {"b"} and lifted(switches, 3, behind=True) == {"a"}
    assert lifted(switches, 1, behind=False) == set()  # later steps of the carry
    assert lifted(switches, 0, behind=True) == set()  # no switch before the first segment
    assert lifted(switches, 2, behind=True) == set()  # after a release, nothing is lifted


def test_only_the_lifted_objects_pairs_with_other_objects_ramp(gantry, margin) -> None:  # type: ignore[no-untyped-def]
    problem, switches, modes = gantry
    lift = segment_pairs(problem.world, switches, modes, 1, margin, behind=True)
    pair = _pair(lift, B, A)
    assert pair.moving and pair.margin == CONTACT and pair.ramp == margin  # contact, ramping to margin
    under = problem.world.body_of_support(switches[0].support)  # what b was lifted off
    hand = problem.world.hand("g")
    ramping = {(p.a, p.b) for p in lift if p.ramp and p is not pair}  # the hand leaving b's support alone
    assert ramping and ramping == {(link, under) for link in hand}
    carry = _pair(segment_pairs(problem.world, switches, modes, 1, margin), B, A)
    assert carry.margin == margin and carry.ramp == 0.0
    set_down = _pair(segment_pairs(problem.world, switches, modes, 1, margin, ahead=True), B, A)
    assert set_down.margin == CONTACT and set_down.ramp == 0.0  # before the release: contact, no ramp
    free = segment_pairs(problem.world, switches, modes, 2, margin, behind=True)  # just released
    assert all(p.ramp == 0.0 for p in free)


def _three_blocks(tmp_path: Path) -> Any:
    """gantry_tight with a third block c resting on `left` (widened to hold it)."""
    shutil.copytree(MODELS / "robots", tmp_path / "robots")
    folder = tmp_path / "three"
    shutil.copytree(MODELS / GANTRY, folder)
    scene = yaml.safe_load((folder / "scene.yaml").read_text())
    scene["objects"]["c"] = {"shape": "box", "size": [0.2, 0.2, 0.2], "pose": [0.75, 0.0, 0.1]}
    scene["supports"]["left"]["region"] = [-0.2, -0.15, 0.9, 0.15]
    (folder / "scene.yaml").write_text(yaml.safe_dump(scene))
    pddl = (folder / "problem.pddl").read_text()
    pddl = pddl.replace("a b - block", "a b c - block").replace("(on b left))", "(on b left) (on c left))")
    (folder / "problem.pddl").write_text(pddl)
    return lgp.load(folder)


def test_a_pair_without_the_lifted_object_does_not_ramp(tmp_path: Path, margin: float) -> None:
    problem = _three_blocks(tmp_path)
    skeleton = lgp.read_skeleton(MODELS.parent / "skeletons" / f"{GANTRY}.yaml", problem)
    switches, modes = problem.modes(skeleton)
    lift = segment_pairs(problem.world, switches, modes, 1, margin, behind=True)
    assert _pair(lift, B, A).ramp == margin and _pair(lift, B, C).ramp == margin
    assert _pair(lift, A, C).ramp == 0.0  # two resting blocks while b is lifted


# ---- the rows of the path program ------------------------------------------------------------------


def _expected(at: float, grasp: int, steps: int, margin: float) -> float:
    """The a–b bound at `at` [path points] in the carry segment starting at keyframe point `grasp`."""
    if at < grasp + 1:  # the lift step: contact at the keyframe, margin at its end
        return max(CONTACT_CLEARANCE, margin * (at - grasp))
    if at < grasp + steps - 1:  # the carry
        return margin
    if at < grasp + steps:  # the set-down step
        return CONTACT_CLEARANCE
    return CONTACT  # the release keyframe


@pytest.mark.parametrize("segment", [1, 3])
def test_the_lifted_objects_rows_ramp_over_the_lift_step(rows, margin, segment: int) -> None:  # type: ignore[no-untyped-def]
    layout, bounds = rows
    grasp, release = layout.keyframe(segment), layout.keyframe(segment + 1)
    assert grasp not in bounds  # at the grasp keyframe neither block has moved: no row
    inside = {at: m for at, m in bounds.items() if grasp < at <= release}
    assert len(inside) == layout.steps * (SUBSTEPS + 1)  # a row at every check point of the carry
    for at, m in sorted(inside.items()):
        assert m == pytest.approx(_expected(at, grasp, layout.steps, margin), abs=1e-12), at
    lift = [inside[round(grasp + s / (SUBSTEPS + 1), 6)] for s in range(1, SUBSTEPS + 2)]
    assert lift == sorted(lift) and lift[0] < lift[1]  # climbing, not a constant
    assert inside[grasp + 1] == margin and inside[release - 1] == CONTACT_CLEARANCE


def test_no_rows_while_both_blocks_rest(rows) -> None:  # type: ignore[no-untyped-def]
    layout, bounds = rows
    first, second = layout.keyframe(1), (layout.keyframe(2), layout.keyframe(3))
    resting = [at for at in bounds if at <= first or second[0] < at <= second[1]]
    assert resting == []
