"""The PDDL type hierarchy: a forest of types under the root type `object`.

t ⊑ u (t is a subtype of u) iff u = t, u = object, or u is reached from t by following parents.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from functools import cached_property

ROOT = "object"


@dataclass(frozen=True)
class TypeHierarchy:
    """parents: (type, parent type) pairs; a type without a listed parent is a child of `object`."""

    parents: tuple[tuple[str, str], ...] = ()

    @classmethod
    def from_mapping(cls, parents: Mapping[str, str | None]) -> TypeHierarchy:
        """Build from {type: parent or None}; None and `object` both mean a child of the root."""
        pairs = ((t, p or ROOT) for t, p in parents.items() if t != ROOT)
        return cls(tuple(sorted(pairs)))

    @property
    def types(self) -> frozenset[str]:
        """Every declared type, including the root `object` and every parent mentioned."""
        return frozenset([ROOT, *(t for pair in self.parents for t in pair)])

    @cached_property
    def _parent_of(self) -> Mapping[str, str]:
        return dict(self.parents)

    def ancestors(self, type_name: str) -> Iterator[str]:
        """type_name, its parent, ..., up to and including `object` (stops on a cycle)."""
        parent_of = self._parent_of
        seen: set[str] = set()
        current: str | None = type_name
        while current is not None and current not in seen:
            seen.add(current)
            yield current
            current = parent_of.get(current, ROOT if current != ROOT else None)

    def is_subtype(self, type_name: str, super_name: str) -> bool:
        """type_name ⊑ super_name."""
        return super_name == ROOT or super_name in self.ancestors(type_name)
