"""Contact geometries (cto.contacts) against brute force, closed forms and pinocchio.

The CasADi contact frames are built over a real Kinematics (the brick of ``robots/`` for a
static surface, ``tests/data/pin_ellipse.urdf`` for a surface carried by a moving link) and
evaluated numerically. Signed distances are checked against each geometry's numpy reference,
the reference against independent brute force, and relative velocities against pinocchio.
"""

from __future__ import annotations

import math
from pathlib import Path

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest

from cto.contacts import GEOMETRIES, SurfaceParams
from cto.contacts.boxes import Box, BoxesParams, box_distance
from cto.contacts.ellipse import EllipseParams
from cto.contacts.plane import PlaneParams
from cto.robot import Robot
from cto.spec.model import ContactSpec
from cto.symbolic.kinematics import Kinematics

TESTS = Path(__file__).resolve().parent
BRICK = TESTS.parent / "robots" / "brick.urdf"
PIN_ELLIPSE = TESTS / "data" / "pin_ellipse.urdf"
ATOL = 1e-9
SEMI_AXES = [(0.1, 0.06), (0.05, 0.12)]
ELLIPSE_CENTER = (0.03, -0.2, -0.02)  # y: the tip's offset from the ellipse's plane, which φ ignores
RADIUS = 0.01
WORLD = (np.eye(3), np.zeros(3))  # pose of a static surface's frame


def contact(link: str, point: tuple[float, float, float] = (0.0, 0.0, 0.0), radius: float = 0.0) -> ContactSpec:
    return ContactSpec(name="c", link=link, point=point, radius=radius, surface="s", friction=0.5)


def frame_function(robot: Robot, kind: str, spec: ContactSpec, params: SurfaceParams) -> ca.Function:
    """(q, v) -> (phi, normal, rel_velocity, dphi/dq) of the geometry registered as ``kind``."""
    q, v = ca.SX.sym("q", robot.nv), ca.SX.sym("v", robot.nv)
    f = GEOMETRIES.get(kind).frame(Kinematics(robot, q, v), spec, params)
    return ca.Function("frame", [q, v], [f.phi, f.normal, f.rel_velocity, ca.gradient(f.phi, q)])


def evaluate(function: ca.Function, q: np.ndarray, v: np.ndarray) -> list[np.ndarray]:
    """``function`` at the states in the rows of q and v, each output as (n_states, size)."""
    return [np.array(out.full()).T for out in function.map(len(q))(q.T, v.T)]


def pinocchio_velocity(robot: Robot, data: pin.Data, link: str | None, p_W: np.ndarray) -> np.ndarray:
    """World velocity of the material point of ``link`` at ``p_W``, after pin.forwardKinematics."""
    if link is None:
        return np.zeros(3)
    fid = robot.link_frame_id(link)
    twist = pin.getFrameVelocity(robot.model, data, fid, pin.LOCAL_WORLD_ALIGNED)
    return twist.linear + np.cross(twist.angular, p_W - data.oMf[fid].translation)


def surface_pose(robot: Robot, data: pin.Data, link: str | None) -> tuple[np.ndarray, np.ndarray]:
    """World pose (R, p) of the frame a surface is given in, after pin.updateFramePlacements."""
    if link is None:
        return WORLD
    M = data.oMf[robot.link_frame_id(link)]
    return M.rotation, M.translation


def brick_states(tips: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Brick configurations (x, z, θ) putting the brick origin at world points (x, 0, z)."""
    return np.column_stack([tips[:, 0], tips[:, 2], rng.uniform(-np.pi, np.pi, len(tips))])


def ellipse_samples(a: float, b: float, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points (N, 2) in the ellipse's (x, z) at known signed distance d (N,), with the normal (N, 2).

    Each point is a boundary point moved by d along the outward normal: 200 outside (d up to
    0.3 m), 100 inside and 10 on the ellipse. Outside, the boundary point is the nearest (the
    ellipse is convex); inside it stays the nearest while |d| is below the smallest radius of
    curvature min(a²/b, b²/a), so depth is capped at 0.8 of it (and at 5 cm).
    """
    depth = min(0.05, 0.8 * min(a * a / b, b * b / a))
    d = np.concatenate([rng.uniform(0.0, 0.3, 200), rng.uniform(-depth, 0.0, 100), np.zeros(10)])
    s = rng.uniform(-np.pi, np.pi, len(d))
    n = np.column_stack([b * np.cos(s), a * np.sin(s)])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    return np.column_stack([a * np.cos(s), b * np.sin(s)]) + d[:, None] * n, d, n


def polygon_distance(a: float, b: float, p: np.ndarray, sides: int = 20000) -> float:
    """Signed distance of p (2,) to a dense polygon inscribed in the ellipse (error ≤ its sagitta, ~1e-8 m)."""
    s = np.linspace(-np.pi, np.pi, sides + 1)
    v = np.column_stack([a * np.cos(s), b * np.sin(s)])
    e = np.diff(v, axis=0)
    t = np.clip(np.einsum("ij,ij->i", p - v[:-1], e) / np.einsum("ij,ij->i", e, e), 0.0, 1.0)
    d = float(np.min(np.linalg.norm(v[:-1] + t[:, None] * e - p, axis=1)))
    return -d if (p[0] / a) ** 2 + (p[1] / b) ** 2 < 1.0 else d


def static_ellipse(semi_axes: tuple[float, float]) -> tuple[Robot, EllipseParams, ca.Function]:
    """The brick's origin (radius RADIUS) against an ellipse fixed in the world's x–z plane."""
    robot = Robot(BRICK)
    params = EllipseParams(name="s", center=ELLIPSE_CENTER, semi_axes=semi_axes)
    return robot, params, frame_function(robot, "ellipse", contact("brick", radius=RADIUS), params)


def signed_distance(params: EllipseParams, p_W: np.ndarray) -> float:
    """φ of the numpy reference for a static ellipse."""
    return GEOMETRIES.get("ellipse").distance(params, p_W, WORLD)[0]


def world_points(local: np.ndarray) -> np.ndarray:
    """World points (N, 3) at ellipse coordinates (x, z) (N, 2) of the static ellipse, y = 0."""
    c = np.asarray(ELLIPSE_CENTER)
    return np.column_stack([local[:, 0] + c[0], np.zeros(len(local)), local[:, 1] + c[2]])


@pytest.mark.parametrize("semi_axes", SEMI_AXES)
def test_ellipse_phi_matches_brute_force(semi_axes: tuple[float, float]) -> None:
    """CasADi φ (unrolled Newton) is the exact signed distance and agrees with ellipse_distance.

    Checked outside (up to 0.3 m), on the ellipse and inside down to 0.8 of the smallest
    radius of curvature (for (0.05, 0.12) that is 1.7 cm, short of 5 cm): the range where the
    module docstring promises machine precision ("outside or near"). Deeper points are covered
    by test_ellipse_phi_is_conservative_deep_inside. The normal is the exact outward normal.
    """
    a, b = semi_axes
    rng = np.random.default_rng(11)
    _, params, frame = static_ellipse(semi_axes)
    local, d, n = ellipse_samples(a, b, rng)
    tips = world_points(local)
    q = brick_states(tips, rng)
    phi, normal, _, _ = evaluate(frame, q, np.zeros_like(q))
    reference = np.array([signed_distance(params, p) for p in tips])
    np.testing.assert_allclose(phi[:, 0], d - RADIUS, rtol=0, atol=ATOL)
    np.testing.assert_allclose(phi[:, 0], reference - RADIUS, rtol=0, atol=ATOL)
    np.testing.assert_allclose(normal, np.column_stack([n[:, 0], np.zeros(len(n)), n[:, 1]]), rtol=0, atol=ATOL)


@pytest.mark.parametrize("semi_axes", SEMI_AXES)
def test_ellipse_reference_matches_dense_polygon(semi_axes: tuple[float, float]) -> None:
    """The numpy reference ellipse_distance agrees with a 20000-sided inscribed polygon at 1e-6.

    Points are uniform over a box around the ellipse, so they include points deep inside, past
    the ellipse's medial axis, where the reference still has to find the global minimum.
    """
    a, b = semi_axes
    rng = np.random.default_rng(12)
    params = EllipseParams(name="s", center=(0.0, 0.0, 0.0), semi_axes=semi_axes)
    for x, z in rng.uniform(-1.5, 1.5, (150, 2)) * np.array([a, b]):
        reference, _, closest = GEOMETRIES.get("ellipse").distance(params, np.array([x, 0.3, z]), WORLD)
        assert reference == pytest.approx(polygon_distance(a, b, np.array([x, z])), abs=1e-6)
        assert (closest[0] / a) ** 2 + (closest[2] / b) ** 2 == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("semi_axes", SEMI_AXES)
def test_ellipse_phi_is_conservative_deep_inside(semi_axes: tuple[float, float]) -> None:
    """Anywhere inside, φ is negative and never shallower than the true depth.

    Deeper than about 0.9 of the smallest radius of curvature the Newton steps may stop at a
    wrong parameter, so φ is not the distance there; but φ = n(s)·(p − e(s)) is minus the
    distance to the tangent at e(s), which for a convex curve is at least the distance to the
    curve, whatever s is.
    """
    a, b = semi_axes
    rng = np.random.default_rng(13)
    robot, params, frame = static_ellipse(semi_axes)
    local = rng.uniform(-1.0, 1.0, (600, 2)) * np.array([a, b])
    local = local[(local[:, 0] / a) ** 2 + (local[:, 1] / b) ** 2 < 1.0]
    tips = world_points(local)
    phi = evaluate(frame, brick_states(tips, rng), np.zeros((len(tips), robot.nv)))[0][:, 0] + RADIUS
    reference = np.array([signed_distance(params, p) for p in tips])
    assert np.all(phi < 0.0)
    assert np.all(phi <= reference + 1e-12)


@pytest.mark.parametrize("semi_axes", SEMI_AXES)
def test_ellipse_gradient_matches_finite_differences(semi_axes: tuple[float, float]) -> None:
    """dφ/d(point), what Ipopt differentiates through the Newton steps, is the distance's gradient.

    The brick's (x, z) move its origin, the contact point, along world x and z. Compared with
    central differences (h = 1e-6, error ~1e-8 near the evolute) of the brute-force distance,
    and with the normal, which is the exact gradient of a distance function.
    """
    a, b = semi_axes
    rng = np.random.default_rng(14)
    robot, params, frame = static_ellipse(semi_axes)
    local, _, _ = ellipse_samples(a, b, rng)
    tips = world_points(local[::5])
    _, normal, _, grad = evaluate(frame, brick_states(tips, rng), np.zeros((len(tips), robot.nv)))
    h = 1e-6
    steps = h * np.eye(3)[[0, 2]]
    for p, g in zip(tips, grad):
        fd = [(signed_distance(params, p + e) - signed_distance(params, p - e)) / (2 * h) for e in steps]
        np.testing.assert_allclose(g[:2], fd, rtol=0, atol=1e-7)
    np.testing.assert_allclose(grad[:, :2], normal[:, [0, 2]], rtol=0, atol=ATOL)


@pytest.mark.parametrize("seed", range(5))
def test_plane_frame_matches_reference(seed: int) -> None:
    """Plane φ, normal and relative velocity on the brick, for a random tilted plane off the origin.

    φ equals the numpy reference and n̂·(p − point) − radius; the normal is unit; the relative
    velocity (static plane) is pinocchio's velocity of the brick's material point at p − radius n̂.
    """
    rng = np.random.default_rng(seed)
    robot = Robot(BRICK)
    data = robot.model.createData()
    params = PlaneParams(name="s", point=tuple(rng.uniform(-1.0, 1.0, 3)), normal=tuple(rng.normal(size=3)))
    spec = contact("brick", point=tuple(rng.uniform(-0.1, 0.1, 3)), radius=rng.uniform(0.0, 0.05))
    q = rng.uniform(-np.pi, np.pi, (20, robot.nv))
    v = rng.normal(size=(20, robot.nv))
    n_hat = np.asarray(params.normal) / np.linalg.norm(params.normal)
    for (phi, normal, rel, _), qi, vi in zip(zip(*evaluate(frame_function(robot, "plane", spec, params), q, v)), q, v):
        pin.forwardKinematics(robot.model, data, robot.to_pinocchio_q(qi), vi)
        pin.updateFramePlacements(robot.model, data)
        tip = data.oMf[robot.link_frame_id("brick")].act(np.asarray(spec.point))
        reference, reference_normal, _ = GEOMETRIES.get("plane").distance(params, tip, WORLD)
        assert phi[0] == pytest.approx(reference - spec.radius, abs=ATOL)
        assert phi[0] == pytest.approx(n_hat @ (tip - np.asarray(params.point)) - spec.radius, abs=ATOL)
        np.testing.assert_allclose(normal, reference_normal, rtol=0, atol=ATOL)
        assert np.linalg.norm(normal) == pytest.approx(1.0, abs=1e-12)
        touch = tip - spec.radius * normal
        np.testing.assert_allclose(rel, pinocchio_velocity(robot, data, "brick", touch), rtol=0, atol=ATOL)


SURFACES = {
    "ellipse_on_disk": (
        "ellipse",
        EllipseParams(name="s", link="disk", center=(0.02, 0.01, -0.01), semi_axes=(0.05, 0.12)),
    ),
    "plane_on_disk": ("plane", PlaneParams(name="s", link="disk", point=(0.03, 0.01, -0.02), normal=(0.2, 0.1, 1.0))),
    "static_ellipse": ("ellipse", EllipseParams(name="s", center=(0.1, 0.0, 0.05), semi_axes=(0.1, 0.06))),
    "static_plane": ("plane", PlaneParams(name="s", point=(0.0, 0.1, -0.3), normal=(0.1, -0.3, 1.0))),
    "boxes_on_disk": ("boxes", BoxesParams(name="s", link="disk", boxes=(Box(min=(0.02, -0.05, -0.03), max=(0.1, 0.05, 0.04)),))),
    "static_boxes": ("boxes", BoxesParams(name="s", boxes=(Box(min=(-0.3, -0.2, -0.5), max=(0.3, 0.2, -0.2)),))),
}


@pytest.mark.parametrize("surface", SURFACES)
def test_relative_velocity_matches_pinocchio(surface: str) -> None:
    """rel_velocity is v_A − v_B of the two material points in contact, from pinocchio.

    A is the forearm's point at touch = tip − r n, B the surface link's point at the foot
    tip − (φ + r) n on the surface (they coincide when φ = 0). The check holds at any
    configuration, so random states suffice. φ and n also match the numpy reference with the
    surface pose taken from pinocchio.
    """
    kind, params = SURFACES[surface]
    rng = np.random.default_rng(21)
    robot = Robot(PIN_ELLIPSE)
    data = robot.model.createData()
    spec = contact("forearm", point=(0.12, 0.0, 0.0), radius=0.02)
    q = rng.uniform(-np.pi, np.pi, (25, robot.nv))
    v = rng.normal(size=(25, robot.nv))
    for (phi, normal, rel, _), qi, vi in zip(zip(*evaluate(frame_function(robot, kind, spec, params), q, v)), q, v):
        pin.forwardKinematics(robot.model, data, robot.to_pinocchio_q(qi), vi)
        pin.updateFramePlacements(robot.model, data)
        tip = data.oMf[robot.link_frame_id("forearm")].act(np.asarray(spec.point))
        pose = surface_pose(robot, data, params.link)
        reference, reference_normal, _ = GEOMETRIES.get(kind).distance(params, tip, pose)
        assert phi[0] == pytest.approx(reference - spec.radius, abs=ATOL)
        # The reference's golden section fixes the nearest point only to ~sqrt(eps) (the distance
        # is second-order in it, the normal first-order); test_ellipse_phi_matches_brute_force
        # checks the normal at ATOL against the exact one.
        np.testing.assert_allclose(normal, reference_normal, rtol=0, atol=1e-7)
        v_A = pinocchio_velocity(robot, data, spec.link, tip - spec.radius * normal)
        v_B = pinocchio_velocity(robot, data, params.link, tip - (phi[0] + spec.radius) * normal)
        np.testing.assert_allclose(rel, v_A - v_B, rtol=0, atol=ATOL)


def test_box_distance_by_hand() -> None:
    """Signed distance to the box [0, 2] × [0, 1] × [0, 1]: a face, an edge and a corner outside,
    the nearest face inside; the symbolic form equals the numeric one."""
    box = Box(min=(0.0, 0.0, 0.0), max=(2.0, 1.0, 1.0))
    cases = {(1.0, 0.5, 1.3): 0.3, (2.3, 0.5, 1.4): 0.5, (2.3, 1.4, 1.0): 0.5, (-0.3, -0.4, 1.0): 0.5,
             (2.2, 1.3, 1.6): math.sqrt(0.04 + 0.09 + 0.36), (1.0, 0.5, 0.9): -0.1, (1.9, 0.5, 0.5): -0.1}
    p = ca.SX.sym("p", 3)
    symbolic = ca.Function("d", [p], [box_distance(box, p)])
    for point, expected in cases.items():
        assert box_distance(box, np.array(point)) == pytest.approx(expected, abs=1e-12)
        assert float(symbolic(point)) == pytest.approx(expected, abs=1e-12)


@pytest.mark.parametrize("dz", [0.0, 1e-17, -1e-17, 1e-12, 1e-6, -1e-6])
def test_a_point_on_a_box_face_sees_a_plane(dz: float) -> None:
    """On and near each face of a cube carried by a link (the fingertip's target), away from its
    edges, φ is the distance along that face's normal: gradient exactly the normal, curvature
    exactly zero, where the exact stage pins a closed contact (φ within 1e-16 of 0). The old
    √(‖o‖² + 1e-30) form had slope 1/2 and curvature 1e15 there (the terrain's trap)."""
    box = Box(min=(-0.0325, -0.0325, -0.0325), max=(0.0325, 0.0325, 0.0325))
    p = ca.SX.sym("p", 3)
    phi = box_distance(box, p)
    f = ca.Function("f", [p], [phi, ca.gradient(phi, p), ca.hessian(phi, p)[0]])
    for axis in range(3):
        for sign in (1.0, -1.0):
            point = np.array([0.01, -0.007, 0.004])
            point[axis] = sign * (0.0325 + dz)
            value, gradient, curvature = (np.array(v) for v in f(point))
            assert value.item() == pytest.approx(dz, abs=1e-17)
            assert gradient.ravel().tolist() == (sign * np.eye(3)[axis]).tolist()
            assert np.all(curvature == 0.0)


def test_the_box_distance_is_euclidean_around_edges_and_corners() -> None:
    """Beyond an edge or a corner of the box the symbolic distance is ‖o‖ with the unit vector
    from the nearest box point as its gradient (against the numeric reference and by hand)."""
    box = Box(min=(0.0, 0.0, 0.0), max=(2.0, 1.0, 1.0))
    p = ca.SX.sym("p", 3)
    phi = box_distance(box, p)
    f = ca.Function("f", [p], [phi, ca.gradient(phi, p)])
    for o in [(0.03, 0.0, 0.04), (0.0, 1e-3, 0.2), (0.2, 0.1, 0.0), (0.1, 0.2, 0.3), (1e-6, 1e-6, 1e-6), (0.3, 0.3, 0.3)]:
        at = np.array([2.0, 1.0, 1.0]) + np.array(o) * np.array([1.0, 1.0, 1.0])
        inside = np.array([1.0, 0.5, 0.5]) * (np.array(o) == 0.0)  # an edge: the free coordinate inside
        at = np.where(np.array(o) == 0.0, inside, at)
        value, gradient = f(at)
        assert float(value) == pytest.approx(np.linalg.norm(o), rel=1e-9)
        assert float(value) == pytest.approx(box_distance(box, at), rel=1e-9)
        np.testing.assert_allclose(np.array(gradient).ravel(), np.array(o) / np.linalg.norm(o), atol=1e-9)


def test_box_tangent_hint_is_never_normal() -> None:
    """On every face the hint is a box axis perpendicular to the face's normal (x on a top face)."""
    params = BoxesParams(name="s", boxes=(Box(min=(0.0, 0.0, 0.0), max=(1.0, 1.0, 1.0)),))
    n = ca.SX.sym("n", 3)
    symbolic = ca.Function("hint", [n], [params.tangent_hint(n)])
    for normal in np.vstack([np.eye(3), -np.eye(3)]):
        hint = params.tangent_hint(normal)
        assert abs(hint @ normal) == 0.0 and np.linalg.norm(hint) == 1.0
        np.testing.assert_array_equal(np.array(symbolic(normal)).ravel(), hint)
    np.testing.assert_array_equal(params.tangent_hint(np.array([0.0, 0.0, 1.0])), [1.0, 0.0, 0.0])


def test_box_tangent_hint_does_not_flip_on_round_off() -> None:
    """On a face of a turned, link-carried box the normal comes back from R.T @ (R n) with its two
    zero components at round-off: whichever is larger, the hint (and so every edge's direction)
    is the same as for the exact face normal, in numpy and CasADi alike."""
    params = BoxesParams(name="s", boxes=(Box(min=(0.0, 0.0, 0.0), max=(1.0, 1.0, 1.0)),))
    n = ca.SX.sym("n", 3)
    symbolic = ca.Function("hint", [n], [params.tangent_hint(n)])
    for axis in range(3):
        exact = -np.eye(3)[axis]
        expected = params.tangent_hint(exact)
        for noise in ([1e-17, 2e-17], [2e-17, 1e-17], [-3e-9, 1e-9], [1e-9, -3e-9]):
            normal = exact.copy()
            normal[[i for i in range(3) if i != axis]] = noise
            np.testing.assert_array_equal(params.tangent_hint(normal), expected)
            np.testing.assert_array_equal(np.array(symbolic(normal)).ravel(), expected)


@pytest.mark.parametrize("semi_axes", [*SEMI_AXES, (0.06, 0.06)])
def test_a_point_at_the_ellipse_centre_has_finite_phi_and_gradient(semi_axes: tuple[float, float]) -> None:
    """The centre has no nearest point (atan2(0, 0), and on a circle Newton's dg = 0): an
    interpolated guess that passed a palm point through a ball's centre gave NaN rows. There φ is
    still inside by about the smallest semi-axis, and every output and derivative is finite."""
    robot, _, frame = static_ellipse(semi_axes)
    centre = np.array([[ELLIPSE_CENTER[0], 0.0, ELLIPSE_CENTER[2]]])
    outputs = evaluate(frame, brick_states(centre, np.random.default_rng(15)), np.zeros((1, robot.nv)))
    assert all(np.all(np.isfinite(o)) for o in outputs)
    phi = outputs[0][0, 0] + RADIUS
    assert -max(semi_axes) - 1e-8 <= phi <= -min(semi_axes) + 1e-8
