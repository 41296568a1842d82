"""One home for every tolerance of a problem [m, rad]: the trajectory program, the start check
and the certificate all read these, so what the program aims at and what the certificate
accepts cannot disagree.

The program aims at the exact relation (bodies touching at distance 0, a stacked box on the
axis of the one below) and keeps `margin` from obstacles; the certificate accepts up to the
tolerance and reports the clearance achieved beside the margin.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Tolerances:
    """contact: penetration any two bodies may show [m] (a joint-space step into a contact
    dips a few tenths of a millimetre between check points);
    touch: a gap that still counts as contact: a pad on the object it grips, an object on its
    support, a suction tool on its face [m];
    stack: how far a stacked object's centre may lie off the axis of the one below [m];
    tilt: how far a resting object may lean from its support's normal [rad];
    margin: the clearance the program keeps between robots and obstacles [m] (the scene's);
    joint: how far past a joint limit a value may be [rad or m];
    configuration: how far a robot's joints may be from a named configuration it is `at`
    [rad or m, max-norm] (refinement.yaml's `configuration_tolerance`)."""

    contact: float = 5e-4
    touch: float = 1e-3
    stack: float = 5e-3
    tilt: float = float(np.deg2rad(1.0))
    margin: float = 0.02
    joint: float = 1e-6
    configuration: float = 1e-3
