"""``tendon``: an elastic cable between two body points that pulls when stretched and goes slack.

Same points and length L as a ``spring`` (:mod:`cto.passive.spring`). The tension T (N) is a
decision variable of each interval, ``<name>.tension`` (1, N), and the law is the
complementarity pair

    0 ≤ T − k (L − L₀) ⊥ T ≥ 0        (L at the evaluation point q_e)

so T = k (L − L₀) while the cable is stretched and T = 0 while it is shorter than its rest
length; its generalized force is −T ∇L (elastic: the cable stores E = ½ k max(0, L − L₀)², J).
The replay's LCP stepper keeps the pair too, as one compliant unilateral row (:meth:`Tendon.lcp_row`),
so a cable that goes taut within a step does so there as well.
k ``stiffness`` (N/m, > 0), L₀ ``rest_length`` (m, ≥ 0). No damping: a damped cable that can go
slack needs a law of its own.

Why a pair and not a smooth law (a softplus T = k s log(1 + e^{(L − L₀)/s}), say): a smooth law
pulls on a slack cable (k s log 2 at L = L₀, and a force for every L), and its stored energy is
not ½ k max(0, L − L₀)², so the energy audit would book a slack cable's pull as elastic work
that a real tendon never does; the pair is exact, and it goes through the machinery every
contact goes through: the ε relaxation T (T − k (L − L₀)) ≤ ε, then the exact stage with the
active set fixed (slack: T = 0; taut: T = k (L − L₀)). The price is one variable, one slack and
one pair per interval, and a non-smooth switch the solver has to find, as it does at touch-downs.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from cto.friction import Pair, Variable
from cto.kinds import Context
from cto.passive.base import PASSIVE, PassiveKind, PassiveParams, Unswitched, check_line, line
from cto.passive.element import At, Forces, PointSpec
from cto.passive.spring import example as spring_example
from cto.robot import Robot
from cto.spec.parse import Where, check

TENSION = Variable("tension", 1, 0.0, float("inf"), True)


@dataclass(frozen=True, kw_only=True)
class TendonParams(PassiveParams):
    a: PointSpec
    b: PointSpec
    stiffness: float = field(metadata=check(exclusive_minimum=0.0))
    rest_length: float = field(metadata=check(minimum=0.0))


@dataclass(frozen=True)
class Tendon(Unswitched):
    name: str
    a: PointSpec
    b: PointSpec
    stiffness: float
    rest_length: float
    kind: str = "tendon"
    colour = (0.85, 0.2, 0.45, 1.0)  # RGBA in the scene: crimson
    variables: tuple[Variable, ...] = (TENSION,)
    stepper: str = "unilateral"

    def forces(self, at: At, x: Mapping[str, Any]) -> Forces:
        _, gradient = line(at, self.a, self.b)
        return Forces(elastic=-x["tension"] * gradient, damping=at.zeros())

    def pairs(self, at: At, x: Mapping[str, Any]) -> list[Pair]:
        length, _ = line(at, self.a, self.b)
        tension = x["tension"]
        return [Pair("tendon", tension - self.stiffness * (length - self.rest_length), tension, ("force", "force"))]

    def law(self, at: At) -> dict[str, float]:
        length, _ = line(at, self.a, self.b)
        return {"tension": max(0.0, self.stiffness * (length - self.rest_length))}

    def energy(self, at: At, x: Mapping[str, Any]) -> Any:
        length, _ = line(at, self.a, self.b)
        return 0.5 * self.stiffness * max(0.0, length - self.rest_length) ** 2

    def anchors(self, at: At) -> tuple[Any, Any]:
        return at.position(self.a), at.position(self.b)

    def lcp_row(self, at: At) -> tuple[Any, float, float]:
        """The pair over a step of the stepper, L⁺ ≈ L + h ∇L·v⁺ and p = h T: divided by h k,
        T − k (L⁺ − L₀) ≥ 0 is p/(h² k) + (L₀ − L)/h − ∇L·v⁺ ≥ 0, and the impulse pulls as −∇L p."""
        length, gradient = line(at, self.a, self.b)
        return -gradient, self.rest_length - length, self.stiffness


def validate(p: TendonParams, ctx: Context, where: Where) -> None:
    check_line(p.a, p.b, ctx.robot, where)


def build(p: TendonParams, robot: Robot, name: str) -> tuple[Tendon, ...]:
    return (Tendon(name, p.a, p.b, p.stiffness, p.rest_length),)


def example(robot: Robot) -> dict[str, Any] | None:
    entry = spring_example(robot)
    return None if entry is None else {k: v for k, v in entry.items() if k != "damping"}


PASSIVE.register("tendon")(PassiveKind(TendonParams, build, validate, example))
