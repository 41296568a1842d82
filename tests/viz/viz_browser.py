"""Headless Chromium for the viewer tests: a screenshot and the DOM of a page after its scripts ran.

WebGL needs a software GL in a headless browser: `--use-angle=swiftshader` with
`--enable-unsafe-swiftshader` (newer Chromium no longer falls back to SwiftShader by itself).
Chromium occasionally hangs at exit here: a run that takes longer than `TIMEOUT_S` is killed (its
own process group) and retried once.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

#: the screenshot size [px] and the virtual time [ms] the page runs before it is taken (meshcat's
#: animation clock runs on real time: pages are shown paused at a time, see `render`)
WIDTH, HEIGHT, BUDGET_MS = 1000, 700, 3000
TIMEOUT_S = 45
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
         "--enable-unsafe-swiftshader", "--hide-scrollbars", "--no-first-run", "--disable-extensions")
#: where screenshots go for a person to look at (ignored by git)
SCREENSHOTS = Path(__file__).resolve().parent / "screenshots"


@dataclass(frozen=True)
class Rendered:
    """The screenshot (H, W, 3) uint8 of a page, where it was saved, and the page's DOM after its scripts."""

    pixels: np.ndarray
    png: Path
    dom: str


def chromium_or_skip() -> str:
    """The chromium executable; without one the test is skipped, or fails under CI (env CI set)."""
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if exe is None:
        if os.environ.get("CI"):
            pytest.fail("chromium is missing under CI: apt-get install -y --no-install-recommends chromium")
        pytest.skip("chromium is not installed (Debian: apt-get install -y chromium)")
    return exe


def render(exe: str, page: Path, png: Path, at: float | None = None) -> Rendered:
    """Open `page` in headless Chromium (paused at trajectory time `at` [s] if given: ``page#t=at``),
    save its screenshot as `png` and return it with the DOM."""
    from PIL import Image

    png.parent.mkdir(parents=True, exist_ok=True)
    for attempt in range(2):
        with tempfile.TemporaryDirectory() as profile:
            cmd = [exe, *FLAGS, f"--user-data-dir={profile}", f"--window-size={WIDTH},{HEIGHT}",
                   f"--virtual-time-budget={BUDGET_MS}", f"--screenshot={png}", "--dump-dom",
                   page.resolve().as_uri() + ("" if at is None else f"#t={at}")]
            dom = _run(cmd)
        if dom is not None:
            break
        if attempt == 1:
            pytest.fail(f"chromium did not finish within {TIMEOUT_S} s, twice: {' '.join(cmd)}")
    assert png.is_file(), f"chromium wrote no screenshot: {' '.join(cmd)}"
    return Rendered(np.asarray(Image.open(png).convert("RGB")), png, dom)


def _run(cmd: list[str]) -> str | None:
    """stdout of `cmd`, or None when it timed out (then its process group is killed)."""
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                            start_new_session=True)
    try:
        out, _ = proc.communicate(timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        return None
    assert proc.returncode == 0, f"chromium exited with {proc.returncode}: {' '.join(cmd)}"
    return out


def hue_pixels(pixels: np.ndarray, color: int, tol_deg: float = 8.0, min_saturation: float = 0.25) -> int:
    """How many pixels have the hue of `color` (0xRRGGBB) within `tol_deg` and are coloured at all:
    Phong shading scales a surface's brightness but keeps its hue."""
    import matplotlib.colors as mc

    hsv = mc.rgb_to_hsv(pixels.astype(float) / 255.0)
    dh = np.abs(hsv[..., 0] * 360.0 - hue_deg(color))
    near = np.minimum(dh, 360.0 - dh) <= tol_deg
    return int(np.count_nonzero(near & (hsv[..., 1] >= min_saturation) & (hsv[..., 2] >= 0.15)))


def hue_deg(color: int) -> float:
    """The hue [deg] of `color` (0xRRGGBB)."""
    import matplotlib.colors as mc

    rgb = np.array([(color >> 16) & 255, (color >> 8) & 255, color & 255], dtype=float) / 255.0
    return float(mc.rgb_to_hsv(rgb)[0] * 360.0)
