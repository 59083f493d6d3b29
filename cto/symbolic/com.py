"""Centre of mass of the whole robot, as CasADi SX over :class:`Kinematics`.

p_W_com = (1/m) Σ_i m_i (p_i + R_i c_i) over the moving joint bodies i (pinocchio lumps
fixed-joint links into them), with (R_i, p_i) the world pose of joint frame i and c_i its
body's CoM in that frame; mass fixed to the world is left out, as in pinocchio's
``centerOfMass``. Its velocity is (1/m) Σ_i m_i R_i (v_i + w_i × c_i).
"""

from __future__ import annotations

import casadi as ca

from cto.robot import Robot
from cto.symbolic.kinematics import Kinematics


def com_position(kin: Kinematics) -> ca.SX:
    """p_W_com (3,) in m."""
    total = ca.SX.zeros(3)
    for i, j in enumerate(kin.robot.joints):
        R, p = kin.world[i]
        total += j.inertia.mass * (p + R @ ca.DM(j.inertia.lever))
    return total / kin.robot.total_mass


def com_velocity(kin: Kinematics) -> ca.SX:
    """v_W_com (3,) in m/s."""
    total = ca.SX.zeros(3)
    for i, j in enumerate(kin.robot.joints):
        R, _ = kin.world[i]
        v, w = kin.twist[i]
        total += j.inertia.mass * (R @ (v + ca.cross(w, ca.DM(j.inertia.lever))))
    return total / kin.robot.total_mass


def make_com(robot: Robot) -> ca.Function:
    """``com(q (nq,), v (nv,)) -> (p_com (3,), v_com (3,))``: CoM position (m) and velocity (m/s) in world."""
    q, v = ca.SX.sym("q", robot.nq), ca.SX.sym("v", robot.nv)
    kin = Kinematics(robot, q, v)
    return ca.Function("com", [q, v], [com_position(kin), com_velocity(kin)], ["q", "v"], ["p_com", "v_com"])
