"""Safe YAML reading with line numbers for error messages."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from lgp.errors import InputError


class YamlDoc:
    """A YAML mapping read safely, that can say on which line a key path sits."""

    def __init__(self, path: str | Path) -> None:
        self.path = str(path)
        try:
            text = Path(path).read_text()
        except FileNotFoundError:
            raise InputError(self.path, "file not found") from None
        except OSError as e:
            raise InputError(self.path, f"cannot read: {e.strerror}") from None
        try:
            self.data = yaml.safe_load(text) or {}
            self._root = yaml.compose(text)
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None)
            problem = getattr(e, "problem", None) or str(e).splitlines()[0]
            raise InputError(self.path, f"YAML syntax error: {problem}", mark.line + 1 if mark else None) from None
        if not isinstance(self.data, dict):
            raise InputError(self.path, "expected a mapping of keys at the top level", 1)

    def line(self, *keys: str | int) -> int | None:
        """1-based line of the value at `keys` (or of the deepest prefix that exists)."""
        node, line = self._root, None
        for key in keys:
            child = _child(node, key)
            if child is None:
                break
            node, line = child, child.start_mark.line + 1
        return line

    def error(self, message: str, *keys: str | int) -> InputError:
        where = ".".join(str(k) for k in keys)
        return InputError(self.path, f"{where}: {message}" if where else message, self.line(*keys))


def _child(node: Any, key: str | int) -> Any:
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            if k.value == key:
                return v
    if isinstance(node, yaml.SequenceNode) and isinstance(key, int) and key < len(node.value):
        return node.value[key]
    return None
