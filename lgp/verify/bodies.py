"""Which bodies the certificate checks against each other, in each segment (its own rules,
not the program's: lgp.refinement.pairs may be wrong, this is its judge).

Every two bodies must not penetrate by more than the contact tolerance, at every point of
the path, with three exceptions only:
- a hand and the object it holds throughout the segment (the grip is checked on its own,
  lgp.verify.grips: the pads touch, nothing penetrates);
- a hand whose grasp kind encloses the object (a `point` grasp, the seed's lab: the gripper
  point lies inside the object) and the object it approaches or has just left;
- two links of one robot that its SRDF declares may touch (the world's self pairs are the others).
Bodies touching (an object on its support, pads on a box) are at distance 0, so they pass.
"""

from __future__ import annotations

from dataclasses import dataclass

from lgp.geometry.world import BodyRef, World
from lgp.modes.declaration import ENCLOSING_GRASPS
from lgp.modes.modes import Mode, Switch


@dataclass(frozen=True)
class Pair:
    """Bodies `a` and `b` must not penetrate; `moving` if either can move in the segment."""

    a: BodyRef
    b: BodyRef
    moving: bool


def free_hands(switches: list[Switch | None], modes: list[Mode], j: int) -> set[tuple[str, str]]:
    """(robot, object) pairs whose hand need not keep apart from the object in segment j."""
    out = {(r, b) for b, r in modes[j].held}
    ahead = switches[j] if j < len(switches) else None
    if ahead is not None and ahead.taker is not None and ahead.grasp in ENCLOSING_GRASPS:
        out.add((ahead.taker, ahead.object))
    behind = switches[j - 1] if j >= 1 else None
    if behind is not None and behind.leaver is not None and \
            modes[j - 1].grasp(behind.object) in ENCLOSING_GRASPS:
        out.add((behind.leaver, behind.object))
    return out


def segment_pairs(world: World, switches: list[Switch | None], modes: list[Mode], j: int) -> list[Pair]:
    """Every pair checked in segment j (mode m_j), in a deterministic order."""
    free = free_hands(switches, modes, j)
    held = dict(modes[j].held)
    objects = [("object", b.name) for b in world.scene.objects]
    obstacles = [("obstacle", o.name) for o in world.scene.obstacles]
    pairs: list[Pair] = []
    names = list(world.robots)
    for r in names:
        hand = world.hand(r)
        for link in world.links(r):
            pairs += [Pair(link, o, True) for o in obstacles]
            pairs += [Pair(link, o, True) for o in objects if not (link in hand and (r, o[1]) in free)]
        pairs += [Pair(a, b, True) for a, b in world.self_pairs(r)]
        for r2 in names[names.index(r) + 1:]:
            pairs += [Pair(a, b, True) for a in world.links(r) for b in world.links(r2)]
    for i, o in enumerate(objects):
        pairs += [Pair(o, x, o[1] in held) for x in obstacles]
        pairs += [Pair(o, x, o[1] in held or x[1] in held) for x in objects[i + 1:]]
    return pairs
