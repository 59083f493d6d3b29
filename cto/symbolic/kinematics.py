"""Forward kinematics and velocities over the robot's tree, as CasADi SX expressions."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pinocchio as pin

from cto.robot import Robot
from cto.symbolic.joints import JOINT_KINDS
from cto.symbolic.spatial import Pose, compose, motion_to_child


def se3(M: pin.SE3) -> Pose:
    return ca.SX(ca.DM(M.rotation)), ca.SX(ca.DM(M.translation))


class Kinematics:
    """Poses and twists of every joint frame for symbolic q (nq,) and v (nv,).

    ``local[i]`` is parent_M_joint; ``world[i]`` is world_M_joint; ``twist[i]`` is the joint
    frame's spatial velocity expressed in that frame; ``subspace[i]`` is joint i's motion
    subspace S = (linear (3, nv_i), angular (3, nv_i)) in its frame. Built once per knot
    function, so RNEA and every contact share the same sub-expressions.
    """

    def __init__(self, robot: Robot, q: ca.SX, v: ca.SX) -> None:
        self.robot, self.q, self.v = robot, q, v
        self.local: list[Pose] = []
        self.world: list[Pose] = []
        self.twist: list[tuple[ca.SX, ca.SX]] = []
        self.subspace: list[tuple[ca.DM, ca.DM]] = []
        for j in robot.joints:
            kind = JOINT_KINDS[j.kind]
            M = compose(se3(j.placement), kind.motion(j, q[j.q_slice]))
            self.local.append(M)
            S_lin, S_ang = kind.subspace(j)
            self.subspace.append((S_lin, S_ang))
            if j.parent < 0:
                self.world.append(M)
                v_p, w_p = ca.SX.zeros(3), ca.SX.zeros(3)
            else:
                self.world.append(compose(self.world[j.parent], M))
                v_p, w_p = self.twist[j.parent]
            v_i, w_i = motion_to_child(M, v_p, w_p)
            v_j = v[j.v_slice]
            self.twist.append((v_i + S_lin @ v_j, w_i + S_ang @ v_j))

    def link_pose(self, link: str) -> Pose:
        L = self.robot.links[self.robot.link_index[link]]
        return self._joint_pose(L.joint, se3(L.placement))

    def point_position(self, link: str, point: np.ndarray) -> ca.SX:
        """p_W (3,) of a point given in the link frame."""
        R, p = self.link_pose(link)
        return p + R @ ca.DM(point)

    def point_velocity(self, link: str, point: np.ndarray) -> ca.SX:
        """Velocity in world coordinates (3,) of a point fixed in the link."""
        return self.material_velocity(link, self.point_position(link, point))

    def material_velocity(self, link: str, p_W: ca.SX) -> ca.SX:
        """World velocity of the material point of ``link`` that is at world position ``p_W`` now."""
        joint = self.robot.links[self.robot.link_index[link]].joint
        if joint < 0:
            return ca.SX.zeros(3)
        R, p = self.world[joint]
        v, w = self.twist[joint]
        r = R.T @ (p_W - p)
        return R @ (v + ca.cross(w, r))

    def _joint_pose(self, joint: int, M: Pose) -> Pose:
        return M if joint < 0 else compose(self.world[joint], M)
