"""Skeleton files (`skeletons/*.yaml`): a grounded action sequence that can be solved directly.

    problem: panda_tower3          # informative
    skeleton:
      - [pick, panda, b1, table]
      - [place, panda, b1, table]
"""

from __future__ import annotations

from pathlib import Path

import yaml

from lgp.input_files import MAX_SKELETON_ACTIONS
from lgp.logic.skeletons import Skeleton
from lgp.logic.strips import Action, states_along, validate_plan
from lgp.problem.problem import Problem
from lgp.problem.values import known_keys, listing, name
from lgp.problem.yaml_file import YamlDoc, shown

TOP_KEYS = ("problem", "skeleton")


def read_skeleton(path: str | Path, problem: Problem) -> Skeleton:
    """The skeleton in `path`, checked against the problem's domain, objects, preconditions and goal."""
    doc = YamlDoc(path)
    known_keys(doc, doc.data, TOP_KEYS)
    if "problem" in doc.data:
        name(doc, doc.data["problem"], "the problem's name", "problem")
    steps = doc.data.get("skeleton")
    if not isinstance(steps, list) or not steps:
        raise doc.error("expected a non-empty list of actions like [pick, r, box, table]", "skeleton")
    if len(steps) > MAX_SKELETON_ACTIONS:
        raise doc.error(f"{len(steps)} actions; lgp takes at most {MAX_SKELETON_ACTIONS}", "skeleton")
    actions = [_action(doc, problem, i, step) for i, step in enumerate(steps)]
    check = validate_plan(problem.task, actions)
    if not check.valid:
        inside = check.step is not None and check.step < len(actions)
        at = ("skeleton", check.step) if inside else ("skeleton",)
        raise doc.error(check.reason, *at)
    return Skeleton(tuple(actions), states_along(problem.task.init, actions))


def _action(doc: YamlDoc, problem: Problem, i: int, step: object) -> Action:
    if not isinstance(step, list) or not step or not all(isinstance(s, str) for s in step):
        raise doc.error(f"expected [action, arg, ...] of names, got {shown(step)}", "skeleton", i)
    action, *args = step
    if action not in problem.params:
        raise doc.error(f"the domain has no action {shown(action)} "
                        f"(actions: {listing(sorted(problem.params))})", "skeleton", i)
    known = dict(problem.task.objects)
    for a in args:
        if a not in known:
            raise doc.error(f"{shown(a)} is no object of the problem (objects: {listing(sorted(known))})",
                            "skeleton", i)
    if len(args) != len(problem.params[action]):
        raise doc.error(f"{action} takes {len(problem.params[action])} arguments, got {len(args)}",
                        "skeleton", i)
    try:
        return problem.task.action([action, *args])
    except KeyError as e:
        raise doc.error(f"{action}({','.join(args)}) is no ground action of the task: {e.args[0]}",
                        "skeleton", i) from None


def write_skeleton(path: str | Path, skeleton: Skeleton, problem: str) -> None:
    data = {"problem": problem, "skeleton": [list(a.signature) for a in skeleton.actions]}
    Path(path).write_text(yaml.safe_dump(data, default_flow_style=None, sort_keys=False))
