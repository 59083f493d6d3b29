"""Time-step parametrisations (§3.4) by kind: each returns the row h (1, N) of step lengths.

``fixed``: a constant h. ``free_common``: one decision variable shared by every step, with
bounds. Kinds that need extra constraints return them too, so the transcription never
special-cases a time-step kind.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from cto.errors import SpecError
from cto.kinds import Context, Kind
from cto.nlp import Layout
from cto.registry import Registry
from cto.spec.parse import Where, check


@dataclass(frozen=True)
class TimeGrid:
    """Step lengths (1, N), their initial guess (N,), and extra rows lbg ≤ g ≤ ubg."""

    h: ca.SX
    guess: np.ndarray
    g: ca.SX = field(default_factory=lambda: ca.SX(0, 1))
    lbg: np.ndarray = field(default_factory=lambda: np.zeros(0))
    ubg: np.ndarray = field(default_factory=lambda: np.zeros(0))


TimeStepBuild = Callable[[Layout, int, object], TimeGrid]
TIME_STEPS: Registry[Kind[TimeStepBuild]] = Registry("time-step kind")


@dataclass(frozen=True, kw_only=True)
class FixedParams:
    """A fixed step ``h`` (s)."""

    h: float = field(metadata=check(exclusive_minimum=0.0))


def fixed(layout: Layout, N: int, p: FixedParams) -> TimeGrid:
    return TimeGrid(h=ca.SX(ca.DM.ones(1, N) * p.h), guess=np.full(N, p.h))


@dataclass(frozen=True, kw_only=True)
class FreeCommonParams:
    """One free step length for all steps, h_min ≤ h ≤ h_max (s), started at ``guess``."""

    h_min: float = field(metadata=check(exclusive_minimum=0.0))
    h_max: float = field(metadata=check(exclusive_minimum=0.0))
    guess: float = field(metadata=check(exclusive_minimum=0.0))


def free_common(layout: Layout, N: int, p: FreeCommonParams) -> TimeGrid:
    h = layout.add("h", 1, 1, lower=p.h_min, upper=p.h_max, scale=p.guess, guess=p.guess)
    return TimeGrid(h=ca.repmat(h, 1, N), guess=np.full(N, p.guess))


def validate_free_common(p: FreeCommonParams, ctx: Context, where: Where) -> None:
    if p.h_min > p.h_max:
        raise SpecError(where.source, where.key_path, f"impossible bounds: h_min {p.h_min:g} > h_max {p.h_max:g}")
    if not p.h_min <= p.guess <= p.h_max:
        raise where.key("guess").error(f"must lie in [h_min, h_max] = [{p.h_min:g}, {p.h_max:g}], got {p.guess:g}")


TIME_STEPS.register("fixed")(Kind(FixedParams, fixed))
TIME_STEPS.register("free_common")(Kind(FreeCommonParams, free_common, validate_free_common))
