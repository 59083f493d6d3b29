"""Duty factor: each foot carries load for at least a share D of the horizon.

The named contacts are grouped into feet by the body that carries them (:func:`cto.robot.feet_of`:
a sole's toe and heel are one foot); a foot's load at knot k is Λ_k = Σ_i λ_ik (N, the normal
forces over the interval ending at knot k). With declared stance weights s_k per foot,

    0 ≤ s_k ≤ 1,   s_k ≤ Λ_k / λ_load,   Σ_k h_k s_k ≥ D Σ_k h_k             (k = 1..N)

the weighted time Σ h s is at most the time during which the foot carries λ_load or more (a
lighter load counts pro rata), so the rows hold only if the foot stands at least D T of the
horizon T: a duty factor (stance share) of at least D, e.g. a walk's D > ½.

``load`` defaults to :data:`cto.constraints.swing_clearance.LOAD_SHARE` of the robot's weight m |g|.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows
from cto.constraints.swing_clearance import foot_of, load, stance_load
from cto.kinds import Context, Kind, check_joints
from cto.nlp import Vars
from cto.spec.parse import Where, check


@dataclass(frozen=True, kw_only=True)
class DutyFactorParams:
    """Each foot of ``contacts`` carries at least ``load`` (N) for at least ``at_least`` of the horizon."""

    contacts: tuple[str, ...] = field(metadata=check(non_empty=True))
    at_least: float = field(metadata=check(exclusive_minimum=0.0, maximum=1.0))
    load: float | None = field(default=None, metadata=check(exclusive_minimum=0.0))


def duty_factor(x: Vars, p: DutyFactorParams) -> ConstraintRows:
    feet = list(dict.fromkeys(foot_of(x, name, p.contacts) for name in p.contacts))
    s = x.declare("stance", len(feet), x.N, lower=0.0, upper=1.0)  # (feet, N)
    foot_load = ca.vertcat(*[stance_load(x, foot) for foot in feet])
    weights = ca.vec((s - foot_load / load(x, p.load)).T)  # ≤ 0, foot after foot
    share = (s @ x.h.T) / ca.sum2(x.h) - p.at_least  # ≥ 0, one per foot
    g = ca.vertcat(weights, share)
    n = len(feet)
    return ConstraintRows(g, np.r_[np.full(n * x.N, -np.inf), np.zeros(n)], np.r_[np.zeros(n * x.N), np.full(n, np.inf)])


def validate(p: DutyFactorParams, ctx: Context, where: Where) -> None:
    check_joints(p.contacts, ctx.contacts, where.key("contacts"), "contact")


def example(ctx: Context) -> dict[str, Any] | None:
    return {"contacts": list(ctx.contacts[:1]), "at_least": 0.5} if ctx.contacts else None


CONSTRAINTS.register("duty_factor")(Kind(DutyFactorParams, duty_factor, validate, example))
