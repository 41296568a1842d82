"""A continuous joint is a (cos θ, sin θ) pair of q: the programs keep cos² + sin² = 1 at every
point (without these rows the Kinova's pairs left the unit circle and the certificate refused the
frames: "b1's frame is no rotation")."""

from __future__ import annotations

import numpy as np

from lgp.geometry.robot import load_robot
from lgp.geometry.scene import RobotSpec
from lgp.geometry.world import World


def _world(model: str, gripper: str) -> World:
    robot = load_robot(RobotSpec("arm", model, None, None, np.eye(4), None, gripper))
    return World(scene=None, robots={"arm": robot}, q_slices={"arm": slice(0, robot.nq)})  # type: ignore[arg-type]


def test_the_kinovas_three_continuous_joints_are_pairs_of_q_and_the_pandas_none() -> None:
    kinova = _world("kinova", "j2s6s200_end_effector")
    pairs = kinova.circle_pairs()
    assert len(pairs) == 3 and all(s == c + 1 for c, s in pairs)
    names = kinova.robots["arm"].joint_names()
    assert all(names[c].endswith("[0]") and names[s].endswith("[1]") for c, s in pairs)
    assert _world("panda", "panda_hand_tcp").circle_pairs() == []
