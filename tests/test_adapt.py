"""The schedule's adaptation (cto.solve.Adaptation): each rule on a brick whose stage is made
to fail, and a schedule whose stages all succeed left exactly as written."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import PROBLEMS

import cto.solve as solve
from cto.nlp import Nlp
from cto.pipeline import plan
from cto.problem import Problem, load
from cto.result import StageStats
from cto.solve import ADAPTATION, Adaptation, Solver
from cto.transcription import transcribe

SCHEDULE = (1e-2, 1e-3, 0.0)


@pytest.fixture(scope="module")
def brick() -> tuple[Problem, Nlp]:
    problem = load(PROBLEMS / "brick.yaml")
    return problem, transcribe(problem)


def run(brick: tuple[Problem, Nlp], adapt: Adaptation | None, schedule: tuple[float, ...] = SCHEDULE) -> list[StageStats]:
    problem, nlp = brick
    _, stages, _ = Solver(nlp, problem.ipopt, adapt=adapt).solve(schedule, nlp.x0)
    return stages


def summary(stages: list[StageStats]) -> list[tuple[float, str, int, str]]:
    return [(s.parameter, s.method, s.iterations, s.status) for s in stages]


def test_a_schedule_whose_stages_all_succeed_is_untouched(brick: tuple[Problem, Nlp]) -> None:
    plain, adapted = run(brick, None), run(brick, ADAPTATION)
    assert all(s.success for s in plain)
    assert summary(adapted) == summary(plain)
    assert [s.objective for s in adapted] == [s.objective for s in plain]
    assert not any(s.adapted for s in adapted)
