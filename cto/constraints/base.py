"""Task-constraint kinds: each adds rows lbg ≤ g ≤ ubg over the symbolic trajectory."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from cto.kinds import Kind
from cto.nlp import Vars
from cto.registry import Registry


@dataclass(frozen=True)
class ConstraintRows:
    g: ca.SX
    lbg: np.ndarray
    ubg: np.ndarray


ConstraintBuild = Callable[[Vars, Any], ConstraintRows]
CONSTRAINTS: Registry[Kind[ConstraintBuild]] = Registry("constraint kind")


def equal(expr: list[ca.SX], target: list[float]) -> ConstraintRows:
    """Rows expr_i = target_i."""
    t = np.asarray(target, dtype=float)
    return ConstraintRows(ca.vertcat(*expr) if expr else ca.SX(0, 1), t, t.copy())
