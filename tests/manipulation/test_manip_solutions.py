"""The four manipulation problems solved with `lgp.solve` (each once per session, see conftest),
checked independently of the optimiser: Pinocchio's own forward kinematics on `trajectory.q`
for the gripper frames, coal for distances, the scene files for the geometry asked for.
"""

from __future__ import annotations

import json

import coal
import numpy as np
import pinocchio as pin
import pytest
from manipulation_helpers import PROBLEMS, gripper_pose

from lgp.geometry.robot import resolve_model_files
from lgp.io.result_json import result_dict
from lgp.refinement.keyframes import Hand, grasp_residuals

PANDA_PROBLEMS = ("panda_pick_place", "panda_tower3", "panda_wall")
GRIPPERS = {"panda": "panda_hand_tcp", "ur5": "suction"}


def robot_of(problem):  # type: ignore[no-untyped-def]
    (name, robot), = problem.world.robots.items()
    return name, robot


def held_segments(traj) -> list[tuple[str, str, int, int]]:  # type: ignore[no-untyped-def]
    """(object, robot, grasp keyframe point, release keyframe point) of every segment an object is held."""
    out = []
    for j in range(len(traj.keyframes) - 1):
        for b, r in traj.modes[j].held:
            out.append((b, r, traj.keyframes[j], traj.keyframes[j + 1]))
    return out


@pytest.mark.parametrize("name", PROBLEMS)
def test_solved_and_certified(solved, name: str) -> None:  # type: ignore[no-untyped-def]
    problem, result = solved(name)
    assert result.status == "solved", result.reason
    best = result.best
    assert best is not None and best.status == "solved" and best.certificate.ok, best.reason
    assert [c.name for c in best.certificate.checks] == ["well-formed", "fluents", "modes", "limits",
                                                         "collisions"]
    traj = best.trajectory
    steps = problem.scene.options.steps
    assert traj.q.shape == (len(best.skeleton) * steps + 1, problem.world.nq)
    assert traj.keyframes == [k * steps for k in range(len(best.skeleton) + 1)]
    assert np.array_equal(traj.q[0], problem.world.q_start())


@pytest.mark.parametrize("name", PROBLEMS)
def test_held_box_keeps_its_pose_in_the_gripper_frame(solved, name: str) -> None:  # type: ignore[no-untyped-def]
    """Pinocchio FK of the gripper frame on trajectory.q: G⁻¹·F_b is constant while b is held (1e-6);
    every other object keeps its world pose."""
    problem, result = solved(name)
    traj = result.best.trajectory
    _, robot = robot_of(problem)
    segments = held_segments(traj)
    assert len(segments) == sum(a.name == "pick" for a in result.best.skeleton.actions) >= 1
    for b, _, k0, k1 in segments:
        rel = [np.linalg.inv(gripper_pose(robot, traj.q[i])) @ traj.frames[b][i] for i in range(k0, k1 + 1)]
        drift = max(np.abs(r - rel[0]).max() for r in rel)
        assert drift < 1e-6, (b, k0, drift)
    for j in range(len(traj.keyframes) - 1):
        k0, k1 = traj.keyframes[j], traj.keyframes[j + 1]
        for b, f in traj.frames.items():
            if not traj.modes[j].is_held(b):
                assert np.abs(f[k0:k1 + 1] - f[k0]).max() < 1e-9, (b, j)


@pytest.mark.parametrize("name", PROBLEMS)
def test_grasps_are_top_grasps(solved, name: str) -> None:  # type: ignore[no-untyped-def]
    """At every grasp keyframe the gripper points down onto the box: the Panda's TCP at the box's
    centre, the UR5's suction frame (grasp_depth 0) on its top face."""
    problem, result = solved(name)
    traj = result.best.trajectory
    rname, robot = robot_of(problem)
    hand = Hand(robot.spec.grasp_depth, robot.max_open)
    for b, _, k0, _ in held_segments(traj):
        g, f = gripper_pose(robot, traj.q[k0]), traj.frames[b][k0]
        r_rel, p_rel = f[:3, :3].T @ g[:3, :3], f[:3, :3].T @ (g[:3, 3] - f[:3, 3])
        for row, value, lo, hi in grasp_residuals("top", r_rel, p_rel, problem.scene.body(b), hand):
            v = np.asarray(value, float)
            assert (v >= lo - 1e-5).all() and (v <= hi + 1e-5).all(), (b, row, v)
        assert r_rel[:, 2] == pytest.approx([0, 0, -1], abs=1e-5)
        expected = [0, 0, 0] if rname == "panda" else [0, 0, 0.025]
        assert p_rel == pytest.approx(expected, abs=1e-5)


@pytest.mark.parametrize("name", PANDA_PROBLEMS)
def test_panda_fingers_open_on_approach_and_close_on_the_box(solved, name: str) -> None:  # type: ignore[no-untyped-def]
    problem, result = solved(name)
    traj = result.best.trajectory
    _, robot = robot_of(problem)
    assert robot.finger_idx == (7, 8)
    assert problem.world.joint_names()[7:] == ["panda_finger_joint1", "panda_finger_joint2"]
    fingers = traj.q[:, 7:9]
    held = np.zeros(len(traj.q), dtype=bool)
    for _, _, k0, k1 in held_segments(traj):
        held[k0:k1 + 1] = True  # closed from the grasp keyframe through the release keyframe
    held[0] = False
    width = problem.scene.body("b1").size[0]
    assert np.allclose(fingers[held], width / 2, atol=1e-9) and np.isclose(width / 2, 0.025)
    free = ~held
    free[0] = False  # q_0 is the SRDF's start
    assert np.allclose(fingers[free], 0.04, atol=1e-9)
    for _, _, k0, _ in held_segments(traj):
        assert np.allclose(fingers[k0 - 1], 0.04)  # approaching open


def test_tower_is_stacked_on_the_spot(solved) -> None:  # type: ignore[no-untyped-def]
    problem, result = solved("panda_tower3")
    final = result.best.trajectory.frames_at(-1)
    for lower, upper in (("b1", "b2"), ("b2", "b3")):
        lo, up = final[lower], final[upper]
        local = np.linalg.inv(lo) @ up
        # the program aims at the lower box's axis: centred within 1 mm (the certificate would take 5)
        assert np.linalg.norm(local[:2, 3]) <= 1e-3, (upper, local[:2, 3])
        gap = (up[2, 3] - 0.025) - (lo[2, 3] + 0.025)  # bottom face of upper − top face of lower
        assert abs(gap) <= 1e-3, (upper, gap)
    for b in ("b1", "b2", "b3"):
        assert final[b][2, 2] >= np.cos(np.deg2rad(1.0)), b  # upright
    b1 = final["b1"]
    assert b1[2, 3] == pytest.approx(0.025, abs=1e-3)
    xmin, ymin, xmax, ymax = next(s.region for s in problem.scene.supports if s.name == "spot")
    corners = problem.scene.body("b1").footprint() @ b1[:2, :2].T + b1[:2, 3]
    assert (corners >= [xmin - 1e-5, ymin - 1e-5]).all() and (corners <= [xmax + 1e-5, ymax + 1e-5]).all()


@pytest.mark.parametrize("name", ["panda_pick_place", "panda_wall", "ur5_pick_place"])
def test_box_ends_in_the_goal_region(solved, name: str) -> None:  # type: ignore[no-untyped-def]
    problem, result = solved(name)
    b1 = result.best.trajectory.frames["b1"][-1]
    assert b1[2, 3] == pytest.approx(0.025, abs=1e-5) and b1[2, 2] >= np.cos(np.deg2rad(1.0))
    xmin, ymin, xmax, ymax = next(s.region for s in problem.scene.supports if s.name == "goal")
    corners = problem.scene.body("b1").footprint() @ b1[:2, :2].T + b1[:2, 3]
    assert (corners >= [xmin - 1e-5, ymin - 1e-5]).all() and (corners <= [xmax + 1e-5, ymax + 1e-5]).all()


# --- the wall -------------------------------------------------------------------------------------


def _wall_distances(problem, q: np.ndarray, held: np.ndarray | None) -> float:  # type: ignore[no-untyped-def]
    """Smallest signed distance [m] of the Panda's collision bodies (and the box at `held`, its
    pose relative to the gripper) to the wall, by Pinocchio placements and coal."""
    _, robot = robot_of(problem)
    wall = problem.scene.body("wall")
    wall_shape = coal.Box(*wall.size)
    wall_tf = coal.Transform3s(wall.pose[:3, :3].copy(), wall.pose[:3, 3].copy())
    req = coal.DistanceRequest()
    req.enable_signed_distance = True
    req.gjk_tolerance = 1e-9
    data, gdata = robot.model.createData(), robot.geometry.createData()
    pin.framesForwardKinematics(robot.model, data, q)
    pin.updateGeometryPlacements(robot.model, data, robot.geometry, gdata)
    dists = []
    for i, g in enumerate(robot.geometry.geometryObjects):
        m = gdata.oMg[i]
        tf = coal.Transform3s(np.array(m.rotation), np.array(m.translation))
        dists.append(coal.distance(g.geometry, tf, wall_shape, wall_tf, req, coal.DistanceResult()))
    if held is not None:
        h = np.array(data.oMf[robot.gripper_frame].homogeneous) @ held
        box = coal.Box(*problem.scene.body("b1").size)
        box_tf = coal.Transform3s(h[:3, :3].copy(), h[:3, 3].copy())
        dists.append(coal.distance(box, box_tf, wall_shape, wall_tf, req, coal.DistanceResult()))
    return min(dists)


def test_wall_blocks_the_straight_line_but_not_the_solved_path(solved) -> None:  # type: ignore[no-untyped-def]
    problem, result = solved("panda_wall")
    traj = result.best.trajectory
    _, robot = robot_of(problem)
    k1, k2 = traj.keyframes[1], traj.keyframes[2]
    rel = np.linalg.inv(gripper_pose(robot, traj.q[k1])) @ traj.frames["b1"][k1]
    qa, qb = traj.q[k1], traj.q[k2]
    straight = min(_wall_distances(problem, qa + s * (qb - qa), rel) for s in np.linspace(0, 1, 51))
    assert straight < -0.01, straight  # the straight joint-space line cuts into the wall
    # the solved path, densely (20 samples per step), box included while held
    worst = np.inf
    for i in range(len(traj.q) - 1):
        held = rel if k1 <= i < k2 else None
        for s in np.linspace(0, 1, 21):
            worst = min(worst, _wall_distances(problem, traj.q[i] + s * (traj.q[i + 1] - traj.q[i]), held))
    assert worst >= -1e-4, worst
    # the box does get to the other side of the wall's plane (y = 0) while held
    y = traj.frames["b1"][k1:k2 + 1, 1, 3]
    assert y[0] < -0.1 and y[-1] > 0.1
    cert = {c.name: c for c in result.best.certificate.checks}
    assert cert["collisions"].ok, cert["collisions"].detail


# --- result JSON --------------------------------------------------------------------------------


@pytest.mark.parametrize("name", PROBLEMS)
def test_result_json_names_robots_and_objects(solved, name: str) -> None:  # type: ignore[no-untyped-def]
    problem, result = solved(name)
    data = json.loads(json.dumps(result_dict(problem, result)))  # JSON-serialisable
    assert data["status"] == "solved" and data["certified"] is True
    model = name.split("_")[0]
    rname = "panda" if model == "panda" else "ur5"
    assert set(data["robots"]) == {rname}
    robot = data["robots"][rname]
    assert robot["model"] == model
    assert robot["base"] == [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    assert robot["gripper"] == GRIPPERS[model]
    assert robot["joints"] == problem.world.joint_names() == data["joint_names"]
    n = len(data["trajectory"]["t"])
    assert n == len(data["trajectory"]["q"]) == len(result.best.trajectory.q)
    scene = problem.scene
    assert set(data["objects"]) == {b.name for b in scene.obstacles + scene.objects}
    for b in scene.obstacles + scene.objects:
        obj = data["objects"][b.name]
        assert obj["shape"] == b.shape and obj["size"] == list(b.size)
        assert obj["movable"] is (b in scene.objects)
        assert len(obj["frames"]) == n and all(len(f) == 7 for f in obj["frames"])
        assert obj["frames"][0][:3] == pytest.approx(b.pose[:3, 3].tolist(), abs=1e-9)
        if b in scene.objects:
            xyz = np.array([f[:3] for f in obj["frames"]])
            assert np.allclose(xyz, result.best.trajectory.frames[b.name][:, :3, 3], atol=1e-8)
        else:
            assert all(f == obj["frames"][0] for f in obj["frames"])


def test_ur5_gripper_is_the_declared_tool_frame(solved) -> None:  # type: ignore[no-untyped-def]
    """`suction` = tool0 · (0, 0, 0.05), checked against a fresh Pinocchio model of the UR5 URDF."""
    problem, result = solved("ur5_pick_place")
    _, robot = robot_of(problem)
    assert robot.model.frames[robot.gripper_frame].name == "suction"
    assert robot.max_open == np.inf and robot.finger_idx == ()
    urdf, _ = resolve_model_files("ur5")
    fresh = pin.buildModelFromUrdf(urdf)
    data = fresh.createData()
    tool0 = fresh.getFrameId("tool0")
    offset = np.eye(4)
    offset[2, 3] = 0.05
    for q in result.best.trajectory.q[:: 5]:
        pin.framesForwardKinematics(fresh, data, q)
        expected = np.array(data.oMf[tool0].homogeneous) @ offset
        assert np.abs(gripper_pose(robot, q) - expected).max() < 1e-9
