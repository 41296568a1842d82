"""A solved trajectory: joint values and object frames at every path point, with its modes."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lgp.modes.modes import Mode


@dataclass
class Trajectory:
    """`q[i]` (nq,) and `frames[b][i]` (4x4 world pose) at time `t[i]` [s]; keyframe k is path
    point `keyframes[k]` and mode `modes[k]` holds from keyframe k to k+1 (the last holds at the end)."""

    t: np.ndarray
    q: np.ndarray
    frames: dict[str, np.ndarray]
    keyframes: list[int]
    modes: list[Mode]

    def frames_at(self, i: int) -> dict[str, np.ndarray]:
        return {b: f[i] for b, f in self.frames.items()}

    def segment_of(self, i: int) -> int:
        """The segment the step from path point i to i+1 belongs to."""
        return int(np.searchsorted(self.keyframes, i, side="right") - 1)
