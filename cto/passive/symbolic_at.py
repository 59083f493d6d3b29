"""Where the transcription evaluates a passive element: an :class:`cto.passive.element.At` of
CasADi expressions.

Jacobians of body points come from cto's own kinematics: a velocity symbol w of its own, so
J = ∂(material velocity)/∂w does not depend on the integrator's step velocity; the force then
acts with the evaluation velocity v_e.
"""

from __future__ import annotations

from typing import Any

import casadi as ca
import numpy as np

from cto.passive.element import PointSpec
from cto.robot import Robot
from cto.symbolic import Kinematics


class SymbolicAt:
    """An :class:`cto.passive.element.At` of CasADi expressions q (nq,), v (nv,)."""

    def __init__(self, robot: Robot, q: ca.SX, v: ca.SX) -> None:
        self.q, self.v, self.nv = q, v, robot.nv
        self._w = ca.SX.sym("w_passive", robot.nv)
        self._kin = Kinematics(robot, q, self._w)

    def position(self, p: PointSpec) -> ca.SX:
        if p.link is None:
            return ca.SX(ca.DM(np.asarray(p.point, dtype=float)))
        return self._kin.point_position(p.link, np.asarray(p.point, dtype=float))

    def jacobian(self, p: PointSpec) -> ca.SX:
        if p.link is None:
            return ca.SX.zeros(3, self.nv)
        return ca.jacobian(self._kin.material_velocity(p.link, self.position(p)), self._w)

    def generalized(self, index: int, value: Any) -> ca.SX:
        out = ca.SX.zeros(self.nv)
        out[index] = value
        return out

    def zeros(self) -> ca.SX:
        return ca.SX.zeros(self.nv)
