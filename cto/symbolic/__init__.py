"""CasADi functions of the robot: kinematics, point velocities, inverse dynamics."""

from cto.symbolic.dynamics import integrate, make_inverse_dynamics, rnea
from cto.symbolic.kinematics import Kinematics

__all__ = ["Kinematics", "integrate", "make_inverse_dynamics", "rnea"]
