"""Energy audit of a trajectory: where the work went, and whether the books balance.

With backward Euler, multiplying eq. (7) by v_{k+1} gives, per step and up to O(h²):

    ΔKE + ΔPE = W_actuators + W_contact_normal + W_friction + W_limits − D_step

where every work term is h f·v_{k+1} of its generalized force, and D_step = ½ Δvᵀ M Δv ≥ 0
is the kinetic energy the implicit step removes: it is what an inelastic impact dissipates
(the velocity jump at touch-down), plus O(h) numerical damping during smooth motion. What
is left, ``discretisation``, is the O(h²) mismatch between the discrete gravity and Coriolis
work and the exact change of potential energy and of the mass matrix; it is small against
the gross actuator work for a physical trajectory, so a large value flags a gait that
exploits the time discretisation. Computed with pinocchio, independently of the solver.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import pinocchio as pin

from cto.problem import Problem
from cto.result import Result
from cto.verify import PinocchioModel


@dataclass(frozen=True)
class EnergyAudit:
    """Energies in J over the whole trajectory."""

    actuator_positive: float
    actuator_negative: float
    kinetic_change: float
    potential_change: float
    contact_normal: float
    friction: float
    limits: float
    step_dissipation: float
    discretisation: float

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


def audit(problem: Problem, result: Result) -> EnergyAudit:
    m = PinocchioModel(problem)
    robot = problem.robot
    B = robot.actuation_matrix(problem.actuator_names)
    limit_rows = [robot.joint_index[lim.joint] for lim in problem.limits]
    h = result.h
    pos = neg = normal = friction = limits = damping = 0.0
    energy = []
    for k in range(result.N + 1):
        m.at(result.q[:, k])
        v = result.v[:, k]
        M = pin.crba(m.model, m.data, m.qp)
        M = np.triu(M) + np.triu(M, 1).T
        energy.append((0.5 * v @ M @ v, float(pin.computePotentialEnergy(m.model, m.data, m.qp))))
        if k == 0:
            continue
        power = (B @ result.u[:, k - 1]) * v
        pos += h[k - 1] * float(np.sum(np.maximum(power, 0.0)))
        neg += h[k - 1] * float(np.sum(np.minimum(power, 0.0)))
        for i in range(len(problem.contacts)):
            _, n, J, _ = m.contact(i)
            f = result.force_world[i, :, k - 1]
            rel = J @ v
            fn = (f @ n) * n
            normal += h[k - 1] * float(fn @ rel)
            friction += h[k - 1] * float((f - fn) @ rel)
        tau_lim = np.zeros(robot.nv)
        np.add.at(tau_lim, limit_rows, result.limit_lower[:, k - 1] - result.limit_upper[:, k - 1])
        limits += h[k - 1] * float(tau_lim @ v)
        dv = v - result.v[:, k - 1]
        damping += 0.5 * float(dv @ M @ dv)
    dke = energy[-1][0] - energy[0][0]
    dpe = energy[-1][1] - energy[0][1]
    rest = dke + dpe - (pos + neg + normal + friction + limits - damping)
    values = (pos, neg, dke, dpe, normal, friction, limits, damping, rest)
    return EnergyAudit(*(float(x) for x in values))
