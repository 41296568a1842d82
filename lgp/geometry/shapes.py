"""Collision shapes for signed distances: primitives by kind and size, convex hulls of meshes.

coal gives correct *signed* distances only between primitives and convex sets; mesh (BVH)
distances are unsigned, so meshes are replaced by their convex hull before use.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import coal

from lgp.errors import LgpError


def _box(size: Sequence[float]) -> coal.CollisionGeometry:
    """Box of full extents ``[x, y, z]`` [m], centred at the origin."""
    return coal.Box(*size)


def _sphere(size: Sequence[float]) -> coal.CollisionGeometry:
    """Sphere of radius ``[r]`` [m], centred at the origin."""
    return coal.Sphere(size[0])


def _cylinder(size: Sequence[float]) -> coal.CollisionGeometry:
    """Cylinder ``[r, length]`` [m], axis z, centred at the origin."""
    return coal.Cylinder(size[0], size[1])


def _capsule(size: Sequence[float]) -> coal.CollisionGeometry:
    """Capsule ``[r, length]`` [m] (length of the axis segment, axis z), centred at the origin."""
    return coal.Capsule(size[0], size[1])


_MAKERS: dict[str, tuple[int, str, Callable[[Sequence[float]], coal.CollisionGeometry]]] = {
    "box": (3, "[x, y, z] full extents", _box),
    "sphere": (1, "[radius]", _sphere),
    "cylinder": (2, "[radius, length] along z", _cylinder),
    "capsule": (2, "[radius, length] along z", _capsule),
}

SHAPE_KINDS = tuple(_MAKERS)
"""Valid ``kind`` values of :func:`make_shape`."""


def make_shape(kind: str, size: Sequence[float]) -> coal.CollisionGeometry:
    """A coal primitive centred at its frame origin; sizes [m], all finite and > 0.

    ``box``: ``[x, y, z]`` full extents; ``sphere``: ``[r]``; ``cylinder`` and ``capsule``:
    ``[r, length]`` with the axis along z (capsule length excludes the end caps).
    """
    if kind not in _MAKERS:
        raise LgpError(f"make_shape: unknown kind '{kind}'; valid kinds: {', '.join(SHAPE_KINDS)}")
    count, meaning, maker = _MAKERS[kind]
    values = _sizes(kind, size)
    if len(values) != count:
        raise LgpError(f"make_shape: {kind} needs {count} size value(s) {meaning} [m], got {list(values)}")
    if not all(math.isfinite(v) and v > 0.0 for v in values):
        raise LgpError(f"make_shape: {kind} sizes {meaning} [m] must be finite and > 0, got {list(values)}")
    return maker(values)


def _sizes(kind: str, size: Sequence[float]) -> list[float]:
    """``size`` as a list of floats, or LgpError naming the shape kind."""
    try:
        return [float(v) for v in size]
    except (TypeError, ValueError) as exc:
        raise LgpError(f"make_shape: {kind} size must be a list of numbers, got {size!r}") from exc


def _mesh_of(obj: Any) -> Any:
    """The geometry of a pinocchio GeometryObject, or ``obj`` itself."""
    return obj.geometry if hasattr(obj, "geometry") and hasattr(obj, "parentJoint") else obj


def convex_hull(obj: Any) -> coal.ConvexBase:
    """Convex hull of a mesh: a coal BVH model, or a pinocchio GeometryObject holding one.

    Uses qhull (``buildConvexHull(True, "Qt")``); the hull is cached on the BVH (``.convex``).
    A convex input is returned as is.
    """
    mesh = _mesh_of(obj)
    if isinstance(mesh, coal.ConvexBase):
        return mesh
    if not isinstance(mesh, coal.BVHModelBase):
        name = getattr(obj, "name", type(mesh).__name__)
        raise LgpError(f"convex_hull: '{name}' is a {type(mesh).__name__}, not a mesh (BVH model)")
    if mesh.convex is None:
        mesh.buildConvexHull(True, "Qt")
    hull = mesh.convex
    hull.computeLocalAABB()
    return hull


def distance_shape(obj: Any) -> coal.CollisionGeometry:
    """A geometry with correct signed distances: primitives/convex as is, meshes as their hull."""
    mesh = _mesh_of(obj)
    if isinstance(mesh, coal.BVHModelBase):
        return convex_hull(mesh)
    if isinstance(mesh, coal.ShapeBase):
        return mesh
    raise LgpError(f"distance_shape: unsupported collision geometry {type(mesh).__name__}")
