"""A TAMP instance (Π_sym, M_geom, R) of the seed, loaded from a problem folder.

A problem folder holds `problem.pddl` and `scene.yaml`; the domain (`domain.pddl` and
`refinement.yaml`) sits in the same folder or in the folder named by the scene's `domain` key.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

from lgp.errors import InputError
from lgp.geometry.scene import Scene
from lgp.geometry.world import World
from lgp.logic.strips import Task
from lgp.modes.declaration import Refinement
from lgp.modes.modes import Mode, Switch, ground_switch, initial_mode, mode_sequence
from lgp.modes.tolerances import Tolerances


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
            raise InputError(self.files.get("scene", self.path), str(e), self.robot_lines.get(e.robot or "")) from None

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
    """The four files of a problem given as its folder or its problem.pddl."""
    p = Path(path)
    if not p.exists():
        raise InputError(p, "no such file or folder")
    folder = p if p.is_dir() else p.parent
    files = {"problem": p if p.is_file() else folder / "problem.pddl", "scene": folder / "scene.yaml"}
    for file in files.values():
        if not file.is_file():
            raise InputError(file, "file not found (a problem folder needs problem.pddl and scene.yaml)")
    return files


def load(path: str | Path) -> Problem:
    """Read and cross-check a problem; bad input raises InputError naming file and line."""
    from lgp.logic.pddl_reader import load_task_and_domain
    from lgp.problem.consistency import check_names
    from lgp.problem.refinement_file import read_refinement
    from lgp.problem.scene_file import read_scene

    files = problem_files(path)
    scene, doc = read_scene(files["scene"])
    domain_dir = files["scene"].parent / str(doc.data.get("domain", "."))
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
    return Problem(name, str(path), task, scene, refinement, params, {k: str(v) for k, v in files.items()}, lines,
                   bodies)
