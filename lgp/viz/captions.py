"""Captions of a result: a headline (problem, status) and the action of each trajectory segment.

meshcat has no text API. The standalone HTML shows the captions in an overlay <div> that a small
script updates from meshcat's animation clock (`viewer.animator.time`): plain DOM text, crisp at any
zoom, fixed on the screen whatever the camera does, and needing nothing from the network. (A text
texture in the scene would turn with the scene and blur when small; meshcat's server, which the live
viewer uses, forwards scene commands only, so the live viewer prints the same lines instead.)
"""

from __future__ import annotations

import html
import json
import math
from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Step:
    """Action `label` moves the scene from `start` to `end` [s of trajectory time]."""

    start: float
    end: float
    label: str


def action_steps(result: dict[str, Any], t: np.ndarray) -> tuple[Step, ...]:
    """One Step per action of ``result["skeleton"]``: action k spans path points keyframes[k]..[k+1]
    (keyframe 0 is the start); none when the skeleton and the keyframes do not match."""
    skeleton = result.get("skeleton") or []
    keyframes = (result.get("trajectory") or {}).get("keyframes") or []
    if not skeleton or len(keyframes) != len(skeleton) + 1 or not all(0 <= k < len(t) for k in keyframes):
        return ()
    n = len(skeleton)
    return tuple(Step(float(t[keyframes[k]]), float(t[keyframes[k + 1]]), f"{k + 1}/{n}  {action_text(a)}")
                 for k, a in enumerate(skeleton))


def action_text(action: list[Any]) -> str:
    """``["pick", "r", "box", "table"]`` as ``pick(r, box, table)``."""
    name, *args = [str(a) for a in action]
    return f"{name}({', '.join(args)})"


def headline(result: dict[str, Any]) -> str:
    """What the view shows: the problem, its status, and the cost or the failed attempt."""
    out = f"{result.get('problem', 'lgp')}: {result.get('status', '?')}"
    if result.get("attempt"):
        return f"{out}; a failed attempt: {result['attempt']}"
    cost = result.get("cost")
    if isinstance(cost, (int, float)) and math.isfinite(cost):
        out += f", cost {cost:.4g}"
    return out + (", certified" if result.get("certified") else "")


def timetable(steps: tuple[Step, ...], speed: float = 1.0) -> list[str]:
    """One line per step, ``"  0.00-  1.00 s  1/2  pick(r, box, table)"`` at playback `speed`."""
    return [f"{s.start / speed:6.2f}-{s.end / speed:6.2f} s  {s.label}" for s in steps]


_OVERLAY = """<div id="lgp-caption"><div id="lgp-headline">{headline}</div><div id="lgp-action"></div></div>
<style>
#lgp-caption {{ position: absolute; top: 10px; left: 10px; max-width: 60vw; padding: 6px 10px;
  font: 15px/1.45 sans-serif; color: #fff; background: rgba(0, 0, 0, 0.6); border-radius: 4px;
  pointer-events: none; }}
#lgp-action {{ font-size: 20px; font-weight: bold; }}
</style>
<script>
(function () {{
  var steps = {steps}, speed = {speed};
  var action = document.getElementById("lgp-action");
  function label(t) {{
    if (steps.length === 0) return "";
    if (t >= steps[steps.length - 1].end) return "done: " + steps.length + " actions";
    for (var i = steps.length - 1; i >= 0; i--) if (t >= steps[i].start) return steps[i].label;
    return steps[0].label;
  }}
  function update() {{
    var t = viewer.animator.time * speed + {t0};
    var text = label(t);
    if (action.textContent !== text) action.textContent = text;
    requestAnimationFrame(update);
  }}
  var at = /[#&]t=([0-9.]+)/.exec(location.hash);  // page.html#t=1.5: paused at 1.5 s of the trajectory
  if (at) {{
    var clip = Math.max(0, (parseFloat(at[1]) - {t0}) / speed);
    viewer.animator.pause();
    viewer.animator.seek(clip);
    viewer.animator.display_progress(clip);
  }}
  update();
}})();
</script>
"""


def caption_overlay(steps: tuple[Step, ...], title: str, t0: float, speed: float = 1.0) -> str:
    """The overlay <div> and its script for a standalone meshcat page; `t0` [s] is the trajectory's
    first time, where the animation clock starts at 0, and `speed` the playback speed. Opened as
    ``page.html#t=T``, the page shows the scene paused at trajectory time T [s]."""
    rows = [{"start": s.start, "end": s.end, "label": s.label} for s in steps]
    return _OVERLAY.format(headline=html.escape(title), steps=json.dumps(rows).replace("</", "<\\/"),
                           speed=float(speed), t0=float(t0))
