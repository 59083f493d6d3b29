"""The physical verdict in the command line: status, --strict, inspect, and checks that can fail."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from test_passive import tall_box
from typer.testing import CliRunner

from cto.cli import app
from cto.energy import EnergyAudit
from cto.physical import energy_tolerance, verdict

runner = CliRunner()


@pytest.fixture(scope="module")
def tipping_files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """The tall box tipping over a corner for 0.3 s, under the seed's condition and ours."""
    import yaml

    folder = tmp_path_factory.mktemp("tipping")
    files = {}
    for condition in ("position", "discrete_gradient"):
        path = folder / f"{condition}.yaml"
        path.write_text(yaml.safe_dump(tall_box(condition, omega=2.0, steps=30)))
        files[condition] = path
    return files


@pytest.mark.slow
def test_strict_refuses_a_plan_the_floor_pushes(tipping_files: dict[str, Path], tmp_path: Path) -> None:
    out = tmp_path / "position.mcap"
    lenient = runner.invoke(app, ["solve", str(tipping_files["position"]), "-o", str(out), "--quiet"])
    assert lenient.exit_code == 0 and "solved_unphysical" in lenient.output
    strict = runner.invoke(app, ["solve", str(tipping_files["position"]), "-o", str(tmp_path / "s.mcap"), "--quiet", "--strict"])
    assert strict.exit_code == 1
    shown = runner.invoke(app, ["inspect", str(out)])
    assert shown.exit_code == 0
    assert "solved_unphysical" in shown.output and "floor work beyond the relaxation" in shown.output


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_strict_accepts_the_same_motion_under_the_discrete_gradient(tipping_files: dict[str, Path], tmp_path: Path) -> None:
    r = runner.invoke(app, ["solve", str(tipping_files["discrete_gradient"]), "-o", str(tmp_path / "dg.mcap"), "--quiet", "--strict"])
    assert r.exit_code == 0 and ": solved," in r.output


def _audit(**changes: float) -> EnergyAudit:
    """A balanced audit of 1 J of actuator work, with ``changes``."""
    base = {
        "actuator_positive": 1.0, "actuator_negative": 0.0, "kinetic_change": 0.0, "potential_change": 0.5,
        "contact_normal": 0.0, "friction": -0.4, "limits": 0.0, "step_dissipation": 0.1, "discretisation": 0.0,
        "contact_normal_excess": 0.0, "friction_positive": 0.0, "limits_positive": 0.0, "throughput": 1.5,
    }
    return EnergyAudit(**(base | changes))


@pytest.mark.parametrize(
    ("field", "value", "failing"),
    [
        ("contact_normal_excess", 0.05, "floor work beyond the relaxation"),
        ("friction_positive", 0.05, "positive friction work"),
        ("limits_positive", 0.05, "positive joint-stop work"),
        ("discretisation", 0.2, "energy from the discretisation"),
    ],
)
def test_each_energy_check_fails_on_its_own_leak(field: str, value: float, failing: str) -> None:
    g = np.array([0.0, 0.0, -9.81])
    assert verdict(10.0, g, _audit()).ok
    tol = energy_tolerance(10.0, g, _audit())
    assert tol == pytest.approx(1e-4 * 98.1 + 0.01)
    bad = verdict(10.0, g, _audit(**{field: value}))
    assert [c.name for c in bad.failing()] == [failing]


def test_a_scheme_that_loses_energy_is_reported_not_refused() -> None:
    assert verdict(10.0, np.array([0.0, 0.0, -9.81]), _audit(discretisation=-0.2)).ok


def test_replay_disagreement_fails_the_verdict() -> None:
    g = np.array([0.0, 0.0, -9.81])
    assert [c.name for c in verdict(10.0, g, _audit(), (1.5, 0.5)).failing()] == ["replay one-step position ratio"]
    assert [c.name for c in verdict(10.0, g, _audit(), (0.5, 1.5)).failing()] == ["replay one-step velocity ratio"]


def test_a_spurious_root_is_refused(write_problem: Callable[..., Path]) -> None:
    """Backward Euler at h = 0.05 s on the double pendulum's swing-up lands on a spurious root
    (the elbow jumps tens of rad/s in one step) and creates energy: the verdict refuses it."""
    import yaml
    from conftest import PROBLEMS, ROBOTS

    from cto.pipeline import plan

    data = yaml.safe_load((PROBLEMS / "double_pendulum.yaml").read_text())
    data["robot"]["urdf"] = str(ROBOTS / "double_pendulum.urdf")
    data["dynamics"]["integrator"] = "backward_euler"
    r = plan(write_problem(data, "dp.yaml")).result
    assert r.stages[-1].success and r.residuals.worst() <= 1e-6
    assert r.status == "solved_unphysical"
    assert "energy from the discretisation" in [c.name for c in r.verdict.failing()]
