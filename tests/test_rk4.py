"""The reference RK4 integrator: exact on polynomial motion, fourth order, energy-conserving without inputs."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pinocchio as pin
from conftest import PROBLEMS, brick_data

from cto.problem import load
from cto.sim.rk4 import SmoothDynamics, rollout


def test_free_fall_and_pushed_brick_are_exact(write_problem: Callable) -> None:
    """No contacts in RK4: z(t) = z0 + w0 t − g t²/2; x under piecewise-constant u/m; θ = θ0 + ω t."""
    problem = load(write_problem(brick_data()))
    N, h, g, m = 8, 0.1, 9.81, 1.0  # robots/brick.urdf: 1 kg
    u = np.linspace(-5.0, 7.0, N).reshape(1, N)  # N, on joint x
    q0, v0 = np.array([0.2, 1.0, 0.3]), np.array([-0.4, 2.5, 1.5])
    q, v = rollout(problem, q0, v0, u, np.full(N, h), substeps=3)
    t = np.arange(N + 1) * h
    np.testing.assert_allclose(q[1], q0[1] + v0[1] * t - 0.5 * g * t**2, atol=1e-10)
    np.testing.assert_allclose(v[1], v0[1] - g * t, atol=1e-10)
    vx = v0[0] + np.concatenate([[0.0], np.cumsum(u[0] / m * h)])
    x = q0[0] + np.concatenate([[0.0], np.cumsum(0.5 * (vx[:-1] + vx[1:]) * h)])
    np.testing.assert_allclose(v[0], vx, atol=1e-10)
    np.testing.assert_allclose(q[0], x, atol=1e-10)
    np.testing.assert_allclose(q[2], q0[2] + v0[2] * t, atol=1e-10)  # torque-free spin about the CoM


def test_fourth_order_under_halving_substeps() -> None:
    """Final-state error against 512 sub-steps shrinks 2⁴ = 16× per halving (measured 19.6, 18.0, 17.1)."""
    problem = load(PROBLEMS / "double_pendulum.yaml")
    N, h = 10, 0.05
    t = np.arange(N) * h
    u = np.vstack([3.0 * np.sin(5.0 * t), 2.0 * np.cos(3.0 * t)])
    q0, v0 = np.array([0.5, -0.3]), np.array([1.0, 2.0])
    ref = np.concatenate(rollout(problem, q0, v0, u, np.full(N, h), substeps=512))[:, -1]
    errors = []
    for substeps in (32, 64, 128):
        state = np.concatenate(rollout(problem, q0, v0, u, np.full(N, h), substeps=substeps))[:, -1]
        errors.append(np.max(np.abs(state - ref)))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all((orders > 3.8) & (orders < 4.4)), (errors, orders)


def test_energy_is_conserved_without_inputs() -> None:
    """u = 0: kinetic + potential energy (pinocchio) stays constant along a 1 s swing of the double pendulum."""
    problem = load(PROBLEMS / "double_pendulum.yaml")
    N = 20
    q, v = rollout(problem, np.array([2.0, -1.0]), np.array([0.0, 3.0]), np.zeros((2, N)), np.full(N, 0.05))
    model = SmoothDynamics(problem).model
    data = model.createData()
    to_pin = problem.robot.to_pinocchio_q
    energy = [pin.computeMechanicalEnergy(model, data, to_pin(qk), vk) for qk, vk in zip(q.T, v.T)]
    assert np.ptp(energy) < 1e-6  # J, of about 2.1 J (measured 1.9e-7)
    assert np.ptp(q[1]) > 1.0  # it really swings
