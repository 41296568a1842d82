"""The geometric world of a scene: loaded robots and coal shapes for every body.

A body is named by a `BodyRef`: ("link", robot, geometry index), ("object", name) or
("obstacle", name). Supports with a `body` are that obstacle or object; supports without
one are flat regions with no collision shape.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from lgp.geometry.robot import Robot, RobotError, load_robot
from lgp.geometry.scene import Body, RobotSpec, Scene, Support

BodyRef = tuple  # ("link", robot, index) | ("object", name) | ("obstacle", name)


@dataclass
class World:
    """Robots and coal geometries of one scene; `q_slices[r]` is robot r's block of q."""

    scene: Scene
    robots: dict[str, Robot]
    shapes: dict[BodyRef, object] = field(default_factory=dict)
    q_slices: dict[str, slice] = field(default_factory=dict)

    @property
    def nq(self) -> int:
        return sum(r.nq for r in self.robots.values())

    def q_start(self) -> np.ndarray:
        return np.concatenate([r.q_start for r in self.robots.values()])

    def limits(self) -> tuple[np.ndarray, np.ndarray]:
        lo = np.concatenate([r.lower for r in self.robots.values()])
        hi = np.concatenate([r.upper for r in self.robots.values()])
        return lo, hi

    def circle_pairs(self) -> list[tuple[int, int]]:
        """Indices in q of the (cos θ, sin θ) pair of every continuous joint (nq 2, nv 1), which
        must stay on the unit circle."""
        out = []
        for r in self.robots.values():
            m, start = r.model, self.q_slices[r.name].start
            for j in range(1, m.njoints):
                if m.nqs[j] == 2 and m.nvs[j] == 1:
                    out.append((start + m.idx_qs[j], start + m.idx_qs[j] + 1))
        return out

    def joint_names(self) -> list[str]:
        if len(self.robots) == 1:
            return next(iter(self.robots.values())).joint_names()
        return [f"{r.name}/{j}" for r in self.robots.values() for j in r.joint_names()]

    def links(self, robot: str) -> list[BodyRef]:
        return [("link", robot, i) for i in range(len(self.robots[robot].geometry.geometryObjects))]

    def hand(self, robot: str) -> set[BodyRef]:
        return {("link", robot, i) for i in self.robots[robot].gripper_geoms}

    @cached_property
    def support_bodies(self) -> frozenset[BodyRef]:
        """The collision bodies that carry a support (its body, or the obstacle under a region)."""
        bodies = (self.body_of_support(s.name) for s in self.scene.supports)
        return frozenset(b for b in bodies if b is not None)

    def body_of_support(self, support: str | None) -> BodyRef | None:
        """The collision body a support is part of: its declared body, the obstacle whose top
        face carries a world region (None if none does, or no support)."""
        if support is None:
            return None
        for s in self.scene.supports:
            if s.name == support and s.body:
                return self.ref(s.body)
            if s.name == support:
                return _carrier(self.scene, s)
        return self.ref(support)

    def ref(self, name: str) -> BodyRef:
        """("object", name) or ("obstacle", name)."""
        if any(b.name == name for b in self.scene.objects):
            return ("object", name)
        return ("obstacle", name)

    def self_pairs(self, robot: str) -> list[tuple[BodyRef, BodyRef]]:
        geom = self.robots[robot].geometry
        return [(("link", robot, cp.first), ("link", robot, cp.second)) for cp in geom.collisionPairs]


def _carrier(scene: Scene, support: Support, tol: float = 1e-3) -> BodyRef | None:
    """The upright obstacle whose top face lies at a world region's height under its centre."""
    x0, y0, x1, y1 = support.region or (0.0, 0.0, 0.0, 0.0)
    for b in scene.obstacles:
        local = np.linalg.inv(b.pose) @ np.array([(x0 + x1) / 2, (y0 + y1) / 2, support.height, 1.0])
        half = np.abs(b.footprint()[0])
        on_top = abs(local[2] - b.half_height()) <= tol and (np.abs(local[:2]) <= half).all()
        if b.pose[2, 2] > 0.999 and on_top:
            return ("obstacle", b.name)
    return None


def _load(spec: RobotSpec) -> Robot:
    """`load_robot`, its error tagged with the robot's name."""
    try:
        return load_robot(spec)
    except RobotError as e:
        e.robot = spec.name
        raise


def build_world(scene: Scene) -> World:
    """Load every robot of `scene` and make coal shapes for links, obstacles and objects."""
    from lgp.geometry.shapes import make_shape

    robots = {spec.name: _load(spec) for spec in scene.robots}
    world = World(scene, robots)
    start = 0
    for r in robots.values():
        world.q_slices[r.name] = slice(start, start + r.nq)
        start += r.nq
        for i, g in enumerate(r.geometry.geometryObjects):
            world.shapes[("link", r.name, i)] = g.geometry
    for b in scene.obstacles:
        world.shapes[("obstacle", b.name)] = make_shape(b.shape, b.size)
    for b in scene.objects:
        world.shapes[("object", b.name)] = make_shape(b.shape, b.size)
    return world


def body_spec(world: World, ref: BodyRef) -> Body:
    """The scene body behind an object or obstacle ref."""
    return world.scene.body(ref[1])
