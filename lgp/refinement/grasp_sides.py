"""Keyframe starts on the other sides of a grasp (issue 9's IK-sampled starts).

A grasp row that admits several sides (a top grasp closing across the x or the y faces, a side
grasp from any face) is a disjunction the keyframe program meets by the side its start is
nearest to: IPOPT does not turn the hand a quarter turn to get its fingers out of a
neighbour. A side start turns it: at every keyframe the robot holds the object (grasp to
release), the hand is turned by θ about the object's vertical axis, the object kept where it
is, and Pinocchio's IK (lgp.geometry.inverse_kinematics) finds the joints. The keyframe
program solves from there. The turns are the object's symmetries of the grasp: a quarter
turn either way and a half turn.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from lgp.geometry.inverse_kinematics import gripper_pose, solve_ik
from lgp.geometry.world import World
from lgp.modes.modes import Mode, Switch

#: turns [rad] of the hand about the held object's vertical axis, in the order tried, per grasp
#: kind: a top grasp has one other side (the fingers across the other faces; a quarter turn
#: either way, the first IK reaches: the hand is symmetric under a half turn), a side grasp three
#: (the other faces); a point grasp holds at any angle already
TURNS = {"top": (np.pi / 2, -np.pi / 2), "side": (np.pi / 2, -np.pi / 2, np.pi), "point": ()}
#: of the turns, how many starts a grasp kind gets
SIDES = {"top": 1, "side": 3, "point": 0}
#: an IK answer this far [m and rad, the SE(3) log norm] from its target is no start
SIDE_REACH = 1e-2


@dataclass(frozen=True)
class Hold:
    """Robot `robot` holds `object` with a `kind` grasp at keyframes `keyframes` (the grasp's
    to the release's)."""

    robot: str
    object: str
    kind: str
    keyframes: tuple[int, ...]


def hold_at(switches: list[Switch | None], modes: list[Mode], keyframe: int) -> Hold | None:
    """The hold a grasp, release or handover switch at `keyframe` (k ≥ 1) belongs to: the
    taker's for a grasp or handover, the leaver's for a release. None for no switch."""
    sw = switches[keyframe - 1]
    if sw is None:
        return None
    robot = sw.taker if sw.taker is not None else sw.leaver
    assert robot is not None, sw

    def holds(k: int) -> bool:  # the robot's hand is on the object at keyframe k
        before = modes[max(k - 1, 0)].holder(sw.object)
        return robot in (before, modes[k].holder(sw.object))

    first, last = keyframe, keyframe
    while first > 1 and holds(first - 1):
        first -= 1
    while last + 1 < len(modes) and holds(last + 1):
        last += 1
    held = modes[keyframe] if modes[keyframe].holder(sw.object) == robot else modes[keyframe - 1]
    return Hold(robot, sw.object, held.grasp(sw.object), tuple(range(first, last + 1)))


def side_starts(world: World, hold: Hold, q: np.ndarray, frames: dict[str, np.ndarray]) -> list[np.ndarray]:
    """Keyframe starts (T+1, nq) with the hold's hand turned by the TURNS of its grasp kind about
    its object's vertical axis at every keyframe of the hold, from keyframes q (T+1, nq) and the
    object frames there (T+1, 4, 4); a turn IK cannot reach within SIDE_REACH is left out, and
    at most SIDES of the kind are returned."""
    robot, block = world.robots[hold.robot], world.q_slices[hold.robot]
    out: list[np.ndarray] = []
    for theta in TURNS.get(hold.kind, ()):
        if len(out) >= SIDES[hold.kind]:
            break
        turn = pin.SE3(pin.utils.rpyToMatrix(0.0, 0.0, theta), np.zeros(3))
        start = np.array(q, dtype=float)
        for k in hold.keyframes:
            obj = pin.SE3(frames[hold.object][k])
            target = obj * turn * obj.inverse() * gripper_pose(robot, q[k, block])
            ik = solve_ik(robot, q[k, block], target)
            if ik.error > SIDE_REACH:
                break
            start[k, block] = ik.q
        else:
            out.append(start)
    return out


def hand_balls(world: World, robot: str, q: np.ndarray) -> list[tuple[np.ndarray, float]]:
    """The bounding ball (world centre, radius [m]) of each of `robot`'s hand geometries at its
    joint values q, from coal's local AABB."""
    rob = world.robots[robot]
    data, geoms = rob.model.createData(), pin.GeometryData(rob.geometry)
    pin.framesForwardKinematics(rob.model, data, np.asarray(q, dtype=float))
    pin.updateGeometryPlacements(rob.model, data, rob.geometry, geoms)
    out = []
    for i in rob.gripper_geoms:
        shape = rob.geometry.geometryObjects[i].geometry
        shape.computeLocalAABB()
        out.append((geoms.oMg[i].act(np.asarray(shape.aabb_center, dtype=float)), float(shape.aabb_radius)))
    return out


def around_grasp(world: World, hold: Hold, q: np.ndarray, frames: dict[str, np.ndarray],
                 margin: float) -> frozenset[str]:
    """The objects and obstacles the hand of `hold` could touch on any side of its grasp at a
    keyframe: those whose bounding ball comes within `margin` of the ring any of the hand's
    bounding balls (`hand_balls`) sweeps as the hand turns about the object's vertical axis,
    the hand where q puts it and moved (not turned) so that its gripper frame is at the
    object's origin: a failed run may have left the hand off the object (measured: 5 cm off
    t, the ring missed the boxes beside t, and the conflict kept t alone).
    q: the robot's joint values there; frames: every object's pose there (4, 4)."""
    pose = frames[hold.object]
    axis, origin = pose[:3, 2], pose[:3, 3]

    def cylindrical(p: np.ndarray) -> tuple[float, float]:  # (distance from the axis, height along it)
        h = float((p - origin) @ axis)
        return float(np.linalg.norm(p - origin - h * axis)), h

    balls = hand_balls(world, hold.robot, q)
    onto = origin - gripper_pose(world.robots[hold.robot], q).translation  # the failed run's hand may be off
    rings = [(*cylindrical(c + d), r) for c, r in balls for d in (np.zeros(3), onto)]
    bodies = [(b, frames[b.name][:3, 3]) for b in world.scene.objects if b.name != hold.object]
    bodies += [(b, np.asarray(b.pose, dtype=float)[:3, 3]) for b in world.scene.obstacles]
    near = set()
    for b, at in bodies:
        rho, h = cylindrical(at)
        if any(np.hypot(rho - rho_g, h - h_g) < r_g + b.radius() + margin for rho_g, h_g, r_g in rings):
            near.add(b.name)
    return frozenset(near)
