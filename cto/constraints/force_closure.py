"""Force closure of a planar grasp over a knot window (seed §4.2: "require that the trajectory
achieve a force closure on the ball, before attempting to raise it").

Wrench space of the object: w = (f_x, f_z, τ_y / L) ∈ R³, forces on the object (N) and the
torque about the origin of the object's link frame, divided by a length L (``torque_arm``) so
the three components share the unit N. Contact i (touching point p_i, unit normal n_i from the
surface towards the contact's link, tangent t_i = ŷ × n_i, friction μ_i) pushes the object with
a force in its friction cone, spanned by the two edges f_i± = s_i (n_i ± μ_i t_i) per unit of
normal force (s_i = −1 when the object carries the contact's surface, as for fingertips on the
ball; +1 when the object is the contact's link). Edge wrenches:

    W_ie = (f_x, f_z, ((p_i − o) × f_ie)_y / L),   e ∈ {+, −}.

The grasp is in force closure when the W_ie positively span R³. It suffices that every member
of a positively spanning set of test wrenches is a non-negative combination of them (then so is
any w = Σ |w_k| sign(w_k) e_k). We take the six δ·(±e_x, ±e_z, ±e_τ): a push of δ (N,
``disturbance``) along ±x and ±z and a twist of ±δ L. For each test wrench j and each knot k of
the window there are non-negative variables β_jie (N, normal force of contact i along edge e
that resists test wrench j; block ``constraint_<n>.weights``, n the entry's index), and the rows

    Σ_ie β_jie W_ie(q_k) = δ d_j                 (3 equalities per j: the test wrench is produced)
    Σ_e β_jie ≤ λ_n,i,k                          (per j and i: within the contact's present load)

The second row is the margin and what makes the formulation honest: only contacts that are
pressed (λ_n > 0, hence touching by complementarity) can take part, and each test wrench must be
resisted with normal forces no larger than the ones the grasp applies now, so a grasp that is
"closed" only in the limit of infinite forces is rejected. Everything is smooth (bilinear in β
and the geometry, linear in β and λ), so Ipopt gets exact derivatives and no combinatorics:
which contacts form the grasp is left to the solver, among ``contacts``.

A one-finger grasp is infeasible by construction: the two edge wrenches of one contact have
force parts with normal component s_i (β₊ + β₋) ≠ 0, so the cone they span contains no line and
cannot hold both d_j and −d_j. Two frictional contacts whose connecting line lies inside both
cones (antipodal fingertips on a ball) pass, given enough load: the closer that line is to a
cone's edge, the larger the load the margin asks for (tests/test_gripper.py). Any superset of a
closing set passes too.

Size: 12 m variables (m contacts) and 18 equalities + 6 m inequalities per knot of the window.
Rows are scaled to O(1): equalities divided by δ, load rows by m g. Knots are 1..N (interval k's
forces λ_n,·,k act at knot k). The friction model is the planar one (eqs. 8–16).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows
from cto.errors import CtoError
from cto.kinds import Context, Kind, check_joints
from cto.nlp import Vars
from cto.registry import not_one_of_message
from cto.spec.parse import Where, check
from cto.symbolic.kinematics import Kinematics

# the six test directions in (f_x, f_z, τ_y / L): rows of D
TEST_DIRECTIONS = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=float)
EDGES = (1.0, -1.0)


@dataclass(frozen=True, kw_only=True)
class ForceClosureParams:
    """``contacts`` (on ``object``) hold it in force closure at every knot of ``window``
    ([first, last], 1..N, inclusive), resisting a push of ``disturbance`` (N) along ±x, ±z and
    a twist of ``disturbance`` × ``torque_arm`` (N m) with their present normal forces."""

    object: str
    contacts: tuple[str, ...] = field(metadata=check(non_empty=True))
    window: tuple[int, int] = field(metadata=check(minimum=1, knot=True))
    disturbance: float = field(metadata=check(exclusive_minimum=0.0))
    torque_arm: float = field(metadata=check(exclusive_minimum=0.0))


def edge_wrenches(points: ca.SX, normals: ca.SX, origin: ca.SX, mu: np.ndarray, sign: np.ndarray, arm: float) -> ca.SX:
    """(3, 2 m) wrenches (f_x, f_z, τ_y / L) on the object of the cone edges of m contacts, per
    unit normal force; column 2 i + e is contact i's edge e (+ then −). Points, normals (3, m)."""
    cols = []
    for i in range(points.shape[1]):
        n = normals[:, i]
        t = ca.cross(ca.DM([0.0, 1.0, 0.0]), n)
        r = points[:, i] - origin
        for e in EDGES:
            f = sign[i] * (n + e * mu[i] * t)
            cols.append(ca.vertcat(f[0], f[2], (r[2] * f[0] - r[0] * f[2]) / arm))
    return ca.horzcat(*cols)


def closure_rows(W: ca.SX, beta: ca.SX, load: ca.SX, disturbance: float, force_scale: float) -> tuple[ca.SX, ca.SX]:
    """The rows of one knot: equalities (6·3,) Σ β W / δ − d_j (= 0) and load rows (6·m,)
    (Σ_e β − λ_n) / m g (≤ 0). ``beta`` (6·2 m,) ordered test, contact, edge; ``load`` (m,) N."""
    m = W.shape[1] // 2
    eq, ineq = [], []
    for j, d in enumerate(TEST_DIRECTIONS):
        b = beta[j * 2 * m : (j + 1) * 2 * m]
        eq.append(W @ b / disturbance - ca.DM(d))
        for i in range(m):
            ineq.append((b[2 * i] + b[2 * i + 1] - load[i]) / force_scale)
    return ca.vertcat(*eq), ca.vertcat(*ineq)


def _geometry(x: Vars, p: ForceClosureParams) -> tuple[ca.Function, np.ndarray, np.ndarray]:
    """q -> (touching points (3, m), normals (3, m), object origin (3,)); friction μ (m,) and
    the sign of each contact's force on the object (m,)."""
    if not x.contacts:
        raise CtoError("force_closure needs the problem's contact geometry (Vars.contacts is empty)")
    q = ca.SX.sym("q", x.robot.nq)
    kin = Kinematics(x.robot, q, ca.SX.zeros(x.robot.nv))
    points, normals, mu, sign = [], [], [], []
    for name in p.contacts:
        c = x.contacts[x.contact_names.index(name)]
        if c.surface.link == p.object:
            sign.append(-1.0)
        elif c.spec.link == p.object:
            sign.append(1.0)
        else:
            raise CtoError(
                f"force_closure: contact {name!r} does not touch {p.object!r} (its link is {c.spec.link!r}, "
                f"its surface {c.surface.name!r} is carried by {c.surface.link or 'the world'!r})"
            )
        frame = c.geometry.frame(kin, c.spec, c.surface)
        points.append(frame.point)
        normals.append(frame.normal)
        mu.append(c.spec.friction)
    _, origin = kin.link_pose(p.object)
    fn = ca.Function("grasp_geometry", [q], [ca.horzcat(*points), ca.horzcat(*normals), origin])
    return fn, np.array(mu), np.array(sign)


def force_closure(x: Vars, p: ForceClosureParams) -> ConstraintRows:
    geometry, mu, sign = _geometry(x, p)
    m = len(p.contacts)
    first, last = p.window
    knots = list(range(first, last + 1))
    force_scale = x.robot.total_mass * max(float(np.linalg.norm(x.gravity)), 9.81)
    beta = x.declare("weights", len(TEST_DIRECTIONS) * 2 * m, len(knots), lower=0.0, scale=force_scale)
    rows = [x.contact_names.index(c) for c in p.contacts]
    eqs, ineqs = [], []
    for col, k in enumerate(knots):
        P, Nrm, o = geometry(x.q[:, k])
        W = edge_wrenches(P, Nrm, o, mu, sign, p.torque_arm)
        load = ca.vertcat(*[x.contact["normal"][r, k - 1] for r in rows])
        eq, ineq = closure_rows(W, beta[:, col], load, p.disturbance, force_scale)
        eqs.append(eq)
        ineqs.append(ineq)
    g = ca.vertcat(*eqs, *ineqs)
    n_eq, n_in = sum(e.shape[0] for e in eqs), sum(i.shape[0] for i in ineqs)
    lower = np.concatenate([np.zeros(n_eq), np.full(n_in, -np.inf)])
    upper = np.zeros(n_eq + n_in)
    return ConstraintRows(g, lower, upper)


def validate(p: ForceClosureParams, ctx: Context, where: Where) -> None:
    if p.object not in ctx.robot.link_index:
        raise where.key("object").error(
            not_one_of_message(p.object, "link", ctx.robot.link_names, ctx.robot.name)
        )
    check_joints(p.contacts, ctx.contacts, where.key("contacts"), "contact")
    for i, name in enumerate(p.contacts):
        if name in p.contacts[:i]:
            raise where.key("contacts").index(i).error(f"duplicate contact {name!r}")
    first, last = p.window
    if last < first:
        raise where.key("window").error(f"the window ends before it starts: [{first}, {last}]")
    if last > ctx.steps:
        raise where.key("window").index(1).error(f"must be a knot 1..{ctx.steps}, got {last}")


def example(ctx: Context) -> dict[str, Any] | None:
    """On a robot with an object link named ``ball`` (problems/gripper_lift.yaml): the
    contacts whose names end in ``_ball``."""
    held = [c for c in ctx.contacts if c.endswith("_ball")]
    if "ball" not in ctx.robot.link_index or not held:
        return None
    return {"object": "ball", "contacts": held, "window": [1, ctx.steps], "disturbance": 0.5, "torque_arm": 0.05}


CONSTRAINTS.register("force_closure")(Kind(ForceClosureParams, force_closure, validate, example))
