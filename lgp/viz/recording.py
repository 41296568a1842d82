"""Meshcat without a server: a window that records commands, and the standalone HTML replaying them.

`Visualizer(window=RecordingWindow())` accepts every drawing call of a live visualizer; the
packed commands are then embedded in one HTML file together with meshcat's viewer script.
This is what meshcat's server does for `Visualizer.static_html()`, minus the subprocess and its
ports, and with commands replayed synchronously in order (the server emits async `fetch()`es).
"""

from __future__ import annotations

import base64
import html
import re
from functools import lru_cache
from pathlib import Path
from typing import Any

#: `src=` / `href=` / CSS `url(` / `@import` pointing at another host: what a standalone file must not have
EXTERNAL_REFERENCE = re.compile(
    r"""(?:\b(?:src|href)\s*=\s*["']?|url\(\s*["']?|@import\s+["']?)(?:https?:)?//""", re.IGNORECASE)


class RecordingWindow:
    """Stands in for meshcat's ViewerWindow: keeps each command, msgpack-packed, instead of sending it.

    Floats are packed in single precision (meshcat's viewer uses float32 anyway): half the size.
    """

    def __init__(self) -> None:
        self.commands: list[bytes] = []

    def send(self, command: Any) -> None:
        import umsgpack

        self.commands.append(umsgpack.packb(command.lower(), force_float_precision="single"))


@lru_cache(maxsize=1)
def viewer_script() -> str:
    """meshcat's bundled viewer (three.js included), safe to inline in a <script> element."""
    import meshcat

    path = Path(meshcat.__file__).parent / "viewer" / "dist" / "main.min.js"
    return path.read_text(encoding="utf-8").replace("</script", "<\\/script")


_PAGE = """<!DOCTYPE html>
<html>
<head>
<meta charset="utf-8">
<title>{title}</title>
<style>body {{ margin: 0; }} #meshcat-pane {{ width: 100vw; height: 100vh; overflow: hidden; }}</style>
</head>
<body>
<div id="meshcat-pane"></div>
<script>
{viewer}
</script>
<script>
var viewer = new MeshCat.Viewer(document.getElementById("meshcat-pane"));
var lgpCommands = [
{commands}
];
lgpCommands.forEach(function (b64) {{
  var s = atob(b64), bytes = new Uint8Array(s.length);
  for (var i = 0; i < s.length; i++) bytes[i] = s.charCodeAt(i);
  viewer.handle_command_bytearray(bytes);
}});
</script>
{overlay}
</body>
</html>
"""


def standalone_html(commands: list[bytes], title: str = "lgp", overlay: str = "") -> str:
    """One HTML page, with no external resources, that replays `commands` into a meshcat viewer;
    `overlay` (HTML, e.g. lgp.viz.captions.caption_overlay) follows it and may use its `viewer`."""
    packed = ",\n".join(f'"{base64.b64encode(c).decode("ascii")}"' for c in commands)
    return _PAGE.format(title=html.escape(title), viewer=viewer_script(), commands=packed, overlay=overlay)


def external_references(page: str) -> list[str]:
    """The places in `page` that load something from another host (empty for a standalone page)."""
    return [page[max(0, m.start() - 40):m.end() + 40] for m in EXTERNAL_REFERENCE.finditer(page)]


def embedded_commands(page: str) -> list[dict[str, Any]]:
    """The meshcat commands a page from `standalone_html` replays, unpacked (for tests and debugging)."""
    import umsgpack

    block = page.split("var lgpCommands = [", 1)[1].split("];", 1)[0]
    return [umsgpack.unpackb(base64.b64decode(b)) for b in re.findall(r'"([A-Za-z0-9+/=]+)"', block)]
