"""Φ(on) from geometry (the certificate's own): an object is on a support when its bottom face
rests on the top face of a real body (an obstacle or another object), its centre over that
face, upright, and inside the support's region if it has one.

A support is one of (lgp.geometry.scene.Support):
- a body (a support `{body: table}`, or an object or obstacle named directly: stacking): the
  object rests on that body's top face; on an object, its centre lies within `stack` of the
  axis of the one below;
- a region on a body (`{body, region, height}`, the region in the body's frame);
- a region in the world (`{region, height}`): the body under it is found geometrically.
The declared height is never trusted: the faces are computed from the bodies' shapes and poses.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lgp.geometry.scene import Body, Scene, Support
from lgp.modes.tolerances import Tolerances


@dataclass(frozen=True)
class TopFace:
    """The top face of an upright body: world height [m], its pose, half extents or radius."""

    body: str
    height: float
    pose: np.ndarray
    half: tuple[float, float]
    round: bool

    def covers(self, xy: np.ndarray, slack: float = 0.0) -> bool:
        """Whether world point xy lies over the face (within `slack` [m])."""
        local = self.pose[:3, :3].T @ (np.array([xy[0], xy[1], self.pose[2, 3]]) - self.pose[:3, 3])
        if self.round:
            return bool(np.hypot(local[0], local[1]) <= self.half[0] + slack)
        return bool(abs(local[0]) <= self.half[0] + slack and abs(local[1]) <= self.half[1] + slack)


def top_face(body: Body, pose: np.ndarray, tol: Tolerances) -> TopFace | None:
    """The body's top face at `pose`, None if the body is not upright (no flat top)."""
    if pose[2, 2] < np.cos(tol.tilt) or body.shape in ("sphere", "capsule"):
        return None
    height = float(pose[2, 3] + body.half_height())
    half = (body.size[0] / 2, body.size[1] / 2) if body.shape == "box" else (body.size[0], body.size[0])
    return TopFace(body.name, height, pose, half, body.shape == "cylinder")


def bodies_under(scene: Scene, frames: dict[str, np.ndarray], obj: str, tol: Tolerances) -> list[str]:
    """Bodies whose top face the object's bottom face rests on (gap in [−contact, touch]), its
    centre over the face; every body is where `frames` puts it (obstacles: the scene)."""
    pose = frames[obj]
    bottom = pose[2, 3] - scene.body(obj).half_height()
    out = []
    for b in scene.obstacles + scene.objects:
        if b.name == obj:
            continue
        face = top_face(b, frames.get(b.name, b.pose), tol)
        if face is None:
            continue
        if -tol.contact <= bottom - face.height <= tol.touch and face.covers(pose[:2, 3]):
            out.append(b.name)
    return out


def declared(scene: Scene, support: str) -> Support | None:
    for s in scene.supports:
        if s.name == support:
            return s
    return None


def rests_on(
    scene: Scene, frames: dict[str, np.ndarray], obj: str, support: str, tol: Tolerances
) -> str | None:
    """Why on(obj, support) does not hold geometrically (None: it holds)."""
    pose, body = frames[obj], scene.body(obj)
    if pose[2, 2] < np.cos(tol.tilt):
        return f"{obj} leans {np.degrees(np.arccos(np.clip(pose[2, 2], -1, 1))):.1f}° from upright"
    under = bodies_under(scene, frames, obj, tol)
    decl = declared(scene, support)
    below = support if decl is None else decl.body
    if below is not None and below not in under:
        return f"{obj} does not rest on {below}'s top face (bodies under it: {', '.join(under) or 'none'})"
    if not under:
        return f"{obj} floats: no body's top face under it"
    if decl is None or decl.region is None:
        stacked = any(o.name == below for o in scene.objects)
        return _centred(scene, frames, obj, str(below), tol) if stacked else None
    return _inside(scene, frames, obj, decl, body, tol)


def _centred(
    scene: Scene, frames: dict[str, np.ndarray], obj: str, below: str, tol: Tolerances
) -> str | None:
    """A stacked object's centre within `stack` of the axis of the one below."""
    lower = frames[below]
    off = float(np.linalg.norm((lower[:3, :3].T @ (frames[obj][:3, 3] - lower[:3, 3]))[:2]))
    if off > tol.stack:
        return f"{obj} is {off * 1e3:.1f} mm off the axis of {below} " \
            f"(stack tolerance {tol.stack * 1e3:.1f} mm)"
    return None


def _inside(scene: Scene, frames: dict[str, np.ndarray], obj: str, decl: Support, body: Body,
            tol: Tolerances) -> str | None:
    """The object's footprint inside the region (in the frame of its body, or the world)."""
    frame = np.eye(4) if decl.body is None else frames.get(decl.body, scene.body(decl.body).pose)
    local = np.linalg.inv(frame) @ frames[obj]
    corners = body.footprint() @ local[:2, :2].T + local[:2, 3]
    assert decl.region is not None  # rests_on's check: supports with a region only
    lo, hi = np.array(decl.region[:2]) - tol.touch, np.array(decl.region[2:]) + tol.touch
    if (corners >= lo).all() and (corners <= hi).all():
        return None
    return f"{obj}'s footprint leaves region {decl.name}"


def floating(scene: Scene, support: Support, tol: Tolerances) -> str | None:
    """Why nothing could rest on a declared support (None: a real body carries it): a region
    with no body's top face at its height under its centre, or a height that is not its body's."""
    if support.region is None:
        return None
    if support.body is not None:
        top = scene.body(support.body).half_height()
        if abs(support.height - top) > tol.touch:
            return (f"support {support.name} is declared at height {support.height:.3f} m in "
                    f"{support.body}'s frame, but {support.body}'s top face is at {top:.3f} m: it floats")
        return None
    x0, y0, x1, y1 = support.region
    centre = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
    for b in scene.obstacles:
        face = top_face(b, b.pose, tol)
        if face is not None and abs(face.height - support.height) <= tol.touch and face.covers(centre):
            return None
    return (f"support {support.name} floats: no body's top face lies under its region at height "
            f"{support.height:.3f} m")
