"""The problems of issue 10, solved: models/panda_side_grasp (a 7 cm box side-grasped off a
table) by the tree search, certified and re-checked from the outside (tests/outside/recheck.py);
infeasible at the fixed centre height of before; and the standing cylinders of tests/grasps/data
grasped from the side and from the top."""

from __future__ import annotations

import copy
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from cli_in_process import lgp_cli
from outside.recheck import recheck

import lgp
from lgp.io.result_json import result_dict
from lgp.verify.poser import Poser

REPO = Path(__file__).resolve().parents[2]
MODELS = REPO / "models"
DATA = Path(__file__).resolve().parent / "data"
RECHECK = REPO / "tests" / "outside" / "recheck.py"
DECLARED = "side: {height: [-0.8, 0.8]}"


def test_panda_side_grasp_is_solved_and_certified_by_search(solved) -> None:  # type: ignore[no-untyped-def]
    result = solved("panda_side_grasp")
    assert result.status == "solved", result.reason
    best = result.best
    assert best.certificate.ok, best.certificate.summary()
    assert [a.signature for a in best.skeleton.actions] == [("pick", "panda", "b1", "table"),
                                                           ("place", "panda", "b1", "goal")]
    assert best.trajectory.modes[1].grasp("b1") == "side"


@pytest.mark.parametrize("height", ["[0, 0]", "[-0.5, 0.5]"])
def test_at_the_centre_height_or_within_half_of_it_the_box_cannot_be_side_grasped(tmp_path: Path,
                                                                                 height: str) -> None:
    """The grasp held at the centre (3.5 cm up, the grasps before issue 10) or within the default
    ±0.5 of the half height (5.25 cm at most): the Panda's wrist would come within the 1 cm margin
    of the table; the keyframe program says so on the grasp's `grasp_at` rows."""
    folder = tmp_path / "panda_side_grasp"
    shutil.copytree(MODELS / "panda_side_grasp", folder)
    shutil.copytree(MODELS / "domains" / "blocks_side", tmp_path / "domains" / "blocks_side")
    refinement = tmp_path / "domains" / "blocks_side" / "refinement.yaml"
    text = refinement.read_text()
    assert text.count(DECLARED) == 1
    refinement.write_text(text.replace(DECLARED, f"side: {{height: {height}}}"))
    result = lgp.solve(lgp.load(folder))
    assert result.status == "infeasible", result.reason
    assert "k1.pick(panda,b1,table).grasp_at" in result.reason, result.reason


def test_the_cli_solves_its_skeleton_and_the_outside_recheck_passes(tmp_path: Path) -> None:
    """`lgp solve models/panda_side_grasp --skeleton skeletons/panda_side_grasp.yaml --json`;
    `python tests/outside/recheck.py` on it finds nothing; with the hold's declared range moved
    off the grasp it finds the grasp outside it."""
    out = tmp_path / "out.json"
    skeleton = REPO / "skeletons" / "panda_side_grasp.yaml"
    run = lgp_cli("solve", MODELS / "panda_side_grasp", "--skeleton", skeleton, "--json", out)
    assert run.returncode == 0, run.stdout + run.stderr
    data = json.loads(out.read_text())
    assert data["grasps"] == {"side": {"height": [-0.8, 0.8]}, "top": {"depth": None}}
    (hold,) = data["objects"]["b1"]["held"]
    assert hold["grasp"] == "side" and hold["frame_height"] == pytest.approx([-0.028, 0.028])
    check = subprocess.run([sys.executable, str(RECHECK), str(out)], check=False, capture_output=True,
                           text=True, timeout=120)
    assert check.returncode == 0 and check.stdout.strip() == "ok", check.stdout + check.stderr
    moved = copy.deepcopy(data)
    moved["objects"]["b1"]["held"][0]["frame_height"] = [-0.0175, 0.0175]
    problems = recheck(moved)
    assert len(problems) == 1 and "outside the declared [-17.5, +17.5] mm" in problems[0], problems


@pytest.mark.parametrize("name, kind, span", [("panda_cylinder_side", "side", (-0.032, 0.032)),
                                              ("panda_cylinder_top", "top", (0.01, 0.03))])
def test_a_standing_cylinder_is_grasped_at_a_free_offset(loaded, solved, name: str, kind: str,
                                                         span: tuple[float, float]) -> None:  # type: ignore
    """From the side (any azimuth: no face row; a height within ±0.8 of 4 cm) and from the top
    (any angle; 1 to 3 cm below its top face): solved, certified, and re-checked outside."""
    problem, result = loaded(DATA / name), solved(DATA / name)
    assert result.status == "solved", result.reason
    data = result_dict(problem, result)
    (hold,) = data["objects"]["c1"]["held"]
    assert hold["grasp"] == kind and hold["frame_height"] == pytest.approx(list(span))
    assert recheck(data) == []
    traj = result.best.trajectory
    k = traj.keyframes[1]
    poser = Poser(problem.world)
    poser.update(traj.q[k])
    local = np.linalg.inv(traj.frames["c1"][k]) @ poser.gripper("panda")
    assert span[0] - 1e-6 <= local[2, 3] <= span[1] + 1e-6
    assert abs(local[2, 2]) < 1e-6 if kind == "side" else local[2, 2] < -0.99  # z_g level; z_g down
