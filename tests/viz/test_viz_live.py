"""show/close: a live meshcat server per view, stopped again; its static HTML matches write_html's."""

from __future__ import annotations

import base64
import re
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
