"""``joint_spring``: a torsional (revolute) or linear (prismatic) spring and damper on one joint.

    τ_j = −k (q_j − q₀) − c v_j        on the joint's velocity j, at the evaluation point (q_e, v_e)
    E = ½ k (q_j − q₀)²                 stored elastic energy, J

k ``stiffness`` (N m/rad or N/m, ≥ 0), q₀ ``rest`` (rad or m), c ``damping`` (N m s/rad or
N s/m, ≥ 0); at least one of k, c is positive. The joint must have one degree of freedom (a
continuous joint's coordinate is its unwrapped angle). Under the midpoint rule q_e is the
average of the step's knots, so the spring's work −k (q̄ − q₀) Δq is exactly −ΔE and the
scheme keeps the spring's energy; under backward Euler it is −ΔE − ½ k Δq², the scheme's own
loss (the energy audit books it in the discretisation rest).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from cto.friction import Pair, Variable
from cto.kinds import Context
from cto.passive.base import PASSIVE, PassiveKind, PassiveParams, Unswitched, body_anchors, check_one_dof_joint
from cto.passive.element import At, Forces, PointSpec
from cto.robot import Robot
from cto.spec.parse import Where, check


@dataclass(frozen=True, kw_only=True)
class JointSpringParams(PassiveParams):
    joint: str
    stiffness: float = field(default=0.0, metadata=check(minimum=0.0))
    rest: float = 0.0
    damping: float = field(default=0.0, metadata=check(minimum=0.0))


@dataclass(frozen=True)
class JointSpring(Unswitched):
    """A resolved joint spring: coordinate ``index_q`` and velocity ``index_v`` of its joint."""

    name: str
    joint: str
    index_q: int
    index_v: int
    stiffness: float
    rest: float
    damping: float
    ends: tuple[PointSpec, PointSpec]
    kind: str = "joint_spring"
    colour = (0.15, 0.65, 0.55, 1.0)  # RGBA in the scene: teal
    variables: tuple[Variable, ...] = ()
    stepper: str = "applied"

    def forces(self, at: At, x: Mapping[str, Any]) -> Forces:
        deflection = at.q[self.index_q] - self.rest
        return Forces(
            elastic=at.generalized(self.index_v, -self.stiffness * deflection),
            damping=at.generalized(self.index_v, -self.damping * at.v[self.index_v]),
        )

    def pairs(self, at: At, x: Mapping[str, Any]) -> list[Pair]:
        return []

    def law(self, at: At) -> dict[str, float]:
        return {}

    def energy(self, at: At, x: Mapping[str, Any]) -> Any:
        return 0.5 * self.stiffness * (at.q[self.index_q] - self.rest) ** 2

    def anchors(self, at: At) -> tuple[Any, Any]:
        return at.position(self.ends[0]), at.position(self.ends[1])


def validate(p: JointSpringParams, ctx: Context, where: Where) -> None:
    check_one_dof_joint(p.joint, ctx.robot, where.key("joint"), "a joint spring acts on")
    if p.stiffness == 0.0 and p.damping == 0.0:
        raise where.error("a joint spring with stiffness 0 and damping 0 does nothing; give either")


def build(p: JointSpringParams, robot: Robot, name: str) -> tuple[JointSpring, ...]:
    return (joint_spring(robot, name, p.joint, p.stiffness, p.rest, p.damping),)


def joint_spring(robot: Robot, name: str, joint: str, stiffness: float, rest: float, damping: float) -> JointSpring:
    """The element on one-DOF ``joint`` of ``robot`` (also the URDF's dampers)."""
    j = robot.joints[robot.joint_index[joint]]
    return JointSpring(name, joint, j.idx_q, j.idx_v, stiffness, rest, damping, body_anchors(robot, joint))


def example(robot: Robot) -> dict[str, Any] | None:
    joint = next((j.name for j in robot.joints if j.one_dof), None)
    return None if joint is None else {"joint": joint, "stiffness": 7.0, "rest": 0.3, "damping": 0.4}


PASSIVE.register("joint_spring")(PassiveKind(JointSpringParams, build, validate, example))
