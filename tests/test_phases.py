"""`cto solve --profile`: where the time goes, phase by phase; `--ipopt NAME=VALUE` overrides."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import PROBLEMS
from typer.testing import CliRunner

from cto.cli import app
from cto.io import read_record
from cto.phases import PHASES, Profile, profile_rows
from cto.solver import RunTimed

runner = CliRunner()


def test_phases_are_the_differences_of_the_marks_and_the_runs_are_taken_out_of_the_checks() -> None:
    clock = Profile()
    clock.startup = (0.5, 0.4)
    for name, t in (("entry", 10.0), ("building", 10.25), ("built", 11.0), ("ready", 13.0), ("planned", 20.0), ("written", 20.5)):
        clock.marks[name] = (t, t / 10)
    evaluations = {"f": 0.1, "g": 0.2, "grad_f": 0.1, "jac_g": 0.4, "hess_l": 1.2}
    clock.runs = [RunTimed(0, 3.0, 0.3, 40, evaluations, 0.5), RunTimed(1, 2.0, 0.2, 10, evaluations, 0.25)]
    data = clock.as_dict()
    assert data["wall"] == {
        "start-up": 0.5, "load": 0.25, "build": 0.75, "set-up": 2.0, "iterations": 5.0, "checks": 2.0, "write": 0.5
    }  # fmt: skip
    assert abs(data["cpu"]["checks"] - (0.7 - 0.5)) < 1e-12 and data["cpu"]["start-up"] == 0.4
    assert data["total"]["wall"] == 11.0
    its = data["iterations"]
    assert its["count"] == 50 and its["runs"] == 2 and its["evaluations"]["hess_l"] == 2.4
    assert abs(its["ipopt"] - (5.0 - 4.0 - 0.75)) < 1e-12
    labels = [row[0].strip() for row in profile_rows(data)]
    assert labels[0] == "start-up" and labels[-1] == "total" and "Ipopt itself" in labels


def test_an_interrupted_solve_leaves_its_unseen_phases_empty() -> None:
    clock = Profile()
    clock.marks = {"entry": (0.0, 0.0), "building": (1.0, 1.0)}
    wall = clock.as_dict()["wall"]
    assert wall["load"] == 1.0 and wall["build"] is None and wall["checks"] is None and wall["write"] is None
    assert all(row[1] for row in profile_rows(clock.as_dict()))


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_the_brick_profile_accounts_for_its_iterations_and_prints_every_phase(tmp_path: Path) -> None:
    out, profile = tmp_path / "brick.mcap", tmp_path / "profile.json"
    r = runner.invoke(app, ["solve", "-q", str(PROBLEMS / "brick.yaml"), "-o", str(out), "--profile", "--profile-json", str(profile)])
    assert r.exit_code == 0, r.output
    data = json.loads(profile.read_text())
    result = read_record(out).result
    assert data["iterations"]["count"] == result.iterations
    # one Ipopt run per stage here (no failed active-set attempt on the brick)
    assert data["iterations"]["runs"] == len(result.stages)
    for clock in ("wall", "cpu"):
        assert set(data[clock]) == set(PHASES)
        assert all(v is None or v >= 0 for v in data[clock].values()), data[clock]
    assert data["wall"]["iterations"] >= sum(data["iterations"]["evaluations"].values()) + data["iterations"]["callback"]
    for name in PHASES:
        assert name in r.output


def test_ipopt_options_from_the_command_line_override_the_file(tmp_path: Path) -> None:
    out = tmp_path / "brick.mcap"
    r = runner.invoke(app, ["solve", "-q", str(PROBLEMS / "brick.yaml"), "-o", str(out), "--ipopt", "max_iter=3"])
    assert r.exit_code == 1, r.output  # three iterations per stage do not solve the brick
    record = read_record(out)
    assert all(s.iterations <= 3 for s in record.result.stages)
    assert record.solver_options["max_iter"] == 3


def test_a_bad_ipopt_override_is_one_line_before_any_work(tmp_path: Path) -> None:
    for given, said in (("max_itr=5", "did you mean 'max_iter'"), ("max_iter", "expected NAME=VALUE"), ("tol=abc", "tol")):
        out = tmp_path / "brick.mcap"
        r = runner.invoke(app, ["solve", "-q", str(PROBLEMS / "brick.yaml"), "-o", str(out), "--ipopt", given])
        assert r.exit_code == 2, r.output
        assert said in r.output and len(r.output.strip().splitlines()) == 1, r.output
        assert not out.exists()
