"""Passive elements: massless springs, dampers and tendons between the robot's bodies (seed §4.4).

An element adds a generalized force τ_p (nv,) to eq. (7), evaluated where the integrator
evaluates the inverse dynamics, (q_e, v_e) (:mod:`cto.integrators`; backward Euler: (q_k, v_k),
midpoint: (q_{k−1} ⊕ Δ/2, v̄)):

    h [RNEA(q_e, v_e, (v_k − v_{k−1})/h) − B u − τ_contact − τ_limits − τ_p(q_e, v_e, x_k)] = 0,

split into its conservative part τ_el (the spring; −∂E/∂q of the element's stored energy E(q),
J; a loop closure's constraint force, which stores nothing, is booked there too) and its damping
part τ_d (−c times a velocity, so τ_d·w ≤ 0). x_k are the element's own
variables over interval k (a tendon's tension), which only the transcription creates, named
``<element>.<variable>`` (one NLP block (rows, N) each, and the same key in ``Result.extras``).
Some elements add complementarity pairs (:class:`cto.friction.Pair`), which then go through
the relaxation and the exact ε = 0 stage like every contact pair; a ``bilateral`` one (a loop
closure) adds equalities g(q_k) = 0 at the knots (:func:`cto.passive.symbolic.closure_rows`); a
switched one (a clutch, :mod:`cto.passive.clutch`) adds at each knot between two intervals the
products l(q_k) Δ_k = 0 of a :class:`~cto.passive.element.Switch` (:func:`cto.passive.symbolic.switch_rows`), and
names a mode per interval for the timeline.

Every formula is written once against an :class:`~cto.passive.element.At` (a configuration q
(nq,), a velocity v (nv,), world positions and Jacobians of body points; what an element is, by
concern, is :class:`cto.passive.element.Element`): :class:`cto.passive.symbolic_at.SymbolicAt` gives one of
CasADi expressions for the transcription, :class:`NumericAt` one of pinocchio numbers for
verify, the energy audit and the LCP replay, so the checks evaluate the planner's law from
numbers (with pinocchio's Jacobians, not cto's CasADi kinematics).

A kind is one module registering a :class:`PassiveKind`: its parameters, a ``validate``
against the robot, a ``build`` that turns one entry into elements, and an ``example`` entry on
a given robot that the contract tests use (tests/test_springs.py runs every registered kind).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, Protocol

import numpy as np

from cto.arraymath import dot
from cto.friction import Pair, Variable
from cto.kinds import Kind
from cto.passive.element import At, Element, PointSpec, Switch
from cto.registry import Registry, not_one_of_message
from cto.robot import Robot
from cto.spec.parse import Where, check


LENGTH_FLOOR = 1e-9  # m: L = √(|p_a − p_b|² + δ²) stays differentiable where the two points meet


@dataclass(frozen=True, kw_only=True)
class PassiveParams:
    """Fields every entry has: a name (default ``<kind>_<i>``, i its index under ``passive``)."""

    name: str | None = field(default=None, metadata=check(non_empty=True))


class Unswitched:
    """What an element that never switches answers: no switch products, no initial state, no
    mode row, no named guess."""

    switched = False
    guesses: Mapping[str, Mapping[str, float]] = MappingProxyType({})

    def switches(self, at: At, before: Mapping[str, Any], after: Mapping[str, Any]) -> list[Switch]:
        return []

    def initial(self) -> dict[str, float] | None:
        return None

    def mode(self, x: Mapping[str, Any]) -> str | None:
        return None


class Bilateral(Unswitched):
    """What a ``bilateral`` element (a constraint of the mechanism, :meth:`Element.closure`)
    answers besides its closure and force: no complementarity pair, no law (its force is the
    dynamics' to decide), no stored energy."""

    stepper = "bilateral"

    def pairs(self, at: At, x: Mapping[str, Any]) -> list[Pair]:
        return []

    def law(self, at: At) -> dict[str, float]:
        return {}

    def energy(self, at: At, x: Mapping[str, Any]) -> Any:
        return 0.0


PassiveBuild = Callable[[Any, Robot, str], tuple[Element, ...]]


@dataclass(frozen=True)
class PassiveKind(Kind[PassiveBuild]):
    """A registered kind: ``build(params, robot, name)`` → its elements; ``example(robot)`` → a
    valid entry (a mapping without ``kind``) on ``robot``, for the contract tests, or None when
    the kind has none on that robot."""

    example: Callable[[Robot], dict[str, Any] | None] | None = None


PASSIVE: Registry[PassiveKind] = Registry("passive element kind")


# ---------------------------------------------------------------------------------------------
# shared geometry


def line(at: At, a: PointSpec, b: PointSpec) -> tuple[Any, Any]:
    """The length L = √(|p_a − p_b|² + δ²) (m) between two body points and its gradient
    ∇L = (J_a − J_b)ᵀ û (nv,), û = (p_a − p_b)/L: a tension T ≥ 0 pulling the points together
    has the generalized force −T ∇L, and L̇ = ∇L·v."""
    d = at.position(a) - at.position(b)
    length = (dot(d, d) + LENGTH_FLOOR**2) ** 0.5
    gradient = (at.jacobian(a) - at.jacobian(b)).T @ (d / length)
    return length, gradient


def body_anchors(robot: Robot, joint: str) -> tuple[PointSpec, PointSpec]:
    """Points on the bodies a joint connects, for drawing: the parent body's centre of mass (the
    joint's origin when the parent is the world) and the child body's, each in a link's frame."""
    j = robot.joint_index[joint]
    parent = robot.joints[j].parent
    if parent < 0:
        origin = robot.joints[j].placement.translation
        return PointSpec(point=tuple(float(c) for c in origin)), _centre(robot, j)
    return _centre(robot, parent), _centre(robot, j)


def _centre(robot: Robot, joint: int) -> PointSpec:
    """The centre of mass of the body that joint ``joint`` moves, in the frame of its first link."""
    link = next(lk for lk in robot.links if lk.joint == joint)
    com = link.placement.actInv(robot.joints[joint].inertia.lever)
    return PointSpec(link=link.name, point=tuple(float(c) for c in com))


def check_point(p: PointSpec, robot: Robot, where: Where) -> None:
    if p.link is not None and p.link not in robot.link_index:
        raise where.key("link").error(not_one_of_message(p.link, "link", robot.link_names, robot.name))


def check_one_dof_joint(joint: str, robot: Robot, where: Where, what: str) -> None:
    if joint not in robot.joint_index:
        raise where.error(not_one_of_message(joint, "joint", robot.joint_names, robot.name))
    j = robot.joints[robot.joint_index[joint]]
    if not j.one_dof:
        raise where.error(f"{joint!r} is a {j.kind} joint ({j.nv} velocities); {what} one-DOF joints only")


def check_line(a: PointSpec, b: PointSpec, robot: Robot, where: Where) -> None:
    """Both points exist, and they are not on one rigid body (where a spring does nothing)."""
    check_point(a, robot, where.key("a"))
    check_point(b, robot, where.key("b"))
    body = lambda p: -1 if p.link is None else robot.links[robot.link_index[p.link]].joint
    if body(a) == body(b):
        on = "the world" if body(a) < 0 else f"the body of joint {robot.joints[body(a)].name!r}"
        raise where.key("b").error(f"a and b are both fixed to {on}: the element could never change length")


# ---------------------------------------------------------------------------------------------
# numeric evaluation (pinocchio)


class Placements(Protocol):
    """Numeric link poses and point Jacobians at a configuration (:class:`cto.pinocchio_model.PinocchioModel`)."""

    def at(self, q: np.ndarray) -> None:
        """Move to q (nq,)."""
        ...

    def link_pose(self, link: str | None) -> tuple[np.ndarray, np.ndarray]:
        """(R (3, 3), p (3,) m) of ``link`` in the world (the identity for None, the world)."""
        ...

    def point_jacobian(self, link: str | None, p_W: np.ndarray) -> np.ndarray:
        """(3, nv): the world velocity of ``link``'s material point at p_W (3,) is J v."""
        ...


class NumericAt:
    """An :class:`At` of numbers: pinocchio's placements and joint Jacobians at q (nq,), with
    velocity v (nv,). Building it moves ``m`` to q."""

    def __init__(self, m: Placements, q: np.ndarray, v: np.ndarray) -> None:
        m.at(q)
        self.m, self.q, self.v = m, np.asarray(q, dtype=float), np.asarray(v, dtype=float)

    def position(self, p: PointSpec) -> np.ndarray:
        R, t = self.m.link_pose(p.link)
        return t + R @ np.asarray(p.point, dtype=float)

    def jacobian(self, p: PointSpec) -> np.ndarray:
        return self.m.point_jacobian(p.link, self.position(p))

    def generalized(self, index: int, value: Any) -> np.ndarray:
        out = np.zeros(len(self.v))
        out[index] = value
        return out

    def zeros(self) -> np.ndarray:
        return np.zeros(len(self.v))


def values_of(element: Element, extras: Mapping[str, np.ndarray], column: int) -> dict[str, Any]:
    """An element's variables over interval ``column + 1`` from a result's extras."""
    out: dict[str, Any] = {}
    for var in element.variables:
        entries = np.asarray(extras[block_name(element, var)])[:, column]
        out[var.name] = float(entries[0]) if var.rows == 1 else entries
    return out


def entry_name(params: PassiveParams, kind: str, index: int) -> str:
    """The name of entry ``index`` of ``passive``: its own, or ``<kind>_<index>``."""
    return params.name or f"{kind}_{index}"


def block_name(element: Element, var: Variable) -> str:
    """The NLP block (and ``Result.extras`` key) of an element's variable."""
    return f"{element.name}.{var.name}"
