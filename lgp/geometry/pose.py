"""Rigid poses as (R, p) pairs: composition, inverse, yaw rotations, and conversions.

A pose ``(R, p)`` maps a point ``x`` given in the child frame to the parent frame as
``R x + p`` (R a 3x3 rotation, p a translation [m]).  The algebra functions work for
casadi matrices (SX, MX, DM) and for numpy arrays alike; the conversion functions are
numpy/pinocchio only.

The *pose column* is the 12-vector ``[vec(R) column-major (9); p (3)]`` used by
:class:`lgp.geometry.kinematics.Kinematics` and :class:`lgp.geometry.distance.PairDistances`.
"""

from __future__ import annotations

from typing import Any

import casadi as ca
import numpy as np
import pinocchio as pin

from lgp.errors import LgpError

Pose = tuple[Any, Any]
"""(R 3x3, p 3x1 or (3,)) of casadi matrices or numpy arrays."""


def compose(a: Pose, b: Pose) -> Pose:
    """Return ``a * b``: ``(R_a R_b, R_a p_b + p_a)``."""
    r_a, p_a = a
    r_b, p_b = b
    return r_a @ r_b, r_a @ p_b + p_a


def inverse(a: Pose) -> Pose:
    """Return ``a^-1``: ``(R^T, -R^T p)``."""
    r, p = a
    return r.T, -(r.T @ p)


def rot_z(yaw: Any) -> Any:
    """Rotation about z by ``yaw`` [rad]: ``[[c, -s, 0], [s, c, 0], [0, 0, 1]]``.

    A float gives a numpy array; a casadi scalar gives a casadi matrix of its type.
    """
    if isinstance(yaw, (ca.SX, ca.MX, ca.DM)):
        c, s = ca.cos(yaw), ca.sin(yaw)
        # casadi's stubs overload horzcat per matrix type and take no union of them
        return ca.vertcat(ca.horzcat(c, -s, 0), ca.horzcat(s, c, 0), ca.horzcat(0, 0, 1))  # type: ignore[arg-type]
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def pose_column(pose: Pose) -> Any:
    """Pack ``(R, p)`` into the 12-vector ``[vec(R) column-major; p]`` (casadi or numpy (12,))."""
    r, p = pose
    if isinstance(r, np.ndarray) and isinstance(p, np.ndarray):
        return np.concatenate([r.reshape(9, order="F"), p.reshape(3)])
    return ca.vertcat(ca.reshape(r, 9, 1), p)


def pose_from_column(column: Any) -> Pose:
    """Unpack a 12-vector ``[vec(R) column-major; p]`` into ``(R, p)``."""
    if isinstance(column, np.ndarray):
        flat = column.reshape(12)
        return flat[:9].reshape(3, 3, order="F"), flat[9:].copy()
    return ca.reshape(column[:9], 3, 3), column[9:12]


def se3_to_pose(m: pin.SE3) -> Pose:
    """Pinocchio SE3 -> numpy ``(R (3,3), p (3,))``."""
    return np.array(m.rotation), np.array(m.translation)


def pose_to_se3(pose: Pose) -> pin.SE3:
    """Numpy ``(R, p)`` -> pinocchio SE3."""
    r, p = pose
    return pin.SE3(np.asarray(r, dtype=float), np.asarray(p, dtype=float).reshape(3))


def se3_to_matrix(m: pin.SE3) -> np.ndarray:
    """Pinocchio SE3 -> homogeneous 4x4 ``[[R, p], [0, 1]]``."""
    return np.array(m.homogeneous)


def matrix_to_se3(h: np.ndarray) -> pin.SE3:
    """Homogeneous 4x4 ``[[R, p], [0, 1]]`` -> pinocchio SE3."""
    h = np.asarray(h, dtype=float)
    return pin.SE3(h[:3, :3].copy(), h[:3, 3].copy())


def se3_to_xyzquat(m: pin.SE3) -> np.ndarray:
    """Pinocchio SE3 -> ``[x, y, z [m], qx, qy, qz, qw]`` (unit quaternion, scalar last)."""
    return np.array(pin.SE3ToXYZQUAT(m)).reshape(7)


def xyzquat_to_se3(xyzquat: Any) -> pin.SE3:
    """``[x, y, z [m], qx, qy, qz, qw]`` -> pinocchio SE3 (the quaternion is normalised)."""
    v = np.asarray(xyzquat, dtype=float).reshape(7).copy()
    norm = np.linalg.norm(v[3:])
    if norm == 0.0:
        raise LgpError("xyzquat_to_se3: the quaternion [qx, qy, qz, qw] is zero")
    v[3:] /= norm
    return pin.XYZQUATToSE3(v)
