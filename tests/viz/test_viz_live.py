"""show/close: a live meshcat server per view, stopped again; its static HTML matches write_html's."""

from __future__ import annotations

import base64
import json
import re
import signal
import subprocess
import sys
import time
import urllib.request
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from lgp.viz import close, show, write_html
from lgp.viz.recording import embedded_commands

Servers = Callable[[], list[Any]]


def test_show_starts_and_close_stops_a_server(point_result: dict[str, Any], meshcat_servers: Servers,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    vis = show(point_result)
    try:
        assert vis.url().startswith("http://127.0.0.1:")
        assert vis.url() in capsys.readouterr().out
        assert len(meshcat_servers()) == 1
        again = show(point_result, vis=vis)  # reuses the server, clears the scene
        assert again is vis and len(meshcat_servers()) == 1
    finally:
        close(vis)
    assert meshcat_servers() == []
    close(vis)  # a second close is harmless


def test_server_scene_matches_the_standalone_file(point_result: dict[str, Any], tmp_path: Path) -> None:
    """meshcat's own Visualizer.static_html() holds the same commands as write_html's page."""
    import umsgpack

    vis = show(point_result, grid=False)
    try:
        served = vis.static_html()
    finally:
        close(vis)
    blobs = re.findall(r'data:application/octet-binary;base64,([A-Za-z0-9+/=]+)"', served)
    theirs = [umsgpack.unpackb(base64.b64decode(b)) for b in blobs]
    ours = embedded_commands(write_html(point_result, tmp_path / "p.html", grid=False).read_text())

    def summary(commands: list[dict[str, Any]]) -> set[tuple[str, str]]:
        out = {(c["type"], c["path"]) for c in commands if c["type"] != "set_animation"}
        return out | {("animate", a["path"]) for c in commands if c["type"] == "set_animation"
                      for a in c["animations"]}

    assert summary(ours) == summary(theirs)
    assert len(summary(ours)) > 5


def test_show_a_result_prints_its_actions(seed_lab: tuple[Any, Any], meshcat_servers: Servers,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    problem, result = seed_lab
    vis = show(result, problem=problem)
    try:
        out = capsys.readouterr().out
        assert "seed_lab: solved, cost" in out
        assert "  0.00-  1.00 s  1/2  pick(r, box, table)" in out and "2/2  place(r, box, shelf)" in out
    finally:
        close(vis)
    assert meshcat_servers() == []


def _lines_until(proc: subprocess.Popen[str], marker: str, timeout_s: float) -> list[str]:
    """stdout lines of `proc` up to the one containing `marker` (all of them if it exits first)."""
    lines: list[str] = []
    deadline = time.monotonic() + timeout_s
    assert proc.stdout is not None
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line:
            break
        lines.append(line)
        if marker in line:
            break
    return lines


def test_lgp_show_serves_until_ctrl_c(point_result: dict[str, Any], tmp_path: Path) -> None:
    path = tmp_path / "result.json"
    path.write_text(json.dumps(point_result))
    proc = subprocess.Popen([sys.executable, "-m", "lgp.cli", "show", str(path)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        lines = _lines_until(proc, "until Ctrl-C", 60)
        urls = [w for line in lines for w in line.split() if w.startswith("http://127.0.0.1:")]
        assert urls, lines
        with urllib.request.urlopen(urls[0], timeout=10) as page:  # the live viewer answers
            assert b"meshcat" in page.read().lower()
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=30) == 0, proc.stderr.read() if proc.stderr else ""
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    with pytest.raises(OSError):  # its meshcat server stopped with it
        urllib.request.urlopen(urls[0], timeout=5)


def test_lgp_show_of_a_result_without_trajectory(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from lgp.cli import main

    path = tmp_path / "failed.json"
    path.write_text(json.dumps({"problem": "p", "status": "infeasible", "skeleton": None}))
    assert main(["show", str(path)]) == 2
    assert capsys.readouterr().err.strip() == (f"lgp: error: {path}: result 'p' (status 'infeasible') "
                                               "has no trajectory to show")


def test_live_outcome_of_a_failure(seed_lab: tuple[Any, Any], meshcat_servers: Servers,
                                   capsys: pytest.CaptureFixture[str]) -> None:
    """`lgp solve --show` of an unsolved problem: the best failed attempt, or a line saying why nothing."""
    import dataclasses

    from lgp.viz.outcome import live_outcome

    problem, result = seed_lab
    attempt = dataclasses.replace(result.best, status="uncertified", reason="certificate limits")
    failed = dataclasses.replace(result, status="infeasible", best=None, candidates=[attempt])
    vis = live_outcome(problem, failed)
    try:
        assert "live view of a failed attempt: pick(r,box,table) ; place(r,box,shelf): uncertified" \
            in capsys.readouterr().out
    finally:
        close(vis)
    assert live_outcome(problem, dataclasses.replace(failed, candidates=[])) is None
    assert "no live view: no skeleton was refined" in capsys.readouterr().out
    assert meshcat_servers() == []
