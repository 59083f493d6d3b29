"""problems/runner_step_down.yaml (slow): the runner_point runner over two steps down a 20 cm
step, from the nominal gait's start state to the same state 20 cm lower (seed §4.4, Figs. 9–10).
Checked from the arrays against the terrain by hand (the upper floor z = 0 for x ≤ 0.65 m, the
lower floor z = −0.2 m beyond): both boundary states are the nominal's knot 0 (the final one
shifted down, its base_x free), every foot that carries weight stands on a floor top, no foot
is ever inside a block, both floors carry the runner, the floor does no work, and the physical
verdict (replay included) holds."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from conftest import PROBLEMS

from cto.io import read_record
from cto.pipeline import Plan, plan

pytestmark = pytest.mark.slow
RISER, DROP = 0.65, 0.2  # m: where the upper floor ends, and how far below it the lower one lies


@pytest.fixture(scope="module")
def run() -> Plan:
    return plan(PROBLEMS / "runner_step_down.yaml")


def floor_top(x: np.ndarray) -> np.ndarray:
    """z (m) of the floor under x: 0 on the upper floor (x ≤ RISER), −DROP beyond."""
    return np.where(x <= RISER, 0.0, -DROP)


def test_the_terrain_is_the_one_checked_here(run: Plan) -> None:
    (surface,) = yaml.safe_load(run.problem.file.text)["environment"]["surfaces"]
    blocks = sorted((b["x"][0], b["x"][1], b["top"]) for b in surface["blocks"])
    assert [(b[1], b[2]) for b in blocks] == [(RISER, 0.0), (10.0, -DROP)] and blocks[1][0] == RISER


def test_it_is_solved_and_physical(run: Plan) -> None:
    r = run.result
    assert r.status == "solved", (r.residuals, r.physical)
    assert all(c["ok"] for c in r.physical)


def test_it_starts_in_the_nominal_gaits_start_and_ends_in_it_20_cm_lower(run: Plan) -> None:
    r, nominal = run.result, read_record(PROBLEMS / "guesses" / "runner_point.mcap").result
    assert r.joint_names == nominal.joint_names
    x, z = r.joint("base_x"), r.joint("base_z")
    end = nominal.q[:, 0].copy()
    end[z] -= DROP
    keep = np.arange(len(r.joint_names)) != x
    np.testing.assert_allclose(r.q[:, 0], nominal.q[:, 0], atol=1e-9)
    np.testing.assert_allclose(r.v[:, 0], nominal.v[:, 0], atol=1e-9)
    np.testing.assert_allclose(r.q[keep, -1], end[keep], atol=1e-9)
    np.testing.assert_allclose(r.v[:, -1], nominal.v[:, 0], atol=1e-9)


def test_loaded_feet_stand_on_a_floor_top_and_no_foot_is_ever_inside_the_terrain(run: Plan) -> None:
    r = run.result
    weight = run.problem.robot.total_mass * 9.81
    px, pz = r.contact_point[:, 0, :], r.contact_point[:, 2, :]  # (nc, N+1)
    # inside the upper block: x < RISER and z < 0; inside the lower one: z < −DROP (any x beyond)
    assert not np.any((px < RISER - 1e-6) & (pz < -1e-6))
    assert np.all(pz >= -DROP - 1e-6)
    loaded = r.normal_force > 0.05 * weight  # (nc, N): the force of the interval ending at knot k+1
    x_on, z_on = px[:, 1:][loaded], pz[:, 1:][loaded]
    np.testing.assert_allclose(z_on, floor_top(x_on), atol=1e-6)
    assert np.all(np.abs(x_on - RISER) > 0.02)  # on a floor, not on the step's edge
    for i, name in enumerate(r.contact_names):
        assert loaded[i].any() and not loaded[i].all(), name
    upper, lower = x_on <= RISER, x_on > RISER
    assert upper.any() and lower.any()  # the runner stands on both floors
    k_upper = np.flatnonzero(np.any(loaded & (px[:, 1:] <= RISER), axis=0))
    k_lower = np.flatnonzero(np.any(loaded & (px[:, 1:] > RISER), axis=0))
    assert k_upper.max() < k_lower.min()  # and steps down once, never back up


def test_the_floor_does_no_work(run: Plan) -> None:
    e = run.result.energy
    gross = e["actuator_positive"] - e["actuator_negative"]
    assert e["contact_normal_excess"] <= 1e-6 * gross
    assert e["friction_positive"] <= 1e-6 * gross
