"""A result in a live meshcat viewer (a local server and its browser page), for notebooks and `lgp show`."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any


def show(result: Any, open_browser: bool = False, *, problem: Any = None, vis: Any = None, grid: bool = True,
         speed: float = 1.0) -> Any:
    """Draw and animate `result` in `vis` (default: a new local meshcat server) and return the Visualizer.

    `result` is a result dict, or a `Result`/`Solution` with the `problem` it solves (see
    lgp.viz.sources). Prints the viewer's URL and the time each action starts (meshcat's server
    page has no room for captions); `open_browser` also opens it. Reuse a visualizer across calls by
    passing it as `vis` (its scene is cleared first); stop a server `show` started with `close`.
    In a notebook, `vis.jupyter_cell()` embeds the live view.
    """
    import meshcat

    from lgp.viz.captions import timetable
    from lgp.viz.draw import draw_animated
    from lgp.viz.scene_view import scene_view
    from lgp.viz.sources import result_data

    view = scene_view(result_data(result, problem))  # fail before starting a server
    if vis is None:
        vis = meshcat.Visualizer()  # prints the URL
    else:
        vis.delete()
        print(f"meshcat viewer: {vis.url()}")
    draw_animated(vis, view, grid=grid, speed=speed)
    print(view.headline)
    for line in timetable(view.steps, speed):
        print(f"  {line}")
    if open_browser:
        vis.open()
    return vis


def show_file(path: str | Path, open_browser: bool = False, speed: float = 1.0) -> Any:
    """`show` the result JSON at `path` (lgp solve --json); InputError naming the file when it cannot
    be read or holds nothing to show."""
    from lgp.errors import InputError
    from lgp.io.result_read import read_result
    from lgp.viz.errors import VizError

    data = read_result(path)
    try:
        return show(data, open_browser, speed=speed)
    except VizError as e:
        raise InputError(path, str(e)) from None


def serve(vis: Any) -> None:
    """Keep the viewer of `vis` running until Ctrl-C, then stop its server (meshcat's server lives only
    as long as the process that started it)."""
    try:
        print("showing the viewer until Ctrl-C", flush=True)
        while True:
            time.sleep(3600)
    except KeyboardInterrupt:
        pass
    finally:
        close(vis)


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
