"""Periodic gait (eq. 38): the final state repeats the initial one on named coordinates.

q_N,j − q_0,j = offset_j for j in ``q``, and v_N,j − v_0,j = 0 for j in ``v``. A coordinate that
advances over the period (base x) is either left out or given an ``offset`` (m or rad); a
*minimum* advance is the ``stride`` kind's job.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from cto.constraints.base import CONSTRAINTS, ConstraintRows, equal
from cto.kinds import Context, Kind, check_joints
from cto.nlp import Vars
from cto.spec.parse import Where


@dataclass(frozen=True, kw_only=True)
class PeriodicParams:
    """``q``, ``v``: joints whose position / velocity repeats (``null``: every joint; ``[]``: none)."""

    q: tuple[str, ...] | None = None
    v: tuple[str, ...] | None = None
    offset: dict[str, float] = field(default_factory=dict)


def periodic(x: Vars, p: PeriodicParams) -> ConstraintRows:
    qs = x.joint_names if p.q is None else list(p.q)
    vs = x.joint_names if p.v is None else list(p.v)
    exprs = [x.q[x.joint(j), -1] - x.q[x.joint(j), 0] for j in qs]
    exprs += [x.v[x.joint(j), -1] - x.v[x.joint(j), 0] for j in vs]
    return equal(exprs, [p.offset.get(j, 0.0) for j in qs] + [0.0] * len(vs))


def validate(p: PeriodicParams, ctx: Context, where: Where) -> None:
    joints = ctx.robot.joint_names
    if p.q == () and p.v == ():
        raise where.error("a periodic constraint needs at least one joint in 'q' or 'v'")
    check_joints(p.q or (), joints, where.key("q"))
    check_joints(p.v or (), joints, where.key("v"))
    repeated = joints if p.q is None else p.q
    for name in p.offset:
        if name not in repeated:
            at = where.key("offset").key(name)
            raise at.error(f"{name!r} has an offset but is not in 'q' ({', '.join(repeated)})")


CONSTRAINTS.register("periodic")(Kind(PeriodicParams, periodic, validate))
