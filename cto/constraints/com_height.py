"""CoM height: z_min ≤ z_com(q_k) ≤ z_max (m) at the chosen knots (default: every knot 0..N), the
``com_height`` residual bounded (:mod:`cto.residuals`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows
from cto.kinds import Context, Kind
from cto.nlp import Vars
from cto.residuals import bounded
from cto.spec.parse import Where, check


@dataclass(frozen=True, kw_only=True)
class ComHeightParams:
    """Bounds ``min``/``max`` (m, at least one); ``knots``: knot indices 0..N (default: all)."""

    min: float | None = None
    max: float | None = None
    knots: tuple[int, ...] | None = field(default=None, metadata=check(minimum=0, non_empty=True, knot=True))


def com_height(x: Vars, p: ComHeightParams) -> ConstraintRows:
    knots = range(x.N + 1) if p.knots is None else p.knots
    lower = np.array([-np.inf if p.min is None else p.min])
    upper = np.array([np.inf if p.max is None else p.max])
    return ConstraintRows(*bounded(x, "com_height", knots, lower, upper))


def validate(p: ComHeightParams, ctx: Context, where: Where) -> None:
    if p.min is None and p.max is None:
        raise where.error("a com_height constraint needs 'min', 'max' or both")
    if p.min is not None and p.max is not None and p.max < p.min:
        raise where.key("max").error(f"impossible bounds: max {p.max:g} < min {p.min:g}")
    for i, k in enumerate(p.knots or ()):
        if k > ctx.steps:
            raise where.key("knots").index(i).error(f"must be ≤ the number of steps ({ctx.steps}), got {k}")


def example(ctx: Context) -> dict[str, Any] | None:
    return {"min": 0.1, "knots": [0, ctx.steps]}


CONSTRAINTS.register("com_height")(Kind(ComHeightParams, com_height, validate, example))
