"""A TAMP instance (Π_sym, M_geom, R) of the seed, loaded from a problem folder.

A problem folder holds `problem.pddl` and `scene.yaml`; the domain (`domain.pddl` and
`refinement.yaml`) sits in the same folder or in the folder named by the scene's `domain` key.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path

import numpy as np

from lgp.errors import InputError
from lgp.geometry.scene import Scene
from lgp.geometry.world import World
from lgp.logic.strips import Task
from lgp.modes.declaration import Refinement
from lgp.modes.modes import Mode, Switch, ground_switch, initial_mode, keyframe_configurations, mode_sequence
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
        return Tolerances(margin=self.scene.options.margin, stack=self.refinement.stack_tolerance,
                          configuration=self.refinement.configuration_tolerance)

    def parked(self, names: frozenset[str] | set[str]) -> Problem:
        """This problem with the objects `names` put out of everyone's reach (PARKED m away, apart
        from each other), robots and shapes shared: what a conflict is checked in when it must
        hold wherever those objects were put (lgp.search.bounds)."""
        slot = {name: i for i, name in enumerate(sorted(names))}
        objects = tuple(replace(b, pose=_parked_pose(slot[b.name])) if b.name in slot else b
                        for b in self.scene.objects)
        scene = replace(self.scene, objects=objects)
        problem = replace(self, scene=scene)
        world = self.world
        problem.__dict__["world"] = World(scene, world.robots, dict(world.shapes), dict(world.q_slices))
        return problem

    def goal_reachable(self) -> bool:
        from lgp.logic.skeletons import goal_reachable

        return goal_reachable(self.task)

    def modes(self, skeleton) -> tuple[list[Switch | None], list[Mode]]:  # type: ignore[no-untyped-def]
        """The ground switches of a skeleton's actions and the modes m_0 .. m_T."""
        robot = self.scene.robots[0].name
        switches = [ground_switch(self.refinement, a, self.params[a.name], robot) for a in skeleton.actions]
        m0 = initial_mode(self.refinement, self.task.init, [b.name for b in self.scene.objects])
        at = keyframe_configurations(self.refinement, skeleton.states, robot)  # s_k's at(r, c) fluents
        return switches, mode_sequence(m0, switches, at)


PARKED = 100.0  # [m] where Problem.parked puts objects (and as far from each other)


def _parked_pose(i: int) -> np.ndarray:
    pose = np.eye(4)
    pose[:3, 3] = (PARKED * (1 + i), PARKED, PARKED)
    return pose


def resolve_problem(path: str | Path) -> tuple[Path, bool]:
    """The problem `path` names, and whether it is bundled: the file or folder itself when it
    exists, else, for a bare name (`panda_tower3`), the bundled problem of that name."""
    from lgp import bundled

    p = Path(path)
    if p.exists():
        return p, False
    folder = bundled.problem_folder(str(path))
    if folder is not None:
        return folder, True
    hint = f" (bundled problems: {', '.join(bundled.problem_names())})" if bundled.is_name(str(path)) else ""
    raise InputError(p, f"no such file or folder{hint}")


def problem_files(path: str | Path) -> dict[str, Path]:
    """The problem and scene files of a problem given as its folder, its problem .pddl file or
    the name of a bundled problem."""
    p, _ = resolve_problem(path)
    if not p.is_dir() and (not p.is_file() or p.suffix.lower() != ".pddl"):
        raise InputError(p, "not a problem: give a problem folder (with problem.pddl and scene.yaml) "
                            "or its problem .pddl file")
    folder = p if p.is_dir() else p.parent
    files = {"problem": p if p.is_file() else folder / "problem.pddl", "scene": folder / "scene.yaml"}
    for file in files.values():
        if not file.exists():
            raise InputError(file, "file not found (a problem folder needs problem.pddl and scene.yaml)")
    return files


def domain_folder(doc: YamlDoc) -> Path:
    """The folder of the domain (domain.pddl, refinement.yaml) the scene's `domain` key names:
    a path relative to the scene (default `.`, the scene's folder); or a bare name (`blocks`),
    looked up, when no such folder is beside the scene, in a `domains/` folder beside the
    problem's (the layout of models/), then among the bundled domains, so that a problem folder
    copied anywhere keeps its domain."""
    from lgp import bundled
    from lgp.problem.values import name

    value = name(doc, doc.data.get("domain", "."), "the domain's folder or a bundled domain's name", "domain")
    here = Path(doc.path).parent
    candidates = [here / value]
    if bundled.is_name(value):
        candidates.append(here.parent / "domains" / value)
        candidates += [f for f in [bundled.domain_folder(value)] if f is not None]
    for folder in candidates:
        if folder.is_dir():
            return folder
    raise doc.error(_missing_domain(value, candidates[0], bundled.domain_names()), "domain")


def _missing_domain(value: str, folder: Path, names: list[str]) -> str:
    """Why the domain `value` (looked for first as `folder`) was not found, with the bundled
    domains' names, and the one it meant when a path ends in one (`../domains/blocks`); the
    error's key prefix says `domain: `."""
    listed = f"bundled domains: {', '.join(names)}"
    meant = Path(value).name
    if meant in names and meant != value:
        return f"{value} not found; {listed}; write `domain: {meant}`"
    return (f"{value} not found (no folder {folder}); {listed}: name one, or give the folder of "
            "domain.pddl and refinement.yaml relative to the scene")


def load(path: str | Path) -> Problem:
    """Read and cross-check a problem; bad input raises InputError naming file and line."""
    from lgp.logic.pddl_reader import load_task_and_domain
    from lgp.problem.consistency import check_names
    from lgp.problem.refinement_file import read_refinement
    from lgp.problem.scene_file import check_configuration_limits, read_scene

    given, is_bundled = resolve_problem(path)
    files = problem_files(given)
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
    shown = f"bundled: {given}" if is_bundled else str(path)
    problem = Problem(name, shown, task, scene, refinement, params, {k: str(v) for k, v in files.items()},
                      lines, bodies)
    check_start_limits(problem.world, doc)  # the robots are built here: a bad URDF is bad input of load
    check_configuration_limits(problem.world, doc)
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
