"""Walker solves (long: marked slow, run in CI): physics residuals, and is it walking?"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import PROBLEMS
from running import assert_solved_and_physical

from cto.gait import gait
from cto.pipeline import Plan, plan

FEET = {"left": ["toe_left", "heel_left"], "right": ["toe_right", "heel_right"]}
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def step() -> Plan:
    return plan(PROBLEMS / "walker_step.yaml")


def test_walker_from_the_step_guess_is_solved(step: Plan) -> None:
    r = step.result
    assert r.status == "solved", r.residuals
    assert r.residuals is not None and r.residuals.worst() <= 1e-6


def test_walker_from_the_step_guess_walks(step: Plan) -> None:
    """One foot in stance while the other swings clear, then swaps: with the half-gait mirror,
    each foot is both on the ground and in the air; no foot slides."""
    g = gait(step.result, step.timeline, FEET)
    assert g.stride >= 0.30 - 1e-9
    assert g.alternates()
    assert g.flight == 0.0
    assert g.sliding_steps == 0
    assert min(g.swing_clearance.values()) > 0.0
    assert g.swing_clearance["left"] > 0.005  # the swinging foot lifts more than 5 mm
    assert step.result.gait.stance == {"foot_left": g.stance["left"], "foot_right": g.stance["right"]}  # as printed


def test_walker_energy_books_balance(step: Plan) -> None:
    """The energy audit adds up: its discretisation term is the O(h²) rest, small against the
    energy that flows (work done plus energy removed by the steps)."""
    e = step.result.energy
    flow = e.actuator_positive - e.actuator_negative + abs(e.contact_normal) + e.step_dissipation
    assert abs(e.discretisation) <= 0.2 * flow


@pytest.fixture(scope="module")
def stand() -> Plan:
    return plan(PROBLEMS / "walker.yaml")


def test_walker_from_the_stand_guess_walks_on_its_own_work(stand: Plan) -> None:
    """P3 exactly, from the straight-legged stand (no mode schedule, both feet down in the
    guess), under the discrete-gradient contact condition: alternating single support, no
    flight, no loaded foot slides, the floor does no work, and the discretisation creates no
    energy beyond 5 % of the gross actuator work."""
    r = stand.result
    assert r.status == "solved", (r.residuals, r.verdict)
    g = gait(r, stand.timeline, FEET)
    assert g.stride >= 0.30 - 1e-9
    assert g.alternates() and g.single_support >= 0.9
    assert g.flight == 0.0
    assert min(g.swing_clearance.values()) > 0.0
    # no foot slides while it bears weight (a light touch may brush the floor)
    weight = stand.problem.robot.total_mass * 9.81
    for i, c in enumerate(r.contact_names):
        for k, mode in enumerate(stand.timeline.contacts[c], start=1):
            if mode.startswith("slide"):
                assert r.normal_force[i, k - 1] < 0.05 * weight, (c, k)
    e = r.energy
    gross = e.actuator_positive - e.actuator_negative
    assert e.contact_normal_excess <= 0.01 * gross
    assert abs(e.contact_normal) <= 0.01 * gross
    assert e.discretisation <= 0.05 * gross  # no energy from the discretisation


def test_the_seeds_position_condition_hops_on_floor_work(write_problem) -> None:
    """The same problem under the seed's position-level condition: the optimum takes its energy
    from the floor, and the verdict says so."""
    import yaml

    data = yaml.safe_load((PROBLEMS / "walker.yaml").read_text())
    data["robot"]["urdf"] = str(PROBLEMS.parent / "robots" / "walker.urdf")
    data["dynamics"]["contact_condition"] = "position"
    r = plan(write_problem(data, "walker_position.yaml")).result
    e = r.energy
    assert r.status == "solved_unphysical"
    assert e.contact_normal_excess > e.actuator_positive - e.actuator_negative
    assert not r.verdict.check("floor work beyond the relaxation").ok


def test_no_foot_is_ever_supported_over_the_gap() -> None:
    """walker_gap.yaml: the floor is missing for 0.25 < x < 0.36 m. Every closed contact lies on
    the floor, and the landing heel touches down beyond the gap."""
    p = plan(PROBLEMS / "walker_gap.yaml")
    r, tl = p.result, p.timeline
    assert r.status == "solved", r.residuals
    for i, contact in enumerate(r.contact_names):
        for k, mode in enumerate(tl.contacts[contact], start=1):
            if mode != "open":
                x = r.contact_point[i, 0, k]
                assert not 0.25 < x < 0.36, f"{contact} supported over the gap at knot {k} (x = {x:.3f} m)"
    heel = r.contact_names.index("heel_left")
    assert tl.contacts["heel_left"][-1] != "open" and r.contact_point[heel, 0, -1] >= 0.37 - 1e-9
    assert gait(r, tl, FEET).alternates()


@pytest.fixture(scope="module", params=["walker_walk.yaml", "walker_walk_incline.yaml"])
def walk(request: pytest.FixtureRequest) -> Plan:
    return plan(PROBLEMS / request.param)


def test_told_to_walk_the_walker_alternates_single_support_with_its_feet_swung_clear(walk: Plan) -> None:
    """walker_walk.yaml (P3 with support, swing_clearance, duty_factor and slip_work) and the
    same on a 5° incline, judged from the arrays: some foot carries λ_load at every interval (no
    flight); a foot is loaded or has toe and heel 2 cm up; each foot swings 2 cm up for a fifth
    of the half gait while the other stands; a loaded foot does not slide; every verdict check
    holds; on the incline the walker climbs (the audit's potential change is m g Δz)."""
    r = walk.result
    assert_solved_and_physical(r)
    load = 0.05 * walk.problem.robot.total_mass * 9.81 * (1 - 1e-6)
    h = np.diff(r.t)
    rows = {side: [r.contact_names.index(c) for c in names] for side, names in FEET.items()}
    feet_load = {side: r.normal_force[idx].sum(axis=0) for side, idx in rows.items()}  # intervals 1..N
    up = {side: r.gap[idx, 1:].min(axis=0) >= 0.02 - 1e-7 for side, idx in rows.items()}  # their end knots
    loaded = {side: feet_load[side] >= load for side in FEET}
    assert np.all(loaded["left"] | loaded["right"])
    for side in FEET:
        assert np.all(loaded[side] | up[side]), side
        other = "right" if side == "left" else "left"
        swinging = up[side] & loaded[other]
        assert h[swinging].sum() >= 0.2 * r.t[-1] - 1e-7, side
    single = loaded["left"] ^ loaded["right"]
    assert h[single].sum() >= 0.3 * r.t[-1]
    slip = r.extras["slip_speed"]
    for side, idx in rows.items():
        for i in idx:
            stance = r.normal_force[i] >= load
            assert np.sum(h[stance] * slip[i, stance]) <= 0.01, r.contact_names[i]  # ≤ 1 cm of loaded slip
    if walk.problem.name == "walker_walk_incline":
        rise = r.q[r.joint_names.index("base_z"), -1] - r.q[r.joint_names.index("base_z"), 0]
        assert rise == pytest.approx(0.30 * np.tan(np.radians(5.0)), abs=1e-7)
        m = walk.problem.robot.total_mass
        assert r.energy.potential_change == pytest.approx(m * 9.81 * rise, rel=1e-6)
