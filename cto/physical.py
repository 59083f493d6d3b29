"""The physical verdict of a result, from the energy audit and a replay, independent of the solver.

Ipopt's "solved" says the NLP's equations hold; this says the plan is physics. With
E_ref = m |g| · 1 m (the energy of lifting the robot by a metre) and W_act the gross actuator
work Σ |u·Δ|, the tolerance on a leak is E_tol = 1e-4 E_ref + 0.01 W_act, and the checks are:

* floor work: normal contact work beyond the relaxation's allowance λ_n G (energy audit
  ``contact_normal_excess``) ≤ E_tol — the ground must not push a separating point;
* friction work > 0 and joint-stop work > 0 (summed over the steps where they are positive) ≤ E_tol;
* discretisation: |rest| of the audit ≤ 0.05 · throughput + E_tol, where throughput is
  W_act + Σ_k |ΔPE_k| + Σ_k |ΔKE_k|: the integrator's own term must stay small against the
  energy that flows, or the plan lives off the time discretisation;
* replay (when given): every one-step replay from a planned knot reaches the next planned knot
  in position and in velocity within the replay's reference (:mod:`cto.sim.replay`, ratio ≤ 1).

A result that solved but fails a check gets the status ``solved_unphysical``.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from cto.energy import EnergyAudit

LEAK_OF_REFERENCE = 1e-4  # of m |g| · 1 m
LEAK_OF_ACTUATOR_WORK = 0.01
REST_OF_THROUGHPUT = 0.05


@dataclass(frozen=True)
class Check:
    """One physical check: ``value`` (``unit``) against ``limit``; ok when value ≤ limit."""

    name: str
    value: float
    limit: float
    unit: str

    @property
    def ok(self) -> bool:
        return bool(self.value <= self.limit)

    def as_dict(self) -> dict[str, Any]:
        return asdict(self) | {"ok": self.ok}


@dataclass(frozen=True)
class Verdict:
    checks: tuple[Check, ...]

    @property
    def ok(self) -> bool:
        return all(c.ok for c in self.checks)

    def failing(self) -> list[Check]:
        return [c for c in self.checks if not c.ok]

    def as_list(self) -> list[dict[str, Any]]:
        return [c.as_dict() for c in self.checks]


def energy_tolerance(mass: float, gravity: np.ndarray, audit: EnergyAudit) -> float:
    """E_tol (J): see the module docstring."""
    gross = audit.actuator_positive - audit.actuator_negative
    return LEAK_OF_REFERENCE * mass * float(np.linalg.norm(gravity)) + LEAK_OF_ACTUATOR_WORK * gross


def verdict(mass: float, gravity: np.ndarray, audit: EnergyAudit, replay_ratios: tuple[float, float] | None = None) -> Verdict:
    """The checks of the module docstring. ``replay_ratios``: the largest one-step position and
    velocity ratios of a replay (None: no replay)."""
    tol = energy_tolerance(mass, gravity, audit)
    checks = [
        Check("floor work beyond the relaxation", audit.contact_normal_excess, tol, "J"),
        Check("positive friction work", audit.friction_positive, tol, "J"),
        Check("positive joint-stop work", audit.limits_positive, tol, "J"),
        Check("discretisation rest", abs(audit.discretisation), REST_OF_THROUGHPUT * audit.throughput + tol, "J"),
    ]
    if replay_ratios is not None:
        checks += [
            Check("replay one-step position", replay_ratios[0], 1.0, "ratio"),
            Check("replay one-step velocity", replay_ratios[1], 1.0, "ratio"),
        ]
    return Verdict(tuple(checks))
