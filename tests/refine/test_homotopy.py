"""Homotopy first, then optimisation: OMPL's RRT-Connect gives a segment whose straight
interpolation collides a collision-free initial path (lgp.refinement.homotopy). Real OMPL,
real kinematics and distances; the checks after planning are independent of the planner's
(Pinocchio poses and PairDistance, not coal's collision test inside Pinocchio)."""

from __future__ import annotations

import time

import numpy as np
import pytest
import yaml

import lgp
from lgp.geometry.distance import PairDistance
from lgp.modes.modes import Mode
from lgp.refinement.homotopy import SegmentValidity, path_slack, plan_segment, segment_collides

try:  # the refinement stages moved from lgp.search.stages to lgp.refinement.driver
    from lgp.refinement.keyframe_stage import keyframe_bound
except ImportError:  # pragma: no cover
    from lgp.search.stages import keyframe_bound  # type: ignore[no-redef]

pytest.importorskip("ompl")

SUBSTEPS = 20  # samples per step checked after planning
LAB_A, LAB_B = np.array([0.1, 0.1]), np.array([0.9, 0.9])


# ---- seed lab: a point robot carries the box around the disc ------------------------------
@pytest.fixture(scope="module")
def lab():  # type: ignore[no-untyped-def]
    """World, mode (box held by r), frames (the box at the gripper at q_a) and margin."""
    problem = lgp.load("models/seed_lab")
    world = problem.world
    frames = {"box": _lab_gripper(world, LAB_A)}
    return world, Mode((("box", "r"),), ()), frames, problem.scene.options.margin


def _lab_gripper(world, q: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    import pinocchio as pin

    robot = world.robots["r"]
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, q)
    return np.array(data.oMf[robot.gripper_frame].homogeneous)


def _box_disc_distance(world, q: np.ndarray, pair: PairDistance) -> float:  # type: ignore[no-untyped-def]
    """Signed distance [m] of the held box (at the gripper) from the disc at q."""
    box = _lab_gripper(world, q)
    disc = world.scene.body("disc").pose
    return pair.distance((box[:3, :3], box[:3, 3]), (disc[:3, :3], disc[:3, 3]))


def _fine(path: np.ndarray, substeps: int = SUBSTEPS) -> np.ndarray:
    """Every path point and `substeps` − 1 samples inside every step."""
    out = [path[k] + (path[k + 1] - path[k]) * (j / substeps)
           for k in range(len(path) - 1) for j in range(substeps)]
    return np.array(out + [path[-1]])


def test_lab_straight_line_collides_with_disc(lab) -> None:  # type: ignore[no-untyped-def]
    world, mode, frames, margin = lab
    assert segment_collides(world, mode, frames, LAB_A, LAB_B, 12, margin)


def test_lab_plan_keeps_box_off_disc(lab) -> None:  # type: ignore[no-untyped-def]
    world, mode, frames, margin = lab
    path = plan_segment(world, mode, frames, LAB_A, LAB_B, 12, margin=margin, seed=0)
    assert path is not None and path.shape == (13, 2)
    np.testing.assert_array_equal(path[0], LAB_A)
    np.testing.assert_array_equal(path[-1], LAB_B)
    lo, hi = world.limits()
    assert (path >= lo).all() and (path <= hi).all()
    pair = PairDistance(world.shapes[("object", "box")], world.shapes[("obstacle", "disc")])
    d = np.array([_box_disc_distance(world, q, pair) for q in _fine(path)])
    assert d.min() >= margin, f"box {d.min():.4f} m from the disc, margin {margin}"
    # and the plan is valid for every rule (PairDistance at every sample)
    check = SegmentValidity(world, mode, frames, LAB_A, LAB_B, margin)
    assert path_slack(check, path, SUBSTEPS)[0] >= 0.0


def test_lab_same_seed_same_path(lab) -> None:  # type: ignore[no-untyped-def]
    world, mode, frames, margin = lab
    paths = [plan_segment(world, mode, frames, LAB_A, LAB_B, 12, margin=margin, seed=s) for s in (3, 4, 3)]
    assert all(p is not None for p in paths)
    np.testing.assert_array_equal(paths[0], paths[2])
    assert not np.array_equal(paths[0], paths[1])  # the seed reaches OMPL's samplers


def test_lab_goal_inside_disc_is_refused(lab, caplog) -> None:  # type: ignore[no-untyped-def]
    world, mode, frames, margin = lab
    caplog.set_level("DEBUG", logger="lgp.refinement.homotopy")
    path = plan_segment(world, mode, frames, LAB_A, np.array([0.5, 0.5]), 12, margin=margin, seed=0,
                        time_s=0.5)
    assert path is None
    assert "q_b invalid" in caplog.text and "disc" in caplog.text


def test_lab_more_vertices_than_points_is_resampled(lab, caplog) -> None:  # type: ignore[no-untyped-def]
    """One step cannot hold a path around the disc: it comes back as the straight step, with
    a warning that it cuts the plan's corners."""
    world, mode, frames, margin = lab
    path = plan_segment(world, mode, frames, LAB_A, LAB_B, 1, margin=margin, seed=0)
    assert path is not None and path.shape == (2, 2)
    np.testing.assert_array_equal(path, [LAB_A, LAB_B])
    assert "cut corners" in caplog.text


def _walled_in(make_lab):  # type: ignore[no-untyped-def]
    """The seed lab's world with four walls around the shelf, and the box held by r at LAB_A."""
    lab_dir = make_lab("walled")
    scene_file = lab_dir / "scene.yaml"
    scene = yaml.safe_load(scene_file.read_text())
    for name, size, xy in (("w_s", [0.44, 0.02], [0.9, 0.69]), ("w_n", [0.44, 0.02], [0.9, 1.11]),
                           ("w_w", [0.02, 0.44], [0.69, 0.9]), ("w_e", [0.02, 0.44], [1.11, 0.9])):
        scene["obstacles"][name] = {"shape": "box", "size": [*size, 0.1], "pose": [*xy, 0.05]}
    scene_file.write_text(yaml.safe_dump(scene))
    world = lgp.load(lab_dir).world
    return world, Mode((("box", "r"),), ()), {"box": _lab_gripper(world, LAB_A)}


def test_lab_walled_in_goal_gives_none_in_time(make_lab, caplog) -> None:  # type: ignore[no-untyped-def]
    """Four walls around the shelf: both keyframes are valid, no path joins them."""
    world, mode, frames = _walled_in(make_lab)
    caplog.set_level("DEBUG", logger="lgp.refinement.homotopy")
    path = plan_segment(world, mode, frames, LAB_A, LAB_B, 12, margin=0.02, seed=0, time_s=0.5)
    assert path is None
    assert "no path within 0.5 s" in caplog.text


# ---- Panda: the box must go over the wall ------------------------------------------------
@pytest.fixture(scope="module")
def wall():  # type: ignore[no-untyped-def]
    """Segment 1 of the wall skeleton (b1 held from its pick to its place): world, mode,
    frames at keyframe 1 (b1 has not moved yet: its scene pose), keyframes 1 and 2, margin."""
    problem = lgp.load("models/panda_wall")
    skeleton = lgp.read_skeleton("skeletons/panda_wall.yaml", problem)
    bound = keyframe_bound(problem, skeleton, lgp.SolveOptions())
    assert bound.feasible, bound.reason()
    _, modes = problem.modes(skeleton)
    world = problem.world
    frames = {b.name: np.asarray(b.pose) for b in world.scene.objects}
    return world, modes[1], frames, bound.q[1], bound.q[2], problem.scene.options.margin


def test_wall_straight_line_collides(wall) -> None:  # type: ignore[no-untyped-def]
    world, mode, frames, q_a, q_b, margin = wall
    assert segment_collides(world, mode, frames, q_a, q_b, 10, margin)


def test_wall_plan_is_valid_everywhere(wall) -> None:  # type: ignore[no-untyped-def]
    world, mode, frames, q_a, q_b, margin = wall
    path = plan_segment(world, mode, frames, q_a, q_b, 10, margin=margin, seed=0, time_s=2.0)
    assert path is not None and path.shape == (11, world.nq)
    np.testing.assert_array_equal(path[0], q_a)
    np.testing.assert_array_equal(path[-1], q_b)
    check = SegmentValidity(world, mode, frames, q_a, q_b, margin)
    slack, where = path_slack(check, path, SUBSTEPS)
    assert slack >= 0.0, f"{where} short of its distance by {-slack:.4f} m"
    # the box passes over the wall: its distance from the wall stays above the margin
    box_wall = next(k for k, p in enumerate(check.pairs)
                    if p.a == ("object", "b1") and p.b == ("obstacle", "wall"))
    assert not check.relaxed[box_wall]
    assert min(check.distances(q)[box_wall] for q in _fine(path)) >= margin
    # fingers (not planned) keep q_a's opening
    fingers = [world.q_slices["panda"].start + f for f in world.robots["panda"].finger_idx]
    np.testing.assert_array_equal(path[:, fingers], np.tile(q_a[fingers], (11, 1)))


def test_wall_fingers_change_only_at_the_end(wall) -> None:  # type: ignore[no-untyped-def]
    world, mode, frames, q_a, q_b, margin = wall
    fingers = [world.q_slices["panda"].start + f for f in world.robots["panda"].finger_idx]
    q_open = q_b.copy()
    q_open[fingers] += 0.005
    path = plan_segment(world, mode, frames, q_a, q_open, 10, margin=margin, seed=1, time_s=2.0)
    assert path is not None
    np.testing.assert_array_equal(path[:-1, fingers], np.tile(q_a[fingers], (10, 1)))
    np.testing.assert_array_equal(path[-1], q_open)


def test_checker_agrees_with_pair_distances(wall) -> None:  # type: ignore[no-untyped-def]
    """coal's collision test with per-pair security margins (inside Pinocchio) gives the same
    verdict as PairDistance's signed distances against the same margins."""
    world, mode, frames, q_a, q_b, margin = wall
    check = SegmentValidity(world, mode, frames, q_a, q_b, margin)
    rng = np.random.default_rng(0)
    lo, hi = world.limits()
    verdicts = []
    for _ in range(400):
        t = rng.uniform()
        q = np.clip(q_a + t * (q_b - q_a) + np.r_[rng.normal(0.0, 0.3, 7), 0.0, 0.0], lo, hi)
        slack, _ = check.slack(q)
        if abs(slack) > 1e-6:  # not on the boundary, where coal's tolerances decide
            verdicts.append((check.valid(q), slack >= 0.0))
    valid = sum(v for v, _ in verdicts)
    assert 50 < valid < len(verdicts) - 50  # both kinds sampled
    assert all(v == s for v, s in verdicts)


def test_checker_between_two_robots() -> None:
    """Pairs between two robots (checked in Python) agree with PairDistance too."""
    problem = lgp.load("models/panda_handover")
    world = problem.world
    skeleton = lgp.read_skeleton("skeletons/panda_handover.yaml", problem)
    _, modes = problem.modes(skeleton)  # modes[1]: b1 held by a
    frames = {b.name: np.asarray(b.pose) for b in world.scene.objects}
    q_a = world.q_start()
    q_b = q_a + 0.1
    check = SegmentValidity(world, modes[1], frames, q_a, q_b, 0.01)
    assert check.cross
    rng = np.random.default_rng(1)
    lo, hi = world.limits()
    for _ in range(150):
        q = np.clip(q_a + rng.normal(0.0, 0.8, world.nq), lo, hi)
        slack, _ = check.slack(q)
        if abs(slack) > 1e-6:
            assert check.valid(q) == (slack >= 0.0)


# ---- how long planning takes: wall-clock asserts, run with `-m timing` ------------------------


def _seconds(plan) -> float:  # type: ignore[no-untyped-def]
    """Wall time [s] of the call `plan()`."""
    t0 = time.perf_counter()
    plan()
    return time.perf_counter() - t0


@pytest.mark.timing
def test_lab_plan_takes_under_1_5_s(lab) -> None:  # type: ignore[no-untyped-def]
    world, mode, frames, margin = lab
    assert _seconds(lambda: plan_segment(world, mode, frames, LAB_A, LAB_B, 12, margin=margin, seed=0)) < 1.5


@pytest.mark.timing
def test_lab_goal_inside_disc_is_refused_within_1_s(lab) -> None:  # type: ignore[no-untyped-def]
    world, mode, frames, margin = lab
    goal = np.array([0.5, 0.5])
    refuse = lambda: plan_segment(world, mode, frames, LAB_A, goal, 12, margin=margin, seed=0, time_s=0.5)
    assert _seconds(refuse) < 1.0


@pytest.mark.timing
def test_lab_walled_in_goal_gives_up_within_its_time(make_lab) -> None:  # type: ignore[no-untyped-def]
    world, mode, frames = _walled_in(make_lab)
    give_up = lambda: plan_segment(world, mode, frames, LAB_A, LAB_B, 12, margin=0.02, seed=0, time_s=0.5)
    assert _seconds(give_up) < 0.5 + 0.5


@pytest.mark.timing
def test_wall_plan_takes_under_3_s(wall) -> None:  # type: ignore[no-untyped-def]
    world, mode, frames, q_a, q_b, margin = wall
    plan = lambda: plan_segment(world, mode, frames, q_a, q_b, 10, margin=margin, seed=0, time_s=2.0)
    assert _seconds(plan) < 3.0
