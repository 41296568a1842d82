"""Issue 4's problems solved by the tree search alone (no skeleton file), certified. The
solves with the default options are the session's (`solved`, tests/conftest.py), shared with
the outside re-check and the manipulation tests."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from cli_in_process import lgp_cli

MODELS = Path(__file__).resolve().parents[2] / "models"


@pytest.mark.parametrize("name, needs", [
    ("panda_tower3", 6),
    ("panda_nonmonotonic", 4),
    ("panda_handover", 3),
    pytest.param("panda_ceiling", 6, marks=pytest.mark.slow),
    pytest.param("panda_tower5", 10, marks=pytest.mark.slow),
])
def test_found_by_search_and_certified(solved, name: str, needs: int) -> None:  # type: ignore[no-untyped-def]
    result = solved(name)
    assert result.status == "solved", result.reason
    best = result.best
    assert best.certificate.ok and len(best.skeleton) == needs
    assert result.search["first_s"] is not None and result.search["dropped"] == 0


def test_nonmonotonic_prunes_the_shortest_plan_and_moves_b2_first(solved) -> None:  # type: ignore[no-untyped-def]
    result = solved("panda_nonmonotonic")
    first = result.candidates[-1]
    assert str(first.skeleton) == "pick(panda,b1,table) ; place(panda,b1,spot)"
    assert first.status == "infeasible" and first.failed_action == 1
    assert str(result.best.skeleton).startswith("pick(panda,b2,spot) ; place(panda,b2,table)")
    assert result.search["pruned"] >= 1


def test_handover_is_needed_and_found(solved) -> None:  # type: ignore[no-untyped-def]
    result = solved("panda_handover")
    assert [a.name for a in result.best.skeleton.actions] == ["pick", "handover", "place"]
    refuted = [str(c.skeleton) for c in result.candidates if c.status == "infeasible"]
    assert refuted and all("handover" not in s for s in refuted)


@pytest.mark.slow
def test_top_k_3_on_the_nonmonotonic_problem_lists_the_refuted_shortest_skeleton(tmp_path: Path) -> None:
    out = tmp_path / "r.json"
    proc = lgp_cli("solve", MODELS / "panda_nonmonotonic", "--top-k", "3", "--json", out, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    data = json.loads(out.read_text())
    solved = [c for c in data["candidates"] if c["status"] == "solved"]
    failed = [c for c in data["candidates"] if c["status"] != "solved"]
    assert len(solved) == 3 and [c["cost"] for c in solved] == sorted(c["cost"] for c in solved)
    assert failed[0]["skeleton"] == [["pick", "panda", "b1", "table"], ["place", "panda", "b1", "spot"]]
    assert failed[0]["failed_action"] == 1 and "keyframes infeasible at action 2" in failed[0]["reason"]
    assert "candidate" in proc.stdout
    assert "keyframes infeasible at action 2 (place(panda,b1,spot))" in proc.stdout
    assert data["search"]["skeletons"] >= 4 and data["search"]["first_s"] <= data["search"]["best_s"]
