"""write_html: one self-contained, animated HTML file per result, written without a server."""

from __future__ import annotations

import re
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from lgp.viz import write_html
from lgp.viz.draw import FPS
from lgp.viz.errors import VizError
from lgp.viz.recording import embedded_commands

Servers = Callable[[], list[Any]]

#: an attribute or CSS reference to another host
EXTERNAL = re.compile(r"""(\b(src|href)\s*=\s*["']?|url\(\s*["']?|@import\s+["']?)(https?:)?//""",
                      re.IGNORECASE)


def _clips(page: str) -> dict[str, dict[str, Any]]:
    """Animation clips of the page by meshcat path, each as {track name: keys}."""
    animations = [c for c in embedded_commands(page) if c["type"] == "set_animation"]
    assert len(animations) == 1
    clips = animations[0]["animations"]
    return {a["path"]: {t["name"]: t["keys"] for t in a["clip"]["tracks"]} for a in clips}


def _check_standalone(path: Path, limit_bytes: int) -> str:
    assert path.is_file()
    assert path.stat().st_size < limit_bytes, f"{path.stat().st_size} bytes"
    page = path.read_text(encoding="utf-8")
    assert not EXTERNAL.search(page)
    assert 'src="http' not in page and 'href="http' not in page and "<link" not in page
    assert "new MeshCat.Viewer" in page and "handle_command_bytearray" in page
    return page


def test_point_robot_html(point_result: dict[str, Any], tmp_path: Path, meshcat_servers: Servers) -> None:
    start = time.perf_counter()
    path = write_html(point_result, tmp_path / "out" / "point.html")
    assert time.perf_counter() - start < 5.0
    assert path == tmp_path / "out" / "point.html"
    clips = _clips(_check_standalone(path, 1_500_000))
    # the post does not move; the point robot's 1 cm sphere gets a marker on its gripper frame
    assert set(clips) == {"/meshcat/robots/point/y", "/meshcat/robots/point/marker", "/meshcat/objects/box"}
    keys = clips["/meshcat/objects/box"][".position"]
    assert len(keys) == 31 and keys[0]["time"] == 0.0
    assert keys[-1]["time"] == pytest.approx(3.0 * FPS)
    assert keys[-1]["value"] == pytest.approx([0.8, 0.5, 0.02], abs=1e-6)
    gripper = clips["/meshcat/robots/point/y"][".position"]
    assert gripper[-1]["value"] == pytest.approx([0.8, 0.5, 0.02], abs=1e-6)  # base z = 0.02 applied
    assert clips["/meshcat/robots/point/marker"][".position"] == gripper
    assert meshcat_servers() == []


def test_panda_html(panda_result: dict[str, Any], tmp_path: Path, meshcat_servers: Servers) -> None:
    import pinocchio as pin

    from lgp.viz.robot_poses import load_robot

    path = write_html(panda_result, tmp_path / "panda.html")
    page = _check_standalone(path, 5_000_000)
    clips = _clips(page)
    moving = {f"/meshcat/robots/panda/panda_joint{i}" for i in range(1, 8)}
    moving |= {"/meshcat/robots/panda/panda_finger_joint1", "/meshcat/robots/panda/panda_finger_joint2"}
    assert set(clips) == moving | {"/meshcat/objects/cube"}  # not the table, not the fixed link0
    model, _ = load_robot("panda", panda_result["robots"]["panda"])
    data = model.createData()
    pin.forwardKinematics(model, data, np.array(panda_result["trajectory"]["q"][1]))
    end = clips["/meshcat/robots/panda/panda_joint7"][".position"][-1]
    assert end["time"] == pytest.approx(2.0 * FPS)
    assert end["value"] == pytest.approx(data.oMi[7].translation, abs=1e-6)
    meshes = [c for c in embedded_commands(page) if c["type"] == "set_object"
              and c["object"]["geometries"][0]["type"] == "_meshfile_geometry"]
    assert len(meshes) == 9 and all(m["object"]["geometries"][0]["format"] == "stl" for m in meshes)
    assert meshcat_servers() == []


def test_grid_and_speed(point_result: dict[str, Any], tmp_path: Path) -> None:
    page = write_html(point_result, tmp_path / "p.html", grid=False, speed=2.0).read_text()
    grid = [c for c in embedded_commands(page) if c["type"] == "set_property" and c["path"] == "/Grid"]
    assert grid and grid[0]["value"] is False
    keys = _clips(page)["/meshcat/objects/box"][".position"]
    assert keys[-1]["time"] == pytest.approx(1.5 * FPS)  # 3 s at twice real time
    with pytest.raises(VizError, match="speed must be > 0"):
        write_html(point_result, tmp_path / "p.html", speed=0.0)


def test_no_trajectory_is_an_error(tmp_path: Path) -> None:
    failed = {"problem": "p", "status": "infeasible", "skeleton": None}
    with pytest.raises(VizError, match="no trajectory"):
        write_html(failed, tmp_path / "x.html")
    assert not (tmp_path / "x.html").exists()
