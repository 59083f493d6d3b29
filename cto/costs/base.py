"""Cost kinds: each is a weighted, named scalar term of the objective."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import casadi as ca

from cto.kinds import Kind
from cto.nlp import Vars
from cto.registry import Registry
from cto.spec.parse import check

CostBuild = Callable[[Vars, Any], ca.SX]
COSTS: Registry[Kind[CostBuild]] = Registry("cost kind")


@dataclass(frozen=True, kw_only=True)
class CostParams:
    """Fields every cost has: a display name (default: its kind) and a weight ≥ 0."""

    name: str | None = None
    weight: float = field(default=1.0, metadata=check(minimum=0.0))
