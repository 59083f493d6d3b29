"""Plan one problem file end to end: load → transcribe → solve → verify → mode timeline.

This is the library's front door (the CLI, the benchmarks and the regression runner call it).
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass, replace
from importlib.metadata import version
from pathlib import Path

import casadi as ca
import numpy as np
import pinocchio as pin

from cto import keep_out, link_contacts
from cto.bodies import penetration
from cto.constraints.stride import StrideParams
from cto.energy import audit
from cto.executors import Executor, LocalPool
from cto.gait import gait
from cto.io import RunRecord
from cto.modes import Timeline, timeline
from cto.multistart import best, perturbed
from cto.nlp import Nlp, time_step_columns
from cto.passive.terms import modes as passive_modes
from cto.physical import replay_ratios, verdict
from cto.problem import Problem, load
from cto.refine import solve_refined
from cto.result import STATUS_RANK, Result, StageStats, Start, WorstRow
from cto.robot import feet_of
from cto.solver import ADAPTATION, IPOPT_DEFAULTS, Building, Built, OnEvent, Solver, StartDone, extract
from cto.transcription import transcribe
from cto.verify import TOLERANCE, WORST_ROWS, verify_rows


@dataclass
class Plan:
    problem: Problem
    nlp: Nlp
    result: Result
    timeline: Timeline
    iterations: list[dict[str, float]]
    solver_options: dict[str, object]

    def record(self) -> RunRecord:
        """Everything the result file stores."""
        pf = self.problem.file
        return RunRecord(
            result=self.result,
            timeline=self.timeline,
            problem_file=pf.path.name,
            problem_text=pf.text,
            problem_sha256=pf.sha256,
            urdf_name=self.problem.robot.urdf.name,
            urdf_text=self.problem.robot.urdf_text,
            solver_options=json.loads(json.dumps(self.solver_options, default=str)),
            iterations=self.iterations,
            versions=versions(),
            added_contacts=tuple(link_contacts.as_entry(c) for c in pf.added_contacts),
        )


def versions() -> dict[str, str]:
    return {"cto": version("cto"), "casadi": ca.__version__, "pinocchio": pin.__version__, "numpy": np.__version__}


def plan(path: str | Path | Problem, on_event: OnEvent | None = None, executor: Executor | None = None) -> Plan:
    """Solve a problem file (or a compiled problem) and check the physics of the answer.

    With ``solver.multistart: K`` (K > 1) the K starts of :mod:`cto.multistart` are solved on
    ``executor`` (default: local processes, one per core up to K) and the best plan is kept."""
    problem = path if isinstance(path, Problem) else load(path)
    if on_event is not None:
        on_event(Building(problem.name))
    nlp = transcribe(problem)
    if on_event is not None:
        on_event(Built(problem, nlp))
    if problem.multistart > 1:
        solved = _multistart(problem, on_event, executor)
    else:
        problem, nlp, solved = _solved(problem, nlp, nlp.x0, on_event)
    result = solved.result
    guess = nlp.layout.unpack(solved.x0)
    modes = timeline(result, problem.friction, passive=passive_modes(problem, result))
    base = _advancing_joint(problem)
    walks = base is not None and len(problem.contacts) > 1
    feet = feet_of(problem.robot, [(c.spec.name, c.spec.link) for c in problem.contacts]) if walks else {}
    result = replace(
        result,
        com=problem.robot.centre_of_mass(result.q),
        guess_com=problem.robot.centre_of_mass(guess["q"]),
        guess_t=np.concatenate([[0.0], np.cumsum(np.array(nlp.time_steps(solved.x0)).ravel())]),
        gait=gait(result, modes, feet, base) if walks else None,
    )
    return Plan(problem, nlp, result, modes, solved.log, solved.options)


@dataclass
class _Solved:
    """One start solved: its judged plan, Ipopt's log and options, and the guess it started from
    (picklable: a worker's answer)."""

    result: Result
    log: list[dict[str, float]]
    options: dict[str, object]
    x0: np.ndarray


def _solved(problem: Problem, nlp: Nlp, x0: np.ndarray, on_event: OnEvent | None) -> tuple[Problem, Nlp, _Solved]:
    """Solve from ``x0`` along the problem's schedule (or its mesh refinement) and judge the plan;
    then, while it puts a link through a surface, under ``environment.bodies.contacts: auto`` make
    that link a contact and solve the new problem again (:mod:`cto.link_contacts`), and under
    ``environment.bodies.keep_out`` keep that link out and solve again from the plan
    (:mod:`cto.keep_out`). The problem and NLP of the plan (the finest level's of a refinement,
    with any contacts or clearance rows added) with it."""
    if problem.refine is None:
        solver = Solver(nlp, problem.ipopt, on_event, ADAPTATION if problem.adapt else None)
        x, stages, log = solver.solve(problem.schedule, x0, warm=problem.warm_start)
    else:
        refined = solve_refined(problem, nlp, on_event)
        nlp, solver, x, stages, log = refined.nlp, refined.solver, refined.x, refined.stages, refined.log
    best = _Best(problem, nlp, *_judged(problem, nlp, x, stages, solver.iterates), x0, stages, log, solver.options)
    for _ in range(link_contacts.ROUNDS if problem.touch else 0):
        more = link_contacts.next_round(best.problem, best.result) if keep_out.needed(best.result) else None
        if more is None:
            break
        if more.problem is None:  # none of the links can be a contact: the note says why
            last = best.stages[-1]
            stages = [*best.stages[:-1], replace(last, adapted="; ".join(n for n in (last.adapted, more.note) if n))]
            best = replace(best, result=replace(best.result, stages=stages), stages=stages)
            break
        best, taken = _round(best, more.problem, more.note, more.problem.schedule, None, link_contacts.MAX_ITER, on_event)
        if not taken:
            break
    for _ in range(keep_out.ROUNDS if best.problem.keep_out and best.problem.refine is None else 0):
        more = keep_out.next_round(best.problem, best.result) if keep_out.needed(best.result) else None
        if more is None:
            break
        schedule = best.problem.schedule[-keep_out.TAIL :]
        best, taken = _round(best, more.problem, more.note, schedule, best.plan_x, keep_out.MAX_ITER, on_event)
        if not taken:
            break
    return best.problem, best.nlp, _Solved(best.result, best.log, best.options, best.x0)


@dataclass(frozen=True)
class _Best:
    """The best plan so far (its problem, NLP, judged result, point and guess) and every stage
    and Ipopt iteration run to reach it, and the last solver's options."""

    problem: Problem
    nlp: Nlp
    result: Result
    plan_x: np.ndarray
    x0: np.ndarray
    stages: list[StageStats]
    log: list[dict[str, float]]
    options: dict[str, object]


def _round(
    best: _Best, problem: Problem, note: str, schedule: tuple[float, ...], start: np.ndarray | None, max_iter: int,
    on_event: OnEvent | None,
) -> tuple[_Best, bool]:
    """Solve ``problem`` (``best``'s with contacts or rows added) along ``schedule``, warm from
    ``start`` (a point of the same variables), or from its own guess where None, each stage capped
    at ``max_iter`` iterations; its first stage carries ``note``. The new plan and True, or, when
    it ranks below ``best``'s, ``best`` with the attempt's stages on record and False."""
    nlp = transcribe(problem)
    limit = int(problem.ipopt.get("max_iter", IPOPT_DEFAULTS["max_iter"]))
    solver = Solver(
        nlp, {**problem.ipopt, "max_iter": min(limit, max_iter)}, on_event, ADAPTATION if problem.adapt else None,
        numbered_after=len(best.stages),
    )
    x0 = nlp.x0 if start is None else start
    x, again, log = solver.solve(schedule, x0, warm=start is not None or problem.warm_start)
    again[0] = replace(again[0], adapted=note)
    stages, log = best.stages + again, best.log + log
    result, plan_x = _judged(problem, nlp, x, stages, solver.iterates)
    if STATUS_RANK[result.status] < STATUS_RANK[best.result.status]:
        return replace(best, result=replace(best.result, stages=stages), stages=stages, log=log, options=solver.options), False
    return _Best(problem, nlp, result, plan_x, nlp.x0 if start is None else best.x0, stages, log, solver.options), True


def _judged(
    problem: Problem, nlp: Nlp, x: np.ndarray, stages: list[StageStats], iterates: list[np.ndarray]
) -> tuple[Result, np.ndarray]:
    """The plan of a solve and its point: the last stage's end point ``x`` unless it fails its
    checks and another exact stage's end point (a failed active-set attempt beside its relaxed
    fallback) passes more."""
    result, plan_x = _checked(problem, nlp, x, stages, len(stages) - 1), x
    for index, other_x in reversed(_exact_iterates(nlp, stages, iterates)[:-1]):
        if STATUS_RANK[result.status] == STATUS_RANK["solved"]:
            break
        other = _checked(problem, nlp, other_x, stages, index)
        if STATUS_RANK[other.status] > STATUS_RANK[result.status]:
            result, plan_x = other, other_x
    return result, plan_x


@dataclass(frozen=True)
class _StartJob:
    problem: Problem
    index: int


def _solve_start(job: _StartJob) -> tuple[Start, _Solved]:
    """One start of a multistart solve, in a worker: the NLP built there, the guess perturbed."""
    started = time.perf_counter()
    nlp = transcribe(job.problem)
    x0 = perturbed(nlp.layout, job.problem.robot, nlp.x0, nlp.lbx, nlp.ubx, time_step_columns(nlp.time_steps), job.index)
    _, _, solved = _solved(job.problem, nlp, x0, None)
    r = solved.result
    return Start(job.index, r.status, float(r.objective), r.iterations, time.perf_counter() - started), solved


def _multistart(problem: Problem, on_event: OnEvent | None, executor: Executor | None) -> _Solved:
    """The K starts of ``solver.multistart`` solved on ``executor``; the best plan, with every start's outcome."""
    jobs = [_StartJob(problem, k) for k in range(problem.multistart)]
    outcomes: list[tuple[Start, _Solved] | None] = [None] * len(jobs)
    pool = executor if executor is not None else LocalPool(min(len(jobs), os.cpu_count() or 1))
    try:
        for i, outcome in pool.run(_solve_start, jobs):
            outcomes[i] = outcome
            if on_event is not None:
                on_event(StartDone(outcome[0], len(jobs)))
    finally:
        if executor is None:
            pool.close()
    done = [o for o in outcomes if o is not None]
    starts = tuple(start for start, _ in done)
    start, chosen = done[best(starts)]
    return replace(chosen, result=replace(chosen.result, starts=starts, chosen_start=start.index))


def _exact_iterates(nlp: Nlp, stages: list[StageStats], iterates: list[np.ndarray]) -> list[tuple[int, np.ndarray]]:
    """(index in ``stages``, end point) of the runs of the last level (``iterates``, one per
    stage of that level, at the end of ``stages``) that ran at the form's exact parameter: only
    there can complementarity hold exactly (a relaxed stage's products are up to ε)."""
    offset = len(stages) - len(iterates)
    exact = nlp.form.exact_at
    return [(offset + j, x) for j, x in enumerate(iterates) if exact is not None and stages[offset + j].parameter == exact]


def _checked(problem: Problem, nlp: Nlp, x: np.ndarray, stages: list[StageStats], index: int) -> Result:
    """The result of end point ``x`` of stage ``index``, with its physics checked."""
    trajectory = extract(problem, nlp, x, stages, status="pending", plan_stage=index)
    return check_physics(problem, nlp, x, trajectory)


def _advancing_joint(problem: Problem) -> str | None:
    """The coordinate a ``stride`` constraint advances: the problem is locomotion along it."""
    return next((p.joint for _, p in problem.constraints if isinstance(p, StrideParams) and p.joint), None)


def check_physics(problem: Problem, nlp: Nlp, x: np.ndarray, trajectory: Result) -> Result:
    """``trajectory`` (the arrays of end point ``x``, not yet judged) with its residuals (and the
    worst named rows), the saturated actuators, the energy audit, the physical verdict and the
    status."""
    bounds = bounds_rows(problem, nlp, x)
    tasks = [WorstRow("constraints", name, value, step) for name, (value, step) in nlp.task_violations(x).items()]
    residuals, rows = verify_rows(problem, trajectory, max((r.value for r in bounds), default=0.0))
    books = audit(problem, trajectory)
    ratios = replay_ratios(problem, trajectory) if problem.integrator.replayable else None
    judged = replace(
        trajectory,
        residuals=replace(residuals, constraints=max((r.value for r in tasks), default=0.0)),
        worst_rows=tuple(sorted(rows + bounds + tasks, key=lambda r: -r.value)[:WORST_ROWS]),
        saturated=tuple(saturated(problem, trajectory)),
        energy=books,
        verdict=verdict(problem.robot.total_mass, problem.gravity, books, ratios, penetration(problem, trajectory)),
    )
    return replace(judged, status=status(judged))


def bounds_rows(problem: Problem, nlp: Nlp, x: np.ndarray) -> list[WorstRow]:
    """The worst bound violation (physical units) of each block of variables: ``u[x]`` (a row
    named by its joint, actuator or contact) at its column (knot or interval)."""
    excess = np.maximum(nlp.lbx - x, x - nlp.ubx) * nlp.layout.scales()
    names = {"q": problem.robot.coordinate_names, "v": problem.robot.velocity_names, "u": problem.actuator_names}
    out = []
    for b in nlp.layout.blocks.values():
        part = excess[b.slice]
        if not part.size:
            continue
        i = int(np.argmax(part))
        row, col = i % b.rows, i // b.rows  # blocks are stored column after column
        labels = names.get(b.name, problem.contact_names if b.rows == len(problem.contacts) else [])
        label = labels[row] if row < len(labels) else str(row)
        out.append(WorstRow("bounds", f"{b.name}[{label}]", max(float(part[i]), 0.0), col))
    return out


def saturated(problem: Problem, result: Result) -> list[str]:
    """The actuators whose input reaches its effort limit (to 0.1 %) in some interval."""
    return [
        f"u[{a.joint}] (effort {a.effort:g})"
        for a, u in zip(problem.actuators, result.u)
        if u.size and np.max(np.abs(u)) >= (1 - 1e-3) * a.effort
    ]


def status(result: Result) -> str:
    """The plan is judged, not the solver: ``solved`` if every residual is ≤ TOLERANCE and every
    physical check holds (:mod:`cto.physical`), ``solved_unphysical`` if only a physical check
    fails, whatever Ipopt said of the stage that produced it (an exact stage ending in
    Error_In_Step_Computation at a point that satisfies every row is a plan). Residuals beyond
    TOLERANCE: ``inaccurate`` if Ipopt converged on that stage, else ``not_converged``."""
    stage = result.plan_stats
    assert result.residuals is not None
    if stage is None:
        return "not_converged"
    if result.residuals.worst() > TOLERANCE:
        return "inaccurate" if stage.success else "not_converged"
    return "solved" if result.verdict.ok else "solved_unphysical"
