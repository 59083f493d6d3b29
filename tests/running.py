"""Checks of a running gait from a result's arrays, shared by the runner tests: hand physics and
pinocchio, never the solver's own rows."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin

from cto.result import EnergyAudit, Result

G = 9.81  # m/s²


def ballistic_accelerations(r: Result, urdf: Path, weight: float) -> list[tuple[int, np.ndarray]]:
    """The CoM's second difference (m/s², (3,)) at every knot k whose two neighbouring intervals
    carry no normal force (< 1e-6 of ``weight``, N): the flight phase's knots, where it must be
    gravity alone. The CoM is pinocchio's of the planned q (a first-order scheme: a nonlinear
    function of q, so its second difference is not the momentum's: compare to a few % of g)."""
    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    com = np.array([pin.centerOfMass(model, data, r.q[:, k]) for k in range(r.q.shape[1])])
    free = np.all(r.normal_force < 1e-6 * weight, axis=0)  # (N,), interval k+1 at index k
    h = np.diff(r.t)
    out = []
    for k in range(1, r.N):
        if free[k - 1] and free[k]:  # knots k-1, k, k+1: the velocities of intervals k and k+1
            out.append((k, ((com[k + 1] - com[k]) / h[k] - (com[k] - com[k - 1]) / h[k - 1]) / h[k]))
    return out


def assert_solved_and_physical(r: Result) -> None:
    """Ipopt's status is solved and every check of the physical verdict (energy audit, replay) holds."""
    assert r.status == "solved", (r.residuals, r.verdict)
    assert r.verdict.ok, r.verdict


def assert_no_floor_work(energy: EnergyAudit) -> None:
    """The audit's normal work of the floor beyond the relaxation and its positive friction work
    are within 1e-6 of the actuators' gross work (J)."""
    gross = energy.actuator_positive - energy.actuator_negative
    assert energy.contact_normal_excess <= 1e-6 * gross
    assert energy.friction_positive <= 1e-6 * gross


def assert_nominal_boundary_states(r: Result, nominal: Result, rise: float = 0.0) -> None:
    """q and v at knot 0 are ``nominal``'s knot 0, and at knot N the same state ``rise`` (m)
    higher, all but the final base_x (the stride's advance, free), to 1e-9."""
    assert r.joint_names == nominal.joint_names
    end = nominal.q[:, 0].copy()
    end[r.joint("base_z")] += rise
    keep = np.arange(len(r.joint_names)) != r.joint("base_x")
    np.testing.assert_allclose(r.q[:, 0], nominal.q[:, 0], atol=1e-9)
    np.testing.assert_allclose(r.v[:, 0], nominal.v[:, 0], atol=1e-9)
    np.testing.assert_allclose(r.q[keep, -1], end[keep], atol=1e-9)
    np.testing.assert_allclose(r.v[:, -1], nominal.v[:, 0], atol=1e-9)
