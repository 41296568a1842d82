"""Modes along a skeleton: which object rests on which support, which is held by which robot.

Mode m_k holds after k actions; action a_k switches m_k to m_{k+1} at keyframe k+1. Both the
trajectory program and the certificate read the collision rules from here, so they agree on
what may touch: a held object never collides with the hand that holds it, a resting object
never with its support, and a hand never with the object it approaches or leaves. A handover
is a release by the giver and a grasp by the receiver at one keyframe, the object in the air.
A `move` is no switch: no object changes mode; what its keyframe must satisfy is the state's
`at(r, c)` fluents (robot r at the scene's configuration c), which each mode carries for the
keyframe that starts it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

from lgp.logic.strips import Action, Atom, State
from lgp.modes.declaration import DEFAULT_GRASPS, FREE_MOTIONS, GraspRanges, Refinement


@dataclass(frozen=True)
class Switch:
    """A ground mode switch: action `action` grasps, releases or hands over `object` at its
    keyframe; a handover's `robot` gives it to `to`, who holds it with `grasp`, anywhere within
    the declaration's `grasps` ranges."""

    action: Action
    kind: str
    robot: str
    object: str
    support: str | None
    grasp: str
    placement: str
    to: str | None = None
    grasps: GraspRanges = DEFAULT_GRASPS

    @property
    def taker(self) -> str | None:
        """The robot whose hand closes on the object at the keyframe (None: none does)."""
        return {"grasp": self.robot, "handover": self.to}.get(self.kind)

    @property
    def leaver(self) -> str | None:
        """The robot whose hand lets go of the object at the keyframe (None: none does)."""
        return self.robot if self.kind in ("release", "handover") else None


@dataclass(frozen=True)
class Mode:
    """`held[b] = robot`, `resting[b] = support` (None: where the scene puts it),
    `grasps[b]` = how a held object is held (a grasp kind of the declaration); `at`: the
    (robot, configuration) pairs the state of the keyframe that starts this mode puts robots at
    (its `at(r, c)` fluents: robot r's joints equal the scene's configuration c there)."""

    held: tuple[tuple[str, str], ...]
    resting: tuple[tuple[str, str | None], ...]
    grasps: tuple[tuple[str, str], ...] = ()
    at: tuple[tuple[str, str], ...] = ()

    def grasp(self, obj: str) -> str:
        return dict(self.grasps).get(obj, "point")

    def holder(self, obj: str) -> str | None:
        return dict(self.held).get(obj)

    def support(self, obj: str) -> str | None:
        return dict(self.resting).get(obj)

    def is_held(self, obj: str) -> bool:
        return obj in dict(self.held)


def ground_switch(refinement: Refinement, action: Action, params: tuple[str, ...],
                  default_robot: str) -> Switch | None:
    """The switch `action` makes (None if its schema declares none, or a `move`, which changes
    no object's mode); `params` are the schema's parameter names, matched to `action.args` by
    position."""
    decl = refinement.switches.get(action.name)
    if decl is None or decl.kind in FREE_MOTIONS or decl.object is None:
        return None
    value = dict(zip(params, action.args))
    robot = value[decl.robot] if decl.robot else default_robot
    support = value[decl.support] if decl.support else None
    to = value[decl.to] if decl.to else None
    return Switch(action, decl.kind, robot, value[decl.object], support, decl.grasp, decl.placement, to,
                  refinement.grasps)


def initial_mode(refinement: Refinement, s0: State, objects: list[str]) -> Mode:
    """m_0 from s_0: every object rests; on its support where s_0 says `on(b, s)`."""
    support: dict[str, str | None] = {b: None for b in objects}
    for atom in s0:
        role = fluent_roles(refinement, atom)
        if role.get("meaning") == "on" and role.get("object") in support:
            support[role["object"]] = role["support"]
    return Mode((), tuple(sorted(support.items(), key=lambda kv: kv[0])))


def fluent_roles(refinement: Refinement, atom: Atom) -> dict[str, str]:
    """The geometric meaning of a fluent and its arguments by role ({} if it has none)."""
    decl = refinement.fluents.get(atom.predicate)
    if decl is None:
        return {}
    roles = dict(zip(decl.roles, atom.args))
    roles["meaning"] = decl.meaning
    return roles


def next_mode(mode: Mode, switch: Switch | None) -> Mode:
    """m_{k+1} = the switch applied to m_k."""
    if switch is None:
        return mode
    held, resting, grasps = dict(mode.held), dict(mode.resting), dict(mode.grasps)
    if switch.taker is not None:
        resting.pop(switch.object, None)
        held[switch.object] = switch.taker
        grasps[switch.object] = switch.grasp
    else:
        held.pop(switch.object, None)
        grasps.pop(switch.object, None)
        resting[switch.object] = switch.support
    return Mode(tuple(sorted(held.items())), tuple(sorted(resting.items(), key=lambda kv: kv[0])),
                tuple(sorted(grasps.items())))


def mode_sequence(m0: Mode, switches: list[Switch | None],
                  at: Sequence[tuple[tuple[str, str], ...]] | None = None) -> list[Mode]:
    """m_0 .. m_T; `at[k]`: the configurations s_k puts robots at (`keyframe_configurations`)."""
    modes = [m0]
    for sw in switches:
        modes.append(next_mode(modes[-1], sw))
    if at is not None:
        modes = [replace(m, at=pins) for m, pins in zip(modes, at)]
    return modes


def configurations_of(refinement: Refinement, state: State,
                      default_robot: str) -> tuple[tuple[str, str], ...]:
    """(robot, configuration) of every `at` fluent of `state`, sorted (a one-robot `at(c)`
    names `default_robot`)."""
    out = set()
    for atom in state:
        role = fluent_roles(refinement, atom)
        if role.get("meaning") == "at":
            out.add((role.get("robot", default_robot), role["configuration"]))
    return tuple(sorted(out))


def keyframe_configurations(refinement: Refinement, states: Sequence[State],
                            default_robot: str) -> list[tuple[tuple[str, str], ...]]:
    """Per keyframe k, the configurations s_k puts robots at (for `mode_sequence`)."""
    return [configurations_of(refinement, s, default_robot) for s in states]
