"""What the runs of every stage share: how a run ends when it is not solved (out of time, a
memory cap: its infeasibility says nothing), the seeded noise on its starts, and the joint
values and object frames a solved program holds."""

from __future__ import annotations

import zlib

import numpy as np

from lgp.geometry.world import World
from lgp.logic.skeletons import Skeleton
from lgp.modes.modes import Mode
from lgp.modes.trajectory import Trajectory
from lgp.refinement.nlp import MEMORY_CAP, NlpResult
from lgp.refinement.program import Program
from lgp.resources import LimitHit

#: IPOPT statuses that mean the time ran out, not that the program is infeasible
OUT_OF_TIME = ("Maximum_WallTime_Exceeded", "Maximum_CpuTime_Exceeded")
#: statuses of a run a limit stopped (time or memory): its infeasibility says nothing
STOPPED = OUT_OF_TIME + (MEMORY_CAP,)
#: noise [rad or m] on warm starts, and on a failed keyframe program's retries (measured on
#: tower-5's keyframes: from 0.01 again, 2 of 3 retries stay in the infeasible basin; from 0.1, none)
WARM_NOISE, RETRY_NOISE = 0.01, 0.1


def failure_status(result: NlpResult) -> str:
    """What a failed stage makes of its skeleton: budget if the time ran out, capped if the
    memory did, else infeasible."""
    if result.status in OUT_OF_TIME:
        return "budget"
    return "capped" if result.status == MEMORY_CAP else "infeasible"


def stopped(hit: LimitHit, x: np.ndarray) -> NlpResult:
    """The result of a stage that a limit stopped before IPOPT ran."""
    status = MEMORY_CAP if hit.kind == "memory" else OUT_OF_TIME[0]
    return NlpResult(False, status, 0, float("nan"), float("inf"), "", 0.0, x)


def skeleton_rng(skeleton: Skeleton, seed: int, attempt: int = 0) -> np.random.Generator:
    """Noise that depends on the seed and the skeleton only, not on the search order."""
    key = [seed, zlib.crc32(str(skeleton).encode())]
    return np.random.default_rng(key + [attempt] if attempt else key)


def decode(program: Program, x: np.ndarray, modes: list[Mode]) -> Trajectory:
    """Joint values and object frames at every path point of a solved program."""
    q = program.q_of(x)
    outs = program.frames(x) if program.objects else []
    outs = [outs] if len(program.objects) == 1 else outs
    frames = {}
    for name, cols in zip(program.objects, outs):
        cols = np.array(cols)
        h = np.tile(np.eye(4), (cols.shape[1], 1, 1))
        h[:, :3, :3] = cols[:9].T.reshape(-1, 3, 3).transpose(0, 2, 1)
        h[:, :3, 3] = cols[9:].T
        frames[name] = h
    t = np.arange(program.layout.points) / program.layout.steps
    return Trajectory(t, q, frames, program.layout.keyframes(), modes)


def perturbed(world: World, x: np.ndarray, rng: np.random.Generator,
               scale: float = WARM_NOISE) -> np.ndarray:
    """Seeded noise on the free points (breaks the symmetry of straight lines through
    obstacle centres), clipped to the joint limits."""
    noise = rng.normal(scale=scale, size=x.shape)
    noise[: world.nq] = 0.0
    lo, hi = world.limits()
    points = x.size // world.nq
    return np.clip(x + noise, np.tile(lo, points), np.tile(hi, points))
