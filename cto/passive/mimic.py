"""``mimic``: one joint's coordinate tied to another's, a URDF ``<mimic>`` (a gripper's second
finger following the first).

With f the follower (``joint``) and l the ``leader``, both one-DOF (revolute, continuous or
prismatic; coordinates q_f, q_l in rad or m), ``multiplier`` m (default 1; rad/rad, m/m, or the
ratio of the two units) and ``offset`` o (default 0, the follower's unit), the coupling is

    g(q_k) = q_f − m q_l − o = 0        at every knot k = 1..N (and 0 unless q_0 is given whole)

with the Jacobian row G = e_f − m e_l (nv,) (e_i the unit vector of velocity i), so ġ = v_f − m v_l.
The coupling force λ (N m or N, the follower's unit; a variable ``<name>.force``, (1, N), free in
sign) acts as τ = Gᵀ λ at the evaluation point: λ on the follower, −m λ on the leader, so the
leader's actuator carries the follower's load times m. pinocchio keeps the follower's own
coordinate (it ignores ``<mimic>``); the coupling is a constraint on it, not a reduction of q.
Being linear in q, g vanishes at the knots exactly when its work λ G Δq = λ Δg does: it stores
and takes no energy. The replay's stepper keeps G v⁺ = −g(q)/h (:mod:`cto.sim.step`); verify
adds max |g(q_k)| to the dynamics residual.

Every ``<mimic>`` of the robot's URDF (objects' included: :mod:`cto.compose` copies their joints
with it) becomes such an element, named ``mimic.<follower>``, with no entry in the problem file
(:func:`urdf_elements`); a ``<mimic>`` on a fixed joint is ignored, the joint having no
coordinate to tie (talos_reduced welds its grippers' fingers that way). A problem-file entry of
this kind couples two joints of a URDF that says nothing about them. A joint follows at most
one leader, and no chain of leaders comes back to its follower (the rows would be dependent).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from cto.arraymath import is_symbolic
from cto.friction import Variable
from cto.kinds import Context
from cto.passive.base import PASSIVE, Bilateral, PassiveKind, PassiveParams, body_anchors, check_one_dof_joint
from cto.passive.element import At, Element, Forces, PointSpec
from cto.robot import Robot
from cto.spec.parse import Where

STATE_RTOL = 1e-9  # a given boundary value agrees with the coupling to this, relative to 1 + |value|


@dataclass(frozen=True, kw_only=True)
class MimicParams(PassiveParams):
    joint: str
    leader: str
    multiplier: float = 1.0
    offset: float = 0.0


@dataclass(frozen=True)
class Mimic(Bilateral):
    """A resolved coupling q_f = m q_l + o: coordinates ``follower_q``, ``leader_q`` and velocities
    ``follower_v``, ``leader_v`` of the two joints."""

    name: str
    follower: str
    leader: str
    multiplier: float
    offset: float
    follower_q: int
    leader_q: int
    follower_v: int
    leader_v: int
    ends: tuple[PointSpec, PointSpec]
    kind: str = "mimic"
    colour = (0.95, 0.85, 0.1, 1.0)  # RGBA in the scene: yellow, a constraint like a loop closure
    linear: bool = True  # g is affine in q: G is constant
    variables: tuple[Variable, ...] = field(default=(Variable("force", 1, float("-inf"), float("inf"), True),))

    def _row(self, at: At) -> Any:
        """G = e_f − m e_l (nv,)."""
        return at.generalized(self.follower_v, 1.0) - self.multiplier * at.generalized(self.leader_v, 1.0)

    def forces(self, at: At, x: Mapping[str, Any]) -> Forces:
        force = x["force"] if is_symbolic(x["force"]) else float(np.ravel(x["force"])[0])
        return Forces(elastic=force * self._row(at), damping=at.zeros())

    def anchors(self, at: At) -> tuple[Any, Any]:
        return at.position(self.ends[0]), at.position(self.ends[1])

    def closure(self, at: At) -> tuple[list[Any], Any]:
        g = at.q[self.follower_q] - self.multiplier * at.q[self.leader_q] - self.offset
        return [g], [self._row(at)]

    def coupled(self, leader: float) -> float:
        """The follower's coordinate m q_l + o (rad or m) at the leader's ``leader``."""
        return self.multiplier * leader + self.offset


def mimic(robot: Robot, name: str, follower: str, leader: str, multiplier: float, offset: float) -> Mimic:
    """The element coupling one-DOF ``follower`` to one-DOF ``leader`` of ``robot``."""
    f, lead = (robot.joints[robot.joint_index[j]] for j in (follower, leader))
    ends = (body_anchors(robot, leader)[1], body_anchors(robot, follower)[1])  # drawn between the two bodies
    return Mimic(
        name, follower, leader, float(multiplier), float(offset), f.idx_q, lead.idx_q, f.idx_v, lead.idx_v, ends
    )


def urdf_elements(robot: Robot) -> tuple[Mimic, ...]:
    """One element ``mimic.<follower>`` per ``<mimic>`` of the robot's (composed) URDF on a
    non-fixed joint. :mod:`cto.urdf_checks` has refused a leader that is not a one-DOF joint of
    the file, a follower of several degrees of freedom and non-finite numbers."""
    out = []
    for j in ET.fromstring(robot.urdf_text).findall("joint"):
        tag = j.find("mimic")
        if tag is None or j.get("type") == "fixed":
            continue
        multiplier, offset = float(tag.get("multiplier", "1")), float(tag.get("offset", "0"))
        follower, leader = str(j.get("name")), str(tag.get("joint"))
        out.append(mimic(robot, f"mimic.{follower}", follower, leader, multiplier, offset))
    return tuple(out)


def check_couplings(elements: Sequence[Element], where: Mapping[str, Where]) -> None:
    """Each joint follows one leader at most and no chain of leaders returns to its follower;
    ``where``: each element's place in the file (its ``passive`` entry, or ``robot.urdf``)."""
    mimics = [e for e in elements if isinstance(e, Mimic)]
    leader: dict[str, str] = {}
    first: dict[str, str] = {}
    for e in mimics:
        if e.follower in leader:
            raise where[e.name].error(
                f"joint {e.follower!r} already mimics {leader[e.follower]!r} ({first[e.follower]}); "
                "a joint follows one leader"
            )
        leader[e.follower], first[e.follower] = e.leader, e.name
    for e in mimics:
        chain, joint = [e.follower], e.leader
        while joint in leader and joint not in chain:
            chain.append(joint)
            joint = leader[joint]
        if joint == e.follower:
            loop = " → ".join([*chain, joint])
            raise where[e.name].error(f"mimic joints lead each other in a loop ({loop}); one of them must lead")


def check_states(elements: Sequence[Element], states: Mapping[str, Any], where: Where) -> None:
    """A boundary state that gives both joints of a coupling must keep it: q_f = m q_l + o and
    v_f = m v_l. ``states``: ``initial`` and ``final`` (their q and v by name); ``where``: the
    file's root. One line naming the follower's entry."""
    for e in elements:
        if not isinstance(e, Mimic):
            continue
        for which, state in states.items():
            for block, law, offset in (("q", e.coupled, e.offset), ("v", lambda v: e.multiplier * v, 0.0)):
                values = getattr(state, block)
                if e.follower not in values or e.leader not in values:
                    continue
                want, got = law(values[e.leader]), values[e.follower]
                if abs(got - want) > STATE_RTOL * (1 + abs(got)):
                    law_text = f"{e.follower} = {e.multiplier:g} · {e.leader}" + (f" + {offset:g}" if offset else "")
                    raise (
                        where.key(which)
                        .key(block)
                        .key(e.follower)
                        .error(
                            f"{got:g} breaks the coupling of {e.name} ({law_text} = {want:g} with {e.leader} "
                            f"{values[e.leader]:g}); give {want:g} or leave it out"
                        )
                    )


def follow(elements: Sequence[Element], robot: Robot, q: np.ndarray, given: set[str]) -> np.ndarray:
    """``q`` (nq, K), a guess, with each follower that no key state gives (not in ``given``) put
    on its coupling m q_l + o at every column (a leader that follows another is placed first)."""
    q = np.array(q, dtype=float)
    mimics = [e for e in elements if isinstance(e, Mimic) and e.follower not in given]
    for _ in mimics:  # a chain of n followers settles in n passes (no loop: check_couplings)
        for e in mimics:
            q[e.follower_q] = e.coupled(q[e.leader_q])
    return q


def validate(p: MimicParams, ctx: Context, where: Where) -> None:
    check_one_dof_joint(p.joint, ctx.robot, where.key("joint"), "mimic couples")
    check_one_dof_joint(p.leader, ctx.robot, where.key("leader"), "mimic couples")
    if p.joint == p.leader:
        raise where.key("leader").error(f"{p.leader!r} is the follower itself; a joint mimics another joint")
    if not (math.isfinite(p.multiplier) and math.isfinite(p.offset)):
        raise where.error(f"multiplier and offset must be finite, got {p.multiplier:g}, {p.offset:g}")


def build(p: MimicParams, robot: Robot, name: str) -> tuple[Mimic, ...]:
    return (mimic(robot, name, p.joint, p.leader, p.multiplier, p.offset),)


def example(robot: Robot) -> dict[str, Any] | None:
    joints = [j.name for j in robot.joints if j.one_dof]
    if len(joints) < 2:
        return None
    return {"joint": joints[-1], "leader": joints[0], "multiplier": -1.5, "offset": 0.2}


PASSIVE.register("mimic")(PassiveKind(MimicParams, build, validate, example))
