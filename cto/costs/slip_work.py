"""Slip work: weight · Σ_k h_k Σ_i γ_ik Σ_j β_ijk over named contacts (J), the work friction
takes from sliding contacts: a cost against skating feet and dragging toes.

With the friction model's complementarity (:mod:`cto.friction`) β_j (γ + e_j · s) = 0 for every
cone edge j, so the friction force's power on the slip s is f_t · s = Σ_j β_j e_j · s =
−γ Σ_j β_j: the term is the energy audit's friction work with its sign turned, exactly where
complementarity holds (the ε = 0 stage) and within the relaxation before. A sticking contact
(γ = 0) and an open one (β = 0) cost nothing; a foot that slides under load pays for every joule.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca

from cto.costs.base import COSTS, CostParams, CostTerm
from cto.kinds import Context, Kind, check_joints
from cto.nlp import Vars
from cto.spec.parse import Where, check


@dataclass(frozen=True, kw_only=True)
class SlipWorkParams(CostParams):
    """``contacts``: the contacts counted (default: all)."""

    contacts: tuple[str, ...] | None = field(default=None, metadata=check(non_empty=True))


def slip_work(x: Vars, p: SlipWorkParams) -> CostTerm:
    names = x.contact_names if p.contacts is None else p.contacts
    nc = len(x.contact_names)
    power = []  # (1, N) per contact: γ Σ_j β_j, W
    for name in names:
        r = x.contact_names.index(name)
        edges = x.contact["friction"][r::nc, :]  # edge j of contact r: row j nc + r
        power.append(x.contact["slip_speed"][r, :] * ca.sum1(edges))
    if not power:
        return CostTerm(ca.SX(0.0))
    return CostTerm(p.weight * ca.sum2(x.h * ca.sum1(ca.vertcat(*power))))


def validate(p: SlipWorkParams, ctx: Context, where: Where) -> None:
    if p.contacts is not None:
        check_joints(p.contacts, ctx.contacts, where.key("contacts"), "contact")


def example(ctx: Context) -> dict[str, Any] | None:
    return {"contacts": list(ctx.contacts[:1])} if ctx.contacts else None


COSTS.register("slip_work")(Kind(SlipWorkParams, slip_work, validate, example))
