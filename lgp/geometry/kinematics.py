"""Forward kinematics of a Pinocchio model as CasADi expressions.

The PyPI ``pin`` wheel has no ``pinocchio.casadi``, so the kinematic tree is walked here:
for joint ``j`` with parent ``λ(j)``

    oMi[j] = oMi[λ(j)] * jointPlacements[j] * X_J(q)          (world <- joint j)
    oMf[f] = oMi[parentJoint(f)] * frames[f].placement          (world <- frame f)

where ``X_J(q)`` is the joint motion.  Supported joints (Pinocchio short names):

* revolute ``JointModelRX/RY/RZ`` and ``JointModelRevoluteUnaligned``: rotation by
  ``θ = q[idx_q]`` [rad] about the (unit) axis;
* continuous ``JointModelRUBX/RUBY/RUBZ`` and ``JointModelRevoluteUnboundedUnaligned``:
  ``q[idx_q : idx_q + 2] = (cos θ, sin θ)`` (used as given, not renormalised, like Pinocchio);
* prismatic ``JointModelPX/PY/PZ`` and ``JointModelPrismaticUnaligned``: translation by
  ``q[idx_q]`` [m] along the axis;
* fixed joints, which Pinocchio folds into frames.

Poses are ``(R, p)`` (see :mod:`lgp.geometry.pose`); positions in [m].
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import casadi as ca
import numpy as np
import pinocchio as pin

from lgp.errors import LgpError
from lgp.geometry.pose import Pose, compose, pose_column

_AXES = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}
_REVOLUTE_UNALIGNED = "JointModelRevoluteUnaligned"
_CONTINUOUS_UNALIGNED = "JointModelRevoluteUnboundedUnaligned"
_PRISMATIC_UNALIGNED = "JointModelPrismaticUnaligned"
_SUPPORTED = (
    [f"JointModelR{a}" for a in _AXES]
    + [f"JointModelRUB{a}" for a in _AXES]
    + [f"JointModelP{a}" for a in _AXES]
    + [_REVOLUTE_UNALIGNED, _CONTINUOUS_UNALIGNED, _PRISMATIC_UNALIGNED]
)

FrameRef = str | int
"""A frame name or a frame id of the model."""


def _se3_pose(m: pin.SE3) -> Pose:
    """Constant pose of a Pinocchio SE3 as casadi DM ``(R 3x3, p 3x1)``."""
    return ca.DM(np.array(m.rotation)), ca.DM(np.array(m.translation).reshape(3, 1))


def _skew(u: np.ndarray) -> np.ndarray:
    """``[u]x`` such that ``[u]x v = u × v``."""
    return np.array([[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]])


def _axis_rotation(axis: np.ndarray, c: Any, s: Any) -> Any:
    """Rodrigues: ``R = c I + s [u]x + (1 - c) u u^T`` for unit axis u, c = cos θ, s = sin θ."""
    u = axis / np.linalg.norm(axis)
    return c * ca.DM.eye(3) + s * ca.DM(_skew(u)) + (1 - c) * ca.DM(np.outer(u, u))


def _aligned_rotation(letter: str, c: Any, s: Any) -> Any:
    """Elementary rotation about x, y or z with ``c = cos θ``, ``s = sin θ``."""
    rows = {
        "X": [[1, 0, 0], [0, c, -s], [0, s, c]],
        "Y": [[c, 0, s], [0, 1, 0], [-s, 0, c]],
        "Z": [[c, -s, 0], [s, c, 0], [0, 0, 1]],
    }[letter]
    return ca.vertcat(*[ca.horzcat(*row) for row in rows])


class Kinematics:
    """Symbolic forward kinematics of a fixed-base Pinocchio model with 1-dof joints.

    ``q`` is a casadi column (SX, MX or DM) of size ``model.nq`` in Pinocchio's
    configuration layout.  Raises :class:`LgpError` at construction for unsupported joints.
    """

    def __init__(self, model: pin.Model) -> None:
        self.model = model
        self._kinds = [self._joint_kind(j) for j in range(model.njoints)]
        self._functions: dict[tuple, ca.Function] = {}

    @property
    def nq(self) -> int:
        """Size of the configuration vector."""
        return int(self.model.nq)

    def _joint_kind(self, j: int) -> str:
        """Short name of joint j, checked against the supported set (joint 0 is the universe)."""
        if j == 0:
            return "universe"
        kind = str(self.model.joints[j].shortname())
        if kind not in _SUPPORTED:
            raise LgpError(
                f"Kinematics: joint '{self.model.names[j]}' has unsupported type {kind}; "
                f"supported: revolute, continuous, prismatic (aligned or not) and fixed"
            )
        return kind

    def frame_id(self, frame: FrameRef) -> int:
        """Id of a frame given by name or id; LgpError if there is no such frame."""
        if isinstance(frame, (int, np.integer)):
            if not 0 <= int(frame) < self.model.nframes:
                raise LgpError(f"Kinematics: frame id {frame} out of range [0, {self.model.nframes})")
            return int(frame)
        if not self.model.existFrame(frame):
            raise LgpError(f"Kinematics: model '{self.model.name}' has no frame '{frame}'")
        return int(self.model.getFrameId(frame))

    def motion_subspace(self, j: int) -> np.ndarray:
        """Joint j's motion subspace ``S = [v; ω]`` (6,), joint frame: ``[axis; 0]`` (prismatic)
        or ``[0; axis]`` (revolute, continuous); constant for the supported joints."""
        joint = self.model.joints[j]
        data = joint.createData()
        joint.calc(data, pin.neutral(self.model))
        return np.array(data.S, dtype=float).reshape(6)

    def _axis(self, j: int) -> np.ndarray:
        """Axis of an unaligned joint (joint frame), read from its motion subspace (the binding
        of RevoluteUnboundedUnaligned has no ``.axis``, so S is used for every kind)."""
        motion = self.motion_subspace(j)
        return motion[:3] if self._kinds[j] == _PRISMATIC_UNALIGNED else motion[3:]

    def joint_motion(self, q: Any, j: int) -> Pose:
        """Joint motion ``X_J(q)`` of joint j (parent-joint-placement frame <- joint frame)."""
        kind, i = self._kinds[j], int(self.model.idx_qs[j])
        eye, zero = ca.DM.eye(3), ca.DM.zeros(3, 1)
        if kind.startswith("JointModelRUB"):
            return _aligned_rotation(kind[-1], q[i], q[i + 1]), zero
        if kind.startswith("JointModelR") and len(kind) == len("JointModelRX"):
            return _aligned_rotation(kind[-1], ca.cos(q[i]), ca.sin(q[i])), zero
        if kind.startswith("JointModelP") and len(kind) == len("JointModelPX"):
            return eye, ca.DM(_AXES[kind[-1]]) * q[i]
        if kind == _REVOLUTE_UNALIGNED:
            return _axis_rotation(self._axis(j), ca.cos(q[i]), ca.sin(q[i])), zero
        if kind == _CONTINUOUS_UNALIGNED:
            return _axis_rotation(self._axis(j), q[i], q[i + 1]), zero
        if kind == _PRISMATIC_UNALIGNED:
            return eye, ca.DM(self._axis(j)) * q[i]
        raise LgpError(f"Kinematics: joint {j} has no motion (kind {kind})")

    def _check_q(self, q: Any) -> Any:
        """Column q of size nq (numpy arrays become DM)."""
        if isinstance(q, (np.ndarray, list, tuple)):
            q = ca.DM(np.asarray(q, dtype=float).reshape(-1, 1))
        if q.shape != (self.nq, 1):
            raise LgpError(f"Kinematics: q has shape {q.shape}, expected ({self.nq}, 1)")
        return q

    def joint_poses(self, q: Any) -> list[Pose]:
        """World poses ``oMi`` of every joint (0 = the universe), the chain computed once."""
        poses = self._joint_poses(self._check_q(q), list(range(self.model.njoints)))
        return [poses[j] for j in range(self.model.njoints)]

    def _joint_poses(self, q: Any, joints: Sequence[int]) -> dict[int, Pose]:
        """World poses of the given joints and their ancestors, each computed once."""
        poses: dict[int, Pose] = {0: (ca.DM.eye(3), ca.DM.zeros(3, 1))}
        for j in sorted(set(self._ancestors(joints))):
            local = compose(_se3_pose(self.model.jointPlacements[j]), self.joint_motion(q, j))
            poses[j] = compose(poses[int(self.model.parents[j])], local)
        return poses

    def _ancestors(self, joints: Sequence[int]) -> list[int]:
        """Joints and all their ancestors except the universe (parents have smaller ids)."""
        out: list[int] = []
        for j in joints:
            while j > 0:
                out.append(j)
                j = int(self.model.parents[j])
        return out

    def joint_pose(self, q: Any, joint_id: int) -> Pose:
        """World pose ``oMi`` of joint ``joint_id`` as casadi ``(R 3x3, p 3x1 [m])``."""
        if not 0 <= joint_id < self.model.njoints:
            raise LgpError(f"Kinematics: joint id {joint_id} out of range [0, {self.model.njoints})")
        return self._joint_poses(self._check_q(q), [joint_id])[joint_id]

    def frame_pose(self, q: Any, frame: FrameRef) -> Pose:
        """World pose ``oMf`` of a frame (name or id) as casadi ``(R 3x3, p 3x1 [m])``."""
        return self.frame_poses(q, [frame])[0]

    def frame_poses(
        self, q: Any, frames: Sequence[FrameRef], offsets: Sequence[pin.SE3 | None] | None = None
    ) -> list[Pose]:
        """World poses ``oMf * offset`` of several frames, sharing the kinematic chain."""
        q = self._check_q(q)
        ids = [self.frame_id(f) for f in frames]
        offsets = [None] * len(ids) if offsets is None else list(offsets)
        if len(offsets) != len(ids):
            raise LgpError(f"Kinematics: {len(offsets)} offsets for {len(ids)} frames")
        joints = self._joint_poses(q, [int(self.model.frames[f].parentJoint) for f in ids])
        out = []
        for f, offset in zip(ids, offsets):
            frame = self.model.frames[f]
            local = frame.placement if offset is None else frame.placement * offset
            out.append(compose(joints[int(frame.parentJoint)], _se3_pose(local)))
        return out

    def geometry_frame(self, geometry: pin.GeometryObject) -> tuple[int, pin.SE3]:
        """``(frame id, offset)`` with ``oMg = oMf[frame] * offset`` for a pinocchio GeometryObject.

        Pinocchio stores ``geometry.placement`` in the parent *joint* frame, so
        ``offset = frames[parentFrame].placement^-1 * geometry.placement``.
        """
        frame = self.model.frames[int(geometry.parentFrame)]
        if int(frame.parentJoint) != int(geometry.parentJoint):
            raise LgpError(
                f"Kinematics: geometry '{geometry.name}' has parent joint {geometry.parentJoint} "
                f"but its parent frame '{frame.name}' hangs on joint {frame.parentJoint}"
            )
        return int(geometry.parentFrame), frame.placement.inverse() * geometry.placement

    def function(
        self, frames: Sequence[FrameRef], offsets: Sequence[pin.SE3 | None] | None = None
    ) -> ca.Function:
        """Cached casadi Function ``q (nq x 1) -> P (12 x K)`` for K frames.

        Column k of P is the pose column ``[vec(R_k) column-major (9); p_k (3) [m]]`` of
        ``oMf[frames[k]] * offsets[k]`` (offset = a constant pose in the frame, e.g. a
        collision geometry placement; None = identity).  Use ``.map(N)`` over waypoints.
        """
        ids = tuple(self.frame_id(f) for f in frames)
        key = (ids, None if offsets is None else tuple(_offset_key(o) for o in offsets))
        if key not in self._functions:
            q = ca.SX.sym("q", self.nq)
            poses = self.frame_poses(q, list(ids), offsets)
            columns = ca.horzcat(*[pose_column(pose) for pose in poses]) if poses else ca.SX(12, 0)
            self._functions[key] = ca.Function("fk", [q], [columns], ["q"], ["P"])
        return self._functions[key]


def _offset_key(offset: pin.SE3 | None) -> bytes | None:
    """Hashable identity of an offset pose (its homogeneous matrix bytes)."""
    return None if offset is None else np.array(offset.homogeneous).tobytes()
