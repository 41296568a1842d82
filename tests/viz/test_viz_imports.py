"""Importing lgp or lgp.viz loads neither meshcat nor pinocchio."""

from __future__ import annotations

import subprocess
import sys


def test_imports_are_cheap() -> None:
    code = ("import sys, lgp; assert 'lgp.viz' not in sys.modules; import lgp.viz; "
            "print(sorted(m for m in ('meshcat', 'pinocchio', 'zmq') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
