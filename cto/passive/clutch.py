"""``clutch``: a spring that a clutch connects and disconnects, which may switch only while the
spring is at rest (seed §4.4, eqs. 41–42: FastRunner's knee spring, engaged in stance).

The spring is a joint spring about a one-DOF joint's rest angle (``joint``, ``rest`` q₀) or a
linear spring between two body points (``a``, ``b``, ``rest_length`` L₀), of stiffness k; its
deflection is l = q_j − q₀ (rad or m) or l = L − L₀ (m, L as for a ``spring``). The engagement c
is a decision variable of each interval, ``<name>.engagement`` (1, N), and

    τ = c τ_spring(q_e)                        the spring's force times c, at the evaluation point
    0 ≤ c ⊥ 1 − c ≥ 0                          (41): c (1 − c) = 0, c ∈ {0, 1}
    l(q_k) (c_{k+1} − c_k) = 0,  k = 1..N−1    (42): a switch only at a knot where l = 0
    E = c ½ k l²                               stored energy, J, while engaged

with c_k the engagement of interval k (the one ending at knot k) and q_k the knot two intervals
share. The seed writes (42) with l(q_{k+1}) for its knot engagements c_k; here c lives on the
intervals and l is taken at the knot where the step with c_k ends and the step with c_{k+1}
begins, which is where the stored energy c ½ k l² would jump by (c_{k+1} − c_k) ½ k l(q_k)²:
so (42) says exactly that switching stores and releases nothing. ``initial`` (``engaged`` or
``free``) is the engagement c_0 before the first interval, and (42) then holds at knot 0 too;
on a mirrored half gait c_0 is instead the mirror partner's c_N (``symmetric``'s
``passive_pairs``, :mod:`cto.constraints.symmetric`); with neither, the plan chooses c_1. A
guess of any kind may start c at 1 or 0 over every interval (``initial_guess.passive:
{<name>: engaged}`` or ``free``, :attr:`Clutch.guesses`).

Relaxation, along the problem's ε schedule like every pair. (41) is the pair 0 ≤ c ⊥ 1 − c ≥ 0
with both factors scaled by σ = 5 (the transcription's 'engagement' unit): c (1 − c) ≤ 25 ε,
so at the default first stage ε = 1e-2 the engagement is free in [0, 1] (a spring of any
stiffness between 0 and k, the homotopy's start), at 1e-3 it is within 0.026 of 0 or 1, and the
exact stage bounds the smaller side to 0. (42) is an equality whose product is relaxed to

    |l(q_k) (c_{k+1} − c_k)| / ℓ ≤ ε                (ℓ = 0.1, in m or rad)

(rows whose bounds the solver sets to ±ε at each stage, :class:`cto.passive.element.Switch`); at
ε = 0 they are equalities, and the exact stage keeps l(q_k) = 0 where the fixed engagements
change and drops the row where they do not (there it would be 0 = 0, a row of zeros for Ipopt).
Both scales are measured (tests/test_clutch.py): with σ = 1 the engagement never leaves its
guess c = 0 (a plan that needs the clutch pays the actuators instead, 690 times the cost); with
ℓ = 1 the first stage, where c is fractional, ramps c up a little at every knot while the
spring is deflected (a partial engagement that stores ½ k l² Δc each knot for nothing) and the
next stage is infeasible from there; ℓ = 0.1 bounds such a ramp to 0.1 ε / |l| a knot.

The replay's stepper takes c from the plan, like u: the clutch is the plan's decision, and what
is replayed is the dynamics under it (the spring is applied linearly implicitly, as a
``joint_spring`` or ``spring``). The mode timeline has a row per clutch, ``engaged`` (c ≥ ½) or
``free``; the scene draws the spring grey while free.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, ClassVar, Literal

from cto.friction import Pair, Variable
from cto.kinds import Context
from cto.passive.base import PASSIVE, PassiveKind, PassiveParams, check_line, check_one_dof_joint, line
from cto.passive.element import At, Forces, PointSpec, Switch
from cto.passive.joint_spring import JointSpring, joint_spring
from cto.passive.spring import Spring
from cto.robot import Robot
from cto.spec.parse import Where, check

ENGAGEMENT = Variable("engagement", 1, 0.0, float("inf"), False)  # c ≤ 1 through the pair's slack 1 − c ≥ 0
CLUTCH_MODES = ("free", "engaged")  # the timeline's states, in display order
INITIAL = {"free": 0.0, "engaged": 1.0}


@dataclass(frozen=True, kw_only=True)
class ClutchParams(PassiveParams):
    joint: str | None = None
    rest: float | None = None
    a: PointSpec | None = None
    b: PointSpec | None = None
    rest_length: float | None = field(default=None, metadata=check(minimum=0.0))
    stiffness: float = field(metadata=check(exclusive_minimum=0.0))
    initial: Literal["engaged", "free"] | None = None


@dataclass(frozen=True)
class Clutch:
    """A resolved clutch: its ``spring`` (undamped) and c_0 (None: the plan chooses c_1)."""

    name: str
    spring: JointSpring | Spring
    engaged_before: float | None
    kind: str = "clutch"
    colour = (0.55, 0.34, 0.29, 1.0)  # RGBA in the scene: the timeline's 'engaged' (cto.modes.MODES)
    variables: tuple[Variable, ...] = (ENGAGEMENT,)
    stepper: str = "applied"
    switched: ClassVar[bool] = True
    guesses: ClassVar[Mapping[str, Mapping[str, float]]] = MappingProxyType(
        {state: {"engagement": c} for state, c in INITIAL.items()}  # initial_guess.passive: {<name>: engaged}
    )

    def deflection(self, at: At) -> Any:
        """l (rad or m): the spring's deflection from rest."""
        s = self.spring
        if isinstance(s, JointSpring):
            return at.q[s.index_q] - s.rest
        length, _ = line(at, s.a, s.b)
        return length - s.rest_length

    def forces(self, at: At, x: Mapping[str, Any]) -> Forces:
        f = self.spring.forces(at, {})
        c = x["engagement"]
        return Forces(elastic=c * f.elastic, damping=at.zeros())

    def pairs(self, at: At, x: Mapping[str, Any]) -> list[Pair]:
        c = x["engagement"]
        return [Pair("clutch", 1 - c, c, ("engagement", "engagement"))]

    def law(self, at: At) -> dict[str, float]:
        return {}  # the engagement is the plan's decision: the replay takes it from the plan

    def energy(self, at: At, x: Mapping[str, Any]) -> Any:
        return x["engagement"] * self.spring.energy(at, {})

    def anchors(self, at: At) -> tuple[Any, Any]:
        return self.spring.anchors(at)

    def switches(self, at: At, before: Mapping[str, Any], after: Mapping[str, Any]) -> list[Switch]:
        return [Switch(self.deflection(at), after["engagement"] - before["engagement"], "deflection")]

    def initial(self) -> dict[str, float] | None:
        return None if self.engaged_before is None else {"engagement": self.engaged_before}

    def mode(self, x: Mapping[str, Any]) -> str | None:
        return "engaged" if x["engagement"] >= 0.5 else "free"


def validate(p: ClutchParams, ctx: Context, where: Where) -> None:
    by_joint = p.joint is not None
    by_points = p.a is not None or p.b is not None
    if by_joint == by_points:
        raise where.error(
            "a clutch engages either a joint spring (joint, rest) or a spring between two points "
            "(a, b, rest_length): give one of them"
        )
    if by_joint:
        check_one_dof_joint(p.joint, ctx.robot, where.key("joint"), "a clutch's joint spring acts on")
        for key in ("rest_length",):
            if getattr(p, key) is not None:
                raise where.key(key).error("belongs to a spring between two points; a joint spring has 'rest'")
        return
    if p.a is None or p.b is None:
        raise where.key("b" if p.b is None else "a").error("a spring between two points needs both a and b")
    if p.rest is not None:
        raise where.key("rest").error("belongs to a joint spring; a spring between two points has 'rest_length'")
    if p.rest_length is None:
        raise where.key("rest_length").error("missing: the spring's length at rest (m)")
    check_line(p.a, p.b, ctx.robot, where)


def build(p: ClutchParams, robot: Robot, name: str) -> tuple[Clutch, ...]:
    before = None if p.initial is None else INITIAL[p.initial]
    if p.joint is not None:
        rest = 0.0 if p.rest is None else p.rest
        return (Clutch(name, joint_spring(robot, name, p.joint, p.stiffness, rest, 0.0), before),)
    assert p.a is not None and p.b is not None and p.rest_length is not None  # validated
    return (Clutch(name, Spring(name, p.a, p.b, p.stiffness, p.rest_length, 0.0), before),)


def example(robot: Robot) -> dict[str, Any] | None:
    joint = next((j.name for j in robot.joints if j.one_dof), None)
    return None if joint is None else {"joint": joint, "stiffness": 7.0, "rest": 0.3}


PASSIVE.register("clutch")(PassiveKind(ClutchParams, build, validate, example))
