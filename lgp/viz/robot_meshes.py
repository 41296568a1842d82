"""Meshcat parts of one Pinocchio geometry object (a robot link's collision or visual shape).

STL and OBJ mesh files are embedded as they are (small for collision meshes); any other mesh
(e.g. Collada) becomes the triangle mesh coal loaded from it; a shape with neither becomes
its bounding box.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from lgp.viz.bodies import Part
from lgp.viz.primitives import box_part, capsule_parts, cylinder_part, sphere_part


def geometry_parts(gobj: Any) -> tuple[Part, ...]:
    """Parts of the pinocchio.GeometryObject `gobj`, in the frame of its placement `oMg`."""
    import coal

    g = gobj.geometry
    if isinstance(g, coal.Box):
        return (box_part((2.0 * np.asarray(g.halfSide)).tolist()),)
    if isinstance(g, coal.Sphere):
        return (sphere_part(g.radius),)
    if isinstance(g, coal.Cylinder):
        return (cylinder_part(g.radius, 2.0 * g.halfLength),)
    if isinstance(g, coal.Capsule):
        return capsule_parts(g.radius, 2.0 * g.halfLength)
    return (mesh_part(gobj),)


def mesh_part(gobj: Any) -> Part:
    """The mesh of `gobj`: its STL/OBJ file scaled by `meshScale`, else coal's triangles, else a box."""
    import meshcat.geometry as mg

    path = Path(str(gobj.meshPath))
    scale = np.diag(list(np.asarray(gobj.meshScale, dtype=float)) + [1.0])
    suffix = path.suffix.lower()
    if suffix == ".stl" and path.is_file():
        return Part("mesh", _current(mg.StlMeshGeometry.from_file(str(path))), scale)
    if suffix == ".obj" and path.is_file():
        return Part("mesh", _current(mg.ObjMeshGeometry.from_file(str(path))), scale)
    triangles = _triangles(gobj.geometry)
    if triangles is not None:  # coal's vertices are already scaled
        return Part("mesh", mg.TriangularMeshGeometry(*triangles), np.eye(4))
    return _bounding_box(gobj.geometry)


def _current(mesh: Any) -> Any:
    """`mesh` (a meshcat MeshGeometry) lowered as "_meshfile_geometry" rather than 0.3.2's "_meshfile",
    which its own viewer logs as deprecated once per mesh."""
    out = _mesh_file_geometry_class()(mesh.contents, mesh.mesh_format)
    out.uuid = mesh.uuid
    return out


@lru_cache(maxsize=1)
def _mesh_file_geometry_class() -> type:
    import meshcat.geometry as mg

    class MeshFileGeometry(mg.MeshGeometry):
        def lower(self, object_data: Any) -> dict[str, Any]:
            return dict(super().lower(object_data), type="_meshfile_geometry")

    return MeshFileGeometry


def _triangles(g: Any) -> tuple[np.ndarray, np.ndarray] | None:
    """(vertices (N, 3) [m], faces (M, 3)) of a coal BVH model, or None for other geometries."""
    if not hasattr(g, "tri_indices") or not getattr(g, "num_tris", 0):
        return None
    vertices = np.asarray(g.vertices(), dtype=float).reshape(-1, 3)
    faces = np.array([[t[0], t[1], t[2]] for t in (g.tri_indices(i) for i in range(g.num_tris))])
    return vertices, faces


def _bounding_box(g: Any) -> Part:
    """The local axis-aligned bounding box of a coal geometry (a 1 cm cube if it has none)."""
    try:
        g.computeLocalAABB()
        lo, hi = np.asarray(g.aabb_local.min_), np.asarray(g.aabb_local.max_)
    except (AttributeError, RuntimeError):
        lo, hi = -0.005 * np.ones(3), 0.005 * np.ones(3)
    local = np.eye(4)
    local[:3, 3] = (lo + hi) / 2
    return box_part(np.maximum(hi - lo, 1e-4), "bbox", local)
