"""Input effort: weight · Σ_k h_k Σ_j u_jk² (N² s or N² m² s)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca

from cto.costs.base import COSTS, CostParams, CostTerm
from cto.kinds import Context, Kind, check_joints
from cto.nlp import Vars
from cto.spec.parse import Where


@dataclass(frozen=True, kw_only=True)
class EffortParams(CostParams):
    """``joints``: the actuated joints counted (default: all)."""

    joints: tuple[str, ...] | None = None


def effort(x: Vars, p: EffortParams) -> CostTerm:
    rows = range(len(x.actuator_names)) if p.joints is None else [x.actuator_names.index(j) for j in p.joints]
    u = ca.vertcat(*[x.u[r, :] for r in rows]) if rows else ca.SX.zeros(1, x.N)
    return CostTerm(p.weight * ca.sum2(x.h * ca.sum1(u**2)))


def validate(p: EffortParams, ctx: Context, where: Where) -> None:
    if p.joints is not None:
        check_joints(p.joints, ctx.actuators, where.key("joints"), "actuated joint")


def example(ctx: Context) -> dict[str, Any] | None:
    return {"weight": 1e-3} if ctx.actuators else None


COSTS.register("effort")(Kind(EffortParams, effort, validate, example))
