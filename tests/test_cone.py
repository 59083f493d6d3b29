"""The polyhedral friction cone (seed eqs. 30–34) against hand physics, in the planner and in the
LCP time stepper, and the planar model as its two-edge special case.

A 1 kg point mass (tests/data/puck3d.urdf: prismatic x, y, z, M = I) slides on the floor z = 0
with no input. Under the inscribed pyramid with d edges e_j at angles 2πj/d, maximal
dissipation puts the friction on the edge(s) most opposed to the sliding velocity, so:

- sliding along an edge, or midway between two (the two opposed edges share the load equally,
  else the velocity turns towards the loaded one and unloads it), the velocity keeps its
  direction and decreases by μ g h c per step, c = 1 on an edge and cos(π/d) midway;
- sliding at any other angle, the whole friction μ m g acts along the one most-opposed edge:
  the velocity's component along that edge decreases by μ g h per step and the other one stays.

Backward Euler is exact for a constant deceleration: v_k = v_{k−1} − h a, q_k = q_{k−1} + h v_k.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pytest
import yaml

from cto.friction import PLANAR, polyhedral
from cto.pipeline import plan
from cto.problem import load
from cto.sim.step import Simulator
from cto.verify import TOLERANCE, verify

DATA = Path(__file__).parent / "data"
PROBLEMS = Path(__file__).parents[1] / "problems"
G, MU, H, STEPS, SPEED = 9.81, 0.5, 0.02, 8, 2.0


def puck(directions: int, angle: float) -> dict[str, Any]:
    """The puck at rest height, sliding at SPEED (m/s) at ``angle`` (rad) from +x."""
    v = {"x": SPEED * math.cos(angle), "y": SPEED * math.sin(angle), "z": 0.0}
    return {
        "name": "puck",
        "robot": {"urdf": str(DATA / "puck3d.urdf")},
        "environment": {"surfaces": [{"name": "ground", "kind": "plane"}]},
        "contacts": [{"name": "c", "link": "puck", "point": [0, 0, -0.05], "surface": "ground", "friction": MU}],
        "friction": {"model": "polyhedral", "directions": directions},
        "joint_limits": {"source": "off"},
        "horizon": {"steps": STEPS, "time_step": {"kind": "fixed", "h": H}},
        "dynamics": {"integrator": "backward_euler", "contact_condition": "discrete_gradient"},
        "initial": {"q": {"x": 0.0, "y": 0.0, "z": 0.05}, "v": v},
    }


def write(tmp_path: Path, data: dict[str, Any]) -> Path:
    path = tmp_path / f"{data['name']}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def hand_velocities(v0: np.ndarray, decrement: np.ndarray) -> np.ndarray:
    """(3, STEPS + 1): v_k = v0 − k · decrement."""
    return v0[:, None] - np.arange(STEPS + 1)[None, :] * decrement[:, None]


def lcp_velocities(path: Path) -> np.ndarray:
    """The LCP stepper's velocities from the problem's initial state, no input."""
    problem = load(path)
    sim = Simulator(problem)
    q, v = np.array([0.0, 0.0, 0.05]), np.array([problem.initial.v[j] for j in ("x", "y", "z")])
    out = [v]
    for _ in range(STEPS):
        step = sim.step(q, v, np.zeros(0), H)
        assert step.ok
        q, v = step.q, step.v
        out.append(v)
    return np.column_stack(out)


CASES = [  # (d, angle from +x, deceleration factor c)
    (4, 0.0, 1.0),
    (4, math.pi / 4, math.cos(math.pi / 4)),
    (8, math.pi / 4, 1.0),
    (8, math.pi / 8, math.cos(math.pi / 8)),
    (8, 3 * math.pi / 8, math.cos(math.pi / 8)),
]


@pytest.mark.parametrize(("directions", "angle", "factor"), CASES)
def test_sliding_along_an_edge_or_midway_keeps_its_direction(tmp_path: Path, directions: int, angle: float, factor: float) -> None:
    path = write(tmp_path, puck(directions, angle))
    s = np.array([math.cos(angle), math.sin(angle), 0.0])
    expected = hand_velocities(SPEED * s, MU * G * H * factor * s)
    result = plan(path).result
    assert result.status == "solved"
    np.testing.assert_allclose(result.v, expected, atol=1e-7)
    np.testing.assert_allclose(result.q[:2], np.cumsum(np.hstack([[[0.0], [0.0]], H * expected[:2, 1:]]), axis=1), atol=1e-8)
    np.testing.assert_allclose(lcp_velocities(path), expected, atol=1e-9)
    # every step slides, with the friction μ c λ_n opposite to the motion
    force = result.force_world[0]
    np.testing.assert_allclose(force[:2], -MU * G * factor * s[:2, None] * np.ones(STEPS), atol=1e-6)
    assert set(plan(path).timeline.contacts["c"]) == {"slide"}


@pytest.mark.parametrize(("directions", "angle"), [(4, math.radians(20)), (8, math.radians(10))])
def test_off_an_edge_the_most_opposed_edge_takes_all_the_friction(tmp_path: Path, directions: int, angle: float) -> None:
    """Nearest edge −x̂: v_x drops by μ g h per step, v_y stays (while the angle stays below
    midway, π/d: checked by the hand numbers)."""
    path = write(tmp_path, puck(directions, angle))
    v0 = SPEED * np.array([math.cos(angle), math.sin(angle), 0.0])
    expected = hand_velocities(v0, np.array([MU * G * H, 0.0, 0.0]))
    assert np.all(np.arctan2(expected[1], expected[0]) < math.pi / directions)
    result = plan(path).result
    assert result.status == "solved"
    np.testing.assert_allclose(result.v, expected, atol=1e-7)
    np.testing.assert_allclose(lcp_velocities(path), expected, atol=1e-9)


@pytest.mark.slow  # two brick solves, ~2.7 s; the cone still solves in the fast loop (the ball and the free cube)
def test_the_planar_brick_is_the_two_edge_cone(tmp_path: Path) -> None:
    """problems/brick.yaml under the polyhedral cone with d = 4, whose edges ±x are the planar
    model's ±t: the planar optimum, its λ⁺ and λ⁻ on the ±x edges and nothing on ±y, passes
    the cone problem's verification (dynamics and every pair). The cone problem solved from
    scratch is verified too. Its extra pairs change the relaxation's path, and it ends in a
    neighbouring local optimum (it slides one step longer), not the same one. The brick has no
    y freedom, so forces along ±y do nothing; while sticking they may take any share of the
    cone, but a sliding contact (γ > 0) has γ + e·v = γ > 0 on the ±y edges, so they carry nothing."""
    data = yaml.safe_load((PROBLEMS / "brick.yaml").read_text())
    data["robot"]["urdf"] = str(PROBLEMS / data["robot"]["urdf"])
    planar = plan(write(tmp_path, data)).result
    data["name"], data["friction"] = "brick_cone", {"model": "polyhedral", "directions": 4}
    path = write(tmp_path, data)
    lam_pos, lam_neg = np.split(planar.extras["friction"], 2)
    none = np.zeros_like(lam_pos)
    edges = np.vstack([lam_pos, none, lam_neg, none])  # edges +x, +y, −x, −y
    as_cone = replace(planar, extras=planar.extras | {"friction": edges})
    assert verify(load(path), as_cone, bounds_violation=0.0).worst() <= TOLERANCE
    cone = plan(path).result
    assert planar.status == cone.status == "solved"
    edges = cone.extras["friction"].reshape(4, 4, -1)  # edge, contact, step
    sliding = cone.extras["slip_speed"] > 1e-3  # (contact, step)
    assert sliding.sum() >= 30
    assert np.max(np.abs(edges[[1, 3]][:, sliding])) < 1e-6


@pytest.mark.parametrize("directions", [3, 4, 8])
def test_edges_basis_and_capacity(directions: int) -> None:
    model = polyhedral(directions)
    rng = np.random.default_rng(7)
    for _ in range(5):
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        hint = np.eye(3)[int(np.argmin(np.abs(n)))]
        t1, t2 = model.basis(n, hint)
        np.testing.assert_allclose(np.array([t1, t2, n]) @ np.array([t1, t2, n]).T, np.eye(3), atol=1e-12)
        np.testing.assert_allclose(np.cross(t1, t2), n, atol=1e-12)
    # the friction the cone can hold along a tangent direction: μ λ on an edge, μ λ cos(π/d) midway
    edges = model.edges
    np.testing.assert_allclose(np.linalg.norm(edges, axis=1), 1.0)
    for theta, expected in ((0.0, 1.0), (math.pi / directions, math.cos(math.pi / directions))):
        s = np.array([math.cos(theta), math.sin(theta)])
        assert np.max(edges @ s) == pytest.approx(expected)
    assert PLANAR.basis(np.array([0.0, 0.0, 1.0]), None)[0] == pytest.approx([1.0, 0.0, 0.0])


@pytest.mark.parametrize("model", [PLANAR, polyhedral(4), polyhedral(5)], ids=["planar", "d4", "d5"])
def test_symbolic_and_numeric_pairs_agree(model) -> None:
    """One definition: the pairs built on CasADi symbols equal the numpy pairs at random numbers."""
    rng = np.random.default_rng(3)
    d, m = model.directions, model.dimension
    lam, gamma, gap = ca.SX.sym("lam"), ca.SX.sym("gamma"), ca.SX.sym("gap")
    beta, s = ca.SX.sym("beta", d), ca.SX.sym("s", m)
    pairs = model.pairs([s[a] for a in range(m)], {"normal": lam, "friction": beta, "slip_speed": gamma}, 0.7, gap)
    f = ca.Function("pairs", [lam, beta, gamma, s, gap], [ca.vertcat(*[p.G for p in pairs]), ca.vertcat(*[p.H for p in pairs])])
    K = 6
    x = {"normal": rng.uniform(0, 2, K), "friction": rng.uniform(0, 2, (d, K)), "slip_speed": rng.uniform(0, 2, K)}
    slip, g = rng.normal(size=(m, K)), rng.normal(size=K)
    numeric = [(p.G, p.H) for p in model.pairs(list(slip), x, 0.7, g)]
    for k in range(K):
        G, Hs = (np.array(a).ravel() for a in f(x["normal"][k], x["friction"][:, k], x["slip_speed"][k], slip[:, k], g[k]))
        np.testing.assert_allclose(G, [p[0][k] for p in numeric], atol=1e-14)
        np.testing.assert_allclose(Hs, [p[1][k] for p in numeric], atol=1e-14)


@pytest.mark.slow
def test_the_box_push_feels_the_cone() -> None:
    """problems/box_push.yaml (d = 4) and box_push_d8.yaml (d = 8). For every sliding, loaded
    corner the friction along its slip direction ŝ is −μ λ c(ŝ), c(ŝ) = max_j (−e_j · ŝ) the
    cosine from −ŝ to the nearest cone edge: the slide pairs make γ = |v| c(ŝ) and the cone
    pair makes the dissipated power μ λ γ. Along the diagonal c = cos(π/4) under d = 4, which
    the d = 4 plan uses throughout; the d = 4 push is the cheaper one."""
    objective = {}
    for name, d in (("box_push", 4), ("box_push_d8", 8)):
        r = plan(PROBLEMS / f"{name}.yaml").result
        assert r.status == "solved", name
        objective[name] = r.objective
        theta = 2 * np.pi * np.arange(d) / d
        edges = np.column_stack([np.cos(theta), np.sin(theta)])  # the floor's t₁ = x, t₂ = y
        slip = r.slip_velocity[:, :2, 1:]  # (contact, xy, step)
        speed = np.linalg.norm(slip, axis=1)
        sliding = (speed > 1e-3) & (r.normal_force > 1e-3)
        assert sliding.sum() >= 40, name
        s_hat = slip.transpose(0, 2, 1)[sliding] / speed[sliding][:, None]  # (n, 2)
        c = np.max(-s_hat @ edges.T, axis=1)
        along = np.einsum("nx,nx->n", r.force_world[:, :2, :].transpose(0, 2, 1)[sliding], s_hat)
        np.testing.assert_allclose(along, -0.4 * c * r.normal_force[sliding], rtol=1e-5, atol=1e-6)
        if d == 4:
            diagonal = np.abs(np.arctan2(s_hat[:, 1], s_hat[:, 0]) - np.pi / 4) < 1e-3
            assert diagonal.mean() > 0.9
    assert objective["box_push"] < 0.7 * objective["box_push_d8"]


def test_the_scene_draws_the_sliding_direction(tmp_path: Path) -> None:
    """While a contact slides, /scene/contacts carries a second, thin arrow of SLIP_ARROW m
    along its slip velocity (here the puck's diagonal), after the force arrow."""
    from test_scene import rotation, scene

    from cto.io import write_record
    from cto.io.scene import CONTACTS_TOPIC, SLIP_ARROW

    planned = plan(write(tmp_path, puck(4, math.pi / 4)))
    path = tmp_path / "puck.mcap"
    write_record(path, planned.record())
    messages = scene(path)[CONTACTS_TOPIC]
    assert len(messages) == STEPS + 1
    for k, (_, _, update) in enumerate(messages):
        [entity] = update.entities
        if k == 0:  # knot 0 shows step 1's mode (slide) and no force
            [slip] = entity.arrows
        else:
            force, slip = entity.arrows
            direction = rotation(force.pose.orientation) @ [1.0, 0.0, 0.0]
            np.testing.assert_allclose(direction, planned.result.force_world[0, :, k - 1] / np.linalg.norm(planned.result.force_world[0, :, k - 1]), atol=1e-9)
        direction = rotation(slip.pose.orientation) @ [1.0, 0.0, 0.0]
        np.testing.assert_allclose(direction, [math.sqrt(0.5), math.sqrt(0.5), 0.0], atol=1e-9)
        assert slip.shaft_length + slip.head_length == pytest.approx(SLIP_ARROW)


def test_sliding_on_a_solid_box_top_is_the_same_as_on_the_floor(tmp_path: Path) -> None:
    """The puck on the top face of a `boxes` surface (a table whose top is z = 0) slides as on
    the plane: midway between the d = 4 edges it decelerates at μ g cos(π/4), planner and LCP."""
    data = puck(4, math.pi / 4)
    data["name"] = "puck_on_table"
    data["environment"]["surfaces"] = [{"name": "ground", "kind": "boxes", "boxes": [{"min": [-2, -2, -0.4], "max": [2, 2, 0.0]}]}]
    path = write(tmp_path, data)
    s = np.array([math.cos(math.pi / 4), math.sin(math.pi / 4), 0.0])
    expected = hand_velocities(SPEED * s, MU * G * H * math.cos(math.pi / 4) * s)
    result = plan(path).result
    assert result.status == "solved"
    np.testing.assert_allclose(result.v, expected, atol=1e-7)
    np.testing.assert_allclose(lcp_velocities(path), expected, atol=1e-9)


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_a_ball_hitting_a_free_cube_shares_its_momentum(tmp_path: Path) -> None:
    """Body against body in 3D (robots/pusher_cube.urdf without gravity): the 0.2 kg ball at
    0.5 m/s hits the 0.5 kg cube's face head-on; backward Euler's impact is plastic, so both go
    on at m₁ v / (m₁ + m₂) = 1/7 m/s, the cube without turning, and the LCP stepper agrees."""
    data = {
        "name": "collide",
        "robot": {"urdf": str(PROBLEMS.parent / "robots/pusher_cube.urdf")},
        "environment": {"gravity": [0.0, 0.0, 0.0], "surfaces": [
            {"name": "cube_faces", "kind": "boxes", "link": "cube", "boxes": [{"min": [-0.05] * 3, "max": [0.05] * 3}]}]},
        "contacts": [{"name": "tip_cube", "link": "pusher", "radius": 0.02, "surface": "cube_faces", "friction": 0.8}],
        "friction": {"model": "polyhedral", "directions": 4},
        "joint_limits": {"source": "off"},
        "horizon": {"steps": 10, "time_step": {"kind": "fixed", "h": 0.02}},
        "dynamics": {"integrator": "backward_euler", "contact_condition": "discrete_gradient"},
        "initial": {"q": {"px": -0.08, "py": 0.0, "pz": 0.05, "cx": 0.0, "cy": 0.0, "cz": 0.05, "cyaw": 0.0, "cpitch": 0.0, "croll": 0.0},
                    "v": {"px": 0.5, "py": 0.0, "pz": 0.0, "cx": 0.0, "cy": 0.0, "cz": 0.0, "cyaw": 0.0, "cpitch": 0.0, "croll": 0.0}},
    }
    r = plan(write(tmp_path, data)).result
    assert r.status == "solved", r.verdict
    shared = 0.2 * 0.5 / 0.7
    after = r.t > 0.05  # the gap of 1 cm closes in the second step
    np.testing.assert_allclose(r.v[r.joint("px"), after], shared, atol=1e-8)
    np.testing.assert_allclose(r.v[r.joint("cx"), after], shared, atol=1e-8)
    np.testing.assert_allclose(r.v[[r.joint(j) for j in ("cy", "cz", "cyaw", "cpitch", "croll")]], 0.0, atol=1e-8)
    impulse = np.sum(r.normal_force[0] * r.h)
    assert impulse == pytest.approx(0.2 * (0.5 - shared), abs=1e-8)
