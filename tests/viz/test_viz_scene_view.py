"""scene_view: robots posed by FK (base included), objects by their frames, shapes as meshcat parts."""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
import pytest

from lgp.viz.errors import VizError
from lgp.viz.poses import xyzquat_matrix
from lgp.viz.primitives import shape_parts
from lgp.viz.scene_view import MOVABLE_COLORS, STATIC_COLORS, scene_view


def test_point_robot_bodies(point_result: dict[str, Any]) -> None:
    view = scene_view(point_result)
    assert view.problem == "point_push" and view.t[-1] == pytest.approx(3.0)
    gripper = view.bodies["robots/point/y"]
    q = np.asarray(point_result["trajectory"]["q"])
    assert np.allclose(gripper.poses[:, :2], q) and np.allclose(gripper.poses[:, 2], 0.02)
    assert [p.name for p in gripper.parts] == ["gripper_0_sphere"]
    assert view.bodies["objects/box"].material.color in MOVABLE_COLORS
    assert view.bodies["objects/post"].material.color == STATIC_COLORS[0]


def test_joint_order_follows_the_result(point_result: dict[str, Any]) -> None:
    swapped = copy.deepcopy(point_result)
    swapped["robots"]["point"]["joints"] = ["y", "x"]
    swapped["trajectory"]["q"] = [[y, x] for x, y in point_result["trajectory"]["q"]]
    a, b = scene_view(point_result), scene_view(swapped)
    assert np.allclose(a.bodies["robots/point/y"].poses, b.bodies["robots/point/y"].poses)


def test_base_pose_moves_the_robot(point_result: dict[str, Any]) -> None:
    turned = copy.deepcopy(point_result)
    s = np.sqrt(0.5)
    turned["robots"]["point"]["base"] = [1.0, 0.0, 0.0, 0.0, 0.0, s, s]  # 90 deg about z, 1 m along x
    x, y = turned["trajectory"]["q"][-1]
    end = scene_view(turned).bodies["robots/point/y"].poses[-1]
    assert end[:3] == pytest.approx([1.0 - y, x, 0.0])


def test_primitive_parts() -> None:
    (cyl,) = shape_parts("cylinder", [0.1, 0.4])
    assert cyl.geometry.height == 0.4 and cyl.geometry.radiusTop == 0.1
    assert cyl.local @ np.array([0, 1, 0, 0]) == pytest.approx([0, 0, 1, 0])  # meshcat's y axis -> z
    capsule = shape_parts("capsule", [0.1, 0.4])
    assert [p.name for p in capsule] == ["cylinder", "cap_top", "cap_bottom"]
    assert [p.local[2, 3] for p in capsule[1:]] == pytest.approx([0.2, -0.2])
    (box,) = shape_parts("box", [0.1, 0.2, 0.3])
    assert box.geometry.lengths == [0.1, 0.2, 0.3]
    with pytest.raises(VizError, match="valid: box, sphere, cylinder, capsule"):
        shape_parts("cone", [1.0])
    with pytest.raises(VizError, match="sphere needs 1"):
        shape_parts("sphere", [0.1, 0.2])


def test_rotated_object_pose() -> None:
    s = np.sqrt(0.5)
    m = xyzquat_matrix(np.array([1.0, 2.0, 3.0, s, 0.0, 0.0, s]))  # 90 deg about x
    assert m[:3, 3] == pytest.approx([1, 2, 3]) and m[:3, :3] @ [0, 1, 0] == pytest.approx([0, 0, 1])


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda r: r["trajectory"].update(q=[[0.0, 0.0, 0.0]] * 31), "have nq=2"),
        (lambda r: r["trajectory"].update(t=[0.0, 1.0]), "t has shape"),
        (lambda r: r["robots"]["point"].update(model="nao"), "unknown robot 'nao'; known: .*panda"),
        (lambda r: r["robots"]["point"].update(model="/nowhere/r.urdf"), "not found"),
        (lambda r: r["robots"]["point"].update(joints=["x", "z"]), "do not match"),
        (lambda r: r["objects"]["box"].update(frames=[[0, 0, 0, 0, 0, 0, 1]] * 2), "2 frames for 31"),
        (lambda r: r["objects"]["post"].update(shape="torus"), "object post: unknown shape"),
    ],
)
def test_bad_results(point_result: dict[str, Any], edit: Any, message: str) -> None:
    edit(point_result)
    with pytest.raises(VizError, match=message):
        scene_view(point_result)


@pytest.mark.parametrize("model", ["panda", "ur5"])
def test_example_robot_data_names(model: str) -> None:
    from lgp.viz.robot_poses import load_robot, urdf_and_package_dirs

    urdf, dirs = urdf_and_package_dirs(model)
    assert urdf.endswith(".urdf") and "example-robot-data" in urdf and dirs[-1] in urdf
    _, geom = load_robot(model, {"model": model})
    assert geom.ngeoms > 0


def test_mesh_fallbacks() -> None:
    """A non-STL/OBJ mesh becomes coal's triangles; a shape without triangles its bounding box."""
    import coal
    import pinocchio as pin

    from lgp.viz.robot_meshes import geometry_parts

    tetra = coal.BVHModelOBBRSS()
    tetra.beginModel(4, 4)
    tetra.addVertices(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float))
    tetra.addTriangles(np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]], dtype=np.int64))
    tetra.endModel()
    mesh = pin.GeometryObject("m", 0, pin.SE3.Identity(), tetra)
    mesh.meshPath = "/somewhere/link.dae"
    (part,) = geometry_parts(mesh)
    assert part.geometry.vertices.shape == (4, 3) and part.geometry.faces.shape == (4, 3)
    ellipsoid = pin.GeometryObject("e", 0, pin.SE3.Identity(), coal.Ellipsoid(0.1, 0.2, 0.3))
    (box,) = geometry_parts(ellipsoid)
    assert box.name == "bbox" and box.geometry.lengths == pytest.approx([0.2, 0.4, 0.6])


def test_two_robots_split_q_in_order(point_result: dict[str, Any]) -> None:
    two = copy.deepcopy(point_result)
    two["robots"]["other"] = dict(two["robots"]["point"], base=[0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 1.0])
    two["trajectory"]["q"] = [[x, y, 1.0 - x, 0.1] for x, y in point_result["trajectory"]["q"]]
    view = scene_view(two)
    first, second = view.bodies["robots/point/y"], view.bodies["robots/other/y"]
    assert np.allclose(first.poses, scene_view(point_result).bodies["robots/point/y"].poses)
    assert second.poses[-1][:3] == pytest.approx([1.0 - 0.8, 0.1, 0.5])
    assert first.material.color != second.material.color
