"""problems/runner_step_down.yaml, runner_step_up.yaml and runner_ledge.yaml (slow): the
runner_point runner over two steps down and up a 20 cm step, from the nominal gait's start state
to the same state 20 cm lower or higher (seed §4.4, Figs. 9–10), and over a 12 cm gap where the
flat stride's second foothold falls (Fig. 10).
Checked from the arrays against the terrain by hand (the upper floor z = 0 for x ≤ 0.65 m, the
lower floor z = −0.2 m beyond): both boundary states are the nominal's knot 0 (the final one
shifted down, its base_x free), every foot that carries weight stands on a floor top, no foot
is ever inside a block, both floors carry the runner, the floor does no work, and the physical
verdict (replay included) holds; the climb's books pay the step's m g Δz by hand, and it leaps
(pinocchio's CoM rises over its longest flight). The gap (floor z = 0 for x ≤ 1.12 m and x ≥ 1.24 m): the flat
stride's own second foothold is in it, the plan's boundary states are the nominal's, every loaded
foot stands on a block top away from the gap, the second step lands beyond it, no foot is inside
a block, the floor does no work."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
import yaml
from conftest import PROBLEMS, ROBOTS
from running import G, assert_no_floor_work, assert_nominal_boundary_states, assert_solved_and_physical

from cto.io import read_record
from cto.pipeline import Plan, plan

pytestmark = pytest.mark.slow
RISER, DROP = 0.65, 0.2  # m: where the upper floor ends, and how far below it the lower one lies
UP_RISER, RISE = 1.1, 0.2  # m: runner_step_up's lower floor (z = 0) ends at the riser, the upper one is RISE higher


@pytest.fixture(scope="module")
def run() -> Plan:
    return plan(PROBLEMS / "runner_step_down.yaml")


def loaded(r, weight: float) -> np.ndarray:
    """(nc, N) mask of the intervals whose normal force carries more than 5 % of the weight."""
    return r.normal_force > 0.05 * weight


def floor_top(x: np.ndarray) -> np.ndarray:
    """z (m) of the floor under x: 0 on the upper floor (x ≤ RISER), −DROP beyond."""
    return np.where(x <= RISER, 0.0, -DROP)


def test_the_terrain_is_the_one_checked_here(run: Plan) -> None:
    (surface,) = yaml.safe_load(run.problem.file.text)["environment"]["surfaces"]
    blocks = sorted((b["x"][0], b["x"][1], b["top"]) for b in surface["blocks"])
    assert [(b[1], b[2]) for b in blocks] == [(RISER, 0.0), (10.0, -DROP)] and blocks[1][0] == RISER


@pytest.mark.parametrize("which", ["run", "up", "ledge"])
def test_it_is_solved_and_physical(which: str, request: pytest.FixtureRequest) -> None:
    r = request.getfixturevalue(which).result
    assert_solved_and_physical(r)


@pytest.mark.parametrize("which, rise", [("run", -DROP), ("up", RISE), ("ledge", 0.0)])
def test_it_starts_in_the_nominal_gaits_start_and_ends_in_it_as_high_as_the_floor_it_reaches(
    which: str, rise: float, request: pytest.FixtureRequest
) -> None:
    nominal = read_record(PROBLEMS / "guesses" / "runner_point.mcap").result
    assert_nominal_boundary_states(request.getfixturevalue(which).result, nominal, rise)


def test_loaded_feet_stand_on_a_floor_top_and_no_foot_is_ever_inside_the_terrain(run: Plan) -> None:
    r = run.result
    weight = run.problem.robot.total_mass * 9.81
    px, pz = r.contact_point[:, 0, :], r.contact_point[:, 2, :]  # (nc, N+1)
    # inside the upper block: x < RISER and z < 0; inside the lower one: z < −DROP (any x beyond)
    assert not np.any((px < RISER - 1e-6) & (pz < -1e-6))
    assert np.all(pz >= -DROP - 1e-6)
    on = loaded(r, weight)  # (nc, N): the force of the interval ending at knot k+1
    x_on, z_on = px[:, 1:][on], pz[:, 1:][on]
    np.testing.assert_allclose(z_on, floor_top(x_on), atol=1e-6)
    assert np.all(np.abs(x_on - RISER) > 0.02)  # on a floor, not on the step's edge
    for i, name in enumerate(r.contact_names):
        assert on[i].any() and not on[i].all(), name
    upper, lower = x_on <= RISER, x_on > RISER
    assert upper.any() and lower.any()  # the runner stands on both floors
    k_upper = np.flatnonzero(np.any(on & (px[:, 1:] <= RISER), axis=0))
    k_lower = np.flatnonzero(np.any(on & (px[:, 1:] > RISER), axis=0))
    assert k_upper.max() < k_lower.min()  # and steps down once, never back up


@pytest.mark.parametrize("which", ["run", "up", "ledge"])
def test_the_floor_does_no_work(which: str, request: pytest.FixtureRequest) -> None:
    assert_no_floor_work(request.getfixturevalue(which).result.energy)


GAP = (1.12, 1.24)  # m: runner_ledge's floor ends at GAP[0] and starts again at GAP[1], top z = 0


@pytest.fixture(scope="module")
def ledge() -> Plan:
    return plan(PROBLEMS / "runner_ledge.yaml")


def test_the_gap_is_the_one_checked_here_and_holds_the_flat_strides_second_foothold(ledge: Plan) -> None:
    (surface,) = yaml.safe_load(ledge.problem.file.text)["environment"]["surfaces"]
    blocks = sorted((b["x"][0], b["x"][1], b["top"]) for b in surface["blocks"])
    assert [(b[1], b[2]) for b in blocks] == [(GAP[0], 0.0), (10.0, 0.0)] and blocks[1][0] == GAP[1]
    flat = read_record(PROBLEMS / "guesses" / "runner_stride.mcap").result
    weight = ledge.problem.robot.total_mass * 9.81
    i = flat.contact_names.index("foot_left")
    second = loaded(flat, weight)[i] & (np.arange(flat.normal_force.shape[1]) >= flat.normal_force.shape[1] // 2)
    x = flat.contact_point[i, 0, 1:][second]
    assert second.any() and np.all((x > GAP[0]) & (x < GAP[1]))  # the nominal would stand over the gap


def test_loaded_feet_stand_on_a_block_top_and_the_second_step_lands_beyond_the_gap(ledge: Plan) -> None:
    r = ledge.result
    px, pz = r.contact_point[:, 0, :], r.contact_point[:, 2, :]  # (nc, N+1)
    solid = (px <= GAP[0] + 1e-6) | (px >= GAP[1] - 1e-6)
    assert not np.any(solid & (pz < -1e-6))  # no foot inside either block at any knot
    on = loaded(r, ledge.problem.robot.total_mass * 9.81)
    x_on, z_on = px[:, 1:][on], pz[:, 1:][on]
    np.testing.assert_allclose(z_on, 0.0, atol=1e-6)  # on a block top
    assert np.all((x_on < GAP[0] - 0.02) | (x_on > GAP[1] + 0.02))  # not over the gap nor on an edge
    i = r.contact_names.index("foot_left")
    second = on[i] & (np.arange(on.shape[1]) >= on.shape[1] // 2)
    assert second.any() and np.all(px[i, 1:][second] > GAP[1] + 0.02)  # the stride changed: beyond it


@pytest.fixture(scope="module")
def up() -> Plan:
    return plan(PROBLEMS / "runner_step_up.yaml")


def test_the_step_up_is_the_one_checked_here(up: Plan) -> None:
    (surface,) = yaml.safe_load(up.problem.file.text)["environment"]["surfaces"]
    blocks = sorted((b["x"][0], b["x"][1], b["top"]) for b in surface["blocks"])
    assert [(b[1], b[2]) for b in blocks] == [(UP_RISER, 0.0), (10.0, RISE)] and blocks[1][0] == UP_RISER


def test_the_climb_stands_on_floor_tops_and_never_inside_the_step(up: Plan) -> None:
    r = up.result
    px, pz = r.contact_point[:, 0, :], r.contact_point[:, 2, :]  # (nc, N+1)
    assert not np.any((px > UP_RISER + 1e-6) & (pz < RISE - 1e-6))  # inside the upper block
    assert np.all(pz >= -1e-6)  # nor below the lower floor
    on = loaded(r, up.problem.robot.total_mass * G)
    x_on, z_on = px[:, 1:][on], pz[:, 1:][on]
    np.testing.assert_allclose(z_on, np.where(x_on < UP_RISER, 0.0, RISE), atol=1e-6)
    assert np.all(np.abs(x_on - UP_RISER) > 0.02)  # on a floor, not on the step's edge
    k_lower = np.flatnonzero(np.any(on & (px[:, 1:] < UP_RISER), axis=0))
    k_upper = np.flatnonzero(np.any(on & (px[:, 1:] > UP_RISER), axis=0))
    assert k_lower.size and k_upper.size and k_lower.max() < k_upper.min()  # steps up once, never back down
    for i, name in enumerate(r.contact_names):  # both feet get onto the upper floor
        assert np.any(on[i] & (px[i, 1:] > UP_RISER)), name
    # no knot on the riser's face next to its corner, where the path to a top knot would cut it
    assert np.all(np.hypot(px - UP_RISER, pz - RISE)[:, 1:] >= 0.03 - 1e-6)


def test_the_climb_pays_for_its_height_and_leaps_onto_the_step(up: Plan) -> None:
    r, energy = up.result, up.result.energy
    m = up.problem.robot.total_mass
    # the end state is the start shifted 0.2 m up at the same speed: ΔPE = m g Δz, ΔKE = 0
    assert energy.potential_change == pytest.approx(m * G * RISE, rel=1e-6)
    assert abs(energy.kinetic_change) <= 1e-6 * m * G * RISE
    # what the hips put in net pays the height; the rest goes to friction, impacts and the scheme
    assert energy.actuator_positive + energy.actuator_negative >= m * G * RISE
    peak = np.max(np.abs(r.u))  # N m
    assert 150.0 < peak <= 200.0 + 1e-6  # within its hips' bound, and beyond runner_point's
    # a leap: the longest run of intervals with both feet unloaded after the first stance, over
    # which pinocchio's CoM of the planned q rises by more than half the step
    model = pin.buildModelFromUrdf(str(ROBOTS / "runner_point.urdf"))
    data = model.createData()
    com_z = np.array([pin.centerOfMass(model, data, r.q[:, k])[2] for k in range(r.N + 1)])
    free = np.all(r.normal_force < 1e-6 * m * G, axis=0)  # (N,), interval k+1 at index k
    first_stance = np.flatnonzero(~free)[0]
    runs, start = [], None
    for k in range(first_stance, r.N + 1):
        if k < r.N and free[k]:
            start = k if start is None else start
        elif start is not None:
            runs.append((start, k))  # knots start..k: intervals start+1..k unloaded
            start = None
    a, b = max(runs, key=lambda ab: ab[1] - ab[0])
    assert b - a >= 10 and com_z[b] - com_z[a] > RISE / 2, (a, b, com_z[b] - com_z[a])


