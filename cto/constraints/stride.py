"""Stride (eq. 39): the trajectory advances at least ``min`` (m) from knot 0 to knot N.

d_min ≤ c(N) − c(0) ≤ d_max, with c a named coordinate (``joint: base_x``) or the x of the
centre of mass (``com: true``). It also keeps d away from 0 where d divides the objective
(``cost_of_transport``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows
from cto.kinds import Context, Kind, row_word
from cto.nlp import Vars
from cto.registry import not_one_of_message
from cto.spec.parse import Where
from cto.symbolic.com import make_com


@dataclass(frozen=True, kw_only=True)
class StrideParams:
    """Exactly one of ``joint`` (a coordinate) and ``com: true`` (CoM x); bounds in m."""

    joint: str | None = None
    com: bool = False
    min: float
    max: float | None = None


def advance(x: Vars, joint: str | None) -> ca.SX:
    """c(N) − c(0) of coordinate ``joint``, or of the CoM's x if ``joint`` is None (m)."""
    if joint is not None:
        return x.q[x.joint(joint), -1] - x.q[x.joint(joint), 0]
    com = make_com(x.robot)
    return com(x.q[:, -1], x.v[:, -1])[0][0] - com(x.q[:, 0], x.v[:, 0])[0][0]


def stride(x: Vars, p: StrideParams) -> ConstraintRows:
    upper = np.inf if p.max is None else p.max
    return ConstraintRows(advance(x, p.joint), np.array([p.min]), np.array([upper]))


def validate(p: StrideParams, ctx: Context, where: Where) -> None:
    if (p.joint is not None) == p.com:
        raise where.error("give exactly one of 'joint' (a coordinate) and 'com: true' (the centre of mass)")
    robot = ctx.robot
    if p.joint is not None and p.joint not in robot.coordinate_index:
        raise where.key("joint").error(not_one_of_message(p.joint, row_word(robot, "q"), robot.coordinate_names))
    if p.max is not None and p.max < p.min:
        raise where.key("max").error(f"impossible bounds: max {p.max:g} < min {p.min:g}")


def example(ctx: Context) -> dict[str, Any] | None:
    return {"joint": ctx.robot.coordinate_names[0], "min": 0.3}


CONSTRAINTS.register("stride")(Kind(StrideParams, stride, validate, example))
