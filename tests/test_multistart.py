"""`solver.multistart: K`: perturbed guesses that keep the boundary, and the plan kept."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import PROBLEMS

from cto.multistart import best, perturbed, smooth_noise
from cto.nlp import time_step_columns
from cto.problem import load
from cto.result import Start
from cto.transcription import transcribe


@pytest.fixture(scope="module", params=["brick.yaml", "solo_trot.yaml"])
def built(request: pytest.FixtureRequest):
    problem = load(PROBLEMS / request.param)
    return problem, transcribe(problem)


def _start(problem, nlp, k: int) -> np.ndarray:
    return perturbed(nlp.layout, problem.robot, nlp.x0, nlp.lbx, nlp.ubx, time_step_columns(nlp.time_steps), k)


def test_start_zero_is_the_guess_and_the_others_differ_by_seed(built) -> None:
    problem, nlp = built
    assert np.array_equal(_start(problem, nlp, 0), nlp.x0)
    one, again, two = _start(problem, nlp, 1), _start(problem, nlp, 1), _start(problem, nlp, 2)
    assert np.array_equal(one, again)
    assert not np.allclose(one, nlp.x0) and not np.allclose(one, two)


def test_a_perturbed_guess_keeps_the_bounds_the_boundary_knots_and_unit_quaternions(built) -> None:
    problem, nlp = built
    x = _start(problem, nlp, 3)
    assert np.all(x >= nlp.lbx) and np.all(x <= nlp.ubx)
    q, q0 = nlp.layout.unpack(x)["q"], nlp.layout.unpack(nlp.x0)["q"]
    np.testing.assert_allclose(q[:, [0, -1]], q0[:, [0, -1]], atol=1e-12)
    fixed = time_step_columns(nlp.time_steps)
    np.testing.assert_array_equal(x[fixed], nlp.x0[fixed])
    for joint in problem.robot.joints:
        if joint.rotation_slice is not None:
            np.testing.assert_allclose(np.linalg.norm(q[joint.rotation_slice], axis=0), 1.0, atol=1e-12)


def test_smooth_noise_vanishes_at_both_ends() -> None:
    noise = smooth_noise(np.random.default_rng(0), 4, 11)
    assert noise.shape == (4, 11) and np.abs(noise[:, [0, -1]]).max() < 1e-12 and np.abs(noise).max() > 0.1


def test_the_plan_kept_is_the_best_status_then_the_lowest_objective_then_the_first_start() -> None:
    starts = [
        Start(0, "solved_unphysical", 1.0, 10, 1.0),
        Start(1, "solved", 5.0, 10, 1.0),
        Start(2, "not_converged", 0.1, 10, 1.0),
        Start(3, "solved", 2.0, 10, 1.0),
        Start(4, "solved", 2.0, 10, 1.0),
    ]
    assert best(starts) == 3
    assert best(starts[:3]) == 1
    assert best([starts[2], starts[0]]) == 1
    # one optimum reached from two starts, apart in round-off: the lower start is kept
    assert best([Start(0, "solved", 25.07620806452829, 10, 1.0), Start(1, "solved", 25.07620806451443, 10, 1.0)]) == 0


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_a_multistart_solve_keeps_the_best_of_its_starts_and_says_so(tmp_path, write_problem) -> None:
    """`cto solve` with solver.multistart: 2 (two spawned processes): the record holds both starts,
    the plan is that of the start :func:`best` picks, and the summary names it."""
    from conftest import short_brick_data
    from typer.testing import CliRunner

    from cto.cli import app
    from cto.io import read_record

    data = short_brick_data() | {"solver": {"multistart": 2}}  # 10 steps: what is kept of the starts, not the horizon
    out = tmp_path / "brick.mcap"
    r = CliRunner().invoke(app, ["solve", str(write_problem(data)), "-o", str(out)], env={"COLUMNS": "200"})
    assert r.exit_code == 0, r.output
    result = read_record(out).result
    assert [s.index for s in result.starts] == [0, 1] and result.status == "solved"
    assert result.starts[best(result.starts)].index == result.chosen_start
    assert result.objective == result.starts[result.chosen_start].objective
    assert "start 2 of 2: solved" in r.output and "2 starts (solver.multistart): this plan from start" in r.output


@pytest.mark.slow
def test_multistart_finds_a_lower_optimum_of_a_hopper_than_its_guess_alone() -> None:
    """bench/suite/hopper_hop.yaml has several local optima: its starts end at different
    objectives, and the plan kept is the lowest of those with the best status, so never worse
    than the guess alone (start 0, what a plain solve returns)."""
    from dataclasses import replace

    from conftest import ROOT

    from cto.executors import LocalPool
    from cto.pipeline import plan
    from cto.result import STATUS_RANK

    problem = replace(load(ROOT / "bench" / "suite" / "hopper_hop.yaml"), multistart=3)
    with LocalPool(1) as here:  # the starts in this process, one after another
        result = plan(problem, executor=here).result
    starts = result.starts
    assert len({round(s.objective, 6) for s in starts}) > 1, starts  # distinct local optima
    top = max(STATUS_RANK[s.status] for s in starts)
    kept = starts[result.chosen_start]
    assert STATUS_RANK[kept.status] == top and result.status == kept.status
    assert kept.objective == min(s.objective for s in starts if STATUS_RANK[s.status] == top)
    if STATUS_RANK[starts[0].status] == top:
        assert result.objective <= starts[0].objective


@pytest.mark.slow
def test_the_starts_on_a_dask_cluster_end_as_in_local_processes(tmp_path, write_problem) -> None:
    """`cto solve --scheduler`: the same starts, the same plans, as the local pool's."""
    distributed = pytest.importorskip("distributed")
    from conftest import brick_data
    from typer.testing import CliRunner

    from cto.cli import app
    from cto.io import read_record

    path = str(write_problem(brick_data() | {"solver": {"multistart": 2}}))
    local = CliRunner().invoke(app, ["solve", path, "-o", str(tmp_path / "local.mcap"), "--quiet"])
    assert local.exit_code == 0, local.output
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None) as cluster:
        dask = CliRunner().invoke(app, ["solve", path, "-o", str(tmp_path / "dask.mcap"), "--quiet", "--scheduler", cluster.scheduler_address])
    assert dask.exit_code == 0, dask.output
    a, b = read_record(tmp_path / "local.mcap").result, read_record(tmp_path / "dask.mcap").result
    assert [(s.index, s.status, s.objective, s.iterations) for s in a.starts] == [(s.index, s.status, s.objective, s.iterations) for s in b.starts]
    assert a.chosen_start == b.chosen_start and a.objective == b.objective
