"""Force cap: the normal force of named contacts stays below a threshold (seed §4.2: "prohibit
these forces from crossing a specified threshold"), e.g. to handle an object gently.

One row per contact and interval, λ_n,i,k ≤ cap (N): each row is a single decision variable, so
it behaves like a variable bound (Ipopt sees a linear row with one unit Jacobian entry). Rows
are in units of the cap.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows
from cto.kinds import Context, Kind, check_joints, check_knots
from cto.nlp import Vars
from cto.spec.parse import Where, check


@dataclass(frozen=True, kw_only=True)
class ForceCapParams:
    """Normal force of each of ``contacts`` ≤ ``cap`` (N) at ``knots`` (1..N; default: all)."""

    contacts: tuple[str, ...] = field(metadata=check(non_empty=True))
    cap: float = field(metadata=check(exclusive_minimum=0.0))
    knots: tuple[int, ...] | None = field(default=None, metadata=check(minimum=1, non_empty=True, knot=True))


def force_cap(x: Vars, p: ForceCapParams) -> ConstraintRows:
    cols = [k - 1 for k in p.knots] if p.knots is not None else list(range(x.N))
    rows = [x.contact_names.index(c) for c in p.contacts]
    normal = x.contact["normal"]
    g = ca.vertcat(*[normal[r, k] / p.cap for k in cols for r in rows])
    n = g.shape[0]
    return ConstraintRows(g, np.full(n, -np.inf), np.ones(n))


def validate(p: ForceCapParams, ctx: Context, where: Where) -> None:
    check_joints(p.contacts, ctx.contacts, where.key("contacts"), "contact")
    check_knots(p.knots, ctx.steps, where.key("knots"))


def example(ctx: Context) -> dict[str, Any] | None:
    return {"contacts": list(ctx.contacts[:2]), "cap": 100.0} if ctx.contacts else None


CONSTRAINTS.register("force_cap")(Kind(ForceCapParams, force_cap, validate, example))
