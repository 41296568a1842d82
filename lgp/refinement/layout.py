"""Where the keyframes and the collision check points sit along a trajectory.

A skeleton of T actions with S steps per action has path points q_0 .. q_N, N = T·S; keyframe
k is path point k·S (k = 0 .. T). Segment j runs from keyframe j to keyframe j+1 in mode m_j;
the virtual segment T is the final resting mode m_T at q_N. Check points are the path points
and `substeps` interpolated points inside every step, where collisions are constrained, so
the program does not cut corners between points.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class CheckPoint:
    """q = (1 − alpha) q_i + alpha q_{i+1}; belongs to `segments` (two at a keyframe)."""

    index: int
    alpha: float
    segments: tuple[int, ...]

    @property
    def is_point(self) -> bool:
        return self.alpha == 0.0


@dataclass(frozen=True)
class Layout:
    """Index arithmetic of one trajectory program."""

    actions: int
    steps: int
    substeps: int
    extra: tuple[float, ...] = ()  # more check points, where along the path [points, fractional]

    @property
    def points(self) -> int:
        """N + 1 path points."""
        return self.actions * self.steps + 1

    def keyframe(self, k: int) -> int:
        """Path point index of keyframe k."""
        return k * self.steps

    def keyframes(self) -> list[int]:
        return [self.keyframe(k) for k in range(self.actions + 1)]

    def segments_of_point(self, i: int) -> tuple[int, ...]:
        """The segments path point i belongs to."""
        k, rest = divmod(i, self.steps)
        if rest:
            return (k,)
        return (k,) if k == 0 else (k - 1, k)

    def check_points(self) -> list[CheckPoint]:
        """Every path point, then the interpolated points of every step."""
        pts = [CheckPoint(i, 0.0, self.segments_of_point(i)) for i in range(self.points)]
        for s in range(1, self.substeps + 1):
            alpha = s / (self.substeps + 1)
            pts += [CheckPoint(i, alpha, (i // self.steps,)) for i in range(self.points - 1)]
        uniform = {(c.index, round(c.alpha, 9)) for c in pts}
        for t in self.extra:
            i = min(int(t), self.points - 2)
            if 0 < t - i < 1 and (i, round(t - i, 9)) not in uniform:
                pts.append(CheckPoint(i, t - i, (i // self.steps,)))
        return pts
