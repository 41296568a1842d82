"""Small result dicts, as the solver writes them, for the viewer tests."""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
POINT_XY_URDF = REPO / "models" / "robots" / "point_xy" / "point_xy.urdf"

#: the SRDF "default" pose of the Panda (7 arm joints, 2 fingers)
PANDA_DEFAULT = [0, -0.785398, 0, -2.35619, 0, 1.5707, 0.785398, 0.001, 0]
PANDA_JOINTS = [f"panda_joint{i}" for i in range(1, 8)] + ["panda_finger_joint1", "panda_finger_joint2"]


def pytest_configure(config: pytest.Config) -> None:
    # meshcat 0.3.2 imports pyzmq's deprecated zmq.eventloop.ioloop when it is imported
    config.addinivalue_line("filterwarnings", "ignore:zmq.eventloop.ioloop is deprecated:DeprecationWarning")


def pose(x: float, y: float, z: float) -> list[float]:
    """``[x, y, z, qx, qy, qz, qw]`` with the identity rotation."""
    return [x, y, z, 0.0, 0.0, 0.0, 1.0]


@pytest.fixture
def point_result() -> dict[str, Any]:
    """The point robot carries a box from (0.2, 0.3) to (0.8, 0.5) past a cylinder post, 3 s, 31 points."""
    s = np.linspace(0.0, 1.0, 31)
    q = np.stack([0.2 + 0.6 * s, 0.3 + 0.2 * s], axis=1)
    return {
        "problem": "point_push", "status": "solved", "joint_names": ["x", "y"],
        "robots": {"point": {"model": str(POINT_XY_URDF), "base": pose(0, 0, 0.02), "gripper": "gripper",
                             "joints": ["x", "y"]}},
        "trajectory": {"t": (3.0 * s).tolist(), "q": q.tolist(), "keyframes": [0, 15, 30]},
        "objects": {
            "box": {"shape": "box", "size": [0.04, 0.04, 0.04], "movable": True,
                    "frames": [pose(x, y, 0.02) for x, y in q]},
            "post": {"shape": "cylinder", "size": [0.05, 0.3], "movable": False,
                     "frames": [pose(0.5, 0.6, 0.15)] * len(s)},
        },
    }


@pytest.fixture
def panda_result() -> dict[str, Any]:
    """The Panda from its default pose to a slightly moved one (2 points, 2 s); a table and a cube."""
    q1 = (np.array(PANDA_DEFAULT) + [0.3, 0.2, 0.0, 0.2, 0.0, 0.0, 0.0, 0.02, 0.02]).tolist()
    return {
        "problem": "panda_reach", "status": "solved", "joint_names": PANDA_JOINTS,
        "robots": {"panda": {"model": "panda", "base": pose(0, 0, 0), "gripper": "panda_hand_tcp",
                             "joints": PANDA_JOINTS}},
        "trajectory": {"t": [0.0, 2.0], "q": [PANDA_DEFAULT, q1], "keyframes": [0, 1]},
        "objects": {
            "table": {"shape": "box", "size": [0.8, 0.8, 0.04], "movable": False,
                      "frames": [pose(0.5, 0, -0.02)] * 2},
            "cube": {"shape": "box", "size": [0.05, 0.05, 0.05], "movable": True,
                     "frames": [pose(0.5, 0, 0.025), pose(0.5, 0.1, 0.025)]},
        },
    }


def _meshcat_servers() -> list[Any]:
    """The meshcat server processes this test process started that are still running."""
    psutil = pytest.importorskip("psutil")
    found = []
    for proc in psutil.Process(os.getpid()).children(recursive=True):
        try:
            alive = proc.status() != psutil.STATUS_ZOMBIE
            if alive and "meshcat.servers.zmqserver" in " ".join(proc.cmdline()):
                found.append(proc)
        except psutil.Error:  # it ended meanwhile
            pass
    return found


@pytest.fixture
def meshcat_servers() -> Callable[[], list[Any]]:
    """`meshcat_servers()` lists the meshcat servers this test process still runs."""
    return _meshcat_servers


@pytest.fixture(autouse=True)
def _no_meshcat_server_left() -> Iterator[None]:
    """Every viewer test must leave no meshcat server process behind."""
    yield
    left = _meshcat_servers()
    for proc in left:  # do not leak into the other tests either
        proc.kill()
    assert not left, f"meshcat servers left running: {[p.pid for p in left]}"


@pytest.fixture(scope="session")
def seed_lab() -> tuple[Any, Any]:
    """(Problem, Result) of the bundled seed lab, solved once (about 0.5 s)."""
    import lgp

    problem = lgp.load(REPO / "models" / "seed_lab")
    result = lgp.solve(problem)
    assert result.status == "solved", result.reason
    return problem, result
