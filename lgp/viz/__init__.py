"""Meshcat views of a solver result dict: a self-contained HTML animation, or a live view.

    from lgp.viz import close, show, write_html
    write_html(result, "out/seed_lab.html")      # one file, opens offline in any browser
    vis = show(result)                           # live view in a local meshcat server
    close(vis)                                   # stop that server

The drawable content itself is `lgp.viz.scene_view.scene_view(result)`.  Nothing else in lgp
imports this package, and importing it loads neither meshcat nor pinocchio: the names below
are resolved on first use.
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
