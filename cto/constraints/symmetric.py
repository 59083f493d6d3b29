"""Half-gait symmetry (eq. 39): the final state is the initial state mirrored.

q_N = P q_0 and v_N = P v_0 on every coordinate not excluded, where P (n, n) is a signed
permutation, (P x)_i = s_i x_σ(i): σ swaps the joints of each declared pair (left ↔ right) and
fixes the others, s_i = −1 for the joints in ``flip``. P must be an involution (P P = I: a half
gait mirrored twice is the full gait), so a pair's joints flip together or not at all.
Coordinates that advance over a step (base x position) are ``exclude``d; their advance is the
``stride`` kind's job. Eq. (39) states this on the CoM and pitch; on a planar floating base with
identical legs from one hip point it is the same condition written on the base coordinates.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows, equal
from cto.kinds import Context, Kind, check_joints
from cto.nlp import Vars
from cto.spec.parse import Where, check


@dataclass(frozen=True)
class Mirror:
    """The signed permutation matrix P (n, n) of a mirror map."""

    matrix: np.ndarray

    def apply(self, x: np.ndarray | ca.SX) -> np.ndarray | ca.SX:
        """P x for x (n,) or (n, k), numeric or symbolic."""
        if isinstance(x, ca.SX):
            return ca.DM(self.matrix) @ x
        return self.matrix @ np.asarray(x, dtype=float)


@dataclass(frozen=True, kw_only=True)
class Excluded:
    """Coordinates left out of the symmetry: positions ``q`` and velocities ``v`` by joint name."""

    q: tuple[str, ...] = ()
    v: tuple[str, ...] = ()


@dataclass(frozen=True, kw_only=True)
class SymmetricParams:
    """``pairs``: joints swapped by the mirror; ``flip``: joints whose sign it changes."""

    pairs: tuple[tuple[str, str], ...] = field(metadata=check(non_empty=True))
    flip: tuple[str, ...] = ()
    exclude: Excluded = Excluded()


def mirror_map(
    joint_names: list[str], pairs: tuple[tuple[str, str], ...], flip: tuple[str, ...], where: Where
) -> Mirror:
    """P of ``pairs`` and ``flip``; a joint named twice, or P P ≠ I, is a SpecError at its key."""
    n = len(joint_names)
    source = np.arange(n)
    seen: dict[str, str] = {}
    for i, pair in enumerate(pairs):
        at = where.key("pairs").index(i)
        check_joints(pair, joint_names, at)
        for k, name in enumerate(pair):
            if name in seen:
                raise at.index(k).error(f"{name!r} appears twice in the mirror map (first at {seen[name]})")
            seen[name] = at.index(k).key_path
        a, b = (joint_names.index(name) for name in pair)
        source[a], source[b] = b, a
    check_joints(flip, joint_names, where.key("flip"))
    sign = np.ones(n)
    for k, name in enumerate(flip):
        if sign[joint_names.index(name)] < 0:
            raise where.key("flip").index(k).error(f"{name!r} is listed twice")
        sign[joint_names.index(name)] = -1.0
    P = np.zeros((n, n))
    P[np.arange(n), source] = sign
    if not np.array_equal(P @ P, np.eye(n)):
        odd = [joint_names[i] for i in range(n) if sign[i] != sign[source[i]]]
        raise where.key("flip").error(
            f"the mirror applied twice is not the identity: flip both joints of a pair or neither ({', '.join(odd)})"
        )
    return Mirror(P)


def symmetric(x: Vars, p: SymmetricParams) -> ConstraintRows:
    mirror = mirror_map(x.joint_names, p.pairs, p.flip, Where("symmetric"))  # validated: cannot raise here
    exprs: list[ca.SX] = []
    for block, excluded in ((x.q, p.exclude.q), (x.v, p.exclude.v)):
        image = mirror.apply(block[:, 0])
        exprs += [block[i, -1] - image[i] for i, name in enumerate(x.joint_names) if name not in excluded]
    return equal(exprs, [0.0] * len(exprs))


def validate(p: SymmetricParams, ctx: Context, where: Where) -> None:
    mirror_map(ctx.robot.joint_names, p.pairs, p.flip, where)
    check_joints(p.exclude.q, ctx.robot.joint_names, where.key("exclude").key("q"))
    check_joints(p.exclude.v, ctx.robot.joint_names, where.key("exclude").key("v"))


CONSTRAINTS.register("symmetric")(Kind(SymmetricParams, symmetric, validate))
