"""Rows that hold a configuration at given coordinates, a quaternion through its rotation vector.

Four rows q_rot − q* on a quaternion's components are dependent where the transcription keeps
|q_rot| = 1 (its integrate normalises), and wrong where −q* stands for the same rotation as q*.
The rotation vector log3(q*⁻¹ ⊗ q_rot) (:func:`cto.symbolic.lie.so3_difference`, rad) is three
independent rows, zero exactly at the rotation of q*, whichever sign and norm either has.
"""

from __future__ import annotations

from collections.abc import Mapping

import casadi as ca

from cto.robot import Robot
from cto.symbolic.lie import so3_difference


def coordinate_residuals(robot: Robot, q: ca.SX, targets: Mapping[str, float]) -> tuple[list[ca.SX], list[float]]:
    """Expressions e_i and values t_i with e_i = t_i exactly where q (nq,) has the coordinates
    ``targets`` (by coordinate name, a quaternion whole, as :func:`cto.configuration.resolve_q`
    gives them): q_i = t_i for a one-DOF coordinate or a position, and for a quaternion the
    three rows of its rotation vector from the target's, = 0 (placed at its first component)."""
    rotation_of = {}
    for j in robot.joints:
        if j.rotation_slice is not None:
            for name in robot.coordinate_names[j.rotation_slice]:
                rotation_of[name] = j.rotation_slice
    exprs: list[ca.SX] = []
    values: list[float] = []
    done: set[int] = set()
    for name, value in targets.items():
        rows = rotation_of.get(name)
        if rows is None:
            exprs.append(q[robot.coordinate_index[name]])
            values.append(value)
        elif rows.start not in done:
            done.add(rows.start)
            target = ca.SX(ca.DM([targets[n] for n in robot.coordinate_names[rows]]))
            error = so3_difference(target, q[rows])
            exprs += [error[i] for i in range(3)]
            values += [0.0, 0.0, 0.0]
    return exprs, values

