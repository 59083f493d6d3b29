"""Physics residuals of a result, computed independently of the solver and of cto's CasADi code.

Dynamics come from pinocchio's numerical RNEA and joint Jacobians, distances from each
geometry's numpy reference, complementarity pairs from the friction model's numpy form.
A trajectory is *solved* only if every residual is within ``TOLERANCE``.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from cto.problem import Problem
from cto.result import Residuals, Result

TOLERANCE = 1e-6


def _skew(a: np.ndarray) -> np.ndarray:
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


class PinocchioModel:
    """pinocchio evaluation of the quantities verify needs, at one configuration."""

    def __init__(self, problem: Problem) -> None:
        self.problem = problem
        self.robot = problem.robot
        self.model = problem.robot.model.copy()
        self.model.gravity = pin.Motion(np.asarray(problem.gravity, dtype=float), np.zeros(3))
        self.data = self.model.createData()

    def at(self, q: np.ndarray) -> None:
        self.qp = self.robot.to_pinocchio_q(q)
        pin.computeJointJacobians(self.model, self.data, self.qp)
        pin.updateFramePlacements(self.model, self.data)

    def link_pose(self, link: str | None) -> tuple[np.ndarray, np.ndarray]:
        if link is None:
            return np.eye(3), np.zeros(3)
        M = self.data.oMf[self.robot.link_frame_id(link)]
        return M.rotation.copy(), M.translation.copy()

    def point_jacobian(self, link: str | None, p_W: np.ndarray) -> np.ndarray:
        """(3, nv) Jacobian of the world velocity of link's material point at p_W."""
        if link is None:
            return np.zeros((3, self.robot.nv))
        joint = self.robot.links[self.robot.link_index[link]].joint + 1
        if joint == 0:
            return np.zeros((3, self.robot.nv))
        J = pin.getJointJacobian(self.model, self.data, joint, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        o = self.data.oMi[joint].translation
        return J[:3] - _skew(p_W - o) @ J[3:]

    def contact(self, i: int) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
        """(φ, n, J_rel, touching point) of contact i at the current configuration."""
        c = self.problem.contacts[i]
        R, p = self.link_pose(c.spec.link)
        center = p + R @ np.asarray(c.spec.point)
        phi, n, closest = c.geometry.distance(c.surface, center, self.link_pose(c.surface.link))
        touch = center - c.spec.radius * n
        J = self.point_jacobian(c.spec.link, touch) - self.point_jacobian(c.surface.link, closest)
        return phi - c.spec.radius, n, J, touch


def verify(problem: Problem, result: Result, bounds_violation: float) -> Residuals:
    """Residuals of eq. (7) and of every complementarity pair; ``bounds_violation`` is passed through."""
    m = PinocchioModel(problem)
    robot = problem.robot
    N, nc = result.N, len(problem.contacts)
    B = robot.actuation_matrix(problem.actuator_names)
    limit_rows = [robot.joint_index[lim.joint] for lim in problem.limits]
    h = result.h
    phi = np.zeros((nc, N + 1))
    psi = np.zeros((nc, N + 1))
    worst_dyn = 0.0
    for k in range(N + 1):
        m.at(result.q[:, k])
        tau_c = np.zeros(robot.nv)
        for i in range(nc):
            phi[i, k], n, J, _ = m.contact(i)
            t = np.cross([0.0, 1.0, 0.0], n)
            psi[i, k] = t @ (J @ result.v[:, k])
            if k > 0:
                tau_c += J.T @ result.force_world[i, :, k - 1]
        if k == 0:
            continue
        tau_lim = np.zeros(robot.nv)
        np.add.at(tau_lim, limit_rows, result.limit_lower[:, k - 1] - result.limit_upper[:, k - 1])
        a = (result.v[:, k] - result.v[:, k - 1]) / h[k - 1]
        tau = pin.rnea(m.model, m.data, m.qp, result.v[:, k], a)
        momentum = h[k - 1] * (tau - B @ result.u[:, k - 1] - tau_c - tau_lim)
        position = result.q[:, k] - result.q[:, k - 1] - h[k - 1] * result.v[:, k]
        worst_dyn = max(worst_dyn, float(np.max(np.abs(momentum))), float(np.max(np.abs(position))))

    pairs: list[tuple[np.ndarray, np.ndarray]] = []
    for i, c in enumerate(problem.contacts):
        x = {name: result.extras[name][i] for name in (v.name for v in problem.friction.variables)}
        pairs += problem.friction.numeric_pairs(phi[i, 1:], psi[i, 1:], c.spec.friction, x)
    for i, lim in enumerate(problem.limits):
        qj = result.q[robot.joint_index[lim.joint], 1:]
        pairs += [(qj - lim.lower, result.limit_lower[i]), (lim.upper - qj, result.limit_upper[i])]
    G = np.concatenate([g for g, _ in pairs]) if pairs else np.zeros(0)
    H = np.concatenate([hh for _, hh in pairs]) if pairs else np.zeros(0)
    min_gap = float(min(np.min(G, initial=np.inf), np.min(phi[:, 0], initial=np.inf)))
    return Residuals(
        dynamics=worst_dyn,
        complementarity=float(np.max(np.abs(G * H), initial=0.0)),
        min_gap=min_gap if np.isfinite(min_gap) else 0.0,
        min_force=float(np.min(H, initial=0.0)),
        bounds=bounds_violation,
    )
