"""Reading a result JSON back (lgp/io/result_json.py wrote it, or anyone else): its skeleton
and its trajectory, ready for the certificate (`lgp verify PROBLEM RESULT.json`).

Bad files are InputError naming the file and what is wrong; values are taken as they are
(NaN and all), for the certificate to judge."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from lgp.errors import InputError
from lgp.logic.skeletons import Skeleton
from lgp.logic.strips import states_along, validate_plan
from lgp.modes.trajectory import Trajectory
from lgp.problem import Problem


def read_result(path: str | Path) -> dict[str, Any]:
    """The JSON object in `path`."""
    p = Path(path)
    try:
        data = json.loads(p.read_text())
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(p, f"cannot read: {e}") from None
    except json.JSONDecodeError as e:
        raise InputError(p, f"not JSON: {e.msg}", e.lineno) from None
    if not isinstance(data, dict):
        raise InputError(p, "expected a JSON object (a result of lgp solve --json)")
    return data


def result_skeleton(problem: Problem, data: dict[str, Any], path: str) -> Skeleton:
    """The skeleton of a result, checked against the problem's task."""
    steps = data.get("skeleton")
    if not isinstance(steps, list) or not all(isinstance(s, list) and s for s in steps):
        raise InputError(path, "'skeleton' must be a list of [action, arg, ...] "
                               "(a result without a solution?)")
    try:
        actions = [problem.task.action([str(x) for x in s]) for s in steps]
    except KeyError as e:
        raise InputError(path, f"skeleton: {e.args[0]}") from None
    check = validate_plan(problem.task, actions)
    if not check.valid:
        raise InputError(path, f"skeleton: {check.reason}")
    return Skeleton(tuple(actions), states_along(problem.task.init, actions))


def result_trajectory(problem: Problem, skeleton: Skeleton, data: dict[str, Any], path: str) -> Trajectory:
    """Joint values, times, keyframes and object frames of a result, with the skeleton's modes."""
    traj = data.get("trajectory")
    if not isinstance(traj, dict) or not {"t", "q", "keyframes"} <= set(traj):
        raise InputError(path, "'trajectory' must hold 't', 'q' and 'keyframes'")
    try:
        t, q = np.asarray(traj["t"], dtype=float), np.asarray(traj["q"], dtype=float)
        keyframes = [int(k) for k in traj["keyframes"]]
        frames = {b: _frames(data, b) for b in (o.name for o in problem.scene.objects)}
    except (TypeError, ValueError) as e:
        raise InputError(path, f"trajectory: not numbers of the right shape ({e})") from None
    _, modes = problem.modes(skeleton)
    return Trajectory(t, np.atleast_2d(q), frames, keyframes, modes)


def _frames(data: dict[str, Any], obj: str) -> np.ndarray:
    entry = (data.get("objects") or {}).get(obj)
    if not isinstance(entry, dict) or "frames" not in entry:
        raise ValueError(f"no frames for object {obj}")
    v = np.asarray(entry["frames"], dtype=float).reshape(-1, 7)
    return np.array([xyzquat_matrix(row) for row in v])


def xyzquat_matrix(v: np.ndarray) -> np.ndarray:
    """[x, y, z, qx, qy, qz, qw] -> 4x4 (the quaternion normalised; NaN stays NaN)."""
    x, y, z, w = v[3:] / np.linalg.norm(v[3:])
    h = np.eye(4)
    h[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    h[:3, 3] = v[:3]
    return h
