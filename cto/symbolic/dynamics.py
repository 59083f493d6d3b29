"""Inverse dynamics (recursive Newton–Euler) as CasADi SX, and configuration integration."""

from __future__ import annotations

import casadi as ca
import numpy as np

from cto.robot import Robot
from cto.symbolic.kinematics import Kinematics, joint_subspace
from cto.symbolic.spatial import force_cross, force_to_parent, inertia_times, motion_cross, motion_to_child


def rnea(kin: Kinematics, a: ca.SX, gravity: np.ndarray) -> ca.SX:
    """τ = M(q) a + C(q, v) v + g(q) (nv,), pinocchio's RNEA with base acceleration −gravity."""
    robot = kin.robot
    n = robot.nv
    acc: list[tuple[ca.SX, ca.SX]] = []
    wrench: list[list[ca.SX]] = []
    for i, j in enumerate(robot.joints):
        if j.parent < 0:
            a_p, al_p = ca.SX(ca.DM(-np.asarray(gravity, dtype=float))), ca.SX.zeros(3)
        else:
            a_p, al_p = acc[j.parent]
        a_i, al_i = motion_to_child(kin.local[i], a_p, al_p)
        S_lin, S_ang = joint_subspace(j.kind, j.axis)
        v_i, w_i = kin.twist[i]
        c_lin, c_ang = motion_cross(v_i, w_i, S_lin * kin.v[i], S_ang * kin.v[i])
        a_i = a_i + S_lin * a[i] + c_lin
        al_i = al_i + S_ang * a[i] + c_ang
        acc.append((a_i, al_i))
        I = j.inertia
        f, m = inertia_times(I.mass, I.lever, I.inertia, a_i, al_i)
        h_f, h_m = inertia_times(I.mass, I.lever, I.inertia, v_i, w_i)
        x_f, x_m = force_cross(v_i, w_i, h_f, h_m)
        wrench.append([f + x_f, m + x_m])
    tau = [ca.SX(0)] * n
    for i in reversed(range(n)):
        j = robot.joints[i]
        f, m = wrench[i]
        S_lin, S_ang = joint_subspace(j.kind, j.axis)
        tau[i] = ca.dot(S_lin, f) + ca.dot(S_ang, m)
        if j.parent >= 0:
            f_p, m_p = force_to_parent(kin.local[i], f, m)
            wrench[j.parent][0] = wrench[j.parent][0] + f_p
            wrench[j.parent][1] = wrench[j.parent][1] + m_p
    return ca.vertcat(*tau)


def integrate(q: ca.SX, dv: ca.SX) -> ca.SX:
    """q ⊕ dv: the configuration reached by moving along velocity-space step ``dv = h v``.

    Every coordinate supported today lives in a vector space, so this is a sum; a quaternion
    base will replace it with the exponential map without touching the transcription.
    """
    return q + dv


def make_inverse_dynamics(robot: Robot, gravity: np.ndarray) -> ca.Function:
    """``rnea(q, v, a) -> tau``, all (nv,)."""
    q, v, a = (ca.SX.sym(s, robot.nv) for s in "qva")
    return ca.Function("rnea", [q, v, a], [rnea(Kinematics(robot, q, v), a, gravity)], ["q", "v", "a"], ["tau"])
