"""The ``joint_velocity`` constraint kind: one-line errors for bad input, and an active bound on the brick."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from conftest import brick_data

from cto.constraints.joint_velocity import bounds, urdf_velocity_limits
from cto.errors import SpecError
from cto.pipeline import plan
from cto.problem import load


def with_constraint(**params: Any) -> dict[str, Any]:
    data = brick_data()
    data["constraints"] = [{"kind": "joint_velocity", **params}]
    return data


BAD = {
    "both sources": ({"limits": {"x": 1.0}, "from_urdf": True}, "constraints[0]: give exactly one of 'limits'"),
    "neither source": ({}, "constraints[0]: give exactly one of 'limits'"),
    "from_urdf false": ({"from_urdf": False}, "constraints[0]: give exactly one of 'limits'"),
    "unknown joint": (
        {"limits": {"xx": 1.0}},
        "constraints[0].limits.xx: unknown joint 'xx' (did you mean 'x'? known: x, z, theta)",
    ),
    "zero limit": ({"limits": {"x": 0.0}}, "constraints[0].limits.x: must be > 0, got 0"),
    "negative limit": ({"limits": {"x": -1.0}}, "constraints[0].limits.x: must be > 0, got -1"),
    "empty limits": ({"limits": {}}, "constraints[0].limits: must not be empty"),
    "joints with limits": (
        {"limits": {"x": 1.0}, "joints": ["x"]},
        "constraints[0].joints: 'joints' only restricts 'from_urdf'",
    ),
    "unknown joint from urdf": (
        {"from_urdf": True, "joints": ["x", "thta"]},
        "constraints[0].joints[1]: unknown joint 'thta' (did you mean 'theta'?",
    ),
    "no urdf limit": (
        {"from_urdf": True, "joints": ["theta"]},
        "constraints[0].joints[0]: joint 'theta' has no finite positive URDF velocity limit; give 'limits' instead",
    ),
    "unknown key": ({"limit": {"x": 1.0}}, "constraints[0].limit: unknown key (did you mean 'limits'?"),
}


@pytest.mark.parametrize("params, message", BAD.values(), ids=BAD.keys())
def test_bad_input_is_one_line_with_key_path(params: dict, message: str, write_problem: Callable) -> None:
    with pytest.raises(SpecError) as e:
        load(write_problem(with_constraint(**params)))
    text = str(e.value)
    assert message in text, text
    assert text.startswith("problem.yaml: ")
    assert "\n" not in text


def test_from_urdf_takes_every_finite_limit(write_problem: Callable) -> None:
    problem = load(write_problem(with_constraint(from_urdf=True)))
    robot = problem.robot
    assert urdf_velocity_limits(robot) == {"x": 100.0, "z": 100.0}  # robots/brick.urdf; theta is continuous
    _, params = problem.constraints[0]
    assert bounds(params, robot) == {"x": 100.0, "z": 100.0}


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_bound_is_active_on_the_brick(write_problem: Callable) -> None:
    """Unconstrained, the brick peaks at 0.96 m/s; bounded at 0.6 m/s it still arrives, at ≤ 0.6 m/s.

    A second, looser bound on z checks that each row gets its own joint's bound at every knot."""
    free = plan(write_problem(brick_data(), "free.yaml")).result
    assert free.status == "solved"
    assert np.max(np.abs(free.v[0])) > 0.8
    bounded = plan(write_problem(with_constraint(limits={"z": 5.0, "x": 0.6}), "bounded.yaml")).result
    assert bounded.status == "solved"
    assert np.max(np.abs(bounded.v[0])) <= 0.6 + 1e-6
    assert np.max(np.abs(bounded.v[0])) >= 0.6 - 1e-6  # active: T = 1 s for 0.5 m leaves little slack
    assert bounded.objective > free.objective
