"""cto's CasADi rigid-body code (cto.symbolic) against pinocchio's numerical algorithms.

Every URDF in ``robots/`` and the coverage robot ``tests/data/mixed_joints.urdf`` is checked at
seeded random states: inverse dynamics, mass matrix, link placements, point Jacobians and
material-point velocities. The CasADi Functions are built once per robot and evaluated
numerically; pinocchio gets the same state through ``Robot.to_pinocchio_q`` (a continuous
joint is (cos θ, sin θ) there, its velocity coordinate is the same).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest

from cto.robot import Robot
from cto.symbolic.dynamics import make_inverse_dynamics
from cto.symbolic.kinematics import Kinematics

TESTS = Path(__file__).resolve().parent
MIXED = TESTS / "data" / "mixed_joints.urdf"
# robots with joints (a single body such as free_box.urdf moves on a free flyer: tests/test_freeflyer.py)
URDFS = [*sorted(p for p in (TESTS.parent / "robots").glob("*.urdf") if "<joint" in p.read_text()), MIXED]
N_STATES = 25
ATOL = 1e-9
GRAVITIES = {"default": np.array([0.0, 0.0, -9.81]), "tilted": np.array([1.3, -0.8, -9.5])}

# mixed_joints.urdf with its continuous joint about an unaligned axis: pinocchio builds a
# JointModelRevoluteUnboundedUnaligned, whose Python binding has no ``axis`` (Robot reads it
# from the motion subspace instead).
UNALIGNED_CONTINUOUS = pytest.param("unaligned_continuous", id="mixed_joints_unaligned_continuous")


@dataclass(frozen=True)
class Case:
    """A robot and its CasADi Functions, built once per module.

    ``rnea[g]``: (q, v, a) -> tau for gravity ``GRAVITIES[g]``; ``mass_columns``: rnea mapped
    over nv columns of a; ``poses``: q -> (R (3, 3 n_links), p (3, n_links)) of every link;
    ``jacobians``: q -> d point_velocity / dv, (3 n_links, nv), for each link's origin and for
    ``offsets[l]`` (link frame); ``velocities``: (q, v, P (3, n_links)) -> material velocity of
    each link at world point P[:, l], and point_velocity of ``offsets[l]``, both (3 n_links,).
    """

    robot: Robot
    rnea: dict[str, ca.Function]
    mass_columns: ca.Function
    poses: ca.Function
    jacobians: ca.Function
    velocities: ca.Function
    offsets: np.ndarray


def unaligned_continuous_urdf(directory: Path) -> Path:
    """A copy of mixed_joints.urdf whose continuous joint ``j_cont_z`` turns about (1, 1, 1)."""
    tree = ET.parse(MIXED)
    tree.find("joint[@name='j_cont_z']/axis").set("xyz", "1 1 1")
    path = directory / "mixed_joints_unaligned_continuous.urdf"
    tree.write(path)
    return path


@pytest.fixture(scope="module", params=[*[pytest.param(p, id=p.stem) for p in URDFS], UNALIGNED_CONTINUOUS])
def case(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Case:
    urdf = request.param
    if not isinstance(urdf, Path):
        urdf = unaligned_continuous_urdf(tmp_path_factory.mktemp("urdf"))
    robot = Robot(urdf)
    n, links = robot.nv, robot.link_names
    offsets = np.random.default_rng(7).uniform(-0.3, 0.3, (len(links), 3))
    q, v = ca.SX.sym("q", n), ca.SX.sym("v", n)
    P = ca.SX.sym("P", 3, len(links))
    kin = Kinematics(robot, q, v)
    poses = [kin.link_pose(link) for link in links]
    origin_vel = [kin.point_velocity(link, np.zeros(3)) for link in links]
    offset_vel = [kin.point_velocity(link, o) for link, o in zip(links, offsets)]
    material = [kin.material_velocity(link, P[:, i]) for i, link in enumerate(links)]
    rnea = {g: make_inverse_dynamics(robot, gravity) for g, gravity in GRAVITIES.items()}
    return Case(
        robot=robot,
        rnea=rnea,
        mass_columns=rnea["default"].map(n),
        poses=ca.Function("poses", [q], [ca.horzcat(*(R for R, _ in poses)), ca.horzcat(*(p for _, p in poses))]),
        jacobians=ca.Function(
            "jacobians",
            [q],
            [ca.jacobian(ca.vertcat(*origin_vel), v), ca.jacobian(ca.vertcat(*offset_vel), v)],
        ),
        velocities=ca.Function("velocities", [q, v, P], [ca.vertcat(*material), ca.vertcat(*offset_vel)]),
        offsets=offsets,
    )


def states(n: int, seed: int) -> Iterator[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """``N_STATES`` seeded random (q, v, a), each (n,)."""
    rng = np.random.default_rng(seed)
    for _ in range(N_STATES):
        yield rng.uniform(-np.pi, np.pi, n), rng.normal(size=n), rng.normal(size=n)


def skew(a: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def dense(x: ca.DM) -> np.ndarray:
    return np.array(ca.DM(x).full())


@pytest.mark.parametrize("gravity", GRAVITIES)
def test_rnea_matches_pinocchio(case: Case, gravity: str) -> None:
    """Our RNEA is pinocchio.rnea with the same gravity, including a gravity off the z axis."""
    model = case.robot.model.copy()
    model.gravity = pin.Motion(GRAVITIES[gravity], np.zeros(3))
    data = model.createData()
    for q, v, a in states(case.robot.nv, seed=1):
        expected = pin.rnea(model, data, case.robot.to_pinocchio_q(q), v, a)
        np.testing.assert_allclose(dense(case.rnea[gravity](q, v, a)).ravel(), expected, rtol=0, atol=ATOL)


def test_mass_matrix_matches_crba(case: Case) -> None:
    """Columns RNEA(q, 0, e_i) - RNEA(q, 0, 0) form pinocchio's joint-space inertia matrix."""
    model, n = case.robot.model, case.robot.nv
    data = model.createData()
    for q, _, _ in states(n, seed=2):
        M = dense(case.mass_columns(np.tile(q[:, None], n), np.zeros((n, n)), np.eye(n)))
        M -= dense(case.rnea["default"](q, np.zeros(n), np.zeros(n)))
        upper = pin.crba(model, data, case.robot.to_pinocchio_q(q))
        np.testing.assert_allclose(M, np.triu(upper) + np.triu(upper, 1).T, rtol=0, atol=ATOL)


def test_link_poses_match_frame_placements(case: Case) -> None:
    """Kinematics.link_pose of every link (fixed-joint children included) is pinocchio's oMf."""
    model, robot = case.robot.model, case.robot
    data = model.createData()
    for q, _, _ in states(robot.nv, seed=3):
        pin.framesForwardKinematics(model, data, robot.to_pinocchio_q(q))
        R_all, p_all = (dense(x) for x in case.poses(q))
        for i, link in enumerate(robot.link_names):
            oMf = data.oMf[robot.link_frame_id(link)]
            np.testing.assert_allclose(R_all[:, 3 * i : 3 * i + 3], oMf.rotation, rtol=0, atol=ATOL, err_msg=link)
            np.testing.assert_allclose(p_all[:, i], oMf.translation, rtol=0, atol=ATOL, err_msg=link)


def test_point_jacobians_match_frame_jacobians(case: Case) -> None:
    """d point_velocity / dv is pinocchio's LOCAL_WORLD_ALIGNED frame Jacobian, shifted to the point.

    At the link origin it is the linear block J_lin; at an offset point p it is
    J_lin - skew(p - p_frame) J_ang (v_p = v_frame + ω × (p - p_frame)).
    """
    model, robot = case.robot.model, case.robot
    data = model.createData()
    for q, _, _ in states(robot.nv, seed=4):
        pin.computeJointJacobians(model, data, robot.to_pinocchio_q(q))
        pin.updateFramePlacements(model, data)
        J_origin, J_offset = (dense(x) for x in case.jacobians(q))
        for i, link in enumerate(robot.link_names):
            fid = robot.link_frame_id(link)
            J = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED).reshape(6, robot.nv)  # (6,) for one velocity
            oMf = data.oMf[fid]
            r = oMf.rotation @ case.offsets[i]
            rows = slice(3 * i, 3 * i + 3)
            np.testing.assert_allclose(J_origin[rows], J[:3], rtol=0, atol=ATOL, err_msg=link)
            np.testing.assert_allclose(J_offset[rows], J[:3] - skew(r) @ J[3:], rtol=0, atol=ATOL, err_msg=link)


def test_material_velocity_equals_point_velocity(case: Case) -> None:
    """material_velocity(link, p_W) is point_velocity(link, p) for the world point p_W of link point p.

    p_W comes from pinocchio's placement of the link frame, so the link-to-world map is not ours.
    """
    model, robot = case.robot.model, case.robot
    data = model.createData()
    for q, v, _ in states(robot.nv, seed=5):
        pin.framesForwardKinematics(model, data, robot.to_pinocchio_q(q))
        frames = [data.oMf[robot.link_frame_id(link)] for link in robot.link_names]
        P = np.column_stack([M.act(o) for M, o in zip(frames, case.offsets)])
        material, point = (dense(x).ravel() for x in case.velocities(q, v, P))
        np.testing.assert_allclose(material, point, rtol=0, atol=ATOL)
