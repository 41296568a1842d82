"""lgp.geometry.joint_frames against Pinocchio: joint placements (oMi) and world Jacobian
columns (computeJointJacobians, per coordinate of q: for a continuous joint's (cos, sin) pair
through ∂θ/∂q = (−s, c)/(c² + s²)), on the Panda and on a zoo of joint types; the support
masks say which coordinates move which joint."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from test_kinematics import JOINTS_URDF, random_configurations

from lgp.geometry.joint_frames import JointFrames
from lgp.geometry.kinematics import Kinematics


def _pinocchio_q_columns(model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
    """(6, nq) world Jacobian columns per coordinate of q from Pinocchio's per-velocity ones."""
    jv = pin.computeJointJacobians(model, data, q)
    out = np.zeros((6, model.nq))
    for j in range(1, model.njoints):
        iq, iv = model.idx_qs[j], model.idx_vs[j]
        if model.nqs[j] == 2:  # continuous: q = (cos θ, sin θ)
            c, s = q[iq], q[iq + 1]
            out[:, iq], out[:, iq + 1] = -s / (c * c + s * s) * jv[:, iv], c / (c * c + s * s) * jv[:, iv]
        else:
            out[:, iq] = jv[:, iv]
    return out


def _check(model: pin.Model, seed: int) -> None:
    frames = JointFrames(Kinematics(model))
    q = random_configurations(model, 20, seed).T
    st = frames.evaluate(q)
    data = model.createData()
    for c in range(q.shape[0]):
        cols = _pinocchio_q_columns(model, data, q[c])
        for j in range(model.njoints):
            assert np.abs(st.R[c, j] - data.oMi[j].rotation).max() < 1e-12
            assert np.abs(st.p[c, j] - data.oMi[j].translation).max() < 1e-12
        assert np.abs(np.vstack([st.jv[c], st.jw[c]]) - cols).max() < 1e-12


def test_panda_joint_frames_match_pinocchio(panda) -> None:  # type: ignore[no-untyped-def]
    _check(panda[0], 1)


def test_joint_zoo_frames_match_pinocchio() -> None:
    _check(pin.buildModelFromXML(JOINTS_URDF), 2)


def test_support_masks_are_the_ancestors(panda) -> None:  # type: ignore[no-untyped-def]
    model = panda[0]
    masks = JointFrames(Kinematics(model)).support
    for j in range(1, model.njoints):
        ancestors = {a for a in model.supports[j] if a > 0}
        assert {int(k) for k in np.flatnonzero(masks[j])} == {int(model.idx_qs[a]) for a in ancestors}
    assert not masks[0].any()
