"""A robot as Pinocchio sees it: kinematic `Model`, collision `GeometryModel`, gripper, start.

The base pose is folded into the model (joints and frames hanging from the universe are
moved by it), so every frame placement of the model is a world pose.
"""

from __future__ import annotations

import os
import site
from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from lgp.errors import LgpError
from lgp.geometry.known_robots import KNOWN_HANDS, KNOWN_ROBOTS, KnownRobot
from lgp.geometry.scene import RobotSpec

if TYPE_CHECKING:  # imported lazily at run time; pinocchio has no stubs (its names are Any to mypy)
    import pinocchio as pin

    from lgp.geometry.joint_frames import JointFrames
    from lgp.geometry.kinematics import Kinematics

__all__ = ["KNOWN_HANDS", "KNOWN_ROBOTS", "KnownRobot", "Robot", "RobotError", "load_robot",
           "resolve_model_files", "robots_share_dir", "with_known_defaults"]


class RobotError(LgpError):
    """A robot cannot be built as asked; the message lists what would be valid. `file` is the
    URDF or SRDF at fault (with `line` where known), None when the scene's entry is."""

    def __init__(self, message: str, robot: str | None = None, file: str | None = None,
                 line: int | None = None) -> None:
        super().__init__(message)
        self.robot = robot
        self.file = file
        self.line = line


@lru_cache(maxsize=1)
def robots_share_dir() -> Path:
    """`<site-packages>/cmeel.prefix/share`, where example-robot-data keeps its files."""
    for base in site.getsitepackages() + [site.getusersitepackages()]:
        share = Path(base) / "cmeel.prefix" / "share"
        if (share / "example-robot-data").is_dir():
            return share
    raise RobotError("example-robot-data is not installed (pip install example-robot-data)")


def resolve_model_files(model: str) -> tuple[str, str | None]:
    """URDF and SRDF (None where example-robot-data has none) paths for a known robot's name."""
    known = _known(model)
    robots = robots_share_dir() / "example-robot-data" / "robots"
    return str(robots / known.urdf), None if known.srdf is None else str(robots / known.srdf)


def _known(model: str) -> KnownRobot:
    if model not in KNOWN_ROBOTS:
        raise RobotError(f"unknown robot {model!r}; known: {', '.join(sorted(KNOWN_ROBOTS))}, "
                         "or give a URDF path")
    return KNOWN_ROBOTS[model]


def with_known_defaults(spec: RobotSpec) -> RobotSpec:
    """`spec` with what its known robot declares for its default gripper frame and the scene
    leaves out: the tool frame that adds it and the grasp depth (a suction tool grasps at the
    face). A URDF robot, or a gripper frame of the scene's own choosing, is left as it is."""
    if spec.urdf is not None or spec.model not in KNOWN_ROBOTS:
        return spec
    known = KNOWN_ROBOTS[spec.model]
    if spec.gripper != known.gripper or spec.tool is not None:
        return spec
    import dataclasses

    depth = known.grasp_depth if spec.grasp_depth is None else spec.grasp_depth
    if known.tool is None:
        return dataclasses.replace(spec, grasp_depth=depth)
    from lgp.geometry.pose import se3_to_matrix, xyzquat_to_se3

    parent, pose = known.tool
    return dataclasses.replace(spec, tool_parent=parent, tool=se3_to_matrix(xyzquat_to_se3(pose)),
                               grasp_depth=depth)


@dataclass
class Robot:
    """One robot of a scene; `q_start` and the limits are in the model's joint order."""

    spec: RobotSpec
    model: pin.Model
    geometry: pin.GeometryModel  # convex shapes only
    gripper_frame: int
    q_start: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    gripper_geoms: tuple[int, ...]
    finger_idx: tuple[int, ...]

    @property
    def name(self) -> str:
        return self.spec.name

    @cached_property
    def kinematics(self) -> Kinematics:
        """The CasADi kinematics of the model, one per robot so its FK functions are built once."""
        from lgp.geometry.kinematics import Kinematics

        return Kinematics(self.model)

    @cached_property
    def joint_frames(self) -> JointFrames:
        """Numeric joint placements and Jacobian columns, one evaluator per robot."""
        from lgp.geometry.joint_frames import JointFrames

        return JointFrames(self.kinematics)

    @cached_property
    def palm_reach(self) -> float:
        """How deep [m] the gripper frame may go below an object's top face before the palm
        touches it (lgp.geometry.palm; infinite without fingers)."""
        from lgp.geometry.palm import palm_reach

        return palm_reach(self)

    @property
    def max_open(self) -> float:
        """Widest finger opening [m] (infinite for a gripper without fingers, e.g. suction)."""
        return float(sum(self.upper[i] for i in self.finger_idx)) if self.finger_idx else float("inf")

    @property
    def nq(self) -> int:
        return int(self.model.nq)

    def joint_names(self) -> list[str]:
        """One name per configuration coordinate (revolute and prismatic joints have one)."""
        m = self.model
        names: list[str] = []
        for j in range(1, m.njoints):
            nq = m.nqs[j]
            names += [m.names[j]] if nq == 1 else [f"{m.names[j]}[{i}]" for i in range(nq)]
        return names


def load_robot(spec: RobotSpec) -> Robot:
    """Build the Pinocchio models of `spec`, with base pose, start and gripper resolved. The URDF
    and SRDF are checked first (lgp.geometry.robot_files), so Pinocchio sees only well-formed files."""
    import pinocchio as pin

    from lgp.geometry.robot_files import check_srdf, check_urdf, pinocchio_errors
    from lgp.geometry.robot_geometry import collision_model

    spec = with_known_defaults(spec)
    urdf, srdf = (spec.urdf, spec.srdf) if spec.urdf else resolve_model_files(spec.model)
    if not os.path.isfile(urdf):
        raise RobotError(f"robot {spec.name}: URDF {urdf} not found")
    package_dirs = [str(robots_share_dir()), str(Path(urdf).parent)]
    check_urdf(spec.name, urdf, package_dirs)
    if srdf:
        check_srdf(spec.name, srdf)
    with pinocchio_errors(spec.name, urdf, "URDF"):
        model = pin.buildModelFromUrdf(urdf)
    _apply_base(model, pin.SE3(spec.base[:3, :3], spec.base[:3, 3]))
    if spec.tool is not None:
        _add_tool(model, spec)
    with pinocchio_errors(spec.name, urdf, "URDF"):
        geom = collision_model(model, urdf, srdf, package_dirs)
    gripper = _gripper_frame(model, spec)
    with pinocchio_errors(spec.name, srdf or urdf, "SRDF" if srdf else "URDF"):
        q_start = _start(model, spec, srdf)
    grip_geoms = _gripper_geoms(model, geom, spec, gripper)
    fingers = tuple(_joint_q_index(model, j, spec) for j in _finger_names(spec))
    return Robot(spec, model, geom, gripper, q_start, model.lowerPositionLimit.copy(),
                 model.upperPositionLimit.copy(), grip_geoms, fingers)


def _apply_base(model: pin.Model, base: pin.SE3) -> None:
    """Move everything attached to the universe by `base` (a pinocchio.SE3)."""
    for j in range(1, model.njoints):
        if model.parents[j] == 0:
            model.jointPlacements[j] = base * model.jointPlacements[j]
    for f in model.frames:
        if f.parentJoint == 0 and f.name != "universe":
            f.placement = base * f.placement


def _add_tool(model: pin.Model, spec: RobotSpec) -> None:
    """A frame `spec.gripper` at pose `spec.tool` in frame `spec.tool_parent`."""
    import pinocchio as pin

    parent = _frame_id(model, str(spec.tool_parent))
    if parent is None:
        frames = ", ".join(f.name for f in model.frames if f.name != "universe")
        raise RobotError(f"robot {spec.name}: unknown tool parent frame {spec.tool_parent!r}; "
                         f"frames: {frames}")
    if _frame_id(model, spec.gripper) is not None:
        raise RobotError(f"robot {spec.name}: the tool frame {spec.gripper!r} is already a frame of the "
                         "URDF; give the tool frame ('gripper') another name, or drop 'tool' to grasp "
                         "with the URDF's frame")
    pf = model.frames[parent]
    placement = pf.placement * pin.SE3(spec.tool[:3, :3], spec.tool[:3, 3])  # type: ignore[index]
    model.addFrame(pin.Frame(spec.gripper, pf.parentJoint, parent, placement, pin.FrameType.OP_FRAME))


def _frame_id(model: pin.Model, name: str) -> int | None:
    """The frame called `name`, None if there is none; where a link and a joint share the name
    (SO-100's `gripper`), the link's."""
    ids = [i for i, f in enumerate(model.frames) if f.name == name]
    if len(ids) > 1:
        import pinocchio as pin

        ids = [i for i in ids if model.frames[i].type == pin.FrameType.BODY] or ids
    return ids[0] if ids else None


def _gripper_frame(model: pin.Model, spec: RobotSpec) -> int:
    frame = _frame_id(model, spec.gripper)
    if frame is None:
        frames = ", ".join(f.name for f in model.frames if f.name != "universe")
        raise RobotError(f"robot {spec.name}: unknown gripper frame {spec.gripper!r}; frames: {frames}")
    return frame


def _finger_names(spec: RobotSpec) -> tuple[str, ...]:
    if spec.fingers or spec.urdf:
        return spec.fingers
    return KNOWN_ROBOTS[spec.model].fingers


def _joint_q_index(model: pin.Model, joint: str, spec: RobotSpec) -> int:
    if not model.existJointName(joint):
        names = ", ".join(model.names[1:])
        raise RobotError(f"robot {spec.name}: unknown joint {joint!r}; joints: {names}")
    return int(model.idx_qs[model.getJointId(joint)])


def _start(model: pin.Model, spec: RobotSpec, srdf: str | None) -> np.ndarray:
    """The start configuration: as given (list or joint->value), else the SRDF's reference pose
    (`default`, or the one the known robot names) with the known robot's start values over it,
    else zeros."""
    import pinocchio as pin

    q = pin.neutral(model)
    known = KNOWN_ROBOTS.get(spec.model) if spec.urdf is None else None
    if spec.start is None and srdf and os.path.isfile(srdf):
        pin.loadReferenceConfigurations(model, srdf)
        pose = known.pose if known else "default"
        for e in model.referenceConfigurations:
            if e.key() == pose:
                q = np.array(e.data(), dtype=float)
    if spec.start is None and known and known.start:
        _set_joints(model, q, known.start, spec)
    elif isinstance(spec.start, dict):
        _set_joints(model, q, spec.start, spec)
    elif spec.start is not None:
        if len(spec.start) != model.nq:
            raise RobotError(f"robot {spec.name}: start has {len(spec.start)} values, "
                             f"the model has nq={model.nq}")
        q = np.array(spec.start, dtype=float)
    return np.asarray(q, dtype=float)


def _set_joints(model: pin.Model, q: np.ndarray, values: dict[str, float], spec: RobotSpec) -> None:
    """q[joint] = value [rad or m] for each joint; a continuous joint's angle becomes its (cos, sin)."""
    for joint, value in values.items():
        i = _joint_q_index(model, joint, spec)
        if model.nqs[model.getJointId(joint)] == 2:
            q[i:i + 2] = np.cos(value), np.sin(value)
        else:
            q[i] = value


def _gripper_geoms(
    model: pin.Model, geom: pin.GeometryModel, spec: RobotSpec, gripper: int
) -> tuple[int, ...]:
    """Collision geometries of the hand: on the links named in the spec (or known for the robot),
    else every geometry on the gripper's joint and the joints below it."""
    wanted = spec.gripper_links
    if wanted is None and spec.urdf is None:
        wanted = KNOWN_HANDS.get(spec.model)
    if wanted is not None:
        names = set(wanted)
        return tuple(i for i, g in enumerate(geom.geometryObjects)
                     if model.frames[g.parentFrame].name in names or g.name in names)
    j0 = model.frames[gripper].parentJoint
    below = {j0} | {j for j in range(1, model.njoints) if j0 in _ancestors(model, j)}
    return tuple(i for i, g in enumerate(geom.geometryObjects) if g.parentJoint in below)


def _ancestors(model: pin.Model, j: int) -> set[int]:
    out = set()
    while j > 0:
        j = model.parents[j]
        out.add(j)
    return out
