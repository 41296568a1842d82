"""The handover skeleton solved and certified (about 6 s, once per session: `refined`,
tests/conftest.py), checked independently with Pinocchio and coal; the two-action skeletons
without a handover refuted at the keyframe program; the result JSON for both robots (what
`lgp solve --json` writes) and the CLI's exit code for a refuted skeleton."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from cli_in_process import lgp_cli
from handover_helpers import PROBLEM, REPO, write_skeleton

import lgp
from lgp.geometry.distance import signed_distance
from lgp.refinement.keyframes import Hand, grasp_residuals
from lgp.verify.certificate import handover_grasps
from lgp.verify.motion import Poser


@pytest.fixture(scope="module")
def solved(refined):  # type: ignore[no-untyped-def]
    """The handover skeleton (skeletons/panda_handover.yaml) solved; read-only."""
    return refined("panda_handover")


def _grasp_ok(problem, robot: str, kind: str, gripper: np.ndarray, frame: np.ndarray) -> bool:  # type: ignore
    r = problem.world.robots[robot]
    r_rel, p_rel = frame[:3, :3].T @ gripper[:3, :3], frame[:3, :3].T @ (gripper[:3, 3] - frame[:3, 3])
    hand = Hand(r.spec.grasp_depth, r.max_open, problem.refinement.grasps, bool(r.finger_idx))  # as declared
    rows = grasp_residuals(kind, r_rel, p_rel, problem.scene.body("b1"), hand)
    return all(((np.ravel(v) >= np.asarray(lo) - 1e-4) & (np.ravel(v) <= np.asarray(hi) + 1e-4)).all()
               for _, v, lo, hi in rows)


def test_handover_is_solved_and_certified(solved) -> None:  # type: ignore[no-untyped-def]
    assert solved.status == "solved", solved.reason
    cert = solved.best.certificate
    assert cert.ok, cert.summary()
    assert [c.name for c in cert.checks] == ["well-formed", "fluents", "handovers", "modes", "limits",
                                             "collisions"]


def test_both_hands_grasp_at_the_handover_and_b_alone_after(handover, solved) -> None:  # type: ignore
    """Pinocchio FK: at keyframe 2, a's top grasp and b's side grasp hold; at keyframe 3 the box
    rests in the goal region; after the handover it moves rigidly with b's gripper."""
    problem = handover[0]
    traj = solved.best.trajectory
    poser = Poser(problem.world)
    k2, k3 = traj.keyframes[2], traj.keyframes[3]
    poser.update(traj.q[k2])
    box = traj.frames["b1"]
    assert _grasp_ok(problem, "a", "top", poser.gripper("a"), box[k2])
    assert _grasp_ok(problem, "b", "side", poser.gripper("b"), box[k2])
    rel = np.linalg.inv(poser.gripper("b")) @ box[k2]
    for i in range(k2, k3 + 1):
        poser.update(traj.q[i])
        assert np.abs(poser.gripper("b") @ rel - box[i]).max() < 1e-6, i
    x, y, z = box[k3][:3, 3]
    assert 0.4 <= x <= 0.55 and 1.25 <= y <= 1.4 and z == pytest.approx(0.1, abs=1e-4)


def test_robots_keep_the_margin_at_every_path_point(handover, solved) -> None:  # type: ignore
    problem = handover[0]
    world, margin = problem.world, problem.scene.options.margin
    poser = Poser(world)
    closest = np.inf
    for q in solved.best.trajectory.q[1:]:
        poser.update(q)
        for la in world.links("a"):
            ha = poser.link("a", la[2])
            for lb in world.links("b"):
                hb = poser.link("b", lb[2])
                d = signed_distance(world.shapes[la], (ha[:3, :3], ha[:3, 3]),
                                    world.shapes[lb], (hb[:3, :3], hb[:3, 3]))
                closest = min(closest, float(d.d))
    assert margin - 1e-4 <= closest < 0.2  # the arms do come close at the handover


def test_certificate_fails_when_the_giver_lets_go_early(handover, solved) -> None:  # type: ignore
    """a's arm back at its start pose at the handover keyframe: the handovers check fails."""
    problem, _, switches, _ = handover
    traj = solved.best.trajectory
    q = traj.q.copy()
    q[traj.keyframes[2], problem.world.q_slices["a"]] = problem.world.robots["a"].q_start
    check = handover_grasps(problem.world, replace(traj, q=q), switches, problem.tolerances)
    assert not check.ok and "a no longer grasps b1" in check.detail


@pytest.mark.parametrize("robot", ["a", "b"])
def test_one_robot_cannot_do_it_alone(handover, tmp_path: Path, robot: str) -> None:  # type: ignore
    """pick(r) ; place(r, goal) is a valid symbolic plan for either robot, but no configuration
    reaches both the box and the goal (a) or the box at all (b): the keyframe program says so."""
    problem = handover[0]
    path = write_skeleton(tmp_path / "short.yaml", f"pick {robot} b1 table_a", f"place {robot} b1 goal")
    skeleton = lgp.read_skeleton(path, problem)
    sol = lgp.refine(problem, skeleton)
    assert sol.status == "infeasible" and sol.reason.startswith("keyframes infeasible"), sol.reason
    assert "path" not in sol.stages


def test_result_json_of_the_handover_lists_both_robots(handover, solved, tmp_path: Path) -> None:  # type: ignore
    """The JSON `lgp solve --skeleton skeletons/panda_handover.yaml --json` writes (the CLI's
    `--skeleton` and `--json` are tested on the tower, tests/manipulation/test_manip_cli.py)."""
    from lgp.io.result_json import result_dict, write_result

    out = tmp_path / "h.json"
    write_result(out, result_dict(handover[0], solved, lgp.SolveOptions()))
    data = json.loads(out.read_text())
    assert data["status"] == "solved" and data["certified"]
    assert data["skeleton"] == [["pick", "a", "b1", "table_a"], ["handover", "a", "b", "b1"],
                                ["place", "b", "b1", "goal"]]
    robots = data["robots"]
    assert set(robots) == {"a", "b"}
    assert robots["b"]["base"] == [0.0, 1.2, 0.0, 0.0, 0.0, 0.0, 1.0]
    assert all(r["model"] == "panda" and r["gripper"] == "panda_hand_tcp" for r in robots.values())
    assert len(data["joint_names"]) == 18 and data["joint_names"][9] == "b/panda_joint1"


def test_cli_reports_the_short_skeleton_infeasible(tmp_path: Path) -> None:
    path = write_skeleton(tmp_path / "short.yaml", "pick a b1 table_a", "place a b1 goal")
    proc = lgp_cli("solve", PROBLEM, "--skeleton", path, cwd=REPO)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr and "keyframes infeasible" in proc.stdout
