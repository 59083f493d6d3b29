"""Contact force: weight · Σ_k h_k Σ_i |λ_ik|² over named contacts (N² s), e.g. to handle an
object gently (seed §4.2: "minimize the total contact forces between fingers and ball").

``component: normal`` counts λ_n² only; ``total`` the whole force on the link,
λ_n² + |f_t|², f_t = Eᵀ β the tangential force in the friction model's basis (normal and
tangential parts are orthogonal; planar: f_t = λ⁺ − λ⁻).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

import casadi as ca

from cto.costs.base import COSTS, CostParams, CostTerm
from cto.kinds import Context, Kind, check_joints
from cto.nlp import Vars
from cto.spec.parse import Where, check


@dataclass(frozen=True, kw_only=True)
class ContactForceParams(CostParams):
    """``contacts``: the contacts counted (default: all); ``component``: normal or total."""

    contacts: tuple[str, ...] | None = field(default=None, metadata=check(non_empty=True))
    component: Literal["normal", "total"] = "normal"


def contact_force(x: Vars, p: ContactForceParams) -> CostTerm:
    names = x.contact_names if p.contacts is None else p.contacts
    rows = [x.contact_names.index(c) for c in names]
    if not rows:
        return CostTerm(ca.SX(0.0))
    squared = [x.contact["normal"][r, :] ** 2 for r in rows]
    if p.component == "total":
        nc = len(x.contact_names)
        for a, r in enumerate(rows):
            for f in x.friction.tangential(x.contact["friction"][r::nc, :]):  # edge j of contact r: row j nc + r
                squared[a] = squared[a] + f**2
    squared = ca.vertcat(*squared)
    return CostTerm(p.weight * ca.sum2(x.h * ca.sum1(squared)))


def validate(p: ContactForceParams, ctx: Context, where: Where) -> None:
    if p.contacts is not None:
        check_joints(p.contacts, ctx.contacts, where.key("contacts"), "contact")


def example(ctx: Context) -> dict[str, Any] | None:
    return {"component": "total"} if ctx.contacts else None


COSTS.register("contact_force")(Kind(ContactForceParams, contact_force, validate, example))
