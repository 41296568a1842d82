"""The certificate (seed §5): after solving, independently of the optimiser, check that
s_k ⊆ Φ(q_k) at every keyframe, that both hands grasp the object at a handover keyframe,
that objects move only as the modes allow, that the dense path is collision-free, and that
every joint stays within its limits."""

from __future__ import annotations

from dataclasses import dataclass

from lgp.geometry.world import World
from lgp.logic.strips import State
from lgp.refinement.declaration import Refinement
from lgp.refinement.keyframes import Hand
from lgp.refinement.modes import Switch
from lgp.refinement.trajectory import Trajectory
from lgp.verify.abstraction import grasped, holds
from lgp.verify.motion import Poser, limits_ok, modes_ok, sweep


@dataclass(frozen=True)
class Check:
    name: str
    ok: bool
    detail: str


@dataclass(frozen=True)
class Certificate:
    """All checks; `ok` only if every one passed."""

    checks: tuple[Check, ...]

    @property
    def ok(self) -> bool:
        return all(c.ok for c in self.checks)

    def failures(self) -> list[Check]:
        return [c for c in self.checks if not c.ok]

    def summary(self) -> str:
        bad = self.failures()
        return "holds" if not bad else "fails: " + "; ".join(f"{c.name}: {c.detail}" for c in bad)


def keyframe_fluents(world: World, refinement: Refinement, traj: Trajectory, states: list[State]) -> Check:
    """s_k ⊆ Φ(q_k) for the fluents with a geometric meaning, at every keyframe k."""
    poser = Poser(world)
    for k, (i, s) in enumerate(zip(traj.keyframes, states)):
        poser.update(traj.q[i])
        grippers = {r: poser.gripper(r) for r in world.robots}
        frames = traj.frames_at(i)
        missing = sorted(str(a) for a in s if not holds(world, refinement, traj.modes[k], grippers, frames, a))
        if missing:
            return Check("fluents", False, f"keyframe {k}: {', '.join(missing)} not true geometrically")
    return Check("fluents", True, f"s_k ⊆ Φ(q_k) at all {len(states)} keyframes")


def handover_grasps(world: World, traj: Trajectory, switches: list[Switch | None]) -> Check:
    """At every handover keyframe the giver still grasps the object as it did before (the
    receiver's grasp is `holding` in s_k, checked with the fluents)."""
    poser = Poser(world)
    handovers = [(k, sw) for k, sw in enumerate(switches, start=1) if sw is not None and sw.kind == "handover"]
    for k, sw in handovers:
        i = traj.keyframes[k]
        poser.update(traj.q[i])
        robot = world.robots[sw.robot]
        hand = Hand(robot.spec.grasp_depth, robot.max_open)
        kind = traj.modes[k - 1].grasp(sw.object)
        if not grasped(world.scene, kind, hand, poser.gripper(sw.robot), traj.frames_at(i)[sw.object], sw.object):
            return Check("handovers", False, f"keyframe {k}: {sw.robot} no longer grasps {sw.object} ({kind})")
    return Check("handovers", True, f"both hands grasp the object at all {len(handovers)} handover keyframes")


def certify(world: World, refinement: Refinement, traj: Trajectory, states: list[State],
            switches: list[Switch | None]) -> Certificate:
    """Run every check on a trajectory whose keyframes should realise `states`."""
    checks = [keyframe_fluents(world, refinement, traj, states)]
    if any(sw is not None and sw.kind == "handover" for sw in switches):
        checks.append(handover_grasps(world, traj, switches))
    checks.append(Check("modes", *modes_ok(world, traj)))
    checks.append(Check("limits", *limits_ok(world, traj.q)))
    sw = sweep(world, traj, switches)
    detail = (f"min distance {sw.worst:.4f} m ({sw.where}) over {sw.samples} distance evaluations, "
              f"continuous between samples; robot–obstacle clearance {sw.clearance:.4f} m")
    if sw.open_steps:
        detail += f"; {sw.open_steps} steps between samples could not be settled"
    checks.append(Check("collisions", sw.ok, detail))
    return Certificate(tuple(checks))


def check_start(world: World, refinement: Refinement, traj: Trajectory, s0: State,
                switches: list[Switch | None]) -> list[str]:
    """Why the start cannot be refined (empty if it can): s_0 ⊄ Φ(q_0), or bodies that must
    keep apart already touch. `traj` holds the start alone (one point, mode m_0)."""
    from lgp.verify.motion import start_distances

    problems = []
    fl = keyframe_fluents(world, refinement, traj, [s0])
    if not fl.ok:
        problems.append(fl.detail.replace("keyframe 0: ", "start: "))
    problems += start_distances(world, traj, switches)
    return problems
