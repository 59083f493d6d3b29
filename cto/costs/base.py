"""Cost kinds: each is a weighted, named scalar term of the objective."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import casadi as ca

from cto.constraints.base import ConstraintRows
from cto.kinds import Kind
from cto.nlp import Vars
from cto.registry import Registry
from cto.spec.parse import check


@dataclass(frozen=True)
class CostTerm:
    """A cost's value and, for costs that add variables of their own (work slacks), the rows
    that tie those variables to the trajectory."""

    value: ca.SX
    rows: ConstraintRows | None = None


CostBuild = Callable[[Vars, Any], CostTerm]
COSTS: Registry[Kind[CostBuild]] = Registry("cost kind")


@dataclass(frozen=True, kw_only=True)
class CostParams:
    """Fields every cost has: a display name (default: its kind) and a weight ≥ 0."""

    name: str | None = None
    weight: float = field(default=1.0, metadata=check(minimum=0.0))
