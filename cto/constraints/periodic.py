"""Periodic gait (eq. 38): the final state repeats the initial one on named coordinates.

q_N,j − q_0,j = offset_j for j in ``q``, and v_N,j − v_0,j = 0 for j in ``v``. A coordinate that
advances over the period (base x) is either left out or given an ``offset`` (m or rad); a
*minimum* advance is the ``stride`` kind's job. A quaternion (a free flyer's
``root_joint.qx`` … ``root_joint.qw``, named all four together) repeats through
difference: the rotation vector log3(q_0* ⊗ q_N) = 0 (3 rows, rad), which holds whichever sign
each quaternion has, where q_N − q_0 = 0 would refuse q_N = −q_0, the same orientation.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca

from cto.configuration import rotations
from cto.constraints.base import CONSTRAINTS, ConstraintRows, equal
from cto.kinds import Context, Kind, check_coordinates, check_velocities
from cto.nlp import Vars
from cto.spec.parse import Where
from cto.symbolic.lie import so3_difference


@dataclass(frozen=True, kw_only=True)
class PeriodicParams:
    """``q``: coordinates whose position repeats, ``v``: velocities (``null``: all; ``[]``: none)."""

    q: tuple[str, ...] | None = None
    v: tuple[str, ...] | None = None
    offset: dict[str, float] = field(default_factory=dict)

    def repeats(self, coordinates: list[str], velocities: list[str]) -> tuple[set[str], set[str]]:
        """The coordinates and velocities whose final value this ties to the initial one (read by
        :mod:`cto.lint`: a start left free there is chosen by the gait, not by the solver alone)."""
        return set(coordinates if self.q is None else self.q), set(velocities if self.v is None else self.v)


def periodic(x: Vars, p: PeriodicParams) -> ConstraintRows:
    qs = x.joint_names if p.q is None else list(p.q)
    vs = x.velocity_names if p.v is None else list(p.v)
    rotation_of = {n: names for _, names in rotations(x.robot) for n in names}
    exprs: list[ca.SX] = []
    targets: list[float] = []
    done: set[str] = set()
    for j in qs:
        names = rotation_of.get(j)
        if names is None:
            exprs.append(x.q[x.joint(j), -1] - x.q[x.joint(j), 0])
            targets.append(p.offset.get(j, 0.0))
        elif names[0] not in done:  # the quaternion's three rows, once
            done.add(names[0])
            rows = [x.joint(n) for n in names]
            turn = so3_difference(x.q[rows, 0], x.q[rows, -1])
            exprs += [turn[i] for i in range(3)]
            targets += [0.0] * 3
    exprs += [x.v[x.velocity(j), -1] - x.v[x.velocity(j), 0] for j in vs]
    return equal(exprs, targets + [0.0] * len(vs))


def validate(p: PeriodicParams, ctx: Context, where: Where) -> None:
    robot = ctx.robot
    if p.q == () and p.v == ():
        raise where.error("a periodic constraint needs at least one joint in 'q' or 'v'")
    check_coordinates(p.q or (), robot, where.key("q"))
    check_velocities(p.v or (), robot, where.key("v"))
    repeated = robot.coordinate_names if p.q is None else p.q
    for joint, names in rotations(robot):
        listed = [n for n in names if n in repeated]
        if listed and len(listed) < 4:
            i = list(repeated).index(listed[0])
            raise where.key("q").index(i).error(
                f"the orientation of {joint.name!r} repeats as one rotation: list all of {', '.join(names)} or none"
            )
    rotation = {n for _, names in rotations(robot) for n in names}
    for name in p.offset:
        if name not in repeated:
            at = where.key("offset").key(name)
            raise at.error(f"{name!r} has an offset but is not in 'q' ({', '.join(repeated)})")
        if name in rotation:
            raise where.key("offset").key(name).error(f"{name!r} is a quaternion component: it takes no offset")


def example(ctx: Context) -> dict[str, Any] | None:
    return {"offset": {ctx.robot.coordinate_names[0]: 0.3}}


CONSTRAINTS.register("periodic")(Kind(PeriodicParams, periodic, validate, example))
