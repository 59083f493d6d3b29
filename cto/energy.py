"""Energy audit of a trajectory: where the work went, and whether the books balance.

Multiplying eq. (7) by the step velocity w_k (:mod:`cto.integrators`) gives, per step,

    ΔKE + ΔPE + ΔE_elastic = W_actuators + W_contact_normal + W_friction + W_limits
                             − D_damping − D_step + rest

where every work term is τ·Δ of its generalized force over the step displacement Δ = h w
(the normal force through the contact condition's direction j̄, :mod:`cto.contacts.conditions`),
and D_step = Δvᵀ M(q_e) (w − v̄) is the kinetic energy the scheme itself removes: ½ Δvᵀ M Δv ≥ 0
for backward Euler (an inelastic impact's loss, plus O(h) numerical damping), 0 for the midpoint
rule. The passive elements (:mod:`cto.passive`) enter through their stored energy E(q) at the
knots, ΔE_elastic = E(q_k) − E(q_{k−1}) (a potential like gravity's; a clutch's E = c ½ k l² with
the step's own engagement c_k, so a step books only what its engaged spring stores), and their dampers' loss
D_damping = −τ_d·Δ ≥ 0 (τ_d at the evaluation point); their springs' work τ_el·Δ is not booked
apart: its difference from −ΔE_elastic, O(h^(p+1)) (backward Euler: −½ k Δq² per step of a
joint spring, exactly; the midpoint rule: 0), is part of the rest. ``rest``
(``discretisation``) is what remains: the mismatch between the discrete gravity and Coriolis
work and the exact change of potential energy and of the mass matrix (and of the elastic
energy), O(h^(p+1)) per step for a scheme of order p. It is the integrator's own term: small
against the energy throughput of a physical trajectory, large for one that exploits the time
discretisation.

A clutch that switches at knot k changes the stored energy by (c_{k+1} − c_k) ½ k l(q_k)²
without any force doing work: ``switching`` (per knot) books it apart, outside the balance, and
it is 0 for a clutch that switches at rest (seed eq. 42); the physical verdict refuses it.

Per-step contact work is also kept per contact, with the *allowance* of the condition: the
λ_n G_k that the relaxation permits (0 at ε = 0). Normal work above its allowance is work the
floor did on the robot. Computed with pinocchio, independently of the solver.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from cto.model import Model
from cto.passive.terms import step_energy, switch_energy
from cto.result import EnergyAudit, Result
from cto.pinocchio_model import PinocchioModel
from cto.verify import interval


@dataclass(frozen=True)
class EnergySteps:
    """Per-step energies (J), step k (1..N) in column k−1.

    actuator (nu, N); kinetic, potential (N,) changes over each step; normal, friction (nc, N)
    work per contact; normal_allowance (nc, N) λ_n G; limits, dissipation, rest (N,);
    elastic (N,) the change of the passive elements' stored energy, damping (N,) their dampers' loss;
    switching (N,) what switching at knots 0..N−1 stores (a clutch engaging a deflected spring).
    """

    actuator: np.ndarray
    kinetic: np.ndarray
    potential: np.ndarray
    normal: np.ndarray
    normal_allowance: np.ndarray
    friction: np.ndarray
    limits: np.ndarray
    dissipation: np.ndarray
    rest: np.ndarray
    elastic: np.ndarray
    damping: np.ndarray
    switching: np.ndarray


def energy_steps(problem: Model, result: Result) -> EnergySteps:
    """The per-step audit of ``result`` (see the module docstring)."""
    m = PinocchioModel(problem)
    robot = problem.robot
    B = robot.actuation_matrix(problem.actuator_names)
    N, nc, nu = result.N, len(problem.contacts), len(problem.actuators)
    actuator = np.zeros((nu, N))
    normal, allowance, friction = np.zeros((nc, N)), np.zeros((nc, N)), np.zeros((nc, N))
    limits, dissipation = np.zeros(N), np.zeros(N)
    kinetic, potential, elastic, damping = np.zeros(N + 1), np.zeros(N + 1), np.zeros(N), np.zeros(N)
    for k in range(N + 1):
        m.at(result.q[:, k])
        v = result.v[:, k]
        kinetic[k] = 0.5 * v @ _mass(m) @ v
        potential[k] = float(pin.computePotentialEnergy(m.model, m.data, m.qp))
        if k == 0:
            continue
        elastic[k - 1] = step_energy(m, problem, result, k)
        iv = interval(m, result, k)
        damping[k - 1] = -iv.passive.damping @ iv.delta
        actuator[:, k - 1] = result.u[:, k - 1] * (B.T @ iv.delta)
        normal[:, k - 1] = iv.normal @ iv.delta
        allowance[:, k - 1] = np.maximum(result.normal_force[:, k - 1] * iv.gap, 0.0)
        friction[:, k - 1] = iv.tangential @ iv.delta
        limits[k - 1] = iv.limits @ iv.delta
        m.at(iv.q_eval)
        dv = v - result.v[:, k - 1]
        dissipation[k - 1] = dv @ _mass(m) @ (iv.w - 0.5 * (v + result.v[:, k - 1]))
    dke, dpe, delastic = np.diff(kinetic), np.diff(potential), elastic
    work = actuator.sum(axis=0) + normal.sum(axis=0) + friction.sum(axis=0) + limits - damping - dissipation
    rest = dke + dpe + delastic - work
    switching = switch_energy(m, problem, result)
    return EnergySteps(
        actuator, dke, dpe, normal, allowance, friction, limits, dissipation, rest, delastic, damping, switching
    )


def audit(problem: Model, result: Result) -> EnergyAudit:
    s = energy_steps(problem, result)
    gross = float(np.sum(np.abs(s.actuator)))
    values = (
        np.sum(np.maximum(s.actuator, 0.0)),
        np.sum(np.minimum(s.actuator, 0.0)),
        np.sum(s.kinetic),
        np.sum(s.potential),
        np.sum(s.normal),
        np.sum(s.friction),
        np.sum(s.limits),
        np.sum(s.dissipation),
        np.sum(s.rest),
        np.sum(np.maximum(s.normal - s.normal_allowance, 0.0)),
        np.sum(np.maximum(s.friction, 0.0)),
        np.sum(np.maximum(s.limits, 0.0)),
        gross + np.sum(np.abs(s.potential)) + np.sum(np.abs(s.elastic)),
        np.sum(s.elastic),
        np.sum(s.damping),
        np.sum(np.abs(s.switching)),
    )
    return EnergyAudit(*(float(x) for x in values))


def _mass(m: PinocchioModel) -> np.ndarray:
    M = pin.crba(m.model, m.data, m.qp)
    return np.triu(M) + np.triu(M, 1).T
