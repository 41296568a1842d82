"""The scene model M_geom (seed §3): robots, static obstacles, movable objects and supports.

Poses are 4x4 homogeneous matrices in the world frame [m]; sizes follow the result JSON:
box = full extents [x, y, z], sphere = [r], cylinder and capsule = [r, length] (axis z).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

SHAPE_KINDS = ("box", "sphere", "cylinder", "capsule")


@dataclass(frozen=True)
class Body:
    """A rigid body with one primitive collision shape; `pose` is its initial world pose."""

    name: str
    shape: str
    size: tuple[float, ...]
    pose: np.ndarray = field(compare=False)

    def half_height(self) -> float:
        """Half the extent along the body's own z axis [m] (its bottom face below the centre)."""
        if self.shape == "box":
            return self.size[2] / 2
        if self.shape == "sphere":
            return self.size[0]
        if self.shape == "capsule":
            return self.size[1] / 2 + self.size[0]
        return self.size[1] / 2

    def radius(self) -> float:
        """The radius [m] of the smallest ball about the body's origin that holds it."""
        if self.shape == "box":
            return float(np.linalg.norm(self.size[:3])) / 2
        if self.shape == "sphere":
            return self.size[0]
        if self.shape == "capsule":
            return self.size[0] + self.size[1] / 2
        return float(np.hypot(self.size[0], self.size[1] / 2))

    def footprint(self) -> np.ndarray:
        """Corners (4, 2) of the body's bottom face in its own x-y frame [m]."""
        if self.shape == "box":
            hx, hy = self.size[0] / 2, self.size[1] / 2
        else:
            hx = hy = self.size[0]
        return np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])


@dataclass(frozen=True)
class Support:
    """A surface objects can rest on: a rectangle `region` = (xmin, ymin, xmax, ymax) [m] in the
    frame of `body` (world if None), at height `height` [m] above that frame's origin.
    With a body and no region, the surface is the body's top face."""

    name: str
    region: tuple[float, float, float, float] | None
    height: float
    body: str | None = None


@dataclass(frozen=True)
class RobotSpec:
    """How to build one robot: `model` is an example-robot-data name or a URDF path."""

    name: str
    model: str
    urdf: str | None
    srdf: str | None
    base: np.ndarray = field(compare=False)
    start: tuple[float, ...] | dict[str, float] | None
    gripper: str
    fingers: tuple[str, ...] = ()
    gripper_links: tuple[str, ...] | None = None
    tool_parent: str | None = None  # with `tool`: a frame `gripper` is added there
    tool: np.ndarray | None = field(default=None, compare=False)
    grasp_depth: float | None = None  # gripper frame below the grasped face [m]; None: centre


@dataclass(frozen=True)
class SceneOptions:
    """Geometric tolerances of one scene [m] and its path resolution: `steps` path points per
    action, `substeps` interpolated collision checks inside each step. Checked when built
    (OptionError); a scene file's values are checked first, with file and line."""

    margin: float = 0.02
    steps: int = 10
    substeps: int = 1

    def __post_init__(self) -> None:
        from lgp.input_files import MAX_STEPS, MAX_SUBSTEPS, MAX_TOLERANCE
        from lgp.option_checks import number

        number("margin", self.margin, 0.0, MAX_TOLERANCE)
        number("steps", self.steps, 1, MAX_STEPS, integer=True)
        number("substeps", self.substeps, 1, MAX_SUBSTEPS, integer=True)


@dataclass(frozen=True)
class Scene:
    """Everything geometric about one problem; names match the PDDL objects.
    `configurations[robot][name]`: the scene's named joint vectors [rad or m] (`at` fluents)."""

    path: str
    robots: tuple[RobotSpec, ...]
    obstacles: tuple[Body, ...]
    objects: tuple[Body, ...]
    supports: tuple[Support, ...]
    options: SceneOptions = SceneOptions()
    configurations: dict[str, dict[str, tuple[float, ...]]] = field(default_factory=dict, compare=False)

    def body(self, name: str) -> Body:
        """The obstacle or movable object called `name`."""
        for b in self.obstacles + self.objects:
            if b.name == name:
                return b
        raise KeyError(name)

    def names(self) -> set[str]:
        """Every named thing of the scene."""
        return {x.name for x in self.robots + self.obstacles + self.objects + self.supports}
