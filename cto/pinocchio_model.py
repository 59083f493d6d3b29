"""pinocchio evaluation of a model at one configuration: link poses, point Jacobians and the
contacts' distances, what the numeric checks (verify, the energy audit, replay) read."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from cto.model import Model


def _skew(a: np.ndarray) -> np.ndarray:
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


class PinocchioModel:
    """pinocchio evaluation of the quantities verify needs, at one configuration."""

    def __init__(self, problem: Model) -> None:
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
        J = J.reshape(6, self.robot.nv)  # a one-velocity model's comes back as a (6,) vector
        o = self.data.oMi[joint].translation
        return J[:3] - _skew(p_W - o) @ J[3:]

    def contact(self, i: int) -> ContactState:
        """Contact i at the current configuration."""
        c = self.problem.contacts[i]
        R, p = self.link_pose(c.spec.link)
        center = p + R @ np.asarray(c.spec.point)
        surface = self.link_pose(c.surface.link)
        phi, n, closest = c.geometry.distance(c.surface, center, surface)
        touch = center - c.spec.radius * n
        J = self.point_jacobian(c.spec.link, touch) - self.point_jacobian(c.surface.link, closest)
        R_surface = surface[0]
        hint = R_surface @ np.asarray(c.surface.tangent_hint(R_surface.T @ n), dtype=float)
        return ContactState(phi - c.spec.radius, n, J, touch, hint)


@dataclass(frozen=True)
class ContactState:
    """One contact at one configuration, numeric. phi: signed distance (m); normal (3,);
    J: (3, nv) Jacobian of the relative velocity of the touching point; point (3,) m, world;
    tangent_hint (3,): the surface's, in world coordinates."""

    phi: float
    normal: np.ndarray
    J: np.ndarray
    point: np.ndarray
    tangent_hint: np.ndarray

    @property
    def jn(self) -> np.ndarray:
        """J_n = nᵀ J (nv,)."""
        return self.normal @ self.J
