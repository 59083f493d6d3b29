"""Cost kinds, one module each (com_height and com_velocity share com_tracking); importing this
package registers them."""

from cto.costs import (  # noqa: F401  (registration)
    com_tracking,
    contact_force,
    effort,
    final_state,
    slip_work,
    transport,
    velocity,
)
from cto.costs.base import COSTS, CostParams, CostTerm

__all__ = ["COSTS", "CostParams", "CostTerm"]
