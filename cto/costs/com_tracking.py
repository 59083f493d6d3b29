"""Centre-of-mass tracking: weight · Σ_k h_k (c(q_k, v_k) − target)², k = 1..N, where c is the
CoM height (``com_height``, m) or its forward velocity (``com_velocity``, m/s)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca

from cto.costs.base import COSTS, CostParams, CostTerm
from cto.kinds import Context, Kind
from cto.nlp import Vars
from cto.symbolic.com import make_com


@dataclass(frozen=True, kw_only=True)
class ComTrackingParams(CostParams):
    """``target``: the height (m) or forward velocity (m/s) tracked."""

    target: float


def _tracking(x: Vars, p: ComTrackingParams, row: int, velocity: bool) -> CostTerm:
    p_com, v_com = make_com(x.robot).map(x.N)(x.q[:, 1:], x.v[:, 1:])
    err = (v_com if velocity else p_com)[row, :] - p.target
    return CostTerm(p.weight * ca.sum2(x.h * err**2))


def com_height(x: Vars, p: ComTrackingParams) -> CostTerm:
    return _tracking(x, p, row=2, velocity=False)


def com_velocity(x: Vars, p: ComTrackingParams) -> CostTerm:
    return _tracking(x, p, row=0, velocity=True)


def example(ctx: Context) -> dict[str, Any] | None:
    return {"target": 0.5}


COSTS.register("com_height")(Kind(ComTrackingParams, com_height, example=example))
COSTS.register("com_velocity")(Kind(ComTrackingParams, com_velocity, example=example))
