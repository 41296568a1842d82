"""The certificate shares no code with the optimiser it judges: no module of lgp/verify imports
lgp.refinement (or lgp.search, which drives it), directly or through a relative import."""

from __future__ import annotations

import ast
from pathlib import Path

VERIFY = Path(__file__).resolve().parents[2] / "lgp" / "verify"
FORBIDDEN = ("lgp.refinement", "lgp.search", "lgp.solver")


def _imports(path: Path) -> list[str]:
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            out.append(("." * node.level) + (node.module or ""))
    return out


def test_verify_imports_nothing_of_the_optimiser() -> None:
    files = sorted(VERIFY.glob("*.py"))
    assert len(files) >= 8
    bad = [(f.name, m) for f in files for m in _imports(f) if m.startswith(FORBIDDEN) or m.startswith(".")]
    assert bad == []
