"""Final-state error: weight · (Σ (q_N − q*)² + Σ (v_N − v*)²) over the named joints (g_f of eq. 6)."""

from __future__ import annotations

from dataclasses import dataclass, field

import casadi as ca

from cto.costs.base import COSTS, CostParams, CostTerm
from cto.kinds import Context, Kind, check_joints
from cto.nlp import Vars
from cto.spec.parse import Where


@dataclass(frozen=True, kw_only=True)
class FinalStateParams(CostParams):
    q: dict[str, float] = field(default_factory=dict)
    v: dict[str, float] = field(default_factory=dict)


def final_state(x: Vars, p: FinalStateParams) -> CostTerm:
    total = ca.SX(0)
    for name, target in p.q.items():
        total += (x.q[x.joint(name), -1] - target) ** 2
    for name, target in p.v.items():
        total += (x.v[x.joint(name), -1] - target) ** 2
    return CostTerm(p.weight * total)


def validate(p: FinalStateParams, ctx: Context, where: Where) -> None:
    if not p.q and not p.v:
        raise where.error("a final_state cost needs at least one joint in 'q' or 'v'")
    check_joints(p.q, ctx.robot.joint_names, where.key("q"))
    check_joints(p.v, ctx.robot.joint_names, where.key("v"))


COSTS.register("final_state")(Kind(FinalStateParams, final_state, validate))
