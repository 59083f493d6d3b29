"""Passive elements (springs, dampers, tendons, loop closures, mimic couplings, clutches, the URDF's
dampers), one module per kind; importing this package registers them. See :mod:`cto.passive.base`
for the equations."""

from cto.passive import (  # noqa: F401  (registration)
    clutch,
    joint_spring,
    loop_closure,
    mimic,
    spring,
    tendon,
    urdf_dynamics,
)
from cto.passive.base import PASSIVE, NumericAt
from cto.passive.element import Element, Forces, PointSpec

__all__ = ["PASSIVE", "Element", "Forces", "NumericAt", "PointSpec"]
