"""The stage-by-stage lift of an NLP for fatrop (bench/fatrop_lift.py, used by bench/backends.py):
same rows, same solutions."""

from __future__ import annotations

import sys

import casadi as ca
import numpy as np
import pytest
from conftest import PROBLEMS, ROOT

sys.path.insert(0, str(ROOT / "bench"))  # the lift is a bench tool: cto does not use fatrop (docs/benchmarks.md)
from fatrop_lift import LiftedSolver, NotStaged, fatrop_options, lift

from cto.problem import load
from cto.solver import IPOPT_DEFAULTS
from cto.transcription import transcribe


@pytest.fixture(scope="module")
def brick():
    problem = load(PROBLEMS / "brick.yaml")
    nlp = transcribe(problem)
    return problem, nlp, lift(nlp, problem.steps)


def test_every_variable_and_row_has_one_place(brick) -> None:
    problem, nlp, staged = brick
    n, m = nlp.x.shape[0], nlp.g.shape[0]
    assert np.array_equal(staged.source[staged.home], np.arange(n))
    assert len(set(staged.row)) == m
    assert sum(staged.nx) + sum(staged.nu) == staged.x.shape[0]
    assert sum(staged.ng) + sum(staged.nx[1:]) == staged.g.shape[0]
    # knot k's q and v live in stage k - 1 and are copied into stage k: six states per stage
    assert staged.nx == [0] + [2 * problem.robot.nq] * (problem.steps - 1)


def test_lifted_rows_are_the_original_rows_and_copies_close(brick) -> None:
    _, nlp, staged = brick
    rng = np.random.default_rng(0)
    x = nlp.x0 + 0.01 * rng.standard_normal(nlp.x0.size)
    g = np.array(ca.Function("g", [nlp.x, nlp.p], [nlp.g])(x, 1e-2)).ravel()
    lifted = np.array(ca.Function("g", [staged.x, staged.p], [staged.g])(staged.lift_x(x), 1e-2)).ravel()
    np.testing.assert_allclose(lifted[staged.row], g, rtol=0, atol=1e-12)
    gap = np.setdiff1d(np.arange(lifted.size), staged.row)
    np.testing.assert_array_equal(lifted[gap], 0.0)
    assert np.all(np.isinf(staged.lift_x(nlp.ubx, np.inf)[np.setdiff1d(np.arange(staged.x.shape[0]), staged.home)]))


def test_fatrop_accepts_the_declared_structure(brick) -> None:
    _, _, staged = brick
    # the interface refuses a Jacobian outside the declared blocks or a gap row that is not
    # x_{k+1} - F(x_k, u_k) when it is built
    LiftedSolver(staged, "fatrop_structure", "fatrop", fatrop_options(staged, {"max_iter": 1}))


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_ipopt_finds_the_same_first_stage_on_the_lifted_nlp(brick) -> None:
    problem, nlp, staged = brick
    options = {"ipopt": IPOPT_DEFAULTS}
    p = problem.schedule[0]
    zeros = {"lam_x0": np.zeros(nlp.x0.size), "lam_g0": np.zeros(nlp.g.shape[0])}
    bounds = {"lbx": nlp.lbx, "ubx": nlp.ubx, "lbg": nlp.lbg, "ubg": nlp.ubg}
    plain = ca.nlpsol("plain", "ipopt", {"x": nlp.x, "p": nlp.p, "f": nlp.f, "g": nlp.g}, {"print_time": False, **options})
    f_plain = float(plain(x0=nlp.x0, p=p, **bounds)["f"])
    lifted = LiftedSolver(staged, "lifted", "ipopt", options)
    sol = lifted(x0=nlp.x0, p=p, **bounds, **zeros)
    assert lifted.stats()["return_status"] == "Solve_Succeeded"
    assert float(sol["f"]) == pytest.approx(f_plain, rel=1e-4)
    assert sol["x"].shape == nlp.x0.shape and sol["lam_g"].shape == (nlp.g.shape[0],)


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_an_objective_over_all_stages_is_refused() -> None:
    problem = load(PROBLEMS / "walker.yaml")  # cost of transport: the work of every step over the stride
    with pytest.raises(NotStaged, match="the objective couples stage"):
        lift(transcribe(problem), problem.steps)
