"""Edge clearance: named contacts keep a distance from a terrain edge at every knot.

Rows, per contact i and knot k = 1..N, with p the touching point and c the edge's point:

    (p_x − c_x)² + (p_z − c_z)² ≥ r²      (m², world; planar: the edge is a line along y)

A foot that touches a riser's face just below its corner at one knot and stands on its top at
the next lets the straight path between the two knots cut through the corner, which no
per-knot gap φ ≥ 0 sees; a disk of radius r (m) around the corner keeps the knots, and so the
paths of steps shorter than about 2r, outside it. Knot 0 is the initial state's business.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows
from cto.kinds import Context, Kind
from cto.nlp import Vars
from cto.registry import not_one_of_message
from cto.spec.parse import Where, check


@dataclass(frozen=True, kw_only=True)
class EdgeClearanceParams:
    """``contacts`` stay at least ``radius`` (m) from the edge through ``point`` (x, z; m, world)."""

    contacts: tuple[str, ...]
    point: tuple[float, float]
    radius: float = field(metadata=check(exclusive_minimum=0.0))


def edge_clearance(x: Vars, p: EdgeClearanceParams) -> ConstraintRows:
    cx, cz = p.point
    rows = []
    for name in p.contacts:
        i = x.contact_names.index(name)
        px, pz = x.contact_position[3 * i, :], x.contact_position[3 * i + 2, :]  # (1, N): knots 1..N
        rows.append(((px - cx) ** 2 + (pz - cz) ** 2).T)
    g = ca.vertcat(*rows)
    return ConstraintRows(g, np.full(g.shape[0], p.radius**2), np.full(g.shape[0], np.inf))


def validate(p: EdgeClearanceParams, ctx: Context, where: Where) -> None:
    if not p.contacts:
        raise where.key("contacts").error("expected at least one contact name")
    for j, name in enumerate(p.contacts):
        if name not in ctx.contacts:
            raise where.key("contacts").index(j).error(not_one_of_message(name, "contact", ctx.contacts))


def example(ctx: Context) -> dict[str, Any] | None:
    return {"contacts": list(ctx.contacts[:2]), "point": [0.5, 0.1], "radius": 0.03} if ctx.contacts else None


CONSTRAINTS.register("edge_clearance")(Kind(EdgeClearanceParams, edge_clearance, validate, example))
