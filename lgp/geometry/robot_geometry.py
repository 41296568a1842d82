"""Collision geometry of a robot with true signed distances: meshes become convex hulls."""

from __future__ import annotations

import os


def collision_model(model, urdf: str, srdf: str | None, package_dirs: list[str]):  # type: ignore
    """A pinocchio.GeometryModel of `urdf` whose meshes are replaced by their convex hulls, with
    the self-collision pairs that the SRDF does not disable (adjacent links are never paired)."""
    import pinocchio as pin

    from lgp.geometry.shapes import convex_hull

    geom = pin.buildGeomFromUrdf(model, urdf, pin.COLLISION, package_dirs=package_dirs)
    for g in geom.geometryObjects:
        if "BVH" in type(g.geometry).__name__:
            g.geometry = convex_hull(g.geometry)
    geom.addAllCollisionPairs()
    if srdf and os.path.isfile(srdf):
        pin.removeCollisionPairs(model, geom, srdf)
    _remove_same_or_adjacent(model, geom)
    return geom


def _remove_same_or_adjacent(model, geom) -> None:  # type: ignore[no-untyped-def]
    """Geometries on one joint, or on a joint and its parent, touch by construction."""
    import pinocchio as pin

    objs = geom.geometryObjects
    for cp in list(geom.collisionPairs):
        ja, jb = objs[cp.first].parentJoint, objs[cp.second].parentJoint
        if ja == jb or model.parents[ja] == jb or model.parents[jb] == ja:
            geom.removeCollisionPair(pin.CollisionPair(cp.first, cp.second))
