"""World poses of robot geometries and gripper frames, from Pinocchio's own kinematics (not
the CasADi expressions the program used)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from lgp.geometry.world import World

if TYPE_CHECKING:
    from lgp.geometry.distance import PairDistance


class Poser:
    """Pinocchio data of every robot of a world, updated to one configuration q at a time;
    `pair_distances` keeps the coal solvers of the pairs met (lgp.verify.motion)."""

    def __init__(self, world: World) -> None:
        import pinocchio as pin

        self.pin, self.world = pin, world
        self.data = {n: (r.model.createData(), r.geometry.createData()) for n, r in world.robots.items()}
        self.pair_distances: dict[tuple, PairDistance] = {}

    def update(self, q: np.ndarray) -> None:
        for name, robot in self.world.robots.items():
            data, gdata = self.data[name]
            qr = q[self.world.q_slices[name]]
            self.pin.framesForwardKinematics(robot.model, data, qr)
            self.pin.updateGeometryPlacements(robot.model, data, robot.geometry, gdata)

    def gripper(self, robot: str) -> np.ndarray:
        """4x4 world pose of the robot's gripper frame."""
        data = self.data[robot][0]
        return np.array(data.oMf[self.world.robots[robot].gripper_frame].homogeneous)

    def link(self, robot: str, index: int) -> np.ndarray:
        """4x4 world pose of collision geometry `index` of the robot."""
        return np.array(self.data[robot][1].oMg[index].homogeneous)
