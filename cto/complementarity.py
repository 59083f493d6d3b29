"""Relaxed forms of the complementarity condition 0 ≤ G ⊥ H ≥ 0, by name.

The transcription gives every pair as a slack α (a decision variable with α = G(x) as an
equality row and α ≥ 0 as a bound; eqs. 26–28) and H, which in cto is always a non-negative
decision variable (a force or the sliding-speed slack γ), so it needs no slack of its own.
A form turns (α, H, parameter) into constraint rows and an objective term, elementwise and
vectorised over all pairs and knots. The parameter is an NLP parameter: one NLP is re-solved
along the schedule with warm starts.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import pairwise
from typing import Protocol

import casadi as ca
import numpy as np

from cto.registry import Registry
from cto.spec.parse import Where


@dataclass(frozen=True)
class Rows:
    """Constraint rows lbg ≤ g ≤ ubg and an objective term, from a relaxation form."""

    g: ca.SX
    lbg: np.ndarray
    ubg: np.ndarray
    objective: ca.SX


class Form(Protocol):
    """A relaxation. ``exact_at``: the parameter value whose stage is solved with the active set
    fixed (see :mod:`cto.solver`), with the form's rows released. ``refine_schedule``: the
    default schedule of a grid started from a coarser grid's optimum (:mod:`cto.refine`);
    None: the last value of the problem's schedule."""

    name: str
    parameter: str
    default_schedule: tuple[float, ...]
    exact_at: float | None
    rows_per_pair: int  # constraint rows per pair (each reads α and H), for the size estimate
    refine_schedule: tuple[float, ...] | None

    def rows(self, alpha: ca.SX, H: ca.SX, p: ca.SX) -> Rows: ...

    def band(self, p: float) -> float:
        """The half-width of a switch product's rows |l Δ|/ℓ ≤ band at parameter p (a clutch's
        eq. 42, :mod:`cto.passive.clutch`)."""
        ...

    def check_schedule(self, schedule: tuple[float, ...], where: Where) -> None: ...


FORMS: Registry[Form] = Registry("complementarity form")


@dataclass(frozen=True)
class Relaxed:
    """Anitescu's relaxation with Fletcher's slacks, eqs. (26)–(29): α_i H_i ≤ ε.

    The schedule of ε must be non-increasing and end at ε = 0, where the solution satisfies
    the complementarity conditions exactly (up to solver tolerance).
    """

    name: str = "relaxed"
    parameter: str = "epsilon"
    default_schedule: tuple[float, ...] = (1e-2, 1e-3, 0.0)
    exact_at: float | None = 0.0
    rows_per_pair: int = 1
    # from an exact coarse optimum: one small ε to place the switches between the coarse
    # knots, then the exact stage (measured on the brick, bench/scaling.py)
    refine_schedule: tuple[float, ...] | None = (1e-4, 0.0)

    def rows(self, alpha: ca.SX, H: ca.SX, p: ca.SX) -> Rows:
        g = ca.vec(alpha * H) - p
        n = g.numel()
        return Rows(g=g, lbg=np.full(n, -np.inf), ubg=np.zeros(n), objective=ca.SX(0))

    def band(self, p: float) -> float:
        return p  # |l Δ|/ℓ ≤ ε, as a pair's scaled product

    def check_schedule(self, schedule: tuple[float, ...], where: Where) -> None:
        if not schedule:
            raise where.error("must not be empty")
        if any(e < 0 for e in schedule):
            raise where.error(f"ε must be ≥ 0, got {list(schedule)}")
        if any(b > a for a, b in pairwise(schedule)):
            raise where.error(f"ε must not increase along the schedule, got {list(schedule)}")
        if schedule[-1] != 0:
            raise where.error(f"must end at ε = 0 for a complementarity-exact result, got {list(schedule)}")


@dataclass(frozen=True)
class Penalty:
    """ℓ1 penalty: ρ Σ α_i H_i added to the objective (both factors are ≥ 0 by bounds).

    No complementarity rows; the schedule of ρ must be positive and non-decreasing. Exact
    complementarity is reached only if ρ is large enough; verify reports what was reached.
    """

    name: str = "penalty"
    parameter: str = "rho"
    default_schedule: tuple[float, ...] = (1.0, 10.0, 100.0, 1000.0)
    exact_at: float | None = None
    rows_per_pair: int = 0
    refine_schedule: tuple[float, ...] | None = None

    def rows(self, alpha: ca.SX, H: ca.SX, p: ca.SX) -> Rows:
        return Rows(g=ca.SX(0, 1), lbg=np.zeros(0), ubg=np.zeros(0), objective=p * ca.sum1(ca.vec(alpha * H)))

    def band(self, p: float) -> float:
        return 0.0  # ρ is no width: switch products are held exactly at every stage

    def check_schedule(self, schedule: tuple[float, ...], where: Where) -> None:
        if not schedule:
            raise where.error("must not be empty")
        if any(r <= 0 for r in schedule):
            raise where.error(f"ρ must be > 0, got {list(schedule)}")
        if any(b < a for a, b in pairwise(schedule)):
            raise where.error(f"ρ must not decrease along the schedule, got {list(schedule)}")


FORMS.register("relaxed")(Relaxed())
FORMS.register("penalty")(Penalty())
