"""Waypoint: the state (partial q and v by joint name) at one knot is prescribed."""

from __future__ import annotations

from dataclasses import dataclass, field

from cto.constraints.base import CONSTRAINTS, ConstraintRows, equal
from cto.kinds import Context, Kind, check_joints
from cto.nlp import Vars
from cto.spec.parse import Where, check


@dataclass(frozen=True, kw_only=True)
class WaypointParams:
    """State at knot ``knot`` (0..N)."""

    knot: int = field(metadata=check(minimum=0))
    q: dict[str, float] = field(default_factory=dict)
    v: dict[str, float] = field(default_factory=dict)


def waypoint(x: Vars, p: WaypointParams) -> ConstraintRows:
    k = p.knot
    exprs = [x.q[x.joint(j), k] for j in p.q] + [x.v[x.joint(j), k] for j in p.v]
    return equal(exprs, list(p.q.values()) + list(p.v.values()))


def validate(p: WaypointParams, ctx: Context, where: Where) -> None:
    if not p.q and not p.v:
        raise where.error("a waypoint needs at least one joint in 'q' or 'v'")
    if p.knot > ctx.steps:
        raise where.key("knot").error(f"must be ≤ the number of steps ({ctx.steps}), got {p.knot}")
    check_joints(p.q, ctx.robot.joint_names, where.key("q"))
    check_joints(p.v, ctx.robot.joint_names, where.key("v"))


CONSTRAINTS.register("waypoint")(Kind(WaypointParams, waypoint, validate))
