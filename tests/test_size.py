"""The size guard: a problem too large to build is refused, quickly, before it is built."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import pytest
import yaml
from conftest import PROBLEMS, ROBOTS, brick_data
from typer.testing import CliRunner

import cto.pipeline  # noqa: F401  (imported up front: the time measured is the refusal's, not the imports')
from cto.cli import app
from cto.problem import load
from cto.size import MAX_VARIABLES, MAX_VARIABLES_ENV, estimate, max_variables
from cto.transcription import transcribe

runner = CliRunner()


@pytest.mark.parametrize("name", ["brick.yaml", "walker.yaml", "finger.toml", "gripper_lift.yaml"])
def test_the_estimate_is_a_lower_bound_within_a_third_of_the_built_nlp(name: str) -> None:
    problem = load(PROBLEMS / name)
    built = transcribe(problem).sizes["variables"]
    guess = estimate(problem).variables
    assert 0.67 * built <= guess <= built, (guess, built)


def test_the_brick_estimate_is_exact() -> None:
    problem = load(PROBLEMS / "brick.yaml")
    assert estimate(problem).variables == transcribe(problem).sizes["variables"] == 786


def _walker(write_problem: Callable, steps: int) -> Path:
    data = yaml.safe_load((PROBLEMS / "walker.yaml").read_text())
    data["robot"]["urdf"] = str(ROBOTS / "walker.urdf")
    data["horizon"]["steps"] = steps
    return write_problem(data, "long.yaml")


@pytest.mark.parametrize("command", ["solve", "check"])
def test_steps_100000_are_refused_in_well_under_a_second(
    command: str, tmp_path: Path, write_problem: Callable, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv(MAX_VARIABLES_ENV, raising=False)
    path = _walker(write_problem, 100_000)
    start = time.perf_counter()
    r = runner.invoke(app, [command, str(path), *(["-o", str(tmp_path / "out.mcap")] if command == "solve" else [])])
    seconds = time.perf_counter() - start
    assert r.exit_code == 2, r.output
    [line] = r.output.strip().splitlines()
    assert line.startswith("error: long.yaml: horizon.steps: 100000 steps give at least ")
    assert f"more than the limit of {MAX_VARIABLES:,}" in line and "--max-variables" in line and MAX_VARIABLES_ENV in line
    assert seconds < 0.5, seconds
    assert not (tmp_path / "out.mcap").exists()


def test_the_limit_is_raised_or_lowered_by_option_or_environment(
    write_problem: Callable, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = write_problem(brick_data())  # 786 variables
    assert runner.invoke(app, ["check", str(path), "--max-variables", "785"]).exit_code == 2
    assert runner.invoke(app, ["check", str(path), "--max-variables", "786"]).exit_code == 0
    monkeypatch.setenv(MAX_VARIABLES_ENV, "700")
    r = runner.invoke(app, ["check", str(path)])
    assert r.exit_code == 2 and "limit of 700" in r.output
    assert runner.invoke(app, ["check", str(path), "--max-variables", "1000"]).exit_code == 0  # the option wins
    monkeypatch.setenv(MAX_VARIABLES_ENV, "many")
    r = runner.invoke(app, ["check", str(path)])
    assert r.exit_code == 2 and r.output == f"error: {MAX_VARIABLES_ENV}='many': expected a whole number of variables\n"


def test_max_variables_defaults(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(MAX_VARIABLES_ENV, raising=False)
    assert max_variables() == MAX_VARIABLES and max_variables(10) == 10
    monkeypatch.setenv(MAX_VARIABLES_ENV, "1_000_000")
    assert max_variables() == 1_000_000
