"""Configurations and velocities as a problem file names them, resolved against the robot.

A file gives q's rows by coordinate name (``x``; a free flyer's ``root_joint.z``,
``root_joint.qw``), or a free flyer's whole pose under its joint's name in the friendlier form
of :class:`cto.spec.model.PoseSpec` (``root_joint: {position: [x, y, z], rpy: [r, p, y]}``),
and v's rows by velocity name (``root_joint.vx`` … ``root_joint.wz``, the base's twist in its
own frame, pinocchio's convention) or its twist under its joint's name
(:class:`cto.spec.model.TwistSpec`, ``root_joint: {linear: [...], angular: [...]}``).
:func:`resolve_q` and :func:`resolve_v` turn either into numbers by row name, with every
quaternion whole (qx, qy, qz, qw given together or not at all: a part of a rotation means
nothing) and of unit length. Numeric only (numpy, pinocchio): the symbolic rows
that hold a configuration are :func:`cto.symbolic.configuration.coordinate_residuals`.

For a robot of one-DOF joints the coordinates are the joints and the messages say "joint", as
they always did.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pinocchio as pin

from cto.kinds import row_word
from cto.registry import not_one_of_message
from cto.robot import Joint, Robot
from cto.spec.model import QUATERNION_TOLERANCE, PoseSpec, TwistSpec
from cto.spec.parse import Where

IDENTITY = np.array([0.0, 0.0, 0.0, 1.0])  # (qx, qy, qz, qw)


def quaternion_of_rpy(rpy: Sequence[float]) -> np.ndarray:
    """The unit quaternion (qx, qy, qz, qw), qw ≥ 0, of R = Rz(yaw) Ry(pitch) Rx(roll) (rad)."""
    quat = pin.Quaternion(pin.rpy.rpyToMatrix(*(float(a) for a in rpy))).coeffs().copy()
    return -quat if quat[3] < 0 else quat


def rotations(robot: Robot) -> list[tuple[Joint, list[str]]]:
    """Each joint with a quaternion, and the names of its four coordinates (qx, qy, qz, qw)."""
    return [(j, robot.coordinate_names[j.rotation_slice]) for j in robot.joints if j.rotation_slice is not None]


def resolve_q(robot: Robot, q: Mapping[str, float | PoseSpec], where: Where) -> dict[str, float]:
    """Numbers by coordinate name from a partial configuration of a file (``where``: its ``q``);
    a SpecError at the offending key for an unknown name, a pose under a coordinate or a one-DOF
    joint, a coordinate given twice, part of a quaternion, or one of another length than 1."""
    out = _by_name(robot, q, where, "q")
    for joint, names in rotations(robot):
        present = [n for n in names if n in out]
        if not present:
            continue
        if len(present) < 4:
            missing = ", ".join(n for n in names if n not in out)
            raise where.key(present[0]).error(
                f"the orientation of {joint.name!r} is one unit quaternion: give {missing} too, or "
                f"'{joint.name}: {{rpy: [roll, pitch, yaw]}}'"
            )
        quat = np.array([out[n] for n in names])
        norm = float(np.linalg.norm(quat))
        if abs(norm - 1.0) > QUATERNION_TOLERANCE:
            raise where.key(present[0]).error(f"{', '.join(names)} must be a unit quaternion, got length {norm:.6g}")
        out.update(zip(names, (quat / norm).tolist()))
    return out


def resolve_v(robot: Robot, v: Mapping[str, float | TwistSpec], where: Where) -> dict[str, float]:
    """Numbers by velocity name from a partial velocity of a file (``where``: its ``v``); a
    SpecError at the offending key for an unknown name, a twist under a one-DOF joint or a
    velocity given twice."""
    return _by_name(robot, v, where, "v")


# What a mapping under a joint's name is called, and how it is written, per block
_FORMS = {
    "q": ("pose", "(position: [x, y, z], rpy: [roll, pitch, yaw] or quaternion: [qx, qy, qz, qw])"),
    "v": ("twist", "(linear: [vx, vy, vz], angular: [wx, wy, wz], in the joint's frame)"),
}


def _by_name(robot: Robot, given: Mapping[str, Any], where: Where, block: str) -> dict[str, float]:
    """Numbers by row name of q (``block`` 'q') or v ('v'): a number under a row's name, a
    :class:`PoseSpec` or :class:`TwistSpec` under a multi-DOF joint's name."""
    index = robot.coordinate_index if block == "q" else robot.velocity_index
    out: dict[str, float] = {}
    given_at: dict[str, str] = {}
    for name, value in given.items():
        at = where.key(name)
        if isinstance(value, (PoseSpec, TwistSpec)):
            values = _of_joint(robot, name, value, at, block)
        elif name in index:
            values = {name: float(value)}
        elif name in robot.joint_index and not robot.vector_space:  # a free flyer, with a number
            form, syntax = _FORMS[block]
            raise at.error(f"{name!r} is a {robot.joints[robot.joint_index[name]].kind} joint: give its {form} as a "
                           f"mapping {syntax}, or its rows by name")
        else:
            names = robot.coordinate_names if block == "q" else robot.velocity_names
            raise at.error(not_one_of_message(name, row_word(robot, block), names))
        for row, number in values.items():
            if row in out:
                raise at.error(f"{row!r} is given twice (also by {given_at[row]!r})")
            out[row], given_at[row] = number, name
    return out


def _of_joint(robot: Robot, name: str, spec: PoseSpec | TwistSpec, at: Where, block: str) -> dict[str, float]:
    """The rows of joint ``name`` that a pose or twist gives, by row name."""
    form, syntax = _FORMS[block]
    joint = robot.joints[robot.joint_index[name]] if name in robot.joint_index else None
    if joint is None or joint.one_dof:
        known = [j.name for j in robot.joints if not j.one_dof]
        if not known:
            raise at.error(f"{name!r}: a {form} {syntax} is for a floating base; this robot has none "
                           "(set robot.floating_base: true, or give the row as a number)")
        raise at.error(f"{name!r} is not a joint with a {form} (those are: {', '.join(known)})")
    if isinstance(spec, PoseSpec):
        parts = spec.coordinates()
        if spec.rpy is not None:
            parts |= dict(zip(("qx", "qy", "qz", "qw"), quaternion_of_rpy(spec.rpy).tolist()))
        rows = joint.coordinate_names
    else:
        parts, rows = spec.velocities(), joint.velocity_names
    by_suffix = {row.rsplit(".", 1)[1]: row for row in rows}
    missing = [suffix for suffix in parts if suffix not in by_suffix]
    if missing:
        raise at.error(f"{name!r} is a {joint.kind} joint: it has no {', '.join(missing)} (its rows: {', '.join(rows)})")
    return {by_suffix[suffix]: float(value) for suffix, value in parts.items()}


def slerp(a: np.ndarray, b: np.ndarray, s: float) -> np.ndarray:
    """The unit quaternion a fraction ``s`` ∈ [0, 1] of the way from a to b along the shorter arc."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    dot = float(a @ b)
    if dot < 0.0:
        b, dot = -b, -dot
    if dot > 1.0 - 1e-12:
        out = a + s * (b - a)
    else:
        theta = np.arccos(dot)
        out = (np.sin((1.0 - s) * theta) * a + np.sin(s * theta) * b) / np.sin(theta)
    return out / np.linalg.norm(out)


def interpolate_quaternion(points: list[tuple[int, np.ndarray]], knots: np.ndarray) -> np.ndarray:
    """(4, K) unit quaternions at ``knots`` through ``points`` (knot, quaternion), sorted by knot:
    slerp between neighbours, held before the first and after the last."""
    out = np.zeros((4, len(knots)))
    ks = [k for k, _ in points]
    for col, k in enumerate(knots):
        i = int(np.searchsorted(ks, k, side="right"))
        if i == 0:
            out[:, col] = points[0][1]
        elif i == len(points):
            out[:, col] = points[-1][1]
        else:
            (k0, a), (k1, b) = points[i - 1], points[i]
            out[:, col] = slerp(a, b, (k - k0) / (k1 - k0))
    return out
