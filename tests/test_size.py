"""The size guard: a problem too large to build is refused, quickly, before it is built."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import casadi as ca
import pytest
import yaml
from conftest import PROBLEMS, ROBOTS, brick_data, shipped_problems
from typer.testing import CliRunner

import cto.pipeline  # noqa: F401  (imported up front, so its transcribe can be replaced)
from cto.cli import app
from cto.problem import load
from cto.size import (
    BASE_BYTES,
    GB,
    MAX_MEMORY_ENV,
    MAX_VARIABLES,
    MAX_VARIABLES_ENV,
    MEMORY_SHARE,
    estimate,
    machine_memory,
    max_memory,
    max_variables,
)
from cto.spec.load import read_data
from cto.transcription import transcribe

runner = CliRunner()
MEMORY_FACTOR = 2.2  # cto/size.py's claims
FINGER_FACTOR = 2.6  # ... and its one exception, a surface carried by a link (601 to 704 MB measured, 283 estimated)


@pytest.mark.parametrize("name", shipped_problems())
def test_the_estimate_is_a_lower_bound_within_a_third_of_the_built_nlp(name: str) -> None:
    problem = load(PROBLEMS / name)
    built = transcribe(problem).sizes["variables"]
    guess = estimate(problem).variables
    assert 0.67 * built <= guess <= built, (guess, built)


@pytest.mark.parametrize("name", shipped_problems())
def test_the_nonzero_estimates_are_within_their_factor_of_what_ipopt_is_given(name: str) -> None:
    """Against the structural sparsity of the built NLP's Jacobian and Lagrangian Hessian (upper
    triangle, as Ipopt is given it), kinds' rows included: the estimate counts from dimensions only."""
    problem = load(PROBLEMS / name)
    nlp = transcribe(problem)
    jacobian = ca.jacobian_sparsity(nlp.g, nlp.x).nnz()
    lam_f, lam_g = ca.SX.sym("lam_f"), ca.SX.sym("lam_g", nlp.g.shape[0])
    gradient = ca.gradient(lam_f * nlp.f + ca.dot(lam_g, nlp.g), nlp.x)
    hessian = ca.triu(ca.jacobian_sparsity(gradient, nlp.x)).nnz()
    size = estimate(problem)
    assert 0.7 * jacobian <= size.jacobian <= 1.3 * jacobian, (size, jacobian)
    assert 0.7 * hessian <= size.hessian <= 1.6 * hessian, (size, hessian)


def test_the_brick_estimate_is_exact() -> None:
    problem = load(PROBLEMS / "brick.yaml")
    assert estimate(problem).variables == transcribe(problem).sizes["variables"] == 786


def _walker(write_problem: Callable, steps: int) -> Path:
    data = yaml.safe_load((PROBLEMS / "walker.yaml").read_text())
    data["robot"]["urdf"] = str(ROBOTS / "walker.urdf")
    data["horizon"]["steps"] = steps
    return write_problem(data, "long.yaml")


@pytest.mark.parametrize("command", ["solve", "check"])
def test_steps_100000_are_refused_before_the_build(
    command: str, tmp_path: Path, write_problem: Callable, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv(MAX_VARIABLES_ENV, raising=False)
    path = _walker(write_problem, 100_000)
    for module in ("cto.pipeline", "cto.transcription"):  # the refusal comes before any build
        monkeypatch.setattr(f"{module}.transcribe", _never_built)
    r = runner.invoke(app, [command, str(path), *(["-o", str(tmp_path / "out.mcap")] if command == "solve" else [])])
    assert r.exit_code == 2, r.output
    [line] = r.output.strip().splitlines()
    assert line.startswith("error: long.yaml: horizon.steps: 100000 steps give at least ")
    assert f"more than the limit of {MAX_VARIABLES:,}" in line and "--max-variables" in line and MAX_VARIABLES_ENV in line
    assert not (tmp_path / "out.mcap").exists()


def _never_built(*args: object, **kwargs: object) -> None:
    raise AssertionError("the NLP was built before the refusal")


LIMITS = {  # option, environment variable, what it expects, the estimate it bounds
    "variables": ("--max-variables", MAX_VARIABLES_ENV, "a whole number of variables", lambda size: size.variables),
    "memory": ("--max-memory", MAX_MEMORY_ENV, "a number of GB", lambda size: size.memory / GB),
}


@pytest.mark.parametrize("limit", sorted(LIMITS))
def test_the_limit_is_raised_or_lowered_by_option_or_environment(
    limit: str, write_problem: Callable, monkeypatch: pytest.MonkeyPatch
) -> None:
    option, env, expected, bounded = LIMITS[limit]
    for name in (MAX_VARIABLES_ENV, MAX_MEMORY_ENV):
        monkeypatch.delenv(name, raising=False)
    path = write_problem(brick_data())
    need = bounded(estimate(load(path)))  # 786 variables
    below, enough = (str(need - 1), str(need)) if isinstance(need, int) else (f"{0.99 * need:.6f}", f"{1.01 * need:.6f}")
    assert runner.invoke(app, ["check", str(path), option, below]).exit_code == 2
    assert runner.invoke(app, ["check", str(path), option, enough]).exit_code == 0
    monkeypatch.setenv(env, below)
    r = runner.invoke(app, ["check", str(path)])
    assert r.exit_code == 2 and "more than the limit of" in r.output
    assert runner.invoke(app, ["check", str(path), option, enough]).exit_code == 0  # the option wins
    monkeypatch.setenv(env, "many")
    r = runner.invoke(app, ["check", str(path)])
    assert r.exit_code == 2 and r.output == f"error: {env}='many': expected {expected}\n"


def test_max_variables_defaults(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(MAX_VARIABLES_ENV, raising=False)
    assert max_variables() == MAX_VARIABLES and max_variables(10) == 10
    monkeypatch.setenv(MAX_VARIABLES_ENV, "1_000_000")
    assert max_variables() == 1_000_000


def test_the_memory_refusal_is_one_line_with_the_estimate_and_how_to_raise_the_limit(
    write_problem: Callable,
) -> None:
    path = write_problem(brick_data())
    need = estimate(load(path)).memory / GB
    r = runner.invoke(app, ["check", str(path), "--max-memory", f"{need / 2:.4f}"])
    assert r.exit_code == 2, r.output
    [line] = r.output.strip().splitlines()
    assert line.startswith(f"error: problem.yaml: horizon.steps: 20 steps need about {need:.1f} GB to solve (at least 786 variables, ")
    assert line.endswith(f"more than the limit of {need / 2:.1f} GB (raise it with --max-memory or {MAX_MEMORY_ENV}, in GB, or use fewer steps)")


def test_the_default_memory_limit_is_a_share_of_this_machine(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(MAX_MEMORY_ENV, raising=False)
    physical = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    assert 0 < machine_memory() <= physical
    assert max_memory() == pytest.approx(MEMORY_SHARE * machine_memory())
    assert max_memory(2.5) == 2.5 * GB
    monkeypatch.setenv(MAX_MEMORY_ENV, "16")
    assert max_memory() == 16 * GB


def test_more_steps_need_more_memory_in_proportion(write_problem: Callable) -> None:
    """The model is affine in N: twice the steps, twice the part above the fixed base."""
    small, large = (estimate(load(_walker(write_problem, steps))) for steps in (30, 60))
    assert 2 * small.memory - large.memory == pytest.approx(BASE_BYTES, abs=1)
    assert large.jacobian + large.hessian > 1.95 * (small.jacobian + small.hessian)


# A forked child's ru_maxrss counts the parent's pages it shares until it execs: forked from a
# pytest process grown to ~1 GB by earlier solves, a solve of ~0.6 GB read 0.99 GB. So a small
# interpreter forks the solve and reports its peak.
_MEASURE = (
    "import os, subprocess, sys\n"
    "child = subprocess.Popen(sys.argv[1:], stdout=subprocess.DEVNULL)\n"
    "_, status, usage = os.wait4(child.pid, 0)\n"
    "print(os.waitstatus_to_exitcode(status), usage.ru_maxrss)"
)


def _peak_megabytes(command: list[str], log: Path) -> float:
    """Peak resident memory of ``cto COMMAND`` (``ru_maxrss``, KiB on Linux), forked by a small process."""
    with log.open("w") as stderr:
        run = subprocess.run(
            [sys.executable, "-c", _MEASURE, sys.executable, "-m", "cto.cli", *command],
            stdout=subprocess.PIPE, stderr=stderr, text=True, check=True,
        )
    code, kib = (int(v) for v in run.stdout.split())
    assert code in (0, 1), log.read_text()
    return kib * 1024 / 1e6


@pytest.mark.slow
@pytest.mark.skipif(sys.platform != "linux", reason="ru_maxrss is in KiB on Linux")
@pytest.mark.parametrize(("name", "steps", "factor"), [("brick.yaml", 300, MEMORY_FACTOR), ("finger.toml", 250, FINGER_FACTOR)])
def test_the_memory_estimate_is_within_its_factor_of_the_measured_peak(
    name: str, steps: int, factor: float, tmp_path: Path, write_problem: Callable
) -> None:
    """The brick (the model's high side) and the finger (its low side: an ellipse carried by a
    link) on ten to fifteen times their steps, one Ipopt iteration per stage (the peak is the
    symbolic derivatives' and the two Ipopt instances', before any iteration)."""
    source = PROBLEMS / name
    _, data = read_data(source)
    data["robot"]["urdf"] = str((source.parent / data["robot"]["urdf"]).resolve())
    data["horizon"]["time_step"]["h"] *= data["horizon"]["steps"] / steps
    data["horizon"]["steps"] = steps
    data.setdefault("solver", {}).setdefault("ipopt", {})["max_iter"] = 1
    path = write_problem(data, "long.yaml")
    guess = estimate(load(path)).memory / 1e6
    peak = _peak_megabytes(["solve", str(path), "-q", "-o", str(tmp_path / "out.mcap")], tmp_path / "stderr.txt")
    assert guess / factor <= peak <= guess * factor, (guess, peak)
