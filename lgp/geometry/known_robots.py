"""The example-robot-data arms lgp knows by name: files, gripper frame, fingers, tool and start.

lgp's grasp model reads a gripper frame whose z axis is the approach direction (it points from
the hand into the object) and whose y axis is the closing axis of two prismatic fingers that
open symmetrically (the opening is the sum of the finger joints, 0 = closed), as the Panda's
`panda_hand_tcp` with `panda_finger_joint1/2`. An arm whose own frames follow another
convention gets a tool frame `tcp` at a fixed pose in one of its frames (`tool`), never an
edited URDF. An arm without such fingers (a bare flange, fixed or revolute jaws) grasps as a
suction tool: the tool frame's origin on the grasped face (`grasp_depth` 0), z into it.
"""

from __future__ import annotations

from typing import NamedTuple

#: quaternions [qx, qy, qz, qw] of the tool frames below (columns: x_g, y_g, z_g in the parent)
_Z_ALONG_X = (0.5, 0.5, 0.5, 0.5)  # z_g = x, y_g = z (the Z1's jaw closes about its y)
_FLIP_X = (1.0, 0.0, 0.0, 0.0)  # z_g = -z, y_g = -y (a hand pointing down its parent's -z)
_TURN_Z = (0.0, 0.0, -0.7071068, 0.7071068)  # y_g = x (fixed jaws closing along x)
_QUARTER_Z = (0.0, 0.0, 0.7071068, 0.7071068)  # y_g = -x
_X_TO_Z = (0.0, 0.7071068, 0.0, 0.7071068)  # z_g = x, y_g = y (Kinova's end-effector frame)
_MINUS_Y_TO_Z = (0.5, 0.5, -0.5, 0.5)  # z_g = -y, y_g = x (SO-100's gripper link)

#: a UR arm's start: elbow up, the flange pointing down
_UR_START = {"shoulder_pan_joint": 0.0, "shoulder_lift_joint": -1.5708, "elbow_joint": 1.5708,
             "wrist_1_joint": -1.5708, "wrist_2_joint": -1.5708, "wrist_3_joint": 0.0}
#: the Kinova's hand down over x = 0.45 m (its SRDF's arm_up has joint 3 outside the URDF's limits)
_KINOVA_START = {"j2s6s200_joint_1": 1.549, "j2s6s200_joint_2": 2.7632, "j2s6s200_joint_3": 4.6199,
                 "j2s6s200_joint_4": 0.0, "j2s6s200_joint_5": 1.8568}
#: Baxter's left hand down at (0.7, 0.3, 0) m, both grippers open (its SRDF's `neutral` names
#: its joints `baxter/...`, which match none; at zero the right fingers overlap)
_BAXTER_START = {"left_s0": -0.897, "left_s1": -0.8641, "left_e0": 0.2591, "left_e1": 1.5632,
                 "left_w0": -0.214, "left_w1": 0.8997, "left_w2": -1.149,
                 "l_gripper_l_finger_joint": 0.02, "l_gripper_r_finger_joint": -0.02,
                 "r_gripper_l_finger_joint": 0.02, "r_gripper_r_finger_joint": -0.02}


class KnownRobot(NamedTuple):
    """One arm of example-robot-data. Paths are relative to its `robots` folder. `gripper` is
    the grasping frame, added by lgp at `tool` = (parent frame, [x, y, z, qx, qy, qz, qw]) when
    the URDF has none that fits; `fingers` the finger joints (none: a suction tool); `pose` the
    SRDF reference configuration that starts it, `start` joint values over it (rad or m);
    `grasp_depth` the gripper frame below the grasped face [m] (None: at the object's centre);
    `grasp` how it grasps, for the README."""

    urdf: str
    srdf: str | None
    gripper: str
    fingers: tuple[str, ...] = ()
    tool: tuple[str, tuple[float, ...]] | None = None
    pose: str = "default"
    start: dict[str, float] | None = None
    grasp_depth: float | None = None
    grasp: str = ""


def _ur(urdf: str, srdf: str | None) -> KnownRobot:
    """A bare UR arm: a suction tool on its flange `tool0` (z out of the flange)."""
    return KnownRobot(f"ur_description/urdf/{urdf}", srdf and f"ur_description/srdf/{srdf}", "tool0",
                      start=_UR_START, grasp_depth=0.0, grasp="suction on the flange tool0")


def _ur_gripper(size: str) -> KnownRobot:
    """A UR arm with example-robot-data's fixed two-jaw gripper (boxes on tool0, no joints)."""
    return KnownRobot(f"ur_description/urdf/{size}_gripper.urdf", f"ur_description/srdf/{size}_gripper.srdf",
                      "tcp", tool=("tool0", (0.0, 0.0, 0.061, *_TURN_Z)), start=_UR_START, grasp_depth=0.0,
                      grasp="suction at the tips of its fixed jaws (no finger joints)")


KNOWN_ROBOTS: dict[str, KnownRobot] = {
    "panda": KnownRobot("panda_description/urdf/panda.urdf", "panda_description/srdf/panda.srdf",
                        "panda_hand_tcp", ("panda_finger_joint1", "panda_finger_joint2"),
                        grasp="two prismatic fingers, opening 0-80 mm"),
    "ur3": _ur("ur3_robot.urdf", None),
    "ur3_limited": _ur("ur3_joint_limited_robot.urdf", None),
    "ur3_gripper": _ur_gripper("ur3"),
    "ur5": _ur("ur5_robot.urdf", "ur5.srdf"),
    "ur5_limited": _ur("ur5_joint_limited_robot.urdf", "ur5_joint_limited_robot.srdf"),
    "ur5_gripper": _ur_gripper("ur5"),
    "ur10": _ur("ur10_robot.urdf", None),
    "ur10_limited": _ur("ur10_joint_limited_robot.urdf", None),
    "kinova": KnownRobot("kinova_description/robots/kinova.urdf", "kinova_description/srdf/kinova.srdf",
                         "tcp", tool=("j2s6s200_end_effector", (0.005, 0.0, 0.0, *_X_TO_Z)), pose="arm_up",
                         start=_KINOVA_START, grasp_depth=0.0,
                         grasp="suction at the tips of its two fingers (fixed joints in the URDF)"),
    "xarm7": KnownRobot("xarm_description/urdf/xarm7.urdf", "xarm_description/srdf/xarm7.srdf", "link_eef",
                        grasp_depth=0.0, grasp="suction on the flange link_eef (no gripper in the URDF)"),
    "z1": KnownRobot("z1_description/urdf/z1.urdf", "z1_description/srdf/z1.srdf", "tcp",
                     tool=("link06", (0.201, 0.0, 0.0, *_Z_ALONG_X)), pose="arm_up", grasp_depth=0.0,
                     grasp="suction at the tips of its jaws (one revolute jaw, jointGripper)"),
    "so100": KnownRobot("so_arm_description/urdf/so100.urdf", None, "tcp",
                        tool=("wrist_roll", (0.0, -0.107, 0.0, *_MINUS_Y_TO_Z)), grasp_depth=0.0,
                        grasp="suction at the tips of its jaws (one revolute jaw; the URDF gives the jaws "
                              "no collision geometry)"),
    "so101": KnownRobot("so_arm_description/urdf/so101.urdf", None, "tcp",
                        tool=("gripper_frame_link", (0.0, 0.0, 0.008, *_QUARTER_Z)), grasp_depth=0.0,
                        grasp="suction at the tips of its jaws (one revolute jaw)"),
    "baxter": KnownRobot("baxter_description/urdf/baxter.urdf",
                         "baxter_description/srdf/baxter_manipulation.srdf", "tcp",
                         tool=("left_gripper", (0.0, 0.0, 0.006, 0.0, 0.0, 0.0, 1.0)), pose="neutral",
                         start=_BAXTER_START, grasp_depth=0.0,
                         grasp="left arm, suction at its finger tips (its fingers open from 16 mm and one "
                               "moves negative: not lgp's finger model)"),
    "talos_arm": KnownRobot("talos_data/robots/talos_left_arm.urdf", "talos_data/srdf/talos.srdf", "tcp",
                            tool=("gripper_left_base_link", (0.0, 0.0, -0.155, *_FLIP_X)),
                            pose="half_sitting", grasp_depth=0.0,
                            grasp="suction at the tips of its fingers (one revolute gripper joint)"),
}

#: links that make up the hand of the known robots (excluded against the object they grasp);
#: a robot not listed: every geometry on its gripper frame's joint and the joints below it
KNOWN_HANDS: dict[str, tuple[str, ...]] = {
    "panda": ("panda_hand", "panda_leftfinger", "panda_rightfinger"),
}
