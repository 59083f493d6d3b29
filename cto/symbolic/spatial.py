"""Spatial algebra on CasADi SX, in pinocchio's conventions.

A pose is (R, p): rotation (3×3) and translation (3,) of a child frame in its parent.
A motion (twist) is (v, w) and a force (wrench) is (f, n), both expressed in a frame at its origin.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

Pose = tuple[ca.SX, ca.SX]


def skew(a: ca.SX) -> ca.SX:
    return ca.vertcat(
        ca.horzcat(0, -a[2], a[1]),
        ca.horzcat(a[2], 0, -a[0]),
        ca.horzcat(-a[1], a[0], 0),
    )


def axis_rotation(axis: np.ndarray, angle: ca.SX) -> ca.SX:
    """Rodrigues' formula; exact zeros of a coordinate axis fold away in SX."""
    K = ca.SX(skew(ca.DM(axis)))
    return ca.SX.eye(3) + ca.sin(angle) * K + (1 - ca.cos(angle)) * (K @ K)


def compose(a: Pose, b: Pose) -> Pose:
    Ra, pa = a
    Rb, pb = b
    return Ra @ Rb, pa + Ra @ pb


def motion_to_child(M: Pose, v: ca.SX, w: ca.SX) -> tuple[ca.SX, ca.SX]:
    """A twist at the parent origin, re-expressed at the child origin (M = parent_M_child)."""
    R, p = M
    return R.T @ (v + ca.cross(w, p)), R.T @ w


def force_to_parent(M: Pose, f: ca.SX, n: ca.SX) -> tuple[ca.SX, ca.SX]:
    """A wrench at the child origin, re-expressed at the parent origin."""
    R, p = M
    f_p = R @ f
    return f_p, R @ n + ca.cross(p, f_p)


def motion_cross(v: ca.SX, w: ca.SX, v2: ca.SX, w2: ca.SX) -> tuple[ca.SX, ca.SX]:
    return ca.cross(w, v2) + ca.cross(v, w2), ca.cross(w, w2)


def force_cross(v: ca.SX, w: ca.SX, f: ca.SX, n: ca.SX) -> tuple[ca.SX, ca.SX]:
    return ca.cross(w, f), ca.cross(w, n) + ca.cross(v, f)


def inertia_times(mass: float, com: np.ndarray, I_com: np.ndarray, v: ca.SX, w: ca.SX) -> tuple[ca.SX, ca.SX]:
    """Spatial inertia (about the frame origin) times a twist: the momentum wrench."""
    c = ca.DM(com)
    f = mass * (v - ca.cross(c, w))
    return f, ca.DM(I_com) @ w + ca.cross(c, f)
