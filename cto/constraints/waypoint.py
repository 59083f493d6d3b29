"""Waypoint: the state (partial q by coordinate name or a free flyer's pose, partial v by velocity
name, as in ``initial``) at one knot is prescribed, the knot given by its index or, on a fixed
time grid, by its time. A quaternion is held by its rotation vector from the target
(:func:`cto.symbolic.configuration.coordinate_residuals`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from cto.configuration import resolve_q, resolve_v
from cto.constraints.base import CONSTRAINTS, ConstraintRows, equal
from cto.errors import CtoError
from cto.kinds import Context, Kind
from cto.nlp import Vars
from cto.spec.model import PoseSpec, TwistSpec
from cto.spec.parse import Where, check
from cto.symbolic.configuration import coordinate_residuals


@dataclass(frozen=True, kw_only=True)
class WaypointParams:
    """State at knot ``knot`` (0..N), or at time ``time`` (s; fixed time steps only: the knot at that time)."""

    knot: int | None = field(default=None, metadata=check(minimum=0, knot=True))
    time: float | None = field(default=None, metadata=check(minimum=0.0))
    q: dict[str, float | PoseSpec] = field(default_factory=dict)
    v: dict[str, float | TwistSpec] = field(default_factory=dict)


def waypoint(x: Vars, p: WaypointParams) -> ConstraintRows:
    k = p.knot if p.knot is not None else knot_at(x.h, p.time)
    exprs, targets = coordinate_residuals(x.robot, x.q[:, k], resolve_q(x.robot, p.q, Where("waypoint")))
    v = resolve_v(x.robot, p.v, Where("waypoint"))
    exprs += [x.v[x.velocity(j), k] for j in v]
    return equal(exprs, targets + list(v.values()))


def knot_at(h: ca.SX, time: float) -> int:
    """The knot whose time is ``time`` (s), on a grid of constant time steps ``h`` (1, N)."""
    if not h.is_constant():
        raise CtoError(f"waypoint at time {time:g} s: the time steps are decision variables, give 'knot' instead")
    t = np.concatenate([[0.0], np.cumsum(np.array(ca.DM(h)).ravel())])
    k = int(np.argmin(np.abs(t - time)))
    if abs(t[k] - time) > 1e-9 * max(1.0, t[-1]):
        raise CtoError(f"waypoint at time {time:g} s: no knot there (nearest: knot {k} at {t[k]:g} s)")
    return k


def validate(p: WaypointParams, ctx: Context, where: Where) -> None:
    if not p.q and not p.v:
        raise where.error("a waypoint needs at least one joint in 'q' or 'v'")
    if (p.knot is None) == (p.time is None):
        raise where.error("a waypoint needs exactly one of 'knot' and 'time'")
    if p.knot is not None and p.knot > ctx.steps:
        raise where.key("knot").error(f"must be ≤ the number of steps ({ctx.steps}), got {p.knot}")
    resolve_q(ctx.robot, p.q, where.key("q"))
    resolve_v(ctx.robot, p.v, where.key("v"))


def example(ctx: Context) -> dict[str, Any] | None:
    return {"knot": ctx.steps // 2, "q": {ctx.robot.coordinate_names[0]: 0.1}}


CONSTRAINTS.register("waypoint")(Kind(WaypointParams, waypoint, validate, example))
