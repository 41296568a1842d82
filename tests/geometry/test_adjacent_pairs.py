"""Self-collision pairs of geometries on one joint, or on a joint and its parent, are removed
(they touch by construction), all of them: removing pairs while walking Pinocchio's vector of
pairs used to skip the pair after each one removed."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lgp.geometry.robot import load_robot
from lgp.geometry.scene import RobotSpec

GANTRY = Path(__file__).resolve().parents[2] / "models" / "robots" / "gantry_xz" / "gantry_xz.urdf"


def test_no_adjacent_pair_survives_without_an_srdf() -> None:
    spec = RobotSpec("g", "gantry", str(GANTRY), None, np.eye(4), None, "tcp")
    robot = load_robot(spec)
    objs, parents = robot.geometry.geometryObjects, robot.model.parents
    pairs = [(objs[cp.first].parentJoint, objs[cp.second].parentJoint)
             for cp in robot.geometry.collisionPairs]
    assert pairs  # the beam against the fingers, the two fingers against each other, ...
    assert all(a != b and parents[a] != b and parents[b] != a for a, b in pairs)
