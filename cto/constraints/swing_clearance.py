"""Swing clearance: a foot is either loaded on its surface or at least c above it.

The named contacts are grouped into feet by the body that carries them (:func:`cto.robot.feet_of`:
a sole's toe and heel are one foot). Rows, per contact i and knot k (1..N, or the chosen
``knots``), with φ_ik the contact's gap on its own surface (m) and Λ_fk = Σ_{j ∈ f} λ_jk the
normal force of its foot f over the interval ending there (N):

    φ_ik / c + Λ_fk / λ_load ≥ 1                                  (dimensionless)

With the contacts' complementarity λ φ = 0 this is the disjunction the gait means: a foot that
touches (some φ = 0) carries at least λ_load, and an unloaded one (Λ = 0) has every contact at
least c up; a foot between 0 and c, touching lightly or skimming the surface, is infeasible. A
loaded foot may lift its heel or toe freely (a toe-off). The row itself is
linear in φ and λ: the disjunction comes from the contact's own pair, so the ε schedule relaxes
it with that pair (at ε > 0 a force may act across a small gap, and a foot may pass through
(0, c) carrying part of λ_load), and the exact stage holds it exactly; no schedule is needed.

Knot 0 is the initial state's business. ``load`` defaults to :data:`LOAD_SHARE` of the robot's
weight m |g|; a stance whose force dips below it on a knot (touch-down, lift-off) lifts the foot
to c there, so a smaller load lets the force ramp more gently.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows
from cto.kinds import Context, Kind, check_joints, check_knots
from cto.nlp import Vars
from cto.robot import feet_of
from cto.spec.parse import Where, check
from cto.symbolic import Kinematics

LOAD_SHARE = 0.05  # default λ_load as a share of the robot's weight m |g|


@dataclass(frozen=True, kw_only=True)
class SwingClearanceParams:
    """Each foot of ``contacts`` is loaded by at least ``load`` (N; default 5 % of the robot's
    weight, :data:`LOAD_SHARE`) or has them all at least ``clearance`` (m) above their surfaces,
    at ``knots`` (1..N; default: all)."""

    contacts: tuple[str, ...] = field(metadata=check(non_empty=True))
    clearance: float = field(metadata=check(exclusive_minimum=0.0))
    load: float | None = field(default=None, metadata=check(exclusive_minimum=0.0))
    knots: tuple[int, ...] | None = field(default=None, metadata=check(minimum=1, non_empty=True, knot=True))


def load(x: Vars, given: float | None) -> float:
    """λ_load (N): ``given`` (the file's), else :data:`LOAD_SHARE` of the robot's weight m |g|."""
    return given if given is not None else LOAD_SHARE * x.robot.total_mass * float(np.linalg.norm(x.gravity))


def swing_clearance(x: Vars, p: SwingClearanceParams) -> ConstraintRows:
    cols = [k - 1 for k in p.knots] if p.knots is not None else list(range(x.N))
    phi = gaps(x, p.contacts, cols)  # (contacts, knots)
    foot_load = ca.vertcat(*[stance_load(x, foot_of(x, name, p.contacts))[:, cols] for name in p.contacts])
    g = ca.vec(phi / p.clearance + foot_load / load(x, p.load))
    n = g.shape[0]
    return ConstraintRows(g, np.ones(n), np.full(n, np.inf))


def gaps(x: Vars, contacts: tuple[str, ...], cols: list[int]) -> ca.SX:
    """φ (contacts, len(cols)) of each of ``contacts`` on its own surface (m) at knots
    ``cols`` + 1, as the transcription computes it."""
    q = ca.SX.sym("q", x.robot.nq)
    kin = Kinematics(x.robot, q, ca.SX.zeros(x.robot.nv))
    at_pose = []
    for name in contacts:
        c = x.contacts[x.contact_names.index(name)]
        at_pose.append(c.geometry.frame(kin, c.spec, c.surface).phi)
    fn = ca.Function("contact_gaps", [q], [ca.vertcat(*at_pose)])
    return fn.map(len(cols))(ca.horzcat(*[x.q[:, k + 1] for k in cols]))


def foot_of(x: Vars, name: str, contacts: tuple[str, ...]) -> tuple[str, ...]:
    """The contacts of ``contacts`` on the body that carries contact ``name`` (its foot)."""
    links = [(c, x.contacts[x.contact_names.index(c)].spec.link) for c in contacts]
    return next(tuple(foot) for foot in feet_of(x.robot, links).values() if name in foot)


def stance_load(x: Vars, contacts: tuple[str, ...]) -> ca.SX:
    """Λ (1, N): the summed normal force of ``contacts`` over each interval (N)."""
    rows = [x.contact_names.index(name) for name in contacts]
    return ca.sum1(x.contact["normal"][rows, :])


def validate(p: SwingClearanceParams, ctx: Context, where: Where) -> None:
    check_joints(p.contacts, ctx.contacts, where.key("contacts"), "contact")
    check_knots(p.knots, ctx.steps, where.key("knots"))


def example(ctx: Context) -> dict[str, Any] | None:
    return {"contacts": list(ctx.contacts[:2]), "clearance": 0.02} if ctx.contacts else None


CONSTRAINTS.register("swing_clearance")(Kind(SwingClearanceParams, swing_clearance, validate, example))
