"""Order of the time discretisation, measured by replaying plans with the RK4 reference integrator.

The contact-free double pendulum (problems/double_pendulum.yaml) is swung up in T = 2 s at several
fixed steps h under each integrator (the file's own is midpoint); the plan's inputs u are replayed
by :func:`cto.sim.rk4.rollout` (20 RK4 sub-steps per interval, error O((h/20)⁴), negligible here).
Errors are ‖(q − q̂, v − v̂)‖∞ over both joints, rad and rad/s together. Two measures:

- open loop: RK4 from the plan's (q0, v0) under all of u; error at knot N and at the worst knot.
  The swing passes the unstable upright, which amplifies early errors many times, so for backward
  Euler this measure is not in its asymptotic range at any h we can afford (8.6, 8.8, 7.9 at
  h = 12.5, 6.25, 3.125 ms);
- defects: one interval of RK4 from every planned knot k−1 against planned knot k. Each is the
  local error, O(h^{p+1}) for a method of order p, so their sum over the T/h intervals is O(h^p):
  the global error without the amplification.

Measured here (backward Euler; defect sums 10.9, 5.80, 2.65 at h = 12.5, 6.25,
3.125 ms; midpoint 0.580, 0.141, 0.0350, open-loop final error 1.18, 0.243, 0.0596).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from conftest import PROBLEMS, ROBOTS

from cto.pipeline import plan
from cto.problem import Problem, load
from cto.result import Result
from cto.sim.rk4 import SmoothDynamics, integrate_interval, rollout
from cto.verify import TOLERANCE

T = 2.0  # s, the swing-up's duration, kept as h changes
HALVINGS = (0.0125, 0.00625, 0.003125)  # s


def pendulum_data(h: float, integrator: str) -> dict[str, Any]:
    """problems/double_pendulum.yaml with N = T/h fixed steps of h (s) and ``integrator``."""
    data = yaml.safe_load((PROBLEMS / "double_pendulum.yaml").read_text())
    data["robot"]["urdf"] = str(ROBOTS / "double_pendulum.urdf")
    data["horizon"] = {"steps": round(T / h), "time_step": {"kind": "fixed", "h": h}}
    data["dynamics"] = data.get("dynamics", {}) | {"integrator": integrator}
    return data


@dataclass(frozen=True)
class ReplayErrors:
    """RK4 replay of a plan's inputs against the plan (state errors: rad and rad/s, ∞-norm)."""

    final: float  # open loop from (q0, v0): error at knot N
    max_knot: float  # open loop: the worst knot
    defect_sum: float  # Σ_k of the one-interval errors from each planned knot
    defect_max: float  # the worst one-interval error
    max_speed: float  # max |v| of the plan, rad/s


def replay_errors(problem: Problem, result: Result) -> ReplayErrors:
    """Open-loop and one-interval RK4 replays of ``result``'s u over its steps h."""
    h = np.diff(result.t)
    q, v = rollout(problem, result.q[:, 0], result.v[:, 0], result.u, h)
    open_loop = np.max(np.abs(np.vstack([q - result.q, v - result.v])), axis=0)
    dyn = SmoothDynamics(problem)
    defects = np.zeros(h.size)
    for k in range(h.size):
        qk, vk = integrate_interval(dyn, result.q[:, k], result.v[:, k], result.u[:, k], h[k])
        defects[k] = np.max(np.abs(np.concatenate([qk - result.q[:, k + 1], vk - result.v[:, k + 1]])))
    return ReplayErrors(
        final=float(open_loop[-1]),
        max_knot=float(np.max(open_loop)),
        defect_sum=float(np.sum(defects)),
        defect_max=float(np.max(defects)),
        max_speed=float(np.max(np.abs(result.v))),
    )


def solve_and_replay(path: Path) -> tuple[Result, ReplayErrors]:
    """Plan the problem file at ``path`` and replay it; Ipopt must converge and verify's residuals hold
    (whatever a physical verdict says: these tests measure how physical a plan is)."""
    problem = load(path)
    result = plan(problem).result
    assert result.stages[-1].success and result.residuals is not None, result.status
    assert result.residuals.worst() <= TOLERANCE, result.residuals
    return result, replay_errors(problem, result)


def ratios(errors: list[float]) -> np.ndarray:
    return np.array(errors[:-1]) / np.array(errors[1:])


def test_contact_free_problem_solves() -> None:
    """The shipped file (midpoint, h = 50 ms) has no complementarity pair at all: the ε = 0 stage has
    no active set to fix (it raised IndexError)."""
    result = plan(PROBLEMS / "double_pendulum.yaml").result
    assert result.status == "solved"
    assert all(s.method == "relaxed" for s in result.stages)
    np.testing.assert_allclose(result.q[:, -1], [np.pi, 0.0], atol=1e-8)
    np.testing.assert_allclose(result.v[:, -1], [0.0, 0.0], atol=1e-8)


@pytest.mark.parametrize("h", [0.05, 0.025])
def test_backward_euler_lands_on_a_spurious_root_at_coarse_steps(h: float, write_problem: Callable) -> None:
    """At h = 50 and 25 ms the optimiser exploits a second root of the implicit step: the elbow jumps
    by 48 and 68 rad/s in one step under |u| ≤ 6 N m (one-step RK4 defects 47 and 66 rad/s, max |v|
    41 and 67), and the objective (2.94, 5.23) is below that of the fine plans (≈ 7)."""
    result, e = solve_and_replay(write_problem(pendulum_data(h, "backward_euler")))
    assert e.defect_max > 0.5 * e.max_speed, e
    assert result.objective < 6.0


def test_backward_euler_root_at_h_20ms(write_problem: Callable) -> None:
    """At h = 20 ms backward Euler does not land on an implausible root: max |v| 27.3 rad/s (the
    fine plans whip the elbow at ≈ 29 rad/s), the worst one-step defect 5.5 rad/s."""
    _, e = solve_and_replay(write_problem(pendulum_data(0.02, "backward_euler")))
    assert e.max_speed < 50.0, e
    assert e.defect_max < 0.25 * e.max_speed, e


@pytest.mark.slow
def test_backward_euler_first_order(write_problem: Callable) -> None:
    """Defect sums halve with h (measured ratios 1.88, 2.18); the open-loop error does not shrink yet."""
    errors = [solve_and_replay(write_problem(pendulum_data(h, "backward_euler"), f"be_{h}.yaml"))[1] for h in HALVINGS]
    r = ratios([e.defect_sum for e in errors])
    assert np.all((r > 1.6) & (r < 2.6)), (errors, r)


@pytest.mark.slow
def test_midpoint_second_order(write_problem: Callable) -> None:
    """Defect sums and the open-loop final error shrink 4× per halving (measured 4.10, 4.04 and 4.85, 4.07)."""
    errors = [solve_and_replay(write_problem(pendulum_data(h, "midpoint"), f"mid_{h}.yaml"))[1] for h in HALVINGS]
    r_defects = ratios([e.defect_sum for e in errors])
    r_final = ratios([e.final for e in errors])
    assert np.all((r_defects > 3.2) & (r_defects < 5.0)), (errors, r_defects)
    assert np.all((r_final > 3.2) & (r_final < 5.5)), (errors, r_final)
