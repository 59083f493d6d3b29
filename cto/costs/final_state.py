"""Final-state error: weight · (Σ (q_N − q*)² + Σ (v_N − v*)²) over the named coordinates (g_f of eq. 6).

A free flyer's pose may be given as a pose (``root_joint: {position: [...], rpy: [...]}``) or by
its coordinates; its quaternion counts through the rotation vector from the target (rad,
:func:`cto.symbolic.configuration.coordinate_residuals`), never component by component.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca

from cto.configuration import resolve_q, resolve_v
from cto.costs.base import COSTS, CostParams, CostTerm
from cto.kinds import Context, Kind
from cto.nlp import Vars
from cto.spec.model import PoseSpec, TwistSpec
from cto.spec.parse import Where
from cto.symbolic.configuration import coordinate_residuals


@dataclass(frozen=True, kw_only=True)
class FinalStateParams(CostParams):
    q: dict[str, float | PoseSpec] = field(default_factory=dict)
    v: dict[str, float | TwistSpec] = field(default_factory=dict)


def final_state(x: Vars, p: FinalStateParams) -> CostTerm:
    total = ca.SX(0)
    exprs, targets = coordinate_residuals(x.robot, x.q[:, -1], resolve_q(x.robot, p.q, Where("final_state")))
    for expr, target in zip(exprs, targets):
        total += (expr - target) ** 2
    for name, target in resolve_v(x.robot, p.v, Where("final_state")).items():
        total += (x.v[x.velocity(name), -1] - target) ** 2
    return CostTerm(p.weight * total)


def validate(p: FinalStateParams, ctx: Context, where: Where) -> None:
    if not p.q and not p.v:
        raise where.error("a final_state cost needs at least one joint in 'q' or 'v'")
    resolve_q(ctx.robot, p.q, where.key("q"))
    resolve_v(ctx.robot, p.v, where.key("v"))


def example(ctx: Context) -> dict[str, Any] | None:
    return {"q": {ctx.robot.coordinate_names[0]: 0.3}}


COSTS.register("final_state")(Kind(FinalStateParams, final_state, validate, example))
