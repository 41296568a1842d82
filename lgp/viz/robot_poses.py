"""A robot of the result dict as bodies: one per joint, carrying its URDF geometry, posed over time.

``spec["model"]`` is an example-robot-data name ("panda", "ur5") or a URDF path; ``spec["base"]``
is the base pose ``[x, y, z [m], qx, qy, qz, qw]``; ``spec["joints"]`` names the robot's
configuration coordinates in the order of its columns of the trajectory's q.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

from lgp.viz.bodies import Body, Part
from lgp.viz.errors import VizError
from lgp.viz.poses import xyzquat_rows
from lgp.viz.robot_marker import gripper_placement, gripper_poses, marker_parts, needs_marker
from lgp.viz.robot_meshes import geometry_parts


def urdf_and_package_dirs(model: str) -> tuple[str, list[str]]:
    """The URDF of `model` (a name lgp knows, or a path) and the dirs its ``package://`` URIs resolve in."""
    from lgp.geometry.robot import RobotError, resolve_model_files, robots_share_dir

    try:
        urdf = model if model.endswith(".urdf") or os.sep in model else resolve_model_files(model)[0]
        dirs = [str(robots_share_dir())]
    except RobotError as e:
        if not os.path.isfile(model):
            raise VizError(str(e)) from e
        urdf, dirs = model, []  # a URDF path without example-robot-data installed
    if not os.path.isfile(urdf):
        raise VizError(f"robot model {model!r}: URDF {urdf} not found")
    return urdf, dirs + [str(Path(urdf).parent)]


def load_robot(name: str, spec: dict[str, Any]) -> tuple[Any, Any]:
    """(pinocchio.Model, GeometryModel) of robot `name`: collision geometry, else visual."""
    import pinocchio as pin

    urdf, dirs = urdf_and_package_dirs(str(spec["model"]))
    model = pin.buildModelFromUrdf(urdf)
    try:
        geom = pin.buildGeomFromUrdf(model, urdf, pin.COLLISION, package_dirs=dirs)
        if geom.ngeoms == 0:
            geom = pin.buildGeomFromUrdf(model, urdf, pin.VISUAL, package_dirs=dirs)
    except ValueError as e:  # a mesh file that cannot be found
        raise VizError(f"robot {name}: {e}") from e
    return model, geom


def coordinate_names(model: Any) -> list[str]:
    """One name per configuration coordinate of `model`, as lgp's result JSON lists them."""
    names: list[str] = []
    for j in range(1, model.njoints):
        nq = model.nqs[j]
        names += [model.names[j]] if nq == 1 else [f"{model.names[j]}[{i}]" for i in range(nq)]
    return names


def model_order(name: str, spec: dict[str, Any], model: Any, q: np.ndarray) -> np.ndarray:
    """The columns `q` (T, nq), ordered as in ``spec["joints"]``, reordered into `model`'s q order."""
    ours, theirs = coordinate_names(model), list(spec.get("joints") or coordinate_names(model))
    if theirs == ours:
        return q
    if sorted(theirs) != sorted(ours):
        raise VizError(f"robot {name}: joints {theirs} do not match the model's {ours}")
    return q[:, [theirs.index(n) for n in ours]]


def joint_poses(model: Any, base: np.ndarray, q: np.ndarray) -> np.ndarray:
    """World poses (J, T, 7) of the J joint frames (0 = the universe) at each row of `q` (T, nq)."""
    import pinocchio as pin

    data = model.createData()
    base_se3 = pin.XYZQUATToSE3(base)
    out = np.empty((model.njoints, len(q), 7))
    for k, qk in enumerate(q):
        pin.forwardKinematics(model, data, np.asarray(qk, dtype=float))
        for j, placement in enumerate(data.oMi):
            out[j, k] = pin.SE3ToXYZQUAT(base_se3 * placement)
    return out


def joint_parts(geom: Any) -> dict[int, list[Part]]:
    """The parts of every geometry object, grouped by parent joint, placed in that joint's frame."""
    groups: dict[int, list[Part]] = {}
    for g in geom.geometryObjects:
        placement, prefix = np.asarray(g.placement.homogeneous), safe_name(g.name)
        group = groups.setdefault(int(g.parentJoint), [])
        group += [Part(f"{prefix}_{p.name}", p.geometry, placement @ p.local) for p in geometry_parts(g)]
    return groups


def robot_bodies(name: str, spec: dict[str, Any], models: tuple[Any, Any], q: np.ndarray,
                 material: Any) -> dict[str, Body]:
    """One body per joint carrying geometry, keyed by meshcat path ``robots/<name>/<joint>``, and a
    marker on the gripper frame (``robots/<name>/marker``) when that geometry is too small to see."""
    model, geom = models
    base = xyzquat_rows([spec.get("base", [0, 0, 0, 0, 0, 0, 1])], f"robot {name}: base")[0]
    poses = joint_poses(model, base, model_order(name, spec, model, q))
    out = {f"robots/{safe_name(name)}/{safe_name(model.names[j])}": Body(tuple(parts), material, poses[j])
           for j, parts in joint_parts(geom).items()}
    if needs_marker(geom):
        joint, placement = gripper_placement(name, spec, model)
        out[f"robots/{safe_name(name)}/marker"] = Body(marker_parts(), material,
                                                       gripper_poses(poses, joint, placement))
    return out


def safe_name(name: str) -> str:
    """`name` as one meshcat path segment (no '/')."""
    return str(name).replace("/", "_") or "_"
