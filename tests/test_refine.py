"""Mesh refinement (``solver.refine``): a coarse optimum carried to the fine grid keeps its
impulses and splits its time steps, cuts the fine grid's iterations, and ends at the fine
problem's own optimum, physical."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import brick_data

from cto.constraints.waypoint import WaypointParams
from cto.pipeline import Plan, plan
from cto.problem import load
from cto.refine import coarsen, regrid_params, remap_intervals, remap_knots, transfer
from cto.solver import Solver
from cto.timesteps import FreeCommonParams
from cto.transcription import transcribe


def brick_on(steps: int, refine: dict[str, Any] | None = None, time_step: dict[str, Any] | None = None) -> dict[str, Any]:
    """The brick over its 1 s horizon on ``steps`` steps."""
    data = brick_data()
    data["horizon"] = {"steps": steps, "time_step": time_step or {"kind": "fixed", "h": 1.0 / steps}}
    if refine is not None:
        data["solver"] = {"refine": refine}
    return data


@pytest.fixture(scope="module")
def refined_80(tmp_path_factory: pytest.TempPathFactory) -> Plan:
    path = tmp_path_factory.mktemp("refine") / "brick80.yaml"
    import yaml

    path.write_text(yaml.safe_dump(brick_on(80, {"steps": [20]})))
    return plan(path)


def test_interval_values_keep_their_integral_and_knot_values_their_line() -> None:
    rng = np.random.default_rng(7)
    s_coarse = np.linspace(0.0, 1.0, 6)
    s_fine = np.linspace(0.0, 1.0, 21)
    force = rng.uniform(0.0, 5.0, (2, 5))
    fine = remap_intervals(force, s_coarse, s_fine)
    # every coarse interval is 4 fine ones: the force is held, so each impulse is kept
    np.testing.assert_allclose(fine, np.repeat(force, 4, axis=1), atol=1e-12)
    np.testing.assert_allclose((fine * np.diff(s_fine)).sum(axis=1), (force * np.diff(s_coarse)).sum(axis=1), rtol=1e-12)
    # and back: averaging over the coarse intervals is exact
    np.testing.assert_allclose(remap_intervals(fine, s_fine, s_coarse), force, atol=1e-12)
    q = rng.normal(size=(3, 6))
    np.testing.assert_allclose(remap_knots(q, s_coarse, s_fine)[:, ::4], q, atol=1e-12)


def test_knot_indices_and_step_lengths_follow_the_grid() -> None:
    assert regrid_params(WaypointParams(knot=30, q={"x": 0.1}), 4.0, 0.25).knot == 8  # 7.5 → the nearest, 8
    assert regrid_params(WaypointParams(knot=1, q={"x": 0.1}), 4.0, 0.25).knot == 1  # a knot ≥ 1 stays ≥ 1
    assert regrid_params(WaypointParams(time=0.5, q={"x": 0.1}), 4.0, 0.25).time == 0.5  # a time is a time
    coarse = regrid_params(FreeCommonParams(h_min=0.01, h_max=0.05, guess=0.03), 4.0, 0.25)
    assert (coarse.h_min, coarse.h_max, coarse.guess) == pytest.approx((0.04, 0.2, 0.12))


def test_a_free_step_is_split_and_forces_are_held(write_problem: Callable[..., Path]) -> None:
    """The brick with one free step length: a coarse solution on 10 steps carried to 30."""
    free = {"kind": "free_common", "h_min": 0.02, "h_max": 0.2, "guess": 0.1}
    coarse = load(write_problem(brick_on(10, time_step=free), "coarse.yaml"))
    fine_step = {**free, "h_min": 0.02 / 3, "h_max": 0.2 / 3, "guess": 0.1 / 3}
    fine = load(write_problem(brick_on(30, time_step=fine_step), "fine.yaml"))
    nc, nf = transcribe(coarse), transcribe(fine)
    x, stages, _ = Solver(nc, coarse.ipopt).solve(coarse.schedule, nc.x0)
    assert stages[-1].success
    x0 = transfer(nc, x, nf, nf.x0)
    hc, hf = (np.array(n.time_steps(v)).ravel() for n, v in ((nc, x), (nf, x0)))
    np.testing.assert_allclose(hf, hc[0] / 3, rtol=1e-12)
    c, f = nc.layout.unpack(x), nf.layout.unpack(x0)
    np.testing.assert_allclose(f["q"][:, ::3], c["q"], atol=1e-12)
    held = [b.name for b in nc.layout.blocks.values() if b.cols == 10 and b.rows and b.name != "slack"]
    assert {"u", "normal"} <= set(held) and len(held) >= 4  # inputs, forces, friction, slip speeds
    for name in held:
        np.testing.assert_allclose(f[name], np.repeat(c[name], 3, axis=1), atol=1e-12)
        np.testing.assert_allclose((f[name] * hf).sum(axis=1), (c[name] * hc).sum(axis=1), rtol=1e-9, atol=1e-12)


def test_the_coarse_level_is_the_problem_on_fewer_steps(write_problem: Callable[..., Path]) -> None:
    data = brick_on(80, {"steps": [20]})
    data["constraints"] = [{"kind": "waypoint", "knot": 38, "q": {"x": 0.2}}]
    problem = load(write_problem(data))
    level = coarsen(problem, 20, transcribe(problem))
    assert level.steps == 20 and level.refine is None
    assert level.time_step[1].h == pytest.approx(0.05)
    assert level.constraints[0][1].knot == 10  # 38 / 4 = 9.5 → 10
    guess = transcribe(level).layout.unpack(transcribe(level).x0)
    np.testing.assert_allclose(guess["q"][0], np.linspace(0.0, 0.5, 21), atol=1e-12)


@pytest.mark.slow
def test_refinement_cuts_the_fine_grids_iterations_and_keeps_its_optimum(refined_80: Plan, write_problem: Callable[..., Path]) -> None:
    """Brick N = 80 refined from N = 20: solved, physical, and its fine-grid stages take fewer
    iterations than the first stage alone of the plain N = 80 solve (158 here; the whole plain
    solve takes ~1000, see the slow test below)."""
    r = refined_80.result
    assert r.status == "solved"
    assert r.verdict.ok
    coarse = [s for s in r.stages if s.method.endswith("N=20")]
    fine = [s for s in r.stages if s not in coarse]
    assert len(coarse) == 3 and all(s.success for s in coarse)
    assert fine[-1].method == "active set" and fine[-1].success
    plain = load(write_problem(brick_on(80)))
    nlp = transcribe(plain)
    _, first, _ = Solver(nlp, plain.ipopt).solve(plain.schedule[:1], nlp.x0)
    assert sum(s.iterations for s in fine) < first[0].iterations
    np.testing.assert_allclose(r.q[:, -1], [0.5, 0.05, 0.0], atol=1e-8)
    assert r.objective == pytest.approx(25.086747, rel=1e-6)  # the plain solve's (bench/scaling.py)


@pytest.mark.slow
def test_refinement_cuts_the_whole_solve(refined_80: Plan, write_problem: Callable[..., Path]) -> None:
    """Against the plain brick N = 80 (~1000 iterations, ~20 s here): fewer iterations in all, same optimum."""
    plain = plan(write_problem(brick_on(80)))
    assert plain.result.status == "solved"
    assert refined_80.result.iterations < plain.result.iterations / 3
    assert refined_80.result.objective == pytest.approx(plain.result.objective, rel=1e-6)
