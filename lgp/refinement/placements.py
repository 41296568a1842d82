"""Keyframe starts that put an object in the way down elsewhere (issue 9's IK-sampled starts).

The keyframe program places an object it moves out of the way where moving it costs least:
beside where it stood, which is in the way still (panda_clutter: n1 picked from beside t and
put down 1 cm further off, where the fingers that must close on t along x still hit it). IPOPT
does not carry it 10 cm further: the collision rows at the later keyframe push it a centimetre
at a time against the rows of its own placement. A placement start does: where a keyframe
collides with an object the skeleton put down earlier, that release (and any release onto
the object after it: a box stacked on it) is shifted, object and hand together, straight away
from where the later keyframe works, and Pinocchio's IK (lgp.geometry.inverse_kinematics)
finds the joints. The keyframe program solves from there.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from lgp.geometry.inverse_kinematics import gripper_pose, solve_ik
from lgp.geometry.world import World
from lgp.modes.modes import Switch

#: how far [m] the starts carry an object in the way beyond where the failed run put it down
SHIFTS = (0.1, 0.2)
#: an IK answer this far [m and rad, the SE(3) log norm] from its target is no start
PLACEMENT_REACH = 1e-2


def releases_of(switches: list[Switch | None], obj: str, keyframe: int) -> list[int]:
    """The keyframes before `keyframe` that decide where `obj` rests there: its last release
    before it, then every release onto it after that one (empty: the skeleton never put it
    down, it stands where the scene put it or is held)."""
    last = next((j for j in range(keyframe - 1, 0, -1) if _put(switches[j - 1], obj)), None)
    if last is None:
        return []
    return [last] + [j for j in range(last + 1, keyframe) if _onto(switches[j - 1], obj)]


def _put(sw: Switch | None, obj: str) -> bool:
    return sw is not None and sw.kind == "release" and sw.object == obj


def _onto(sw: Switch | None, obj: str) -> bool:
    return sw is not None and sw.kind == "release" and sw.support == obj


def placement_starts(world: World, switches: list[Switch | None], q: np.ndarray,
                     frames: dict[str, np.ndarray], keyframe: int, objects: list[str]) -> list[np.ndarray]:
    """Keyframe starts (T+1, nq) from keyframes q (T+1, nq) and the object frames there
    (T+1, 4, 4), blamed at `keyframe`: one per SHIFTS, with every one of `objects` the
    skeleton put down before it shifted that far in the floor plane, away from the object
    switched at `keyframe` (or that keyframe's hand), by its releases (`releases_of`). An
    object whose shift IK cannot reach within PLACEMENT_REACH stays where it was."""
    if not objects:
        return []
    centre = _centre(world, switches[keyframe - 1], q, frames, keyframe)
    moves = []
    for obj in objects:
        keys = releases_of(switches, obj, keyframe)
        if keys:
            moves.append((keys, _away(frames[obj][keyframe][:2, 3], centre)))
    out: list[np.ndarray] = []
    for shift in SHIFTS if moves else ():
        start, moved = np.array(q, dtype=float), False
        for keys, direction in moves:
            shifted = _shifted(world, switches, start, keys, shift * direction)
            if shifted is not None:
                start, moved = shifted, True
        if moved:
            out.append(start)
    return out


def release_starts(world: World, switches: list[Switch | None], q: np.ndarray, keyframe: int,
                   centre: np.ndarray, at: np.ndarray) -> list[np.ndarray]:
    """Keyframe starts (T+1, nq) from keyframes q with the release at `keyframe`, which puts
    its object down at `at` (x, y) [m] where it collides with bodies about `centre` (x, y),
    shifted by each of SHIFTS away from them (where IK reaches)."""
    direction = _away(np.asarray(at, dtype=float), centre)
    starts = (_shifted(world, switches, q, [keyframe], shift * direction) for shift in SHIFTS)
    return [start for start in starts if start is not None]


def _away(at: np.ndarray, centre: np.ndarray) -> np.ndarray:
    """The unit vector (x, y) from `centre` to `at` (along x where they coincide)."""
    away = at - centre
    norm = float(np.linalg.norm(away))
    return away / norm if norm > 1e-9 else np.array([1.0, 0.0])


def _centre(world: World, sw: Switch | None, q: np.ndarray, frames: dict[str, np.ndarray],
            keyframe: int) -> np.ndarray:
    """Where (x, y) [m] keyframe `keyframe` works: its switch's object, else the first robot's
    gripper."""
    name = next(iter(world.robots))
    at = frames[sw.object][keyframe] if sw is not None else \
        gripper_pose(world.robots[name], q[keyframe, world.q_slices[name]]).homogeneous
    return np.asarray(at[:2, 3], dtype=float)


def _shifted(world: World, switches: list[Switch | None], q: np.ndarray, keys: list[int],
             shift: np.ndarray) -> np.ndarray | None:
    """q with the releasing hand at each keyframe of `keys` moved by `shift` (x, y) [m]."""
    start = np.array(q, dtype=float)
    move = pin.SE3(np.eye(3), np.array([shift[0], shift[1], 0.0]))
    for j in keys:
        sw = switches[j - 1]
        assert sw is not None and sw.leaver is not None
        robot, block = world.robots[sw.leaver], world.q_slices[sw.leaver]
        ik = solve_ik(robot, q[j, block], move * gripper_pose(robot, q[j, block]))
        if ik.error > PLACEMENT_REACH:
            return None
        start[j, block] = ik.q
    return start
