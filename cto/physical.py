"""The physical verdict of a result, from the energy audit and a replay, independent of the solver.

Ipopt's "solved" says the NLP's equations hold; this says the plan is physics. With
E_ref = m max(|g|, 9.81 m/s²) · 1 m (the energy of lifting the robot by a metre; without
gravity still that of the Earth's, so that round-off is not a leak) and W_act the gross actuator
work Σ |u·Δ|, the tolerance on a leak is E_tol = 1e-4 E_ref + 0.01 W_act, and the checks are:

* floor work: normal contact work beyond the relaxation's allowance λ_n G (energy audit
  ``contact_normal_excess``) ≤ E_tol — the ground must not push a separating point;
* friction work > 0 and joint-stop work > 0 (summed over the steps where they are positive) ≤ E_tol;
* energy from the discretisation: the audit's rest ≤ 0.05 · throughput + E_tol, where
  throughput is W_act + Σ_k |ΔPE_k| + Σ_k |ΔE_elastic,k|: energy the scheme creates must stay
  small against the work that flows through the actuators, gravity and the springs, or the plan
  lives off the time discretisation.
  A negative rest (the scheme losing energy beyond D_step: the plan pays for more than physics
  needs) is reported by the audit and not refused;
* energy stored by switching (audit ``switching``, Σ_k |(c_{k+1} − c_k) ½ k l(q_k)²| of every
  clutch) ≤ E_tol — a clutch may switch only while its spring is at rest (seed eq. 42);
* replay (when the integrator is replayable): from every planned knot k, one step of the
  independent LCP stepper (:mod:`cto.sim.replay`) with the plan's u and h must land near knot
  k+1. Two consistent first-order schemes differ by O(h²) per step, which can be a sizeable
  part of a step's velocity change when the motion is fast, so the yardstick is the step itself:

      ratio_v,k = ‖v_sim − v_{k+1}‖_M / (‖v_{k+1} − v_k‖_M + ‖h M⁻¹ F_ref‖_M),
      ratio_q,k = ‖q_sim − q_{k+1}‖_M / (h (‖v_{k+1} − v_k‖_M + ‖h M⁻¹ F_ref‖_M)),

  (M = M(q_k), F_ref the replay's force reference) and both must be ≤ 1: the simulator may
  disagree with the plan by at most what the plan says happened in the step. This is a coarse
  check (measured: a correct plan of a tall box pivoting fast at h = 0.01 s disagrees with the
  stepper by 30 % of its own velocity change); spurious roots of the implicit step are caught by
  the discretisation check (the energy they create) and ruled out by ``joint_velocity`` bounds.
  Steps next to a change of the set of loaded contacts, stops and tendons (a touch-down, a
  lift-off, a tendon going taut) are left out: there two first-order schemes may put the event
  in neighbouring steps.
* a link through a surface (:mod:`cto.bodies`): no sample of a link's URDF geometry is deeper
  than ``PENETRATION_DEPTH`` (5 mm) inside a surface of the environment, at a knot or at the
  midpoint of a step; the worst link, surface, knot and depth are kept with the check.

A result that solved but fails a check gets the status ``solved_unphysical``.
"""

from __future__ import annotations

import numpy as np

from cto.bodies import PENETRATION_DEPTH, Penetration
from cto.energy import EnergyAudit
from cto.model import Model
from cto.result import BODIES_CHECK, Check, Result, Verdict
from cto.sim.replay import event_steps, one_step

LEAK_OF_REFERENCE = 1e-4  # of m |g| · 1 m
STANDARD_GRAVITY = 9.81  # m/s²: the least |g| of E_ref, so that without gravity round-off is no leak
LEAK_OF_ACTUATOR_WORK = 0.01
REST_OF_THROUGHPUT = 0.05


def energy_tolerance(mass: float, gravity: np.ndarray, audit: EnergyAudit) -> float:
    """E_tol (J): see the module docstring."""
    gross = audit.actuator_positive - audit.actuator_negative
    weight = mass * max(float(np.linalg.norm(gravity)), STANDARD_GRAVITY)
    return LEAK_OF_REFERENCE * weight + LEAK_OF_ACTUATOR_WORK * gross


def replay_ratios(problem: Model, result: Result) -> tuple[float, float]:
    """The largest ratio_q and ratio_v of the module docstring (∞ where a step's LCP failed)."""
    one = one_step(problem, result)
    near_event = event_steps(problem, result)
    scale = one.change + one.reference
    ratio_q = (one.position_error / (result.h * scale))[~near_event]
    ratio_v = (one.velocity_error / scale)[~near_event]
    return float(np.max(ratio_q, initial=0.0)), float(np.max(ratio_v, initial=0.0))


def bodies_check(worst: Penetration) -> Check:
    """The body check of the module docstring, from the plan's deepest sample."""
    return Check(BODIES_CHECK, max(worst.depth, 0.0), PENETRATION_DEPTH, "m", worst.line(), worst.as_dict())


def verdict(
    mass: float,
    gravity: np.ndarray,
    audit: EnergyAudit,
    replay_ratios: tuple[float, float] | None = None,
    bodies: Penetration | None = None,
) -> Verdict:
    """The checks of the module docstring. ``replay_ratios``: the largest ratio_q and ratio_v
    (None: no replay); ``bodies``: the deepest sample of the body check (None: not checked)."""
    tol = energy_tolerance(mass, gravity, audit)
    checks = [
        Check("floor work beyond the relaxation", audit.contact_normal_excess, tol, "J"),
        Check("positive friction work", audit.friction_positive, tol, "J"),
        Check("positive joint-stop work", audit.limits_positive, tol, "J"),
        Check("energy from the discretisation", audit.discretisation, REST_OF_THROUGHPUT * audit.throughput + tol, "J"),
        Check("energy stored by switching", audit.switching, tol, "J"),
    ]
    if replay_ratios is not None:
        checks += [
            Check("replay one-step position ratio", replay_ratios[0], 1.0, "ratio"),
            Check("replay one-step velocity ratio", replay_ratios[1], 1.0, "ratio"),
        ]
    if bodies is not None:
        checks.append(bodies_check(bodies))
    return Verdict(tuple(checks))
