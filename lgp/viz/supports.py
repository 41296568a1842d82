"""Supports of a result dict as translucent slabs, so a user sees where objects may rest and the goal spot.

A support (see lgp.geometry.scene.Support and the result JSON's "supports") is a rectangle
`region` = [xmin, ymin, xmax, ymax] [m] at `height` above the frame of its `body` (the world when
None), or, with a body and no region, the body's top face. Each becomes a thin slab whose top lies
`LIFT` above the surface, so it neither vanishes into the body's own top face (z-fighting) nor hides
an object standing on it; a goal support is green, the others pale.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

import numpy as np

from lgp.viz.bodies import Body, Part, phong
from lgp.viz.errors import VizError
from lgp.viz.primitives import box_part, cylinder_part
from lgp.viz.robot_poses import safe_name

#: slab thickness and how far its top stands above the support surface [m]
THICKNESS, LIFT = 0.004, 0.0015
#: colour (0xRRGGBB) and opacity of a goal support and of any other support
GOAL_COLOR, GOAL_OPACITY = 0x2CA02C, 0.6
SUPPORT_COLOR, SUPPORT_OPACITY = 0xE8F4F8, 0.35


def goal_supports(result: dict[str, Any]) -> set[str]:
    """The supports the task ends on: those a goal atom names (``result["goal"]``, e.g. "on(box,shelf)"),
    else those the movable objects rest on at the end of the trajectory."""
    supports = set(result.get("supports") or {})
    if result.get("goal"):
        return {arg for atom in result["goal"] for arg in _atom_args(str(atom))} & supports
    last = [(obj.get("rests") or [None])[-1] for obj in (result.get("objects") or {}).values()]
    return {r["support"] for r in last if r and r.get("to") == _last_point(result)} & supports


def _atom_args(atom: str) -> list[str]:
    """The arguments of an atom written ``p(a,b)`` (none for a bare ``p``)."""
    inner = atom.partition("(")[2].rpartition(")")[0]
    return [a.strip() for a in inner.split(",") if a.strip()]


def _last_point(result: dict[str, Any]) -> int:
    return len((result.get("trajectory") or {}).get("q") or []) - 1


def support_bodies(result: dict[str, Any], bodies: dict[str, Body], n_points: int) -> dict[str, Body]:
    """One slab body per support of `result`, keyed ``supports/<name>``; `bodies` holds the objects'
    bodies (``objects/<name>``), whose poses a support on a body follows."""
    goal = goal_supports(result)
    out: dict[str, Body] = {}
    for name, spec in (result.get("supports") or {}).items():
        material = phong(GOAL_COLOR, GOAL_OPACITY) if name in goal else phong(SUPPORT_COLOR, SUPPORT_OPACITY)
        part, poses = _slab(name, spec or {}, result.get("objects") or {}, bodies, n_points)
        out[f"supports/{safe_name(name)}"] = Body((part,), material, poses)
    return out


def _slab(name: str, spec: dict[str, Any], objects: dict[str, Any], bodies: dict[str, Body],
          n_points: int) -> tuple[Part, np.ndarray]:
    """The slab part of support `name` in its body's frame, and that frame's poses (T, 7)."""
    body = spec.get("body")
    if body is None:
        poses = np.tile([0.0, 0, 0, 0, 0, 0, 1], (n_points, 1))
    elif f"objects/{safe_name(body)}" in bodies:
        poses = bodies[f"objects/{safe_name(body)}"].poses
    else:
        raise VizError(f"support {name}: its body {body!r} is not among the objects")
    if spec.get("region") is not None:
        return _region_slab(name, spec["region"], float(spec.get("height") or 0.0)), poses
    if body is None:
        raise VizError(f"support {name}: neither a region nor a body")
    return _top_face_slab(name, objects[body]), poses


def _region_slab(name: str, region: Iterable[float], height: float) -> Part:
    """A slab over the rectangle `region` [xmin, ymin, xmax, ymax] [m], its top LIFT above `height`."""
    x0, y0, x1, y1 = (float(v) for v in region)
    if not (x1 > x0 and y1 > y0):
        raise VizError(f"support {name}: region {[x0, y0, x1, y1]} is empty")
    local = np.eye(4)
    local[:3, 3] = [(x0 + x1) / 2, (y0 + y1) / 2, height + LIFT - THICKNESS / 2]
    return box_part([x1 - x0, y1 - y0, THICKNESS], "slab", local)


def _top_face_slab(name: str, obj: dict[str, Any]) -> Part:
    """A slab on the top face of the body `obj` (a result dict object: shape and size, body frame)."""
    shape, size = obj.get("shape"), [float(v) for v in obj.get("size", [])]
    if shape == "box" and len(size) == 3:
        return _region_slab(name, [-size[0] / 2, -size[1] / 2, size[0] / 2, size[1] / 2], size[2] / 2)
    if shape in ("cylinder", "capsule") and len(size) == 2:
        top = size[1] / 2 + (size[0] if shape == "capsule" else 0.0)
        disc = cylinder_part(size[0], THICKNESS, "slab")
        lift = np.eye(4)
        lift[2, 3] = top + LIFT - THICKNESS / 2
        return Part(disc.name, disc.geometry, lift @ disc.local)
    raise VizError(f"support {name}: cannot find the top face of a {shape} of size {size}")
