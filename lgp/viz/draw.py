"""Drawing a SceneView into a meshcat Visualizer: objects, start poses, and one animation."""

from __future__ import annotations

from typing import Any

import numpy as np

from lgp.viz.camera import frame_task, set_camera
from lgp.viz.errors import VizError
from lgp.viz.poses import is_constant, xyzquat_matrix
from lgp.viz.scene_view import SceneView

#: frame rate [1/s] of the animation clips; keyframes sit at the trajectory's own times
FPS = 30


def draw_scene(vis: Any, view: SceneView, grid: bool = True) -> None:
    """Set every body's parts and its pose at the first trajectory point, frame the task with the
    camera; show the floor grid if `grid`."""
    import meshcat.geometry as mg

    vis["/Grid"].set_property("visible", bool(grid))
    vis["/Axes"].set_property("visible", False)  # its 0.5 m lines at the origin look like a robot part
    set_camera(vis, frame_task(view))
    for path, body in view.bodies.items():
        for part in body.parts:
            node = vis[path][part.name]
            node.set_object(mg.Mesh(part.geometry, body.material))
            if not np.allclose(part.local, np.eye(4)):
                node.set_transform(part.local)
        vis[path].set_transform(xyzquat_matrix(body.poses[0]))


def animation(vis: Any, view: SceneView, speed: float = 1.0) -> Any:
    """A meshcat Animation moving every body whose pose changes, `speed` times real time.

    Keyframe k sits at ``t[k] - t[0]`` seconds / `speed`; three.js interpolates between keyframes
    (linear positions, slerped quaternions).
    """
    from meshcat.animation import Animation, AnimationClip, AnimationTrack

    if not speed > 0:
        raise VizError(f"speed must be > 0, got {speed}")
    frames = [float(f) for f in (view.t - view.t[0]) * FPS / speed]
    anim = Animation(default_framerate=FPS)
    for path, body in view.bodies.items():
        if len(frames) < 2 or is_constant(body.poses):
            continue
        position = AnimationTrack("position", "vector3", list(frames), body.poses[:, :3].tolist())
        quaternion = AnimationTrack("quaternion", "quaternion", list(frames), body.poses[:, 3:].tolist())
        tracks = {"position": position, "quaternion": quaternion}
        anim.clips[vis[path].path] = AnimationClip(tracks=tracks, fps=FPS)
    return anim


def draw_animated(vis: Any, view: SceneView, grid: bool = True, speed: float = 1.0,
                  play: bool = True) -> None:
    """`draw_scene`, then set the animation (played once, `speed` times real time, if `play`)."""
    draw_scene(vis, view, grid)
    vis.set_animation(animation(vis, view, speed), play=play, repetitions=1)
