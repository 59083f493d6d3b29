"""Inverse dynamics (recursive Newton–Euler) as CasADi SX, and configuration integration."""

from __future__ import annotations

import casadi as ca
import numpy as np

from cto.robot import Robot
from cto.symbolic.joints import JOINT_KINDS
from cto.symbolic.kinematics import Kinematics
from cto.symbolic.spatial import force_cross, force_to_parent, inertia_times, motion_cross, motion_to_child


def rnea(kin: Kinematics, a: ca.SX, gravity: np.ndarray) -> ca.SX:
    """τ = M(q) a + C(q, v) v + g(q) (nv,), pinocchio's RNEA with base acceleration −gravity."""
    robot = kin.robot
    acc: list[tuple[ca.SX, ca.SX]] = []
    wrench: list[list[ca.SX]] = []
    for i, j in enumerate(robot.joints):
        if j.parent < 0:
            a_p, al_p = ca.SX(ca.DM(-np.asarray(gravity, dtype=float))), ca.SX.zeros(3)
        else:
            a_p, al_p = acc[j.parent]
        a_i, al_i = motion_to_child(kin.local[i], a_p, al_p)
        S_lin, S_ang = kin.subspace[i]
        v_i, w_i = kin.twist[i]
        v_j, a_j = kin.v[j.v_slice], a[j.v_slice]
        c_lin, c_ang = motion_cross(v_i, w_i, S_lin @ v_j, S_ang @ v_j)
        a_i = a_i + S_lin @ a_j + c_lin
        al_i = al_i + S_ang @ a_j + c_ang
        acc.append((a_i, al_i))
        I = j.inertia
        f, m = inertia_times(I.mass, I.lever, I.inertia, a_i, al_i)
        h_f, h_m = inertia_times(I.mass, I.lever, I.inertia, v_i, w_i)
        x_f, x_m = force_cross(v_i, w_i, h_f, h_m)
        wrench.append([f + x_f, m + x_m])
    tau: list[ca.SX] = [ca.SX()] * len(robot.joints)
    for i in reversed(range(len(robot.joints))):
        j = robot.joints[i]
        f, m = wrench[i]
        S_lin, S_ang = kin.subspace[i]
        tau[i] = S_lin.T @ f + S_ang.T @ m
        if j.parent >= 0:
            f_p, m_p = force_to_parent(kin.local[i], f, m)
            wrench[j.parent][0] = wrench[j.parent][0] + f_p
            wrench[j.parent][1] = wrench[j.parent][1] + m_p
    return ca.vertcat(*tau)


def integrate(q: ca.SX, dv: ca.SX, robot: Robot | None = None) -> ca.SX:
    """q ⊕ dv (nq,): the configuration reached from q (nq,) by the velocity-space step dv (nv,),
    e.g. ``dv = h v``; pinocchio's ``integrate``.

    Joint by joint: a sum for one-DOF coordinates, q · exp6(dv) for a free flyer and
    q ⊗ exp(dv) for a spherical joint (:mod:`cto.symbolic.lie`). ``robot`` may be left out
    when every joint is one-DOF (then nq == nv and this is q + dv, as it is for such a robot);
    a size mismatch says it was needed.
    """
    if robot is None or robot.vector_space:
        if q.numel() != dv.numel():
            raise ValueError(
                f"integrate: q has {q.numel()} rows and dv {dv.numel()}: a robot with quaternion joints needs robot="
            )
        return q + dv
    return ca.vertcat(*(JOINT_KINDS[j.kind].integrate(q[j.q_slice], dv[j.v_slice]) for j in robot.joints))


def difference(q0: ca.SX, q1: ca.SX, robot: Robot) -> ca.SX:
    """q1 ⊖ q0 (nv,): the step dv with q0 ⊕ dv = q1; pinocchio's ``difference``.

    Joint by joint: q1 − q0 for one-DOF coordinates, log6(M0⁻¹ M1) for a free flyer and
    log3(q0* ⊗ q1) for a spherical joint, rotation angle in [0, π]. It depends only on the
    rotations the quaternions stand for (their sign and norm do not matter), so it is the
    residual for periodic, symmetric or final-pose conditions on a floating base, where a plain
    subtraction of quaternions is not. For a robot of one-DOF joints only it is q1 − q0.
    """
    if robot.vector_space:
        return q1 - q0
    return ca.vertcat(*(JOINT_KINDS[j.kind].difference(q0[j.q_slice], q1[j.q_slice]) for j in robot.joints))


def make_integrate(robot: Robot) -> ca.Function:
    """``integrate(q (nq,), dv (nv,)) -> q_next (nq,)``."""
    q, dv = ca.SX.sym("q", robot.nq), ca.SX.sym("dv", robot.nv)
    return ca.Function("integrate", [q, dv], [integrate(q, dv, robot)], ["q", "dv"], ["q_next"])


def make_difference(robot: Robot) -> ca.Function:
    """``difference(q0 (nq,), q1 (nq,)) -> dv (nv,)``."""
    q0, q1 = ca.SX.sym("q0", robot.nq), ca.SX.sym("q1", robot.nq)
    return ca.Function("difference", [q0, q1], [difference(q0, q1, robot)], ["q0", "q1"], ["dv"])


def make_inverse_dynamics(robot: Robot, gravity: np.ndarray) -> ca.Function:
    """``rnea(q (nq,), v (nv,), a (nv,)) -> tau (nv,)``."""
    q, v, a = ca.SX.sym("q", robot.nq), ca.SX.sym("v", robot.nv), ca.SX.sym("a", robot.nv)
    return ca.Function("rnea", [q, v, a], [rnea(Kinematics(robot, q, v), a, gravity)], ["q", "v", "a"], ["tau"])
