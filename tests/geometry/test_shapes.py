"""Primitive shapes by kind and size; convex hulls of meshes."""

from __future__ import annotations

import coal
import numpy as np
import pytest

from lgp.errors import LgpError
from lgp.geometry.shapes import SHAPE_KINDS, convex_hull, distance_shape, make_shape


def test_make_shape_sizes():
    box = make_shape("box", [0.2, 0.4, 0.6])
    assert isinstance(box, coal.Box) and np.allclose(box.halfSide, [0.1, 0.2, 0.3])
    sphere = make_shape("sphere", [0.05])
    assert isinstance(sphere, coal.Sphere) and sphere.radius == 0.05
    cylinder = make_shape("cylinder", (0.1, 0.8))
    assert isinstance(cylinder, coal.Cylinder) and (cylinder.radius, cylinder.halfLength) == (0.1, 0.4)
    capsule = make_shape("capsule", np.array([0.1, 0.5]))
    assert isinstance(capsule, coal.Capsule) and (capsule.radius, capsule.halfLength) == (0.1, 0.25)


@pytest.mark.parametrize(
    ("kind", "size", "message"),
    [
        ("cone", [1.0], "valid kinds: box, sphere, cylinder, capsule"),
        ("box", [1.0, 2.0], "box needs 3 size"),
        ("sphere", [0.0], "must be finite and > 0"),
        ("cylinder", [0.1, float("nan")], "must be finite and > 0"),
        ("capsule", "ab", "list of numbers"),
    ],
)
def test_make_shape_rejects_bad_input(kind, size, message):
    with pytest.raises(LgpError, match=message):
        make_shape(kind, size)


def test_shape_kinds_listed():
    assert SHAPE_KINDS == ("box", "sphere", "cylinder", "capsule")


def test_convex_hull_of_panda_meshes(panda):
    _, collision = panda
    meshes = [g for g in collision.geometryObjects if isinstance(g.geometry, coal.BVHModelBase)]
    assert len(meshes) == 9
    for g in meshes:
        hull = convex_hull(g)
        assert isinstance(hull, coal.ConvexBase) and hull.num_points >= 4
        assert convex_hull(hull) is hull
        vertices = np.array(g.geometry.vertices())
        assert np.all(np.linalg.norm(vertices - hull.aabb_center, axis=1) <= hull.aabb_radius + 1e-12)
        assert distance_shape(g) is not None


def test_convex_hull_rejects_primitives(panda):
    _, collision = panda
    box = next(g for g in collision.geometryObjects if isinstance(g.geometry, coal.Box))
    with pytest.raises(LgpError, match="not a mesh"):
        convex_hull(box)
    shape = distance_shape(box)  # a new wrapper of the same shared coal object each access
    assert isinstance(shape, coal.Box) and np.array_equal(shape.halfSide, box.geometry.halfSide)
