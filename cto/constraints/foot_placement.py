"""Foot placement: a contact's touching point lies inside an x-interval (and optionally a z one)
at chosen knots — e.g. the landing foot beyond a gap (seed Fig. 10)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows
from cto.kinds import Context, Kind
from cto.nlp import Vars
from cto.registry import not_one_of_message
from cto.spec.parse import Where, check

INF = float("inf")


@dataclass(frozen=True, kw_only=True)
class FootPlacementParams:
    """``contact`` at knots ``knots`` (default: the last) has x in ``x`` (m, world)."""

    contact: str
    knots: tuple[int, ...] = field(default=(), metadata=check(knot=True))
    x: tuple[float, float] = field(default=(-INF, INF))
    z: tuple[float, float] = field(default=(-INF, INF))


def foot_placement(x: Vars, p: FootPlacementParams) -> ConstraintRows:
    i = x.contact_names.index(p.contact)
    knots = p.knots or (x.N,)
    # contact_position column k - 1 is knot k (knot 0's placement is the initial state's business)
    exprs = [x.contact_position[3 * i + axis, k - 1] for k in knots for axis in (0, 2)]
    lower = [b for _ in knots for b in (p.x[0], p.z[0])]
    upper = [b for _ in knots for b in (p.x[1], p.z[1])]
    from casadi import vertcat

    return ConstraintRows(vertcat(*exprs), np.array(lower), np.array(upper))


def validate(p: FootPlacementParams, ctx: Context, where: Where) -> None:
    if p.contact not in ctx.contacts:
        raise where.key("contact").error(not_one_of_message(p.contact, "contact", ctx.contacts))
    for j, k in enumerate(p.knots):
        if not 1 <= k <= ctx.steps:
            raise where.key("knots").index(j).error(f"must be a knot 1..{ctx.steps}, got {k}")
    for axis in ("x", "z"):
        lo, hi = getattr(p, axis)
        if lo > hi:
            raise where.key(axis).error(f"impossible bounds: {lo:g} > {hi:g}")


def example(ctx: Context) -> dict[str, Any] | None:
    return {"contact": ctx.contacts[0], "knots": [ctx.steps], "x": [-1.0, 1.0]} if ctx.contacts else None


CONSTRAINTS.register("foot_placement")(Kind(FootPlacementParams, foot_placement, validate, example))
