"""The refinement declaration of a domain (seed §4): per action schema, the mode switch its
keyframe makes, and per predicate, its geometric meaning for the abstraction Φ(q).

It is data (the domain's `refinement.yaml`), so a new domain needs no new code.
"""

from __future__ import annotations

from dataclasses import dataclass

#: mode switches an action can make at its keyframe; `handover`: robot `robot` gives the object
#: it holds to robot `to`, both grasping it at the keyframe; `move`: robot `robot` moves freely,
#: no object changes mode (its keyframe is free but for the state's `at` fluents)
SWITCH_KINDS = ("grasp", "release", "handover", "move")
#: switch kinds that change no object's mode (the modes treat them as no switch)
FREE_MOTIONS = ("move",)
#: how a gripper holds an object; `point` = the gripper point on the object's vertical axis
GRASP_KINDS = ("point", "top", "side")
#: per grasp kind, how far [m] the gripper backs off along its approach axis z_g before the
#: grasp keyframe (pre-grasp) and after the release keyframe (post-release); a `point` grasp
#: has no approach: its gripper point is inside the object it holds (an abstraction of the
#: seed's lab, not a hand), so only it may overlap the object it approaches or leaves
APPROACH: dict[str, float] = {"point": 0.0, "top": 0.05, "side": 0.05}
#: grasp kinds whose gripper lies inside the object (it may overlap it near the keyframe)
ENCLOSING_GRASPS = ("point",)
#: how a released object rests; `stack` = centred on the box below within `stack_tolerance`
PLACEMENT_KINDS = ("region", "stack")
#: geometric meanings of predicates, with their argument roles in order; `at(r, c)`: robot r's
#: joints equal the scene's named configuration c (within `configuration_tolerance`, max-norm)
MEANINGS: dict[str, tuple[str, ...]] = {
    "on": ("object", "support"),
    "holding": ("robot", "object"),
    "handempty": ("robot",),
    "at": ("robot", "configuration"),
}
#: how far [rad or m, max-norm] a robot's joints may be from a configuration it is `at`
CONFIGURATION_TOLERANCE = 1e-3


@dataclass(frozen=True)
class SwitchDecl:
    """Action schema `schema` makes a `kind` switch; roles name its parameters (`?b`).
    A handover's `robot` is the giver, `to` the receiver and `grasp` the receiver's grasp;
    a `move` names its robot only (`object` is None)."""

    schema: str
    kind: str
    object: str | None
    robot: str | None = None
    support: str | None = None
    grasp: str = "point"
    placement: str = "region"
    to: str | None = None


@dataclass(frozen=True)
class FluentDecl:
    """Predicate `predicate` means `meaning`; `roles[i]` is the role of its i-th argument."""

    predicate: str
    meaning: str
    roles: tuple[str, ...]


@dataclass(frozen=True)
class Refinement:
    """The whole declaration: switches by schema name, fluent meanings by predicate, and the
    predicates declared symbolic-only (`symbolic`: no geometric meaning, on purpose)."""

    switches: dict[str, SwitchDecl]
    fluents: dict[str, FluentDecl]
    stack_tolerance: float = 0.005
    approach: tuple[tuple[str, float], ...] = tuple(APPROACH.items())
    symbolic: tuple[str, ...] = ()
    configuration_tolerance: float = CONFIGURATION_TOLERANCE

    def approach_of(self, grasp: str) -> float:
        """Pre-grasp / post-release distance [m] of a grasp kind."""
        return dict(self.approach).get(grasp, 0.0)
