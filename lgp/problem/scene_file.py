"""Reading a scene file (YAML) into the `Scene` model; every error names file, line and key.

Every entry's keys are checked (a misspelt or unknown key is refused with the allowed ones),
every number is finite and within range (lgp.input_files: lengths up to MAX_LENGTH, at most
MAX_STEPS path points per action), and the files a robot names exist.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from lgp.errors import InputError
from lgp.geometry.pose import se3_to_matrix, xyzquat_to_se3
from lgp.geometry.robot import KNOWN_ROBOTS, with_known_defaults
from lgp.geometry.scene import SHAPE_KINDS, Body, RobotSpec, Scene, SceneOptions, Support
from lgp.geometry.world import World
from lgp.input_files import (
    MAX_BODIES,
    MAX_LENGTH,
    MAX_ROBOTS,
    MAX_STEPS,
    MAX_SUBSTEPS,
    MAX_SUPPORTS,
    MAX_TOLERANCE,
    regular_file,
)
from lgp.modes.tolerances import Tolerances
from lgp.problem.values import integer, known_keys, mapping, name, names, number, numbers
from lgp.problem.yaml_file import YamlDoc, shown

SHAPE_SIZES = {"box": 3, "sphere": 1, "cylinder": 2, "capsule": 2}
TOP_KEYS = ("domain", "robots", "obstacles", "objects", "supports", "configurations", "options")
BODY_KEYS = ("shape", "size", "pose")
SUPPORT_KEYS = ("region", "height", "body")
ROBOT_KEYS = ("model", "urdf", "srdf", "base", "start", "gripper", "fingers", "hand", "tool", "grasp_depth")
TOOL_KEYS = ("parent", "pose")
OPTION_KEYS = ("margin", "steps", "substeps")
#: most entries per section
SECTION_CAPS = {"robots": MAX_ROBOTS, "obstacles": MAX_BODIES, "objects": MAX_BODIES,
                "supports": MAX_SUPPORTS}
JOINT_VALUE = 1e3  # |start value| at most [rad or m]; the model's limits are checked once it is built
#: most named configurations per robot
MAX_CONFIGURATIONS = 1000


def read_scene(path: str | Path) -> tuple[Scene, YamlDoc]:
    """Parse `path`; the YamlDoc is returned so later checks can point at lines too."""
    doc = YamlDoc(path)
    known_keys(doc, doc.data, TOP_KEYS)
    robots = tuple(_robot(doc, name, spec) for name, spec in _section(doc, "robots", required=True).items())
    obstacles = tuple(_body(doc, "obstacles", n, s) for n, s in _section(doc, "obstacles").items())
    objects = tuple(_body(doc, "objects", n, s) for n, s in _section(doc, "objects").items())
    supports = tuple(_support(doc, n, s) for n, s in _section(doc, "supports").items())
    _unique_names(doc)
    configurations = _configurations(doc, {r.name for r in robots})
    return Scene(doc.path, robots, obstacles, objects, supports, _options(doc), configurations), doc


def _section(doc: YamlDoc, key: str, required: bool = False) -> dict[str, Any]:
    value = doc.data.get(key)
    if value is None:
        if required:
            raise doc.error("missing (at least one robot is needed)", key)
        return {}
    entries = mapping(doc, value, "names to entries", key)
    if len(entries) > SECTION_CAPS[key]:
        raise doc.error(f"{len(entries)} entries; lgp takes at most {SECTION_CAPS[key]}", key)
    for entry_name, entry in entries.items():
        if not isinstance(entry_name, str) or not entry_name:
            boolean = isinstance(entry_name, bool)
            hint = " (YAML reads unquoted on/off/yes/no as booleans: quote it)" if boolean else ""
            raise doc.error(f"entry name {shown(entry_name)} is not a name{hint}", key)
        mapping(doc, entry, "its keys", key, entry_name)
    return entries


def _unique_names(doc: YamlDoc) -> None:
    """Robots, obstacles and objects are named by the PDDL objects: one name, one thing."""
    seen: dict[str, str] = {}
    for section in ("robots", "obstacles", "objects"):
        for entry_name in doc.data.get(section) or {}:
            if entry_name in seen:
                raise doc.error(f"the name is already used in {seen[entry_name]}", section, entry_name)
            seen[entry_name] = section


def pose_matrix(values: list[float]) -> np.ndarray:
    """4x4 pose of [x, y, z] or [x, y, z, qx, qy, qz, qw] (quaternion normalised)."""
    if len(values) == 7:
        return se3_to_matrix(xyzquat_to_se3(values))
    h = np.eye(4)
    h[:3, 3] = values[:3]
    return h


def _pose_values(doc: YamlDoc, value: Any, *keys: str) -> np.ndarray:
    values = numbers(doc, value, (3, 7), *keys, lo=-MAX_LENGTH, hi=MAX_LENGTH,
                     what="numbers ([x, y, z] or [x, y, z, qx, qy, qz, qw], metres)")
    if len(values) == 7 and np.linalg.norm(values[3:]) < 1e-9:
        raise doc.error("quaternion has zero norm", *keys)
    return pose_matrix(values)


def _pose(doc: YamlDoc, entry: dict, *keys: str) -> np.ndarray:
    if "pose" not in entry:
        raise doc.error("missing 'pose' ([x, y, z] or [x, y, z, qx, qy, qz, qw], metres)", *keys)
    return _pose_values(doc, entry["pose"], *keys, "pose")


def _body(doc: YamlDoc, section: str, body_name: str, entry: dict) -> Body:
    keys = (section, body_name)
    known_keys(doc, entry, BODY_KEYS, *keys)
    shape = entry.get("shape")
    if not isinstance(shape, str) or shape not in SHAPE_KINDS:
        raise doc.error(f"unknown shape {shown(shape)}; valid: {', '.join(SHAPE_KINDS)}", *keys, "shape")
    n = SHAPE_SIZES[shape]
    size = numbers(doc, entry.get("size"), (n,), *keys, "size", lo=0.0, hi=MAX_LENGTH)
    if min(size) <= 0:
        raise doc.error("sizes must be positive [m]", *keys, "size")
    return Body(body_name, shape, tuple(size), _pose(doc, entry, *keys))


def _support(doc: YamlDoc, support_name: str, entry: dict) -> Support:
    keys = ("supports", support_name)
    known_keys(doc, entry, SUPPORT_KEYS, *keys)
    body, region = entry.get("body"), entry.get("region")
    if body is not None:
        body = name(doc, body, "the body it is the top of", *keys, "body")
    if region is None and body is None:
        raise doc.error("give a 'region' [xmin, ymin, xmax, ymax] or the 'body' it is the top of", *keys)
    if region is None:
        if "height" in entry:
            raise doc.error("a 'height' needs a 'region' (a body's top face has its own height)",
                            *keys, "height")
        return Support(support_name, None, 0.0, body)
    r = numbers(doc, region, (4,), *keys, "region", lo=-MAX_LENGTH, hi=MAX_LENGTH)
    if r[0] >= r[2] or r[1] >= r[3]:
        raise doc.error("region must be [xmin, ymin, xmax, ymax] with xmin < xmax, ymin < ymax",
                        *keys, "region")
    height = number(doc, entry.get("height", 0.0), *keys, "height", lo=-MAX_LENGTH, hi=MAX_LENGTH)
    return Support(support_name, (r[0], r[1], r[2], r[3]), height, body)


def _robot(doc: YamlDoc, robot_name: str, entry: dict) -> RobotSpec:
    keys = ("robots", robot_name)
    known_keys(doc, entry, ROBOT_KEYS, *keys)
    model, urdf, srdf = _model_files(doc, entry, keys)
    default_gripper = KNOWN_ROBOTS[model].gripper if model else None
    gripper = entry.get("gripper", default_gripper)
    if gripper is None:
        raise doc.error("missing 'gripper' (the frame that grasps)", *keys)
    gripper = name(doc, gripper, "the gripper frame", *keys, "gripper")
    base = _pose_values(doc, entry.get("base", [0, 0, 0]), *keys, "base")
    tool, parent = _tool(doc, entry.get("tool"), keys)
    depth = entry.get("grasp_depth")
    if depth is not None:
        depth = number(doc, depth, *keys, "grasp_depth", lo=0.0, hi=MAX_TOLERANCE)
    fingers = names(doc, entry["fingers"], "finger joints", *keys, "fingers") if "fingers" in entry else ()
    hand = names(doc, entry["hand"], "hand links", *keys, "hand") if "hand" in entry else None
    spec = RobotSpec(robot_name, str(model or urdf), urdf, srdf, base, _start(doc, entry.get("start"), keys),
                     gripper, fingers, hand, parent, tool, depth)
    return with_known_defaults(spec)  # a known robot's own tool frame and grasp depth


def _model_files(doc: YamlDoc, entry: dict,
                 keys: tuple[str, ...]) -> tuple[str | None, str | None, str | None]:
    """(model, URDF path, SRDF path): an example-robot-data name, or a URDF (and SRDF) beside the scene."""
    model, urdf, srdf = entry.get("model"), entry.get("urdf"), entry.get("srdf")
    if (model is None) == (urdf is None):
        raise doc.error("give either 'model' (an example-robot-data name) or 'urdf' (a path)", *keys)
    if model is not None:
        if not isinstance(model, str) or model not in KNOWN_ROBOTS:
            raise doc.error(f"unknown robot {shown(model)}; known: {', '.join(sorted(KNOWN_ROBOTS))}, "
                            "or give 'urdf'", *keys, "model")
        if srdf is not None:
            raise doc.error("'srdf' goes with 'urdf' (a model's SRDF is example-robot-data's)", *keys, "srdf")
        return model, None, None
    srdf_path = None if srdf is None else _file(doc, srdf, "SRDF", *keys, "srdf")
    return None, _file(doc, urdf, "URDF", *keys, "urdf"), srdf_path


def _file(doc: YamlDoc, value: Any, what: str, *keys: str) -> str:
    """The absolute path of a file named relative to the scene; one not there is looked up among
    the bundled robot descriptions by its file name (`urdf: point_xy`, or a scene copied away
    from `../robots/point_xy/point_xy.urdf`: lgp.bundled.robot_file); it must exist."""
    from lgp import bundled

    given = name(doc, value, f"the {what} file's path", *keys)
    path = (Path(doc.path).parent / given).resolve()
    if not path.exists():
        found = bundled.robot_file(Path(given).name, "." + what.lower())
        if found is None:
            hint = f"; bundled robots: {', '.join(bundled.robot_names())}"
            raise doc.error(f"{what} {path} not found{hint}", *keys)
        path = found
    try:
        regular_file(path, what)
    except InputError as e:  # a folder, a device, a fifo
        raise doc.error(f"{what} {path} {e.reason}", *keys) from None
    return str(path)


def _tool(doc: YamlDoc, tool: Any, keys: tuple[str, ...]) -> tuple[np.ndarray | None, str | None]:
    """`tool: {parent: FRAME, pose: [...]}` adds the gripper frame to the robot."""
    if tool is None:
        return None, None
    if not isinstance(tool, dict) or not isinstance(tool.get("parent"), str):
        raise doc.error("expected {parent: FRAME, pose: [x, y, z(, qx, qy, qz, qw)]}", *keys, "tool")
    known_keys(doc, tool, TOOL_KEYS, *keys, "tool")
    return _pose_values(doc, tool.get("pose", [0, 0, 0]), *keys, "tool", "pose"), tool["parent"]


def _start(doc: YamlDoc, start: Any, keys: tuple[str, ...]) -> tuple[float, ...] | dict[str, float] | None:
    """None (the SRDF's default pose), a list of joint values or a mapping joint -> value [rad or m]."""
    if start is None:
        return None
    if isinstance(start, dict):
        return {name(doc, joint, "a joint name", *keys, "start"):
                number(doc, value, *keys, "start", str(joint), lo=-JOINT_VALUE, hi=JOINT_VALUE,
                       unit="rad or m")
                for joint, value in start.items()}
    if not isinstance(start, list) or not start:
        raise doc.error("expected a list of joint values or a mapping joint: value [rad or m], "
                        f"got {shown(start)}", *keys, "start")
    return tuple(numbers(doc, start, (len(start),), *keys, "start", lo=-JOINT_VALUE, hi=JOINT_VALUE,
                         unit="rad or m", what="joint values"))


def _configurations(doc: YamlDoc, robots: set[str]) -> dict[str, dict[str, tuple[float, ...]]]:
    """`configurations: {ROBOT: {NAME: [joint values]}}` [rad or m]: named configurations of the
    scene's robots (what an `at(r, c)` fluent means); their lengths and limits are checked once
    the robots are built (`check_configuration_limits`)."""
    section = mapping(doc, doc.data.get("configurations") or {}, "robot names to their configurations",
                      "configurations")
    out: dict[str, dict[str, tuple[float, ...]]] = {}
    for robot, entries in section.items():
        if robot not in robots:
            known = ", ".join(sorted(robots))
            raise doc.error(f"no robot {shown(robot)} in the scene's robots ({known})", "configurations",
                            str(robot))
        entries = mapping(doc, entries, "configuration names to joint values", "configurations", robot)
        if len(entries) > MAX_CONFIGURATIONS:
            raise doc.error(f"{len(entries)} configurations; lgp takes at most {MAX_CONFIGURATIONS}",
                            "configurations", robot)
        out[robot] = {_configuration_name(doc, robot, n): _joint_values(doc, v, "configurations", robot, n)
                      for n, v in entries.items()}
    return out


def _configuration_name(doc: YamlDoc, robot: str, value: Any) -> str:
    if not isinstance(value, str) or not value:
        hint = " (YAML reads unquoted on/off/yes/no as booleans: quote it)" if isinstance(value, bool) else ""
        raise doc.error(f"configuration name {shown(value)} is not a name{hint}", "configurations", robot)
    return value


def _joint_values(doc: YamlDoc, value: Any, *keys: str) -> tuple[float, ...]:
    """A non-empty list of finite joint values [rad or m]."""
    if not isinstance(value, list) or not value:
        raise doc.error(f"expected a list of joint values [rad or m], got {shown(value)}", *keys)
    return tuple(numbers(doc, value, (len(value),), *keys, lo=-JOINT_VALUE, hi=JOINT_VALUE,
                         unit="rad or m", what="joint values"))


def check_configuration_limits(world: World, doc: YamlDoc) -> None:
    """Each named configuration has its robot's nq values, each within its joint limits (up to
    the joint tolerance); else an InputError at the configuration's line."""
    tol = Tolerances().joint
    for robot_name, entries in world.scene.configurations.items():
        robot = world.robots[robot_name]
        joints = robot.joint_names()
        for conf, values in entries.items():
            keys = ("configurations", robot_name, conf)
            if len(values) != robot.nq:
                raise doc.error(f"{len(values)} values; {robot_name} has {robot.nq} joints "
                                f"({', '.join(joints)})", *keys)
            q = np.array(values)
            outside = np.flatnonzero((q < robot.lower - tol) | (q > robot.upper + tol))
            if outside.size:
                i = int(outside[0])
                raise doc.error(f"{joints[i]} = {q[i]:g} is outside its limits "
                                f"[{robot.lower[i]:.4g}, {robot.upper[i]:.4g}]", *keys, i)


def _options(doc: YamlDoc) -> SceneOptions:
    opts = mapping(doc, doc.data.get("options") or {}, "option names to values", "options")
    known_keys(doc, opts, OPTION_KEYS, "options")
    default = SceneOptions()
    margin = number(doc, opts.get("margin", default.margin), "options", "margin", lo=0.0, hi=MAX_TOLERANCE)
    steps = integer(doc, opts.get("steps", default.steps), "options", "steps", lo=1, hi=MAX_STEPS)
    substeps = integer(doc, opts.get("substeps", default.substeps), "options", "substeps",
                       lo=1, hi=MAX_SUBSTEPS)
    return SceneOptions(margin, steps, substeps)
