"""Every registered residual (cto.residuals.RESIDUALS), found by itself: its symbolic form (a
CasADi Function of one knot) equals its numeric twin (pinocchio) at 1e-9, and its derivatives
in q and v equal central finite differences of the numeric twin at 1e-6. q moves along the
tangent space (q ⊕ ε e_i, :meth:`cto.robot.Robot.integrate`), so a free flyer's quaternion
stays a unit one. Robots: the brick and the walker (planar bases), the double pendulum, and a
box on a free flyer."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from conftest import ROBOTS

from cto.residuals import RESIDUALS
from cto.robot import Robot
from cto.symbolic import integrate

ROBOT_CASES = {
    "brick": lambda: Robot(ROBOTS / "brick.urdf"),
    "walker": lambda: Robot(ROBOTS / "walker.urdf"),
    "double_pendulum": lambda: Robot(ROBOTS / "double_pendulum.urdf"),
    "free_box": lambda: Robot(ROBOTS / "free_box.urdf", floating_base=True),
}
STATES = 3
EPS = 1e-6


@pytest.fixture(scope="module", params=list(ROBOT_CASES))
def robot(request: pytest.FixtureRequest) -> Robot:
    return ROBOT_CASES[request.param]()


def random_states(robot: Robot, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """``STATES`` seeded states: q (nq, K) a random tangent step from the neutral configuration, v (nv, K)."""
    rng = np.random.default_rng(seed)
    q = np.column_stack([robot.integrate(robot.neutral(), rng.uniform(-1.0, 1.0, robot.nv)) for _ in range(STATES)])
    return q, rng.normal(size=(robot.nv, STATES))


@pytest.mark.parametrize("name", RESIDUALS.names())
def test_symbolic_equals_numeric(robot: Robot, name: str) -> None:
    residual = RESIDUALS.get(name)
    q, v = random_states(robot, 11)
    numeric = residual.numeric(robot, q, v)
    symbolic = np.array(residual.symbolic(robot).map(STATES)(q, v))
    assert numeric.shape == symbolic.shape == (len(residual.rows(robot)), STATES)
    np.testing.assert_allclose(symbolic, numeric, atol=1e-9, rtol=0)
    assert np.ptp(numeric) > 0 or len(residual.rows(robot)) * STATES == 1  # the states tell the quantity apart


@pytest.mark.parametrize("name", RESIDUALS.names())
def test_derivatives_match_finite_differences(robot: Robot, name: str) -> None:
    """∂r/∂(q ⊕ dq)|_{dq=0} (rows, nv) and ∂r/∂v (rows, nv) of the symbolic form against central
    differences of the numeric twin, at each state."""
    residual = RESIDUALS.get(name)
    fn = residual.symbolic(robot)
    q, v, dq = ca.SX.sym("q", robot.nq), ca.SX.sym("v", robot.nv), ca.SX.sym("dq", robot.nv)
    r = fn(integrate(q, dq, robot), v)
    jacobians = ca.Function("jacobians", [q, v, dq], [ca.jacobian(r, dq), ca.jacobian(r, v)])
    Q, V = random_states(robot, 12)
    for k in range(STATES):
        qk, vk = Q[:, k], V[:, k]
        J_q, J_v = (np.array(J) for J in jacobians(qk, vk, np.zeros(robot.nv)))
        at = lambda q_, v_: residual.numeric(robot, q_[:, None], v_[:, None])[:, 0]
        steps = np.eye(robot.nv) * EPS
        fd_q = np.column_stack([at(robot.integrate(qk, e), vk) - at(robot.integrate(qk, -e), vk) for e in steps]) / (2 * EPS)
        fd_v = np.column_stack([at(qk, vk + e) - at(qk, vk - e) for e in steps]) / (2 * EPS)
        np.testing.assert_allclose(J_q, fd_q, atol=1e-6, rtol=0)
        np.testing.assert_allclose(J_v, fd_v, atol=1e-6, rtol=0)
