"""What the viewer draws: rigid bodies made of meshcat geometries, each with its poses over time."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Part:
    """One meshcat geometry of a body, placed at `local` (4x4, translation [m]) in the body frame."""

    name: str
    geometry: Any  # meshcat.geometry.Geometry
    local: np.ndarray


@dataclass(frozen=True)
class Body:
    """A rigid body: its parts, one meshcat material for all of them, and its world poses.

    `poses` is ``(T, 7)``: one ``[x, y, z [m], qx, qy, qz, qw]`` row per trajectory point.
    """

    parts: tuple[Part, ...]
    material: Any  # meshcat.geometry.Material
    poses: np.ndarray


def phong(color: int, opacity: float = 1.0) -> Any:
    """A meshcat Phong material of colour `color` (0xRRGGBB) and `opacity` in [0, 1]."""
    import meshcat.geometry as mg

    return mg.MeshPhongMaterial(color=color, opacity=opacity, transparent=opacity < 1.0)
