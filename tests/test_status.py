"""The status judges the plan (residuals and verdict), not Ipopt's last word; a failed solve says
why and what to try (issue 21, items 5 and 6)."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path

import pytest
from conftest import brick_data
from typer.testing import CliRunner

import cto.solver
from cto.cli import app
from cto.diagnosis import Failure, failure, next_steps, worst_rows
from cto.io import read_record
from cto.problem import load
from cto.report import plan_line
from cto.result import RESIDUAL_TOLERANCE, Result
from cto.verify import verify

runner = CliRunner()


def _exact_stages_fail(monkeypatch: pytest.MonkeyPatch, spoil_fallback: bool = False) -> None:
    """Every run at ε = 0 keeps its end point but reports Error_In_Step_Computation (the measured
    failure of an active-set stage at a point whose residuals all hold); ``spoil_fallback``: the
    relaxed fallback's end point is moved off the plan too (a failure that is one)."""
    run = cto.solver.Solver._run

    def failing(self, i, p, start, *args, **kwargs):  # noqa: ANN001, ANN202
        end, stage = run(self, i, p, start, *args, **kwargs)
        if p != 0.0:
            return end, stage
        if spoil_fallback and stage.method == "relaxed":
            end = dataclasses.replace(end, x=end.x + 0.3)
        return end, dataclasses.replace(stage, status="Error_In_Step_Computation", success=False)

    monkeypatch.setattr(cto.solver.Solver, "_run", failing)


def _solve(tmp_path: Path, path: Path, name: str = "out.mcap") -> tuple[int, str, Result]:
    out = tmp_path / name
    r = runner.invoke(app, ["solve", str(path), "-o", str(out)])
    return r.exit_code, r.output, read_record(out).result


def _as_written() -> dict:
    """The brick with its schedule run as written (no adaptation may insert a stage)."""
    data = brick_data()
    data["complementarity"]["adapt"] = False
    return data


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_an_exact_iterate_is_solved_whatever_ipopt_said(tmp_path: Path, write_problem: Callable, monkeypatch: pytest.MonkeyPatch) -> None:
    _exact_stages_fail(monkeypatch)
    path = write_problem(_as_written())
    code, output, result = _solve(tmp_path, path)
    assert code == 0, output
    assert result.status == "solved"
    assert not result.stages[-1].success and result.plan_stage == len(result.stages) - 1
    assert plan_line(result) == "from stage 4/4 (relaxed, ε = 0): residuals hold although Ipopt stopped with Error_In_Step_Computation"
    assert "Error_In_Step_Computation" in output and "why it failed" not in output
    # the physics, checked again from the file: every residual and verdict line holds
    assert verify(load(path), result, 0.0).worst() <= RESIDUAL_TOLERANCE
    assert result.verdict.ok
    assert abs(result.q[0, -1] - 0.5) < 1e-6


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_an_earlier_exact_iterate_is_kept_when_the_last_fails(tmp_path: Path, write_problem: Callable, monkeypatch: pytest.MonkeyPatch) -> None:
    _exact_stages_fail(monkeypatch, spoil_fallback=True)
    path = write_problem(_as_written())
    code, output, result = _solve(tmp_path, path)
    assert code == 0, output
    assert result.status == "solved"
    assert result.stages[result.plan_stage].method == "active set" and result.plan_stage == 2
    assert plan_line(result).startswith("from stage 3/4 (active set, ε = 0): residuals hold")
    assert verify(load(path), result, 0.0).worst() <= RESIDUAL_TOLERANCE
    shown = runner.invoke(app, ["inspect", str(tmp_path / "out.mcap")])
    assert "stage 3/4 (active set" in shown.output


def test_a_failed_iterate_stays_not_converged_and_says_why(tmp_path: Path, write_problem: Callable) -> None:
    data = brick_data()
    data["solver"] = {"ipopt": {"max_iter": 3}}
    code, output, result = _solve(tmp_path, write_problem(data))
    assert code == 1 and result.status == "not_converged"
    assert result.residuals is not None and result.residuals.worst() > RESIDUAL_TOLERANCE
    for shown in (output, runner.invoke(app, ["inspect", str(tmp_path / "out.mcap")]).output):
        assert "why it failed, and what to try" in shown
        assert "failed stage" in shown and "Maximum_Iterations_Exceeded" in shown
        assert "dynamics: momentum" in shown  # the worst rows, named per joint
        assert "raise solver.ipopt.max_iter" in shown
    found = failure(result)
    assert found is not None and found.first_failed == 1
    steps = next_steps(found)
    assert "raise solver.ipopt.max_iter (default 3000)" in steps
    # a stage before the first one that hit the cap
    assert "or add an intermediate ε stage: complementarity: {schedule: [1.0e-01, 1.0e-02, 1.0e-03, 0.0]}" in steps
    rows = worst_rows(result)
    assert rows and all(len(line) <= 72 for line in rows)
    assert any(line.startswith("dynamics: momentum ") for line in rows)


@pytest.mark.slow
def test_an_impossible_push_names_the_weak_actuator(tmp_path: Path, write_problem: Callable) -> None:
    data = brick_data()
    data["final"]["q"]["x"] = 5.0
    data["robot"]["actuators"][0]["effort"] = 1.0
    code, output, result = _solve(tmp_path, write_problem(data))
    assert code == 1 and result.status in ("not_converged", "inaccurate")
    assert result.saturated == ("u[x] (effort 1)",)
    assert "first failure" in output and "Infeasible_Problem_Detected" in output
    assert "the boundary states (initial, final) may" in output
    found = failure(result)
    assert found is not None and found.first_ipopt == "Infeasible_Problem_Detected" and found.first_parameter == 1e-2
    assert "or the actuators are too weak: raise their effort (at their limit: u[x] (effort 1))" in next_steps(found)
    kinds = {r.kind for r in result.worst_rows if r.value > RESIDUAL_TOLERANCE}
    assert kinds & {"dynamics", "complementarity", "min_gap"}


def _failure(**changes: object) -> Failure:
    base = dict(
        status="not_converged", ipopt="Error_In_Step_Computation", stage=3, stages=3, method="active set",
        parameter=0.0, first=False, previous_ok=True, schedule=(1e-2, 1e-3, 0.0), saturated=(),
        first_failed=3, first_ipopt="Error_In_Step_Computation", first_parameter=0.0,
    )
    return Failure(**(base | changes))


def test_a_failed_exact_stage_after_a_converged_relaxed_one_suggests_a_smaller_eps_or_position() -> None:
    steps = next_steps(_failure())
    assert "end the schedule with a smaller ε before 0: complementarity: {schedule: [1.0e-02, 1.0e-03, 1.0e-05, 0.0]}" in steps
    assert "or try dynamics: {contact_condition: position}" in steps
    assert not any("max_iter" in s for s in steps)


def test_restoration_failed_suggests_a_guess_from_a_coarser_solve() -> None:
    steps = next_steps(_failure(ipopt="Restoration_Failed", first_ipopt="Restoration_Failed", stage=1, first=True, previous_ok=False))
    assert "as initial_guess: {kind: result, file: coarse.mcap}" in steps


def test_a_failure_from_one_start_suggests_several_and_one_from_several_does_not() -> None:
    advice = "solve from several perturbed guesses and keep the best plan: solver: {multistart: 4}"
    assert advice in next_steps(_failure())
    assert advice not in next_steps(_failure(starts=4))


def test_a_schedule_that_stops_short_of_zero_is_told_to_end_at_zero() -> None:
    steps = next_steps(_failure(status="inaccurate", ipopt="Solve_Succeeded", parameter=1e-3, schedule=(1e-2, 1e-3), first_failed=0, first_ipopt=""))
    assert steps == ["a relaxed plan is not exact: end the schedule with 0, complementarity: {schedule: [1.0e-02, 1.0e-03, 0.0]}"]


def test_a_result_without_a_plan_stage_reads_as_the_last_stage(tmp_path: Path, write_problem: Callable) -> None:
    data = brick_data()
    data["solver"] = {"ipopt": {"max_iter": 3}}
    _, _, result = _solve(tmp_path, write_problem(data))
    old = result.to_dict()
    for key in ("plan_stage", "worst_rows", "saturated"):
        old.pop(key)
    old["residuals"].pop("constraints")
    back = Result.from_dict(old)
    assert back.plan_stats == back.stages[-1] and back.plan_stage_number == len(back.stages)
    assert back.worst_rows == () and back.residuals is not None and back.residuals.constraints == 0.0
