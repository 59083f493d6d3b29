"""Half-gait symmetry (eq. 39): the final state is the initial state mirrored.

q_N = P q_0 and v_N = P v_0 on every coordinate not excluded, where P (n, n) is a signed
permutation, (P x)_i = s_i x_σ(i): σ swaps the joints of each declared pair (left ↔ right) and
fixes the others, s_i = −1 for the joints in ``flip``. P must be an involution (P P = I: a half
gait mirrored twice is the full gait), so a pair's joints flip together or not at all. On a
floating base q and v have their own names (``root_joint.y``, ``root_joint.vy``) and so their
own P: a name in ``flip`` or ``pairs`` acts on the block it names. The mirror about the x–z
plane flips y, qx, qz of the base's pose (R ↦ S R S with S = diag(1, −1, 1) takes the
quaternion (qx, qy, qz, qw) to (−qx, qy, −qz, qw)) and vy, wx, wz of its twist. A quaternion,
mapped onto itself by P, is mirrored through difference: the rotation vector from P q_0 to q_N
(3 rows, rad) is 0, whichever sign either quaternion has.
``passive_pairs`` mirrors the state that switched passive elements carry across knots (a
clutch's engagement c, :mod:`cto.passive.clutch`): the half before this one is this one
mirrored, so over the interval before knot 0 element A had the engagement that its partner B
has over interval N, and eq. (42) holds at the wrap like at every knot,

    l_A(q_0) (c_A,1 − c_B,N) = 0        (and the same with A, B swapped)

(knot 0 of this half is knot N of the one before, where its A was this half's B; with q_N = P q_0
the same condition reads l_B(q_N) (c_A,1 − c_B,N) = 0 at this half's end). A pair [A, A] is an
element the mirror maps onto itself (its wrap is c_A,N → c_A,1). The rows join the clutch's own
switch rows (:func:`cto.passive.symbolic.switch_rows`, through ``Model.wrap``), so they relax
along ε and the energy audit and verify book the wrap as knot 0's switch. A paired element has no
``initial`` (its state before knot 0 is its partner's), and the mirror must take its partner's
spring onto its own (|l_A(P q)| = |l_B(q)| at sample configurations).
Coordinates that advance over a step (base x position) are ``exclude``d; their advance is the
``stride`` kind's job. Eq. (39) states this on the CoM and pitch; on a planar floating base with
identical legs from one hip point it is the same condition written on the base coordinates.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows, equal
from cto.kinds import Context, Kind, check_coordinates, check_joints, check_velocities
from cto.nlp import Vars
from cto.passive.element import Element
from cto.passive.symbolic_at import SymbolicAt
from cto.registry import not_one_of_message
from cto.robot import Robot
from cto.spec.model import CoordinateNames
from cto.spec.parse import Where
from cto.symbolic.lie import so3_difference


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
class SymmetricParams:
    """``pairs``: joints swapped by the mirror; ``flip``: joints whose sign it changes (a single
    floating body's mirror is flips alone)."""

    pairs: tuple[tuple[str, str], ...] = ()
    flip: tuple[str, ...] = ()
    exclude: CoordinateNames = field(default_factory=CoordinateNames)  # coordinates left out of the symmetry
    passive_pairs: tuple[tuple[str, str], ...] = ()  # switched passive elements the mirror swaps (clutches)

    def passive_wrap(self) -> tuple[tuple[str, str], ...]:
        """(element, predecessor) of ``Model.wrap``: each of a pair precedes the other."""
        return tuple(dict([*self.passive_pairs, *((b, a) for a, b in self.passive_pairs)]).items())

    def repeats(self, coordinates: list[str], velocities: list[str]) -> tuple[set[str], set[str]]:
        """The coordinates and velocities whose final value this ties to the initial one (mirrored):
        all but the excluded (:mod:`cto.lint`)."""
        return set(coordinates) - set(self.exclude.q), set(velocities) - set(self.exclude.v)


def mirror_map(
    joint_names: list[str],
    pairs: tuple[tuple[str, str], ...],
    flip: tuple[str, ...],
    where: Where,
    others: list[str] | None = None,
) -> Mirror:
    """P of ``pairs`` and ``flip`` on the rows ``joint_names``; a joint named twice, or P P ≠ I,
    is a SpecError at its key. ``others``: the names of the other block (v's, when these are
    q's); a pair or flip of those names alone is that block's and left out here."""
    n = len(joint_names)
    mine = set(joint_names)
    theirs = set(others or ()) - mine
    source = np.arange(n)
    seen: dict[str, str] = {}
    for i, pair in enumerate(pairs):
        at = where.key("pairs").index(i)
        if all(name in theirs for name in pair):
            continue
        check_joints(pair, joint_names, at)
        for k, name in enumerate(pair):
            if name in seen:
                raise at.index(k).error(f"{name!r} appears twice in the mirror map (first at {seen[name]})")
            seen[name] = at.index(k).key_path
        a, b = (joint_names.index(name) for name in pair)
        source[a], source[b] = b, a
    check_joints(flip, [*joint_names, *sorted(theirs)], where.key("flip"))
    sign = np.ones(n)
    for k, name in enumerate(flip):
        if name in theirs:
            continue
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
    q_names, v_names = x.joint_names, x.velocity_names
    where = Where("symmetric")  # validated: nothing raises here
    exprs: list[ca.SX] = []
    for block, names, others, excluded in ((x.q, q_names, v_names, p.exclude.q), (x.v, v_names, q_names, p.exclude.v)):
        image = mirror_map(names, p.pairs, p.flip, where, others).apply(block[:, 0])
        quaternion = _quaternion_rows(x.robot) if block is x.q else {}
        for i, name in enumerate(names):
            if name in excluded:
                continue
            if i not in quaternion:
                exprs.append(block[i, -1] - image[i])
            elif quaternion[i].start == i:  # its three rows, at its first component
                rows = quaternion[i]
                turn = so3_difference(image[rows], block[rows, -1])
                exprs += [turn[r] for r in range(3)]
    return equal(exprs, [0.0] * len(exprs))


def _quaternion_rows(robot: Robot) -> dict[int, slice]:
    """Each q row of a quaternion → the rows of that quaternion."""
    return {
        i: j.rotation_slice
        for j in robot.joints
        if j.rotation_slice is not None
        for i in range(j.rotation_slice.start, j.rotation_slice.stop)
    }


def validate(p: SymmetricParams, ctx: Context, where: Where) -> None:
    robot = ctx.robot
    if not p.pairs and not p.flip:
        raise where.error("a symmetric constraint needs 'pairs' (joints the mirror swaps) or 'flip' (signs it changes)")
    mirror = mirror_map(robot.coordinate_names, p.pairs, p.flip, where, robot.velocity_names)
    mirror_map(robot.velocity_names, p.pairs, p.flip, where, robot.coordinate_names)
    _check_passive_pairs(p.passive_pairs, ctx, mirror, where.key("passive_pairs"))
    check_coordinates(p.exclude.q, robot, where.key("exclude").key("q"))
    check_velocities(p.exclude.v, robot, where.key("exclude").key("v"))
    for j in robot.joints:
        rows = j.rotation_slice
        if rows is None:
            continue
        names = robot.coordinate_names[rows]
        out = [i for i in range(robot.nq) if not rows.start <= i < rows.stop]
        if np.any(mirror.matrix[rows][:, out]):
            raise where.key("pairs").error(
                f"the mirror must map {', '.join(names)} among themselves: a quaternion stays one"
            )
        excluded = [n for n in names if n in p.exclude.q]
        if excluded and len(excluded) < 4:
            raise (
                where.key("exclude")
                .key("q")
                .error(f"the orientation of {j.name!r} is one rotation: exclude all of {', '.join(names)} or none")
            )


def _check_passive_pairs(pairs: tuple[tuple[str, str], ...], ctx: Context, mirror: Mirror, where: Where) -> None:
    """Each name a switched element, named once, of the same kind as its partner, without an
    ``initial`` (its state before knot 0 is its partner's), and the mirror maps the partner's
    rest onto its own (:func:`_check_mirrored`)."""
    elements = {e.name: e for e in ctx.passive}
    switched = [name for name, e in elements.items() if e.switched]
    seen: dict[str, str] = {}
    for i, pair in enumerate(pairs):
        at = where.index(i)
        for k, name in enumerate(pair):
            if name not in elements:
                raise at.index(k).error(not_one_of_message(name, "switched passive element", switched))
            e = elements[name]
            if not e.switched:
                raise at.index(k).error(
                    f"{name!r} is a {e.kind}: it carries no state across knots to mirror (switched elements: {', '.join(switched)})"
                )
            if e.initial() is not None:
                raise at.index(k).error(
                    f"{name!r} has an initial state; mirrored, its state before knot 0 is its partner's: drop its 'initial'"
                )
        a, b = (elements[name] for name in pair)
        if (a.kind, a.variables) != (b.kind, b.variables):
            raise at.error(f"{a.name!r} is a {a.kind} and {b.name!r} a {b.kind}: the mirror swaps elements of one kind")
        for k, name in enumerate(dict.fromkeys(pair)):
            if name in seen:
                raise at.index(k).error(f"{name!r} appears twice in passive_pairs (first at {seen[name]})")
            seen[name] = at.index(k).key_path
        _check_mirrored(a, b, ctx.robot, mirror, at)


def _check_mirrored(a: Element, b: Element, robot: Robot, mirror: Mirror, where: Where) -> None:
    """|l_a(P q)| = |l_b(q)| (1e-9) for the deflections l of the two elements' switches at three
    sample configurations q (the neutral one moved by a fixed random twist): the mirror takes
    b's spring onto a's (its joint pair, its rest), so the two are at rest on the same knots."""
    qs = ca.SX.sym("q", robot.nq)
    at = SymbolicAt(robot, qs, ca.SX.zeros(robot.nv))
    before, after = ({var.name: value for var in e.variables} for e, value in ((a, 0.0), (a, 1.0)))
    deflections = [ca.vertcat(*[s.deflection for s in e.switches(at, before, after)]) for e in (a, b)]
    l_a, l_b = (ca.Function("l", [qs], [d]) for d in deflections)
    rng = np.random.default_rng(0)
    for _ in range(3):
        q = robot.integrate(robot.neutral(), rng.normal(0.0, 0.3, robot.nv))
        la, lb = np.abs(np.array(l_a(mirror.apply(q)))).ravel(), np.abs(np.array(l_b(q))).ravel()
        if not np.allclose(la, lb, rtol=0.0, atol=1e-9):
            raise where.error(
                f"the mirror does not take {b.name!r} onto {a.name!r}: at a sample configuration q, "
                f"|l| of {a.name!r} at the mirrored q is {la[0]:.4g}, of {b.name!r} at q {lb[0]:.4g} "
                "(pair the elements whose joints the mirror swaps, with equal rests)"
            )


def example(ctx: Context) -> dict[str, Any] | None:
    """Joints named ``*_left`` paired with their ``*_right``, the first coordinate excluded."""
    names = ctx.robot.coordinate_names
    pairs = [[n, n[: -len("_left")] + "_right"] for n in names if n.endswith("_left") and n[: -len("left")] + "right" in names]
    return {"pairs": pairs, "exclude": {"q": [names[0]]}} if pairs else None


CONSTRAINTS.register("symmetric")(Kind(SymmetricParams, symmetric, validate, example))
