"""Shared helpers: problem files written from edited copies of the shipped examples."""

from __future__ import annotations

import copy
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
PROBLEMS = ROOT / "problems"
ROBOTS = ROOT / "robots"
SHIPPED = sorted(p.name for p in [*PROBLEMS.glob("*.yaml"), *PROBLEMS.glob("*.toml")])
# the shipped problems a per-problem test runs in the fast loop: one of each family (a planar
# block, an ellipse pushed by a finger in TOML, a fixed-base arm, a 3D free box, a walker, a
# gripper, a passive runner with springs and four-bars); the others run with `pytest -m slow`
FAST_SHIPPED = frozenset(
    {"brick.yaml", "finger.toml", "double_pendulum.yaml", "box_push.yaml", "walker_step.yaml", "gripper_hit.yaml",
     "runner_point.yaml"}
)


def shipped_problems() -> list[Any]:
    """Every shipped problem's file name as a test parameter, those outside :data:`FAST_SHIPPED`
    marked slow, so a per-problem test covers each family in the fast loop and all in CI."""
    assert FAST_SHIPPED <= set(SHIPPED), sorted(FAST_SHIPPED - set(SHIPPED))
    return [name if name in FAST_SHIPPED else pytest.param(name, marks=pytest.mark.slow) for name in SHIPPED]


def brick_data() -> dict[str, Any]:
    """problems/brick.yaml as data, with the URDF path made absolute so copies load anywhere."""
    data = yaml.safe_load((PROBLEMS / "brick.yaml").read_text())
    data["robot"]["urdf"] = str(ROBOTS / "brick.urdf")
    return data


def short_brick_data() -> dict[str, Any]:
    """:func:`brick_data` on 10 steps of 0.1 s (the same 1 s push): for tests of what is done with
    a solve (files written, batches, locks) whose claims do not depend on the horizon; it solves,
    physically, in half the brick's time."""
    data = brick_data()
    data["horizon"]["steps"], data["horizon"]["time_step"]["h"] = 10, 0.1
    return data


@pytest.fixture(scope="module")
def plans(tmp_path_factory: pytest.TempPathFactory) -> Callable[[str, dict[str, Any]], Any]:
    """``plans(key, data)``: the :class:`cto.pipeline.Plan` of problem data, solved once per test
    module under ``key`` (several tests read the same plans)."""
    from cto.pipeline import plan

    folder = tmp_path_factory.mktemp("plans")
    cache: dict[str, Any] = {}

    def run(key: str, data: dict[str, Any]) -> Any:
        if key not in cache:
            path = folder / f"{key}.yaml"
            path.write_text(yaml.safe_dump(data, sort_keys=False))
            cache[key] = plan(path)
        return cache[key]

    return run


@pytest.fixture(scope="module")
def solve(plans: Callable[[str, dict[str, Any]], Any]) -> Callable[[str, dict[str, Any]], Any]:
    """``plans`` (above), each required to be solved: for modules whose plans are all physical."""

    def run(key: str, data: dict[str, Any]) -> Any:
        p = plans(key, data)
        assert p.result.status == "solved", (p.result.status, p.result.residuals, p.result.verdict)
        return p

    return run


@pytest.fixture
def write_problem(tmp_path: Path) -> Callable[..., Path]:
    """Write a (modified) problem to ``tmp_path/name`` and return its path."""

    def write(data: dict[str, Any], name: str = "problem.yaml") -> Path:
        path = tmp_path / name
        path.write_text(yaml.safe_dump(copy.deepcopy(data), sort_keys=False))
        return path

    return write
