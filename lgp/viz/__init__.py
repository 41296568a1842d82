"""Meshcat views of a solver result: a self-contained HTML animation, or a live view.

    from lgp.viz import close, show, write_html
    write_html(result, "out/seed_lab.html", problem=problem)   # one file, opens offline in any browser
    vis = show(result, problem=problem)                        # live view in a local meshcat server
    close(vis)                                                 # stop that server

`result` is a `Result` of `lgp.solve` or a `Solution` (with the `problem` they solve), or a result
dict (lgp.io.result_json, e.g. read from `lgp solve --json`: no problem needed). The view draws the
robots (a marker on the gripper of one too small to see), the objects, the supports (the goal ones
green), frames the task with the camera, and captions the action under way (lgp.viz.captions). The
drawable content itself is `lgp.viz.scene_view.scene_view(result_dict)`. Nothing else in lgp but the
CLI imports this package, and importing it loads neither meshcat nor pinocchio: the names below are
resolved on first use.
"""

from __future__ import annotations

from typing import Any

__all__ = ["close", "show", "write_html"]


def __getattr__(name: str) -> Any:
    if name == "write_html":
        from lgp.viz.html_file import write_html

        return write_html
    if name in ("show", "close"):
        from lgp.viz import live

        return getattr(live, name)
    raise AttributeError(f"module 'lgp.viz' has no attribute {name!r}")
