"""What the symbolic layer knows of each kind of joint, one entry per ``Joint.kind``.

A kind gives the pose of the joint's moving frame in its fixed frame from the joint's own
coordinates q_j (nq_j,), its motion subspace S (the joint velocity v_j (nv_j,) moves the frame
by the twist S v_j, in the moving frame), and how its coordinates integrate a velocity step
and differ. One-DOF coordinates live in a vector space; a free flyer's are SE(3) and a
spherical joint's SO(3), with pinocchio's maps (:mod:`cto.symbolic.lie`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import casadi as ca

from cto.robot import Joint
from cto.symbolic.lie import quat_rotation, se3_difference, se3_integrate, so3_difference, so3_integrate
from cto.symbolic.spatial import Pose, axis_rotation

Subspace = tuple[ca.DM, ca.DM]  # S = (linear (3, nv_j), angular (3, nv_j))


@dataclass(frozen=True)
class JointKind:
    motion: Callable[[Joint, ca.SX], Pose]
    subspace: Callable[[Joint], Subspace]
    integrate: Callable[[ca.SX, ca.SX], ca.SX]
    difference: Callable[[ca.SX, ca.SX], ca.SX]


def _vector_add(q: ca.SX, dv: ca.SX) -> ca.SX:
    return q + dv


def _vector_difference(q0: ca.SX, q1: ca.SX) -> ca.SX:
    return q1 - q0


_ZERO, _EYE = ca.DM.zeros(3, 3), ca.DM.eye(3)

JOINT_KINDS: dict[str, JointKind] = {
    "revolute": JointKind(
        motion=lambda j, q: (axis_rotation(j.axis, q[0]), ca.SX.zeros(3)),
        subspace=lambda j: (ca.DM.zeros(3), ca.DM(j.axis)),
        integrate=_vector_add,
        difference=_vector_difference,
    ),
    "prismatic": JointKind(
        motion=lambda j, q: (ca.SX.eye(3), ca.SX(ca.DM(j.axis)) * q[0]),
        subspace=lambda j: (ca.DM(j.axis), ca.DM.zeros(3)),
        integrate=_vector_add,
        difference=_vector_difference,
    ),
    # q = (x, y, z, qx, qy, qz, qw), v = (v, ω) local: S = I6.
    "free_flyer": JointKind(
        motion=lambda j, q: (quat_rotation(q[3:]), q[:3]),
        subspace=lambda j: (ca.horzcat(_EYE, _ZERO), ca.horzcat(_ZERO, _EYE)),
        integrate=se3_integrate,
        difference=se3_difference,
    ),
    # q = (qx, qy, qz, qw), v = ω local: S = (0, I3).
    "spherical": JointKind(
        motion=lambda j, q: (quat_rotation(q), ca.SX.zeros(3)),
        subspace=lambda j: (_ZERO, _EYE),
        integrate=so3_integrate,
        difference=so3_difference,
    ),
}
