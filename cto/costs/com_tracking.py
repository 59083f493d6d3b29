"""Centre-of-mass tracking: weight · Σ_k h_k (c(q_k, v_k) − target)², k = 1..N, where c is the
CoM height (``com_height``, m) or its forward velocity (``com_velocity``, m/s): the residuals of
those names (:mod:`cto.residuals`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from cto.costs.base import COSTS, CostParams, CostTerm
from cto.kinds import Context, Kind
from cto.nlp import Vars
from cto.residuals import tracking


@dataclass(frozen=True, kw_only=True)
class ComTrackingParams(CostParams):
    """``target``: the height (m) or forward velocity (m/s) tracked."""

    target: float


def com_height(x: Vars, p: ComTrackingParams) -> CostTerm:
    return CostTerm(tracking(x, "com_height", p.weight, p.target))


def com_velocity(x: Vars, p: ComTrackingParams) -> CostTerm:
    return CostTerm(tracking(x, "com_velocity", p.weight, p.target))


def example(ctx: Context) -> dict[str, Any] | None:
    return {"target": 0.5}


COSTS.register("com_height")(Kind(ComTrackingParams, com_height, example=example))
COSTS.register("com_velocity")(Kind(ComTrackingParams, com_velocity, example=example))
