"""How far any point of a body can move for a joint step: the bound that lets the dense sweep
skip a pair while it cannot have come closer than the distance already known, and bound its
distance between samples.

A point of a body hanging on joint j moves, for a straight joint-space step Δq, at most
R·Σ|Δq_i| over the revolute joints i that support j plus Σ|Δq_i| over the prismatic ones,
with R the sum of the joint offsets from the root to j plus the farthest point of the body
beyond j (its geometry, or the object the gripper holds). Other joint types get no bound
(the sweep then checks every sample).
"""

from __future__ import annotations

import coal
import numpy as np

from lgp.geometry.robot import Robot
from lgp.geometry.world import World


def shape_reach(shape: coal.CollisionGeometry) -> float:
    """Distance from a shape's own frame to its farthest point (its local AABB's sphere)."""
    shape.computeLocalAABB()
    return float(np.linalg.norm(shape.aabb_center) + shape.aabb_radius)


class _Chain:
    """One robot: per joint, which q entries move it (revolute, prismatic) and its offset sum."""

    def __init__(self, robot: Robot, start: int, nq: int) -> None:
        model = robot.model
        self.rev = np.zeros((model.njoints, nq))
        self.pri = np.zeros((model.njoints, nq))
        self.length = np.zeros(model.njoints)
        self.bounded = np.ones(model.njoints, dtype=bool)
        for j in range(1, model.njoints):
            for k in list(model.supports[j])[1:]:
                joint = model.joints[k]
                kind, iq, nq_k = joint.shortname(), start + joint.idx_q, joint.nq
                if kind.startswith("JointModelR") and nq_k == 1:
                    self.rev[j, iq] = 1.0
                elif kind.startswith("JointModelP") and nq_k == 1:
                    self.pri[j, iq] = 1.0
                else:  # no bound: any motion of this joint makes the body's bound infinite
                    self.rev[j, iq:iq + nq_k] = 1.0
                    self.bounded[j] = False
                self.length[j] += float(np.linalg.norm(model.jointPlacements[k].translation))


class MotionBound:
    """Motion bounds of every robot body (its collision geometries, its gripper and what it holds)."""

    def __init__(self, world: World) -> None:
        self.world = world
        self.chains = {n: _Chain(r, world.q_slices[n].start, world.nq) for n, r in world.robots.items()}
        self.links = {n: [(int(g.parentJoint),
                           float(np.linalg.norm(g.placement.translation)) + shape_reach(g.geometry))
                          for g in r.geometry.geometryObjects] for n, r in world.robots.items()}
        self.grippers = {}
        for n, r in world.robots.items():
            frame = r.model.frames[r.gripper_frame]
            self.grippers[n] = (int(frame.parentJoint), float(np.linalg.norm(frame.placement.translation)))

    def body_rows(self, refs: list[tuple], holder: dict[str, str], offsets: dict[str, float]) -> BodyMotion:
        """The bounds of many bodies at once (links, held objects; anything else does not move)."""
        nq = self.world.nq
        rev, pri, scale = np.zeros((len(refs), nq)), np.zeros((len(refs), nq)), np.zeros(len(refs))
        for i, ref in enumerate(refs):
            robot = ref[1] if ref[0] == "link" else holder.get(ref[1]) if ref[0] == "object" else None
            if robot is None:
                continue
            joint, reach = self.links[robot][ref[2]] if ref[0] == "link" else self.grippers[robot]
            reach += 0.0 if ref[0] == "link" else offsets[ref[1]]
            chain = self.chains[robot]
            rev[i], pri[i] = chain.rev[joint], chain.pri[joint]
            scale[i] = chain.length[joint] + reach if chain.bounded[joint] else np.inf
        return BodyMotion(rev, pri, scale)

    def link(self, robot: str, index: int, dq: np.ndarray) -> float:
        """Largest displacement [m] of a point of collision geometry `index` for the step dq."""
        return float(self.body_rows([("link", robot, index)], {}, {})(dq)[0])

    def held(self, robot: str, offset: float, dq: np.ndarray) -> float:
        """The same for a body held by the robot's gripper, reaching `offset` beyond the gripper frame."""
        return float(self.body_rows([("object", "held")], {"held": robot}, {"held": offset})(dq)[0])


class BodyMotion:
    """Vectorised bounds: displacement_i = scale_i · rev_i·|dq| + pri_i·|dq| for each body i."""

    def __init__(self, rev: np.ndarray, pri: np.ndarray, scale: np.ndarray) -> None:
        self.rev, self.pri, self.scale = rev, pri, scale

    def __call__(self, dq: np.ndarray) -> np.ndarray:
        a = np.abs(dq)
        r = self.rev @ a
        with np.errstate(invalid="ignore"):
            out: np.ndarray = np.where(r > 0, self.scale * r, 0.0) + self.pri @ a
        return out
