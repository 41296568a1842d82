"""Where the camera looks from: framing the task (objects, supports, robot bases) in a 3/4 view.

The camera orbits the centre of the task's bounding box (brought to the world origin, see
`set_camera`). It looks from the side of the objects away from the robots, turned by one of
`AZIMUTHS` and raised by `ELEVATION`, so the robots stand behind what they move instead of hiding
it, and the obstacles hide as little as possible of the moving objects' paths; its distance fits
every corner into meshcat's 75 deg field of view.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from lgp.viz.bodies import Body
from lgp.viz.occlusion import hidden_fraction, moving_points, obstacle_boxes
from lgp.viz.poses import xyzquat_matrix
from lgp.viz.scene_view import SceneView

#: meshcat's default camera: vertical field of view [deg]
FOV_DEG = 75.0
#: turns about z from the robots-to-objects direction, in order of preference, and the height above
#: the horizon [deg]
AZIMUTHS, ELEVATION = (35.0, -35.0, 70.0, -70.0, 0.0, 110.0, -110.0), 40.0
#: how much more of the moving objects' path [fraction] a preferred azimuth may hide than the best
HIDDEN_SLACK = 0.05
#: the narrowest view (width / height) framed for, the smallest radius [m] framed, and the space left
#: around the task (1 = tight)
ASPECT, MIN_RADIUS, MARGIN = 1.25, 0.2, 1.1


@dataclass(frozen=True)
class CameraView:
    """The point the camera orbits and the camera's position, both in the world [m]."""

    target: np.ndarray
    position: np.ndarray


def task_points(view: SceneView, corners: dict[str, np.ndarray]) -> np.ndarray:
    """Points (N, 3) [m] the camera centres on: corners of the movable objects and of the supports that
    are regions at every trajectory point, and the robot bases (not the obstacles, nor the supports
    that are a whole top face: a large table would make the task small); `corners` as
    `body_corners` gives them."""
    shown = [c for path, c in corners.items() if path in view.movable or path in view.regions]
    return np.concatenate([view.bases.reshape(-1, 3), *shown])


def link_points(view: SceneView) -> np.ndarray:
    """The origins (N, 3) [m] of the robots' links over the trajectory: kept in view too."""
    return np.concatenate([np.zeros((0, 3))] + [b.poses[:, :3] for path, b in view.bodies.items()
                                                if path.startswith("robots/")])


def body_corners(view: SceneView) -> dict[str, np.ndarray]:
    """Corner points (N, 3) [m] of every object and support body over the trajectory, by path."""
    return {path: _body_points(body) for path, body in view.bodies.items()
            if path.startswith(("objects/", "supports/"))}


def _body_points(body: Body) -> np.ndarray:
    """Corners of the bounding box of each part, at each distinct pose of `body`."""
    poses = np.unique(np.round(body.poses, 6), axis=0)
    signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
    out = []
    for pose in poses:
        world = xyzquat_matrix(pose)
        for part in body.parts:
            m = world @ part.local
            out.append((signs * half_extents(part.geometry)) @ m[:3, :3].T + m[:3, 3])
    return np.concatenate(out) if out else np.zeros((0, 3))


def half_extents(geometry: Any) -> np.ndarray:
    """Half the extents [m] of a meshcat geometry along its own axes (a 5 cm cube if unknown)."""
    if hasattr(geometry, "lengths"):
        return np.asarray(geometry.lengths, dtype=float) / 2
    if hasattr(geometry, "radiusTop"):  # meshcat's cylinders stand along y
        r = max(geometry.radiusTop, geometry.radiusBottom)
        return np.array([r, geometry.height / 2, r], dtype=float)
    if hasattr(geometry, "radius"):
        return np.full(3, float(geometry.radius))
    return np.full(3, 0.05)


def frame_task(view: SceneView) -> CameraView:
    """The camera centred on `view`'s task points that sees them and the robots' links, from a 3/4
    view away from the robots: of the AZIMUTHS, the first that hides at most HIDDEN_SLACK more of
    what moves than the best one."""
    corners = body_corners(view)
    pts = task_points(view, corners)
    if len(pts) == 0:
        return CameraView(np.zeros(3), np.array([3.0, 0.0, 1.0]))  # meshcat's default
    target = (pts.min(axis=0) + pts.max(axis=0)) / 2
    seen = np.concatenate([pts, link_points(view)]) - target
    moving, boxes = moving_points(view), obstacle_boxes(view, corners)
    centre = moving.mean(axis=0) if len(moving) else target
    cameras = []
    for azimuth in AZIMUTHS:
        toward = view_direction(centre, view.bases, azimuth)
        camera = CameraView(target, target + fitting_distance(seen, toward) * toward)
        cameras.append((hidden_fraction(camera.position, moving, boxes), camera))
    least = min(hidden for hidden, _ in cameras)
    return next(camera for hidden, camera in cameras if hidden <= least + HIDDEN_SLACK)


def fitting_distance(points: np.ndarray, toward: np.ndarray) -> float:
    """The distance [m] from the target along the unit vector `toward` at which a camera looking back
    at the target sees every one of `points` (relative to the target) within its field of view, for a
    view at least ASPECT wide, times MARGIN; at least MIN_RADIUS / sin(FOV / 2)."""
    right = np.cross([0.0, 0.0, 1.0], toward)
    right /= np.linalg.norm(right)
    up = np.cross(toward, right)
    x, y, z = points @ right, points @ up, points @ toward
    tan_v = np.tan(np.radians(FOV_DEG) / 2)
    need = np.maximum(np.abs(y) / tan_v, np.abs(x) / (tan_v * ASPECT)) + z
    return float(max(MARGIN * need.max(), MIN_RADIUS / np.sin(np.radians(FOV_DEG) / 2)))


def view_direction(centre: np.ndarray, bases: np.ndarray, azimuth: float = AZIMUTHS[0]) -> np.ndarray:
    """Unit vector towards the camera: from the robot bases (R, 3) to `centre` (of what they move) in
    the floor plane, turned by `azimuth` [deg], raised by ELEVATION; from +x when the robots stand
    at the centre."""
    away = centre[:2] - bases[:, :2].mean(axis=0) if len(bases) else np.zeros(2)
    heading = np.arctan2(away[1], away[0]) if np.linalg.norm(away) > 0.05 else 0.0
    heading += np.radians(azimuth)
    el = np.radians(ELEVATION)
    return np.array([np.cos(el) * np.cos(heading), np.cos(el) * np.sin(heading), np.sin(el)])


def set_camera(vis: Any, camera: CameraView) -> None:
    """Aim meshcat's default camera as `camera` says, by moving the scene (`vis`'s own path, e.g.
    /meshcat) and the floor grid by minus the target: meshcat 0.3.2's orbit controls always turn
    about the world origin (they look at (0, 0, 0) whatever /Cameras/default's transform), so the
    target is brought there. The camera sits in /Cameras/default/rotated, whose y is the world's z:
    world (x, y, z) is (x, z, -y) there."""
    shift = np.eye(4)
    shift[:3, 3] = -camera.target
    vis.set_transform(shift)
    vis["/Grid"].set_transform(shift)
    dx, dy, dz = (camera.position - camera.target).tolist()
    vis["/Cameras/default/rotated/<object>"].set_property("position", [dx, dz, -dy])
