"""How large a problem's NLP will be, known before it is built, and the guard against one too
large to build or solve: a mistyped ``steps: 100000`` would otherwise grow to many GB before
anything is said.

Everything is counted from the problem's dimensions (nothing is built, nothing CasADi):
nq, nv; nu inputs; nc contacts, each with f = Σ rows of the friction model's variables (F of
them forces; each variable is the H of one complementarity pair, so f pairs) and m_c, the
joints that move it (its ``chain``); nl joint limits; s the velocities in the integrator's step
velocity w (1 for backward Euler, 2 for the midpoint rule); r the complementarity form's rows
per pair (1 relaxed, 0 penalty); P = f nc + 2 nl pairs. What the kinds add (free time steps,
cost and constraint rows, slacks of costs, grasp forces) is not counted.

**Variables**, a lower bound (exact for the brick; the kinds add up to a third more on the
shipped problems):

    (N + 1) (nq + nv) + N (nu + 2 f nc + 4 nl)

**Constraint-Jacobian non-zeros**, per interval (plus Σ_c m_c for the gaps at knot 0), as
dense blocks: rows of q_k − q_{k−1} − h w read q_{k−1}, q_k and w; a joint's rows of the
dynamics read both knots' q and v of its support S_i (its ancestors, itself and its
descendants: what inverse dynamics couples it with), the contact forces through the chain
(Jᵀλ), the input and the limit forces of their joint; a contact's gap row reads its chain's
positions at both knots and w, each other pair row its slack, one more contact variable and
the chain's velocities in w (the slip; positions enter it only through rotations, uncounted);
the form's rows read α and H:

    nq (2 + s) + Σ_i 2 nv_i (nq(S_i) + nv(S_i)) + Σ_c m_c F + nu + 2 nl
    + Σ_c [1 + (2 + s) m_c + (f − 1)(2 + s m_c)] + 4 nl + 2 r P

**Lagrangian-Hessian non-zeros** (upper triangle, as Ipopt is given it), per interval: the
state (q_k, v_k) dense with itself (the contacts couple separate trees, as the gripper's and
the ball's) and v_{k−1} with q_k (M(q) a), s − 1 more knot-to-knot blocks (the midpoint rule
evaluates at both ends), each contact's forces with its chain's positions and its normal force
with the chain's velocities (the discrete gradient), and α H of every pair:

    (nq + nv)(nq + nv + 1)/2 + s nv nq + Σ_c (F + 1) m_c + P

Against the sparsity of the built NLP's Jacobian and Lagrangian Hessian, on every shipped
problem, the Jacobian's estimate is 0.75 to 1.2 of it and the Hessian's 0.75 to 1.5
(tests/test_size.py holds them to 0.7–1.3 and 0.7–1.6): low where kinds add many rows (the
force closure of gripper_lift), high where the dense blocks are sparse (the gripper's
separate trees).

**Memory**, the peak resident memory of ``cto solve``, a measured model (bench/memory.py; the
docs/commands.md quotes its table): the symbolic Jacobian and Hessian and the two Ipopt instances grow
with the non-zeros, the linear solver's factors are a small part, and the base is what a tiny
problem takes. Fitted on six shipped problems at N from 20 to 4000:

    BASE_BYTES + N · BYTES_PER_NONZERO · (Jacobian + Hessian non-zeros per interval)

It is within a factor 2.2 of the measured peak on the shipped problems but one: high for the
brick (1.8 at N = 2000); low for a contact on a surface carried by a link, the finger at
N = 250 by 2.1 to 2.5 (283 MB estimated, 601 to 704 MB measured between runs of the same
versions: its ellipse's unrolled Newton steps make long expressions for their sparsity).
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cto.errors import CtoError
from cto.problem import Problem
from cto.robot import Robot

MAX_VARIABLES = 200_000  # the walker (P3) has 2,779; building 30,000 takes ~20 s and 1 GB here
MAX_VARIABLES_ENV = "CTO_MAX_VARIABLES"
MAX_MEMORY_ENV = "CTO_MAX_MEMORY"
MEMORY_SHARE = 0.5  # the default limit: this share of the machine's memory (or of the cgroup's)
GB = 1e9

BASE_BYTES = 140e6  # cto solve of a tiny problem: Python, CasADi, pinocchio, rich, the scene writer
BYTES_PER_NONZERO = 4e3  # per estimated Jacobian or Hessian non-zero of an interval (bench/memory.py: 2.1 to 3.9 kB, the finger 13 kB)


class ProblemTooLarge(CtoError):
    """The NLP would have more variables, or need more memory, than allowed."""


@dataclass(frozen=True)
class SizeEstimate:
    """``variables``: a lower bound on the NLP's variables; ``jacobian``, ``hessian``: the
    non-zeros of the constraint Jacobian and of the Lagrangian Hessian's upper triangle;
    ``memory``: the peak memory of solving it, bytes (see the module doc for each)."""

    steps: int
    variables: int
    jacobian: int
    hessian: int
    memory: int


def estimate(problem: Problem) -> SizeEstimate:
    """The size of ``problem``'s NLP from its dimensions alone (nothing is built)."""
    N, robot = problem.steps, problem.robot
    nq, nv, nu, nl = robot.nq, robot.nv, len(problem.actuators), len(problem.limits)
    variables = problem.friction.variables
    f = sum(v.rows for v in variables)
    forces = sum(v.rows for v in variables if v.is_force)
    chains = [int(np.sum(c.chain)) for c in problem.contacts]
    s = _step_velocity_terms(problem)
    pairs = f * len(chains) + 2 * nl
    supports = _supports(robot)
    jacobian = (
        nq * (2 + s)
        + sum(rows * 2 * (s_nq + s_nv) for rows, s_nq, s_nv in supports)
        + forces * sum(chains)
        + nu
        + 2 * nl
        + sum(1 + (2 + s) * m + (f - 1) * (2 + s * m) for m in chains)
        + 4 * nl
        + 2 * problem.form.rows_per_pair * pairs
    )
    hessian = (nq + nv) * (nq + nv + 1) // 2 + s * nv * nq + (forces + 1) * sum(chains) + pairs
    return SizeEstimate(
        steps=N,
        variables=(N + 1) * (nq + nv) + N * (nu + 2 * f * len(chains) + 4 * nl),
        jacobian=N * jacobian + sum(chains),
        hessian=N * hessian,
        memory=int(BASE_BYTES + N * BYTES_PER_NONZERO * (jacobian + hessian)),
    )


def _supports(robot: Robot) -> list[tuple[int, int, int]]:
    """Per joint: its nv, and the nq and nv of its support (its ancestors, itself and its
    descendants), the joints its rows of inverse dynamics read."""
    parents = [j.parent for j in robot.joints]
    lines = []  # each joint with its ancestors
    for i in range(len(parents)):
        line, k = set(), i
        while k >= 0:
            line.add(k)
            k = parents[k]
        lines.append(line)
    supports = []
    for i, joint in enumerate(robot.joints):
        support = lines[i] | {k for k, line in enumerate(lines) if i in line}
        supports.append((joint.nv, sum(robot.joints[k].nq for k in support), sum(robot.joints[k].nv for k in support)))
    return supports


def _step_velocity_terms(problem: Problem) -> int:
    """How many knots' velocities the integrator's step velocity w reads (1 or 2)."""
    one, zero = np.ones(1), np.zeros(1)
    w = problem.integrator.step_velocity
    return int(w(one, zero)[0] != 0) + int(w(zero, one)[0] != 0)


def max_variables(option: int | None = None) -> int:
    """The limit: ``option`` if given, else ``$CTO_MAX_VARIABLES``, else :data:`MAX_VARIABLES`."""
    return int(_limit(option, MAX_VARIABLES_ENV, int, "a whole number of variables", lambda: MAX_VARIABLES))


def max_memory(option: float | None = None) -> float:
    """The memory limit, bytes: ``option`` (GB) if given, else ``$CTO_MAX_MEMORY`` (GB), else
    :data:`MEMORY_SHARE` of :func:`machine_memory`."""
    return _limit(option, MAX_MEMORY_ENV, float, "a number of GB", lambda: MEMORY_SHARE * machine_memory() / GB) * GB


def _limit(option: float | None, env: str, kind: Callable, what: str, default: Callable[[], float]) -> float:
    """``option``, else the environment variable ``env`` read as ``kind`` (> 0), else ``default()``."""
    if option is not None:
        return option
    text = os.environ.get(env, "")
    if not text:
        return default()
    try:
        value = kind(text.replace("_", ""))
    except ValueError:
        value = None
    if value is None or not value > 0:
        raise CtoError(f"{env}={text!r}: expected {what}")
    return value


def machine_memory() -> float:
    """This machine's memory, bytes, or the control group's limit where that is lower (a container)."""
    total = float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    for limit in (Path("/sys/fs/cgroup/memory.max"), Path("/sys/fs/cgroup/memory/memory.limit_in_bytes")):
        try:
            text = limit.read_text().strip()
        except OSError:
            continue
        if text.isdigit():
            total = min(total, float(text))
    return total


def check_size(problem: Problem, limit: int, memory_limit: float | None = None) -> SizeEstimate:
    """The estimate; :class:`ProblemTooLarge` if it exceeds ``limit`` variables or
    ``memory_limit`` bytes (None: no memory limit)."""
    size = estimate(problem)
    at = f"{problem.file.path.name}: horizon.steps: {size.steps} steps"
    if size.variables > limit:
        raise ProblemTooLarge(
            f"{at} give at least {size.variables:,} variables, more than the limit of {limit:,} "
            f"(raise it with --max-variables or {MAX_VARIABLES_ENV}, or use fewer steps)"
        )
    if memory_limit is not None and size.memory > memory_limit:
        raise ProblemTooLarge(
            f"{at} need about {size.memory / GB:.1f} GB to solve (at least {size.variables:,} variables, about "
            f"{size.jacobian:,} Jacobian and {size.hessian:,} Hessian non-zeros), more than the limit of "
            f"{memory_limit / GB:.1f} GB (raise it with --max-memory or {MAX_MEMORY_ENV}, in GB, or use fewer steps)"
        )
    return size
