"""Symbolic forward kinematics against Pinocchio, and the pose helpers."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest

from lgp.errors import LgpError
from lgp.geometry import pose
from lgp.geometry.kinematics import Kinematics

N_CONFIGS = 1000
FK_TOL = 1e-12

JOINTS_URDF = """<?xml version="1.0"?>
<robot name="joints">
  <link name="base"/>
  <link name="l1"/><link name="l2"/><link name="l3"/><link name="l4"/><link name="l5"/>
  <link name="l6"/><link name="l7"/><link name="l8"/><link name="tool"/>
  <joint name="spin" type="continuous"><parent link="base"/><child link="l1"/>
    <origin xyz="0.1 0 0.2" rpy="0.1 0.2 0.3"/><axis xyz="0 0 1"/></joint>
  <joint name="tilt" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0.3 0" rpy="0 0.5 0"/><axis xyz="1 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="slide" type="prismatic"><parent link="l2"/><child link="l3"/>
    <origin xyz="0 0 0.4" rpy="0.3 0 0"/><axis xyz="0 1 1"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="wheel" type="continuous"><parent link="l3"/><child link="l4"/>
    <origin xyz="0.2 0 0" rpy="0 0 0.7"/><axis xyz="0 0.6 0.8"/></joint>
  <joint name="roll" type="continuous"><parent link="l4"/><child link="l5"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <joint name="pitch" type="revolute"><parent link="l5"/><child link="l6"/>
    <origin xyz="0 0.1 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="lift" type="prismatic"><parent link="l6"/><child link="l7"/>
    <origin xyz="0 0 0.1" rpy="0.2 0.1 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.3" upper="0.3" effort="1" velocity="1"/></joint>
  <joint name="yaw" type="revolute"><parent link="l7"/><child link="l8"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="l8"/><child link="tool"/>
    <origin xyz="0.05 0.02 0.1" rpy="1.0 -0.4 0.2"/></joint>
</robot>
"""


def random_configurations(model: pin.Model, n: int, seed: int) -> np.ndarray:
    """(nq, n) configurations within the limits (continuous joints: a random angle)."""
    pin.seed(seed)
    return np.stack([pin.randomConfiguration(model) for _ in range(n)], axis=1)


def max_fk_error(model: pin.Model, q: np.ndarray) -> float:
    """Max |R - R_pin|, |p - p_pin| over all frames and configurations (one mapped call)."""
    kin = Kinematics(model)
    n, frames = q.shape[1], model.nframes
    poses = np.array(kin.function(list(range(frames))).map(n)(q))
    data = model.createData()
    error = 0.0
    for k in range(n):
        pin.framesForwardKinematics(model, data, q[:, k])
        for f in range(frames):
            r, p = pose.pose_from_column(poses[:, k * frames + f])
            error = max(
                error, np.abs(r - data.oMf[f].rotation).max(), np.abs(p - data.oMf[f].translation).max()
            )
    return error


def test_point_xy_fk_matches_pinocchio(point_xy):
    model, _ = point_xy
    error = max_fk_error(model, random_configurations(model, N_CONFIGS, 1))
    print(f"point_xy max FK error {error:.2e}")
    assert error <= FK_TOL


def test_point_xy_joint_values_are_gripper_xy(point_xy):
    model, _ = point_xy
    _, p = Kinematics(model).frame_pose(np.array([0.3, -0.1]), "gripper")
    assert np.allclose(np.array(p).ravel(), [0.3, -0.1, 0.0], atol=0, rtol=0)
    assert list(model.lowerPositionLimit) == [-0.2, -0.2] and list(model.upperPositionLimit) == [1.2, 1.2]


def test_panda_fk_matches_pinocchio(panda):
    model, _ = panda
    error = max_fk_error(model, random_configurations(model, N_CONFIGS, 2))
    print(f"panda max FK error {error:.2e}")
    assert error <= FK_TOL


def test_ur5_fk_matches_pinocchio(ur5):
    model, _ = ur5
    error = max_fk_error(model, random_configurations(model, N_CONFIGS, 3))
    print(f"ur5 max FK error {error:.2e}")
    assert error <= FK_TOL


def test_continuous_unaligned_and_fixed_joints_match_pinocchio():
    model = pin.buildModelFromXML(JOINTS_URDF)
    kinds = {model.joints[j].shortname() for j in range(1, model.njoints)}
    assert {"JointModelRUBZ", "JointModelRUBX", "JointModelRevoluteUnboundedUnaligned"} <= kinds
    assert {
        "JointModelRevoluteUnaligned",
        "JointModelPrismaticUnaligned",
        "JointModelPZ",
        "JointModelRY",
    } <= kinds
    error = max_fk_error(model, random_configurations(model, N_CONFIGS, 4))
    print(f"joint-zoo max FK error {error:.2e}")
    assert error <= FK_TOL


def test_joint_pose_and_frame_pose_by_name(panda):
    model, _ = panda
    kin = Kinematics(model)
    q = random_configurations(model, 1, 5)[:, 0]
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    for j in range(model.njoints):
        r, p = kin.joint_pose(q, j)
        assert np.abs(np.array(r) - data.oMi[j].rotation).max() <= FK_TOL
        assert np.abs(np.array(p).ravel() - data.oMi[j].translation).max() <= FK_TOL
    r, p = kin.frame_pose(ca.DM(q), "panda_hand_tcp")
    tcp = data.oMf[model.getFrameId("panda_hand_tcp")]
    assert np.abs(np.array(r) - tcp.rotation).max() <= FK_TOL
    assert np.abs(np.array(p).ravel() - tcp.translation).max() <= FK_TOL


def test_symbolic_frame_pose_has_casadi_shapes(panda):
    model, _ = panda
    q = ca.SX.sym("q", model.nq)
    r, p = Kinematics(model).frame_pose(q, "panda_hand")
    assert isinstance(r, ca.SX) and r.shape == (3, 3) and p.shape == (3, 1)
    r, p = Kinematics(model).frame_pose(ca.MX.sym("q", model.nq), "panda_hand")
    assert isinstance(r, ca.MX) and p.shape == (3, 1)


def test_function_is_cached_and_offsets_apply(panda):
    model, collision = panda
    kin = Kinematics(model)
    assert kin.function(["panda_hand", 3]) is kin.function(["panda_hand", 3])
    geoms = list(collision.geometryObjects)
    attached = [kin.geometry_frame(g) for g in geoms]
    fk = kin.function([f for f, _ in attached], [o for _, o in attached])
    q = random_configurations(model, 1, 6)[:, 0]
    data, gdata = model.createData(), collision.createData()
    pin.framesForwardKinematics(model, data, q)
    pin.updateGeometryPlacements(model, data, collision, gdata)
    poses = np.array(fk(q))
    for k in range(len(geoms)):
        r, p = pose.pose_from_column(poses[:, k])
        assert np.abs(r - gdata.oMg[k].rotation).max() <= FK_TOL
        assert np.abs(p - gdata.oMg[k].translation).max() <= FK_TOL


def test_unsupported_joint_is_named():
    model = pin.buildModelFromXML(JOINTS_URDF, pin.JointModelFreeFlyer())
    with pytest.raises(LgpError, match="root_joint.*JointModelFreeFlyer"):
        Kinematics(model)


def test_bad_frame_and_q_raise(point_xy):
    kin = Kinematics(point_xy[0])
    with pytest.raises(LgpError, match="no frame 'hand'"):
        kin.frame_pose(np.zeros(2), "hand")
    with pytest.raises(LgpError, match="expected \\(2, 1\\)"):
        kin.frame_pose(np.zeros(3), "gripper")
    with pytest.raises(LgpError, match="out of range"):
        kin.joint_pose(np.zeros(2), 7)


def test_compose_inverse_match_se3():
    a, b = pin.SE3.Random(), pin.SE3.Random()
    r, p = pose.compose(pose.se3_to_pose(a), pose.se3_to_pose(b))
    assert np.allclose(r, (a * b).rotation, atol=1e-14) and np.allclose(p, (a * b).translation, atol=1e-14)
    r, p = pose.inverse(pose.se3_to_pose(a))
    assert np.allclose(r, a.inverse().rotation, atol=1e-14)
    assert np.allclose(p, a.inverse().translation, atol=1e-14)
    sym = pose.compose((ca.DM(a.rotation), ca.DM(a.translation)), (ca.DM(b.rotation), ca.DM(b.translation)))
    assert np.allclose(np.array(sym[1]).ravel(), (a * b).translation, atol=1e-14)


def test_rot_z_numeric_and_symbolic():
    yaw = 0.7
    expected = pin.rpy.rpyToMatrix(0.0, 0.0, yaw)
    assert np.allclose(pose.rot_z(yaw), expected, atol=1e-15)
    y = ca.SX.sym("y")
    rz = ca.Function("rz", [y], [pose.rot_z(y)])
    assert np.allclose(np.array(rz(yaw)), expected, atol=1e-15)


def test_conversions_round_trip():
    m = pin.SE3.Random()
    xyzquat = pose.se3_to_xyzquat(m)
    assert xyzquat.shape == (7,) and np.isclose(np.linalg.norm(xyzquat[3:]), 1.0)
    assert np.allclose(pose.xyzquat_to_se3(xyzquat).homogeneous, m.homogeneous, atol=1e-14)
    identity = pose.xyzquat_to_se3([1, 2, 3, 0, 0, 0, 2.0])
    assert np.allclose(identity.rotation, np.eye(3)) and np.allclose(identity.translation, [1, 2, 3])
    h = pose.se3_to_matrix(m)
    assert h.shape == (4, 4) and np.allclose(pose.matrix_to_se3(h).homogeneous, h)
    column = pose.pose_column(pose.se3_to_pose(m))
    r, p = pose.pose_from_column(column)
    assert np.allclose(r, m.rotation) and np.allclose(p, m.translation)
    assert np.allclose(pose.pose_to_se3((r, p)).homogeneous, h)
    with pytest.raises(LgpError, match="quaternion"):
        pose.xyzquat_to_se3([0, 0, 0, 0, 0, 0, 0])
