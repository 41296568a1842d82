"""Which hand may touch which object, and when its fingers are closed (program side).

A hand holds an object from its grasp keyframe to its release keyframe, both included: its
fingers are closed on it there (the opening is the object's width across the closing axis),
and the pair is not constrained (the grasp rows fix where the pads touch). On the last step
before a grasp (from the pre-grasp point, lgp.refinement.approach) and the first step after a
release, the hand keeps only a small clearance from that object at every check point but the
keyframe itself (`near`); everywhere else it keeps the scene's margin, so it never passes
through the object it is about to take or has just put down. A grasp kind whose gripper lies
inside the object (ENCLOSING_GRASPS, the seed lab's point) is free against it over the whole
segment that approaches or leaves it.
"""

from __future__ import annotations

from lgp.modes.declaration import ENCLOSING_GRASPS
from lgp.modes.modes import Mode, Switch


def gripped(modes: list[Mode], switches: list[Switch | None], segments: tuple[int, ...]) -> dict[str, str]:
    """robot -> the object its fingers close on at a path point in `segments` (two at a
    keyframe): what it holds in either mode, so that fingers are closed at the grasp keyframe,
    still closed at the release keyframe, and at a handover keyframe both hands hold."""
    out: dict[str, str] = {}
    for j in segments:
        out |= {r: b for b, r in modes[j].held}
    return out


def hand_free(switches: list[Switch | None], modes: list[Mode], segment: int) -> set[tuple[str, str]]:
    """(robot, object) pairs of segment j whose hand is free against the object throughout it:
    it holds it, or its enclosing grasp approaches or leaves it."""
    out = {(r, b) for b, r in modes[segment].held}
    switching = _switching(switches, modes, segment, True, True)
    return out | {rb for rb, kind in switching if kind in ENCLOSING_GRASPS}


def hand_near(switches: list[Switch | None], modes: list[Mode], segment: int, ahead: bool,
              behind: bool) -> set[tuple[str, str]]:
    """(robot, object) pairs of segment j whose hand takes the object at keyframe j+1 (`ahead`:
    on the segment's last step) or leaves it at keyframe j (`behind`: on its first step)."""
    switching = {rb for rb, _ in _switching(switches, modes, segment, ahead, behind)}
    return switching - hand_free(switches, modes, segment)


def adjacent_switches(switches: list[Switch | None], j: int, ahead: bool,
                      behind: bool) -> tuple[Switch | None, Switch | None]:
    """The switch at keyframe j+1 (if `ahead`) and the one at keyframe j (if `behind`) of segment j."""
    nxt = switches[j] if ahead and j < len(switches) else None
    prev = switches[j - 1] if behind and j >= 1 else None
    return nxt, prev


def _switching(switches: list[Switch | None], modes: list[Mode], j: int, ahead: bool,
               behind: bool) -> list[tuple[tuple[str, str], str]]:
    """((robot, object), grasp kind) of the hand taking an object at keyframe j+1 and of the
    one leaving an object at keyframe j."""
    out = []
    nxt, prev = adjacent_switches(switches, j, ahead, behind)
    if nxt is not None and nxt.taker is not None:
        out.append(((nxt.taker, nxt.object), nxt.grasp))
    if prev is not None and prev.leaver is not None:
        out.append(((prev.leaver, prev.object), modes[j - 1].grasp(prev.object)))
    return out
