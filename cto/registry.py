"""Registries of named implementations: one per extension point that a problem file picks by
name (cost, constraint, time-step, initial-guess and passive element kinds, surface kinds,
contact conditions, integrators, friction models, complementarity forms), and the lints'.

An implementation is registered as ``REGISTRY.register(name)(implementation)`` (or as a
decorator, as the lints are). Costs, constraints, surface kinds and passive elements have a
module per kind (the two CoM tracking costs share one), which their package's ``__init__``
imports, so importing the package registers them; the small families (integrators, contact
conditions, friction models, forms, time steps, guesses) register theirs at the end of the one
module that defines them. An unknown name is reported with the list of known ones.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Iterator, Sequence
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
    return f"unknown {what} {name!r} ({did_you_mean(name, known)}known: {', '.join(known)})"


def not_one_of_message(name: str, what: str, known: Sequence[str], owner: str = "") -> str:
    """``'fot_left' is not a link of walker (did you mean 'foot_left'? links: world, torso, ...)``;
    without ``owner``: ``'kne' is not a joint (did you mean 'knee'? known: ...)``."""
    listing = f"{what}s" if owner else "known"
    of = f" of {owner}" if owner else ""
    return f"{name!r} is not a {what}{of} ({did_you_mean(name, known)}{listing}: {', '.join(known)})"


def did_you_mean(name: str, known: Sequence[str]) -> str:
    """``"did you mean 'effort'? "`` for the closest of ``known`` (difflib ratio ≥ 0.6), else ``""``."""
    close = difflib.get_close_matches(str(name), [str(k) for k in known], n=1)
    return f"did you mean {close[0]!r}? " if close else ""
