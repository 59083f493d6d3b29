"""problems/hopper.yaml: the one-legged spring hopper hops — judged from the arrays, not from
cto's gait summary: flight phases with the foot 3 cm up, the centre of mass falling at g in
flight (pinocchio's CoM acceleration J_c a + J̇_c v, the scheme's own), the foot planted in
stance, the period closed, and every verdict check holding."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from conftest import PROBLEMS
from running import assert_solved_and_physical

from cto.pipeline import Plan, plan

pytestmark = pytest.mark.slow  # one solve, ~8 s


@pytest.fixture(scope="module")
def hop() -> Plan:
    return plan(PROBLEMS / "hopper.yaml")


def test_the_hop_is_solved_and_physical(hop: Plan) -> None:
    assert_solved_and_physical(hop.result)


def test_the_foot_is_loaded_or_three_centimetres_up_and_flies_a_third_of_the_period(hop: Plan) -> None:
    r = hop.result
    load = 0.05 * 3.5 * 9.81 * (1 - 1e-6)  # swing_clearance's default: 5 % of the weight (3.5 kg)
    normal, gap, h = r.normal_force[0], r.gap[0, 1:], np.diff(r.t)  # intervals 1..N and their end knots
    loaded = normal >= load
    assert np.all(loaded | (gap >= 0.03 - 1e-7)), np.c_[normal, gap]
    flight = normal <= 1e-6
    assert np.sum(h[gap >= 0.03 - 1e-7]) >= 0.3 * r.t[-1] - 1e-7  # duty_factor at_most 0.7
    assert np.any(flight) and np.any(loaded)


def test_in_flight_the_centre_of_mass_falls_at_g(hop: Plan) -> None:
    """Backward Euler's momentum balance at knot k, with no contact force: the CoM acceleration
    J_c(q_k) (v_k − v_{k−1}) / h_k + J̇_c(q_k, v_k) v_k is g, whatever the hip, the knee and its
    spring do (internal forces)."""
    r = hop.result
    robot = hop.problem.robot
    model = robot.model
    data = model.createData()
    flying = [k for k in range(1, len(r.t)) if r.normal_force[0, k - 1] <= 1e-9]
    assert len(flying) >= 5
    for k in flying:
        h = r.t[k] - r.t[k - 1]
        q, v = robot.to_pinocchio_q(r.q[:, k]), r.v[:, k]
        pin.centerOfMass(model, data, q, v, (r.v[:, k] - r.v[:, k - 1]) / h)
        np.testing.assert_allclose(data.acom[0][[0, 2]], [0.0, -9.81], atol=1e-4)


def test_the_planted_foot_does_not_slide_and_the_period_closes(hop: Plan) -> None:
    """Under stance load (more than swing_clearance's λ_load) the foot sticks: γ = 0, and its
    touching point moves only as the 15 mm foot sphere rolls (under 2 mm a step). The foot comes
    down from 3 cm in one step, and the knots that touch down carry exactly λ_load and skid
    (measured: two steps, 2.0 cm in all, 0.03 J of friction work): at most 3 cm."""
    r = hop.result
    load = 0.05 * 3.5 * 9.81
    x = r.contact_point[0, 0, :]  # the foot's touching point x at knots 0..N
    dx = np.abs(np.diff(x))  # over intervals 1..N
    normal, slip = r.normal_force[0], r.extras["slip_speed"][0]
    stance = normal > 1.01 * load
    assert np.all(slip[stance] <= 1e-6) and np.all(dx[stance] <= 2e-3)
    touch_down = (normal > 1e-6) & ~stance
    assert dx[touch_down].sum() <= 0.03
    names = r.joint_names
    for name in ("base_z", "hip", "knee"):
        i = names.index(name)
        assert abs(r.q[i, -1] - r.q[i, 0]) <= 1e-6
    assert r.q[names.index("base_x"), -1] - r.q[names.index("base_x"), 0] >= 0.30 - 1e-9
    np.testing.assert_allclose(r.v[:, -1], r.v[:, 0], atol=1e-6)


def test_without_the_gait_terms_the_same_file_has_no_physical_hop() -> None:
    """The file less swing_clearance and duty_factor: measured, one push, then the leg swings
    back through the floor in the air (the shank 0.61 m deep, ``solved_unphysical``); the
    terms keep the foot either loaded or 3 cm up, which keeps the leg above the floor."""
    from cto.problem import compile_problem
    from cto.spec import load_problem
    from cto.spec.load import read_data

    path = PROBLEMS / "hopper.yaml"
    data = read_data(path)[1]
    data["constraints"] = [c for c in data["constraints"] if c["kind"] not in ("swing_clearance", "duty_factor")]
    r = plan(compile_problem(load_problem(path, data))).result
    assert r.status != "solved"
