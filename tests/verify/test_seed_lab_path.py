"""An independent re-check of the seed lab's solved trajectory, with plain numpy and the
scene's numbers (no lgp geometry): the planar lab at z = 0.02 m, a disc of radius 0.2 m at
(0.5, 0.5), a point robot of radius 0.01 m whose joints are its (x, y), a 4 cm box taken
from the table to the shelf region [0.8, 1.0]².

Between path points the robot moves on straight lines (q is linear between points), so
every check below is exact along the whole segment, not only at samples. Then: the
certificate is not a rubber stamp, tampered trajectories fail it by name.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import lgp
from lgp.solver import refine
from lgp.verify.certificate import certify

CENTRE = np.array([0.5, 0.5])
DISC_R = 0.2
ROBOT_R = 0.01
GRIPPER_Z = 0.02
BOX_HALF = 0.02
SHELF = (0.8, 1.0)


def point_segment_distance(c: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    """Exact distance from point c to the segment [a, b]."""
    ab = b - a
    t = 0.0 if not ab.any() else float(np.clip((c - a) @ ab / (ab @ ab), 0.0, 1.0))
    return float(np.linalg.norm(c - (a + t * ab)))


def point_square_distance(c: np.ndarray, p: np.ndarray, h: float) -> float:
    """Exact distance from point c to the axis-aligned square of half side h centred at p (0 inside)."""
    return float(np.linalg.norm(np.maximum(np.abs(c - p) - h, 0.0)))


def swept_square_distance(c: np.ndarray, a: np.ndarray, b: np.ndarray, h: float) -> float:
    """Exact distance from c to the square of half side h swept without rotation from centre a
    to centre b: the sweep is the convex hull of the two end squares, bounded by their edges and
    the four corner paths, so outside it the distance is the least to those 12 segments; inside
    it (c within h·√2 of [a, b] is necessary) the distance is 0."""
    corners = np.array([[-h, -h], [h, -h], [h, h], [-h, h]])
    segments = [(a + u, b + u) for u in corners]
    for p in (a, b):
        segments += [(p + corners[i], p + corners[(i + 1) % 4]) for i in range(4)]
    d = min(point_segment_distance(c, s, e) for s, e in segments)
    if point_segment_distance(c, a, b) <= h * math.sqrt(2) and _inside_sweep(c, a, b, h):
        return 0.0
    return d


def _inside_sweep(c: np.ndarray, a: np.ndarray, b: np.ndarray, h: float, n: int = 2001) -> bool:
    ts = np.linspace(0.0, 1.0, n)[:, None]
    return bool((np.abs(c - (a + ts * (b - a))) <= h).all(axis=1).any())


# the seed lesson's own geometric check (§6), verbatim in substance
def seed_in_collision(q: tuple[float, float]) -> bool:
    return math.hypot(q[0] - 0.5, q[1] - 0.5) <= 0.2


def seed_straight_line_collision_free(
    q0: tuple[float, float], q1: tuple[float, float], steps: int = 50
) -> bool:
    for i in range(steps + 1):
        alpha = i / steps
        if seed_in_collision(((1 - alpha) * q0[0] + alpha * q1[0], (1 - alpha) * q0[1] + alpha * q1[1])):
            return False
    return True


@pytest.fixture(scope="module")
def solved(seed_lab_result):  # type: ignore[no-untyped-def]
    assert seed_lab_result.status == "solved", seed_lab_result.reason
    return seed_lab_result.best


@pytest.fixture(scope="module")
def traj(solved):  # type: ignore[no-untyped-def]
    return solved.trajectory


def test_trajectory_shape(traj) -> None:  # type: ignore[no-untyped-def]
    assert traj.q.shape == (25, 2)
    assert traj.keyframes == [0, 12, 24]
    assert np.allclose(traj.q[0], [0.1, 0.1])
    assert set(traj.frames) == {"box"} and traj.frames["box"].shape == (25, 4, 4)


def test_robot_segments_clear_the_disc(traj) -> None:  # type: ignore[no-untyped-def]
    """(a) The robot's sphere never touches the disc along any straight segment."""
    dists = [point_segment_distance(CENTRE, a, b) for a, b in zip(traj.q[:-1], traj.q[1:])]
    assert min(dists) >= DISC_R + ROBOT_R, min(dists)


def test_box_moves_rigidly_with_the_gripper_while_held(traj) -> None:  # type: ignore[no-untyped-def]
    """(b) Between the pick and place keyframes the box frame minus the gripper point is constant
    and the box does not rotate; before the pick it stays at its table pose."""
    k1, k2 = traj.keyframes[1], traj.keyframes[2]
    box = traj.frames["box"]
    gripper = np.column_stack([traj.q, np.full(len(traj.q), GRIPPER_Z)])
    offset = box[k1:k2 + 1, :3, 3] - gripper[k1:k2 + 1]
    assert np.abs(offset - offset[0]).max() < 1e-9
    assert np.abs(offset[0, :2]).max() < 1e-3  # the point grasp: the gripper on the box's axis
    assert np.abs(box[:, :3, :3] - np.eye(3)).max() < 1e-9
    assert np.abs(box[: k1 + 1, :3, 3] - [0.2, 0.2, 0.02]).max() < 1e-9


def test_held_box_footprint_clears_the_disc(traj) -> None:  # type: ignore[no-untyped-def]
    """(b) The box's footprint swept along every held segment stays outside the disc."""
    k1, k2 = traj.keyframes[1], traj.keyframes[2]
    xy = traj.frames["box"][:, :2, 3]
    dists = [swept_square_distance(CENTRE, xy[i], xy[i + 1], BOX_HALF) for i in range(k1, k2)]
    assert min(dists) - DISC_R >= 0.0, min(dists) - DISC_R
    # cross-check the exact sweep distance against dense samples
    for i in range(k1, k2):
        ts = np.linspace(0, 1, 201)
        sampled = min(point_square_distance(CENTRE, xy[i] + t * (xy[i + 1] - xy[i]), BOX_HALF) for t in ts)
        assert dists[i - k1] <= sampled + 1e-12 and sampled - dists[i - k1] < 1e-4


def test_box_ends_on_the_shelf_and_stays(traj) -> None:  # type: ignore[no-untyped-def]
    """(c) The final footprint is inside the shelf region, on the surface, and the box does not
    move after the place keyframe (vacuous here: the place keyframe is the last point)."""
    box = traj.frames["box"]
    k2 = traj.keyframes[2]
    x, y, z = box[-1, :3, 3]
    lo, hi = SHELF
    tol = 1e-6
    assert lo - tol <= x - BOX_HALF and x + BOX_HALF <= hi + tol
    assert lo - tol <= y - BOX_HALF and y + BOX_HALF <= hi + tol
    assert z == pytest.approx(BOX_HALF, abs=1e-6)
    assert np.abs(box[k2:] - box[-1]).max() < 1e-12


def test_certificate_holds_and_the_straight_line_would_not(solved, traj) -> None:  # type: ignore[no-untyped-def]
    """(d) Every certificate check passes; the seed's straight-line check rejects the direct
    motions (start to end, pick to place) but accepts each step of the solved path: it bends."""
    assert solved.certificate.ok
    assert [c.name for c in solved.certificate.checks] == ["well-formed", "fluents", "modes", "limits",
                                                           "collisions"]
    assert all(c.ok for c in solved.certificate.checks)
    k1, k2 = traj.keyframes[1], traj.keyframes[2]
    q = [tuple(p) for p in traj.q]
    assert not seed_straight_line_collision_free(q[0], q[-1])
    assert not seed_straight_line_collision_free(q[k1], q[k2])
    assert all(seed_straight_line_collision_free(a, b) for a, b in itertools.pairwise(q))
    assert point_segment_distance(CENTRE, traj.q[k1], traj.q[k2]) < DISC_R


def test_start_in_collision_is_an_input_error(make_lab: Callable[..., Path]) -> None:
    """Seed Problem 2: a start inside the disc is refused, naming the scene file."""
    lab = make_lab()
    scene = lab / "scene.yaml"
    scene.write_text(scene.read_text().replace("start: [0.1, 0.1]", "start: [0.5, 0.45]"))
    assert seed_in_collision((0.5, 0.45))
    problem = lgp.load(lab)
    with pytest.raises(lgp.InputError) as info:
        lgp.solve(problem)
    assert info.value.path == str(scene)
    assert str(scene) in str(info.value) and "collision" in str(info.value)
    skeleton = lgp.read_skeleton(_skeleton_file(lab), problem)
    with pytest.raises(lgp.InputError, match="collision"):
        refine(problem, skeleton)


def test_lgp_refine_is_the_documented_function(seed_lab_problem) -> None:  # type: ignore[no-untyped-def]
    import lgp.solver  # what every solve imports

    assert callable(lgp.refine)


def _skeleton_file(folder: Path) -> Path:
    path = folder / "skeleton.yaml"
    path.write_text("skeleton: [[pick, r, box, table], [place, r, box, shelf]]\n")
    return path


# --- the certificate can fail ----------------------------------------------------------------


def _certify(problem, solved, traj):  # type: ignore[no-untyped-def]
    switches, _ = problem.modes(solved.skeleton)
    cert = certify(problem.world, problem.refinement, traj, list(solved.skeleton.states), switches)
    return sorted(c.name for c in cert.failures())


def _with(traj, q=None, box=None):  # type: ignore[no-untyped-def]
    return replace(traj, q=traj.q if q is None else q,
                   frames={"box": traj.frames["box"] if box is None else box})


def test_untampered_copy_certifies(seed_lab_problem, solved, traj) -> None:  # type: ignore[no-untyped-def]
    assert _certify(seed_lab_problem, solved, _with(traj, traj.q.copy(), traj.frames["box"].copy())) == []


def test_point_moved_into_the_disc_fails_collisions(seed_lab_problem, solved, traj) -> None:  # type: ignore[no-untyped-def]
    q = traj.q.copy()
    q[6] = CENTRE  # before the pick: the box rests, so only the motion is wrong
    assert _certify(seed_lab_problem, solved, _with(traj, q=q)) == ["collisions"]


def test_box_shifted_while_held_fails_modes(seed_lab_problem, solved, traj) -> None:  # type: ignore[no-untyped-def]
    box = traj.frames["box"].copy()
    box[18, :3, 3] += [0.0, 0.0, 0.01]  # lifted 1 cm off the gripper mid-carry (away from the disc)
    assert _certify(seed_lab_problem, solved, _with(traj, box=box)) == ["modes"]


def test_joint_out_of_limits_fails_limits(seed_lab_problem, solved, traj) -> None:  # type: ignore[no-untyped-def]
    q = traj.q.copy()
    q[6, 0] = -0.3  # x ∈ [-0.2, 1.2]
    assert _certify(seed_lab_problem, solved, _with(traj, q=q)) == ["limits"]


def test_box_left_off_the_shelf_fails_fluents(seed_lab_problem, solved, traj) -> None:  # type: ignore[no-untyped-def]
    box = traj.frames["box"].copy()
    box[-1, :2, 3] = [0.5, 0.9]  # dropped left of the shelf (and off the hand)
    assert "fluents" in _certify(seed_lab_problem, solved, _with(traj, box=box))
    # carried on, rigidly, 25 cm past the shelf's edge: only the final fluent is wrong
    box, q = traj.frames["box"].copy(), traj.q.copy()
    box[-1, 0, 3] += 0.25
    q[-1, 0] += 0.25
    assert box[-1, 0, 3] - BOX_HALF > SHELF[1]
    assert _certify(seed_lab_problem, solved, _with(traj, q=q, box=box)) == ["fluents"]
