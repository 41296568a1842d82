"""Reading a scene file (YAML) into the `Scene` model; every error names file, line and key."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from lgp.geometry.pose import se3_to_matrix, xyzquat_to_se3
from lgp.geometry.robot import KNOWN_ROBOTS
from lgp.geometry.scene import SHAPE_KINDS, Body, RobotSpec, Scene, SceneOptions, Support
from lgp.problem.yaml_file import YamlDoc

SHAPE_SIZES = {"box": 3, "sphere": 1, "cylinder": 2, "capsule": 2}
TOP_KEYS = {"domain", "robots", "obstacles", "objects", "supports", "options"}


def read_scene(path: str | Path) -> tuple[Scene, YamlDoc]:
    """Parse `path`; the YamlDoc is returned so later checks can point at lines too."""
    doc = YamlDoc(path)
    unknown = set(doc.data) - TOP_KEYS
    if unknown:
        key = min(unknown)
        raise doc.error(f"unknown key (expected one of {', '.join(sorted(TOP_KEYS))})", key)
    robots = tuple(_robot(doc, name, spec) for name, spec in _section(doc, "robots", required=True).items())
    obstacles = tuple(_body(doc, "obstacles", n, s) for n, s in _section(doc, "obstacles").items())
    objects = tuple(_body(doc, "objects", n, s) for n, s in _section(doc, "objects").items())
    supports = tuple(_support(doc, n, s) for n, s in _section(doc, "supports").items())
    return Scene(doc.path, robots, obstacles, objects, supports, _options(doc)), doc


def _section(doc: YamlDoc, key: str, required: bool = False) -> dict[str, Any]:
    value = doc.data.get(key)
    if value is None:
        if required:
            raise doc.error("missing (at least one robot is needed)", key)
        return {}
    if not isinstance(value, dict):
        raise doc.error("expected a mapping of names to entries", key)
    for name, entry in value.items():
        if not isinstance(entry, dict):
            raise doc.error("expected a mapping", key, name)
    return {str(k): v for k, v in value.items()}


def _numbers(doc: YamlDoc, value: Any, sizes: tuple[int, ...], *keys: str) -> list[float]:
    ok = isinstance(value, list) and len(value) in sizes and all(isinstance(v, (int, float)) for v in value)
    if not ok:
        raise doc.error(f"expected a list of {' or '.join(map(str, sizes))} numbers, got {value!r}", *keys)
    return [float(v) for v in value]


def pose_matrix(values: list[float]) -> np.ndarray:
    """4x4 pose of [x, y, z] or [x, y, z, qx, qy, qz, qw] (quaternion normalised)."""
    if len(values) == 7:
        return se3_to_matrix(xyzquat_to_se3(values))
    h = np.eye(4)
    h[:3, 3] = values[:3]
    return h


def _pose(doc: YamlDoc, entry: dict, *keys: str) -> np.ndarray:
    if "pose" not in entry:
        raise doc.error("missing 'pose' ([x, y, z] or [x, y, z, qx, qy, qz, qw], metres)", *keys)
    values = _numbers(doc, entry["pose"], (3, 7), *keys, "pose")
    if len(values) == 7 and np.linalg.norm(values[3:]) < 1e-9:
        raise doc.error("quaternion has zero norm", *keys, "pose")
    return pose_matrix(values)


def _body(doc: YamlDoc, section: str, name: str, entry: dict) -> Body:
    shape = entry.get("shape")
    if shape not in SHAPE_KINDS:
        raise doc.error(f"unknown shape {shape!r}; valid: {', '.join(SHAPE_KINDS)}", section, name, "shape")
    size = _numbers(doc, entry.get("size"), (SHAPE_SIZES[shape],), section, name, "size")
    if min(size) <= 0:
        raise doc.error("sizes must be positive [m]", section, name, "size")
    return Body(name, shape, tuple(size), _pose(doc, entry, section, name))


def _support(doc: YamlDoc, name: str, entry: dict) -> Support:
    body = entry.get("body")
    region = entry.get("region")
    if region is None and body is None:
        raise doc.error("give a 'region' [xmin, ymin, xmax, ymax] or the 'body' it is the top of", "supports", name)
    if region is None:
        return Support(name, None, 0.0, str(body))
    r = _numbers(doc, region, (4,), "supports", name, "region")
    if r[0] >= r[2] or r[1] >= r[3]:
        raise doc.error("region must be [xmin, ymin, xmax, ymax] with xmin < xmax, ymin < ymax", "supports", name)
    height = entry.get("height", 0.0)
    if not isinstance(height, (int, float)):
        raise doc.error("expected a number [m]", "supports", name, "height")
    return Support(name, (r[0], r[1], r[2], r[3]), float(height), None if body is None else str(body))


def _robot(doc: YamlDoc, name: str, entry: dict) -> RobotSpec:
    keys = ("robots", name)
    model, urdf, srdf = entry.get("model"), entry.get("urdf"), entry.get("srdf")
    if (model is None) == (urdf is None):
        raise doc.error("give either 'model' (an example-robot-data name) or 'urdf' (a path)", *keys)
    if model is not None and model not in KNOWN_ROBOTS:
        raise doc.error(f"unknown robot {model!r}; known: {', '.join(sorted(KNOWN_ROBOTS))}, or give 'urdf'",
                        *keys, "model")
    base_dir = Path(doc.path).parent
    if urdf is not None:
        urdf = str((base_dir / str(urdf)).resolve())
        if not Path(urdf).is_file():
            raise doc.error(f"URDF {urdf} not found", *keys, "urdf")
        srdf = str((base_dir / str(srdf)).resolve()) if srdf else None
    gripper = entry.get("gripper", KNOWN_ROBOTS[model][2] if model else None)
    if not isinstance(gripper, str):
        raise doc.error("missing 'gripper' (the frame that grasps)", *keys)
    base = pose_matrix(_numbers(doc, entry.get("base", [0, 0, 0]), (3, 7), *keys, "base"))
    tool, parent = _tool(doc, entry.get("tool"), keys)
    depth = entry.get("grasp_depth")
    if depth is not None and not isinstance(depth, (int, float)):
        raise doc.error("expected a number [m]", *keys, "grasp_depth")
    return RobotSpec(name, str(model or urdf), urdf, srdf, base, _start(doc, entry.get("start"), keys),
                     gripper, tuple(entry.get("fingers", ())),
                     tuple(entry["hand"]) if "hand" in entry else None, parent, tool,
                     None if depth is None else float(depth))


def _tool(doc: YamlDoc, tool: Any, keys: tuple[str, ...]) -> tuple[np.ndarray | None, str | None]:
    """`tool: {parent: FRAME, pose: [...]}` adds the gripper frame to the robot."""
    if tool is None:
        return None, None
    if not isinstance(tool, dict) or not isinstance(tool.get("parent"), str):
        raise doc.error("expected {parent: FRAME, pose: [x, y, z(, qx, qy, qz, qw)]}", *keys, "tool")
    return pose_matrix(_numbers(doc, tool.get("pose", [0, 0, 0]), (3, 7), *keys, "tool", "pose")), tool["parent"]


def _start(doc: YamlDoc, start: Any, keys: tuple[str, ...]) -> tuple[float, ...] | dict[str, float] | None:
    if start is None or isinstance(start, dict):
        return start
    return tuple(_numbers(doc, start, tuple(range(1, 64)), *keys, "start"))


def _options(doc: YamlDoc) -> SceneOptions:
    opts = doc.data.get("options") or {}
    if not isinstance(opts, dict):
        raise doc.error("expected a mapping", "options")
    known = {"margin": float, "steps": int, "substeps": int}
    for key, value in opts.items():
        if key not in known or not isinstance(value, (int, float)):
            raise doc.error(f"unknown option or not a number (options: {', '.join(known)})", "options", key)
    if int(opts.get("steps", 10)) < 1:
        raise doc.error("must be at least 1", "options", "steps")
    return SceneOptions(**{k: known[k](v) for k, v in opts.items()})
