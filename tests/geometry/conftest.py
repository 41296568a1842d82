"""Shared robot models for the geometry tests (loaded once per session)."""

from __future__ import annotations

import sysconfig
from pathlib import Path

import pinocchio as pin
import pytest

REPO = Path(__file__).resolve().parents[2]
POINT_XY_URDF = REPO / "models" / "robots" / "point_xy" / "point_xy.urdf"


def example_robot_data_share() -> Path:
    """``<site-packages>/cmeel.prefix/share``, the package dir of the example-robot-data URDFs."""
    return Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix" / "share"


def load_example_robot(relative_urdf: str) -> tuple[pin.Model, pin.GeometryModel]:
    """Model and collision model of an example-robot-data URDF (skip if it is not installed)."""
    share = example_robot_data_share()
    urdf = share / "example-robot-data" / "robots" / relative_urdf
    if not urdf.exists():
        pytest.skip(f"example-robot-data has no {relative_urdf}")
    model, collision, _ = pin.buildModelsFromUrdf(str(urdf), package_dirs=[str(share)])
    return model, collision


@pytest.fixture(scope="session")
def point_xy() -> tuple[pin.Model, pin.GeometryModel]:
    model, collision, _ = pin.buildModelsFromUrdf(str(POINT_XY_URDF))
    return model, collision


@pytest.fixture(scope="session")
def panda() -> tuple[pin.Model, pin.GeometryModel]:
    return load_example_robot("panda_description/urdf/panda.urdf")


@pytest.fixture(scope="session")
def ur5() -> tuple[pin.Model, pin.GeometryModel]:
    return load_example_robot("ur_description/urdf/ur5_robot.urdf")
