"""The result JSON of DESIGN.md: enough to re-check a solution without lgp."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from lgp.geometry.pose import matrix_to_se3, se3_to_xyzquat
from lgp.problem import Problem
from lgp.solver import Result, Solution


def _xyzquat(h: np.ndarray) -> list[float]:
    return [round(float(v), 9) for v in se3_to_xyzquat(matrix_to_se3(h))]


def _skeleton(sol: Solution) -> list[list[str]]:
    return [list(a.signature) for a in sol.skeleton.actions]


def _robots(problem: Problem) -> dict[str, Any]:
    return {r.name: {"model": r.urdf or r.model, "base": _xyzquat(r.base), "gripper": r.gripper,
                     "joints": problem.world.robots[r.name].joint_names()} for r in problem.scene.robots}


def _objects(problem: Problem, sol: Solution) -> dict[str, Any]:
    traj = sol.trajectory
    assert traj is not None
    out: dict[str, Any] = {}
    for b in problem.scene.obstacles + problem.scene.objects:
        frames = traj.frames.get(b.name)
        poses = [_xyzquat(h) for h in frames] if frames is not None else [_xyzquat(b.pose)] * len(traj.t)
        out[b.name] = {"shape": b.shape, "size": list(b.size), "movable": frames is not None, "frames": poses}
    return out


def _candidate(sol: Solution) -> dict[str, Any]:
    return {"skeleton": _skeleton(sol), "status": sol.status, "cost": _num(sol.cost), "reason": sol.reason,
            "failed_action": sol.failed_action}


def _num(x: float) -> float | None:
    return None if not np.isfinite(x) else float(x)


def result_dict(problem: Problem, result: Result) -> dict[str, Any]:
    """One JSON object for one solved (or failed) problem."""
    out: dict[str, Any] = {"problem": problem.name, "path": problem.path, "status": result.status,
                           "reason": result.reason, "times": result.times,
                           "candidates": [_candidate(c) for c in result.candidates], "search": result.search}
    best = result.best
    if best is None or best.trajectory is None:
        return out | {"skeleton": None, "cost": None, "certified": False}
    traj = best.trajectory
    out["times"] = result.times | best.times
    out |= {"skeleton": _skeleton(best), "cost": _num(best.cost), "certified": bool(best.certificate and best.certificate.ok),
            "certificate": [vars(c) for c in best.certificate.checks] if best.certificate else [],
            "stages": {k: {"status": v.status, "iterations": v.iterations, "cost": v.cost,
                           "violation": v.violation, "time_s": v.time_s} for k, v in best.stages.items()},
            "joint_names": problem.world.joint_names(), "robots": _robots(problem),
            "trajectory": {"t": traj.t.tolist(), "q": traj.q.round(9).tolist(), "keyframes": traj.keyframes},
            "objects": _objects(problem, best)}
    return out


def write_result(path: str | Path, data: dict[str, Any]) -> None:
    Path(path).write_text(json.dumps(data, indent=1) + "\n")
