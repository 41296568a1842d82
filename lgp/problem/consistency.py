"""Cross-checks between the PDDL task, the scene and the refinement declaration."""

from __future__ import annotations

from collections.abc import Iterable

from lgp.geometry.scene import Scene
from lgp.logic.strips import Atom, Task
from lgp.modes.declaration import Refinement
from lgp.modes.modes import fluent_roles
from lgp.problem.values import listing
from lgp.problem.yaml_file import YamlDoc

SECTIONS = {"robot": "robots", "object": "objects", "support": "supports, objects or obstacles"}


def _kinds(scene: Scene) -> dict[str, set[str]]:
    objects = {b.name for b in scene.objects}
    return {
        "robot": {r.name for r in scene.robots},
        "object": objects,
        "support": {s.name for s in scene.supports} | objects | {b.name for b in scene.obstacles},
    }


def check_names(task: Task, scene: Scene, refinement: Refinement, doc: YamlDoc) -> None:
    """Every PDDL object a geometric fluent or a mode switch refers to exists in the scene,
    in the right section; supports' bodies exist."""
    kinds = _kinds(scene)
    for s in scene.supports:
        if s.body is not None and s.body not in kinds["object"] | {b.name for b in scene.obstacles}:
            raise doc.error(f"body {s.body!r} is no obstacle or object of the scene",
                            "supports", s.name, "body")
    for atom in sorted(task.init | task.goal.atoms()):
        decl = refinement.fluents.get(atom.predicate)
        if decl is None:
            continue
        for role, name in zip(decl.roles, atom.args):
            if role != "configuration" and name not in kinds[role]:
                raise doc.error(f"PDDL object {name!r} (in {atom}) has no entry in the scene's "
                                f"{SECTIONS[role]}")
    if len(scene.robots) > 1 and any(d.robot is None for d in refinement.switches.values()):
        raise doc.error("several robots: every action of refinement.yaml must name its 'robot' parameter",
                        "robots")
    check_configurations(task, scene, refinement, doc)


def _mentioned(task: Task) -> Iterable[Atom]:
    """Every atom of the task: its initial state, goal and ground actions."""
    yield from task.init | task.goal.atoms()
    for a in task.actions:
        yield from a.pre | a.pre_neg | a.add | a.delete
        for d in a.alternatives:
            yield from d.pos | d.neg


def check_configurations(task: Task, scene: Scene, refinement: Refinement, doc: YamlDoc) -> None:
    """Every PDDL object an `at(r, c)` fluent names as a configuration (in the initial state,
    the goal or any ground action) is one of robot r's configurations in the scene."""
    if not any(d.meaning == "at" for d in refinement.fluents.values()):
        return
    default = scene.robots[0].name
    for atom in sorted(set(_mentioned(task))):
        role = fluent_roles(refinement, atom)
        if role.get("meaning") != "at":
            continue
        robot, conf = role.get("robot", default), role["configuration"]
        known = scene.configurations.get(robot, {})
        if conf not in known:
            where = f"its configurations: {listing(sorted(known))}" if known else "it has none"
            raise doc.error(f"PDDL object {conf!r} (in {atom}) is no configuration of {robot} in the "
                            f"scene's configurations ({where})", *(["configurations"] if known else []))
