"""CoM forward velocity: bounds (m/s) on the x velocity of the centre of mass.

Average (default): v_min T ≤ x_com(q_N) − x_com(q_0) ≤ v_max T with T = Σ_k h_k, written
without dividing by the (possibly free) duration. ``per_knot: true``: v_min ≤ ẋ_com(q_k, v_k)
≤ v_max at every knot 0..N, the ``com_velocity`` residual bounded (:mod:`cto.residuals`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows
from cto.kinds import Context, Kind
from cto.nlp import Vars
from cto.residuals import bounded
from cto.spec.parse import Where
from cto.symbolic.com import make_com


@dataclass(frozen=True, kw_only=True)
class ComVelocityParams:
    """Bounds ``min``/``max`` (m/s, at least one); ``per_knot``: bound every knot, not the average."""

    min: float | None = None
    max: float | None = None
    per_knot: bool = False


def com_velocity(x: Vars, p: ComVelocityParams) -> ConstraintRows:
    if p.per_knot:
        lower = np.array([-np.inf if p.min is None else p.min])
        upper = np.array([np.inf if p.max is None else p.max])
        return ConstraintRows(*bounded(x, "com_velocity", range(x.N + 1), lower, upper))
    p_com, _ = make_com(x.robot).map(x.N + 1)(x.q, x.v)
    advance, T = p_com[0, -1] - p_com[0, 0], x.duration()
    rows = [(advance - bound * T) * sign for bound, sign in ((p.min, 1.0), (p.max, -1.0)) if bound is not None]
    return ConstraintRows(ca.vertcat(*rows), np.zeros(len(rows)), np.full(len(rows), np.inf))


def validate(p: ComVelocityParams, ctx: Context, where: Where) -> None:
    if p.min is None and p.max is None:
        raise where.error("a com_velocity constraint needs 'min', 'max' or both")
    if p.min is not None and p.max is not None and p.max < p.min:
        raise where.key("max").error(f"impossible bounds: max {p.max:g} < min {p.min:g}")


def example(ctx: Context) -> dict[str, Any] | None:
    return {"min": 0.0, "max": 2.0}


CONSTRAINTS.register("com_velocity")(Kind(ComVelocityParams, com_velocity, validate, example))
