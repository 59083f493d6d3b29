"""Floating-base (free-flyer) robots planned end to end: problem file → transcription → solve →
verify → energy audit → replay → result file, on robots/free_box.urdf (one link, no joint, on
pinocchio's free flyer ``root_joint``).

- A tumbling box in free flight (no contacts): the plan against the RK4 reference of the
  rigid-body equations (itself checked against hand physics: world angular momentum and kinetic
  energy conserved, the centre of mass on its parabola), at the integrator's order, and the
  invariants the schemes keep (the midpoint rule keeps the kinetic energy of a free body
  exactly: it is quadratic in the body-frame twist).
- problems/box_drop.yaml's box (fewer contacts) dropped on the floor under the polyhedral cone:
  solved, physical, at rest 0.05 m up and flat; the LCP stepper agrees step by step.
- Boundary states by coordinates, by pose (position and roll–pitch–yaw or quaternion), in
  YAML and TOML, and the errors of each.
- periodic and symmetric rows on a floating base go through difference: q and −q are one
  orientation.
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest
import yaml
from conftest import PROBLEMS, ROBOTS
from typer.testing import CliRunner

from cto.cli import app
from cto.configuration import quaternion_of_rpy
from cto.constraints.periodic import PeriodicParams, periodic
from cto.constraints.symmetric import SymmetricParams, symmetric
from cto.errors import SpecError
from cto.io import read_record, write_record
from cto.io.recorded import recorded_model
from cto.nlp import Layout, Vars
from cto.pipeline import plan
from cto.problem import Problem, load
from cto.robot import Robot
from cto.sim.replay import replay
from cto.sim.rk4 import rollout

BOX = ROBOTS / "free_box.urdf"
MASS = 2.0  # kg
INERTIA = np.diag([8.33333333333e-3, 1.66666666667e-2, 2.16666666667e-2])  # kg m², about the CoM = frame origin
G = 9.81
START = {"position": [0.0, 0.0, 1.0], "rpy": [0.1, 0.2, 0.3]}
# a tumble about the box's smallest axis, slightly off it, with a drift and a toss
TWIST = {"root_joint.vx": 0.5, "root_joint.vy": -0.2, "root_joint.vz": 1.0,
         "root_joint.wx": 4.0, "root_joint.wy": 0.3, "root_joint.wz": 1.5}
DURATION = 0.48  # s
runner = CliRunner()


def tumble_data(gravity: float, integrator: str, steps: int) -> dict[str, Any]:
    return {
        "name": "tumble",
        "robot": {"urdf": str(BOX), "floating_base": True},
        "environment": {"gravity": [0.0, 0.0, -gravity]},
        "joint_limits": {"source": "off"},
        "horizon": {"steps": steps, "time_step": {"kind": "fixed", "h": DURATION / steps}},
        "dynamics": {"integrator": integrator},
        "initial": {"q": {"root_joint": START}, "v": TWIST},
        "complementarity": {"schedule": [0.0]},
    }


def rotation(q: np.ndarray) -> np.ndarray:
    """R (3, 3) of a configuration's quaternion (qx, qy, qz, qw)."""
    x, y, z, w = q[3:7]
    return pin.Quaternion(w, x, y, z).normalized().toRotationMatrix()


def invariants(q: np.ndarray, v: np.ndarray, gravity: float) -> dict[str, np.ndarray]:
    """Per knot: world angular momentum about the CoM (3, K), kinetic and total energy (K,) and
    the CoM's world position (3, K) (the box's frame is at its CoM)."""
    L = np.column_stack([rotation(qk) @ (INERTIA @ vk[3:]) for qk, vk in zip(q.T, v.T)])
    kinetic = np.array([0.5 * MASS * vk[:3] @ vk[:3] + 0.5 * vk[3:] @ INERTIA @ vk[3:] for vk in v.T])
    return {"L": L, "kinetic": kinetic, "energy": kinetic + MASS * gravity * q[2], "com": q[:3]}


_SOLVED: dict[str, tuple[Problem, Any]] = {}  # problem data (as YAML) → its plan, once per module


def solved(write_problem: Callable, data: dict[str, Any], name: str = "problem.yaml") -> tuple[Problem, Any]:
    """The solved plan of ``data``, solved once per module (the tumbles at 12 and 24 steps are
    read by two tests)."""
    key = yaml.safe_dump(data, sort_keys=True)
    if key not in _SOLVED:
        problem = load(write_problem(data, name))
        _SOLVED[key] = problem, plan(problem).result
    problem, result = _SOLVED[key]
    assert result.status == "solved", result.verdict
    return problem, result


def test_rk4_keeps_the_free_bodys_invariants(write_problem: Callable) -> None:
    """The reference itself, against hand physics: with gravity the world angular momentum about the
    CoM and the kinetic energy of the spin stay constant (measured 2e-14 N m s), the total energy
    too (2e-11 J), and the CoM flies its parabola p0 + ṗ0 t + ½ g t² (9e-12 m)."""
    problem = load(write_problem(tumble_data(G, "midpoint", 24)))
    N, h = 24, DURATION / 24
    q0 = problem.robot.neutral()
    q0[:3], q0[3:7] = START["position"], quaternion_of_rpy(START["rpy"])
    v0 = np.array([TWIST[n] for n in problem.robot.velocity_names])
    q, v = rollout(problem, q0, v0, np.zeros((0, N)), np.full(N, h))
    inv = invariants(q, v, G)
    t = np.arange(N + 1) * h
    parabola = q0[:3, None] + (rotation(q0) @ v0[:3])[:, None] * t + 0.5 * np.array([0, 0, -G])[:, None] * t**2
    np.testing.assert_allclose(inv["com"], parabola, atol=1e-9)
    assert np.max(np.ptp(inv["L"], axis=1)) < 1e-10
    assert np.ptp(inv["energy"]) < 1e-9
    spin = [0.5 * vk[3:] @ INERTIA @ vk[3:] for vk in v.T]
    assert np.ptp(spin) < 1e-10
    assert np.ptp(v[3]) > 0.1  # it really tumbles: the body-frame spin changes


@pytest.mark.parametrize(
    ("integrator", "gravity", "order", "error_at_24"),
    [
        ("midpoint", 0.0, 2, 4.4e-4),
        # three solves of ~1 s; the midpoint rule's order stays fast without gravity (its solves shared)
        pytest.param("midpoint", G, 2, 2.0e-3, marks=pytest.mark.slow),
        ("backward_euler", G, 1, 8.7e-2),
    ],
)
@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_plan_converges_to_rk4_at_the_integrators_order(
    write_problem: Callable, integrator: str, gravity: float, order: int, error_at_24: float
) -> None:
    """The plan of the free tumble (no inputs, no contacts: the NLP is the scheme itself) against
    RK4 from the same start: the largest configuration error max_k |q_plan ⊖ q_rk4| (m, rad)
    falls by 2^order per halving of h (measured orders 2.00, 1.99, 0.90–0.96; errors at 24 steps
    4.4e-4, 2.0e-3, 8.7e-2)."""
    errors = []
    for steps in (12, 24, 48):
        problem, r = solved(write_problem, tumble_data(gravity, integrator, steps), f"tumble{steps}.yaml")
        q, _ = rollout(problem, r.q[:, 0], r.v[:, 0], np.zeros((0, steps)), r.h)
        robot = problem.robot
        errors.append(max(np.max(np.abs(robot.difference(q[:, k], r.q[:, k]))) for k in range(steps + 1)))
        assert r.residuals.dynamics < 1e-9
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(orders - order) < 0.15), (errors, orders)
    assert errors[1] == pytest.approx(error_at_24, rel=0.1)


def test_midpoint_keeps_the_kinetic_energy_and_nearly_the_momentum(write_problem: Callable) -> None:
    """Without gravity the midpoint plan keeps ½ vᵀ M v exactly (4e-16 J: the implicit midpoint rule
    keeps quadratic invariants of the body-frame Euler equations) and the world angular momentum to
    O(h²) (5.4e-5, 1.35e-5 N m s at 12, 24 steps); the energy audit books nothing."""
    drifts = []
    for steps in (12, 24):
        _, r = solved(write_problem, tumble_data(0.0, "midpoint", steps), f"tumble{steps}.yaml")
        inv = invariants(r.q, r.v, 0.0)
        assert np.ptp(inv["kinetic"]) < 1e-12
        drifts.append(np.max(np.ptp(inv["L"], axis=1)))
        assert abs(r.energy.kinetic_change) < 1e-12 and abs(r.energy.discretisation) < 1e-12
    assert drifts[0] / drifts[1] == pytest.approx(4.0, rel=0.05)
    assert drifts[1] < 2e-5


def test_backward_euler_dissipates_what_its_audit_says(write_problem: Callable) -> None:
    """Backward Euler with gravity loses energy every step (D = ½ Δvᵀ M Δv ≥ 0): total energy falls
    monotonically, by the audit's step dissipation less its discretisation rest (to 1e-9 J)."""
    _, r = solved(write_problem, tumble_data(G, "backward_euler", 24))
    energy = invariants(r.q, r.v, G)["energy"]
    assert np.all(np.diff(energy) < 0)
    a = r.energy
    assert energy[-1] - energy[0] == pytest.approx(-a.step_dissipation + a.discretisation, abs=1e-9)
    assert a.step_dissipation > 0.5


# --- the box dropped on the floor -----------------------------------------------------------


def drop_data() -> dict[str, Any]:
    """problems/box_drop.yaml with its four bottom corners only (the top ones never touch) and 20
    steps of its 30 (0.4 s: it lands at 0.16 s and is still by 0.2 s); ~100 iterations, 1.5 s."""
    data = yaml.safe_load((PROBLEMS / "box_drop.yaml").read_text())
    data["robot"]["urdf"] = str(BOX)
    data["contacts"] = [c for c in data["contacts"] if c["name"].startswith("bottom")]
    data["horizon"]["steps"] = 20
    data["initial_guess"]["states"][-1]["knot"] = 20
    return data


@pytest.fixture(scope="module")
def dropped(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Problem, Any]:
    folder = tmp_path_factory.mktemp("drop")
    path = folder / "box_drop.yaml"
    path.write_text(yaml.safe_dump(drop_data(), sort_keys=False))
    p = plan(load(path))
    out = folder / "box_drop.mcap"
    write_record(out, p.record())
    return out, p.problem, p.result


@pytest.mark.slow
def test_dropped_box_comes_to_rest_flat_at_half_its_height(dropped: tuple[Path, Problem, Any]) -> None:
    """Solved and physical (no floor work, friction only dissipates, every verdict check holds); at
    rest 0.05 m up (half the box's 0.1 m), flat (roll = pitch = 0 to 1e-9 rad), still; the energy
    it lost is its fall, m g (0.2 − 0.05) m = 2.94 J, through the impact and the friction."""
    r = dropped[2]
    assert r.status == "solved"
    assert r.verdict.ok
    assert r.q[2, -1] == pytest.approx(0.05, abs=1e-9)
    roll, pitch, _ = pin.rpy.matrixToRpy(rotation(r.q[:, -1]))
    assert abs(roll) < 1e-9 and abs(pitch) < 1e-9
    assert np.max(np.abs(r.v[:, -1])) < 1e-9
    e = r.energy
    assert e.potential_change == pytest.approx(-MASS * G * 0.15, rel=1e-9)
    assert e.kinetic_change == pytest.approx(0.0, abs=1e-9)
    assert e.contact_normal_excess < 1e-9 and e.friction_positive < 1e-9
    assert np.all(r.normal_force[:, -1] > 0)  # resting on all four corners
    assert abs(np.sum(r.normal_force[:, -1]) - MASS * G) < 1e-6


def test_lcp_replay_agrees_with_the_dropped_box(dropped: tuple[Path, Problem, Any]) -> None:
    """From every planned knot one LCP step lands on the next knot (ratio < 1e-9) except at the
    impact, where two first-order schemes put the contact event differently (the verdict leaves
    those steps out); the open-loop rollout comes to rest 0.05 m up, within 5 mm of the plan."""
    _, problem, r = dropped
    rep = replay(problem, r)
    impact = np.flatnonzero(np.diff(r.normal_force.sum(axis=0) > 0))  # the step the corners land in
    calm = np.ones(r.N, dtype=bool)
    calm[max(impact[0] - 1, 0) : impact[0] + 3] = False
    assert np.max(rep.velocity_ratio[calm]) < 1e-9 and np.max(rep.position_ratio[calm]) < 1e-9
    assert rep.rollout_steps == r.N
    assert rep.rollout_q[2, -1] == pytest.approx(0.05, abs=1e-9)
    assert rep.rollout_position[-1] < 5e-3


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_cli_inspects_plots_and_replays_a_floating_result(dropped: tuple[Path, Problem, Any], tmp_path: Path) -> None:
    out, _, r = dropped
    result = runner.invoke(app, ["inspect", str(out)])
    assert result.exit_code == 0, result.output
    assert "solved" in result.output
    result = runner.invoke(app, ["plot", str(out), "-o", str(tmp_path / "plots")])
    assert result.exit_code == 0, result.output
    assert {p.name for p in (tmp_path / "plots").iterdir()} >= {"joints.png", "forces.png", "modes.png"}
    result = runner.invoke(app, ["replay", str(out), "-o", str(tmp_path / "replay.mcap")])
    assert result.exit_code in (0, 1), result.output  # 1: the impact steps are flagged
    assert f"rollout {r.N}/{r.N} steps" in " ".join(result.output.split())
    record = read_record(out)
    assert record.result.velocity_names == [f"root_joint.{s}" for s in ("vx", "vy", "vz", "wx", "wy", "wz")]
    assert record.result.floating_base
    assert recorded_model(record).robot.nq == 7


# --- boundary states -------------------------------------------------------------------------


def state_problem(write_problem: Callable, initial: dict[str, Any], name: str = "p.yaml") -> Problem:
    data = tumble_data(G, "backward_euler", 4)
    data["initial"] = initial
    return load(write_problem(data, name))


def test_pose_forms_resolve_to_the_same_coordinates(write_problem: Callable, tmp_path: Path) -> None:
    """position + rpy, position + quaternion (either sign kept as given, scaled to unit length),
    coordinates by name and a TOML table all give one state; rpy → quaternion → rpy round trips."""
    rpy = [0.3, -0.4, 2.0]
    quat = quaternion_of_rpy(rpy)
    np.testing.assert_allclose(pin.rpy.matrixToRpy(pin.Quaternion(quat[3], *quat[:3]).toRotationMatrix()), rpy, atol=1e-12)
    by_pose = state_problem(write_problem, {"q": {"root_joint": {"position": [1, 2, 3], "rpy": rpy}}})
    by_quat = state_problem(write_problem, {"q": {"root_joint": {"position": [1, 2, 3], "quaternion": quat.tolist()}}})
    names = ["root_joint." + s for s in ("x", "y", "z", "qx", "qy", "qz", "qw")]
    by_name = state_problem(write_problem, {"q": dict(zip(names, [1.0, 2.0, 3.0, *quat.tolist()]))})
    for p in (by_quat, by_name):
        assert p.initial.q == pytest.approx(by_pose.initial.q, abs=1e-15)
    flipped = state_problem(write_problem, {"q": {"root_joint": {"quaternion": (-1.0002 * quat).tolist()}}})
    np.testing.assert_allclose([flipped.initial.q[n] for n in names[3:]], -quat, atol=1e-15)
    assert "root_joint.x" not in flipped.initial.q  # the position stays free
    toml = tmp_path / "p.toml"
    toml.write_text(
        f'name = "tumble"\n[robot]\nurdf = "{BOX}"\nfloating_base = true\n[environment]\ngravity = [0.0, 0.0, -9.81]\n'
        '[joint_limits]\nsource = "off"\n[horizon]\nsteps = 4\ntime_step = {kind = "fixed", h = 0.12}\n'
        f'[initial.q.root_joint]\nposition = [1, 2, 3]\nrpy = {rpy}\n[initial.v]\n"root_joint.wz" = 1.5\n'
    )
    from_toml = load(toml)
    assert from_toml.initial.q == pytest.approx(by_pose.initial.q, abs=1e-15)
    assert from_toml.initial.v == {"root_joint.wz": 1.5}
    # TOML's dotted keys nest: root_joint.z = 0.2 is {root_joint: {z: 0.2}}, read as the same coordinate
    dotted = toml.read_text().replace('"root_joint.wz" = 1.5', "root_joint.wz = 1.5").replace(
        "[initial.q.root_joint]\nposition = [1, 2, 3]\n", "[initial.q]\nroot_joint.x = 1\nroot_joint.y = 2\nroot_joint.z = 3\n"
    ).replace(f"rpy = {rpy}\n", "".join(f"root_joint.{s} = {c!r}\n" for s, c in zip(("qx", "qy", "qz", "qw"), quat.tolist())))
    assert "root_joint.wz = 1.5" in dotted and "root_joint.qw" in dotted
    toml.write_text(dotted)
    from_dotted = load(toml)
    assert from_dotted.initial.q == pytest.approx(by_pose.initial.q, abs=1e-15)
    assert from_dotted.initial.v == {"root_joint.wz": 1.5}


def test_twist_forms_resolve_to_the_same_velocities(write_problem: Callable) -> None:
    """A base velocity by name, as linear and angular vectors (the base's frame) or as components
    under the joint's name gives one partial v; what is not given stays free."""
    by_name = state_problem(write_problem, {"v": TWIST})
    vectors = state_problem(write_problem, {"v": {"root_joint": {"linear": [0.5, -0.2, 1.0], "angular": [4.0, 0.3, 1.5]}}})
    parts = state_problem(write_problem, {"v": {"root_joint": {"vx": 0.5, "vy": -0.2, "vz": 1.0, "angular": [4.0, 0.3, 1.5]}}})
    assert vectors.initial.v == parts.initial.v == by_name.initial.v
    partial = state_problem(write_problem, {"v": {"root_joint": {"vz": -1.0}}})
    assert partial.initial.v == {"root_joint.vz": -1.0}


def test_final_pose_is_reached_whichever_sign_its_quaternion_has(write_problem: Callable) -> None:
    """A final orientation is held by its rotation vector, not its four components: given as −q of a
    quarter turn about z it is reached by the quarter turn (the base turns π/2, not 3π/2), the final
    quaternion is +q or −q of it, and every knot's quaternion has unit length. (A free flyer takes
    no input: the initial twist is left free, the slowest one that gets there is chosen.)"""
    data = tumble_data(0.0, "backward_euler", 10)
    data["initial"] = {"q": {"root_joint": {"position": [0, 0, 0], "rpy": [0, 0, 0]}}}
    turn = quaternion_of_rpy([0.0, 0.0, np.pi / 2])
    data["final"] = {"q": {"root_joint": {"position": [0.2, 0, 0], "quaternion": (-turn).tolist()}}}
    data["costs"] = [{"kind": "joint_velocity", "weight": 1.0, "joints": list(TWIST)}]
    r = plan(load(write_problem(data))).result
    assert r.status == "solved", r.verdict
    q_N = r.q[3:7, -1]
    assert min(np.linalg.norm(q_N - turn), np.linalg.norm(q_N + turn)) < 1e-8
    assert np.max(np.abs(np.linalg.norm(r.q[3:7], axis=0) - 1.0)) < 1e-12
    assert r.q[0, -1] == pytest.approx(0.2, abs=1e-9)
    assert np.sum(r.v[5, 1:] * r.h) == pytest.approx(np.pi / 2, abs=1e-8)


def test_a_free_initial_quaternion_gets_unit_length(write_problem: Callable) -> None:
    """With the initial orientation left free the NLP holds |q_0|² = 1 (the integrate rows keep it after)."""
    data = tumble_data(G, "backward_euler", 6)
    data["initial"] = {"q": {"root_joint": {"position": [0, 0, 1]}}, "v": TWIST}
    data["final"] = {"q": {"root_joint": {"rpy": [0.4, 0.0, 0.0]}}}
    data["initial_guess"] = {"kind": "interpolate"}  # the row is the claim, not a passive problem's simulated guess
    r = plan(load(write_problem(data))).result
    assert r.status == "solved", r.verdict
    assert np.max(np.abs(np.linalg.norm(r.q[3:7], axis=0) - 1.0)) < 1e-12
    assert pin.rpy.matrixToRpy(rotation(r.q[:, -1]))[0] == pytest.approx(0.4, abs=1e-8)


@pytest.mark.parametrize(
    ("initial", "key", "message"),
    [
        ({"q": {"root_joint.qw": 1.0}}, "initial.q.root_joint.qw",
         "the orientation of 'root_joint' is one unit quaternion: give root_joint.qx, root_joint.qy, root_joint.qz too"),
        ({"q": {"root_joint": {"rpy": [0, 0, 0], "quaternion": [0, 0, 0, 1]}}}, "initial.q.root_joint.quaternion",
         "give the orientation once"),
        ({"q": {"root_joint": {"quaternion": [0, 0, 0, 2]}}}, "initial.q.root_joint.quaternion",
         "must be a unit quaternion (qx, qy, qz, qw), got length 2"),
        ({"q": {"root_joint": {"position": [0, 0, 1]}, "root_joint.z": 1.0}}, "initial.q.root_joint.z",
         "'root_joint.z' is given twice (also by 'root_joint')"),
        ({"q": {"root_joint.zz": 1.0}}, "initial.q.root_joint.zz", "'root_joint.zz' is not a coordinate (did you mean"),
        ({"q": {"root_joint": 1.0}}, "initial.q.root_joint", "'root_joint' is a free_flyer joint: give its pose"),
        ({"q": {"root_joint": {"rpy": [0, 0]}}}, "initial.q.root_joint.rpy", "expected a list of 3 items, got 2"),
        ({"q": {"root_joint": {"yaw": 0.3}}}, "initial.q.root_joint.yaw", "unknown key (allowed: position, rpy, quaternion, x, y, z, qx"),
        ({"q": {"root_joint": {}}}, "initial.q.root_joint", "an empty pose"),
        ({"v": {"root_joint.vq": 1.0}}, "initial.v.root_joint.vq", "'root_joint.vq' is not a velocity"),
        ({"v": {"root_joint": {"linear": [0, 0, 1], "vz": 2.0}}}, "initial.v.root_joint.vz",
         "give the linear velocity once: 'linear', or its components vx, vy, vz"),
        ({"v": {"root_joint": {"angular": [0, 0, 1]}, "root_joint.wz": 2.0}}, "initial.v.root_joint.wz",
         "'root_joint.wz' is given twice (also by 'root_joint')"),
        ({"q": {"root_joint": {"rpy": [0, 0, 0], "qw": 1.0}}}, "initial.q.root_joint.qw", "give the orientation once"),
    ],
)
def test_bad_boundary_states_are_refused_at_their_key(
    write_problem: Callable, initial: dict[str, Any], key: str, message: str
) -> None:
    with pytest.raises(SpecError) as e:
        state_problem(write_problem, initial)
    assert e.value.key_path == key
    assert message in str(e.value)


def test_a_free_flyer_takes_no_actuator_and_no_joint_limit(write_problem: Callable) -> None:
    data = tumble_data(G, "backward_euler", 4)
    data["robot"]["actuators"] = [{"joint": "root_joint", "effort": 1.0}]
    with pytest.raises(SpecError, match=r"'root_joint' is a free_flyer joint \(6 velocities\); an actuator drives one-DOF"):
        load(write_problem(data))
    data = tumble_data(G, "backward_euler", 4)
    data["joint_limits"] = {"joints": ["root_joint"]}
    with pytest.raises(SpecError, match="a joint limit bounds one-DOF joints only"):
        load(write_problem(data))


# --- periodic and symmetric through difference -------------------------------------------------


def two_knot_vars(robot: Robot) -> tuple[Vars, ca.SX, ca.SX]:
    """Vars over two knots with q, v symbols; returns them and the symbols (q (nq, 2), v (nv, 2))."""
    layout = Layout()
    q = layout.add("q", robot.nq, 2)
    v = layout.add("v", robot.nv, 2)
    x = Vars(q, v, ca.SX(0, 1), ca.SX(ca.DM([[0.1]])), {}, ca.SX(0, 1), ca.SX(0, 1), robot.coordinate_names,
             [], [], layout, robot, np.zeros(3))
    return x, q, v


def rows_at(rows: Any, q: ca.SX, v: ca.SX, q_value: np.ndarray, v_value: np.ndarray) -> np.ndarray:
    fn = ca.Function("rows", [q, v], [rows.g - ca.DM(rows.lbg)])
    return np.array(fn(q_value, v_value)).ravel()


def test_periodic_and_symmetric_rows_see_q_and_minus_q_as_one_orientation() -> None:
    """The base ends where it started but with the quaternion's sign flipped (the same pose): the
    periodic rows vanish (plain subtraction would leave |2 q| = 2 on the quaternion's rows); a
    sagittal mirror of the start (y, qx, qz, vy, wx, wz flipped), reached with −q, satisfies the
    symmetric rows; a real turn of 0.1 rad leaves 0.1 in them."""
    robot = Robot(BOX, floating_base=True)
    x, q, v = two_knot_vars(robot)
    pose = np.concatenate([[0.3, -0.2, 0.5], quaternion_of_rpy([0.2, -0.4, 0.9])])
    twist = np.array([0.1, 0.2, -0.3, 0.4, -0.5, 0.6])
    same = np.column_stack([pose, np.concatenate([pose[:3], -pose[3:]])])
    rows = periodic(x, PeriodicParams())
    np.testing.assert_allclose(rows_at(rows, q, v, same, np.column_stack([twist, twist])), 0.0, atol=1e-12)
    assert np.max(np.abs(same[3:, 1] - same[3:, 0])) > 1.0  # what plain subtraction would see
    turned = same.copy()
    turned[3:, 1] = -(pin.Quaternion(*np.roll(pose[3:], 1)) * pin.Quaternion(np.cos(0.05), 0, 0, np.sin(0.05))).coeffs()
    assert np.max(np.abs(rows_at(rows, q, v, turned, np.column_stack([twist, twist])))) == pytest.approx(0.1, rel=1e-9)

    flip = ["root_joint.y", "root_joint.qx", "root_joint.qz", "root_joint.vy", "root_joint.wx", "root_joint.wz"]
    mirror_q = np.array([1, -1, 1, -1, 1, -1, 1.0])
    mirror_v = np.array([1, -1, 1, -1, 1, -1.0])
    end = mirror_q * pose
    end[3:] *= -1.0  # the mirrored orientation, as its other quaternion
    rows = symmetric(x, SymmetricParams(pairs=(), flip=tuple(flip)))
    values = rows_at(rows, q, v, np.column_stack([pose, end]), np.column_stack([twist, mirror_v * twist]))
    assert values.shape == (12,)  # 3 position + 3 rotation + 6 velocity rows
    np.testing.assert_allclose(values, 0.0, atol=1e-12)


def test_symmetric_refuses_to_split_a_quaternion(write_problem: Callable) -> None:
    data = tumble_data(G, "backward_euler", 4)
    data["constraints"] = [{"kind": "symmetric", "pairs": [], "flip": ["root_joint.qx"],
                            "exclude": {"q": ["root_joint.qw"]}}]
    with pytest.raises(SpecError, match="exclude all of root_joint.qx, root_joint.qy, root_joint.qz, root_joint.qw or none"):
        load(write_problem(data))
    data["constraints"] = [{"kind": "periodic", "q": ["root_joint.qx", "root_joint.qy"]}]
    with pytest.raises(SpecError, match="repeats as one rotation"):
        load(write_problem(copy.deepcopy(data)))
