"""``initial_guess: {kind: simulate}``: the guess is the LCP stepper's rollout (cto/sim/step.py).

The guess's knots are compared with stepping :class:`cto.sim.step.Simulator` directly, its
forces with the stepper's impulses / h, its inputs with what each ``inputs`` rule says; a
passive problem solved from it starts at its answer (up to the stepper's and the
transcription's schemes) and so needs few iterations.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from conftest import PROBLEMS
from test_passive import tall_box

from cto.pipeline import plan
from cto.problem import Problem, compile_problem, load
from cto.sim.step import Simulator
from cto.spec import load_problem
from cto.spec.load import read_data
from cto.transcription import transcribe


def _guess(problem: Problem) -> dict[str, np.ndarray]:
    """The physical blocks of the NLP's start vector."""
    nlp = transcribe(problem)
    return nlp.layout.unpack(nlp.x0)


def _write(data: dict[str, Any], tmp_path: Path, name: str = "p.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _pendulum(q0: dict[str, float], inputs: str, effort: float = 10.0) -> Problem:
    """problems/double_pendulum.yaml from ``q0`` at rest, with the simulate guess of ``inputs``."""
    data = copy.deepcopy(read_data(PROBLEMS / "double_pendulum.yaml")[1])
    data["initial"] = {"q": q0, "v": {"shoulder": 0.0, "elbow": 0.0}}
    for a in data["robot"]["actuators"]:
        a["effort"] = effort
    data["initial_guess"] = {"kind": "simulate", "inputs": inputs}
    return compile_problem(load_problem(PROBLEMS / "double_pendulum.yaml", data))


def test_simulate_guess_is_the_lcp_rollout(tmp_path: Path) -> None:
    """The tall box tipping over its corner: q, v at every knot as the stepper gives them from
    the initial state (1e-12), forces its impulses / h, the edge forces in the NLP's blocks."""
    data = tall_box("discrete_gradient", 2.0, 30) | {"initial_guess": {"kind": "simulate"}}
    problem = load(_write(data, tmp_path))
    guess = _guess(problem)
    sim = Simulator(problem)
    q, v = np.array([0.0, 0.2, 0.0]), np.array([0.4, 0.1, 2.0])
    h = 0.01
    loaded = 0
    for k in range(problem.steps):
        step = sim.step(q, v, np.zeros(0), h)
        assert step.ok
        q, v = step.q, step.v
        np.testing.assert_allclose(guess["q"][:, k + 1], q, rtol=0, atol=1e-12)
        np.testing.assert_allclose(guess["v"][:, k + 1], v, rtol=0, atol=1e-12)
        np.testing.assert_allclose(guess["normal"][:, k], step.normal / h, rtol=0, atol=1e-9)
        edges = np.vstack([guess["friction_0"][:, k], guess["friction_1"][:, k]])  # planar: λ⁺, λ⁻
        np.testing.assert_allclose(edges, step.edges / h, rtol=0, atol=1e-9)
        np.testing.assert_allclose(edges[0] - edges[1], step.tangent[:, 0] / h, rtol=0, atol=1e-9)
        loaded += int(np.any(step.normal > 0))
    assert loaded > 10  # the pivot carries the box: the comparison covers contact steps
    assert np.all(guess["slack"] >= 0)


def test_gravity_inputs_hold_the_pendulum_still() -> None:
    """u = g(q_0) (RNEA at zero velocity and acceleration): the pendulum stays where it starts."""
    problem = _pendulum({"shoulder": 1.0, "elbow": 0.5}, "gravity", effort=100.0)
    guess = _guess(problem)
    g = Simulator(problem).gravity(np.array([1.0, 0.5]))
    assert np.all(np.abs(g) > 0.1)
    np.testing.assert_allclose(guess["u"], np.repeat(g[:, None], problem.steps, axis=1), atol=1e-12)
    np.testing.assert_allclose(guess["q"], np.repeat([[1.0], [0.5]], problem.steps + 1, axis=1), atol=1e-9)


def test_gravity_inputs_are_clipped_to_the_effort_bounds() -> None:
    problem = _pendulum({"shoulder": 1.0, "elbow": 0.5}, "gravity", effort=0.5)
    u = _guess(problem)["u"]
    assert np.max(np.abs(u)) == pytest.approx(0.5)


def test_track_inputs_follow_the_interpolated_swing_up() -> None:
    """PD tracking of the interpolation 0 → π: bounded inputs, the rollout they drive is the
    guess (1e-12), and it ends far closer to upright than the passive rollout (which stays down)."""
    problem = _pendulum({"shoulder": 0.0, "elbow": 0.0}, "track", effort=30.0)
    guess = _guess(problem)
    assert np.max(np.abs(guess["u"])) <= 30.0 + 1e-12
    sim = Simulator(problem)
    q, v = guess["q"][:, 0], guess["v"][:, 0]
    for k in range(problem.steps):
        step = sim.step(q, v, guess["u"][:, k], 0.05)
        q, v = step.q, step.v
        np.testing.assert_allclose(guess["q"][:, k + 1], q, rtol=0, atol=1e-12)
    passive = _guess(_pendulum({"shoulder": 0.0, "elbow": 0.0}, "zero"))
    assert np.allclose(passive["q"], 0.0)
    assert abs(guess["q"][0, -1] - np.pi) < 0.3


@pytest.mark.slow
def test_passive_tipping_box_solves_from_its_simulation(tmp_path: Path) -> None:
    """The tall box tipping over its corner for 70 steps (no inputs, the answer a simulation):
    measured from the default guess 3,570 iterations (its first stage at Ipopt's 3,000 limit),
    94 s; from the simulate guess 171, 5 s, solved with every physical check holding."""
    data = tall_box("discrete_gradient", 2.0, 70) | {"initial_guess": {"kind": "simulate"}}
    p = plan(_write(data, tmp_path))
    assert p.result.status == "solved"
    assert p.result.verdict.ok, p.result.verdict
    assert p.result.iterations <= 250
    assert p.result.q[2, -1] > 0.5  # it did tip over (θ past the balance angle 0.245 rad)
    # the guess was at the answer up to the two schemes' O(h²)-per-step difference, which the
    # unstable fall amplifies: measured 6 mrad by knot 20, 0.115 rad at most (the box lands at
    # knot 60 in both, θ = π/2)
    dq = np.abs(p.nlp.layout.unpack(p.nlp.x0)["q"] - p.result.q)
    assert np.max(dq[:, :21]) < 0.01 and np.max(dq) < 0.15
    assert p.result.q[2, -1] == pytest.approx(np.pi / 2, abs=1e-6)


def test_simulate_unknown_key_is_refused(tmp_path: Path) -> None:
    from cto.errors import SpecError

    data = tall_box("discrete_gradient", 2.0, 5) | {"initial_guess": {"kind": "simulate", "input": "zero"}}
    with pytest.raises(SpecError, match=r"initial_guess\.input: unknown key"):
        load(_write(data, tmp_path))

