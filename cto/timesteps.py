"""Time-step parametrisations (§3.4) by kind: each returns the row h (1, N) of step lengths.

``fixed``: a constant h. ``free_common``: one decision variable shared by every step, with
bounds. ``free_duration``: the total duration T is free and h = T / N. ``paired``: one
variable per step with eq. (35), h_{2j−1} + h_{2j} = h_{2j+1} + h_{2j+2}, so contact can make
or break inside a pair while pairs keep a common length. Kinds that need extra constraints
return them too, so the transcription never special-cases a time-step kind.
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

    h: float = field(metadata=check(exclusive_minimum=0.0, per_step=True))

    def step_range(self, steps: int) -> tuple[float, float]:
        """The least and the largest step length (s) this allows on ``steps`` steps (:mod:`cto.lint`)."""
        return self.h, self.h


def fixed(layout: Layout, N: int, p: FixedParams) -> TimeGrid:
    return TimeGrid(h=ca.SX(ca.DM.ones(1, N) * p.h), guess=np.full(N, p.h))


@dataclass(frozen=True, kw_only=True)
class FreeCommonParams:
    """One free step length for all steps, h_min ≤ h ≤ h_max (s), started at ``guess``."""

    h_min: float = field(metadata=check(exclusive_minimum=0.0, per_step=True))
    h_max: float = field(metadata=check(exclusive_minimum=0.0, per_step=True))
    guess: float = field(metadata=check(exclusive_minimum=0.0, per_step=True))

    def step_range(self, steps: int) -> tuple[float, float]:
        """The least and the largest step length (s) this allows (:mod:`cto.lint`)."""
        return self.h_min, self.h_max


def free_common(layout: Layout, N: int, p: FreeCommonParams) -> TimeGrid:
    h = layout.add("h", 1, 1, lower=p.h_min, upper=p.h_max, scale=p.guess, guess=p.guess)
    return TimeGrid(h=ca.repmat(h, 1, N), guess=np.full(N, p.guess))


def validate_free_common(p: FreeCommonParams, ctx: Context, where: Where) -> None:
    _check_interval(p.h_min, p.h_max, p.guess, "h_min", "h_max", where)


@dataclass(frozen=True, kw_only=True)
class FreeDurationParams:
    """Total duration T_min ≤ T ≤ T_max (s), equal steps h = T / N, started at ``guess``."""

    T_min: float = field(metadata=check(exclusive_minimum=0.0))
    T_max: float = field(metadata=check(exclusive_minimum=0.0))
    guess: float = field(metadata=check(exclusive_minimum=0.0))

    def step_range(self, steps: int) -> tuple[float, float]:
        """The least and the largest step length (s) this allows on ``steps`` steps (:mod:`cto.lint`)."""
        return self.T_min / steps, self.T_max / steps


def free_duration(layout: Layout, N: int, p: FreeDurationParams) -> TimeGrid:
    T = layout.add("duration", 1, 1, lower=p.T_min, upper=p.T_max, scale=p.guess, guess=p.guess)
    return TimeGrid(h=ca.repmat(T / N, 1, N), guess=np.full(N, p.guess / N))


def validate_free_duration(p: FreeDurationParams, ctx: Context, where: Where) -> None:
    _check_interval(p.T_min, p.T_max, p.guess, "T_min", "T_max", where)


def paired(layout: Layout, N: int, p: FreeCommonParams) -> TimeGrid:
    h = layout.add("h", 1, N, lower=p.h_min, upper=p.h_max, scale=p.guess, guess=p.guess)
    # eq. (35) with 1-based steps: h[2j-1] + h[2j] = h[2j+1] + h[2j+2], j = 1..floor((N-3)/2)
    rows = [h[2 * j - 2] + h[2 * j - 1] - h[2 * j] - h[2 * j + 1] for j in range(1, (N - 3) // 2 + 1)]
    n = len(rows)
    return TimeGrid(h=h, guess=np.full(N, p.guess), g=ca.vertcat(*rows) if rows else ca.SX(0, 1), lbg=np.zeros(n), ubg=np.zeros(n))


def _check_interval(lo: float, hi: float, guess: float, lo_name: str, hi_name: str, where: Where) -> None:
    if lo > hi:
        raise SpecError(where.source, where.key_path, f"impossible bounds: {lo_name} {lo:g} > {hi_name} {hi:g}")
    if not lo <= guess <= hi:
        raise where.key("guess").error(f"must lie in [{lo_name}, {hi_name}] = [{lo:g}, {hi:g}], got {guess:g}")


TIME_STEPS.register("fixed")(Kind(FixedParams, fixed))
TIME_STEPS.register("free_common")(Kind(FreeCommonParams, free_common, validate_free_common))
TIME_STEPS.register("free_duration")(Kind(FreeDurationParams, free_duration, validate_free_duration))
TIME_STEPS.register("paired")(Kind(FreeCommonParams, paired, validate_free_common))
