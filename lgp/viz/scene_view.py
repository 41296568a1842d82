"""The drawable content of a result dict: every robot link and object as a posed body over time."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from lgp.viz.bodies import Body, phong
from lgp.viz.captions import Step, action_steps, headline
from lgp.viz.errors import VizError
from lgp.viz.poses import xyzquat_rows
from lgp.viz.primitives import shape_parts
from lgp.viz.robot_poses import load_robot, robot_bodies, safe_name
from lgp.viz.supports import support_bodies

#: colours (0xRRGGBB) of robots, of movable objects and of static obstacles (each cycled): hues apart
#: from one another and from meshcat's blue background, so that each body stands out
ROBOT_COLORS = (0xC8C8D2, 0x9FB4C8, 0xC8B49F)
MOVABLE_COLORS = (0xE6550D, 0x31A354, 0x3182BD, 0xD62728, 0x9467BD, 0xE7BA52)
STATIC_COLORS = (0x8E72B4, 0x4FA08F, 0xB8A048, 0xA8566E, 0x8C7A68)


@dataclass(frozen=True)
class SceneView:
    """Times `t` (T,) [s] of the trajectory points, the bodies keyed by meshcat path, the robots' base
    positions `bases` (R, 3) [m], the paths of the `movable` objects' bodies and of the supports that
    are `regions` (not a body's whole top face), the `steps` of the skeleton with the times they
    start, and a `headline` (problem, status)."""

    problem: str
    t: np.ndarray
    bodies: dict[str, Body]
    bases: np.ndarray
    movable: frozenset[str] = frozenset()
    regions: frozenset[str] = frozenset()
    steps: tuple[Step, ...] = ()
    headline: str = ""


def scene_view(result: dict[str, Any]) -> SceneView:
    """The bodies of `result` (a solver result dict, see lgp.io.result_json) at each trajectory point:
    robots, objects and obstacles, and the supports as slabs."""
    t, q = _trajectory(result)
    robots = result.get("robots") or {}
    bodies = _robots(robots, q)
    bodies |= _objects(result.get("objects") or {}, len(t))
    bodies |= support_bodies(result, bodies, len(t))
    bases = np.array([xyzquat_rows([spec.get("base", [0, 0, 0, 0, 0, 0, 1])], f"robot {name}: base")[0, :3]
                      for name, spec in robots.items()]).reshape(-1, 3)
    objects = result.get("objects") or {}
    movable = frozenset(f"objects/{safe_name(n)}" for n, o in objects.items() if o.get("movable"))
    regions = frozenset(f"supports/{safe_name(n)}" for n, s in (result.get("supports") or {}).items()
                        if (s or {}).get("region") is not None)
    return SceneView(str(result.get("problem", "lgp")), t, bodies, bases, movable, regions,
                     action_steps(result, t), headline(result))


def _trajectory(result: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """Times (T,) [s] and configurations (T, nq) of `result`; a VizError if it has none."""
    traj = result.get("trajectory") or {}
    if traj.get("q") is None or len(traj["q"]) == 0:
        raise VizError(f"result {result.get('problem', '?')!r} (status {result.get('status', '?')!r}) "
                       "has no trajectory to show")
    q = np.asarray(traj["q"], dtype=float)
    t = np.asarray(np.arange(len(q)) / 30.0 if traj.get("t") is None else traj["t"], dtype=float)
    if q.ndim != 2 or t.shape != (len(q),):
        raise VizError(f"trajectory: t has shape {t.shape} and q {q.shape}; expected (T,) and (T, nq)")
    if np.any(np.diff(t) < 0):
        raise VizError("trajectory: times t must not decrease")
    return t, q


def _robots(robots: dict[str, Any], q: np.ndarray) -> dict[str, Body]:
    """Bodies of every robot; their q columns are concatenated in the order of `robots`."""
    models = {name: load_robot(name, spec) for name, spec in robots.items()}
    nq = sum(m.nq for m, _ in models.values())
    if q.shape[1] != nq:
        raise VizError(f"trajectory: q has {q.shape[1]} columns, the robots {list(robots)} have nq={nq}")
    bodies: dict[str, Body] = {}
    start = 0
    for i, (name, spec) in enumerate(robots.items()):
        n = models[name][0].nq
        material = phong(ROBOT_COLORS[i % len(ROBOT_COLORS)])
        bodies |= robot_bodies(name, spec, models[name], q[:, start:start + n], material)
        start += n
    return bodies


def _objects(objects: dict[str, Any], n_points: int) -> dict[str, Body]:
    """Bodies of the objects: movable ones and static ones each in their own cycle of colours."""
    bodies: dict[str, Body] = {}
    movable = static = 0
    for name, obj in objects.items():
        what = f"object {name}"
        frames = xyzquat_rows(obj.get("frames", []), f"{what}: frames")
        if len(frames) == 1:
            frames = np.repeat(frames, n_points, axis=0)
        if len(frames) != n_points:
            raise VizError(f"{what}: {len(frames)} frames for {n_points} trajectory points")
        if obj.get("movable"):
            color, movable = MOVABLE_COLORS[movable % len(MOVABLE_COLORS)], movable + 1
        else:
            color, static = STATIC_COLORS[static % len(STATIC_COLORS)], static + 1
        parts = shape_parts(obj.get("shape", ""), obj.get("size", []), what)
        bodies[f"objects/{safe_name(name)}"] = Body(parts, phong(color), frames)
    return bodies
