"""Free-flyer and spherical joints in cto.robot and cto.symbolic, against pinocchio at 1e-9.

Robots, each checked at ``N_STATES`` seeded random states (unit quaternions, rotation steps from
0 through the Taylor thresholds to beyond π rad):

- ``quadruped``: tests/data/quadruped.urdf (3D tree, four 3-joint legs, a continuous neck) with
  ``floating_base=True``;
- ``mixed_joints_floating``: tests/data/mixed_joints.urdf without its world link, on a free flyer
  (every one-DOF type, continuous joints after the base's seven coordinates);
- ``walker_floating``, ``brick_floating``: the shipped robots without their planar base chains,
  the torso or the brick on a free flyer;
- ``floating_mid_tree``: mixed_joints.urdf with ``j_px`` a URDF ``floating`` joint, a free flyer
  whose parent moves (fixed base);
- ``quadruped_spherical``: the quadruped with spherical hips (a pinocchio model built by hand:
  URDF has no spherical joint), ``spherical_root``: mixed_joints on a spherical root joint;
- ``solo12`` from the ``example-robot-data`` package, when it is installed.

pinocchio gets each state through ``Robot.to_pinocchio_q``.
"""

from __future__ import annotations

import importlib.metadata
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest

from cto.errors import RobotError
from cto.robot import Robot
from cto.symbolic import integrate, make_difference, make_integrate, make_inverse_dynamics
from cto.symbolic.com import com_position, com_velocity
from cto.symbolic.kinematics import Kinematics
from cto.symbolic.lie import se3_difference, se3_integrate, so3_difference, so3_integrate

TESTS = Path(__file__).resolve().parent
ROBOTS = TESTS.parent / "robots"
QUADRUPED = TESTS / "data" / "quadruped.urdf"
MIXED = TESTS / "data" / "mixed_joints.urdf"
N_STATES = 25
ATOL = 1e-9
GRAVITIES = {"default": np.array([0.0, 0.0, -9.81]), "tilted": np.array([1.3, -0.8, -9.5])}
# Rotation angles of the random steps (rad): exact zero, both sides of the Taylor thresholds of
# cto.symbolic.lie (θ² = 0.1, tan²(θ/2) = 1e-2 ⇔ θ ≈ 0.1997), and beyond π where pinocchio's
# SE(3) integrate flips the quaternion's sign.
ANGLES = [0.0, 1e-12, 1e-6, 1e-3, 0.1, 0.19967, 0.19974, 0.31622, 0.31624, 0.7, 1.5, 2.9, 3.3, 5.0, 6.5]


def _solo12() -> Path | None:
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        return None
    path = Path(dist.locate_file("cmeel.prefix/share/example-robot-data/robots/solo_description/robots/solo12.urdf"))
    return path if path.exists() else None


def _edited(source: Path, directory: Path, name: str, drop: tuple[str, ...] = (), floating: str = "") -> Path:
    """A copy of ``source`` without the links and joints named in ``drop``, and with joint
    ``floating`` made a URDF floating joint."""
    tree = ET.parse(source)
    root = tree.getroot()
    for element in [*root.findall("link"), *root.findall("joint")]:
        if element.get("name") in drop:
            root.remove(element)
    if floating:
        root.find(f"joint[@name='{floating}']").set("type", "floating")
    path = directory / f"{name}.urdf"
    tree.write(path)
    return path


def with_spherical(model: pin.Model, names: set[str]) -> pin.Model:
    """``model`` with the joints in ``names`` replaced by spherical joints (same frames, inertias)."""
    out = pin.Model()
    out.name = model.name
    for i in range(1, model.njoints):
        joint = pin.JointModelSpherical() if model.names[i] in names else model.joints[i]
        j = out.addJoint(model.parents[i], joint, model.jointPlacements[i], model.names[i])
        out.appendBodyToJoint(j, model.inertias[i], pin.SE3.Identity())
    for f in list(model.frames)[1:]:
        out.addFrame(pin.Frame(f.name, f.parentJoint, f.parentFrame, f.placement, f.type), False)
    return out


def _robots(d: Path) -> dict[str, Callable[[], Robot]]:
    mixed_free = _edited(MIXED, d, "mixed_joints_floating", drop=("world", "mount"))
    quadruped = Robot(QUADRUPED, floating_base=True)
    hips = {j.name for j in quadruped.joints if j.name.endswith("hip_abd")}
    robots = {
        "quadruped": lambda: quadruped,
        "mixed_joints_floating": lambda: Robot(mixed_free, floating_base=True),
        "walker_floating": lambda: Robot(
            _edited(
                ROBOTS / "walker.urdf",
                d,
                "walker_floating",
                drop=("world", "slider_x", "slider_z", "base_x", "base_z", "base_pitch"),
            ),
            floating_base=True,
        ),
        "brick_floating": lambda: Robot(
            _edited(ROBOTS / "brick.urdf", d, "brick_floating", drop=("world", "base_x", "base_z", "x", "z", "theta")),
            floating_base=True,
        ),
        "floating_mid_tree": lambda: Robot(_edited(MIXED, d, "floating_mid_tree", floating="j_px")),
        "quadruped_spherical": lambda: Robot(QUADRUPED, model=with_spherical(quadruped.model, hips)),
        "spherical_root": lambda: Robot(
            mixed_free, model=pin.buildModelFromUrdf(str(mixed_free), pin.JointModelSpherical())
        ),
    }
    solo12 = _solo12()
    if solo12 is not None:
        robots["solo12"] = lambda: Robot(solo12, floating_base=True)
    return robots


ROBOT_NAMES = [
    "quadruped",
    "mixed_joints_floating",
    "walker_floating",
    "brick_floating",
    "floating_mid_tree",
    "quadruped_spherical",
    "spherical_root",
    pytest.param("solo12", marks=pytest.mark.skipif(_solo12() is None, reason="example-robot-data not installed")),
]


@dataclass(frozen=True)
class Case:
    """A robot and its CasADi Functions, built once per module.

    ``rnea[g]``: (q, v, a) -> tau; ``mass_columns``: rnea mapped over nv columns of a;
    ``poses``: q -> (R (3, 3 n), p (3, n)) of every joint frame then every link;
    ``twists``: (q, v) -> (v, ω) of every joint frame, (6, n_joints), local; ``points``:
    (q, v) -> velocity of each link point ``offsets[l]`` (3 n_links,) and its Jacobian in v;
    ``com``: (q, v) -> (p_com, v_com); ``integrate``, ``difference``: make_integrate / make_difference.
    """

    robot: Robot
    rnea: dict[str, ca.Function]
    mass_columns: ca.Function
    poses: ca.Function
    twists: ca.Function
    points: ca.Function
    com: ca.Function
    integrate: ca.Function
    difference: ca.Function
    offsets: np.ndarray


@pytest.fixture(scope="module")
def robots(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Callable[[], Robot]]:
    return _robots(tmp_path_factory.mktemp("urdf"))


@pytest.fixture(scope="module", params=ROBOT_NAMES)
def case(request: pytest.FixtureRequest, robots: dict[str, Callable[[], Robot]]) -> Case:
    robot = robots[request.param]()
    links = robot.link_names
    offsets = np.random.default_rng(7).uniform(-0.3, 0.3, (len(links), 3))
    q, v = ca.SX.sym("q", robot.nq), ca.SX.sym("v", robot.nv)
    kin = Kinematics(robot, q, v)
    poses = [*kin.world, *(kin.link_pose(link) for link in links)]
    points = ca.vertcat(*(kin.point_velocity(link, o) for link, o in zip(links, offsets)))
    rnea = {g: make_inverse_dynamics(robot, gravity) for g, gravity in GRAVITIES.items()}
    return Case(
        robot=robot,
        rnea=rnea,
        mass_columns=rnea["default"].map(robot.nv),
        poses=ca.Function("poses", [q], [ca.horzcat(*(R for R, _ in poses)), ca.horzcat(*(p for _, p in poses))]),
        twists=ca.Function("twists", [q, v], [ca.horzcat(*(ca.vertcat(*t) for t in kin.twist))]),
        points=ca.Function("points", [q, v], [points, ca.jacobian(points, v)]),
        com=ca.Function("com", [q, v], [com_position(kin), com_velocity(kin)]),
        integrate=make_integrate(robot),
        difference=make_difference(robot),
        offsets=offsets,
    )


def unit(x: np.ndarray) -> np.ndarray:
    return x / np.linalg.norm(x)


def random_q(robot: Robot, rng: np.random.Generator) -> np.ndarray:
    """A configuration (nq,): one-DOF coordinates in [−π, π], positions in [−1, 1] m, uniform unit quaternions."""
    q = np.empty(robot.nq)
    for j in robot.joints:
        if j.one_dof:
            q[j.q_slice] = rng.uniform(-np.pi, np.pi)
        else:
            q[j.idx_q + j.nq - 4 : j.idx_q + j.nq] = unit(rng.normal(size=4))
            q[j.idx_q : j.idx_q + j.nq - 4] = rng.uniform(-1.0, 1.0, j.nq - 4)
    return q


def random_step(robot: Robot, rng: np.random.Generator, k: int) -> np.ndarray:
    """A velocity-space step (nv,) whose multi-DOF joints rotate by ``ANGLES[k % len(ANGLES)]``."""
    dv = rng.normal(size=robot.nv)
    for j in robot.joints:
        if not j.one_dof:
            dv[j.idx_v + j.nv - 3 : j.idx_v + j.nv] = ANGLES[k % len(ANGLES)] * unit(rng.normal(size=3))
    return dv


def states(robot: Robot, seed: int) -> Iterator[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """``N_STATES`` seeded random (q (nq,), v (nv,), a (nv,))."""
    rng = np.random.default_rng(seed)
    for _ in range(N_STATES):
        yield random_q(robot, rng), rng.normal(size=robot.nv), rng.normal(size=robot.nv)


def dense(x: ca.DM) -> np.ndarray:
    return np.array(ca.DM(x).full())


def skew(a: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def quaternion_slices(robot: Robot) -> list[slice]:
    return [slice(j.idx_q + j.nq - 4, j.idx_q + j.nq) for j in robot.joints if not j.one_dof]


def test_coordinates_follow_pinocchio(case: Case) -> None:
    """Joint slices are pinocchio's (cto's q less one row per continuous joint), names are unique,
    neutral is pinocchio's, and to/from_pinocchio_q invert each other."""
    robot, model = case.robot, case.robot.model
    assert robot.nv == model.nv
    assert robot.nq == model.nq - sum(j.continuous for j in robot.joints)
    assert [j.idx_v for j in robot.joints] == list(model.idx_vs[1:])
    assert [j.nv for j in robot.joints] == list(model.nvs[1:])
    assert len(set(robot.coordinate_names)) == robot.nq and len(set(robot.velocity_names)) == robot.nv
    np.testing.assert_array_equal(robot.to_pinocchio_q(robot.neutral()), pin.neutral(model))
    rng = np.random.default_rng(11)
    for _ in range(N_STATES):
        q_pin = pin.randomConfiguration(model, -np.ones(model.nq), np.ones(model.nq))
        np.testing.assert_allclose(robot.to_pinocchio_q(robot.from_pinocchio_q(q_pin)), q_pin, rtol=0, atol=1e-15)
        q = random_q(robot, rng)
        q[[j.idx_q for j in robot.joints if j.continuous]] = 0.3  # inside (−π, π]
        np.testing.assert_allclose(robot.from_pinocchio_q(robot.to_pinocchio_q(q)), q, rtol=0, atol=1e-15)


def test_free_flyer_names_and_slices() -> None:
    """floating_base=True puts pinocchio's free flyer ``root_joint`` first: nq = 7 + n, nv = 6 + n."""
    robot = Robot(QUADRUPED, floating_base=True)
    base = robot.joints[0]
    assert (base.name, base.kind, base.idx_q, base.nq, base.idx_v, base.nv) == ("root_joint", "free_flyer", 0, 7, 0, 6)
    assert robot.coordinate_names[:8] == [f"root_joint.{s}" for s in ("x", "y", "z", "qx", "qy", "qz", "qw")] + [
        "fl_hip_abd"
    ]
    assert robot.velocity_names[:7] == [f"root_joint.{s}" for s in ("vx", "vy", "vz", "wx", "wy", "wz")] + [
        "fl_hip_abd"
    ]
    assert (robot.nq, robot.nv) == (7 + 13, 6 + 13)
    neck = robot.joints[robot.joint_index["neck"]]
    assert neck.continuous and (neck.idx_q, neck.idx_v) == (19, 18)
    q = robot.neutral()
    q[neck.idx_q] = 0.4
    np.testing.assert_array_equal(robot.to_pinocchio_q(q)[19:21], [np.cos(0.4), np.sin(0.4)])


@pytest.mark.parametrize("gravity", GRAVITIES)
def test_rnea_matches_pinocchio(case: Case, gravity: str) -> None:
    model = case.robot.model.copy()
    model.gravity = pin.Motion(GRAVITIES[gravity], np.zeros(3))
    data = model.createData()
    for q, v, a in states(case.robot, seed=1):
        expected = pin.rnea(model, data, case.robot.to_pinocchio_q(q), v, a)
        np.testing.assert_allclose(dense(case.rnea[gravity](q, v, a)).ravel(), expected, rtol=0, atol=ATOL)


def test_mass_matrix_matches_crba(case: Case) -> None:
    """Columns RNEA(q, 0, e_i) − RNEA(q, 0, 0) form pinocchio's joint-space inertia matrix."""
    robot, n = case.robot, case.robot.nv
    data = robot.model.createData()
    for q, _, _ in states(robot, seed=2):
        M = dense(case.mass_columns(np.tile(q[:, None], n), np.zeros((n, n)), np.eye(n)))
        M -= dense(case.rnea["default"](q, np.zeros(n), np.zeros(n)))
        upper = pin.crba(robot.model, data, robot.to_pinocchio_q(q))
        np.testing.assert_allclose(M, np.triu(upper) + np.triu(upper, 1).T, rtol=0, atol=ATOL)


def test_placements_match_pinocchio(case: Case) -> None:
    """Kinematics.world of every joint is pinocchio's oMi, link_pose of every link its oMf."""
    robot, model = case.robot, case.robot.model
    data = model.createData()
    for q, _, _ in states(robot, seed=3):
        pin.framesForwardKinematics(model, data, robot.to_pinocchio_q(q))
        expected = [*data.oMi[1:], *(data.oMf[robot.link_frame_id(link)] for link in robot.link_names)]
        R_all, p_all = (dense(x) for x in case.poses(q))
        for i, M in enumerate(expected):
            np.testing.assert_allclose(R_all[:, 3 * i : 3 * i + 3], M.rotation, rtol=0, atol=ATOL)
            np.testing.assert_allclose(p_all[:, i], M.translation, rtol=0, atol=ATOL)


def test_velocities_match_pinocchio(case: Case) -> None:
    """Body twists are pinocchio's data.v (LOCAL); the velocity of a link point p is the
    LOCAL_WORLD_ALIGNED frame velocity shifted to it, and its Jacobian in v is the frame
    Jacobian J_lin − skew(p − p_frame) J_ang."""
    robot, model = case.robot, case.robot.model
    data = model.createData()
    for q, v, _ in states(robot, seed=4):
        q_pin = robot.to_pinocchio_q(q)
        pin.forwardKinematics(model, data, q_pin, v)
        pin.computeJointJacobians(model, data, q_pin)
        pin.updateFramePlacements(model, data)
        twists = dense(case.twists(q, v))
        for i in range(len(robot.joints)):
            np.testing.assert_allclose(twists[:, i], data.v[i + 1].vector, rtol=0, atol=ATOL)
        points, J_points = (dense(x) for x in case.points(q, v))
        for i, link in enumerate(robot.link_names):
            fid = robot.link_frame_id(link)
            r = data.oMf[fid].rotation @ case.offsets[i]
            frame_v = pin.getFrameVelocity(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
            J = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
            rows = slice(3 * i, 3 * i + 3)
            np.testing.assert_allclose(points[rows, 0], frame_v.linear + np.cross(frame_v.angular, r), atol=ATOL)
            np.testing.assert_allclose(J_points[rows], J[:3] - skew(r) @ J[3:], rtol=0, atol=ATOL)


def test_centre_of_mass_matches_pinocchio(case: Case) -> None:
    robot, model = case.robot, case.robot.model
    data = model.createData()
    for q, v, _ in states(robot, seed=5):
        pin.centerOfMass(model, data, robot.to_pinocchio_q(q), v)
        p_com, v_com = (dense(x).ravel() for x in case.com(q, v))
        np.testing.assert_allclose(p_com, data.com[0], rtol=0, atol=ATOL)
        np.testing.assert_allclose(v_com, data.vcom[0], rtol=0, atol=ATOL)


def test_integrate_matches_pinocchio(case: Case) -> None:
    """make_integrate is pinocchio.integrate (through to_pinocchio_q) and Robot.integrate, for
    rotation steps from 0 to beyond π, where pinocchio's SE(3) keeps q'·q ≥ 0 and SO(3) does not."""
    robot, model = case.robot, case.robot.model
    rng = np.random.default_rng(6)
    for k in range(2 * len(ANGLES)):
        q, dv = random_q(robot, rng), random_step(robot, rng, k)
        ours = dense(case.integrate(q, dv)).ravel()
        expected = pin.integrate(model, robot.to_pinocchio_q(q), dv)
        np.testing.assert_allclose(robot.to_pinocchio_q(ours), expected, rtol=0, atol=ATOL)
        np.testing.assert_allclose(ours, robot.integrate(q, dv), rtol=0, atol=ATOL)


def test_difference_matches_pinocchio(case: Case) -> None:
    """make_difference is pinocchio.difference on every multi-DOF joint and Robot.difference
    everywhere (a continuous angle unwrapped), for q1 far from q0 and for q1 = q0 ⊕ a small step."""
    robot, model = case.robot, case.robot.model
    rng = np.random.default_rng(7)
    multi = [j.v_slice for j in robot.joints if not j.one_dof]
    for k in range(2 * len(ANGLES)):
        q0 = random_q(robot, rng)
        q1 = random_q(robot, rng) if k % 2 else robot.integrate(q0, random_step(robot, rng, k // 2))
        ours = dense(case.difference(q0, q1)).ravel()
        expected = pin.difference(model, robot.to_pinocchio_q(q0), robot.to_pinocchio_q(q1))
        for rows in multi:
            np.testing.assert_allclose(ours[rows], expected[rows], rtol=0, atol=ATOL)
        np.testing.assert_allclose(ours, robot.difference(q0, q1), rtol=0, atol=ATOL)
    q = random_q(robot, rng)
    np.testing.assert_array_equal(dense(case.difference(q, q)).ravel(), np.zeros(robot.nv))


def test_integrate_of_difference_is_the_target(case: Case) -> None:
    """q0 ⊕ (q1 ⊖ q0) = q1, with q1's quaternions taken in q0's hemisphere (q1 and −q1 are the
    same pose; pinocchio and cto return the representative with q·q0 ≥ 0)."""
    robot = case.robot
    rng = np.random.default_rng(8)
    for _ in range(N_STATES):
        q0, q1 = random_q(robot, rng), random_q(robot, rng)
        back = dense(case.integrate(q0, case.difference(q0, q1))).ravel()
        for rows in quaternion_slices(robot):
            q1[rows] *= np.sign(q1[rows] @ q0[rows])
        np.testing.assert_allclose(back, q1, rtol=0, atol=ATOL)


def test_difference_ignores_quaternion_sign_and_norm(case: Case) -> None:
    """q and −q, or a scaled q, are the same rotation: difference does not see the change."""
    robot = case.robot
    rng = np.random.default_rng(9)
    for _ in range(N_STATES):
        q0, q1 = random_q(robot, rng), random_q(robot, rng)
        expected = dense(case.difference(q0, q1)).ravel()
        p0, p1 = q0.copy(), q1.copy()
        for rows in quaternion_slices(robot):
            p0[rows] *= rng.uniform(0.5, 2.0)
            p1[rows] *= -rng.uniform(0.5, 2.0)
        np.testing.assert_allclose(dense(case.difference(p0, p1)).ravel(), expected, rtol=0, atol=ATOL)


def test_non_unit_quaternions_follow_pinocchio(case: Case) -> None:
    """Off the unit sphere (|q|² = 1 ± 1e-3, as between Ipopt iterations) integrate and the
    placements still use pinocchio's formulas (R(q) = I + 2 q_w [q_v]× + 2 [q_v]×², q ⊗ exp(ω)
    with first-order normalisation), and integrate pulls the norm back: |q'|² − 1 = O(δ²)."""
    robot, model = case.robot, case.robot.model
    data = model.createData()
    rng = np.random.default_rng(13)
    for k in range(N_STATES):
        q, dv = random_q(robot, rng), random_step(robot, rng, k)
        for rows in quaternion_slices(robot):
            q[rows] *= np.sqrt(1 + rng.choice([-1e-3, 1e-3]))
        ours = dense(case.integrate(q, dv)).ravel()
        np.testing.assert_allclose(
            robot.to_pinocchio_q(ours), pin.integrate(model, robot.to_pinocchio_q(q), dv), rtol=0, atol=ATOL
        )
        for rows in quaternion_slices(robot):
            assert abs(ours[rows] @ ours[rows] - 1) < 1e-5
        pin.forwardKinematics(model, data, robot.to_pinocchio_q(q))
        R_all, p_all = (dense(x) for x in case.poses(q))
        for i in range(len(robot.joints)):
            np.testing.assert_allclose(R_all[:, 3 * i : 3 * i + 3], data.oMi[i + 1].rotation, rtol=0, atol=ATOL)
            np.testing.assert_allclose(p_all[:, i], data.oMi[i + 1].translation, rtol=0, atol=ATOL)


# The Lie-group maps alone, with their derivatives: (name, pinocchio joint, cto map, nq, nv).
GROUPS = {
    "SE3": (pin.JointModelFreeFlyer(), se3_integrate, se3_difference, 7, 6),
    "SO3": (pin.JointModelSpherical(), so3_integrate, so3_difference, 4, 3),
}


def one_joint_model(joint: pin.JointModel) -> pin.Model:
    model = pin.Model()
    model.addJoint(0, joint, pin.SE3.Identity(), "joint")
    return model


# pinocchio's own dIntegrate / dDifference of SE(3) lose up to 4e-5 for rotation steps between
# its Taylor switch θ = eps^(1/4) ≈ 1.2e-4 and about 1e-2 (cancellation in its closed forms;
# finite differences of its values agree with ours there): compared against finite differences
# only in that band.
PIN_INACCURATE = (1e-4, 2e-2)


def central_differences(f: ca.Function, a: np.ndarray, b: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """Central-difference Jacobian of f(a, b) in (a, b), (rows of f, len(a) + len(b))."""
    x, n = np.concatenate([a, b]), len(a)
    return np.column_stack(
        [
            (dense(f((x + h * e)[:n], (x + h * e)[n:])) - dense(f((x - h * e)[:n], (x - h * e)[n:]))).ravel() / (2 * h)
            for e in np.eye(len(x))
        ]
    )


@pytest.mark.parametrize("group", GROUPS)
def test_lie_derivatives_match_pinocchio(group: str) -> None:
    """d integrate / d dv (nq, nv) is pinocchio's tangentMap (coefficient-wise Jacobian) at the
    result times dIntegrate/dv, and d difference / d q_i (nv, nq) times tangentMap at q_i is
    dDifference; both also match central finite differences of cto's maps, zero rotation included."""
    joint, plus, minus, nq, nv = GROUPS[group]
    model = one_joint_model(joint)
    q, dv, q1 = ca.SX.sym("q", nq), ca.SX.sym("dv", nv), ca.SX.sym("q1", nq)
    plus_f, minus_f = ca.Function("plus", [q, dv], [plus(q, dv)]), ca.Function("minus", [q, q1], [minus(q, q1)])
    J_plus = ca.Function("J", [q, dv], [ca.jacobian(plus(q, dv), dv)])
    J_minus = ca.Function("J", [q, q1], [ca.jacobian(minus(q, q1), q), ca.jacobian(minus(q, q1), q1)])
    rng = np.random.default_rng(10)
    for k in range(2 * len(ANGLES)):
        angle = ANGLES[k % len(ANGLES)]
        q0 = pin.randomConfiguration(model, -np.ones(nq), np.ones(nq))
        step = np.concatenate([rng.normal(size=nv - 3), angle * unit(rng.normal(size=3))])
        q_next = pin.integrate(model, q0, step)
        by_dv = dense(J_plus(q0, step))
        by_q0, by_q1 = (dense(x) for x in J_minus(q0, q_next))
        np.testing.assert_allclose(by_dv, central_differences(plus_f, q0, step)[:, nq:], rtol=0, atol=1e-8)
        fd = central_differences(minus_f, q0, q_next)
        np.testing.assert_allclose(np.hstack([by_q0, by_q1]), fd, rtol=0, atol=1e-8)
        if PIN_INACCURATE[0] < angle < PIN_INACCURATE[1]:
            continue
        expected = pin.tangentMap(model, q_next) @ pin.dIntegrate(model, q0, step, pin.ARG1)
        np.testing.assert_allclose(by_dv, expected, rtol=0, atol=ATOL)
        for d, qi, arg in ((by_q0, q0, pin.ARG0), (by_q1, q_next, pin.ARG1)):
            expected = pin.dDifference(model, q0, q_next, arg)
            np.testing.assert_allclose(d @ pin.tangentMap(model, qi), expected, rtol=0, atol=ATOL)


@pytest.mark.parametrize("group", GROUPS)
def test_lie_derivatives_finite_at_zero_rotation(group: str) -> None:
    """At dv = 0 and at q1 = q0 exactly, the Jacobians and Hessians of integrate and difference
    are finite (a NaN would stop Ipopt), and the Jacobians match central finite differences."""
    _, plus, minus, nq, nv = GROUPS[group]
    q, dv, q1 = ca.SX.sym("q", nq), ca.SX.sym("dv", nv), ca.SX.sym("q1", nq)
    rng = np.random.default_rng(12)
    w_plus, w_minus = rng.normal(size=nq), rng.normal(size=nv)
    plus_f = ca.Function("plus", [q, dv], [plus(q, dv)])
    minus_f = ca.Function("minus", [q, q1], [minus(q, q1)])
    x_plus, x_minus = ca.vertcat(q, dv), ca.vertcat(q, q1)
    derivatives = ca.Function(
        "d",
        [q, dv, q1],
        [
            ca.jacobian(plus(q, dv), x_plus),
            ca.hessian(ca.dot(w_plus, plus(q, dv)), x_plus)[0],
            ca.jacobian(minus(q, q1), x_minus),
            ca.hessian(ca.dot(w_minus, minus(q, q1)), x_minus)[0],
        ],
    )
    q0 = np.concatenate([rng.uniform(-1, 1, nq - 4), unit(rng.normal(size=4))])
    zero = np.concatenate([rng.normal(size=nv - 3), np.zeros(3)])
    Jp, Hp, Jm, Hm = (dense(x) for x in derivatives(q0, zero, q0))
    assert all(np.isfinite(x).all() for x in (Jp, Hp, Jm, Hm))
    np.testing.assert_allclose(Jp, central_differences(plus_f, q0, zero), rtol=0, atol=1e-8)
    np.testing.assert_allclose(Jm, central_differences(minus_f, q0, q0), rtol=0, atol=1e-8)


def test_actuation_and_chain_mask_index_velocities() -> None:
    """A one-DOF actuator's column is on its velocity row (after the base's six); the free flyer
    is refused as an actuator; a link's chain covers the base's six velocities."""
    robot = Robot(QUADRUPED, floating_base=True)
    B = robot.actuation_matrix(["fl_knee", "neck"])
    assert B.shape == (robot.nv, 2)
    assert B[robot.velocity_index["fl_knee"], 0] == 1.0 and B[robot.velocity_index["neck"], 1] == 1.0
    assert B.sum() == 2.0
    with pytest.raises(RobotError, match="'root_joint' is a free_flyer"):
        robot.actuation_matrix(["root_joint"])
    mask = robot.chain_mask(["fr_foot"])
    expected = np.zeros(robot.nv)
    expected[:6] = 1.0
    expected[[robot.velocity_index[f"fr_{n}"] for n in ("hip_abd", "hip_flex", "knee")]] = 1.0
    np.testing.assert_array_equal(mask, expected)


def test_world_link_cannot_float() -> None:
    """A URDF whose root is the fixed 'world' link refuses a floating base (the world would move)."""
    with pytest.raises(RobotError, match="link 'world' moves with joint 'root_joint'"):
        Robot(ROBOTS / "walker.urdf", floating_base=True)


def test_integrate_without_robot_needs_equal_sizes() -> None:
    """cto.symbolic.integrate(q, dv) without a robot is q + dv, refused when nq != nv."""
    q, dv = ca.SX.sym("q", 7), ca.SX.sym("dv", 6)
    with pytest.raises(ValueError, match="needs robot="):
        integrate(q, dv)
    np.testing.assert_array_equal(dense(integrate(ca.DM([1.0, 2.0]), ca.DM([0.5, -1.0]))).ravel(), [1.5, 1.0])
