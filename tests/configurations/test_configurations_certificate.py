"""The certificate judges `at(r, c)` on its own: Φ(q) contains it iff max|q_r − c| ≤ the declared
configuration tolerance, and s_k ⊆ Φ(q_k) at every keyframe. A trajectory whose keyframe misses
its configuration is refused naming the fluent; so is it by the outside re-check
(tests/outside/recheck.py, no lgp), run on the result JSON."""

from __future__ import annotations

import copy
import dataclasses
import importlib.util
import json
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import pytest

import lgp
from lgp.io.result_json import result_dict, write_result
from lgp.verify.abstraction import configuration_problem
from lgp.verify.certificate import certify

from .conftest import replace_once

RECHECK = Path(__file__).resolve().parents[1] / "outside" / "recheck.py"


def recheck_module() -> ModuleType:
    """tests/outside/recheck.py, imported from its file (it is a standalone script)."""
    spec = importlib.util.spec_from_file_location("recheck", RECHECK)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("recheck", module)  # its dataclasses look their module up
    spec.loader.exec_module(sys.modules["recheck"])
    return sys.modules["recheck"]


def certified_with(problem: Any, sol: Any, q: np.ndarray) -> Any:
    """The certificate of `sol`'s trajectory with joint values `q` instead."""
    switches, _ = problem.modes(sol.skeleton)
    traj = dataclasses.replace(sol.trajectory, q=q)
    return certify(problem.world, problem.refinement, traj, list(sol.skeleton.states), switches,
                   problem.tolerances)


def moved_keyframe(sol: Any, k: int, joint: int, by: float) -> np.ndarray:
    q = sol.trajectory.q.copy()
    q[sol.trajectory.keyframes[k], joint] += by
    return q


def test_phi_holds_within_the_tolerance_and_not_beyond(loaded) -> None:  # type: ignore[no-untyped-def]
    problem = loaded("seed_problem1")
    tol = problem.tolerances
    assert tol.configuration == 0.001  # refinement.yaml's configuration_tolerance
    q1 = np.array(problem.scene.configurations["arm"]["q1"])
    assert configuration_problem(problem.world, "arm", "q1", q1 + [0.9e-3, -0.9e-3], tol) is None
    why = configuration_problem(problem.world, "arm", "q1", q1 + [0.0, 1.1e-3], tol)
    assert why is not None and why.startswith("j2 is 1.0011, q1 has 1: 0.0011 off"), why


def test_a_keyframe_twice_the_tolerance_off_is_refused_naming_the_fluent(loaded, solved) -> None:  # type: ignore[no-untyped-def]
    problem, sol = loaded("seed_problem1"), solved("seed_problem1").best
    tol = problem.tolerances.configuration
    cert = certified_with(problem, sol, moved_keyframe(sol, 2, 1, 2 * tol))
    assert [c.name for c in cert.failures()] == ["fluents"], cert.summary()
    point = sol.trajectory.keyframes[2]
    assert cert.failures()[0].detail.startswith(
        f"keyframe 2 (point {point}): at(arm,q2) not true geometrically: j2 is 5.002"), cert.summary()
    assert certified_with(problem, sol, moved_keyframe(sol, 2, 1, tol / 2)).ok  # within: still certified


def test_the_final_home_of_the_panda_is_judged_too(loaded, solved) -> None:  # type: ignore[no-untyped-def]
    problem, sol = loaded("panda_home"), solved("panda_home").best
    cert = certified_with(problem, sol, moved_keyframe(sol, 3, 0, 2 * problem.tolerances.configuration))
    assert [c.name for c in cert.failures()] == ["fluents"], cert.summary()
    assert "keyframe 3" in cert.failures()[0].detail and "at(panda,home)" in cert.failures()[0].detail


def test_the_declared_tolerance_is_the_judge(copied: Callable[[str], Path], solved) -> None:  # type: ignore[no-untyped-def]
    """2 mrad off is refused under 1 mrad and certified under a declared 5 mrad."""
    folder = copied("seed_problem1")
    replace_once(folder.parent / "domains" / "moves" / "refinement.yaml", "configuration_tolerance: 0.001",
                 "configuration_tolerance: 0.005")
    problem, sol = lgp.load(folder), solved("seed_problem1").best
    assert problem.tolerances.configuration == 0.005
    assert certified_with(problem, sol, moved_keyframe(sol, 2, 1, 2e-3)).ok


@pytest.mark.parametrize("name", ["seed_problem1", "panda_home"])
def test_the_outside_recheck_passes_the_result_json(loaded, solved, tmp_path: Path, name: str) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "out.json"
    write_result(out, result_dict(loaded(name), solved(name), lgp.SolveOptions()))
    data = json.loads(out.read_text())
    assert data["tolerances"]["configuration"] == 0.001
    assert data["trajectory"]["at"][-1] == [[data["skeleton"][-1][1], data["skeleton"][-1][-1]]]
    robot = next(iter(data["configurations"]))
    assert len(data["configurations"][robot][data["trajectory"]["at"][0][0][1]]) == len(data["joint_names"])
    proc = subprocess.run([sys.executable, str(RECHECK), str(out)], capture_output=True, text=True,
                          timeout=120, check=False)
    assert proc.returncode == 0 and proc.stdout.strip() == "ok", proc.stdout + proc.stderr


def test_the_outside_recheck_refuses_a_keyframe_off_its_configuration(loaded, solved) -> None:  # type: ignore[no-untyped-def]
    data = copy.deepcopy(result_dict(loaded("seed_problem1"), solved("seed_problem1"), lgp.SolveOptions()))
    p = data["trajectory"]["keyframes"][2]
    data["trajectory"]["q"][p][1] += 2e-3
    problems = recheck_module().recheck(data)
    assert problems == [(f"keyframe 2 (point {p}): arm is not at q2: joint 1 is 5.002000, q2 has 5.000000 "
                         "(0.002 > 0.001)")], problems
