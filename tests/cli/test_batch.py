"""`lgp batch`: one record per problem and seed, never lost, never twice.

What a user relies on: a rerun skips what the file answers; a torn last line (a batch killed
mid-write) is cut away and its problem solved again; a worker that dies is one "error" record,
not the end of the batch; a second batch on the same file stops at once (exit 2) and changes
nothing; `kill -9` mid-batch and a rerun leave exactly one line per problem; `lgp batch models`
finds exactly the bundled problems and says what it skipped. The problems solved are the two
fastest bundled ones (~0.5 s each) and panda_tower4_blocked (~60 s) as the slow one.
Batches run in this process (`lgp.cli.main`), except the one that is killed.
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from cli_in_process import lgp_cli

from lgp.batch.discovery import discover
from lgp.batch.results_file import newest, scan
from lgp.batch.worker import CRASH_ENV

REPO = Path(__file__).resolve().parents[2]
MODELS = REPO / "models"
LAB = str(MODELS / "seed_lab")
RELAY = str(MODELS / "planar2r_relay")
SLOW = str(MODELS / "panda_tower4_blocked")  # ~60 s to its first solution: runs into any short budget


def batch(*args: str | Path, cwd: Path) -> subprocess.CompletedProcess[str]:
    return lgp_cli("batch", *args, cwd=cwd)


def records(out: Path) -> list[dict]:
    """Every line of out as JSON (fails on a line that is not)."""
    return [json.loads(line) for line in out.read_text().splitlines()]


@pytest.fixture(scope="module")
def pair(tmp_path_factory: pytest.TempPathFactory) -> bytes:
    """The results file of one batch of LAB and RELAY (solved once for the module)."""
    folder = tmp_path_factory.mktemp("pair")
    proc = batch(LAB, RELAY, "--jobs", "2", "--out", "r.jsonl", cwd=folder)
    assert proc.returncode == 0, proc.stderr
    assert "2/2 solved (0 already in r.jsonl, 0 errors)" in proc.stdout
    return (folder / "r.jsonl").read_bytes()


def test_one_record_per_problem_and_a_rerun_skips_them(pair: bytes, tmp_path: Path) -> None:
    out = tmp_path / "r.jsonl"
    out.write_bytes(pair)
    by_path = {d["path"]: d for d in records(out)}
    assert set(by_path) == {LAB, RELAY} and len(records(out)) == 2
    assert all(d["status"] == "solved" and d["certified"] and d["seed"] == 0 for d in by_path.values())
    assert by_path[LAB]["objects"]["box"]["frames"] and by_path[LAB]["times"]["keyframes_s"] > 0
    again = batch(LAB, RELAY, "--out", out, cwd=tmp_path)
    assert again.returncode == 0 and "0/0 solved (2 already in" in again.stdout
    assert out.read_bytes() == pair


def test_a_path_that_does_not_exist_is_bad_input(tmp_path: Path) -> None:
    proc = batch(LAB, tmp_path / "nowhere", "--out", "r.jsonl", cwd=tmp_path)
    assert proc.returncode == 2 and "nowhere: no such file or folder" in proc.stderr
    assert not (tmp_path / "r.jsonl").exists()
    bad = batch(LAB, "--jobs", "0", "--out", "r.jsonl", cwd=tmp_path)
    assert bad.returncode == 2 and "--jobs" in bad.stderr


def test_discovery_of_models_finds_exactly_the_bundled_problems() -> None:
    found = discover([str(MODELS)])
    names = [p.name for p in found.problems]
    bundled = {p.parent.name for p in MODELS.glob("*/problem.pddl") if (p.parent / "scene.yaml").is_file()}
    table = (REPO / "README.md").read_text().split("## Bundled problems")[1].split("\n## ")[0]
    readme = set(re.findall(r"^\| `(\w+)` \|", table, re.MULTILINE))
    assert len(names) == len(set(names)) and set(names) == bundled and len(readme) >= 9 and readme <= bundled
    assert {"seed_lab", "panda_tower4_blocked", "gantry_dual", "planar2r_relay_side"} <= bundled
    assert found.messages() == [f"{MODELS}/domains: no problem.pddl below it",
                                f"{MODELS}/robots: no problem.pddl below it",
                                f"{MODELS}/tiny/blocks: problem.pddl but no scene.yaml (a PDDL-only problem)",
                                f"{MODELS}/tiny/lab: problem.pddl but no scene.yaml (a PDDL-only problem)"]
    twice = discover([str(MODELS / "seed_lab"), str(MODELS / "seed_lab" / "problem.pddl"), str(MODELS)])
    assert len(twice.problems) == len(bundled)  # one problem, whichever way it is named


def test_a_folder_without_problems_is_said_and_solves_nothing(tmp_path: Path) -> None:
    proc = batch(MODELS / "robots", MODELS / "domains", "--out", "r.jsonl", cwd=tmp_path)
    assert proc.returncode == 2 and "no problem found" in proc.stderr
    assert f"skipped {MODELS}/robots: no problem.pddl below it" in proc.stderr.splitlines()


def test_a_torn_last_line_is_cut_away_and_its_problem_solved_again(pair: bytes, tmp_path: Path) -> None:
    out = tmp_path / "r.jsonl"
    first, second = pair.splitlines(keepends=True)
    out.write_bytes(first + second[: len(second) // 2])  # killed in the middle of the second write
    torn_path = json.loads(second)["path"]
    proc = batch(LAB, RELAY, "--out", out, cwd=tmp_path)
    assert "repaired a torn last line (cut off mid-record)" in proc.stderr
    assert proc.returncode == 0 and "1/1 solved (1 already in" in proc.stdout
    lines = records(out)
    assert [d["path"] for d in lines] == [json.loads(first)["path"], torn_path]
    assert out.read_bytes().startswith(first) and out.read_bytes().endswith(b"\n")


def test_scan_tells_a_torn_last_line_from_a_bad_line_before_it(tmp_path: Path) -> None:
    out = tmp_path / "r.jsonl"
    good = b'{"path": "/p", "status": "solved"}\n'
    out.write_bytes(good + b"garbage\n" + good + good.rstrip(b"\n"))  # complete JSON, no newline yet
    found = scan(out)
    assert found.torn == "no newline at its end" and found.bad_lines == (2,)
    assert found.intact_bytes == 2 * len(good) + len(b"garbage\n") and len(found.records) == 2
    out.write_bytes(good + b'{"path": "/q"}\n')  # valid JSON, but no record: not kept either
    assert scan(out).torn == "not a JSON record" and scan(out).intact_bytes == len(good)
    newer = b'{"path": "/p", "status": "error", "seed": 0}\n'
    out.write_bytes(good + newer)
    assert newest(scan(out).records)[("/p", 0)]["status"] == "error"  # the newest record wins


def test_a_dead_worker_is_an_error_record_and_the_batch_goes_on(tmp_path: Path,
                                                                monkeypatch: pytest.MonkeyPatch) -> None:
    out = tmp_path / "r.jsonl"
    monkeypatch.setenv(CRASH_ENV, "seed_lab:SIGSEGV")  # test-only: the worker of seed_lab segfaults
    proc = batch(LAB, RELAY, "--jobs", "2", "--out", "r.jsonl", cwd=tmp_path)
    assert proc.returncode == 1 and "1/2 solved (0 already in r.jsonl, 1 errors)" in proc.stdout
    assert "seed_lab (seed 0): worker killed by SIGSEGV; solving it once more" in proc.stderr
    by_path = {d["path"]: d for d in records(out)}
    assert by_path[RELAY]["status"] == "solved"
    assert by_path[LAB]["status"] == "error"
    assert by_path[LAB]["reason"] == "worker killed by SIGSEGV (2 times, no result)"
    monkeypatch.delenv(CRASH_ENV)
    rerun = batch(LAB, RELAY, "--out", "r.jsonl", cwd=tmp_path)
    assert rerun.returncode == 1 and "0/0 solved (2 already in" in rerun.stdout
    assert "1 error; --retry-failed solves error and budget again" in rerun.stdout
    retry = batch(LAB, RELAY, "--retry-failed", "--out", "r.jsonl", cwd=tmp_path)
    assert retry.returncode == 0 and "1/1 solved (1 already in r.jsonl, 0 errors)" in retry.stdout
    lines = records(out)
    assert len(lines) == 3 and newest(lines)[(LAB, 0)]["status"] == "solved"


def _descendants(pid: int) -> set[int]:
    """Every process below pid, from /proc (children, their children, ...)."""
    parents: dict[int, int] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        parents[int(stat.parent.name)] = int(fields[1])
    below, todo = set(), [pid]
    while todo:
        p = todo.pop()
        kids = {c for c, pp in parents.items() if pp == p}
        below |= kids
        todo += kids
    return below


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def test_a_second_batch_is_refused_and_kill_9_then_rerun_leaves_one_line_each(tmp_path: Path) -> None:
    out = tmp_path / "r.jsonl"
    env = {k: v for k, v in os.environ.items() if k != CRASH_ENV}
    cmd = [sys.executable, "-m", "lgp.cli", "batch", RELAY, SLOW, "--budget", "120", "--jobs", "2",
           "--out", str(out)]
    first = subprocess.Popen(cmd, cwd=tmp_path, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    workers: set[int] = set()
    try:
        deadline = time.monotonic() + 60
        while not out.is_file() or out.read_bytes().count(b"\n") < 1:  # RELAY is done, SLOW runs
            assert first.poll() is None and time.monotonic() < deadline, \
                "the batch ended before its slow problem"
            time.sleep(0.05)
        before = out.read_bytes()
        second = batch(RELAY, SLOW, "--out", out, cwd=tmp_path)
        assert second.returncode == 2 and out.read_bytes() == before
        assert [line for line in second.stderr.splitlines() if "locked" in line] == [
            (f"lgp: error: {out}: locked by another batch writing to it "
             "(wait for it, or choose another --out)")]
        workers = _descendants(first.pid)
        assert workers, "the batch runs its problems in processes of its own"
        first.send_signal(signal.SIGKILL)
        first.wait(10)
        deadline = time.monotonic() + 5
        while any(_alive(p) for p in workers):  # the workers notice and exit: no orphan solves on
            assert time.monotonic() < deadline, "workers outlived the batch"
            time.sleep(0.05)
    finally:  # whatever failed: leave no process of this test behind
        first.kill()
        first.wait()
        for pid in workers:
            if _alive(pid):
                os.kill(pid, signal.SIGKILL)
    assert out.read_bytes() == before and [d["path"] for d in records(out)] == [RELAY]
    rerun = batch(RELAY, SLOW, "--budget", "0.2", "--out", out, cwd=tmp_path)
    assert rerun.returncode == 1 and "0/1 solved (1 already in" in rerun.stdout
    assert sorted(d["path"] for d in records(out)) == sorted([RELAY, SLOW])  # one line per problem
    assert newest(records(out))[(SLOW, 0)]["status"] == "budget"
