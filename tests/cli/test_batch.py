"""`lgp batch`: one JSON line per problem as it ends; a rerun skips what is in the file; a
broken problem is an error line, not the end of the batch."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
LAB = str(REPO / "models" / "seed_lab")
BLOCKED = str(REPO / "tests" / "search" / "data" / "lab_blocked")


def batch(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "lgp.cli", "batch", *args], capture_output=True, text=True,
                          cwd=cwd, check=False, timeout=600)


def test_batch_appends_one_line_per_problem_and_a_rerun_skips_them(tmp_path: Path) -> None:
    out = tmp_path / "r.jsonl"
    missing = str(tmp_path / "nowhere")
    proc = batch(LAB, BLOCKED, missing, "--jobs", "2", "--out", str(out), cwd=tmp_path)
    assert proc.returncode == 1  # the missing problem is an error
    lines = [json.loads(line) for line in out.read_text().splitlines()]
    by_path = {d["path"]: d for d in lines}
    assert set(by_path) == {LAB, BLOCKED, missing}
    assert by_path[LAB]["status"] == by_path[BLOCKED]["status"] == "solved"
    assert by_path[LAB]["certified"] and by_path[LAB]["objects"]["box"]["frames"]
    assert by_path[missing]["status"] == "error" and "no such file" in by_path[missing]["reason"]
    assert "2/3 solved" in proc.stdout
    again = batch(LAB, BLOCKED, "--out", str(out), cwd=tmp_path)
    assert again.returncode == 0 and "0/0 solved, 2 already in" in again.stdout
    assert len(out.read_text().splitlines()) == 3
