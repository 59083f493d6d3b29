"""``spring``: a massless linear spring and damper between a point on one body and a point on another.

With p_a, p_b the world positions of the two points (``a``, ``b``: a link and a point in its
frame, m; a left-out link is the world), L = √(|p_a − p_b|² + δ²) their distance (δ = 1e-9 m
keeps it differentiable where they meet) and û = (p_a − p_b)/L, the spring pulls the points
together with the tension

    F = k (L − L₀) + c L̇,  L̇ = ∇L·v,  ∇L = (J_a − J_b)ᵀ û   (N; negative: it pushes them apart)

and its generalized force is τ = −F ∇L (nv,): −k (L − L₀) ∇L elastic, −c L̇ ∇L damping, all at
the evaluation point (q_e, v_e). J_a, J_b (3, nv) are the points' Jacobians, so both bodies
feel equal and opposite forces along the line. Stored energy E = ½ k (L − L₀)², J.

k ``stiffness`` (N/m, ≥ 0), L₀ ``rest_length`` (m, ≥ 0), c ``damping`` (N s/m, ≥ 0). A spring
pushes as well as it pulls; a cable that only pulls is a ``tendon``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from cto.arraymath import dot
from cto.friction import Pair, Variable
from cto.kinds import Context
from cto.passive.base import PASSIVE, PassiveKind, PassiveParams, Unswitched, check_line, line
from cto.passive.element import At, Forces, PointSpec
from cto.robot import Robot
from cto.spec.parse import Where, check


@dataclass(frozen=True, kw_only=True)
class SpringParams(PassiveParams):
    a: PointSpec
    b: PointSpec
    stiffness: float = field(metadata=check(minimum=0.0))
    rest_length: float = field(metadata=check(minimum=0.0))
    damping: float = field(default=0.0, metadata=check(minimum=0.0))


@dataclass(frozen=True)
class Spring(Unswitched):
    name: str
    a: PointSpec
    b: PointSpec
    stiffness: float
    rest_length: float
    damping: float
    kind: str = "spring"
    colour = (0.15, 0.65, 0.55, 1.0)  # RGBA in the scene: teal
    variables: tuple[Variable, ...] = ()
    stepper: str = "applied"

    def forces(self, at: At, x: Mapping[str, Any]) -> Forces:
        length, gradient = line(at, self.a, self.b)
        return Forces(
            elastic=-self.stiffness * (length - self.rest_length) * gradient,
            damping=-self.damping * dot(gradient, at.v) * gradient,
        )

    def pairs(self, at: At, x: Mapping[str, Any]) -> list[Pair]:
        return []

    def law(self, at: At) -> dict[str, float]:
        return {}

    def energy(self, at: At, x: Mapping[str, Any]) -> Any:
        length, _ = line(at, self.a, self.b)
        return 0.5 * self.stiffness * (length - self.rest_length) ** 2

    def anchors(self, at: At) -> tuple[Any, Any]:
        return at.position(self.a), at.position(self.b)


def validate(p: SpringParams, ctx: Context, where: Where) -> None:
    check_line(p.a, p.b, ctx.robot, where)
    if p.stiffness == 0.0 and p.damping == 0.0:
        raise where.error("a spring with stiffness 0 and damping 0 does nothing; give either")


def build(p: SpringParams, robot: Robot, name: str) -> tuple[Spring, ...]:
    return (Spring(name, p.a, p.b, p.stiffness, p.rest_length, p.damping),)


def example(robot: Robot) -> dict[str, Any] | None:
    """From a point off the last link to a point in the world."""
    moving = [lk.name for lk in robot.links if lk.joint >= 0]
    if not moving:
        return None
    return {"a": {"link": moving[-1], "point": [0.05, 0.0, -0.1]}, "b": {"point": [0.3, 0.0, 0.4]},
            "stiffness": 30.0, "rest_length": 0.2, "damping": 0.6}


PASSIVE.register("spring")(PassiveKind(SpringParams, build, validate, example))
