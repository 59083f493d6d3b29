"""Registries of named implementations (contact geometries, costs, constraints, ...).

Adding a kind is one module that decorates its implementation with ``@REGISTRY.register``;
unknown kinds are reported with the list of known ones.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Iterator
from typing import Generic, TypeVar

T = TypeVar("T")


class Registry(Generic[T]):
    """A name → implementation map with helpful lookup errors."""

    def __init__(self, what: str) -> None:
        self.what = what
        self._items: dict[str, T] = {}

    def register(self, name: str) -> Callable[[T], T]:
        def add(item: T) -> T:
            if name in self._items:
                raise ValueError(f"{self.what} {name!r} registered twice")
            self._items[name] = item
            return item

        return add

    def names(self) -> list[str]:
        return sorted(self._items)

    def __contains__(self, name: object) -> bool:
        return name in self._items

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())

    def get(self, name: str) -> T:
        """The implementation of ``name``; raises ``KeyError`` with a readable message."""
        if name not in self._items:
            raise KeyError(unknown_name_message(self.what, name, self.names()))
        return self._items[name]


def unknown_name_message(what: str, name: str, known: list[str]) -> str:
    """``unknown cost kind 'efort' (did you mean 'effort'? known: effort, velocity)``."""
    close = difflib.get_close_matches(name, known, n=1)
    hint = f"did you mean {close[0]!r}? " if close else ""
    return f"unknown {what} {name!r} ({hint}known: {', '.join(known)})"
