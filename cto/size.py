"""How large a problem's NLP will be, known before it is built, and the guard against one too
large to build: a mistyped ``steps: 100000`` would otherwise grow to many GB before anything
is said.

The count is the transcription's own layout without the variables that kinds add (time
steps, cost slacks, grasp forces: up to a third more on the shipped problems), so it is a
lower bound (exact for the brick):

    (N + 1) (nq + nv)              knot states
    + N (nu + 2 f nc + 4 nl)       per interval: inputs; per contact the friction model's f
                                   variables and a complementarity slack for each; per joint
                                   limit two forces and two slacks
"""

from __future__ import annotations

import os
from dataclasses import dataclass

from cto.errors import CtoError
from cto.problem import Problem

MAX_VARIABLES = 200_000  # the walker (P3) has 2,779; building 30,000 takes ~20 s and 1 GB here
MAX_VARIABLES_ENV = "CTO_MAX_VARIABLES"


class ProblemTooLarge(CtoError):
    """The NLP would have more variables than allowed."""


@dataclass(frozen=True)
class SizeEstimate:
    variables: int  # a lower bound on the NLP's variables
    steps: int


def estimate(problem: Problem) -> SizeEstimate:
    """The size of ``problem``'s NLP from its dimensions alone (nothing is built)."""
    n, robot = problem.steps, problem.robot
    friction = sum(var.rows for var in problem.friction.variables)  # per contact
    per_interval = len(problem.actuator_names) + len(problem.contacts) * 2 * friction + 4 * len(problem.limits)
    return SizeEstimate((n + 1) * (robot.nq + robot.nv) + n * per_interval, n)


def max_variables(option: int | None = None) -> int:
    """The limit: ``option`` if given, else ``$CTO_MAX_VARIABLES``, else :data:`MAX_VARIABLES`."""
    if option is not None:
        return option
    text = os.environ.get(MAX_VARIABLES_ENV, "")
    if not text:
        return MAX_VARIABLES
    try:
        return int(text.replace("_", ""))
    except ValueError:
        raise CtoError(f"{MAX_VARIABLES_ENV}={text!r}: expected a whole number of variables") from None


def check_size(problem: Problem, limit: int) -> SizeEstimate:
    """The estimate; :class:`ProblemTooLarge` if it exceeds ``limit`` variables."""
    size = estimate(problem)
    if size.variables > limit:
        raise ProblemTooLarge(
            f"{problem.file.path.name}: horizon.steps: {size.steps} steps give at least {size.variables:,} "
            f"variables, more than the limit of {limit:,} (raise it with --max-variables or "
            f"{MAX_VARIABLES_ENV}, or use fewer steps)"
        )
    return size
