"""Joint-velocity bounds: |v_j,k| ≤ v̄_j at every knot k = 0..N (rad/s or m/s).

The bounds v̄_j come either from ``limits: {joint: v̄}`` or, with ``from_urdf: true``, from
each joint's URDF ``<limit velocity=...>`` (pinocchio's ``velocityLimit``); ``joints``
restricts ``from_urdf`` to a list (default: every joint with a finite positive URDF limit).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows
from cto.kinds import Context, Kind, row_word
from cto.nlp import Vars
from cto.registry import unknown_name_message
from cto.residuals import bounded
from cto.robot import Robot
from cto.spec.parse import Where, check


@dataclass(frozen=True, kw_only=True)
class JointVelocityParams:
    """Exactly one of ``limits`` ({joint: v̄ > 0}) and ``from_urdf: true``; ``joints`` only with the latter."""

    limits: dict[str, float] | None = field(default=None, metadata=check(exclusive_minimum=0.0))
    from_urdf: bool = False
    joints: tuple[str, ...] | None = field(default=None, metadata=check(non_empty=True))


def urdf_velocity_limits(robot: Robot) -> dict[str, float]:
    """{joint: v̄} for every one-DOF joint whose URDF velocity limit is finite and positive (a
    free flyer has none)."""
    m = robot.model
    out = {}
    for i, j in enumerate(robot.joints):
        if not j.one_dof:
            continue
        name = j.name
        limit = float(m.velocityLimit[m.idx_vs[i + 1]])
        if np.isfinite(limit) and limit > 0:
            out[name] = limit
    return out


def bounds(p: JointVelocityParams, robot: Robot) -> dict[str, float]:
    """{joint: v̄} that the rows enforce (``p`` validated)."""
    if p.limits is not None:
        return dict(p.limits)
    urdf = urdf_velocity_limits(robot)
    return urdf if p.joints is None else {name: urdf[name] for name in p.joints}


def joint_velocity(x: Vars, p: JointVelocityParams) -> ConstraintRows:
    """Rows v_j,k for each bounded joint j (outer) and knot k = 0..N (inner), −v̄_j ≤ v_j,k ≤ v̄_j:
    the ``joint_velocity`` residual's rows of those joints bounded (:mod:`cto.residuals`)."""
    limits = bounds(p, x.robot)
    v_max = np.array(list(limits.values()))
    rows = [x.velocity(name) for name in limits]
    return ConstraintRows(*bounded(x, "joint_velocity", range(x.N + 1), -v_max, v_max, rows))


def validate(p: JointVelocityParams, ctx: Context, where: Where) -> None:
    robot = ctx.robot
    if (p.limits is not None) == p.from_urdf:
        raise where.error("give exactly one of 'limits' ({joint: max speed}) and 'from_urdf: true'")
    if p.limits is not None:
        if p.joints is not None:
            raise where.key("joints").error("'joints' only restricts 'from_urdf'; with 'limits', name the joints there")
        if not p.limits:
            raise where.key("limits").error("must not be empty")
        for name in p.limits:
            if name not in robot.velocity_index:
                what = row_word(robot, "v")
                raise where.key("limits").key(name).error(unknown_name_message(what, name, robot.velocity_names))
        return
    urdf = urdf_velocity_limits(robot)
    for i, name in enumerate(p.joints or ()):
        if name not in robot.joint_names:
            raise where.key("joints").index(i).error(unknown_name_message("joint", name, robot.joint_names))
        if name not in urdf:
            raise where.key("joints").index(i).error(
                f"joint {name!r} has no finite positive URDF velocity limit; give 'limits' instead"
            )
    if not urdf:
        raise where.key("from_urdf").error(f"no joint of {robot.name} has a URDF velocity limit; give 'limits' instead")


def example(ctx: Context) -> dict[str, Any] | None:
    return {"limits": {ctx.robot.velocity_names[0]: 5.0}}


CONSTRAINTS.register("joint_velocity")(Kind(JointVelocityParams, joint_velocity, validate, example))
