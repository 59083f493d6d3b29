"""The planar gripper (P4, seed §4.2): model, force closure, force caps and costs on numbers;
the lift and the hit solved (slow)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pytest
import yaml
from conftest import PROBLEMS, ROBOTS

from cto.constraints import CONSTRAINTS
from cto.constraints.force_closure import edge_wrenches
from cto.costs import COSTS
from cto.errors import CtoError, SpecError
from cto.grasp import GraspSummary, grasp, object_contacts, touch_order
from cto.kinds import Context
from cto.modes import Timeline
from cto.nlp import Layout, Vars
from cto.pipeline import Plan, plan
from cto.problem import Problem, load
from cto.spec.parse import Where, parse_dataclass
from cto.symbolic import Kinematics
from cto.pinocchio_model import PinocchioModel

LIFT = PROBLEMS / "gripper_lift.yaml"
HIT = PROBLEMS / "gripper_hit.yaml"
GRASP_ANGLE = 0.34290902564265274  # rad: both fingertips on the ball with the palm on its top (robots/gripper.urdf)
WHERE = Where("gripper_lift.yaml", "constraints[1]")
GRIPPER_BALL = ["left_tip_ball", "right_tip_ball", "palm_ball"]


@pytest.fixture(scope="module")
def lift_problem() -> Problem:
    return load(LIFT)


def gripper_data(path: Path = LIFT) -> dict[str, Any]:
    data = yaml.safe_load(path.read_text())
    data["robot"]["urdf"] = str(ROBOTS / "gripper.urdf")
    return data


def grasp_q(problem: Problem, **joints: float) -> np.ndarray:
    """The user's grasp: ball on the ground at x = 0, palm on its top, fingers at GRASP_ANGLE."""
    q = {"ball_x": 0.0, "ball_z": 0.05, "ball_pitch": 0.0, "gripper_x": 0.0, "gripper_z": 0.12, "gripper_pitch": 0.0,
         "finger_left": GRASP_ANGLE, "finger_right": GRASP_ANGLE, **joints}
    return np.array([q[j] for j in problem.robot.joint_names])


# --- the model -----------------------------------------------------------------------------------


def test_gripper_has_five_actuated_joints_and_seven_contacts(lift_problem: Problem) -> None:
    robot = lift_problem.robot
    assert robot.joint_names == ["ball_x", "ball_z", "ball_pitch", "gripper_x", "gripper_z", "gripper_pitch",
                                 "finger_left", "finger_right"]
    assert lift_problem.actuator_names == ["gripper_x", "gripper_z", "gripper_pitch", "finger_left", "finger_right"]
    assert robot.total_mass == pytest.approx(0.5, abs=1e-12)
    assert len(lift_problem.contact_names) == 7
    gripper, ground = object_contacts(lift_problem, "ball")
    assert gripper == GRIPPER_BALL and ground == ["ball_ground"]
    assert [j.effort for j in robot.joints[:3]] == [0.0, 0.0, 0.0]  # the ball is unactuated


def test_grasp_state_touches_the_ball_30_degrees_below_its_equator(lift_problem: Problem) -> None:
    """The URDF comment's grasp, by pinocchio and the geometries' numpy references."""
    m = PinocchioModel(lift_problem)
    m.at(grasp_q(lift_problem))
    names = lift_problem.contact_names
    gaps = {name: m.contact(i).phi for i, name in enumerate(names)}
    for name in ("left_tip_ball", "right_tip_ball", "palm_ball", "ball_ground"):
        assert abs(gaps[name]) < 1e-9, name
    assert min(gaps[n] for n in ("left_tip_ground", "right_tip_ground", "palm_ground")) > 0.02
    for name, side in (("left_tip_ball", -1.0), ("right_tip_ball", 1.0)):
        s = m.contact(names.index(name))
        n, p = s.normal, s.point
        below = np.degrees(np.arctan2(0.05 - p[2], side * p[0]))
        assert below == pytest.approx(30.45, abs=0.01)
        np.testing.assert_allclose(n, (p - [0.0, 0.0, 0.05]) / 0.05, atol=1e-9)  # outward normal of the ball


def test_contact_between_two_moving_bodies_is_equal_and_opposite(lift_problem: Problem) -> None:
    """The generalized force of a fingertip-on-ball force f is +f on the gripper's base, −f on the
    ball's, and the moments of f about each body's origin on their pitch joints."""
    robot = lift_problem.robot
    q, v = ca.SX.sym("q", robot.nq), ca.SX.sym("v", robot.nv)
    f = ca.SX.sym("f", 3)
    kin = Kinematics(robot, q, v)
    c = lift_problem.contacts[lift_problem.contact_names.index("left_tip_ball")]
    frame = c.geometry.frame(kin, c.spec, c.surface)
    tau = ca.Function("tau", [q, v, f], [ca.gradient(ca.dot(frame.rel_velocity, f), v), frame.point])
    rng = np.random.default_rng(2)
    j = robot.joint_index
    for _ in range(5):
        qk = grasp_q(lift_problem, ball_pitch=rng.uniform(-3, 3))
        fk = rng.normal(size=3) * [1, 0, 1]
        t, p = (np.array(a).ravel() for a in tau(qk, rng.normal(size=robot.nv), fk))
        np.testing.assert_allclose([t[j["gripper_x"]], t[j["gripper_z"]]], fk[[0, 2]], atol=1e-12)
        np.testing.assert_allclose([t[j["ball_x"]], t[j["ball_z"]]], -fk[[0, 2]], atol=1e-12)
        assert t[j["ball_pitch"]] == pytest.approx(-moment_y(p - [0.0, 0.0, 0.05], fk), abs=1e-12)
        assert t[j["gripper_pitch"]] == pytest.approx(moment_y(p - [0.0, 0.0, 0.12], fk), abs=1e-12)


def moment_y(r: np.ndarray, f: np.ndarray) -> float:
    """(r × f)_y: the moment about +y of a force f applied at r from the axis."""
    return float(r[2] * f[0] - r[0] * f[2])


# --- force closure on numbers --------------------------------------------------------------------


class Grasp:
    """One knot of the gripper as a symbolic trajectory, the force_closure rows built on it, and
    the smallest residual of those rows over the test-wrench variables β ≥ 0 at fixed numbers."""

    def __init__(self, problem: Problem, contacts: list[str], disturbance: float = 0.5) -> None:
        robot, nc = problem.robot, len(problem.contacts)
        layout = Layout()
        q = layout.add("q", robot.nq, 2)
        v = layout.add("v", robot.nv, 2)
        u = layout.add("u", len(problem.actuators), 1)
        cv = {var.name: layout.add(var.name, nc * var.rows, 1) for var in problem.friction.variables}
        self.vars = Vars(q, v, u, ca.SX(ca.DM([[0.05]])), cv, ca.SX(nc, 1), ca.SX(3 * nc, 1), robot.joint_names,
                         problem.actuator_names, problem.contact_names, layout, robot, problem.gravity,
                         contacts=problem.contacts, friction=problem.friction)
        params = {"object": "ball", "contacts": contacts, "window": [1, 1], "disturbance": disturbance, "torque_arm": 0.05}
        self.rows = build_kind(CONSTRAINTS, "force_closure", params, self.vars, steps=1)
        self.problem = problem

    def residual(self, q: np.ndarray, loads: dict[str, float]) -> float:
        """min over β ≥ 0 (load rows kept) of the largest |equality row| at q (both knots) and the
        given normal forces (N; the other contacts carry none)."""
        layout, rows = self.vars.layout, self.rows
        normal = np.zeros((len(self.problem.contacts), 1))
        for name, value in loads.items():
            normal[self.problem.contact_names.index(name)] = value
        fixed = {"q": np.column_stack([q, q]), "v": 0.0, "u": 0.0, "normal": normal, "friction": 0.0,
                 "slip_speed": 0.0}
        lbx, ubx = layout.pack(fixed, layout.lower()), layout.pack(fixed, layout.upper())
        eq = rows.lbg == rows.ubg
        w = layout.symbols
        g_eq, g_in = rows.g[np.flatnonzero(eq).tolist()], rows.g[np.flatnonzero(~eq).tolist()]
        s = ca.SX.sym("s")  # epigraph of the largest violation
        solver = ca.nlpsol("closure", "ipopt", {"x": ca.vertcat(w, s), "f": s, "g": ca.vertcat(g_eq - s, g_eq + s, g_in)},
                           {"print_time": False, "ipopt": {"print_level": 0, "sb": "yes", "tol": 1e-10}})
        n_eq, n_in = int(eq.sum()), int((~eq).sum())
        sol = solver(x0=np.append(layout.pack(fixed), 1.0), lbx=np.append(lbx, 0.0), ubx=np.append(ubx, np.inf),
                     lbg=np.concatenate([np.full(n_eq, -np.inf), np.zeros(n_eq), np.full(n_in, -np.inf)]),
                     ubg=np.concatenate([np.zeros(n_eq), np.full(n_eq, np.inf), rows.ubg[~eq]]))
        assert solver.stats()["success"], solver.stats()["return_status"]
        return float(sol["f"])


def build_kind(registry: Any, kind: str, params: dict[str, Any], x: Vars, steps: int) -> Any:
    k = registry.get(kind)
    p = parse_dataclass(k.params, params, WHERE)
    k.validate(p, Context(x.robot, x.actuator_names, x.contact_names, steps), WHERE)
    return k.build(replace(x, entry=kind), p)  # as the transcription scopes an entry


def test_force_closure_accepts_the_three_point_grasp(lift_problem: Problem) -> None:
    g = Grasp(lift_problem, GRIPPER_BALL)
    assert g.residual(grasp_q(lift_problem), dict.fromkeys(GRIPPER_BALL, 2.0)) < 1e-7


def test_force_closure_rejects_a_one_finger_grasp(lift_problem: Problem) -> None:
    """One loaded fingertip spans a pointed 2D cone: no β ≥ 0 produces ±e_x, ±e_z and ±e_τ,
    however hard it presses; the other listed contacts touch but carry no force."""
    q = grasp_q(lift_problem)
    for contacts in (["left_tip_ball"], GRIPPER_BALL):
        g = Grasp(lift_problem, contacts)
        for force in (2.0, 1e3):
            assert g.residual(q, {"left_tip_ball": force}) > 0.5, (contacts, force)


def test_force_closure_needs_the_present_load_to_cover_the_disturbance(lift_problem: Problem) -> None:
    """Resisting a 0.025 N m twist takes friction: Σ μ λ r ≥ δ r, so Σ λ ≥ δ / μ = 0.83 N."""
    g = Grasp(lift_problem, GRIPPER_BALL)
    q = grasp_q(lift_problem)
    assert g.residual(q, dict.fromkeys(GRIPPER_BALL, 0.2)) > 1e-2
    assert g.residual(q, dict.fromkeys(GRIPPER_BALL, 2.0)) < 1e-7


@pytest.mark.parametrize(("mu", "closed"), [(0.5, False), (0.8, True)])
def test_two_fingertips_close_only_if_their_line_is_inside_both_cones(
    mu: float, closed: bool, write_problem: Callable
) -> None:
    """The fingertips touch 30.45° below the equator: the line between them makes that angle with
    both normals, inside the cones for μ = 0.8 (38.7°), outside for μ = 0.5 (26.6°)."""
    data = gripper_data()
    for c in data["contacts"]:
        if c["name"] in GRIPPER_BALL:
            c["friction"] = mu
    problem = load(write_problem(data))
    g = Grasp(problem, ["left_tip_ball", "right_tip_ball"])
    r = g.residual(grasp_q(problem), {"left_tip_ball": 20.0, "right_tip_ball": 20.0})
    assert (r < 1e-7) == closed, r


def test_edge_wrenches_of_antipodal_contacts_by_hand() -> None:
    """Contacts at (∓r, 0) of a unit ball with normals pointing out: forces on the ball
    (±1, μ e) per unit normal force, torques about the centre −r f_z (left) and +r f_z (right)."""
    r, mu = 0.5, 0.3
    points = ca.DM([[-r, r], [0, 0], [0, 0]])
    normals = ca.DM([[-1, 1], [0, 0], [0, 0]])
    W = np.array(edge_wrenches(points, normals, ca.DM.zeros(3), np.array([mu, mu]), np.array([-1.0, -1.0]), 1.0))
    t_left, t_right = np.cross([0, 1, 0], [-1, 0, 0]), np.cross([0, 1, 0], [1, 0, 0])  # tangents ŷ × n
    expected = []
    for sx, t in ((1.0, t_left), (-1.0, t_right)):
        for e in (1.0, -1.0):
            f = np.array([sx, 0.0, 0.0]) - e * mu * t
            p = np.array([-sx * r, 0.0, 0.0])
            expected.append([f[0], f[2], p[2] * f[0] - p[0] * f[2]])
    np.testing.assert_allclose(W, np.array(expected).T, atol=1e-15)


@pytest.mark.parametrize(
    ("params", "key_path", "message"),
    [
        ({"object": "bal"}, "constraints[1].object", "'bal' is not a link of gripper"),
        ({"contacts": ["left_tip"]}, "constraints[1].contacts[0]", "'left_tip' is not a contact"),
        ({"contacts": ["palm_ball", "palm_ball"]}, "constraints[1].contacts[1]", "duplicate contact 'palm_ball'"),
        ({"window": [7, 5]}, "constraints[1].window", "ends before it starts"),
        ({"window": [5, 21]}, "constraints[1].window[1]", "must be a knot 1..20, got 21"),
        ({"disturbance": 0.0}, "constraints[1].disturbance", ">"),
    ],
)
def test_bad_force_closure_is_rejected_with_its_key_path(
    params: dict[str, Any], key_path: str, message: str, write_problem: Callable
) -> None:
    data = gripper_data()
    data["constraints"][1].update(params)
    with pytest.raises(SpecError) as e:
        load(write_problem(data, "gripper_lift.yaml"))
    assert e.value.key_path.startswith(key_path) and message in e.value.message, str(e.value)


def test_force_closure_on_a_contact_that_misses_the_object_is_an_error(lift_problem: Problem) -> None:
    with pytest.raises(CtoError, match="'left_tip_ground' does not touch 'ball'"):
        Grasp(lift_problem, ["left_tip_ground"])


# --- force cap and contact-force cost --------------------------------------------------------------


def random_trajectory(problem: Problem, steps: int = 4) -> tuple[Vars, dict[str, np.ndarray]]:
    robot, nc = problem.robot, len(problem.contacts)
    layout = Layout()
    h = layout.add("h", 1, steps, lower=0.01, upper=0.1, scale=0.05)
    q, v = layout.add("q", robot.nq, steps + 1), layout.add("v", robot.nv, steps + 1)
    u = layout.add("u", len(problem.actuators), steps)
    cv = {var.name: layout.add(var.name, nc * var.rows, steps, scale=4.9) for var in problem.friction.variables}
    x = Vars(q, v, u, h, cv, ca.SX(nc, steps), ca.SX(3 * nc, steps), robot.joint_names, problem.actuator_names,
             problem.contact_names, layout, robot, problem.gravity, contacts=problem.contacts, friction=problem.friction)
    rng = np.random.default_rng(4)
    values = {"h": rng.uniform(0.01, 0.1, (1, steps)), **{name: rng.uniform(0, 5, (sym.shape[0], steps)) for name, sym in cv.items()}}
    return x, values


def evaluate(x: Vars, expr: ca.SX, values: dict[str, np.ndarray]) -> np.ndarray:
    return np.array(ca.Function("e", [x.layout.symbols], [expr])(x.layout.pack(values))).ravel()


@pytest.mark.parametrize("component", ["normal", "total"])
def test_contact_force_cost_by_hand(component: str, lift_problem: Problem) -> None:
    x, values = random_trajectory(lift_problem)
    params = {"weight": 0.3, "contacts": ["palm_ball", "left_tip_ball"], "component": component}
    term = build_kind(COSTS, "contact_force", params, x, steps=4)
    rows = [lift_problem.contact_names.index(c) for c in ("palm_ball", "left_tip_ball")]
    squared = values["normal"][rows] ** 2
    if component == "total":
        lam_pos, lam_neg = np.split(values["friction"], 2)  # λ⁺, λ⁻ of contact i in rows i, nc + i
        squared = squared + (lam_pos - lam_neg)[rows] ** 2
    expected = 0.3 * np.sum(values["h"] * squared.sum(axis=0))
    assert evaluate(x, term.value, values)[0] == pytest.approx(expected, rel=1e-12)
    assert term.rows is None


def test_force_cap_rows_are_the_normal_forces_over_the_cap(lift_problem: Problem) -> None:
    x, values = random_trajectory(lift_problem)
    rows = build_kind(CONSTRAINTS, "force_cap", {"contacts": ["right_tip_ball"], "cap": 2.5, "knots": [2, 4]}, x, steps=4)
    i = lift_problem.contact_names.index("right_tip_ball")
    np.testing.assert_allclose(evaluate(x, rows.g, values), values["normal"][i, [1, 3]] / 2.5, rtol=1e-12)
    assert np.all(rows.lbg == -np.inf) and np.all(rows.ubg == 1.0)
    # each row is one decision variable: a bound in all but name
    assert ca.jacobian(rows.g, x.layout.symbols).nnz() == 2


# --- the analysis ----------------------------------------------------------------------------------


def test_touch_order_groups_contacts_that_close_in_the_same_step() -> None:
    t = np.arange(6) * 0.1
    tl = Timeline(t=t, contacts={"a": ["open", "open", "stick", "stick", "open"], "b": ["open", "slide+", "open", "open", "open"],
                                 "c": ["open", "open", "stick", "open", "open"], "d": ["open"] * 5}, limits={})
    order = touch_order(tl, ["a", "b", "c", "d"])
    assert [(o.contact, o.step, o.time) for o in order] == [("b", 2, 0.1), ("a", 3, 0.2), ("c", 3, 0.2)]
    summary = GraspSummary(order, [], {}, False, 0.0)
    assert summary.first_touch() == [["b"], ["a", "c"]]


# --- the lift and the hit (slow) ---------------------------------------------------------------------


@pytest.fixture(scope="module")
def lift() -> Plan:
    return plan(LIFT)


def _failing(r) -> list[str]:
    return [c["name"] for c in r.physical if not c["ok"]]


@pytest.mark.slow
def test_lift_is_solved_to_the_benchmark_tolerances(lift: Plan) -> None:
    """Ipopt converges and the residuals hold; under the seed's position-level condition (the
    discrete gradient does not converge here) the contacts do positive work, and the verdict
    says so; and the body check (issue 23) finds the left finger's rod through the ball (35 mm,
    the contact is its tip only): the plan is solved_unphysical for these two reasons."""
    r = lift.result
    assert r.stages[-1].success and r.residuals is not None and r.residuals.worst() <= 1e-6
    assert r.status == "solved_unphysical"
    assert _failing(r) == ["floor work beyond the relaxation", "a link through a surface"]


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="position condition: the contacts do 0.73 J of positive work (actuators 1.25 J)")
def test_lift_is_physical(lift: Plan) -> None:
    assert lift.result.status == "solved"


@pytest.mark.slow
def test_lift_reaches_the_goal_carried_by_the_gripper(lift: Plan) -> None:
    r, p = lift.result, lift.problem
    np.testing.assert_allclose(r.q[[r.joint("ball_x"), r.joint("ball_z")], -1], [0.10, 0.20], atol=1e-8)
    np.testing.assert_allclose(r.v[:, -1], 0.0, atol=1e-8)
    ball_ground = r.contact_names.index("ball_ground")
    assert r.gap[ball_ground, -1] == pytest.approx(0.15, abs=1e-8)  # off the ground at the end
    g = grasp(p, r, lift.timeline, "ball")
    assert g.rise == pytest.approx(0.15, abs=1e-8)
    assert g.lifted_steps == list(range(g.lifted_steps[0], r.N + 1)) and len(g.lifted_steps) >= 5  # lifted once, for good
    assert g.carried
    # while lifted, only the fingertips (and the palm) touch the ball, and they carry its weight
    for k in g.lifted_steps:
        assert {"left_tip_ball", "right_tip_ball"} <= set(g.supports[k])
    for c in ("left_tip_ground", "right_tip_ground", "palm_ground"):
        assert all(m == "open" for m in lift.timeline.contacts[c][g.lifted_steps[0] - 1 :])


@pytest.mark.slow
def test_lift_mode_timeline_shows_the_touch_order(lift: Plan) -> None:
    """Nobody said in which order to touch the ball: both fingertips close on it before it
    leaves the ground, and it leaves the ground once."""
    g = grasp(lift.problem, lift.result, lift.timeline, "ball")
    touched = {t.contact: t.step for t in g.touch_order}
    lift_off = g.lifted_steps[0]
    assert {"left_tip_ball", "right_tip_ball"} <= set(touched)  # both fingertips close on the ball...
    assert max(touched["left_tip_ball"], touched["right_tip_ball"]) < lift_off  # ...before it leaves the ground
    assert lift.timeline.sequence("ball_ground") == ["stick", "open"]


@pytest.mark.slow
def test_lift_respects_the_force_caps(lift: Plan) -> None:
    r = lift.result
    ball = [r.contact_names.index(c) for c in GRIPPER_BALL]
    floor = [r.contact_names.index(c) for c in ("left_tip_ground", "right_tip_ground", "palm_ground")]
    assert np.max(r.normal_force[ball]) <= 8.0 + 1e-6
    assert np.max(r.normal_force[floor]) <= 0.5 + 1e-6
    assert np.max(r.normal_force[ball]) >= 8.0 - 1e-6  # the cap is active: without it the lift-off squeeze is 22 N


@pytest.mark.slow
def test_hit_strikes_the_ball_into_the_air(lift: Plan) -> None:
    """Only the initial state and the ball's final height: the gripper bats the ball up with its
    palm, and at the end it is in flight at 0.20 m, touching nothing, not carried."""
    p = plan(HIT)
    r = p.result
    # under the position-level condition the palm's push does positive work, and the verdict says so
    assert r.stages[-1].success and r.residuals is not None and r.residuals.worst() <= 1e-6
    assert r.status == "solved_unphysical" and "floor work beyond the relaxation" in _failing(r)
    assert r.energy["contact_normal_excess"] > 0.5 * (r.energy["actuator_positive"] - r.energy["actuator_negative"])
    assert r.q[r.joint("ball_z"), -1] == pytest.approx(0.20, abs=1e-8)
    g = grasp(p.problem, r, p.timeline, "ball")
    assert not g.carried and g.supports[r.N] == []
    assert any(not g.supports[k] for k in g.lifted_steps)  # ballistic flight
    assert np.hypot(r.v[r.joint("ball_x"), -1], r.v[r.joint("ball_z"), -1]) > 1.0
    assert r.objective < 0.5 * lift.result.objective  # much cheaper than carrying it
