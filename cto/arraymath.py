"""Vector operations that take numpy arrays and CasADi expressions alike.

One formula then serves the solver's rows and the numeric checks (friction cones, contact
conditions). CasADi is imported only when a CasADi operand is seen, so numeric callers
never load it.
"""

from __future__ import annotations

from typing import Any

import numpy as np


def is_symbolic(*xs: Any) -> bool:
    """True when any operand is a CasADi SX, MX or DM."""
    return any(type(x).__module__.startswith("casadi") for x in xs)


def dot(a: Any, b: Any) -> Any:
    if is_symbolic(a, b):
        import casadi as ca

        return ca.dot(a, b)
    return float(np.dot(a, b))


def cross(a: Any, b: Any) -> Any:
    """a × b of 3-vectors."""
    if is_symbolic(a, b):
        import casadi as ca

        sx = lambda x: ca.SX(ca.DM(x)) if isinstance(x, np.ndarray) else ca.SX(x)
        return ca.cross(sx(a), sx(b))
    return np.cross(a, b)


def normalize(a: Any) -> Any:
    """a / |a|."""
    if is_symbolic(a):
        import casadi as ca

        return a / ca.norm_2(a)
    a = np.asarray(a, dtype=float)
    return a / np.linalg.norm(a)


def row(a: Any, j: int) -> Any:
    """Row j of a matrix (a CasADi column's entry j; a numpy vector's entry j)."""
    return a[j, :] if is_symbolic(a) else a[j]


def combine(coefficients: np.ndarray, terms: list[Any]) -> Any:
    """Σ_j coefficients[j] terms[j] with numeric coefficients (zero ones skipped)."""
    total: Any = 0.0
    for c, term in zip(coefficients, terms):
        if c == 1.0:
            total = total + term
        elif c == -1.0:
            total = total - term
        elif c != 0.0:
            total = total + float(c) * term
    return total
