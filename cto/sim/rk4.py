"""An accurate reference integrator of the smooth dynamics (no contacts, no joint limits).

    q̇ = v,    M(q) v̇ = B u − c(q, v)        (c: Coriolis, centrifugal and gravity terms)

v̇ comes from pinocchio's ABA with τ = B u (N or N m per joint) and the problem's gravity
(m/s²), as :class:`cto.verify.PinocchioModel` sets it; the URDF's joint limits play no part.
The state (q, v) (nq = nv: every cto coordinate is a revolute angle or a prismatic length,
so q̇ = v) is advanced by classical fourth-order Runge–Kutta on ``substeps`` equal sub-steps
of each interval k, with u_k held constant over it (zero-order hold), so the error at a knot
is O((h / substeps)⁴). It is meant to replay a plan's inputs and measure the error of the
plan's own (lower-order) transcription.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

if TYPE_CHECKING:
    from cto.problem import Problem

SUBSTEPS = 20


class SmoothDynamics:
    """v̇(q, v, u) of a problem's robot, by ABA (numpy, pinocchio)."""

    def __init__(self, problem: Problem) -> None:
        self.robot = problem.robot
        self.model = problem.robot.model.copy()
        self.model.gravity = pin.Motion(np.asarray(problem.gravity, dtype=float), np.zeros(3))
        self.data = self.model.createData()
        self.B = problem.robot.actuation_matrix(problem.actuator_names)  # (nv, nu)

    def acceleration(self, q: np.ndarray, v: np.ndarray, u: np.ndarray) -> np.ndarray:
        """v̇ = M(q)⁻¹ (B u − c(q, v)) (nv,), for q (nq,) in cto coordinates, v (nv,), u (nu,)."""
        qp = self.robot.to_pinocchio_q(q)
        return np.array(pin.aba(self.model, self.data, qp, v, self.B @ u))


def rk4_step(
    dyn: SmoothDynamics, q: np.ndarray, v: np.ndarray, u: np.ndarray, dt: float
) -> tuple[np.ndarray, np.ndarray]:
    """One classical RK4 step of length ``dt`` (s) of (q̇, v̇) = (v, v̇(q, v, u))."""
    k1q, k1v = v, dyn.acceleration(q, v, u)
    k2q = v + 0.5 * dt * k1v
    k2v = dyn.acceleration(q + 0.5 * dt * k1q, k2q, u)
    k3q = v + 0.5 * dt * k2v
    k3v = dyn.acceleration(q + 0.5 * dt * k2q, k3q, u)
    k4q = v + dt * k3v
    k4v = dyn.acceleration(q + dt * k3q, k4q, u)
    q_next = q + dt / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q)
    v_next = v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
    return q_next, v_next


def integrate_interval(
    dyn: SmoothDynamics, q: np.ndarray, v: np.ndarray, u: np.ndarray, h: float, substeps: int = SUBSTEPS
) -> tuple[np.ndarray, np.ndarray]:
    """(q, v) after an interval of length ``h`` (s) under u (nu,) held, in ``substeps`` RK4 steps."""
    for _ in range(substeps):
        q, v = rk4_step(dyn, q, v, u, h / substeps)
    return q, v


def rollout(
    problem: Problem,
    q0: np.ndarray,
    v0: np.ndarray,
    u: np.ndarray,
    h: np.ndarray,
    substeps: int = SUBSTEPS,
) -> tuple[np.ndarray, np.ndarray]:
    """Integrate from (q0 (nq,), v0 (nv,)) under u (nu, N) held over intervals of length h (N,) s.

    Returns q (nq, N+1) and v (nv, N+1) at the knots t_k = h_1 + … + h_k, knot 0 the start;
    column k−1 of u acts over interval k, [t_{k−1}, t_k], as in :class:`cto.result.Result`.
    """
    dyn = SmoothDynamics(problem)
    u = np.asarray(u, dtype=float).reshape(dyn.B.shape[1], -1)
    h = np.asarray(h, dtype=float).ravel()
    N = h.size
    q = np.zeros((len(q0), N + 1))
    v = np.zeros((len(v0), N + 1))
    q[:, 0], v[:, 0] = q0, v0
    for k in range(N):
        q[:, k + 1], v[:, k + 1] = integrate_interval(dyn, q[:, k], v[:, k], u[:, k], h[k], substeps)
    return q, v
