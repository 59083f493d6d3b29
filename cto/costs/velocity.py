"""Joint-velocity tracking: weight · Σ_k h_k Σ_j (v_jk − target)², k = 1..N (eq. 36's q̇ᵀQq̇), over
the named rows of the ``joint_velocity`` residual (:mod:`cto.residuals`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from cto.costs.base import COSTS, CostParams, CostTerm
from cto.kinds import Context, Kind, check_velocities
from cto.nlp import Vars
from cto.residuals import tracking
from cto.spec.parse import Where, check


@dataclass(frozen=True, kw_only=True)
class VelocityParams(CostParams):
    """``joints`` (velocity names: a one-DOF joint, ``root_joint.vx``, ...) tracked towards
    ``target`` (rad/s or m/s); target 0 penalises motion."""

    joints: tuple[str, ...] = field(metadata=check(non_empty=True))
    target: float = 0.0


def joint_velocity(x: Vars, p: VelocityParams) -> CostTerm:
    return CostTerm(tracking(x, "joint_velocity", p.weight, p.target, rows=[x.velocity(j) for j in p.joints]))


def validate(p: VelocityParams, ctx: Context, where: Where) -> None:
    check_velocities(p.joints, ctx.robot, where.key("joints"))


def example(ctx: Context) -> dict[str, Any] | None:
    return {"joints": [ctx.robot.velocity_names[0]], "target": 0.1}


COSTS.register("joint_velocity")(Kind(VelocityParams, joint_velocity, validate, example))
