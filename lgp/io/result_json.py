"""The result JSON of DESIGN.md: enough to re-check a solution without lgp.

Schema `lgp-result/2` adds what an outside check needs (see tests/outside/recheck.py): per
robot the files actually loaded, its tool frame, finger joints, hand links and block of q; per
movable object the path intervals where it is held and where it rests; the supports, the
tolerances and the solve options; the scene's named configurations (`configurations`) and, per
keyframe, the ones its state puts robots at (`trajectory.at`: `[[robot, configuration], ...]`,
met within `tolerances.configuration`, max-norm). The solution and each candidate say which
goal disjunct their skeleton meets (`goal_met`, PDDL text), and their `action_cost`
(:action-costs) beside the path's `cost` (and, with the options, `ranking_cost`). The grasps'
declared ranges (`grasps`: `{side: {height: [lo, hi]}, top: {depth: [lo, hi] | null}}`, as in
refinement.yaml) and, per hold of a side or top grasp, `frame_height` `[lo, hi]` [m]: where the
gripper frame's origin may lie above the object's centre along the object's z axis (what the
ranges mean for that object and robot, lgp.modes.declaration.GraspRanges). Lengths in
metres, poses `[x, y, z, qx, qy, qz, qw]`, path intervals `[from, to]` are inclusive path point
indices.
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from lgp.geometry.pose import matrix_to_se3, se3_to_xyzquat
from lgp.geometry.robot import resolve_model_files, robots_share_dir
from lgp.geometry.scene import RobotSpec
from lgp.logic.strips import Goal
from lgp.problem import Problem
from lgp.search.anytime import ranking_cost
from lgp.solver import Result, Solution

SCHEMA = "lgp-result/2"
#: contact tolerance [m] written when the problem declares no tolerances of its own
DEFAULT_CONTACT = 0.0005


def _xyzquat(h: np.ndarray) -> list[float]:
    """A 4x4 pose as `[x, y, z [m], qx, qy, qz, qw]`, rounded to 1e-9."""
    return [round(float(v), 9) for v in se3_to_xyzquat(matrix_to_se3(h))]


def _skeleton(sol: Solution) -> list[list[str]]:
    return [list(a.signature) for a in sol.skeleton.actions]


def _model_files(spec: RobotSpec) -> tuple[str, str | None]:
    """Absolute URDF and SRDF (None if there is none) paths of the robot as loaded."""
    urdf, srdf = (spec.urdf, spec.srdf) if spec.urdf else resolve_model_files(spec.model)
    urdf = str(Path(urdf).resolve())
    srdf = str(Path(srdf).resolve()) if srdf and Path(srdf).is_file() else None
    return urdf, srdf


def _tool(spec: RobotSpec) -> dict[str, Any] | None:
    """The tool frame the scene adds (named `spec.gripper`): parent frame and pose in it."""
    if spec.tool_parent is None or spec.tool is None:
        return None
    return {"parent": spec.tool_parent, "pose": _xyzquat(spec.tool)}


def _robot(problem: Problem, spec: RobotSpec) -> dict[str, Any]:
    """One robot's entry of "robots"."""
    robot = problem.world.robots[spec.name]
    names = robot.joint_names()
    q_slice = problem.world.q_slices[spec.name]
    urdf, srdf = _model_files(spec)
    hand = [robot.model.frames[robot.geometry.geometryObjects[i].parentFrame].name
            for i in robot.gripper_geoms]
    return {"model": spec.urdf or spec.model, "base": _xyzquat(spec.base), "gripper": spec.gripper,
            "joints": names, "urdf": urdf, "srdf": srdf,
            "package_dirs": [str(robots_share_dir()), str(Path(urdf).parent)],
            "tool": _tool(spec), "fingers": [names[i] for i in robot.finger_idx],
            "hand_links": list(dict.fromkeys(hand)), "q_slice": [q_slice.start, q_slice.stop]}


def _robots(problem: Problem) -> dict[str, Any]:
    return {spec.name: _robot(problem, spec) for spec in problem.scene.robots}


#: (from, to, "held" | "rests", holder robot or support, grasp kind)
Interval = tuple[int, int, str, "str | None", str]


def _mode_intervals(sol: Solution, obj: str) -> list[Interval]:
    """Per mode k: (from, to, "held"/"rests", holder robot or support, grasp kind), where mode
    k spans path points keyframes[k] .. keyframes[k+1] (the last mode up to the last point)."""
    traj = sol.trajectory
    assert traj is not None
    bounds = [int(k) for k in traj.keyframes] + [len(traj.t) - 1]
    out = []
    for k, mode in enumerate(traj.modes):
        lo, hi = bounds[k], bounds[k + 1]
        if mode.is_held(obj):
            out.append((lo, hi, "held", mode.holder(obj), mode.grasp(obj)))
        else:
            out.append((lo, hi, "rests", mode.support(obj), ""))
    return out


def _merged(intervals: list[Interval]) -> list[Interval]:
    """Consecutive intervals of the same kind, holder/support and grasp joined into one."""
    out: list[Interval] = []
    for iv in intervals:
        if out and out[-1][2:] == iv[2:] and out[-1][1] >= iv[0]:
            out[-1] = (out[-1][0], iv[1], *iv[2:])
        else:
            out.append(iv)
    return out


def _held_and_rests(sol: Solution, obj: str) -> dict[str, list[dict[str, Any]]]:
    """`held`: [{robot, from, to, grasp}], `rests`: [{support, from, to}] (inclusive path point
    indices; at a switch keyframe an object belongs to the interval before and the one after)."""
    merged = _merged(_mode_intervals(sol, obj))
    held = [{"robot": who, "from": lo, "to": hi, "grasp": grasp}
            for lo, hi, kind, who, grasp in merged if kind == "held"]
    rests = [{"support": who, "from": lo, "to": hi} for lo, hi, kind, who, _ in merged if kind == "rests"]
    return {"held": held, "rests": rests}


def _objects(problem: Problem, sol: Solution) -> dict[str, Any]:
    traj = sol.trajectory
    assert traj is not None
    out: dict[str, Any] = {}
    for b in problem.scene.obstacles + problem.scene.objects:
        frames = traj.frames.get(b.name)
        poses = [_xyzquat(h) for h in frames] if frames is not None else [_xyzquat(b.pose)] * len(traj.t)
        out[b.name] = {"shape": b.shape, "size": list(b.size), "movable": frames is not None, "frames": poses}
        if frames is not None:
            out[b.name] |= _held_and_rests(sol, b.name)
            for hold in out[b.name]["held"]:
                hold |= _frame_height(problem, b.name, hold)
    return out


def _frame_height(problem: Problem, obj: str, hold: dict[str, Any]) -> dict[str, Any]:
    """`{"frame_height": [lo, hi]}` [m] of a side or top grasp's hold ({} for a `point` grasp):
    the gripper frame's range of heights above the object's centre, along its z axis."""
    robot = problem.world.robots[hold["robot"]]
    span = problem.refinement.grasps.frame_heights(hold["grasp"], problem.scene.body(obj).half_height(),
                                                   robot.spec.grasp_depth, bool(robot.finger_idx),
                                                   robot.palm_reach)
    return {} if span is None else {"frame_height": [round(float(v), 9) for v in span]}


def _grasps(problem: Problem) -> dict[str, Any]:
    """The declared grasp ranges, keyed as refinement.yaml's `grasps`."""
    ranges = problem.refinement.grasps
    return {"side": {"height": list(ranges.side_height)},
            "top": {"depth": None if ranges.top_depth is None else list(ranges.top_depth)}}


def _supports(problem: Problem) -> dict[str, Any]:
    """Per support: the body it is part of (None: a region in the world), region
    `[xmin, ymin, xmax, ymax]` in that body's frame (None: the body's top face), height [m]."""
    return {s.name: {"body": s.body, "region": list(s.region) if s.region is not None else None,
                     "height": s.height} for s in problem.scene.supports}


def _configurations(problem: Problem) -> dict[str, dict[str, list[float]]]:
    """The scene's named configurations: {robot: {name: joint values [rad or m]}}, the robot's
    block of q (`q_slice`) in its joint order."""
    return {robot: {name: [float(v) for v in values] for name, values in entries.items()}
            for robot, entries in problem.scene.configurations.items()}


def _tolerances(problem: Problem) -> dict[str, Any]:
    """The problem's tolerances [m] (its `tolerances` dataclass where it has one)."""
    tol = getattr(problem, "tolerances", None)
    if dataclasses.is_dataclass(tol) and not isinstance(tol, type):
        values: dict[str, Any] = json_safe(dataclasses.asdict(tol))
        return values
    return {"contact": DEFAULT_CONTACT, "margin": problem.scene.options.margin}


def json_safe(x: Any) -> Any:
    """`x` with tuples as lists, non-finite floats as None and unknown objects as strings."""
    if isinstance(x, dict):
        return {str(k): json_safe(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [json_safe(v) for v in x]
    if isinstance(x, (bool, int, str)) or x is None:
        return x
    if isinstance(x, (float, np.floating)):
        return float(x) if math.isfinite(x) else None
    if isinstance(x, np.integer):
        return int(x)
    return str(x)


def _options(options: Any) -> dict[str, Any]:
    """"seed" and "options" of a `SolveOptions` (a possibly nested dataclass)."""
    return {"seed": getattr(options, "seed", None), "options": json_safe(dataclasses.asdict(options))}


def _candidate(sol: Solution, goal: Goal) -> dict[str, Any]:
    return {"skeleton": _skeleton(sol), "status": sol.status, "cost": _num(sol.cost), "reason": sol.reason,
            "failed_action": sol.failed_action} | _goal_and_costs(sol, goal)


def _goal_and_costs(sol: Solution, goal: Goal, options: Any = None) -> dict[str, Any]:
    """"goal_met": the goal disjunct the skeleton meets in s_T as PDDL ('(on b red)'; the first
    that holds), "action_cost": Σ of its action costs (:action-costs) and, with `options`,
    "ranking_cost": what certified skeletons were ranked by (path cost + action_cost_weight × it)."""
    met = sol.skeleton.goal_met(goal)
    out: dict[str, Any] = {"goal_met": met.pddl() if met is not None else None,
                           "action_cost": sol.action_cost}
    weight = getattr(options, "action_cost_weight", None)
    if weight is not None:
        out["ranking_cost"] = _num(ranking_cost(sol, weight))
    return out


def _num(x: float) -> float | None:
    return None if not np.isfinite(x) else float(x)


def _solution(problem: Problem, result: Result, best: Solution, options: Any = None) -> dict[str, Any]:
    """The keys of a result with a trajectory."""
    traj = best.trajectory
    assert traj is not None
    return {"times": result.times | best.times,
            "skeleton": _skeleton(best), "cost": _num(best.cost),
            **_goal_and_costs(best, problem.task.goal, options),
            "certified": bool(best.certificate and best.certificate.ok),
            "certificate": [vars(c) for c in best.certificate.checks] if best.certificate else [],
            "stages": {k: {"status": v.status, "iterations": v.iterations, "cost": v.cost,
                           "violation": v.violation, "time_s": v.time_s} for k, v in best.stages.items()},
            "joint_names": problem.world.joint_names(), "robots": _robots(problem),
            "trajectory": {"t": traj.t.tolist(), "q": traj.q.round(9).tolist(), "keyframes": traj.keyframes,
                           "at": [[list(pin) for pin in mode.at] for mode in traj.modes]},
            "objects": _objects(problem, best)}


def result_dict(problem: Problem, result: Result, options: Any = None) -> dict[str, Any]:
    """One JSON object for one solved (or failed) problem; `options` (an
    `lgp.SolveOptions`) adds "seed" and "options" when given."""
    out: dict[str, Any] = {"schema": SCHEMA, "problem": problem.name, "path": problem.path,
                           "status": result.status, "reason": result.reason, "times": result.times,
                           "candidates": [_candidate(c, problem.task.goal) for c in result.candidates],
                           "search": result.search,
                           "supports": _supports(problem), "tolerances": _tolerances(problem),
                           "configurations": _configurations(problem), "grasps": _grasps(problem)}
    if options is not None:
        out |= _options(options)
    best = result.best
    if best is None or best.trajectory is None:
        return out | {"skeleton": None, "cost": None, "certified": False}
    return out | _solution(problem, result, best, options)


def write_result(path: str | Path, data: dict[str, Any]) -> None:
    Path(path).write_text(json.dumps(data, indent=1) + "\n")
