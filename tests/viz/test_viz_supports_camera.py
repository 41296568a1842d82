"""Supports drawn as slabs (the goal one green), the point robot's marker, and a camera that frames the
task from the side away from the robot where the obstacles hide least of what moves."""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
import pytest

from lgp.viz.camera import FOV_DEG, body_corners, frame_task, task_points
from lgp.viz.errors import VizError
from lgp.viz.occlusion import hidden_fraction
from lgp.viz.robot_marker import MAST
from lgp.viz.scene_view import scene_view
from lgp.viz.supports import GOAL_COLOR, LIFT, SUPPORT_COLOR, THICKNESS, goal_supports


@pytest.fixture
def lab(point_result: dict[str, Any]) -> dict[str, Any]:
    """The point robot's result with two region supports (the box ends on `shelf`), one on the post."""
    out = copy.deepcopy(point_result)
    out["supports"] = {"table": {"body": None, "region": [0.1, 0.2, 0.3, 0.4], "height": 0.0},
                       "shelf": {"body": None, "region": [0.7, 0.4, 0.9, 0.6], "height": 0.05},
                       "post_top": {"body": "post", "region": None, "height": 0.0}}
    out["objects"]["box"]["rests"] = [{"support": "table", "from": 0, "to": 0},
                                      {"support": "shelf", "from": 30, "to": 30}]
    return out


def _slab_world(view: Any, name: str) -> tuple[np.ndarray, np.ndarray]:
    """(centre, extents) of support `name`'s slab in the world at the first point (no rotation)."""
    body = view.bodies[f"supports/{name}"]
    (part,) = body.parts
    return body.poses[0, :3] + part.local[:3, 3], np.asarray(getattr(part.geometry, "lengths", [0, 0, 0]))


def test_region_slabs_lie_on_their_regions(lab: dict[str, Any]) -> None:
    view = scene_view(lab)
    centre, size = _slab_world(view, "shelf")
    assert centre == pytest.approx([0.8, 0.5, 0.05 + LIFT - THICKNESS / 2])
    assert size == pytest.approx([0.2, 0.2, THICKNESS])
    assert view.bodies["supports/shelf"].material.color == GOAL_COLOR  # the box ends there
    assert view.bodies["supports/table"].material.color == SUPPORT_COLOR
    assert view.bodies["supports/shelf"].material.transparent


def test_top_face_slab_follows_its_body(lab: dict[str, Any]) -> None:
    """The post is a cylinder of radius 0.05 and length 0.3 at z = 0.15: its top face is at z = 0.3."""
    view = scene_view(lab)
    body = view.bodies["supports/post_top"]
    (part,) = body.parts
    assert np.allclose(body.poses, view.bodies["objects/post"].poses)
    assert body.poses[0, 2] + part.local[2, 3] + THICKNESS / 2 == pytest.approx(0.3 + LIFT)
    assert part.geometry.radiusTop == pytest.approx(0.05) and part.geometry.height == pytest.approx(THICKNESS)


def test_goal_atoms_name_the_goal_supports(lab: dict[str, Any]) -> None:
    assert goal_supports(lab) == {"shelf"}
    assert goal_supports(lab | {"goal": ["on(box,table)", "holding(point,box)"]}) == {"table"}


@pytest.mark.parametrize(("support", "message"), [
    ({"body": "nowhere", "region": None, "height": 0.0}, "not among the objects"),
    ({"body": None, "region": None, "height": 0.0}, "neither a region nor a body"),
    ({"body": None, "region": [0.3, 0.0, 0.1, 0.2], "height": 0.0}, "is empty"),
])
def test_bad_supports(lab: dict[str, Any], support: dict[str, Any], message: str) -> None:
    lab["supports"]["bad"] = support
    with pytest.raises(VizError, match=f"support bad: .*{message}"):
        scene_view(lab)


def test_point_robot_gets_a_marker_on_its_gripper(point_result: dict[str, Any]) -> None:
    view = scene_view(point_result)
    marker, gripper = view.bodies["robots/point/marker"], view.bodies["robots/point/y"]
    assert np.allclose(marker.poses, gripper.poses)
    top = next(p for p in marker.parts if p.name == "marker_top")
    assert top.local[2, 3] == pytest.approx(MAST)  # above the gripper, over what it holds
    tooled = copy.deepcopy(point_result)
    tooled["robots"]["point"]["tool"] = {"parent": "gripper", "pose": [0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 1.0]}
    lifted = scene_view(tooled).bodies["robots/point/marker"].poses
    assert lifted[:, :3] == pytest.approx(gripper.poses[:, :3] + [0.0, 0.0, 0.1])


def test_panda_gets_no_marker(panda_result: dict[str, Any]) -> None:
    assert not any(path.endswith("/marker") for path in scene_view(panda_result).bodies)


def _in_view(camera: Any, points: np.ndarray, aspect: float) -> np.ndarray:
    """Which points a camera at `camera.position` looking at `camera.target` sees, `aspect` wide."""
    back = camera.position - camera.target
    back /= np.linalg.norm(back)
    right = np.cross([0.0, 0.0, 1.0], back)
    right /= np.linalg.norm(right)
    up = np.cross(back, right)
    rel = points - camera.position
    depth = -(rel @ back)
    tan_v = np.tan(np.radians(FOV_DEG) / 2)
    return (depth > 0) & (np.abs(rel @ up) <= depth * tan_v) & (np.abs(rel @ right) <= depth * tan_v * aspect)


def test_camera_frames_the_task_away_from_the_robot(lab: dict[str, Any]) -> None:
    view = scene_view(lab)
    camera = frame_task(view)
    pts = task_points(view, body_corners(view))
    assert _in_view(camera, pts, aspect=1.25).all()
    assert camera.position[2] > camera.target[2] + 0.1  # from above
    box = view.bodies["objects/box"].poses[:, :3].mean(axis=0)
    away = box[:2] - view.bases[0, :2]
    assert (camera.position[:2] - box[:2]) @ away > 0  # the robot stands behind what it moves
    assert np.linalg.norm(camera.position - camera.target) < 3.0  # not meshcat's far default


def test_camera_avoids_a_view_the_obstacles_block(lab: dict[str, Any]) -> None:
    """A wall on the preferred side: the camera looks from another side, which the wall does not block."""
    open_view = frame_task(scene_view(lab))
    walled = copy.deepcopy(lab)
    wall_xy = (open_view.position[:2] + open_view.target[:2]) / 2
    walled["objects"]["wall"] = {"shape": "box", "size": [0.3, 0.3, 3.0], "movable": False,
                                 "frames": [[*wall_xy, 1.5, 0, 0, 0, 1]]}
    view = scene_view(walled)
    camera = frame_task(view)
    box = np.array([[*wall_xy - 0.15, 0.0], [*wall_xy + 0.15, 3.0]])[None]
    moving = view.bodies["objects/box"].poses[:, :3]
    assert hidden_fraction(open_view.position, moving, box) > 0.5
    assert hidden_fraction(camera.position, moving, box) < 0.2


def test_hidden_fraction() -> None:
    wall = np.array([[[0.4, -1.0, -1.0], [0.6, 1.0, 1.0]]])
    eye = np.zeros(3)
    pts = np.array([[1.0, 0.0, 0.0], [0.3, 0.0, 0.0], [1.0, 5.0, 0.0], [-1.0, 0.0, 0.0]])
    assert hidden_fraction(eye, pts, wall) == pytest.approx(0.25)  # only the first is behind the wall
    assert hidden_fraction(eye, pts, np.zeros((0, 2, 3))) == 0.0
