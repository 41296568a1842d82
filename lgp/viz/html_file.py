"""A result as one self-contained HTML file: the scene, its animation and captions, viewable offline."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from lgp.viz.errors import VizError


def write_html(result: Any, path: str | Path, *, problem: Any = None, grid: bool = True,
               speed: float = 1.0) -> Path:
    """Write the animated scene of `result` to `path` (parents created) and return the path.

    `result` is a result dict (lgp.io.result_json), or a `Result` of `lgp.solve` or a `Solution`
    together with the `problem` they solve (a failed Result shows its best attempt, see
    lgp.viz.sources). No meshcat server is started. `grid` shows meshcat's floor grid; `speed`
    scales playback (1 = the trajectory's real times [s]). A caption names the action under way;
    opened as ``out.html#t=1.5`` the page shows the scene paused at 1.5 s. Raises VizError when
    there is no trajectory to show.
    """
    from meshcat import Visualizer

    from lgp.viz.captions import caption_overlay
    from lgp.viz.draw import draw_animated
    from lgp.viz.recording import RecordingWindow, external_references, standalone_html
    from lgp.viz.scene_view import scene_view
    from lgp.viz.sources import result_data

    view = scene_view(result_data(result, problem))
    window = RecordingWindow()
    draw_animated(Visualizer(window=window), view, grid=grid, speed=speed)
    overlay = caption_overlay(view.steps, view.headline, float(view.t[0]), speed)
    page = standalone_html(window.commands, title=f"lgp: {view.problem}", overlay=overlay)
    if external_references(page):
        raise VizError(f"meshcat's viewer now loads external resources: {external_references(page)[:3]}")
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(page, encoding="utf-8")
    return out
