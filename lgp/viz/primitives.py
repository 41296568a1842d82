"""Meshcat parts of the primitive shapes of the result JSON, z the axis of cylinders and capsules."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from lgp.viz.bodies import Part
from lgp.viz.errors import VizError

#: size entries per shape: box full extents [x, y, z]; sphere [r]; cylinder/capsule [r, length] [m]
SIZE_LENGTHS = {"box": 3, "sphere": 1, "cylinder": 2, "capsule": 2}

#: rotation taking meshcat's cylinder axis (y) to z: +90 deg about x
_Y_TO_Z = np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])


def shape_parts(shape: str, size: Sequence[float], what: str = "shape") -> tuple[Part, ...]:
    """Parts of a `shape` of `size` [m] centred at the body origin; `what` names it in errors."""
    if shape not in SIZE_LENGTHS:
        raise VizError(f"{what}: unknown shape {shape!r}; valid: {', '.join(SIZE_LENGTHS)}")
    s = [float(v) for v in size]
    if len(s) != SIZE_LENGTHS[shape] or not all(np.isfinite(v) and v > 0 for v in s):
        raise VizError(f"{what}: {shape} needs {SIZE_LENGTHS[shape]} size values > 0, got {list(size)}")
    if shape == "box":
        return (box_part(s),)
    if shape == "sphere":
        return (sphere_part(s[0]),)
    if shape == "cylinder":
        return (cylinder_part(s[0], s[1]),)
    return capsule_parts(s[0], s[1])


def box_part(extents: Sequence[float], name: str = "box", local: np.ndarray | None = None) -> Part:
    """A box of full `extents` [x, y, z] [m] centred at `local` (default: the body origin)."""
    import meshcat.geometry as mg

    return Part(name, mg.Box([float(v) for v in extents]), np.eye(4) if local is None else local)


def sphere_part(radius: float, name: str = "sphere", z: float = 0.0) -> Part:
    """A sphere of `radius` [m] centred at height `z` [m] on the body's z axis."""
    import meshcat.geometry as mg

    local = np.eye(4)
    local[2, 3] = z
    return Part(name, mg.Sphere(float(radius)), local)


def cylinder_part(radius: float, length: float, name: str = "cylinder") -> Part:
    """A cylinder of `radius` and `length` [m] along the body's z axis, centred at its origin."""
    import meshcat.geometry as mg

    return Part(name, mg.Cylinder(float(length), float(radius)), _Y_TO_Z.copy())


def capsule_parts(radius: float, length: float) -> tuple[Part, ...]:
    """A capsule (meshcat 0.3.2 has none): a z cylinder of `length` [m] and two end spheres."""
    return (cylinder_part(radius, length),
            sphere_part(radius, "cap_top", length / 2), sphere_part(radius, "cap_bottom", -length / 2))
