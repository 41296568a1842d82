"""A result dict in a live meshcat viewer (a local server and its browser page), for notebooks."""

from __future__ import annotations

from typing import Any


def show(result: dict[str, Any], open_browser: bool = False, *, vis: Any = None, grid: bool = True,
         speed: float = 1.0) -> Any:
    """Draw and animate `result` in `vis` (default: a new local meshcat server) and return the Visualizer.

    Prints the viewer's URL; `open_browser` also opens it. Reuse a visualizer across calls by
    passing it as `vis` (its scene is cleared first); stop a server `show` started with `close`.
    In a notebook, `vis.jupyter_cell()` embeds the live view.
    """
    import meshcat

    from lgp.viz.draw import draw_animated
    from lgp.viz.scene_view import scene_view

    view = scene_view(result)  # fail before starting a server
    if vis is None:
        vis = meshcat.Visualizer()  # prints the URL
    else:
        vis.delete()
        print(f"meshcat viewer: {vis.url()}")
    draw_animated(vis, view, grid=grid, speed=speed)
    if open_browser:
        vis.open()
    return vis


def close(vis: Any) -> None:
    """Disconnect `vis` and stop the meshcat server process it started, if any.

    meshcat 0.3.2's own `Visualizer.close()` raises AttributeError, and its server otherwise
    lives until the Python process exits.
    """
    window = vis.window
    socket = getattr(window, "zmq_socket", None)
    if socket is not None:
        socket.close(linger=0)
    proc = getattr(window, "server_proc", None)
    if proc is None:
        return
    if proc.poll() is None:
        proc.kill()
    proc.wait(timeout=10)
    for pipe in (proc.stdout, proc.stderr):
        if pipe is not None:
            pipe.close()
    window.server_proc = None
