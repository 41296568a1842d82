"""The error the viewer raises for a result dict it cannot draw."""

from __future__ import annotations

from lgp.errors import LgpError


class VizError(LgpError):
    """A result dict lacks what a view needs, or names a robot/mesh that cannot be loaded."""
