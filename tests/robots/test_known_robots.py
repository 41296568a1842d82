"""The arms lgp knows by name, loaded without solving: each builds, starts within its limits and
collision-free with itself, and its gripper frame follows lgp's convention (z_g out of the hand:
no part of a suction tool's hand beyond its face); the scene's defaults for a known arm (its tool
frame and grasp depth) and the loading rules they rely on."""

from __future__ import annotations

import dataclasses

import coal
import numpy as np
import pinocchio as pin
import pytest

from lgp.geometry.distance import signed_distance
from lgp.geometry.robot import KNOWN_ROBOTS, Robot, RobotError, load_robot, with_known_defaults
from lgp.geometry.scene import RobotSpec
from lgp.modes.tolerances import Tolerances

#: how far a hand may reach past its suction face [m] (coal's convex hulls are exact; 0.1 mm slack)
BEYOND_FACE = 1e-4


def spec_of(name: str, **changes: object) -> RobotSpec:
    """The spec a scene `robots: {arm: {model: NAME}}` gives (lgp.problem.scene_file)."""
    spec = RobotSpec("arm", name, None, None, np.eye(4), None, KNOWN_ROBOTS[name].gripper)
    return with_known_defaults(dataclasses.replace(spec, **changes))  # type: ignore[arg-type]


def frame_poses(robot: Robot, q: np.ndarray) -> pin.Data:
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, q)
    return data


@pytest.fixture(scope="module")
def robots() -> dict[str, Robot]:
    return {name: load_robot(spec_of(name)) for name in KNOWN_ROBOTS}


@pytest.mark.parametrize("name", sorted(KNOWN_ROBOTS))
def test_starts_within_limits_and_free_of_itself(robots: dict[str, Robot], name: str) -> None:
    """Within the certificate's tolerances: the joints' and the contact depth (convex hulls of
    neighbouring links may overlap a little, as SO-100's base and upper arm do by 0.3 mm)."""
    robot, tol = robots[name], Tolerances()
    q = robot.q_start
    assert np.all(q >= robot.lower - tol.joint) and np.all(q <= robot.upper + tol.joint), name
    geom = robot.geometry
    data = frame_poses(robot, q)
    gdata = geom.createData()
    pin.updateGeometryPlacements(robot.model, data, geom, gdata, q)
    for pair in geom.collisionPairs:
        a, b = pair.first, pair.second
        ma, mb = gdata.oMg[a], gdata.oMg[b]
        d = signed_distance(geom.geometryObjects[a].geometry, (ma.rotation, ma.translation),
                            geom.geometryObjects[b].geometry, (mb.rotation, mb.translation)).d
        assert d > -tol.contact, (name, geom.geometryObjects[a].name, geom.geometryObjects[b].name, d)


@pytest.mark.parametrize("name", sorted(n for n, k in KNOWN_ROBOTS.items() if not k.fingers))
def test_suction_face_is_the_front_of_the_hand(robots: dict[str, Robot], name: str) -> None:
    """Every hand geometry lies behind the plane z_g = 0 of the gripper frame: z_g points from
    the hand into what it grasps, and the face touches first."""
    robot = robots[name]
    data = frame_poses(robot, robot.q_start)
    geom = robot.geometry
    gdata = geom.createData()
    pin.updateGeometryPlacements(robot.model, data, geom, gdata, robot.q_start)
    grip = data.oMf[robot.gripper_frame]
    beyond = grip * pin.SE3(np.eye(3), np.array([0.0, 0.0, 5.0 + BEYOND_FACE]))  # a 10 m box past the face
    wall = coal.Box(10.0, 10.0, 10.0)
    for i in robot.gripper_geoms:
        m = gdata.oMg[i]
        d = signed_distance(geom.geometryObjects[i].geometry, (m.rotation, m.translation),
                            wall, (beyond.rotation, beyond.translation)).d
        assert d > 0, (name, geom.geometryObjects[i].name, d)
    assert KNOWN_ROBOTS[name].grasp_depth == 0.0  # a suction tool grasps at the face


def test_panda_fingers_close_along_y_of_its_tcp(robots: dict[str, Robot]) -> None:
    """The finger joints move the fingers along ±y_g, the opening being their sum."""
    robot = robots["panda"]
    q = robot.q_start.copy()
    q[list(robot.finger_idx)] = 0.0
    closed = frame_poses(robot, q)
    q[list(robot.finger_idx)] = 0.03
    opened = frame_poses(robot, q)
    grip = closed.oMf[robot.gripper_frame]
    left, right = robot.model.getFrameId("panda_leftfinger"), robot.model.getFrameId("panda_rightfinger")
    move_l = grip.rotation.T @ (opened.oMf[left].translation - closed.oMf[left].translation)
    move_r = grip.rotation.T @ (opened.oMf[right].translation - closed.oMf[right].translation)
    assert move_l == pytest.approx([0, 0.03, 0], abs=1e-9) or move_l == pytest.approx([0, -0.03, 0], abs=1e-9)
    assert move_l + move_r == pytest.approx([0, 0, 0], abs=1e-9)
    assert robot.max_open == pytest.approx(0.08)


def test_a_known_tool_frame_comes_with_the_name_and_yields_to_the_scene() -> None:
    known = KNOWN_ROBOTS["z1"]
    spec = spec_of("z1")
    assert known.tool is not None and spec.tool_parent == known.tool[0] and spec.grasp_depth == 0.0
    assert spec.tool is not None and spec.tool[:3, 3] == pytest.approx(known.tool[1][:3])
    own = spec_of("z1", gripper="mine", tool_parent="link06", tool=np.eye(4), grasp_depth=0.01)
    assert own.tool_parent == "link06" and own.grasp_depth == 0.01  # the scene's own tool stays
    other = spec_of("z1", gripper="gripperStator")  # another frame of the URDF: no tool added
    assert other.tool is None and other.grasp_depth is None
    ur5 = spec_of("ur5", grasp_depth=0.005)  # the flange as it is, the scene's depth kept
    assert ur5.tool is None and ur5.grasp_depth == 0.005
    urdf = dataclasses.replace(spec_of("panda"), urdf="/x/panda.urdf", model="/x/panda.urdf")
    assert with_known_defaults(urdf) is urdf


def test_a_tool_frame_named_like_a_frame_of_the_urdf_is_refused() -> None:
    spec = spec_of("ur5", gripper="wrist_3_link", tool_parent="tool0", tool=np.eye(4))
    with pytest.raises(RobotError, match="'wrist_3_link' is already a frame of the URDF"):
        load_robot(spec)


def test_a_continuous_joint_starts_at_its_angle(robots: dict[str, Robot]) -> None:
    """The Kinova's joint 1 is continuous: q holds (cos θ, sin θ), and its start says θ."""
    robot = robots["kinova"]
    joint = robot.model.getJointId("j2s6s200_joint_1")
    i = robot.model.idx_qs[joint]
    theta = KNOWN_ROBOTS["kinova"].start["j2s6s200_joint_1"]  # type: ignore[index]
    assert robot.q_start[i:i + 2] == pytest.approx([np.cos(theta), np.sin(theta)])


def test_a_link_and_a_joint_of_one_name_resolve_to_the_link() -> None:
    """SO-100 names a link and a joint `gripper`: the gripper frame `gripper` is the link."""
    robot = load_robot(spec_of("so100", gripper="gripper", tool_parent=None, tool=None))
    frame = robot.model.frames[robot.gripper_frame]
    assert frame.name == "gripper" and frame.type == pin.FrameType.BODY
