"""`lgp batch --scheduler ADDRESS`: the same batch on a real Dask cluster on loopback.

A `dask scheduler` and two `dask worker` processes (one thread each, no nanny, so a worker
that dies stays dead) on 127.0.0.1, started for this module and stopped after it. The
scheduler gives up on a task after its first worker death (allowed-failures 0) so the dead
worker test takes one death, not four. The batch process writes the records, as locally.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from cli_in_process import lgp_cli

from lgp.batch.worker import CRASH_ENV

distributed = pytest.importorskip("distributed")

REPO = Path(__file__).resolve().parents[2]
LAB = str(REPO / "models" / "seed_lab")
RELAY = str(REPO / "models" / "planar2r_relay")


def _stop(process: subprocess.Popen) -> None:
    """End a process this module started: SIGTERM, then SIGKILL if it lingers."""
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(5)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


@pytest.fixture(scope="module")
def scheduler(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """The address of a scheduler on loopback with two single-thread workers registered."""
    folder = tmp_path_factory.mktemp("dask")
    info = folder / "scheduler.json"
    env = {k: v for k, v in os.environ.items() if k != CRASH_ENV}
    env["DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES"] = "0"
    log = (folder / "dask.log").open("w")
    started = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler",
                                 "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                 "--scheduler-file", str(info), "--idle-timeout", "300"],
                                cwd=folder, env=env, stdout=log, stderr=log)]
    try:
        deadline = time.monotonic() + 60
        while not info.is_file() or not info.read_text().strip().endswith("}"):
            alive = started[0].poll() is None and time.monotonic() < deadline
            assert alive, (folder / "dask.log").read_text()
            time.sleep(0.1)
        address = json.loads(info.read_text())["address"]
        started += [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", address,
                                      "--nthreads", "1", "--no-nanny", "--no-dashboard",
                                      "--host", "127.0.0.1"],
                                     cwd=folder, env=env, stdout=log, stderr=log) for _ in range(2)]
        with distributed.Client(address, timeout=30) as client:
            client.wait_for_workers(2, timeout=60)
        yield address
    finally:
        for process in reversed(started):
            _stop(process)
        log.close()


def test_a_batch_on_the_cluster_gives_the_records_of_a_local_one(scheduler: str, tmp_path: Path) -> None:
    local = lgp_cli("batch", LAB, RELAY, "--jobs", "2", "--out", "local.jsonl", cwd=tmp_path)
    remote = lgp_cli("batch", LAB, RELAY, "--scheduler", scheduler, "--out", "dask.jsonl", cwd=tmp_path)
    assert local.returncode == remote.returncode == 0, remote.stderr
    assert "2/2 solved (0 already in dask.jsonl, 0 errors)" in remote.stdout
    assert f"Dask scheduler {scheduler}: 2 workers" in remote.stderr

    def answers(name: str) -> dict:
        lines = [json.loads(line) for line in (tmp_path / name).read_text().splitlines()]
        assert len(lines) == 2
        return {d["path"]: (d["status"], d["skeleton"], d["certified"], d["seed"]) for d in lines}

    assert answers("dask.jsonl") == answers("local.jsonl")
    again = lgp_cli("batch", LAB, RELAY, "--scheduler", scheduler, "--out", "dask.jsonl", cwd=tmp_path)
    assert again.returncode == 0 and "0/0 solved (2 already in dask.jsonl" in again.stdout


def test_a_task_that_kills_its_dask_worker_is_an_error_record(scheduler: str, tmp_path: Path,
                                                              monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(CRASH_ENV, "planar2r_relay")  # test-only: its worker process exits at once
    proc = lgp_cli("batch", LAB, RELAY, "--scheduler", scheduler, "--out", "r.jsonl", cwd=tmp_path)
    assert proc.returncode == 1 and "1/2 solved (0 already in r.jsonl, 1 errors)" in proc.stdout
    by_path = {d["path"]: d for d in map(json.loads, (tmp_path / "r.jsonl").read_text().splitlines())}
    assert by_path[LAB]["status"] == "solved"
    assert by_path[RELAY]["status"] == "error" and "KilledWorker" in by_path[RELAY]["reason"]
