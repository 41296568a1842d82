"""Helpers of the manipulation tests (imported by the test modules and conftest.py)."""

from __future__ import annotations

import subprocess
from pathlib import Path
from typing import Any

import cli_in_process
import numpy as np

REPO = Path(__file__).resolve().parents[2]
MODELS = REPO / "models"
PROBLEMS = ("panda_pick_place", "panda_tower3", "panda_wall", "ur5_pick_place")


def lgp_cli(*args: str | Path, cwd: Path) -> subprocess.CompletedProcess[str]:
    """`lgp ARGS...` in this process, in the folder `cwd` (tests/cli_in_process.py)."""
    return cli_in_process.lgp_cli(*args, cwd=cwd)


def replace_once(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert text.count(old) == 1, f"{old!r} occurs {text.count(old)} times in {path}"
    path.write_text(text.replace(old, new))


def assert_input_error(proc: subprocess.CompletedProcess[str], *words: str) -> str:
    """Exit 2, no traceback, stderr one line `lgp: error: ...` containing every word."""
    err = proc.stderr.strip()
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    assert "Traceback" not in proc.stderr, proc.stderr
    assert len(err.splitlines()) == 1, err
    assert err.startswith("lgp: error: "), err
    for w in words:
        assert w in err, (w, err)
    return err


def gripper_pose(robot: Any, q: np.ndarray) -> np.ndarray:
    """World pose (4x4) of the robot's gripper frame at q, by Pinocchio's own forward kinematics."""
    import pinocchio as pin

    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, np.asarray(q, dtype=float))
    return np.array(data.oMf[robot.gripper_frame].homogeneous)
