"""Solved examples checked by physics: residuals, analytic answers and mode timelines."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from conftest import PROBLEMS, brick_data

from cto.complementarity import FORMS
from cto.friction import PLANAR
from cto.modes import timeline
from cto.physical import BODIES_CHECK
from cto.pipeline import Plan, plan
from cto.problem import load
from cto.solver import extract
from cto.transcription import transcribe

TESTS = Path(__file__).resolve().parent


@pytest.fixture(scope="module")
def brick() -> Plan:
    return plan(PROBLEMS / "brick.yaml")


def test_brick_is_solved_to_the_benchmark_tolerances(brick: Plan) -> None:
    r = brick.result
    assert r.status == "solved"
    assert r.residuals is not None
    assert r.residuals.dynamics <= 1e-6
    assert r.residuals.complementarity <= 1e-6
    assert r.residuals.min_gap >= -1e-6 and r.residuals.min_force >= -1e-6
    assert r.residuals.bounds <= 1e-6


def test_brick_reaches_the_final_state_and_respects_the_input_limit(brick: Plan) -> None:
    r = brick.result
    np.testing.assert_allclose(r.q[:, -1], [0.5, 0.05, 0.0], atol=1e-8)
    np.testing.assert_allclose(r.v[:, -1], 0.0, atol=1e-8)
    assert np.max(np.abs(r.u)) <= 20.0 + 1e-9


def test_brick_sticks_slides_and_sticks(brick: Plan) -> None:
    tl = brick.timeline
    for corner in ("bottom_left", "bottom_right"):
        assert tl.sequence(corner) == ["stick", "slide+", "stick"]
    for corner in ("top_left", "top_right"):
        assert tl.sequence(corner) == ["open"]


def test_brick_slides_only_when_the_push_beats_friction(brick: Plan) -> None:
    """While sliding, the net horizontal force is u − μ m g (friction on the edge of the cone)."""
    r = brick.result
    sliding = np.array([m == "slide+" for m in brick.timeline.contacts["bottom_left"]])
    friction = r.tangent_force[0, 0] + r.tangent_force[1, 0]
    np.testing.assert_allclose(friction[sliding], -0.5 * 1.0 * 9.81, rtol=1e-6)
    normal = r.normal_force[0] + r.normal_force[1]
    np.testing.assert_allclose(normal, 9.81, rtol=1e-6)


def sliding_block(v0: float, h: float, steps: int) -> dict:
    """The brick launched at v0 with no input and no cost: friction alone stops it."""
    data = brick_data()
    data["robot"]["actuators"] = []
    data["costs"] = []
    data["horizon"] = {"steps": steps, "time_step": {"kind": "fixed", "h": h}}
    data["initial"]["v"]["x"] = v0
    del data["final"]
    return data


def test_sliding_block_stops_after_v0_squared_over_2_mu_g(write_problem: Callable) -> None:
    v0, h, mu, g = 1.0, 0.01, 0.5, 9.81
    result = plan(write_problem(sliding_block(v0, h, steps=40))).result
    assert result.status == "solved"
    stop = v0**2 / (2 * mu * g)
    # backward Euler moves each step with the end-of-step speed: it falls short by at most one step
    assert stop - v0 * h <= result.q[0, -1] <= stop
    np.testing.assert_allclose(result.v[0, -1], 0.0, atol=1e-9)
    modes = timeline(result, PLANAR).contacts["bottom_left"]
    k_stop = int(np.ceil(v0 / (mu * g) / h))
    assert set(modes[: k_stop - 1]) == {"slide+"} and set(modes[k_stop:]) == {"stick"}


@pytest.mark.parametrize(
    "name",
    # finger.toml: a solve of ~4.4 s; its contact discovery is the same under no gravity, which stays fast
    [pytest.param("finger.toml", marks=pytest.mark.slow), "finger_no_gravity.toml"],
)
@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_finger_discovers_contact_and_spins_the_ellipse(name: str) -> None:
    p = plan(PROBLEMS / name)
    r = p.result
    # a finding of the body check (issue 23): the contact is the fingertip point only, and the
    # distal rod cuts a chord through the ellipse (20 mm deep) while its tip touches it; every
    # residual and every other check holds
    assert r.status == "solved_unphysical", r.residuals
    assert [c.name for c in r.verdict.failing()] == [BODIES_CHECK]
    tip = r.contact_names.index("fingertip")
    # the guess rests 1.2 cm above the ellipse with no force: contact is nowhere in it
    guess = extract(p.problem, p.nlp, p.nlp.x0, [], status="guess")
    assert np.all(guess.gap[tip] > 0.01) and np.all(guess.normal_force[tip] == 0.0)
    assert set(timeline(guess, p.problem.friction).contacts["fingertip"]) == {"open"}
    # the plan starts there (the initial state is fixed), then closes the gap and pushes
    assert r.gap[tip, 0] == pytest.approx(guess.gap[tip, 0]) and r.gap[tip, 0] > 0.01
    touching = [k for k in range(1, r.N + 1) if abs(r.gap[tip, k]) < 1e-6 and r.normal_force[tip, k - 1] > 1e-3]
    assert touching, "the fingertip never touches the ellipse"
    assert p.timeline.contacts["fingertip"][touching[0] - 1] in ("stick", "slide+", "slide-")
    # from rest with u = 0 and no force, the ellipse ends spinning near the 3 rad/s target
    assert r.v[r.joint("ellipse"), -1] == pytest.approx(3.0, abs=0.1)
    assert r.costs["spin"] < 0.05 * 9.0  # doing nothing would cost T * 3² = 9


def test_yaml_and_toml_give_the_same_nlp() -> None:
    a, b = transcribe(load(PROBLEMS / "brick.yaml")), transcribe(load(TESTS / "data" / "brick.toml"))
    assert a.sizes == b.sizes
    for name in ("lbx", "ubx", "lbg", "ubg", "x0"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    rng = np.random.default_rng(3)
    fa = ca.Function("a", [a.x, a.p], [a.f, a.g])
    fb = ca.Function("b", [b.x, b.p], [b.f, b.g])
    for _ in range(3):
        x = rng.normal(size=a.x.shape[0])
        for va, vb in zip(fa(x, 1e-3), fb(x, 1e-3)):
            np.testing.assert_array_equal(np.array(va), np.array(vb))


@pytest.mark.parametrize("form", ["relaxed", "penalty"])
def test_forms_solve_a_tiny_analytic_mpcc(form: str) -> None:
    """min (x−1)² + (y−1)² s.t. 0 ≤ x ⊥ y ≥ 0: the optima are (1, 0) and (0, 1), value 1."""
    f = FORMS.get(form)
    x, y, p = ca.SX.sym("x"), ca.SX.sym("y"), ca.SX.sym("p")
    rows = f.rows(x, y, p)
    solver = ca.nlpsol("s", "ipopt", {"x": ca.vertcat(x, y), "p": p, "f": (x - 1) ** 2 + (y - 1) ** 2 + rows.objective, "g": rows.g},
                       {"print_time": False, "ipopt": {"print_level": 0, "sb": "yes", "bound_relax_factor": 1e-10}})
    z = np.array([0.6, 0.3])
    for param in f.default_schedule:
        z = np.array(solver(x0=z, p=param, lbx=0, ubx=np.inf, lbg=rows.lbg, ubg=rows.ubg)["x"]).ravel()
    assert z[0] * z[1] <= 1e-8
    assert sorted(np.round(z, 6)) == [0.0, 1.0]


def test_penalty_form_solves_the_brick(write_problem: Callable) -> None:
    data = brick_data()
    data["complementarity"] = {"form": "penalty"}
    r = plan(write_problem(data)).result
    assert r.residuals is not None and r.residuals.complementarity <= 1e-6
    assert r.status == "solved"


def test_a_previous_result_is_a_warm_initial_guess(brick: Plan, tmp_path: Path, write_problem: Callable) -> None:
    """Started from a solved brick's MCAP (all variables, forces included) with a short schedule,
    the same problem needs fewer iterations and finds the same optimum."""
    from cto.io import write_record

    first = brick  # problems/brick.yaml, solved once for the module
    write_record(tmp_path / "brick.mcap", first.record())
    data = brick_data()
    data["initial_guess"] = {"kind": "result", "file": str(tmp_path / "brick.mcap")}
    data["complementarity"]["schedule"] = [1e-3, 0.0]
    again = plan(write_problem(data)).result
    assert again.status == "solved"
    assert again.objective == pytest.approx(first.result.objective, rel=1e-6)
    assert again.iterations < first.result.iterations


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_a_result_guess_is_the_whole_trajectory_with_its_time_steps(tmp_path: Path, write_problem: Callable) -> None:
    """A brick pushed with one free time step, started again from its own result with another
    guessed step: the start is the solved trajectory itself, so every row holds there (the
    dynamics only at the result's own h, 0.05 s here against the guess's 0.04 s); under
    ``solver.warm_start`` a schedule of ε = 0 alone is the exact stage, which stays there."""
    from cto.io import write_record

    data = brick_data()
    data["horizon"]["time_step"] = {"kind": "free_common", "h_min": 0.02, "h_max": 0.05, "guess": 0.03}
    first = plan(write_problem(data, "free.yaml"))
    assert first.result.status == "solved"
    write_record(tmp_path / "free.mcap", first.record())
    h = np.diff(first.result.t)
    data["horizon"]["time_step"]["guess"] = 0.04
    data["initial_guess"] = {"kind": "result", "file": str(tmp_path / "free.mcap")}
    again = write_problem(data, "again.yaml")
    nlp = transcribe(load(again))
    np.testing.assert_allclose(np.array(nlp.time_steps(nlp.x0)).ravel(), h, rtol=1e-12)
    g = np.array(ca.Function("g", [nlp.x, nlp.p], [nlp.g])(nlp.x0, 0.0)).ravel()
    assert np.max(np.maximum(nlp.lbg - g, g - nlp.ubg)) <= 1e-6

    data["complementarity"]["schedule"] = [0.0]
    data["solver"] = {"warm_start": True}
    r = plan(write_problem(data, "warm.yaml")).result
    assert r.status == "solved" and [s.method for s in r.stages] == ["active set"]
    assert r.objective == pytest.approx(first.result.objective, rel=1e-6)
    assert r.iterations <= 10


def test_a_result_of_another_shape_is_rejected(brick: Plan, tmp_path: Path, write_problem: Callable) -> None:
    from cto.errors import CtoError
    from cto.io import write_record

    write_record(tmp_path / "brick.mcap", brick.record())
    data = brick_data()
    data["horizon"]["steps"] = 10
    data["initial_guess"] = {"kind": "result", "file": str(tmp_path / "brick.mcap")}
    with pytest.raises(CtoError, match="steps, the problem 10 .resample: true"):
        plan(write_problem(data))
