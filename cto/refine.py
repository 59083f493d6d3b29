"""Mesh refinement (``solver.refine``): solve the problem on coarser time grids first, each
level's optimum the warm start of the next, the finer levels with a shortened ε schedule.

A level is the same problem on fewer steps over the same horizon (:func:`coarsen`): the
time-step parameters marked ``per_step`` (h, h_min, h_max and their guess) grow by the ratio
of the step counts, knot indices marked ``knot`` (waypoints, CoM-height and force-cap knots,
foot placements, force-closure windows) are mapped to the nearest knot of the coarser grid,
and the initial guess is the problem's own, carried to the coarser grid.

A trajectory moves between grids by :func:`transfer`, in normalised time s = t / T:

- knot blocks (N + 1 columns: q, v) are interpolated linearly in s, and the quaternion of a
  floating base normalised again;
- interval blocks (N columns: inputs, contact forces, slip speeds, stop forces, work splits)
  are averaged over each target interval as piecewise-constant functions of s. A force is a
  decision variable held over its interval (eq. 7 carries h λ), so a coarse force held over the
  r fine intervals that make up its interval keeps every impulse ∫ λ dt = H λ = r (H / r) λ;
- the time-step variables are set so that the fine steps split the coarse ones (h / r);
- the complementarity slacks are not carried over: the transcription recomputes them from the
  carried trajectory (α = max(G, 0)), as for every guess, so the slack rows hold at the start.

The first level is solved like a plain problem (cold, the whole schedule). Every finer level
starts from the level before with Ipopt's warm-start options and the refinement schedule
(default: a small ε, then the exact stage). A level that does not converge is not used: the
next one starts from its own guess with the whole schedule, as a plain solve would.

Measured (``bench/scaling.py``, docs/benchmarks.md "Scaling in N"): the brick on 80 and 160 steps from its
20-step optimum takes 193 and 240 iterations in all against 1011 and 2173 plain, the fine grid's
share one short relaxed stage and 10-12 exact iterations; at 320 steps the warm relaxed stage
(246) and a failing exact stage still cost 950. Refinement pays where the coarse optimum is
exact and the fine relaxed stage is short: not on the walker, whose warm stage takes 826
iterations at N = 60, nor on small problems (box_drop on 30 steps from 15: 265 against 116).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields, is_dataclass, replace
from typing import Any

import numpy as np

from cto.configuration import rotations
from cto.errors import CtoError, SpecError
from cto.guess import GuessParams
from cto.kinds import Kind
from cto.nlp import Nlp, set_time_steps, time_step_columns
from cto.problem import Problem
from cto.result import StageStats
from cto.solver import ADAPTATION, Event, Iteration, OnEvent, RunTimed, Solver, StageFinished, StageStarted
from cto.transcription import transcribe


@dataclass
class Refined:
    """The finest level's NLP, solver and last iterate, with the stages and iteration log of
    every level (numbered on from one level to the next)."""

    nlp: Nlp
    solver: Solver
    x: np.ndarray
    stages: list[StageStats]
    log: list[dict[str, float]]


def solve_refined(problem: Problem, fine_nlp: Nlp, on_event: OnEvent | None = None) -> Refined:
    """Solve ``problem`` (its NLP ``fine_nlp``, started from its own guess) through the levels
    of ``problem.refine``; see the module docstring."""
    assert problem.refine is not None
    levels = [*problem.refine.steps, problem.steps]
    counts = [len(problem.schedule)] + [len(problem.refine.schedule)] * (len(levels) - 1)
    stages: list[StageStats] = []
    log: list[dict[str, float]] = []
    previous: tuple[Nlp, np.ndarray] | None = None
    for i, steps in enumerate(levels):
        level = problem if steps == problem.steps else coarsen(problem, steps, fine_nlp)
        start_nlp = fine_nlp if level is problem else transcribe(level)
        warm = previous is not None
        if warm:
            x0 = transfer(*previous, start_nlp, start_nlp.x0, _quaternions(problem))
            level = replace(level, guess=given_guess(start_nlp, x0))
            start_nlp = transcribe(level)
        schedule = problem.refine.schedule if warm else problem.schedule
        offset = len(stages)
        solver = Solver(
            start_nlp, level.ipopt, _renumbered(on_event, offset, offset + sum(counts[i:])),
            ADAPTATION if problem.adapt else None, numbered_after=offset,
        )
        x, level_stages, level_log = solver.solve(schedule, start_nlp.x0, warm=warm or problem.warm_start)
        label = f" N={steps}" if steps != problem.steps else ""
        stages += [replace(s, method=s.method + label) for s in level_stages]
        log += [{**row, "stage": row["stage"] + offset} for row in level_log]
        previous = (start_nlp, x) if level_stages[-1].success else None
    return Refined(start_nlp, solver, x, stages, log)


def check_levels(problem: Problem, nlp: Nlp) -> None:
    """Build the NLP of every coarser level (``cto check``: what a refined solve would refuse)."""
    for steps in problem.refine.steps if problem.refine is not None else ():
        coarsen(problem, steps, nlp)


def _renumbered(on_event: OnEvent | None, offset: int, total: int) -> OnEvent | None:
    """Progress events of one level with stage numbers counted on from the levels before."""
    if on_event is None:
        return None

    def emit(event: Event) -> None:
        if isinstance(event, StageStarted):
            event = replace(event, stage=event.stage + offset, stages=total)
        elif isinstance(event, (Iteration, RunTimed, StageFinished)):
            event = replace(event, stage=event.stage + offset)
        on_event(event)

    return emit


def coarsen(problem: Problem, steps: int, fine: Nlp) -> Problem:
    """``problem`` on ``steps`` steps over the same horizon, started from its own guess (the
    initial point of ``fine``, its NLP) carried to the coarser grid."""
    factor, knots = problem.steps / steps, steps / problem.steps
    kind, params = problem.time_step
    coarse = replace(
        problem,
        steps=steps,
        time_step=(kind, regrid_params(params, factor, knots)),
        constraints=tuple((k, regrid_params(p, factor, knots)) for k, p in problem.constraints),
        costs=tuple(replace(c, params=regrid_params(c.params, factor, knots)) for c in problem.costs),
        refine=None,
    )
    where = problem.file.where().key("solver").key("refine").key("steps")
    index = problem.refine.steps.index(steps) if problem.refine is not None else 0
    try:
        template = transcribe(coarse)
    except SpecError as e:  # an entry that has no place on the coarser grid (a waypoint's time)
        at = f"{e.key_path}: " if e.key_path else ""
        raise where.index(index).error(f"on {steps} steps, {at}{e.message}") from None
    except CtoError as e:
        raise where.index(index).error(f"on {steps} steps: {e}") from None
    start = transfer(fine, fine.x0, template, template.x0, _quaternions(problem))
    return replace(coarse, guess=given_guess(template, start))


def _quaternions(problem: Problem) -> list[slice]:
    """The rows of q that hold a unit quaternion."""
    return [joint.rotation_slice for joint, _ in rotations(problem.robot)]


def regrid_params(params: Any, factor: float, knots: float) -> Any:
    """Kind parameters on a grid of ``factor`` times longer steps and ``knots`` times as many
    knots: fields marked ``per_step`` are multiplied by ``factor``, fields marked ``knot`` (an
    index or a list of them) become the nearest knot k · ``knots`` (a knot ≥ 1 stays ≥ 1)."""
    if not is_dataclass(params):
        return params
    changes = {}
    for f in fields(params):
        value = getattr(params, f.name)
        if value is None:
            continue
        if f.metadata.get("per_step"):
            changes[f.name] = value * factor
        elif f.metadata.get("knot"):
            changes[f.name] = _nearest_knots(value, knots)
    return replace(params, **changes) if changes else params


def _nearest_knots(value: int | tuple[int, ...], ratio: float) -> int | tuple[int, ...]:
    if isinstance(value, tuple):
        return tuple(_nearest_knots(v, ratio) for v in value)  # type: ignore[misc]
    k = int(np.floor(value * ratio + 0.5))
    return max(k, 1) if value >= 1 else k


def remap_knots(values: np.ndarray, s_from: np.ndarray, s_to: np.ndarray) -> np.ndarray:
    """Values at the knots ``s_from`` (rows, len(s_from)), linear in between, at the knots ``s_to``."""
    return np.array([np.interp(s_to, s_from, row) for row in values]).reshape(values.shape[0], len(s_to))


def remap_intervals(values: np.ndarray, s_from: np.ndarray, s_to: np.ndarray) -> np.ndarray:
    """Values held over the intervals of ``s_from`` (rows, len(s_from) − 1), averaged over each
    interval of ``s_to``: the integral over any union of target intervals is kept."""
    integral = np.hstack([np.zeros((values.shape[0], 1)), np.cumsum(values * np.diff(s_from), axis=1)])
    return np.diff(remap_knots(integral, s_from, s_to), axis=1) / np.diff(s_to)


def transfer(source: Nlp, x: np.ndarray, target: Nlp, base: np.ndarray, quaternions: Sequence[slice] = ()) -> np.ndarray:
    """The trajectory ``x`` of ``source`` on the grid of ``target``, as a scaled vector of
    ``target``: knot blocks interpolated, interval blocks averaged, time steps split, the rows
    ``quaternions`` of q normalised; the slacks and the blocks on neither knots nor intervals
    keep ``base``."""
    n_from, n_to = source.sizes["steps"], target.sizes["steps"]
    h_from = np.array(source.time_steps(x)).ravel()
    t_from = np.concatenate([[0.0], np.cumsum(h_from)])
    # the target's knots at the same fractions of the source's knots: h / r for r times more steps
    t_to = np.interp(np.arange(n_to + 1) * n_from / n_to, np.arange(n_from + 1), t_from)
    base = set_time_steps(target.time_steps, base, np.diff(t_to))
    s_from, s_to = t_from / t_from[-1], _normalised_knots(target, base)
    skip = {"slack", *_time_step_blocks(source), *_time_step_blocks(target)}
    values = source.layout.unpack(x)
    moved = {}
    for name, block in target.layout.blocks.items():
        value = values.get(name)
        if name in skip or value is None or value.shape[0] != block.rows:
            continue
        remap: Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray] | None = {
            (n_from + 1, n_to + 1): remap_knots,
            (n_from, n_to): remap_intervals,
        }.get((value.shape[1], block.cols))
        if remap is not None:
            moved[name] = remap(value, s_from, s_to)
    for rows in quaternions if "q" in moved else ():
        moved["q"][rows] /= np.linalg.norm(moved["q"][rows], axis=0)
    return target.layout.pack(moved, base)


def _normalised_knots(nlp: Nlp, x: np.ndarray) -> np.ndarray:
    t = np.concatenate([[0.0], np.cumsum(np.array(nlp.time_steps(x)).ravel())])
    return t / t[-1]


def _time_step_blocks(nlp: Nlp) -> list[str]:
    columns = time_step_columns(nlp.time_steps)
    return [b.name for b in nlp.layout.blocks.values() if np.any((columns >= b.offset) & (columns < b.offset + b.size))]


@dataclass(frozen=True)
class GivenParams(GuessParams):
    """A guess of physical block values, used as they are (the slacks are recomputed; no named
    passive starts: the blocks hold the elements' variables)."""

    blocks: dict[str, np.ndarray]


GIVEN = Kind(GivenParams, lambda _, p: p.blocks)


def given_guess(nlp: Nlp, x: np.ndarray) -> tuple[Kind, GivenParams]:
    """A problem's ``guess`` that starts from the point ``x`` of ``nlp`` (its own grid)."""
    values = nlp.layout.unpack(x)
    values.pop("slack", None)
    return GIVEN, GivenParams(values)
