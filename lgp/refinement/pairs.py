"""Which bodies must keep apart in a mode, and by how much [m].

Rules of the trajectory program (the certificate has its own, lgp.verify):
- robot links keep `margin` from obstacles, objects, and other robots; a hand is not
  constrained against the object it holds (`held`), and keeps only a contact clearance from
  the object it approaches or has just released (`near`, lgp.refinement.contacts);
- a hand keeps only UNDER_CLEARANCE (2 mm), too, from the body under the object it works on, on
  the steps that touch the object (`under`): the body it takes the object from, on the step
  that approaches the grasp, and the body it puts it on, on the step that sets it down and the
  one that leaves it; on the lift after a grasp the bound ramps back up to `margin`, as a lifted
  object's does. (Fingers that close on a 5 cm box at its centre reach within 1.5 cm of the
  table: at the scene's default margin of 2 cm, a plain pick-place was answered "no solution".)
- self-collision pairs of a robot (SRDF) keep 0;
- an object never collides with what it rests on; it keeps `margin` from obstacles, held or
  resting, but only 0 from bodies that serve as supports (it must come down onto them). (A
  resting object used to keep only 0: the keyframe program put a box flush against a shelf's
  lip, which the path's straight set-down, at `margin` from the lip, then could not reach.) A held
  object keeps `margin` from other objects too, but only 0 on the step that lifts it off
  after its grasp and on the step that sets it down before its release (`settling`); on the
  lift the bound ramps back up to `margin` by the step's end (`ramp`, lgp.refinement.program),
  so the lifted object cannot hug a neighbour's corner between check points;
- two static bodies (obstacles, resting objects) are checked once per mode, at its keyframe.
"""

from __future__ import annotations

from dataclasses import dataclass

from lgp.geometry.world import BodyRef, World
from lgp.modes.modes import Mode, Switch
from lgp.modes.tolerances import Tolerances

#: the lower bound [m] of a pair that comes into contact (a held object and the bodies it is set
#: down on, a hand and the object it grasps or releases): half the certificate's penetration
#: tolerance below 0. At 0 such a row is active with no gradient along the contact (a box
#: sliding on a face), which stalls IPOPT's barrier: measured on the blocked lab's path, 300
#: iterations at the limit with the dual infeasibility stuck near 0.1
CONTACT = -Tolerances.contact / 2
from lgp.refinement.contacts import adjacent_switches, hand_free, hand_near

#: what a hand keeps from the body under the object it works on, on the steps that touch it [m]
#: (at most the scene's margin): the program's contact clearance between keyframes, here also at
#: them. Fingers 2 mm clear of the table grasp a Panda's boxes from 2.3 cm up. Measured
#: (`lgp.solve`, budget 60 s, seeds 0-9): at contact (-0.25 mm) the keyframe programs of
#: panda_clutter_wall stalled at their iteration limit instead of refuting, 8/10 certified
#: (median 37 s, against 10/10 and 29 s before the rule); at 2 mm 9/10 (20 s), seeds 10-19 10/10
#: (20 s; before the rule 10/10, 24 s); at 5 mm 10/10 (21 s), but no 2.5 cm cube
UNDER_CLEARANCE = 0.002


@dataclass(frozen=True)
class Pair:
    """Bodies `a` and `b` must keep signed distance ≥ `margin`; `moving` if either can move;
    `slides`: a held object against a support body, which it may touch anywhere (it comes down
    onto it, or slides on it in a planar world), so no contact clearance is kept between keyframes."""

    a: BodyRef
    b: BodyRef
    margin: float
    moving: bool
    slides: bool = False
    #: > 0: a pair relaxed on the step after a grasp (a lifted object and another object): its
    #: bound climbs from contact at the keyframe to `ramp` [m] at the step's end
    ramp: float = 0.0


def segment_pairs(world: World, switches: list[Switch | None], modes: list[Mode], segment: int,
                  margin: float, ahead: bool = False, behind: bool = False) -> list[Pair]:
    """Every pair that must keep apart in segment j = `segment` (mode m_j), in a deterministic
    order, on its last step (`ahead`) or its first (`behind`) or elsewhere (lgp.refinement.contacts)."""
    return mode_pairs(world, modes[segment], hand_free(switches, modes, segment), margin,
                      hand_near(switches, modes, segment, ahead, behind),
                      settling(switches, segment, ahead, behind), lifted(switches, segment, behind),
                      under_hand(world, switches, segment, ahead, behind))


def under_hand(world: World, switches: list[Switch | None], segment: int, ahead: bool,
               behind: bool) -> dict[tuple[str, BodyRef], bool]:
    """(robot, body) -> whether its bound ramps back to the margin (True: the lift after a grasp)
    or stays at UNDER_CLEARANCE: the bodies under the object a hand grasps or releases at
    keyframe j+1 (`ahead`: the segment's last step) or released at keyframe j (`behind`: its
    first step), and the one it was lifted off at keyframe j (`behind`). A handover has none."""
    out: dict[tuple[str, BodyRef], bool] = {}
    nxt, prev = adjacent_switches(switches, segment, ahead, behind)
    for sw, ramps in ((nxt, False), (prev, prev is not None and prev.kind == "grasp")):
        body = world.body_of_support(sw.support) if sw is not None and sw.kind != "handover" else None
        if sw is not None and body is not None:
            out[(sw.robot, body)] = out.get((sw.robot, body), True) and ramps
    return out


def lifted(switches: list[Switch | None], segment: int, behind: bool) -> set[str]:
    """The object grasped at keyframe j, on the first step of segment j (`behind`)."""
    _, prev = adjacent_switches(switches, segment, False, behind)
    return {prev.object} if prev is not None and prev.kind == "grasp" else set()


def settling(switches: list[Switch | None], segment: int, ahead: bool, behind: bool) -> set[str]:
    """Objects lifted off on the first step of segment j (`behind`: grasped at keyframe j) or set
    down on its last step (`ahead`: released at keyframe j+1)."""
    out = set()
    nxt, prev = adjacent_switches(switches, segment, ahead, behind)
    if nxt is not None and nxt.kind == "release":
        out.add(nxt.object)
    if prev is not None and prev.kind == "grasp":
        out.add(prev.object)
    return out


def mode_pairs(world: World, mode: Mode, held: set[tuple[str, str]], margin: float,
               near: set[tuple[str, str]] = frozenset(),  # type: ignore[assignment]
               settle: set[str] = frozenset(),  # type: ignore[assignment]
               lift: set[str] = frozenset(),  # type: ignore[assignment]
               under: dict[tuple[str, BodyRef], bool] | None = None) -> list[Pair]:
    """Every pair that must keep apart in `mode`, in a deterministic order; hands holding an
    object (`held`) are free against it, hands near one (`near`) keep margin 0 from it, held
    objects being set down or lifted off (`settle`) keep 0 from other objects, ramping back to
    `margin` over the lift (`lift`); hands keep UNDER_CLEARANCE from the bodies `under` the
    object they work on (ramping back to `margin` where `under` says so)."""
    pairs = _robot_pairs(world, held, near, margin, under or {})
    pairs += _object_pairs(world, mode, margin, settle, lift)
    return pairs


def _robot_pairs(world: World, held: set[tuple[str, str]], near: set[tuple[str, str]], margin: float,
                 under: dict[tuple[str, BodyRef], bool]) -> list[Pair]:
    pairs: list[Pair] = []
    names = list(world.robots)
    for r in names:
        hand = world.hand(r)
        for link in world.links(r):
            bodies = [("obstacle", o.name) for o in world.scene.obstacles]
            bodies += [("object", b.name) for b in world.scene.objects
                       if not (link in hand and (r, b.name) in held)]
            for body in bodies:
                if link in hand and (r, body[1]) in near and body[0] == "object":
                    pairs.append(Pair(link, body, CONTACT, True))
                else:
                    pairs.append(_hand_pair(link, body, margin, hand, under.get((r, body))))
        pairs += [Pair(a, b, 0.0, True) for a, b in world.self_pairs(r)]
        for r2 in names[names.index(r) + 1:]:
            pairs += [Pair(a, b, margin, True) for a in world.links(r) for b in world.links(r2)]
    return pairs


def _hand_pair(link: BodyRef, body: BodyRef, margin: float, hand: set[BodyRef], ramps: bool | None) -> Pair:
    """A robot link and a body: `margin` apart, but a hand link only UNDER_CLEARANCE from a body
    under the object it works on (`ramps` not None), ramping back to `margin` if `ramps`."""
    if link not in hand or ramps is None:
        return Pair(link, body, margin, True)
    return Pair(link, body, min(UNDER_CLEARANCE, margin), True, ramp=margin if ramps else 0.0)


def _object_pairs(world: World, mode: Mode, margin: float, settle: set[str], lift: set[str]) -> list[Pair]:
    supports = world.support_bodies
    objects = [b.name for b in world.scene.objects]
    pairs: list[Pair] = []
    for i, b in enumerate(objects):
        under = world.body_of_support(mode.support(b)) if not mode.is_held(b) else None
        for o in world.scene.obstacles:
            ref = ("obstacle", o.name)
            if ref != under:
                kept = CONTACT if ref in supports else margin  # held or resting alike
                pairs.append(Pair(("object", b), ref, kept, mode.is_held(b), ref in supports))
        for c in objects[i + 1:]:
            if _rests_on(world, mode, b, c) or _rests_on(world, mode, c, b):
                continue
            held = [x for x in (b, c) if mode.is_held(x)]
            apart = margin if held and not set(held) & settle else CONTACT
            ramp = margin if set(held) & lift else 0.0
            pairs.append(Pair(("object", b), ("object", c), apart, bool(held), ramp=ramp))
    return pairs


def _rests_on(world: World, mode: Mode, b: str, c: str) -> bool:
    return not mode.is_held(b) and world.body_of_support(mode.support(b)) == ("object", c)
