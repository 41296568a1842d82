"""The seed lab's animation as a user sees it: opened in headless Chromium, its screenshot shows the
robot, the table, the shelf, the disc and the box, and its caption the action under way.

Screenshots land in tests/viz/screenshots/ (ignored by git) for a person to open.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import numpy as np
from viz_browser import SCREENSHOTS, Rendered, chromium_or_skip, hue_deg, hue_pixels, render

from lgp.viz import write_html
from lgp.viz.scene_view import scene_view
from lgp.viz.sources import result_data

#: the fewest pixels of a 1000 x 700 screenshot that count as "visible"
VISIBLE = 150


def _page_without_robots(data: dict[str, Any], path: Path) -> Path:
    """The same page as write_html's, with every robot hidden."""
    from meshcat import Visualizer

    from lgp.viz.captions import caption_overlay
    from lgp.viz.draw import draw_animated
    from lgp.viz.recording import RecordingWindow, standalone_html

    view = scene_view(data)
    window = RecordingWindow()
    vis = Visualizer(window=window)
    draw_animated(vis, view)
    vis["robots"].set_property("visible", False)
    path.write_text(standalone_html(window.commands, overlay=caption_overlay(view.steps, view.headline, 0.0)))
    return path


def _caption(shot: Rendered) -> tuple[str, str]:
    """(headline, action) of the page's caption overlay after its scripts ran."""
    head = re.search(r'<div id="lgp-headline">([^<]*)</div>', shot.dom)
    action = re.search(r'<div id="lgp-action">([^<]*)</div>', shot.dom)
    assert head and action, shot.dom[-2000:]
    return head.group(1), action.group(1)


def test_seed_lab_screenshot_shows_every_body(seed_lab: tuple[Any, Any], tmp_path: Path) -> None:
    exe = chromium_or_skip()
    problem, result = seed_lab
    page = write_html(result, tmp_path / "seed_lab.html", problem=problem)
    end = float(result.best.trajectory.t[-1])
    shot = render(exe, page, SCREENSHOTS / "seed_lab.png", at=end)

    assert shot.pixels.shape == (700, 1000, 3)
    assert len(np.unique(shot.pixels.reshape(-1, 3), axis=0)) > 500, "a blank or flat screenshot"
    assert _caption(shot) == (f"seed_lab: solved, cost {result.best.cost:.4g}, certified", "done: 2 actions")

    view = scene_view(result_data(result, problem))
    names = ("table_top", "shelf_top", "disc", "box")
    colors = {name: view.bodies[f"objects/{name}"].material.color for name in names}
    hues = sorted(hue_deg(c) for c in colors.values())
    assert min(np.diff(hues)) >= 20, f"body hues too close to tell apart: {hues}"
    seen = {name: hue_pixels(shot.pixels, c) for name, c in colors.items()}
    assert all(n >= VISIBLE for n in seen.values()), seen

    bare = render(exe, _page_without_robots(result_data(result, problem), tmp_path / "bare.html"),
                  SCREENSHOTS / "seed_lab_without_robot.png", at=end)
    robot = np.count_nonzero(np.abs(shot.pixels.astype(int) - bare.pixels.astype(int)).sum(axis=2) > 40)
    assert robot >= 800, f"the robot covers only {robot} px"


def test_caption_follows_the_trajectory_time(seed_lab: tuple[Any, Any], tmp_path: Path) -> None:
    """Opened at a time (page.html#t=T), the page pauses there and names the action under way."""
    exe = chromium_or_skip()
    problem, result = seed_lab
    page = write_html(result, tmp_path / "seed_lab.html", problem=problem, speed=2.0)
    keyframes = [float(result.best.trajectory.t[k]) for k in result.best.trajectory.keyframes]
    middle = (keyframes[1] + keyframes[2]) / 2  # during the second action, at any playback speed
    shot = render(exe, page, tmp_path / "middle.png", at=middle)
    assert _caption(shot)[1] == "2/2  place(r, box, shelf)"
