"""World placements and Jacobian columns of a robot's joints at many configurations at once.

For configuration q, joint j's world placement is ``oMi[j] = (R, p)`` and coordinate k of q
has the world-frame Jacobian column ``(v_k, ω_k)``: the velocity of the world origin and the
angular velocity per unit q̇_k, from the motion subspace S of the joint j that owns k,
``ω_k = R_j S_ω``, ``v_k = R_j S_v + p_j × ω_k`` (Pinocchio's ``computeJointJacobians``, per
coordinate of q rather than of velocity: a continuous joint's (cos θ, sin θ) moves as the
rotation by θ = atan2(s, c), ∂θ/∂q = (−s, c)/(c² + s²)). A point w fixed to a joint moves by
``∂w/∂q_k = v_k + ω_k × w`` for every coordinate k in that joint's support (the joints from the
root to it, `support`); the other columns do not move it.

The expressions are the CasADi kinematics walked from the model (lgp.geometry.kinematics),
mapped over the configurations and evaluated on numpy buffers: one call for all of them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import casadi as ca
import numpy as np

from lgp.geometry.pose import pose_column

if TYPE_CHECKING:
    from lgp.geometry.kinematics import Kinematics


@dataclass
class JointStates:
    """Per configuration c and joint j: rotation ``R[c, j]`` (3, 3), origin ``p[c, j]`` (3,) [m];
    Jacobian columns ``jv[c]`` (3, nq) and ``jw[c]`` (3, nq)."""

    R: np.ndarray
    p: np.ndarray
    jv: np.ndarray
    jw: np.ndarray


class NumericFunction:
    """A casadi Function evaluated on numpy buffers (no DM conversions: ~0.2 µs a call
    instead of ~30 µs); outputs are returned as their nonzeros (column-major if dense)."""

    def __init__(self, fn: ca.Function) -> None:
        self.fn = fn
        self.buffer, self._eval = fn.buffer()
        self.inputs = [np.zeros(fn.nnz_in(i)) for i in range(fn.n_in())]
        self.outputs = [np.zeros(fn.nnz_out(i)) for i in range(fn.n_out())]
        # casadi's stubs add a size argument that the binding does not take (it reads the view's)
        for i, a in enumerate(self.inputs):
            self.buffer.set_arg(i, a.data)  # type: ignore[call-arg]
        for i, a in enumerate(self.outputs):
            self.buffer.set_res(i, a.data)  # type: ignore[call-arg]

    def __call__(self, *args: np.ndarray) -> list[np.ndarray]:
        for buf, a in zip(self.inputs, args):
            buf[:] = np.ravel(a, order="F")
        self._eval()
        return [o.copy() for o in self.outputs]


class JointFrames:
    """Evaluates every joint's placement and the Jacobian columns of one robot model."""

    def __init__(self, kinematics: Kinematics) -> None:
        self.model = kinematics.model
        self.njoints = int(self.model.njoints)
        self.nq = int(self.model.nq)
        self.support = self._support_masks()
        q = ca.SX.sym("q", self.nq)
        poses = kinematics.joint_poses(q)
        table = ca.horzcat(*[pose_column(p) for p in poses])
        columns = self._columns(q, poses, kinematics)
        self._one = ca.Function("joint_frames", [q], [ca.densify(table), ca.densify(columns)])
        self._mapped: dict[int, NumericFunction] = {}

    def _support_masks(self) -> np.ndarray:
        """(njoints, nq) bool: coordinate k moves joint j's frame (k belongs to j or an ancestor)."""
        m = self.model
        mask = np.zeros((self.njoints, self.nq), dtype=bool)
        for j in range(1, self.njoints):
            for a in m.supports[j]:
                if a > 0:
                    mask[j, m.idx_qs[a]:m.idx_qs[a] + m.nqs[a]] = True
        return mask

    def _columns(self, q: ca.SX, poses: list, kinematics: Kinematics) -> ca.SX:
        """(6, nq) world Jacobian columns (v_k; ω_k), from each joint's motion subspace S
        (joint frame, constant for the supported joints): ω = R S_ω, v = R S_v + p × ω."""
        cols = []
        for j in range(1, self.njoints):
            motion = kinematics.motion_subspace(j)
            r, p = poses[j]
            omega = r @ ca.DM(motion[3:])
            column = ca.vertcat(r @ ca.DM(motion[:3]) + ca.cross(p, omega), omega)
            iq = int(self.model.idx_qs[j])
            if int(self.model.nqs[j]) == 2:  # continuous: q = (cos θ, sin θ), ∂θ/∂q = (−s, c) / (c² + s²)
                c, s = q[iq], q[iq + 1]
                cols += [-s / (c * c + s * s) * column, c / (c * c + s * s) * column]
            else:
                cols.append(column)
        return ca.horzcat(*cols) if cols else ca.SX(6, 0)

    def evaluate(self, q: np.ndarray) -> JointStates:
        """Placements and Jacobian columns at every row of q (C, nq)."""
        c = q.shape[0]
        if c not in self._mapped:
            self._mapped[c] = NumericFunction(self._one.map(c))
        table, cols = self._mapped[c](q.T)
        table = table.reshape(c, self.njoints, 12)
        rot = table[:, :, :9].reshape(c, self.njoints, 3, 3).transpose(0, 1, 3, 2)
        cols = cols.reshape(c, self.nq, 6).transpose(0, 2, 1)
        return JointStates(rot, table[:, :, 9:], cols[:, :3], cols[:, 3:])
