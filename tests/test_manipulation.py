"""3D manipulation by a robot nobody here wrote (problems/finger_push.yaml: example-robot-data's
finger_edu pushes the 94 g TriFinger cube 6 cm), checked from the result's arrays with physics
written here: the cube's own Newton equation, the cone, the floor, the geometry (slow: ~1 min)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from cto.pipeline import plan

pytestmark = pytest.mark.slow
PROBLEM = Path(__file__).resolve().parent.parent / "problems/finger_push.yaml"
MASS, HALF, MU_FLOOR, TIP_RADIUS, G = 0.094, 0.0325, 0.4, 0.0095, 9.81
CORNERS = ("corner_1", "corner_2", "corner_3", "corner_4")


def rotation(quaternion: np.ndarray) -> np.ndarray:
    """R of a unit quaternion (qx, qy, qz, qw), by the textbook formula."""
    x, y, z, w = quaternion / np.linalg.norm(quaternion)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


@pytest.fixture(scope="module")
def pushed():
    return plan(PROBLEM)


def test_the_finger_pushes_the_cube_to_its_goal(pushed) -> None:
    r = pushed.result
    assert r.status == "solved", r.verdict.failing()
    cube = lambda s: r.q[r.joint(f"cube.{s}")]
    np.testing.assert_allclose([cube("x")[-1], cube("y")[-1], cube("z")[-1]], [0.06, -0.05945, HALF], atol=1e-6)
    np.testing.assert_allclose(
        rotation(np.array([cube(s)[-1] for s in ("qx", "qy", "qz", "qw")])), np.eye(3), atol=1e-5
    )
    np.testing.assert_allclose(r.v[:, -1], 0.0, atol=1e-6)


def test_the_cube_obeys_newton_with_the_finger_and_floor_forces(pushed) -> None:
    """Backward Euler of a free body in its own frame: m ((v⁺ − v)/h + ω⁺ × v⁺) = R⁺ᵀ (F_floor +
    F_tip + m g), F_tip the opposite of the force on the fingertip. The discrete gradient applies
    the tip's normal force along the cube face's normal at the step's midpoint (plus an O(Δ²)
    correction), the result reports it at the knot: they differ by at most the turn of the face
    over the step, h |ω⁺| λ_tip. Over the whole push the finger's impulse along x balances the
    floor's friction, and it is what moved the cube."""
    r = pushed.result
    tip, corners = r.contact_names.index("tip_cube"), [r.contact_names.index(c) for c in CORNERS]
    lin = [r.velocity(f"cube.v{a}") for a in "xyz"]
    ang = [r.velocity(f"cube.w{a}") for a in "xyz"]
    quat = [r.joint(f"cube.q{a}") for a in "xyzw"]
    weight = np.array([0.0, 0.0, -MASS * G])
    impulse_tip = np.zeros(3)
    for k in range(r.N):
        h = r.h[k]
        force = r.force_world[corners, :, k].sum(axis=0) - r.force_world[tip, :, k] + weight
        R = rotation(r.q[quat, k + 1])
        v, v_next, w_next = r.v[lin, k], r.v[lin, k + 1], r.v[ang, k + 1]
        turn = h * np.linalg.norm(w_next) * r.normal_force[tip, k]
        np.testing.assert_allclose(
            MASS * ((v_next - v) / h + np.cross(w_next, v_next)), R.T @ force, rtol=0, atol=turn + 1e-8
        )
        impulse_tip -= h * r.force_world[tip, :, k]
    impulse_floor = sum(r.h[k] * r.force_world[corners, :, k].sum(axis=0) for k in range(r.N))
    assert impulse_tip[0] > 0.05 * MASS * G  # N s: the push, several times μ m g h
    turned = sum(r.h[k] ** 2 * np.linalg.norm(r.v[ang, k + 1]) * r.normal_force[tip, k] for k in range(r.N))
    assert impulse_tip[0] + impulse_floor[0] == pytest.approx(0.0, abs=turned + 1e-8)


def test_floor_friction_is_in_the_pyramid_and_kinetic_while_sliding(pushed) -> None:
    """d = 4 edges ±x, ±y of the floor: |f_x| + |f_y| ≤ μ λ; a sliding corner's friction is μ λ
    and opposes its slip (no positive work); the floor never pulls."""
    r = pushed.result
    for name in CORNERS:
        i = r.contact_names.index(name)
        lam, f = r.normal_force[i], r.force_world[i, :2, :]
        assert np.all(lam >= -1e-9)
        assert np.all(np.abs(f).sum(axis=0) <= MU_FLOOR * lam + 1e-8)
        slip = r.slip_velocity[i, :2, 1:] if r.slip_velocity.size else None
        assert slip is not None
        sliding = np.linalg.norm(slip, axis=0) > 1e-4
        assert np.any(sliding)
        np.testing.assert_allclose(np.abs(f[:, sliding]).sum(axis=0), MU_FLOOR * lam[sliding], rtol=1e-6, atol=1e-8)
        assert np.all(np.sum(f * slip, axis=0) <= 1e-9)


def test_nothing_penetrates_and_the_floor_does_no_work(pushed) -> None:
    """Every corner of the cube (all eight, from its pose) stays above the floor, the fingertip
    (pinocchio's placement of its frame) stays out of the floor and out of the cube (the exact
    distance to the box in the cube's frame), and each bottom corner's normal force does no
    positive work over a step: λ (z⁺ − z) ≤ 0."""
    r, robot = pushed.result, pushed.problem.robot
    quat, pos = [r.joint(f"cube.q{a}") for a in "xyzw"], [r.joint(f"cube.{a}") for a in "xyz"]
    signs = np.array([[sx, sy, sz] for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)], dtype=float)
    data, frame = robot.model.createData(), robot.model.getFrameId("finger_tip_link", pin.BODY)
    bottom = {}
    for k in range(r.N + 1):
        R, p = rotation(r.q[quat, k]), r.q[pos, k]
        corners = p + (R @ (HALF * signs).T).T
        assert np.min(corners[:, 2]) >= -1e-7
        bottom[k] = corners[signs[:, 2] < 0]
        pin.framesForwardKinematics(robot.model, data, robot.to_pinocchio_q(r.q[:, k]))
        centre = data.oMf[frame].translation
        assert centre[2] >= TIP_RADIUS - 1e-7
        local = R.T @ (centre - p)
        outside = np.abs(local) - HALF
        distance = np.linalg.norm(np.maximum(outside, 0.0)) + min(np.max(outside), 0.0)
        assert distance >= TIP_RADIUS - 1e-7
    for k in range(r.N):
        for name in CORNERS:
            i = r.contact_names.index(name)
            point = r.contact_point[i, :, k + 1]
            j = int(np.argmin(np.linalg.norm(bottom[k + 1] - point, axis=1)))  # the same corner
            assert np.linalg.norm(bottom[k + 1][j] - point) < 1e-7
            assert r.normal_force[i, k] * (bottom[k + 1][j][2] - bottom[k][j][2]) <= 1e-10
