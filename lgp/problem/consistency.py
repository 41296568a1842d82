"""Cross-checks between the PDDL task, the scene and the refinement declaration."""

from __future__ import annotations

from lgp.geometry.scene import Scene
from lgp.logic.strips import Task
from lgp.modes.declaration import Refinement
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
    for atom in sorted(task.init | task.goal.pos | task.goal.neg):
        decl = refinement.fluents.get(atom.predicate)
        if decl is None:
            continue
        for role, name in zip(decl.roles, atom.args):
            if name not in kinds[role]:
                raise doc.error(f"PDDL object {name!r} (in {atom}) has no entry in the scene's "
                                f"{SECTIONS[role]}")
    if len(scene.robots) > 1 and any(d.robot is None for d in refinement.switches.values()):
        raise doc.error("several robots: every action of refinement.yaml must name its 'robot' parameter",
                        "robots")
