"""Keyframe starts in another branch of the arm (issue 9's IK-sampled starts, elbow up or
down): the gripper where the failed keyframe program put it, the arm's joints from Pinocchio's
IK (lgp.geometry.inverse_kinematics) started at random configurations in the joint box, kept
where they land far from the configuration that failed.

A keyframe program whose arm collides at a keyframe (a link other than the hand) has met the
grasp in one branch of the arm's inverse kinematics; IPOPT does not cross the singularity
between branches to get the elbow out of the way. A robot with fewer than six degrees of
freedom is placed by the gripper's position alone (it cannot hold the orientation in another
branch: a planar arm's tool turns with its elbow).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from lgp.geometry.inverse_kinematics import gripper_pose, solve_ik
from lgp.geometry.world import World

#: IK starts per branch search: uniform draws in the joint box, each followed by its mirror
#: image through the box's centre (antithetic: an elbow joint's sign, which tells the branch,
#: is drawn both ways)
BRANCH_SAMPLES = 8
#: of the configurations they reach, at most this many are starts
MAX_BRANCHES = 2
#: joint distance [rad or m, largest coordinate] beyond which a reached configuration counts as
#: another branch than the failed one and than those already kept
OTHER_BRANCH = 0.5
#: random starts stay this fraction of each joint's range away from its limits
SHRINK = 0.1


def joint_box(lower: np.ndarray, upper: np.ndarray, centre: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(middle, half width) of the box random starts are drawn in: the joint limits shrunk by
    SHRINK of their range, an infinite limit replaced by `centre` ± π."""
    lo = np.where(np.isfinite(lower), lower, centre - np.pi)
    hi = np.where(np.isfinite(upper), upper, centre + np.pi)
    return (lo + hi) / 2, (hi - lo) / 2 * (1 - SHRINK)


def branch_starts(world: World, robot: str, q: np.ndarray, keyframe: int,
                  rng: np.random.Generator) -> list[np.ndarray]:
    """Keyframe starts (T+1, nq): q (T+1, nq) with `robot`'s joints at `keyframe` in another
    branch that puts its gripper where q does, at most MAX_BRANCHES, deterministic given rng."""
    rob, block = world.robots[robot], world.q_slices[robot]
    here = q[keyframe, block]
    target = gripper_pose(rob, here)
    mid, half = joint_box(rob.lower, rob.upper, np.zeros_like(here))
    kept: list[np.ndarray] = []
    draws = rng.uniform(mid - half, mid + half, size=((BRANCH_SAMPLES + 1) // 2, len(mid)))
    for sample in np.concatenate([draws, 2 * mid - draws], axis=1).reshape(-1, len(mid))[:BRANCH_SAMPLES]:
        sample = pin.normalize(rob.model, sample)  # continuous joints: on the unit circle
        ik = solve_ik(rob, sample, target, position_only=rob.model.nv < 6)
        if ik.reached and all(np.abs(ik.q - other).max() > OTHER_BRANCH for other in [here, *kept]):
            kept.append(ik.q)
        if len(kept) == MAX_BRANCHES:
            break
    out = []
    for joints in kept:
        start = np.array(q, dtype=float)
        start[keyframe, block] = joints
        out.append(start)
    return out
