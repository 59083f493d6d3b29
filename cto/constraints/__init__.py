"""Task-constraint kinds, one module each; importing this package registers them."""

from cto.constraints import waypoint  # noqa: F401  (registration)
from cto.constraints.base import CONSTRAINTS, ConstraintRows

__all__ = ["CONSTRAINTS", "ConstraintRows"]
