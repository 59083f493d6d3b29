"""problems/runner_stride.yaml and runner_long_stride.yaml (slow): the runner over one full
stride from and to the nominal gait's start (guesses/runner_point.mcap, seed §4.4), the second
with its second foothold forced 0.14 m past the nominal's. Checked from the arrays: both boundary
states are the nominal's knot 0 (but the final base_x), both feet take a step, no foot is ever
below the floor, the floor does no work, the forced foot stands where it was sent, and the
physical verdict holds."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import PROBLEMS
from running import assert_no_floor_work, assert_nominal_boundary_states, assert_solved_and_physical

from cto.io import read_record
from cto.pipeline import Plan, plan

pytestmark = pytest.mark.slow
NAMES = ["runner_stride", "runner_long_stride"]
PLANS: dict[str, Plan] = {}


@pytest.fixture(scope="module", params=NAMES)
def run(request: pytest.FixtureRequest) -> Plan:
    if request.param not in PLANS:
        PLANS[request.param] = plan(PROBLEMS / f"{request.param}.yaml")
    return PLANS[request.param]


def test_it_is_solved_and_physical(run: Plan) -> None:
    r = run.result
    assert_solved_and_physical(r)


def test_it_starts_and_ends_in_the_nominal_gaits_start(run: Plan) -> None:
    r = run.result
    assert_nominal_boundary_states(r, read_record(PROBLEMS / "guesses" / "runner_point.mcap").result)
    x = r.joint("base_x")
    assert r.q[x, -1] - r.q[x, 0] >= 0.6 - 1e-9


def test_both_feet_step_on_the_floor_never_into_it_and_it_does_no_work(run: Plan) -> None:
    r = run.result
    weight = run.problem.robot.total_mass * 9.81
    for i, name in enumerate(r.contact_names):
        loaded = r.normal_force[i] > 0.05 * weight
        assert loaded.any() and not loaded.all(), name
    assert np.all(r.contact_point[:, 2, :] >= -1e-6)  # z of every foot at every knot (floor at z = 0)
    assert_no_floor_work(r.energy)


def test_the_long_stride_stands_on_its_forced_foothold() -> None:
    """At knot 45 the left foot is on the floor at x ≥ 1.30 m and carries weight (the force of
    the interval ending there), where the nominal stride stands it at 1.156 m."""
    if "runner_long_stride" not in PLANS:
        PLANS["runner_long_stride"] = plan(PROBLEMS / "runner_long_stride.yaml")
    r = PLANS["runner_long_stride"].result
    i = r.contact_names.index("foot_left")
    assert r.contact_point[i, 0, 45] >= 1.30 - 1e-6
    assert abs(r.contact_point[i, 2, 45]) <= 1e-3
    assert r.normal_force[i, 44] > 0.2 * PLANS["runner_long_stride"].problem.robot.total_mass * 9.81
    nominal = read_record(PROBLEMS / "guesses" / "runner_stride.mcap").result
    assert nominal.contact_point[i, 0, 45] < 1.2  # the flat stride's foothold lies short of it
