"""A TAMP instance (Π_sym, M_geom, R) of the seed, loaded from a problem folder.

A problem folder holds `problem.pddl` and `scene.yaml`; the domain (`domain.pddl` and
`refinement.yaml`) sits in the same folder or in the folder named by the scene's `domain` key.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from lgp.errors import InputError
from lgp.geometry.scene import Scene
from lgp.geometry.world import World
from lgp.logic.strips import Task
from lgp.modes.declaration import Refinement
from lgp.modes.modes import Mode, Switch, ground_switch, initial_mode, mode_sequence
from lgp.modes.tolerances import Tolerances
from lgp.problem.yaml_file import YamlDoc


@dataclass
class Problem:
    """Symbolic task, scene, refinement declaration; the world (robots loaded) on first use."""

    name: str
    path: str
    task: Task
    scene: Scene
    refinement: Refinement
    params: dict[str, tuple[str, ...]]
    files: dict[str, str] = field(default_factory=dict)
    robot_lines: dict[str, int | None] = field(default_factory=dict)
    body_lines: dict[str, int | None] = field(default_factory=dict)  # robots' start, objects, obstacles

    def __repr__(self) -> str:
        return (f"Problem({self.name!r}, path={self.path!r}, robots={[r.name for r in self.scene.robots]}, "
                f"objects={[b.name for b in self.scene.objects]}, actions={len(self.task.actions)})")

    def line_of(self, text: str) -> int | None:
        """The scene line of the first body `text` names (objects first, then robots, obstacles)."""
        import re

        for name, line in self.body_lines.items():
            if re.search(rf"(?<![\w/]){re.escape(name)}(?![\w])", text):
                return line
        return None

    @cached_property
    def world(self) -> World:
        """The robots loaded; a robot that cannot be built is bad input in the scene file."""
        from lgp.geometry.robot import RobotError
        from lgp.geometry.world import build_world

        try:
            return build_world(self.scene)
        except RobotError as e:
            if e.file is not None:  # the URDF or SRDF is at fault
                raise InputError(e.file, str(e), e.line) from None
            scene = self.files.get("scene", self.path)
            raise InputError(scene, str(e), self.robot_lines.get(e.robot or "")) from None

    @cached_property
    def tolerances(self) -> Tolerances:
        """Every tolerance of this problem: the scene's margin, the declaration's stack tolerance."""
        return Tolerances(margin=self.scene.options.margin, stack=self.refinement.stack_tolerance)

    def goal_reachable(self) -> bool:
        from lgp.logic.skeletons import goal_reachable

        return goal_reachable(self.task)

    def modes(self, skeleton) -> tuple[list[Switch | None], list[Mode]]:  # type: ignore[no-untyped-def]
        """The ground switches of a skeleton's actions and the modes m_0 .. m_T."""
        robot = self.scene.robots[0].name
        switches = [ground_switch(self.refinement, a, self.params[a.name], robot) for a in skeleton.actions]
        m0 = initial_mode(self.refinement, self.task.init, [b.name for b in self.scene.objects])
        return switches, mode_sequence(m0, switches)


def problem_files(path: str | Path) -> dict[str, Path]:
    """The problem and scene files of a problem given as its folder or its problem .pddl file."""
    p = Path(path)
    if not p.exists():
        raise InputError(p, "no such file or folder")
    if not p.is_dir() and (not p.is_file() or p.suffix.lower() != ".pddl"):
        raise InputError(p, "not a problem: give a problem folder (with problem.pddl and scene.yaml) "
                            "or its problem .pddl file")
    folder = p if p.is_dir() else p.parent
    files = {"problem": p if p.is_file() else folder / "problem.pddl", "scene": folder / "scene.yaml"}
    for file in files.values():
        if not file.exists():
            raise InputError(file, "file not found (a problem folder needs problem.pddl and scene.yaml)")
    return files


def load(path: str | Path) -> Problem:
    """Read and cross-check a problem; bad input raises InputError naming file and line."""
    from lgp.logic.pddl_reader import load_task_and_domain
    from lgp.problem.consistency import check_names
    from lgp.problem.refinement_file import read_refinement
    from lgp.problem.scene_file import domain_folder, read_scene

    files = problem_files(path)
    scene, doc = read_scene(files["scene"])
    domain_dir = domain_folder(doc)
    files["domain"] = domain_dir / "domain.pddl"
    files["refinement"] = domain_dir / "refinement.yaml"
    task, vocabulary, schemas = load_task_and_domain(files["domain"], files["problem"])
    params = {s.name: tuple(v for v, _ in s.params) for s in schemas}
    arity = {p: len(types) for p, types in vocabulary.predicates.items()}
    refinement = read_refinement(files["refinement"], params, arity)
    check_names(task, scene, refinement, doc)
    name = files["problem"].parent.name if files["problem"].name == "problem.pddl" else files["problem"].stem
    lines = {r.name: doc.line("robots", r.name) for r in scene.robots}
    bodies = {b.name: doc.line("objects", b.name) for b in scene.objects}
    bodies |= {r.name: doc.line("robots", r.name, "start") for r in scene.robots}  # else the robot's line
    bodies |= {b.name: doc.line("obstacles", b.name) for b in scene.obstacles}
    problem = Problem(name, str(path), task, scene, refinement, params, {k: str(v) for k, v in files.items()},
                      lines, bodies)
    check_start_limits(problem.world, doc)  # the robots are built here: a bad URDF is bad input of load
    return problem


def check_start_limits(world: World, doc: YamlDoc) -> None:
    """Each robot's start lies within its joint limits (up to the joint tolerance), else an
    InputError at the scene's `start` (or the robot's entry, for the SRDF's default pose)."""
    tol = Tolerances().joint
    for robot in world.robots.values():
        names = robot.joint_names()
        for i in np.flatnonzero((robot.q_start < robot.lower - tol) | (robot.q_start > robot.upper + tol)):
            value, lo, hi = robot.q_start[i], robot.lower[i], robot.upper[i]
            given = doc.data["robots"][robot.name].get("start")
            keys = ("robots", robot.name, "start") if given is not None else ("robots", robot.name)
            where = "" if given is not None else "the SRDF's default start: "
            raise doc.error(f"{where}{names[i]} = {value:g} is outside its limits [{lo:.2f}, {hi:.2f}]",
                            *keys)
