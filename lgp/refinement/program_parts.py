"""Pieces of the trajectory program: robot kinematics per check point and object poses per mode.

Object b in mode m_j is either at rest, at a world pose P_b^j, or held by robot r with a
relative pose T_b^j = G_r(q_k)⁻¹ P_b^{j−1} fixed at the grasp keyframe k, so that its pose
at any point of the segment is G_r(q) T_b^j. At a release keyframe k, P_b^k = G_r(q_k) T_b^{k−1}.
At a handover keyframe k from robot r to robot s, T_b^k = G_s(q_k)⁻¹ G_r(q_k) T_b^{k−1}: the
object does not move while it changes hands.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import casadi as ca
import numpy as np

from lgp.geometry.pose import compose, inverse, pose_column, pose_from_column
from lgp.geometry.robot import Robot
from lgp.geometry.world import World
from lgp.modes.modes import Mode, Switch
from lgp.refinement.keyframes import Hand, Rows, grasp_rows, placement_rows, surface
from lgp.refinement.layout import CheckPoint, Layout


def gripper_function(robot: Robot) -> ca.Function:
    """q_r -> pose column of the robot's gripper frame."""
    return robot.kinematics.function([robot.gripper_frame])


class ObjectTrack:
    """Pose expressions of every movable object in every mode."""

    def __init__(self, world: World, layout: Layout, modes: list[Mode], switches: list[Switch | None],
                 gripper_column: Callable[[str, int], Any]):
        self.world, self.layout, self.modes, self.switches = world, layout, modes, switches
        self.gripper_column = gripper_column
        self.objects = [b.name for b in world.scene.objects]
        self.state: list[dict[str, tuple]] = [{b.name: ("rest", _column_of(b.pose))
                                               for b in world.scene.objects}]
        for k, sw in enumerate(switches, start=1):
            self.state.append(self._after(self.state[-1], sw, layout.keyframe(k)))

    def _after(self, before: dict[str, tuple], sw: Switch | None, point: int) -> dict[str, tuple]:
        after = dict(before)
        if sw is None:
            return after
        pose = self._pose_at(before[sw.object], point)
        if sw.taker is not None:
            grip = pose_from_column(self.gripper_column(sw.taker, point))
            after[sw.object] = ("held", sw.taker, pose_column(compose(inverse(grip), pose)))
        else:
            after[sw.object] = ("rest", pose_column(pose))
        return after

    def _pose_at(self, state: tuple, point: int) -> Any:
        """World pose (R, p) at path point `point` of an object in `state` (resting or held)."""
        if state[0] == "rest":
            return pose_from_column(state[1])
        return compose(pose_from_column(self.gripper_column(state[1], point)), pose_from_column(state[2]))

    def pose_matrix(self, obj: str, checks: list[CheckPoint],
                    gripper_matrix: Callable[[str, list[int]], Any]) -> Any:
        """12 × len(checks) pose columns of `obj` at every check point, built per mode with one
        mapped composition G_r(q) T_b for the held ones; `gripper_matrix(r, cs)` gives the
        gripper's pose columns at check points cs."""
        groups: dict[int, list[int]] = {}
        for c, check in enumerate(checks):
            groups.setdefault(check.segments[-1], []).append(c)
        blocks, order = [], []
        for j, cs in sorted(groups.items()):
            st = self.state[j][obj]
            if st[0] == "rest":
                blocks.append(ca.repmat(st[1], 1, len(cs)))
            else:
                grip = gripper_matrix(st[1], cs)
                blocks.append(_compose_fn().map(len(cs))(grip, ca.repmat(st[2], 1, len(cs))))
            order += cs
        full = ca.horzcat(*blocks)
        return full[:, np.argsort(order).tolist()]

    def keyframe_rows(self) -> Rows:
        """Grasp and placement constraints of every switch at its keyframe."""
        rows: Rows = []
        for k, sw in enumerate(self.switches, start=1):
            if sw is None:
                continue
            name = f"k{k}.{sw.action}"
            point = self.layout.keyframe(k)
            body = self.world.scene.body(sw.object)
            if sw.taker is not None:
                rows += self._grasp(name, sw, point, self.state[k - 1][sw.object])
            else:
                rows += self._placement(name, k, sw, body)
        return rows

    def _grasp(self, name: str, sw: Switch, point: int, before: tuple) -> Rows:
        """The taker's grasp rows; a handover giver's grasp holds by construction (the object
        keeps its pose relative to the giver's gripper since the giver took it)."""
        grip = pose_from_column(self.gripper_column(str(sw.taker), point))
        robot = self.world.robots[str(sw.taker)]
        hand = Hand(robot.spec.grasp_depth, robot.max_open, sw.grasps, bool(robot.finger_idx),
                    robot.palm_reach)
        body = self.world.scene.body(sw.object)
        return grasp_rows(name, sw.grasp, grip, body, self._pose_at(before, point), hand)

    def _placement(self, name: str, k: int, sw: Switch, body: Any) -> Rows:
        surf = surface(self.world.scene, sw.support or "")
        frame: Any = (ca.DM.eye(3), ca.DM.zeros(3, 1))
        if surf.body is not None:
            st = self.state[k].get(surf.body)
            frame = pose_from_column(st[1] if st else _column_of(self.world.scene.body(surf.body).pose))
        obj = pose_from_column(self.state[k][sw.object][1])
        return placement_rows(name, sw.placement, body, obj, frame, surf)


_COMPOSE: list[ca.Function] = []


def _compose_fn() -> ca.Function:
    """(a, b) pose columns -> pose column of a·b, built once."""
    if not _COMPOSE:
        a, b = ca.SX.sym("a", 12), ca.SX.sym("b", 12)
        product = pose_column(compose(pose_from_column(a), pose_from_column(b)))
        _COMPOSE.append(ca.Function("compose", [a, b], [product]))
    return _COMPOSE[0]


def _column_of(h: np.ndarray) -> Any:
    return ca.DM(pose_column((h[:3, :3], h[:3, 3])))
