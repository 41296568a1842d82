"""How far any point of a robot's bodies can move for a joint step: the bound that lets the
dense sweep skip a pair while it cannot have come closer than the distance already known.

For a chain of revolute and prismatic joints, a point at most R from every revolute axis
moves at most R·Σ|Δq_revolute| + Σ|Δq_prismatic| for a straight joint-space step Δq, with R
bounded by the sum of the joint offsets plus the farthest geometry (or held object) beyond
its joint. Other joint types get no bound (the sweep then checks every sample).
"""

from __future__ import annotations

import numpy as np

from lgp.geometry.world import World


def shape_reach(shape) -> float:  # type: ignore[no-untyped-def]
    """Distance from a shape's own frame to its farthest point (its local AABB's sphere)."""
    shape.computeLocalAABB()
    return float(np.linalg.norm(shape.aabb_center) + shape.aabb_radius)


class MotionBound:
    """Per robot: q indices of revolute and prismatic joints and the reach R of its bodies."""

    def __init__(self, world: World) -> None:
        self.world = world
        self.revolute: dict[str, np.ndarray] = {}
        self.prismatic: dict[str, np.ndarray] = {}
        self.chain: dict[str, float] = {}
        self.reach: dict[str, float] = {}
        for name, robot in world.robots.items():
            self._analyse(name, robot)

    def _analyse(self, name: str, robot) -> None:  # type: ignore[no-untyped-def]
        model, start = robot.model, self.world.q_slices[name].start
        rev, pri, bounded = [], [], True
        for j in range(1, model.njoints):
            kind, iq = model.joints[j].shortname(), start + model.joints[j].idx_q
            if kind.startswith("JointModelR") and model.joints[j].nq == 1:
                rev.append(iq)
            elif kind.startswith("JointModelP") and model.joints[j].nq == 1:
                pri.append(iq)
            else:
                bounded = False
        self.revolute[name], self.prismatic[name] = np.array(rev, int), np.array(pri, int)
        self.chain[name] = sum(float(np.linalg.norm(model.jointPlacements[j].translation)) for j in range(1, model.njoints))
        geoms = [float(np.linalg.norm(g.placement.translation)) + shape_reach(g.geometry)
                 for g in robot.geometry.geometryObjects]
        self.reach[name] = self.chain[name] + max(geoms, default=0.0) if bounded else np.inf

    def holding(self, robot: str, offset: float) -> float:
        """Reach with a held body whose farthest point lies `offset` from the gripper frame."""
        grip = self.world.robots[robot].model.frames[self.world.robots[robot].gripper_frame].placement
        return max(self.reach[robot], self.chain[robot] + float(np.linalg.norm(grip.translation)) + offset)

    def step(self, robot: str, dq: np.ndarray, reach: float) -> float:
        """Largest displacement [m] of a point within `reach` of the axes for joint step dq."""
        rev = float(np.abs(dq[self.revolute[robot]]).sum()) if self.revolute[robot].size else 0.0
        pri = float(np.abs(dq[self.prismatic[robot]]).sum()) if self.prismatic[robot].size else 0.0
        return reach * rev + pri if rev else pri
