"""The ``edge_clearance`` constraint kind: its rows against the hand formula
(p_x − c_x)² + (p_z − c_z)² ≥ r² at every knot 1..N, and its refusals."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from conftest import ROBOTS

from cto.constraints import CONSTRAINTS
from cto.errors import SpecError
from cto.kinds import Context
from cto.nlp import Layout, Vars
from cto.robot import Robot
from cto.spec.parse import Where, parse_dataclass

N = 4
CONTACTS = ["foot_left", "foot_right"]
WHERE = Where("runner_step_up.yaml", "constraints[1]")


@pytest.fixture(scope="module")
def runner() -> Robot:
    return Robot(ROBOTS / "runner_point.urdf")


def build(robot: Robot, params: dict) -> tuple[Layout, object]:
    kind = CONSTRAINTS.get("edge_clearance")
    p = parse_dataclass(kind.params, params, WHERE)
    kind.validate(p, Context(robot, ["hip_left", "hip_right"], CONTACTS, N), WHERE)
    layout = Layout()
    q, v = layout.add("q", robot.nv, N + 1), layout.add("v", robot.nv, N + 1)
    u, h = layout.add("u", 2, N), layout.add("h", 1, N, lower=0.004, upper=0.008, scale=0.008)
    position = layout.add("p", 3 * len(CONTACTS), N)  # the touching points at knots 1..N
    x = Vars(q, v, u, h, {}, ca.SX(0, N), position, robot.joint_names, ["hip_left", "hip_right"], CONTACTS, layout, robot, np.array([0, 0, -9.81]))
    return layout, kind.build(x, p)


def test_rows_are_the_squared_distance_to_the_edge_at_every_knot(runner: Robot) -> None:
    layout, rows = build(runner, {"contacts": ["foot_right"], "point": [1.1, 0.2], "radius": 0.03})
    rng = np.random.default_rng(3)
    p = rng.uniform(0.9, 1.3, (6, N))
    w = layout.pack({"q": np.zeros((runner.nv, N + 1)), "v": np.zeros((runner.nv, N + 1)), "u": np.zeros((2, N)), "h": np.full((1, N), 0.008), "p": p})
    g = np.array(ca.Function("g", [layout.symbols], [rows.g])(w)).ravel()
    by_hand = (p[3] - 1.1) ** 2 + (p[5] - 0.2) ** 2  # foot_right: rows 3..5 (x, y, z), knots 1..N
    np.testing.assert_allclose(g, by_hand, rtol=1e-12)
    np.testing.assert_allclose(rows.lbg, 0.03**2)
    assert np.all(np.isinf(rows.ubg))


def test_two_contacts_give_a_row_per_contact_and_knot(runner: Robot) -> None:
    _, rows = build(runner, {"contacts": CONTACTS, "point": [1.1, 0.2], "radius": 0.03})
    assert rows.g.shape == (2 * N, 1) and rows.lbg.shape == (2 * N,)


@pytest.mark.parametrize(
    "params, message",
    [
        ({"contacts": ["foot_lef"], "point": [1.1, 0.2], "radius": 0.03}, "constraints[1].contacts[0]: 'foot_lef' is not a contact"),
        ({"contacts": [], "point": [1.1, 0.2], "radius": 0.03}, "constraints[1].contacts: expected at least one contact"),
        ({"contacts": CONTACTS, "point": [1.1, 0.2], "radius": 0.0}, "constraints[1].radius"),
    ],
)
def test_bad_parameters_are_refused_at_their_key(runner: Robot, params: dict, message: str) -> None:
    with pytest.raises(SpecError, match=message.replace("[", r"\[").replace("]", r"\]")):
        build(runner, params)
