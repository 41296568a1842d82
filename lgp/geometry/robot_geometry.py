"""Collision geometry of a robot with true signed distances: meshes become convex hulls."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # imported lazily at run time; pinocchio has no stubs (its names are Any to mypy)
    import numpy as np
    import pinocchio as pin


def collision_model(
    model: pin.Model, urdf: str, srdf: str | None, package_dirs: list[str]
) -> pin.GeometryModel:
    """A pinocchio.GeometryModel of `urdf` whose meshes are replaced by their convex hulls, with
    the self-collision pairs that the SRDF does not disable (adjacent links are never paired)."""
    import pinocchio as pin

    from lgp.geometry.shapes import convex_hull

    geom = pin.buildGeomFromUrdf(model, urdf, pin.COLLISION, package_dirs=package_dirs)
    for g in geom.geometryObjects:
        if "BVH" in type(g.geometry).__name__:
            g.geometry = convex_hull(g.geometry)
    geom = _merge_per_frame(geom)
    geom.addAllCollisionPairs()
    if srdf and os.path.isfile(srdf):
        pin.removeCollisionPairs(model, geom, srdf)
    _remove_same_or_adjacent(model, geom)
    return geom


def _merge_per_frame(geom: pin.GeometryModel) -> pin.GeometryModel:
    """One convex hull per link frame: several primitives on one link (the Panda's finger pads
    are four boxes each) become the hull of their corners, which cuts distance pairs 4x. A link
    with a round primitive (cylinder, sphere, capsule: no corners) keeps its shapes apart."""
    import coal
    import numpy as np
    import pinocchio as pin

    groups: dict[int, list] = {}
    for g in geom.geometryObjects:
        groups.setdefault(g.parentFrame, []).append(g)
    merged = pin.GeometryModel()
    for objs in groups.values():
        if len(objs) == 1 or not all(_has_corners(g) for g in objs):
            for g in objs:
                merged.addGeometryObject(g)
            continue
        points = np.vstack([_corners(g) for g in objs])
        hull = coal.Convex.convexHull([p for p in points], False, "Qt")
        first = objs[0]
        merged.addGeometryObject(pin.GeometryObject(first.name.rsplit("_", 1)[0], first.parentJoint,
                                                    first.parentFrame, pin.SE3.Identity(), hull))
    return merged


def _has_corners(g: pin.GeometryObject) -> bool:
    """A box or a convex polytope (the shapes `_corners` spans)."""
    return hasattr(g.geometry, "halfSide") or hasattr(g.geometry, "points")


def _corners(g: pin.GeometryObject) -> np.ndarray:
    """Points spanning a geometry, in its parent joint's frame."""
    import itertools

    import numpy as np

    shape = g.geometry
    if hasattr(shape, "halfSide"):
        local = np.array(list(itertools.product(*[(-h, h) for h in shape.halfSide])))
    else:
        local = np.array(shape.points())
    corners: np.ndarray = local @ np.array(g.placement.rotation).T + np.array(g.placement.translation)
    return corners


def _remove_same_or_adjacent(model: pin.Model, geom: pin.GeometryModel) -> None:
    """Geometries on one joint, or on a joint and its parent, touch by construction."""
    import pinocchio as pin

    objs = geom.geometryObjects
    # copied out first: Pinocchio hands back references into its vector, which removing shifts
    for a, b in [(cp.first, cp.second) for cp in geom.collisionPairs]:
        ja, jb = objs[a].parentJoint, objs[b].parentJoint
        if ja == jb or model.parents[ja] == jb or model.parents[jb] == ja:
            geom.removeCollisionPair(pin.CollisionPair(a, b))
