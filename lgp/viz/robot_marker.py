"""A visible body for a robot whose own geometry is too small to see (the seed lab's point robot).

The marker is a pin standing on the robot's gripper frame: a small ball at the frame, a thin mast
and a larger ball on top, so it stays visible while the gripper sits inside the object it holds.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from lgp.viz.bodies import Part
from lgp.viz.errors import VizError
from lgp.viz.primitives import cylinder_part, sphere_part

#: a robot whose geometry spans less than this (bounding-box diagonal of its largest part) [m] gets a marker
MARKER_BELOW = 0.05
#: the marker's mast height, mast radius, top ball and gripper ball radii [m]
MAST, MAST_RADIUS, TOP_RADIUS, FOOT_RADIUS = 0.12, 0.008, 0.028, 0.014


def needs_marker(geom: Any) -> bool:
    """True when no geometry object of the pinocchio GeometryModel `geom` spans MARKER_BELOW or more."""
    return all(_span(g.geometry) < MARKER_BELOW for g in geom.geometryObjects)


def _span(g: Any) -> float:
    """The diagonal [m] of the local bounding box of a coal geometry (0 when it has none)."""
    try:
        g.computeLocalAABB()
        return float(np.linalg.norm(np.asarray(g.aabb_local.max_) - np.asarray(g.aabb_local.min_)))
    except (AttributeError, RuntimeError):
        return 0.0


def marker_parts() -> tuple[Part, ...]:
    """The pin, in the gripper frame (z up the mast)."""
    mast = cylinder_part(MAST_RADIUS, MAST, "marker_mast")
    up = np.eye(4)
    up[2, 3] = MAST / 2
    return (sphere_part(FOOT_RADIUS, "marker_foot"), Part(mast.name, mast.geometry, up @ mast.local),
            sphere_part(TOP_RADIUS, "marker_top", MAST))


def gripper_placement(name: str, spec: dict[str, Any], model: Any) -> tuple[int, Any]:
    """(parent joint, pinocchio.SE3 placement in it) of the gripper frame ``spec["gripper"]``: a frame
    of the URDF, or the tool frame ``spec["tool"]`` = {parent: frame, pose: [x, y, z, qx, qy, qz, qw]};
    the last joint's frame when the result names no gripper."""
    import pinocchio as pin

    tool = spec.get("tool") or None
    frame = str(tool["parent"] if tool else spec.get("gripper") or "")
    if not frame:
        return model.njoints - 1, pin.SE3.Identity()
    if not model.existFrame(frame):
        raise VizError(f"robot {name}: gripper frame {frame!r} is not in its model")
    f = model.frames[model.getFrameId(frame)]
    tool_pose = pin.XYZQUATToSE3(np.asarray(tool["pose"], dtype=float)) if tool else pin.SE3.Identity()
    return int(f.parentJoint), f.placement * tool_pose


def gripper_poses(joint_poses: np.ndarray, joint: int, placement: Any) -> np.ndarray:
    """World poses (T, 7) of the gripper frame, from the world poses (J, T, 7) of the joints."""
    import pinocchio as pin

    return np.array([pin.SE3ToXYZQUAT(pin.XYZQUATToSE3(p) * placement) for p in joint_poses[joint]])
