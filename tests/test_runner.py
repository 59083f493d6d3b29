"""The FastRunner-like runner (problems/runner.yaml: 13 DOF, toes, four-bars, straps; slow): is it running?

Everything is checked from the result's arrays with hand physics and pinocchio, not with the
solver's own rows: a flight phase in which no normal force acts and the centre of mass (from
pinocchio, on the planned q) falls freely, z̈ = −g and ẍ = 0; the half gait's end is the
left↔right mirror of its start; joint-stop forces only where the knee is on its stop; the
four-bar stays closed; the strap pulls only while stretched; the floor does no work. Each check
runs on the 3 m/s gait from its standing guess and on the 5 m/s gait continued from it (the
second variant of sweeps/runner_speed.yaml: the same problem with com_velocity ≥ 5, its guess
the 3 m/s result).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
import yaml
from conftest import PROBLEMS, ROBOTS, ROOT
from running import G, assert_no_floor_work, assert_solved_and_physical, ballistic_accelerations

from cto.energy import energy_steps
from cto.io import write_record
from cto.pipeline import Plan, plan
from cto.problem import compile_problem
from cto.spec.load import load_problem, read_data

pytestmark = pytest.mark.slow
PAIRS = [
    ("hip_left", "hip_right"),
    ("knee_left", "knee_right"),
    ("ankle_left", "ankle_right"),
    ("rod_left", "rod_right"),
    ("mtp_left", "mtp_right"),
    ("toe_mid_left", "toe_mid_right"),
    ("toe_tip_left", "toe_tip_right"),
]


SPEED = 2  # constraints[2] of problems/runner.yaml: com_velocity
SPEEDS = yaml.safe_load((ROOT / "sweeps" / "runner_speed.yaml").read_text())["grid"][f"constraints[{SPEED}].min"]


@pytest.fixture(scope="module")
def cold() -> Plan:
    return plan(PROBLEMS / "runner.yaml")


@pytest.fixture(scope="module")
def faster(cold: Plan, tmp_path_factory: pytest.TempPathFactory) -> Plan:
    """The runner at ≥ 5 m/s from the 3 m/s result: the sweep's second variant, as
    ``cto batch sweeps/runner_speed.yaml`` runs it."""
    assert SPEEDS[:2] == [3.0, 5.0]
    seed = tmp_path_factory.mktemp("runner") / "runner_3.mcap"
    write_record(seed, cold.record())
    path = PROBLEMS / "runner.yaml"
    _, data = read_data(path)
    data["constraints"][SPEED]["min"] = SPEEDS[1]
    data["initial_guess"] = {"kind": "result", "file": str(seed)}
    return plan(compile_problem(load_problem(path, data)))


@pytest.fixture(scope="module", params=["cold", "faster"])
def run(request: pytest.FixtureRequest) -> Plan:
    return request.getfixturevalue(request.param)


def test_the_runner_is_solved_and_physical(run: Plan) -> None:
    r = run.result
    assert_solved_and_physical(r)


def test_it_flies_on_a_ballistic_arc(run: Plan) -> None:
    """Intervals with every normal force zero exist, and over them the CoM's second difference
    (pinocchio's centre of mass of the planned knots) is gravity alone, to 5 % of g (a first-order
    scheme: the CoM is a nonlinear function of q, so its second difference is not the momentum's)."""
    r = run.result
    weight = run.problem.robot.total_mass * G
    flight = ballistic_accelerations(r, ROBOTS / "runner.urdf", weight)
    for k, acc in flight:
        assert abs(acc[2] + G) <= 0.05 * G, (k, acc)
        assert abs(acc[0]) <= 0.05 * G, (k, acc)
    assert len(flight) >= 4


def test_the_half_gait_ends_in_its_mirror(run: Plan) -> None:
    r = run.result
    q, v = r.q, r.v
    for a, b in PAIRS:
        for x in (q, v):
            assert x[r.joint(a), -1] == pytest.approx(x[r.joint(b), 0], abs=1e-6)
            assert x[r.joint(b), -1] == pytest.approx(x[r.joint(a), 0], abs=1e-6)
    for j in ("base_z", "base_pitch"):
        assert q[r.joint(j), -1] == pytest.approx(q[r.joint(j), 0], abs=1e-6)
    x = q[r.joint("base_x")]
    asked = run.problem.file.spec.constraints[SPEED].params["min"]  # m/s
    assert asked in SPEEDS[:2]
    assert (x[-1] - x[0]) / (r.t[-1] - r.t[0]) >= asked - 1e-6  # the asked speed (m/s)
    # each foot is both loaded and in the air within the half gait
    loaded = r.normal_force > 1.0  # (contacts, N)
    for side in ("left", "right"):
        foot = np.any([loaded[i] for i, c in enumerate(r.contact_names) if c.endswith(side)], axis=0)
        assert foot.any() and not foot.all(), side


TOE_POINTS = {  # contact → (joint whose frame carries it, point in that frame, m): problems/runner.yaml
    "toe2": ("toe_mid", np.zeros(3)),
    "toe3": ("toe_tip", np.array([0.0, 0.0, -0.04])),
}


def test_the_toes_carry_load_on_the_floor(run: Plan) -> None:
    """Each foot's toe segments take part in stance: on each side a toe contact (toe2 at the
    toe_mid joint, toe3 at the tip) pushes with at least 5 % of the weight, and wherever a toe
    contact pushes (> 1 N) pinocchio puts that point on the floor (z = 0 to 1e-6 m, from the
    planned q at the knot where the interval's force acts); no toe point is below the floor."""
    r = run.result
    model = pin.buildModelFromUrdf(str(ROBOTS / "runner.urdf"))
    data = model.createData()
    weight = run.problem.robot.total_mass * G
    for side in ("left", "right"):
        peak = 0.0
        for contact, (joint, point) in TOE_POINTS.items():
            i = r.contact_names.index(f"{contact}_{side}")
            z = np.empty(r.N + 1)
            for k in range(r.N + 1):
                pin.forwardKinematics(model, data, r.q[:, k])
                z[k] = data.oMi[model.getJointId(f"{joint}_{side}")].act(point)[2]
            assert z.min() >= -1e-6, (contact, side, z.min())
            pushing = r.normal_force[i] > 1.0  # (N,), interval k acts at knot k
            assert np.all(np.abs(z[1:][pushing]) <= 1e-6), (contact, side, z[1:][pushing])
            peak = max(peak, float(r.normal_force[i].max()))
        assert peak >= 0.05 * weight, (side, peak)


def test_stops_push_only_on_the_stop_and_the_four_bar_stays_closed(run: Plan) -> None:
    r = run.result
    for i, joint in enumerate(r.limit_names):
        lower, upper = r.limit_bounds[i]
        angle = r.q[r.joint(joint), 1:]
        assert np.all((r.limit_lower[i] <= 1e-6) | (angle - lower <= 1e-6))
        assert np.all((r.limit_upper[i] <= 1e-6) | (upper - angle <= 1e-6))
    model = pin.buildModelFromUrdf(str(ROBOTS / "runner.urdf"))
    data = model.createData()
    for k in range(r.q.shape[1]):
        pin.forwardKinematics(model, data, r.q[:, k])
        for side in ("left", "right"):
            tip = data.oMi[model.getJointId(f"rod_{side}")].act(np.array([0.0, 0.0, -0.55]))
            heel = data.oMi[model.getJointId(f"ankle_{side}")].act(np.array([0.0, 0.0, 0.06]))
            assert np.linalg.norm(tip - heel) <= 1e-8, (k, side)


def test_the_strap_pulls_only_while_stretched_and_the_floor_does_no_work(run: Plan) -> None:
    r = run.result
    model = pin.buildModelFromUrdf(str(ROBOTS / "runner.urdf"))
    data = model.createData()
    for side in ("left", "right"):
        tension = np.asarray(r.extras[f"strap_{side}.tension"])[0]
        for k in range(r.N):
            pin.forwardKinematics(model, data, r.q[:, k + 1])
            a = data.oMi[model.getJointId(f"knee_{side}")].act(np.array([0.0, 0.0, -0.05]))
            b = data.oMi[model.getJointId(f"ankle_{side}")].act(np.array([0.0, 0.0, 0.06]))
            stretch = np.linalg.norm(a - b) - 0.47
            assert tension[k] >= -1e-6
            assert tension[k] == pytest.approx(max(0.0, 20000.0 * stretch), abs=1e-4)
    assert_no_floor_work(r.energy)


@pytest.fixture(scope="module")
def clutched() -> Plan:
    return plan(PROBLEMS / "runner_clutch.yaml")


def test_the_clutched_knee_holds_in_stance_and_switches_only_at_rest(clutched: Plan) -> None:
    """problems/runner_clutch.yaml: the knee springs on clutches (eqs. 41-42), from the standing
    guess with both engaged. Solved and physical; each engagement binary; engaged wherever that
    foot is loaded; every switch at a knot where the knee is at the spring's rest, so switching
    stores ½ k l² = 0 (hand: l = q_knee − 0.7). The wrap included, through the mirror
    (symmetric.passive_pairs): the step before a side's first is the other side's last, and the
    audit's switching energy at knot 0 is ½ k l(q_0)² (c_1 − c_other,N) from the arrays."""
    r, problem = clutched.result, clutched.problem
    assert_solved_and_physical(r)
    assert dict(problem.wrap) == {"knee_clutch_left": "knee_clutch_right", "knee_clutch_right": "knee_clutch_left"}
    assert all(e.initial() is None for e in problem.passive if e.switched)
    loaded = r.normal_force > 1.0  # (contacts, N)
    c = {side: np.asarray(r.extras[f"knee_clutch_{side}.engagement"])[0] for side in ("left", "right")}
    wrap = energy_steps(problem, r).switching[0]
    hand_wrap = 0.0
    for side, other in (("left", "right"), ("right", "left")):
        e = c[side]
        assert np.all((np.abs(e) <= 1e-6) | (np.abs(e - 1) <= 1e-6)), e
        foot = np.any([loaded[i] for i, name in enumerate(r.contact_names) if name.endswith(side)], axis=0)
        assert np.all(np.round(e)[foot] == 1), (side, e, foot)
        before = np.concatenate([[c[other][-1]], e[:-1]])  # the step before each step
        l = r.q[r.joint(f"knee_{side}"), :-1] - 0.7  # rad, at the knot where step k begins
        hand_wrap += (e[0] - before[0]) * 0.5 * 800.0 * l[0] ** 2
        gait = np.round(np.concatenate([e, c[other]]))  # the full gait: the next half is the mirror
        assert 0 in gait and 1 in gait, (side, gait)  # it engages and lets go: the clutch is used
        for k in np.flatnonzero(np.round(e) != np.round(before)):
            assert 0.5 * 800.0 * l[k] ** 2 <= 1e-6, (side, k, l[k])  # J
    assert wrap == pytest.approx(hand_wrap, abs=1e-12)
    assert abs(wrap) <= 1e-6
