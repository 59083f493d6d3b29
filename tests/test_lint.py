"""Lints (cto/lint.py): each fires on an edited copy of a shipped problem, none on the shipped ones."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml
from conftest import PROBLEMS, ROBOTS, brick_data
from typer.testing import CliRunner

from cto.cli import app
from cto.lint import LINTS, characteristic_length, lint, reference_q
from cto.problem import load

SHIPPED = sorted(p for p in PROBLEMS.iterdir() if p.suffix in (".yaml", ".toml"))


def findings(path: Path) -> dict[str, list]:
    """The findings of each lint by name, on the problem at ``path``."""
    problem = load(path)
    return {name: list(LINTS.get(name)(problem)) for name in LINTS.names()}


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_shipped_problems_have_no_findings(path: Path) -> None:
    assert lint(load(path)) == []


def test_time_step_far_from_the_natural_time_warns(write_problem) -> None:
    data = brick_data()
    problem = load(write_problem(data))
    L = characteristic_length(problem, reference_q(problem))
    assert L == pytest.approx(math.hypot(0.2, 0.1), rel=1e-9)  # the corners' diagonal
    data["horizon"]["time_step"] = {"kind": "fixed", "h": 1.0e6}
    (long,) = findings(write_problem(data))["time_scale"]
    assert long.where.key_path == "horizon.time_step" and "more than 100 ×" in long.message and not long.error
    data["horizon"]["time_step"] = {"kind": "fixed", "h": 1.0e-5}
    (short,) = findings(write_problem(data))["time_scale"]
    assert "less than 1/1000" in short.message
    data["horizon"]["time_step"] = {"kind": "free_common", "h_min": 1e-4, "h_max": 2e-4, "guess": 2e-4}
    data["horizon"]["steps"] = 5  # h ≥ T_nat / 1000 but T ≤ 1 ms against T_nat = 0.15 s
    (horizon,) = findings(write_problem(data))["time_scale"]
    assert "the horizon" in horizon.message and "less than 1/100" in horizon.message


def test_one_step_is_an_error_and_few_steps_warn(write_problem) -> None:
    data = brick_data()
    data["horizon"]["steps"] = 1
    (one,) = findings(write_problem(data))["steps"]
    assert one.error and one.where.key_path == "horizon.steps"
    data["horizon"]["steps"] = 3
    (few,) = findings(write_problem(data))["steps"]
    assert not few.error and "3 steps" in few.message


def test_start_inside_the_floor_is_an_error_only_when_fixed(write_problem) -> None:
    data = brick_data()
    data["initial"]["q"]["z"] = 0.03  # the bottom corners 2 cm inside
    deep = findings(write_problem(data))["start_inside"]
    assert [f.error for f in deep] == [True, True]
    assert "20 mm inside surface 'ground'" in deep[0].message
    # 50 µm inside: the gap residual (≤ 1e-6 m at every knot, knot 0 included) can never hold
    data["initial"]["q"]["z"] = 0.05 - 5e-5
    assert [f.error for f in findings(write_problem(data))["start_inside"]] == [True, True]
    data["initial"]["q"]["z"] = 0.05 - 5e-7  # within the residual tolerance: a rounding
    assert findings(write_problem(data))["start_inside"] == []
    data["initial"]["q"] = {"x": 0.0, "theta": 0.0}  # z free: the solver can lift it out
    assert findings(write_problem(data))["start_inside"] == []


def test_free_start_height_and_vertical_velocity_warn(write_problem) -> None:
    data = brick_data()
    data["initial"]["q"].pop("z")
    data["final"]["q"].pop("z")
    (height,) = findings(write_problem(data))["free_height"]
    assert height.where.key_path == "initial.q" and "'z'" in height.message
    data = brick_data()
    data["initial"]["v"].pop("z")
    data["final"]["v"].pop("z")
    (velocity,) = findings(write_problem(data))["free_height"]
    assert velocity.where.key_path == "initial.v"
    data["constraints"] = [{"kind": "periodic", "q": ["z"], "v": ["z"]}]  # repeated at the end: the gait's choice
    assert findings(write_problem(data))["free_height"] == []


def _pendulum(write_problem, shoulder: float, effort: float) -> Path:
    data = yaml.safe_load((PROBLEMS / "double_pendulum.yaml").read_text())
    data["robot"]["urdf"] = str(ROBOTS / Path(data["robot"]["urdf"]).name)
    data["robot"]["actuators"][0]["effort"] = effort
    data["initial"]["q"]["shoulder"] = shoulder
    data.pop("joint_limits", None)
    data["joint_limits"] = {"source": "off"}
    return write_problem(data)


def test_actuator_below_the_gravity_torque_warns(write_problem) -> None:
    horizontal = _pendulum(write_problem, math.pi / 2, 1.0)
    problem = load(horizontal)
    (weak,) = findings(horizontal)["weak_actuator"]
    assert weak.where.key_path == "robot.actuators[0].effort" and "'shoulder'" in weak.message
    assert findings(_pendulum(write_problem, 0.0, 1.0))["weak_actuator"] == []  # hanging: no torque
    assert findings(_pendulum(write_problem, math.pi / 2, 1e3))["weak_actuator"] == []
    assert problem.contacts == ()


def test_a_vertical_slider_must_carry_its_weight(write_problem) -> None:
    """The brick's z slider, actuated with less than m g = 9.81 N and without contacts."""
    data = brick_data()
    data["contacts"] = []
    data["environment"]["surfaces"] = [{"name": "ground", "kind": "plane", "point": [0, 0, 0], "normal": [0, 0, 1]}]
    data["robot"]["actuators"].append({"joint": "z", "effort": 5.0})
    (weak,) = findings(write_problem(data))["weak_actuator"]
    assert "9.81 N needed" in weak.message
    data["robot"]["actuators"][-1]["effort"] = 12.0
    assert findings(write_problem(data))["weak_actuator"] == []


def test_check_prints_warnings_and_refuses_errors(write_problem, tmp_path: Path) -> None:
    data = brick_data()
    data["horizon"]["time_step"] = {"kind": "fixed", "h": 1.0e6}
    result = CliRunner().invoke(app, ["check", str(write_problem(data))])
    assert result.exit_code == 0, result.output
    (line,) = result.stderr.splitlines()
    assert line.startswith("warning: problem.yaml: horizon.time_step: h = 1e+06 s is more than 100 ×")
    data = brick_data()
    data["initial"]["q"]["z"] = 0.0
    result = CliRunner().invoke(app, ["solve", str(write_problem(data)), "-q", "-o", str(tmp_path / "out.mcap")])
    assert result.exit_code == 2 and not (tmp_path / "out.mcap").exists()
    (line,) = result.stderr.splitlines()
    assert line.startswith("error: problem.yaml: initial.q: puts contact 'bottom_left' 50 mm inside")


def test_a_fixed_end_inside_or_just_above_a_surface(write_problem) -> None:
    """The end's gaps: inside deeper than the residual tolerance is an error (φ ≥ 0 at knot N);
    a few µm above it (a stand rounded to five digits) is a warning, since a contact there cannot
    carry load at the last knot; on the surface, or clear of it, nothing."""
    data = brick_data()
    data["final"]["q"]["z"] = 0.05 - 5e-5
    inside = findings(write_problem(data))["end_inside"]
    assert [f.error for f in inside] == [True, True] and "0.05 mm inside surface 'ground'" in inside[0].message
    data["final"]["q"]["z"] = 0.05 + 5e-7
    hovering = findings(write_problem(data))["end_hovering"]
    assert [f.error for f in hovering] == [False, False] and "0.5 µm above surface 'ground'" in hovering[0].message
    for z in (0.05, 0.06):
        data["final"]["q"]["z"] = z
        found = findings(write_problem(data))
        assert found["end_inside"] == [] and found["end_hovering"] == []
