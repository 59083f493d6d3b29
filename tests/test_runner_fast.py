"""problems/runner_fast.yaml (slow): runner_point's toe-less runner at >= 7 m/s over a half gait of
50 steps, and the 9 m/s end of sweeps/runner_fast_speed.yaml (7 -> 8 -> 9 m/s, hips 150 -> 300 ->
450 N m, each from the slower one's result, as ``cto batch`` chains them). Checked from the arrays: the mean speed, a half gait longer than
30 steps of at most 8 ms can hold (what capped runner_point's speed), a flight phase in which
pinocchio's centre of mass falls at g with no horizontal acceleration, the mirror at the end,
each foot loaded and in the air, no floor work (normal force times the change of the gap,
friction force times slip), and the physical verdict with its replay."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import PROBLEMS, ROBOTS
from running import G, assert_solved_and_physical, ballistic_accelerations

from cto.batch import load_sweep, warm_start_rounds
from cto.io import write_record
from cto.pipeline import Plan, plan
from cto.problem import compile_problem
from cto.spec.load import load_problem, read_data

pytestmark = pytest.mark.slow
SWEEP = PROBLEMS.parent / "sweeps" / "runner_fast_speed.yaml"
PAIRS = [
    ("hip_left", "hip_right"),
    ("knee_left", "knee_right"),
    ("ankle_left", "ankle_right"),
    ("rod_left", "rod_right"),
]


@pytest.fixture(scope="module")
def fast() -> Plan:
    return plan(PROBLEMS / "runner_fast.yaml")


@pytest.fixture(scope="module")
def nine(fast: Plan, tmp_path_factory: pytest.TempPathFactory) -> Plan:
    """The sweep's 9 m/s variant, reached through its 8 m/s one; its first variant is
    runner_fast.yaml itself."""
    sweep = load_sweep(SWEEP)
    assert warm_start_rounds(sweep) == [[0], [1], [2]]  # a chain: 8 m/s from 7, 9 from 8
    assert sweep.variants[0].data == read_data(PROBLEMS / "runner_fast.yaml")[1]
    folder = tmp_path_factory.mktemp("runner_fast")
    seed = fast
    for variant in sweep.variants[1:]:
        write_record(folder / f"{variant.name}-seed.mcap", seed.record())
        data = {**variant.data, "initial_guess": {"kind": "result", "file": str(folder / f"{variant.name}-seed.mcap")}}
        seed = plan(compile_problem(load_problem(sweep.spec.problem, data)))
    return seed


@pytest.fixture(scope="module", params=["fast", "nine"])
def run(request: pytest.FixtureRequest) -> Plan:
    return request.getfixturevalue(request.param)


def test_it_is_solved_physical_and_the_replay_agrees(run: Plan) -> None:
    r = run.result
    assert_solved_and_physical(r)
    ratios = {c.name: c.value for c in r.verdict.checks if c.name.startswith("replay one-step")}
    assert len(ratios) == 2 and all(v <= 1.0 for v in ratios.values()), ratios


def test_it_runs_at_the_asked_speed_over_a_longer_half_gait(run: Plan) -> None:
    r = run.result
    x = r.q[r.joint("base_x")]
    duration = r.t[-1] - r.t[0]  # s
    asked = run.problem.file.spec.constraints[2].params["min"]  # com_velocity, m/s
    assert asked in (7.0, 9.0)
    assert (x[-1] - x[0]) / duration >= asked - 1e-6
    assert duration > 30 * 0.008  # longer than runner_point's 30 steps of h <= 8 ms can last


def test_it_flies_on_a_ballistic_arc(run: Plan) -> None:
    r = run.result
    flight = ballistic_accelerations(r, ROBOTS / "runner_point.urdf", run.problem.robot.total_mass * G)
    assert len(flight) >= 10
    for k, acc in flight:
        assert abs(acc[2] + G) <= 0.05 * G, (k, acc)
        assert abs(acc[0]) <= 0.05 * G, (k, acc)


def test_the_half_gait_ends_in_its_mirror_and_both_feet_step(run: Plan) -> None:
    r = run.result
    for a, b in PAIRS:
        for x in (r.q, r.v):
            assert x[r.joint(a), -1] == pytest.approx(x[r.joint(b), 0], abs=1e-6)
            assert x[r.joint(b), -1] == pytest.approx(x[r.joint(a), 0], abs=1e-6)
    for j in ("base_z", "base_pitch"):
        assert r.q[r.joint(j), -1] == pytest.approx(r.q[r.joint(j), 0], abs=1e-6)
    loaded = r.normal_force > 1.0  # (contacts, N), N
    for i, name in enumerate(r.contact_names):
        assert loaded[i].any() and not loaded[i].all(), name


def test_the_floor_does_no_work(run: Plan) -> None:
    """Normal work Σ_k f_n,k (φ_k+1 − φ_k) (the force of interval k times the gap's change over it)
    and friction power f_t · slip at every step, from the arrays: neither may be positive."""
    r = run.result
    gross = run.result.energy.actuator_positive - run.result.energy.actuator_negative  # J
    assert np.sum(r.normal_force * np.diff(r.gap, axis=1)) <= 1e-6 * gross
    power = np.sum(r.tangent_force * r.slip[:, :, 1:], axis=1)  # (nc, N) W
    assert np.all(power * np.diff(r.t) <= 1e-6 * gross)
