"""Mechanical cost of transport (eq. 37 inside the integrated cost of eq. 6), dimensionless:

    weight · (1 / (m g d)) Σ_k h_k Σ_i (p_ki + n_ki),   p − n = q̇_i,k u_i,k,   p, n ≥ 0,

over the counted actuated joints i and intervals k = 1..N (q̇ at knot k = v[:, k], the input
of interval k = u[:, k−1]). p and n (W) are the cost's own decision variables (blocks
``<entry>.work_pos``, ``<entry>.work_neg``, the entry's ``name``, default ``cost_of_transport``;
(n_joints, N), scaled by each joint's effort limit × 1 rad/s): at a minimum one of
them is 0, so p + n = |q̇ u| without a non-smooth absolute value. m is the robot's total mass,
g = |gravity|, d = x_N − x_0 of coordinate ``distance`` (m), a variable. The objective divides
by d itself wherever d ≥ δ = DISTANCE_FLOOR = 1 mm, and below by a positive continuation,

    d₊ = d                  (d ≥ δ)
    d₊ = δ² / (2δ − d)      (d < δ: d₊(δ) = δ, d₊'(δ) = 1, δ/2 at d = 0, → 0⁺ as d → −∞),

so the value and its first derivatives are finite at every d (second derivatives jump at d = δ
only). A guess that stands still (d = 0, the default guess of a gait problem, where work / d
was 0 / 0 and Ipopt stopped at iteration 0 on a NaN gradient) costs work / (m g δ/2), and going
backwards costs more still. Every gait here advances ≥ 0.12 m ≫ δ, where the cost is exactly
the plain one (the same expression, the same Ipopt path). Pair this cost with a ``stride``
constraint (d ≥ d_min > 0): the continuation only keeps the objective defined, it does not make
a gait advance.

Under the seed's position-level contact condition (``dynamics.contact_condition: position``)
the normal force can do positive work when a loaded link turns within a step, so a gait can gain
energy from the floor for free (the energy audit reports it). ``contact_work: true`` makes that
energy cost the same as actuator work, through the normal force's power λ j̄·w of the condition
in use; under ``discrete_gradient`` it is never positive at a solution.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from cto.constraints.base import equal
from cto.costs.base import COSTS, CostParams, CostTerm
from cto.errors import CtoError
from cto.kinds import Context, Kind, check_joints, row_word
from cto.nlp import Vars
from cto.registry import not_one_of_message
from cto.spec.parse import Where

DISTANCE_FLOOR = 1e-3  # m, δ: below it the cost divides by δ² / (2δ − d) (module docstring)


@dataclass(frozen=True, kw_only=True)
class TransportParams(CostParams):
    """``joints``: the actuated joints whose work counts (default: all); ``distance``: the
    coordinate whose advance is d; ``contact_work``: also count the positive work of contact
    normal forces, h λ_z max(n·v, 0), as energy put in (see the module docstring)."""

    joints: tuple[str, ...] | None = None
    distance: str = "base_x"
    contact_work: bool = False


def cost_of_transport(x: Vars, p: TransportParams) -> CostTerm:
    gravity = float(np.linalg.norm(x.gravity))
    if gravity == 0.0:
        raise CtoError("cost_of_transport divides by m g d: it needs gravity")
    cols = list(range(len(x.actuator_names))) if p.joints is None else [x.actuator_names.index(j) for j in p.joints]
    joints = [x.velocity(x.actuator_names[c]) for c in cols]
    power = x.v[joints, 1:] * x.u[cols, :]  # (n_joints, N), W
    scale = x.scale("u")[cols]  # N m, times 1 rad/s
    pos = x.declare("work_pos", len(cols), x.N, lower=0.0, scale=scale)
    neg = x.declare("work_neg", len(cols), x.N, lower=0.0, scale=scale)
    split = ca.vec((pos - neg - power) / ca.DM(np.repeat(scale, x.N, axis=1)))
    d = x.q[x.joint(p.distance), -1] - x.q[x.joint(p.distance), 0]
    work = ca.sum2(x.h * ca.sum1(pos + neg))  # J
    rows = [split]
    if p.contact_work:
        f_scale = x.scale("normal")
        push = x.contact["normal"] * x.normal_velocity  # (nc, N) W
        gain = x.declare("contact_work_pos", push.shape[0], x.N, lower=0.0, scale=f_scale)
        loss = x.declare("contact_work_neg", push.shape[0], x.N, lower=0.0, scale=f_scale)
        rows.append(ca.vec((gain - loss - push) / ca.DM(np.repeat(f_scale, x.N, axis=1))))
        work += ca.sum2(x.h * ca.sum1(gain))
    value = p.weight * work / (x.robot.total_mass * gravity * positive_distance(d))
    split_rows = ca.vertcat(*rows)
    return CostTerm(value, equal([split_rows], [0.0] * split_rows.shape[0]))


def positive_distance(d: ca.SX) -> ca.SX:
    """d₊ (m): d for d ≥ δ, δ² / (2δ − d) below (> 0, C¹; the module docstring)."""
    delta = DISTANCE_FLOOR
    return ca.if_else(d >= delta, d, delta**2 / (2.0 * delta - ca.fmin(d, delta)))


def validate(p: TransportParams, ctx: Context, where: Where) -> None:
    if not np.linalg.norm(ctx.gravity) > 0.0:
        raise where.error("cost_of_transport divides by m g d: it needs gravity (environment.gravity is zero)")
    if p.joints is not None:
        check_joints(p.joints, ctx.actuators, where.key("joints"), "actuated joint")
    robot = ctx.robot
    if p.distance not in robot.coordinate_index:
        raise where.key("distance").error(not_one_of_message(p.distance, row_word(robot, "q"), robot.coordinate_names))


def example(ctx: Context) -> dict[str, Any] | None:
    """Along the robot's first coordinate (a gait's forward one on the shipped walkers)."""
    if not ctx.actuators or not np.linalg.norm(ctx.gravity) > 0.0:
        return None
    return {"distance": ctx.robot.coordinate_names[0]}


COSTS.register("cost_of_transport")(Kind(TransportParams, cost_of_transport, validate, example))
