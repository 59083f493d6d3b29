"""CasADi functions of the robot: kinematics, point velocities, inverse dynamics, integrate/difference."""

from cto.symbolic.dynamics import difference, integrate, make_difference, make_integrate, make_inverse_dynamics, rnea
from cto.symbolic.kinematics import Kinematics

__all__ = [
    "Kinematics",
    "difference",
    "integrate",
    "make_difference",
    "make_integrate",
    "make_inverse_dynamics",
    "rnea",
]
