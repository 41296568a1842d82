"""A result dict as one self-contained HTML file: the scene and its animation, viewable offline."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from lgp.viz.errors import VizError


def write_html(result: dict[str, Any], path: str | Path, *, grid: bool = True, speed: float = 1.0) -> Path:
    """Write the animated scene of `result` to `path` (parents created) and return the path.

    No meshcat server is started. `grid` shows meshcat's floor grid; `speed` scales playback
    (1 = the trajectory's real times [s]). Raises VizError when `result` has no trajectory.
    """
    from meshcat import Visualizer

    from lgp.viz.draw import draw_animated
    from lgp.viz.recording import RecordingWindow, external_references, standalone_html
    from lgp.viz.scene_view import scene_view

    view = scene_view(result)
    window = RecordingWindow()
    draw_animated(Visualizer(window=window), view, grid=grid, speed=speed)
    page = standalone_html(window.commands, title=f"lgp: {view.problem}")
    if external_references(page):
        raise VizError(f"meshcat's viewer now loads external resources: {external_references(page)[:3]}")
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(page, encoding="utf-8")
    return out
