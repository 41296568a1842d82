"""How much of what moves a camera would not see behind the obstacles: to pick a view that shows it.

What moves: the centres of the movable objects' bodies along the trajectory. Obstacles: the
axis-aligned bounding boxes of the other object bodies. A point is hidden when the
segment from the camera to it passes through an obstacle's box before reaching it.
"""

from __future__ import annotations

import numpy as np

from lgp.viz.scene_view import SceneView

#: the most trajectory points sampled per moving body
SAMPLES = 60


def moving_points(view: SceneView) -> np.ndarray:
    """Positions (N, 3) [m] of the movable objects' bodies, at up to SAMPLES trajectory points each."""
    pts = [view.bodies[path].poses[np.unique(np.linspace(0, len(view.t) - 1, SAMPLES).astype(int)), :3]
           for path in sorted(view.movable)]
    return np.concatenate(pts) if pts else np.zeros((0, 3))


def obstacle_boxes(view: SceneView, corners: dict[str, np.ndarray]) -> np.ndarray:
    """(K, 2, 3) [min, max] corners [m] of the bodies of the objects that are not movable; `corners`
    holds each body's corner points by path (see lgp.viz.camera.body_corners)."""
    boxes = [(c.min(axis=0), c.max(axis=0)) for path, c in corners.items()
             if path.startswith("objects/") and path not in view.movable and len(c)]
    return np.array(boxes, dtype=float).reshape(-1, 2, 3)


def hidden_fraction(eye: np.ndarray, points: np.ndarray, boxes: np.ndarray) -> float:
    """The fraction of `points` (N, 3) hidden from `eye` (3,) by the boxes (K, 2, 3) (0 when none)."""
    if len(points) == 0 or len(boxes) == 0:
        return 0.0
    d = points - eye  # segment eye + s d, s in [0, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / np.where(np.abs(d) < 1e-12, 1e-12, d)
        t0 = (boxes[None, :, 0, :] - eye) * inv[:, None, :]
        t1 = (boxes[None, :, 1, :] - eye) * inv[:, None, :]
    enter = np.minimum(t0, t1).max(axis=2)
    leave = np.maximum(t0, t1).min(axis=2)
    hit = (enter <= leave) & (leave > 0.0) & (enter < 0.995)
    return float(np.mean(hit.any(axis=1)))
