"""The certificate (seed §5): after solving, independently of the optimiser, check that the
trajectory is well formed (finite, starting at the scene's start), that s_k ⊆ Φ(q_k) at every
keyframe, that both hands grasp the object at a handover keyframe, that objects move only as
the modes allow, that the dense path is collision-free, and that every joint stays within
its limits.

It shares no code with the optimiser (nothing from lgp.refinement): what both agree on is
read from lgp.modes (the declaration, the modes, the tolerances); kinematics is Pinocchio's,
distances coal's, grasps and supports its own (lgp.verify.grips, lgp.verify.supports).
"""

from __future__ import annotations

from dataclasses import dataclass

from lgp.geometry.world import World
from lgp.logic.strips import Condition, State
from lgp.modes.declaration import DEFAULT_GRASPS, GraspRanges, Refinement
from lgp.modes.modes import Switch
from lgp.modes.tolerances import Tolerances
from lgp.modes.trajectory import Trajectory
from lgp.verify.abstraction import fluent_problem, goal_problem
from lgp.verify.grips import grip_problem
from lgp.verify.motion import limits_ok, modes_ok, sweep
from lgp.verify.poser import Poser
from lgp.verify.well_formed import well_formed


@dataclass(frozen=True)
class Check:
    """One check; `at`: where along the path [points, fractional] it fails (collisions), and
    `depth` [m] by how much at worst."""

    name: str
    ok: bool
    detail: str
    at: tuple[float, ...] = ()
    depth: float = 0.0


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


def default_tolerances(world: World, refinement: Refinement) -> Tolerances:
    """The tolerances of a problem when none are given: the scene's margin, the declaration's
    stack and configuration tolerances."""
    return Tolerances(margin=world.scene.options.margin, stack=refinement.stack_tolerance,
                      configuration=refinement.configuration_tolerance)


def keyframe_fluents(world: World, refinement: Refinement, traj: Trajectory, states: list[State],
                     tol: Tolerances) -> Check:
    """s_k ⊆ Φ(q_k) for the fluents with a geometric meaning, at every keyframe k."""
    poser = Poser(world)
    for k, (i, s) in enumerate(zip(traj.keyframes, states)):
        poser.update(traj.q[i])
        frames = traj.frames_at(i)
        for atom in sorted(s, key=str):
            why = fluent_problem(world, refinement, traj.modes[k], poser, traj.q[i], frames, atom, tol)
            if why is not None:
                detail = f"keyframe {k} (point {i}): {atom} not true geometrically: {why}"
                return Check("fluents", False, detail)
    return Check("fluents", True, f"s_k ⊆ Φ(q_k) at all {len(states)} keyframes")


def handover_grasps(world: World, traj: Trajectory, switches: list[Switch | None], tol: Tolerances,
                    grasps: GraspRanges = DEFAULT_GRASPS) -> Check:
    """At every handover keyframe the giver still grasps the object, within the declared
    ranges `grasps` (the receiver's grasp is `holding` in s_k, checked with the fluents)."""
    poser = Poser(world)
    handovers = [(k, sw) for k, sw in enumerate(switches, start=1)
                 if sw is not None and sw.kind == "handover"]
    for k, sw in handovers:
        i = traj.keyframes[k]
        poser.update(traj.q[i])
        kind = traj.modes[k - 1].grasp(sw.object)
        frame = traj.frames_at(i)[sw.object]
        why = grip_problem(world, poser, sw.robot, sw.object, frame, kind, traj.q[i], tol, grasps)
        if why is not None:
            return Check("handovers", False, f"keyframe {k}: {sw.robot} no longer grasps {sw.object}: {why}")
    return Check("handovers", True, f"both hands grasp the object at all {len(handovers)} handover keyframes")


def collisions(world: World, traj: Trajectory, switches: list[Switch | None], tol: Tolerances) -> Check:
    """The continuous sweep, with the clearance achieved per kind of pair."""
    sw = sweep(world, traj, switches, contact_tol=tol.contact)
    kinds = ", ".join(f"{k} {v * 1e3:.1f} mm" for k, v in (sw.kinds or {}).items())
    detail = (f"min distance {sw.worst:.4f} m ({sw.where}) over {sw.samples} distance evaluations, "
              f"continuous between samples, at most {tol.contact * 1e3:.1f} mm penetration; "
              f"smallest per kind: {kinds}; robot–obstacle clearance {sw.clearance * 1e3:.1f} mm against a "
              f"margin of {tol.margin * 1e3:.1f} mm")
    if sw.open_steps:
        detail += f"; {sw.open_steps} steps between samples could not be settled"
    return Check("collisions", sw.ok, detail, sw.at, max(0.0, -sw.worst))


def goal_met(world: World, refinement: Refinement, traj: Trajectory, states: list[State], goal: Condition,
             tol: Tolerances) -> Check:
    """The goal disjunct the skeleton claims holds at the last keyframe (lgp.verify.abstraction)."""
    k, i = len(states) - 1, traj.keyframes[-1]
    poser = Poser(world)
    poser.update(traj.q[i])
    why = goal_problem(world, refinement, traj.modes[k], poser, traj.q[i], traj.frames_at(i), goal,
                       states[-1], tol)
    if why is not None:
        return Check("goal", False, f"keyframe {k} (point {i}): {why}")
    return Check("goal", True, f"the goal disjunct {goal.pddl()} holds at the last keyframe")


def certify(world: World, refinement: Refinement, traj: Trajectory, states: list[State],
            switches: list[Switch | None], tol: Tolerances | None = None,
            goal: Condition | None = None) -> Certificate:
    """Run every check on a trajectory whose keyframes should realise `states` (and, given the
    goal disjunct the skeleton claims, `goal`, that it holds at the last keyframe)."""
    tol = tol or default_tolerances(world, refinement)
    form = well_formed(world, traj, states)
    if form:
        return Certificate((Check("well-formed", False, form),))
    checks = [Check("well-formed", True, "finite values, starting at the scene's start"),
              keyframe_fluents(world, refinement, traj, states, tol)]
    if goal is not None:
        checks.append(goal_met(world, refinement, traj, states, goal, tol))
    if any(sw is not None and sw.kind == "handover" for sw in switches):
        checks.append(handover_grasps(world, traj, switches, tol, refinement.grasps))
    checks.append(Check("modes", *modes_ok(world, traj)))
    checks.append(Check("limits", *limits_ok(world, traj.q, tol.joint)))
    checks.append(collisions(world, traj, switches, tol))
    return Certificate(tuple(checks))


def check_start(world: World, refinement: Refinement, traj: Trajectory, s0: State,
                switches: list[Switch | None], tol: Tolerances | None = None) -> list[str]:
    """Why the start cannot be refined (empty if it can): s_0 ⊄ Φ(q_0), or bodies that must
    keep apart already touch. `traj` holds the start alone (one point, mode m_0)."""
    from lgp.verify.motion import start_distances

    tol = tol or default_tolerances(world, refinement)
    problems = []
    fl = keyframe_fluents(world, refinement, traj, [s0], tol)
    if not fl.ok:
        problems.append(fl.detail.replace("keyframe 0 (point 0): ", "start: "))
    problems += start_distances(world, traj, switches, tol.contact)
    return problems

