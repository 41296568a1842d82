"""The refinement declaration of a domain (seed §4): per action schema, the mode switch its
keyframe makes, and per predicate, its geometric meaning for the abstraction Φ(q).

It is data (the domain's `refinement.yaml`), so a new domain needs no new code.
"""

from __future__ import annotations

import math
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
#: the free offset of each grasp kind that `grasps:` in refinement.yaml bounds (issue 10), the
#: optimiser choosing it within the range: a side grasp's `height`, a top grasp's `depth`
#: (GraspRanges). The approach, for both, is along the gripper's axis z_g (`approach`)
GRASP_OFFSETS: dict[str, str] = {"side": "height", "top": "depth"}
#: a side grasp's default height range: fractions of the object's half height about its centre
#: (the middle half of its height)
SIDE_HEIGHT = (-0.5, 0.5)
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
class GraspRanges:
    """Where along an object's vertical axis z_b a grasp may hold it: the gripper frame's offset
    there is a decision of the optimiser within these ranges, and the certificate accepts a grip
    anywhere within them (and refuses one outside).

    side_height: a side grasp's gripper frame above the object's centre, as fractions (lo, hi) of
        its half height, in [−1, 1] (−1: level with its bottom face, 1: its top face); fractions
        are scale-free: one range serves a 3 cm and a 30 cm box;
    top_depth: a top grasp's gripper frame below the object's top face (lo, hi) [m], cut at its
        bottom face; None: the robot's `grasp_depth` (the object's centre for a robot without
        one). A tool without fingers (suction) holds at the face it touches: its depth is its
        own `grasp_depth` whatever the range says.
    """

    side_height: tuple[float, float] = SIDE_HEIGHT
    top_depth: tuple[float, float] | None = None

    def frame_heights(self, kind: str, half_height: float, robot_depth: float | None,
                      fingers: bool = True, reach: float = math.inf) -> tuple[float, float] | None:
        """The range (lo, hi) [m] of the gripper frame's height above the object's centre, along
        its z axis, that a `kind` grasp of an object `half_height` [m] high by a robot with
        `robot_depth` (its grasp_depth [m], None: the centre, but no deeper than PALM_CLEARANCE
        short of its palm `reach`, lgp.geometry.palm) and `fingers` (or not) allows; None for a
        kind without such a range (`point`: anywhere on the axis inside the object)."""
        if kind == "side":
            return self.side_height[0] * half_height, self.side_height[1] * half_height
        if kind != "top":
            return None
        fixed = min(half_height, max(reach - PALM_CLEARANCE, 0.0)) if robot_depth is None else robot_depth
        lo, hi = self.top_depth if self.top_depth is not None and fingers else (fixed, fixed)
        lo, hi = (min(max(d, 0.0), 2 * half_height) for d in (lo, hi))
        return half_height - hi, half_height - lo


#: how far short of its palm a top grasp without a declared depth holds the gripper frame [m]
PALM_CLEARANCE = 0.002

#: the ranges where refinement.yaml declares none
DEFAULT_GRASPS = GraspRanges()
#: the ranges of a grasp held at one point (the grasps before issue 10): a side grasp at the
#: object's centre height, a top grasp at the robot's grasp_depth
FIXED_GRASPS = GraspRanges(side_height=(0.0, 0.0))


#: directions a gripper may come in along before a grasp and leave along after a release:
#: `gripper` = its own axis z_g (the default), `vertical` = the world's z (down onto the object,
#: up away from it), per grasp kind (`approach_axis` in refinement.yaml)
APPROACH_AXES = ("gripper", "vertical")


@dataclass(frozen=True)
class Refinement:
    """The whole declaration: switches by schema name, fluent meanings by predicate, the
    predicates declared symbolic-only (`symbolic`: no geometric meaning, on purpose) and where
    along an object its grasps may hold it (`grasps`)."""

    switches: dict[str, SwitchDecl]
    fluents: dict[str, FluentDecl]
    stack_tolerance: float = 0.005
    approach: tuple[tuple[str, float], ...] = tuple(APPROACH.items())
    symbolic: tuple[str, ...] = ()
    configuration_tolerance: float = CONFIGURATION_TOLERANCE
    grasps: GraspRanges = DEFAULT_GRASPS
    approach_axis: tuple[tuple[str, str], ...] = ()  # grasp kind -> APPROACH_AXES (default gripper)

    def axis_of(self, grasp: str) -> str:
        """The approach direction of a grasp kind: `gripper` (z_g) or `vertical` (world z)."""
        return dict(self.approach_axis).get(grasp, "gripper")

    def approach_of(self, grasp: str) -> float:
        """Pre-grasp / post-release distance [m] of a grasp kind."""
        return dict(self.approach).get(grasp, 0.0)
