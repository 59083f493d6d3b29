"""Residuals: quantities r(q_k, v_k) (rows,) of one knot, each written once, that a cost tracks
and a constraint bounds (the problem-file kinds of the same name):

  cost        weight · Σ_{k=1..N} h_k Σ_rows (r_k − target)²     (:func:`tracking`)
  constraint  min ≤ r_k ≤ max at chosen knots 0..N                (:func:`bounded`)

Each has a symbolic form, a CasADi Function of one knot's q (nq,) and v (nv,), mapped over the
knots of the trajectory (:func:`at_knots`), and a numeric twin on arrays (pinocchio, no CasADi:
q (nq, K), v (nv, K) → (rows, K)); tests/test_residuals.py checks every registered residual's
two forms against each other and its derivatives against finite differences.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import casadi as ca
import numpy as np

from cto.nlp import Vars
from cto.registry import Registry
from cto.robot import Robot
from cto.symbolic import Kinematics
from cto.symbolic.com import com_position, com_velocity


@dataclass(frozen=True)
class Residual:
    """``rows(robot)``: the names of r's rows; ``symbolic(robot)``: the Function (q (nq,), v (nv,))
    -> r (rows,); ``numeric(robot, q, v)``: r (rows, K) at K states."""

    rows: Callable[[Robot], list[str]]
    symbolic: Callable[[Robot], ca.Function]
    numeric: Callable[[Robot, np.ndarray, np.ndarray], np.ndarray]


RESIDUALS: Registry[Residual] = Registry("residual")


def _of_knot(name: str, robot: Robot, value: Callable[[Kinematics], ca.SX]) -> ca.Function:
    """The Function (q, v) -> value(kinematics at (q, v)) of ``robot``."""
    q, v = ca.SX.sym("q", robot.nq), ca.SX.sym("v", robot.nv)
    return ca.Function(name, [q, v], [value(Kinematics(robot, q, v))], ["q", "v"], [name])


def at_knots(x: Vars, name: str, knots: Sequence[int], rows: Sequence[int] | None = None) -> ca.SX:
    """Residual ``name`` at ``knots`` of the trajectory ``x`` (rows, len(knots)); ``rows``
    picks some of its rows (default: all)."""
    knots = list(knots)
    r = RESIDUALS.get(name).symbolic(x.robot).map(len(knots))(x.q[:, knots], x.v[:, knots])
    return r if rows is None else r[list(rows), :]


def tracking(x: Vars, name: str, weight: float, target: float, rows: Sequence[int] | None = None) -> ca.SX:
    """The cost weight · Σ_{k=1..N} h_k Σ_rows (r_k − target)² of residual ``name`` (r's unit² · s)."""
    err = at_knots(x, name, range(1, x.N + 1), rows) - target
    return weight * ca.sum2(x.h * ca.sum1(err**2))


def bounded(
    x: Vars, name: str, knots: Sequence[int], lower: np.ndarray, upper: np.ndarray, rows: Sequence[int] | None = None
) -> tuple[ca.SX, np.ndarray, np.ndarray]:
    """Rows g, lbg, ubg of lower_j ≤ r_j,k ≤ upper_j for residual ``name``: each picked row j
    (outer; ``lower``, ``upper`` (rows,)) at each knot k of ``knots`` (inner)."""
    knots = list(knots)
    r = at_knots(x, name, knots, rows)
    return ca.vec(ca.transpose(r)), np.repeat(lower, len(knots)), np.repeat(upper, len(knots))


# z_com (m), (1/m) Σ_i m_i (p_i + R_i c_i) of cto.symbolic.com
RESIDUALS.register("com_height")(
    Residual(
        rows=lambda robot: ["z"],
        symbolic=lambda robot: _of_knot("com_height", robot, lambda kin: com_position(kin)[2]),
        numeric=lambda robot, q, v: robot.centre_of_mass(q)[2:3],
    )
)
# ẋ_com (m/s), the forward (world x) CoM velocity
RESIDUALS.register("com_velocity")(
    Residual(
        rows=lambda robot: ["vx"],
        symbolic=lambda robot: _of_knot("com_velocity", robot, lambda kin: com_velocity(kin)[0]),
        numeric=lambda robot, q, v: robot.centre_of_mass_velocity(q, v)[0:1],
    )
)
# v (rad/s or m/s), one row per velocity of the robot (a one-DOF joint's, root_joint.vx, ...)
RESIDUALS.register("joint_velocity")(
    Residual(
        rows=lambda robot: robot.velocity_names,
        symbolic=lambda robot: _of_knot("joint_velocity", robot, lambda kin: kin.v),
        numeric=lambda robot, q, v: np.array(v, dtype=float),
    )
)
