"""The bundled problems ur5_gripper_shelf (issue 9) and panda_shelf_lip, written from their
descriptions as an outside user would: a UR5 with example-robot-data's gripper (`model:
ur5_gripper`), or the Panda, puts a 5 cm box from the table onto a shelf board 20 cm above it,
behind a 1 cm thin, 3 cm tall lip along the board's front edge.

The scene is checked against that description (so an edit that drops the lip or moves the shelf
out of reach fails here), its start is accepted, and the search is asked to solve and certify it.
ur5_gripper_shelf: when it was written it solved on 1 of seeds 0-9; at stop 9 on 3 (the keyframe
program cycled at the lip's face, two iterates 0.14 rad apart, and the path stopped 0.5-4 cm from
feasible at its iteration limit). With IPOPT's limited-memory Hessian as the fallback of a
stalled run (lgp.refinement.stage.FALLBACK_HESSIAN) it solves on 10 of seeds 0-9 (stop 10), and
at seed 0 its result passes the outside re-check.
panda_shelf_lip, when it was written, solved on 4 of seeds 0-5: from OMPL's path over the lip,
the path shortened straight through the 1 cm lip and the 2 cm board, whose rows the active set
had left out, and never got out. Solved again from the warm start with every row of the pairs
it went through (lgp.refinement.stage.THROUGH), it solves on 10 of seeds 0-9 (stop 10). Both
searches are slow tests (about 5 and 20 s).
"""

from __future__ import annotations

import numpy as np
import pytest

NAMES = ("ur5_gripper_shelf", "panda_shelf_lip")
#: each arm's reach [m] from its shoulder axis, the height [m] of that axis above its base:
#: Universal Robots' data sheet (850 mm, 89.159 mm); Franka's (855 mm, 333 mm)
REACH = {"ur5_gripper_shelf": (0.85, 0.089159), "panda_shelf_lip": (0.855, 0.333)}
LIP_HEIGHT = 0.03


def _box(scene, name: str) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """(lowest corner, highest corner) [m] of an axis-aligned box body of the scene."""
    body = scene.body(name)
    pose = np.asarray(body.pose, float)  # 4 x 4
    assert body.shape == "box" and np.allclose(pose[:3, :3], np.eye(3)), name
    centre, half = pose[:3, 3], np.asarray(body.size, float) / 2
    return centre - half, centre + half


@pytest.mark.parametrize("name", NAMES)
def test_the_scene_is_the_one_described(loaded, name: str) -> None:  # type: ignore[no-untyped-def]
    """A 5 cm box on the table; the board 15-30 cm above the table, within reach; the lip 3 cm
    tall, standing on the board along its front edge (the edge nearest the robot's base)."""
    scene = loaded(name).scene
    _, table_hi = _box(scene, "table")
    board_lo, board_hi = _box(scene, "shelf")
    lip_lo, lip_hi = _box(scene, "lip")
    b1_lo, b1_hi = _box(scene, "b1")
    assert np.allclose(b1_hi - b1_lo, 0.05) and b1_lo[2] == pytest.approx(table_hi[2])
    assert 0.15 <= board_hi[2] - table_hi[2] <= 0.30
    assert lip_hi[2] - lip_lo[2] == pytest.approx(LIP_HEIGHT) and lip_lo[2] == pytest.approx(board_hi[2])
    assert lip_lo[0] == pytest.approx(board_lo[0]) and lip_hi[0] - lip_lo[0] <= 0.02  # thin, on the front
    assert lip_lo[1] <= board_lo[1] + 1e-9 and lip_hi[1] >= board_hi[1] - 1e-9  # along the whole edge
    assert board_lo[0] > 0.0  # the front edge faces the base at the origin
    reach, height = REACH[name]
    shoulder = np.array([0.0, 0.0, height])
    for x in (board_lo[0], board_hi[0]):
        for y in (board_lo[1], board_hi[1]):
            assert np.linalg.norm(np.array([x, y, board_hi[2] + 0.05]) - shoulder) < reach


@pytest.mark.parametrize("name", NAMES)
def test_start_is_accepted(loaded, name: str) -> None:  # type: ignore[no-untyped-def]
    """The start pose collides with nothing and s_0 holds in it."""
    import lgp.solver

    lgp.solver.check_start(loaded(name))


def _solved_and_rechecked(problem, options) -> None:  # type: ignore[no-untyped-def]
    from outside.recheck import recheck

    import lgp
    from lgp.io.result_json import result_dict

    result = lgp.solve(problem, options)
    assert result.status == "solved", result.reason
    best = result.best
    assert best is not None and best.certificate.ok, best.certificate.summary()
    assert problem.task.goal.satisfied(best.skeleton.states[-1])
    assert recheck(result_dict(problem, result, options)) == []


@pytest.mark.slow
def test_the_ur5_solves_and_certifies_at_seed_0(loaded) -> None:  # type: ignore[no-untyped-def]
    import lgp

    _solved_and_rechecked(loaded("ur5_gripper_shelf"), lgp.SolveOptions(seed=0))


@pytest.mark.slow
def test_the_panda_solves_and_certifies_at_seed_1(loaded) -> None:  # type: ignore[no-untyped-def]
    import lgp

    _solved_and_rechecked(loaded("panda_shelf_lip"), lgp.SolveOptions(seed=1))
