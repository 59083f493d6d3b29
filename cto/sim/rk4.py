"""An accurate reference integrator of the smooth dynamics (no contacts, no joint limits).

    q̇ = Φ(q) v,    M(q) v̇ = B u − c(q, v)        (c: Coriolis, centrifugal and gravity terms)

v̇ comes from pinocchio's ABA with τ = B u (N or N m per joint) and the problem's gravity
(m/s²), as :class:`cto.pinocchio_model.PinocchioModel` sets it; the URDF's joint limits play no part.
Φ (:func:`coordinate_rate`) is the identity on one-DOF coordinates (a revolute angle or a
prismatic length: q̇ = v); a free flyer's position moves with its frame's linear velocity
turned into the parent frame, ṗ = R(quat) v_lin, and a quaternion as quaṫ = ½ quat ⊗ (ω, 0),
ω in the joint's own frame (pinocchio's convention). The state (q, v) is advanced by classical
fourth-order Runge–Kutta in these coordinates (v̇ and ṗ see each quaternion scaled to unit
length, and it is scaled back after every sub-step, a change of O(dt⁵)), on ``substeps`` equal sub-steps of each
interval k, with u_k held constant over it (zero-order hold), so the error at a knot is
O((h / substeps)⁴). It is meant to replay a plan's inputs and measure the error of the plan's
own (lower-order) transcription.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

if TYPE_CHECKING:
    from cto.model import Model
    from cto.robot import Robot

SUBSTEPS = 20


class SmoothDynamics:
    """v̇(q, v, u) of a problem's robot, by ABA (numpy, pinocchio)."""

    def __init__(self, problem: Model) -> None:
        self.robot = problem.robot
        self.model = problem.robot.model.copy()
        self.model.gravity = pin.Motion(np.asarray(problem.gravity, dtype=float), np.zeros(3))
        self.data = self.model.createData()
        self.B = problem.robot.actuation_matrix(problem.actuator_names)  # (nv, nu)

    def acceleration(self, q: np.ndarray, v: np.ndarray, u: np.ndarray) -> np.ndarray:
        """v̇ = M(q)⁻¹ (B u − c(q, v)) (nv,), for q (nq,) in cto coordinates, v (nv,), u (nu,).
        Quaternions are taken at unit length: so the field is smooth off the unit sphere too, where
        RK4's stages go, and its flow from a unit quaternion is the true one (RK4 keeps order 4)."""
        qp = self.robot.to_pinocchio_q(q if self.robot.vector_space else self.robot.normalize(q))
        return np.array(pin.aba(self.model, self.data, qp, v, self.B @ u))


def coordinate_rate(robot: Robot, q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """q̇ = Φ(q) v (nq,) for q (nq,), v (nv,): see the module docstring (v itself when every
    joint has one degree of freedom)."""
    if robot.vector_space:
        return v
    rate = np.zeros(robot.nq)
    for j in robot.joints:
        vj = v[j.v_slice]
        if j.rotation_slice is None:
            rate[j.q_slice] = vj
            continue
        quat = q[j.rotation_slice]
        rate[j.rotation_slice] = 0.5 * _times_pure(quat, vj[-3:])
        if j.kind == "free_flyer":
            rate[j.idx_q : j.idx_q + 3] = _rotation(quat) @ vj[:3]
    return rate


def _times_pure(quat: np.ndarray, w: np.ndarray) -> np.ndarray:
    """quat ⊗ (w, 0) (4,), quaternions as (x, y, z, w)."""
    vec, scalar = quat[:3], quat[3]
    return np.concatenate([scalar * w + np.cross(vec, w), [-vec @ w]])


def _rotation(quat: np.ndarray) -> np.ndarray:
    """R (3, 3) of the quaternion (x, y, z, w) scaled to unit length."""
    x, y, z, w = quat / np.linalg.norm(quat)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def rk4_step(
    dyn: SmoothDynamics, q: np.ndarray, v: np.ndarray, u: np.ndarray, dt: float
) -> tuple[np.ndarray, np.ndarray]:
    """One classical RK4 step of length ``dt`` (s) of (q̇, v̇) = (Φ(q) v, v̇(q, v, u))."""
    rate = lambda q, v: coordinate_rate(dyn.robot, q, v)
    k1q, k1v = rate(q, v), dyn.acceleration(q, v, u)
    q2, k2v_in = q + 0.5 * dt * k1q, v + 0.5 * dt * k1v
    k2q, k2v = rate(q2, k2v_in), dyn.acceleration(q2, k2v_in, u)
    q3, k3v_in = q + 0.5 * dt * k2q, v + 0.5 * dt * k2v
    k3q, k3v = rate(q3, k3v_in), dyn.acceleration(q3, k3v_in, u)
    q4, k4v_in = q + dt * k3q, v + dt * k3v
    k4q, k4v = rate(q4, k4v_in), dyn.acceleration(q4, k4v_in, u)
    q_next = q + dt / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q)
    v_next = v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
    return (q_next if dyn.robot.vector_space else dyn.robot.normalize(q_next)), v_next


def integrate_interval(
    dyn: SmoothDynamics, q: np.ndarray, v: np.ndarray, u: np.ndarray, h: float, substeps: int = SUBSTEPS
) -> tuple[np.ndarray, np.ndarray]:
    """(q, v) after an interval of length ``h`` (s) under u (nu,) held, in ``substeps`` RK4 steps."""
    for _ in range(substeps):
        q, v = rk4_step(dyn, q, v, u, h / substeps)
    return q, v


def rollout(
    problem: Model,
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
    h = np.asarray(h, dtype=float).ravel()
    N = h.size
    u = np.asarray(u, dtype=float).reshape(dyn.B.shape[1], N)
    q = np.zeros((len(q0), N + 1))
    v = np.zeros((len(v0), N + 1))
    q[:, 0], v[:, 0] = q0, v0
    for k in range(N):
        q[:, k + 1], v[:, k + 1] = integrate_interval(dyn, q[:, k], v[:, k], u[:, k], h[k], substeps)
    return q, v
