"""Safe, bounded YAML reading with line numbers for error messages.

A file is read within its size cap (lgp.input_files), parsed once by libyaml's event parser
(PyYAML's pure-Python one where libyaml is absent) and composed here, where aliases are refused
(a "billion laughs" file of nested aliases expands to gigabytes wherever the data is walked)
and nesting is bounded (Python's recursion would end in a RecursionError first).
"""

from __future__ import annotations

import reprlib
import textwrap
from pathlib import Path
from typing import Any

import yaml
from yaml.composer import Composer
from yaml.events import AliasEvent, MappingStartEvent, SequenceStartEvent

from lgp.errors import InputError
from lgp.input_files import MAX_YAML_BYTES, MAX_YAML_DEPTH, read_text

_Parser: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_SHOWN = reprlib.Repr()
_SHOWN.maxstring = _SHOWN.maxother = 40
_SHOWN.maxlist = _SHOWN.maxdict = 6
_SHOWN.maxlevel = 2


def shown(value: Any) -> str:
    """A short one-line repr of a YAML value for a message (long or nested values cut with ...)."""
    return " ".join(_SHOWN.repr(value).split())


class _Refused(Exception):
    """Raised inside the composer; turned into an InputError with the file's path."""

    def __init__(self, message: str, mark: Any) -> None:
        super().__init__(message)
        self.line = mark.line + 1 if mark is not None else None


class _BoundedLoader(Composer, _Parser):
    """libyaml's events, composed in Python: no aliases, no repeated keys, at most MAX_YAML_DEPTH levels."""

    def __init__(self, text: str) -> None:
        _Parser.__init__(self, text)
        Composer.__init__(self)
        self.depth = 0

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(AliasEvent):
            event = self.peek_event()
            raise _Refused(f"YAML alias *{event.anchor} (lgp does not expand aliases: write the value out)",
                           event.start_mark)
        if not self.check_event(SequenceStartEvent, MappingStartEvent):  # libyaml matches exact classes
            return super().compose_node(parent, index)
        self.depth += 1
        if self.depth > MAX_YAML_DEPTH:
            raise _Refused(f"YAML nested more than {MAX_YAML_DEPTH} levels deep",
                           self.peek_event().start_mark)
        try:
            node = super().compose_node(parent, index)
        finally:
            self.depth -= 1
        if isinstance(node, yaml.MappingNode):
            _refuse_repeated_keys(node)
        return node

    def construct_object(self, node: Any, deep: bool = False) -> Any:
        try:
            return super().construct_object(node, deep)
        except (ValueError, OverflowError, TypeError) as e:  # a tagged scalar PyYAML cannot construct
            raise _Refused(f"YAML value cannot be read: {textwrap.shorten(str(e), 100)}",
                           node.start_mark) from None


def _refuse_repeated_keys(node: Any) -> None:
    """YAML keys are unique; PyYAML would keep the last value and drop the rest without a word."""
    seen: dict[str, int] = {}
    for key, _ in node.value:
        if isinstance(key, yaml.ScalarNode):
            if key.value in seen:
                raise _Refused(f"key {shown(key.value)} repeated (first on line {seen[key.value]})",
                               key.start_mark)
            seen[key.value] = key.start_mark.line + 1


def parse(path: str, text: str) -> tuple[Any, Any]:
    """(data, root node) of a YAML text; InputError naming `path` and the line on any failure."""
    loader = _BoundedLoader(text)
    try:
        root = loader.get_single_node()
        return (None if root is None else loader.construct_document(root)), root
    except _Refused as e:
        raise InputError(path, str(e), e.line) from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise InputError(path, f"YAML syntax error: {' '.join(str(problem).split())}",
                         mark.line + 1 if mark else None) from None
    finally:
        loader.dispose()


class YamlDoc:
    """A YAML mapping read safely within its cap, that can say on which line a key path sits."""

    def __init__(self, path: str | Path) -> None:
        self.path = str(path)
        data, self._root = parse(self.path, read_text(path, MAX_YAML_BYTES, "YAML"))
        self.data: dict[Any, Any] = {} if data is None else data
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
        """An InputError at the line of `keys`, the message prefixed with their dotted path, on one line."""
        where = ".".join(_key_text(k) for k in keys)
        text = " ".join(f"{where}: {message}".split()) if where else " ".join(message.split())
        return InputError(self.path, text, self.line(*keys))


def _key_text(key: str | int) -> str:
    """A key as written in a dotted path: plain names as they are, anything else quoted and cut."""
    text = str(key)
    return text if text.replace("_", "").replace("-", "").isalnum() and len(text) <= 60 else shown(key)


def _child(node: Any, key: str | int) -> Any:
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            if isinstance(k, yaml.ScalarNode) and k.value == str(key):
                return v
    if isinstance(node, yaml.SequenceNode) and isinstance(key, int) and 0 <= key < len(node.value):
        return node.value[key]
    return None
