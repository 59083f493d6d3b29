"""``loop_closure``: two body points held together, closing a kinematic loop that a URDF's tree
cannot express (a four-bar linkage's last pin).

With p_a, p_b the world positions of the two points (``a``, ``b``: a link and a point in its
frame, m; a left-out link is the world) and E the world axes in ``axes`` (default x, y, z; a
planar linkage in the x–z plane holds x and z only: the y rows would be identically zero and
rank-deficient), the loop is closed by the equalities

    g(q_k) = Eᵀ (p_a(q_k) − p_b(q_k)) = 0        at every knot k = 1..N (and 0 unless q_0 is given whole)

and the constraint force λ (N, world components along ``axes``; a variable ``<name>.force``,
(n, N), free in sign) acts on a and, opposite, on b: τ = (J_a − J_b)ᵀ E λ at the evaluation
point (q_e, v_e), a bilateral force of eq. (7) like the seed's constraint forces (eq. 2). It
stores no energy; over a step its work λ·G(q_e) Δ is O(h²) (the curvature of g along the step),
and the energy audit books it in the rest. The replay's stepper keeps G v⁺ = −g(q)/h
(:mod:`cto.sim.step`); verify adds max |g(q_k)| to the dynamics residual.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from cto.arraymath import is_symbolic
from cto.friction import Variable
from cto.kinds import Context
from cto.passive.base import PASSIVE, Bilateral, PassiveKind, PassiveParams, check_line
from cto.passive.element import At, Forces, PointSpec
from cto.robot import Robot
from cto.spec.parse import Where, check

AXES = {"x": 0, "y": 1, "z": 2}


@dataclass(frozen=True, kw_only=True)
class LoopClosureParams(PassiveParams):
    a: PointSpec
    b: PointSpec
    axes: tuple[Literal["x", "y", "z"], ...] = field(default=("x", "y", "z"), metadata=check(non_empty=True))


@dataclass(frozen=True)
class LoopClosure(Bilateral):
    """``axes``: the held world components (indices 0–2)."""

    name: str
    a: PointSpec
    b: PointSpec
    axes: tuple[int, ...]
    kind: str = "loop_closure"
    colour = (0.95, 0.85, 0.1, 1.0)  # RGBA in the scene: yellow
    linear: bool = False  # p_a − p_b is curved in q

    @property
    def variables(self) -> tuple[Variable, ...]:
        return (Variable("force", len(self.axes), float("-inf"), float("inf"), True),)

    def _rows(self, at: At) -> list[Any]:
        """The rows of J_a − J_b along the held axes, each (1, nv) symbolic or (nv,) numeric."""
        J = at.jacobian(self.a) - at.jacobian(self.b)
        return [J[i, :] for i in self.axes]

    def forces(self, at: At, x: Mapping[str, Any]) -> Forces:
        force = x["force"] if is_symbolic(x["force"]) else np.atleast_1d(x["force"])
        tau = at.zeros()
        for j, row in enumerate(self._rows(at)):
            tau = tau + force[j] * row.T
        return Forces(elastic=tau, damping=at.zeros())

    def anchors(self, at: At) -> tuple[Any, Any]:
        return at.position(self.a), at.position(self.b)

    def closure(self, at: At) -> tuple[list[Any], Any]:
        d = at.position(self.a) - at.position(self.b)
        rows = self._rows(at)
        return [d[i] for i in self.axes], rows


def validate(p: LoopClosureParams, ctx: Context, where: Where) -> None:
    check_line(p.a, p.b, ctx.robot, where)
    if len(set(p.axes)) != len(p.axes):
        raise where.key("axes").error(f"an axis is given twice: {list(p.axes)}")
    # a held component that no joint can change (y of a linkage in the x–z plane) would be a row
    # without variables: rank-deficient for Ipopt, and its force would be left undetermined
    import casadi as ca

    from cto.passive.symbolic_at import SymbolicAt

    robot = ctx.robot
    q = ca.SX.sym("q", robot.nq)
    rows, _ = build(p, robot, "check")[0].closure(SymbolicAt(robot, q, ca.SX.zeros(robot.nv)))
    for axis, row in zip(p.axes, rows):
        if ca.jacobian(row, q).nnz() == 0:
            raise where.key("axes").error(
                f"the {axis} component of p_a − p_b never changes (it is {float(ca.evalf(row)):g} m): "
                f"leave {axis!r} out (a planar linkage holds its two in-plane axes)"
            )


def build(p: LoopClosureParams, robot: Robot, name: str) -> tuple[LoopClosure, ...]:
    return (LoopClosure(name, p.a, p.b, tuple(AXES[a] for a in p.axes)),)


def example(robot: Robot) -> dict[str, Any] | None:
    """A point off the last link and a world point (the contract test checks the terms at
    random states, not a loop that can close)."""
    moving = [lk.name for lk in robot.links if lk.joint >= 0]
    if not moving:
        return None
    return {"a": {"link": moving[-1], "point": [0.05, 0.0, -0.1]}, "b": {"point": [0.3, 0.0, 0.4]}, "axes": ["x"]}


PASSIVE.register("loop_closure")(PassiveKind(LoopClosureParams, build, validate, example))
