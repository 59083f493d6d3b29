"""Support: the named contacts together carry at least a load at every knot — no flight phase.

One row per knot k = 1..N (or the chosen ``knots``), with λ_ik the normal force of contact i over
the interval ending at knot k (N):

    Σ_i λ_ik / λ_load ≥ 1                                                   (dimensionless)

With every foot's contacts named, this is what separates a walk from a run or a hop: some foot
stands at every instant. ``load`` defaults to
:data:`cto.constraints.swing_clearance.LOAD_SHARE` of the robot's weight m |g|.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows
from cto.constraints.swing_clearance import load, stance_load
from cto.kinds import Context, Kind, check_joints, check_knots
from cto.nlp import Vars
from cto.spec.parse import Where, check


@dataclass(frozen=True, kw_only=True)
class SupportParams:
    """``contacts`` together carry at least ``load`` (N) at ``knots`` (1..N; default: all)."""

    contacts: tuple[str, ...] = field(metadata=check(non_empty=True))
    load: float | None = field(default=None, metadata=check(exclusive_minimum=0.0))
    knots: tuple[int, ...] | None = field(default=None, metadata=check(minimum=1, non_empty=True, knot=True))


def support(x: Vars, p: SupportParams) -> ConstraintRows:
    total = stance_load(x, p.contacts) / load(x, p.load)  # (1, N)
    cols = [k - 1 for k in p.knots] if p.knots is not None else list(range(x.N))
    g = ca.vec(total[:, cols])
    return ConstraintRows(g, np.ones(len(cols)), np.full(len(cols), np.inf))


def validate(p: SupportParams, ctx: Context, where: Where) -> None:
    check_joints(p.contacts, ctx.contacts, where.key("contacts"), "contact")
    check_knots(p.knots, ctx.steps, where.key("knots"))


def example(ctx: Context) -> dict[str, Any] | None:
    return {"contacts": list(ctx.contacts)} if ctx.contacts else None


CONSTRAINTS.register("support")(Kind(SupportParams, support, validate, example))
