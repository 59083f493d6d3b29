"""Plan one problem file end to end: load → transcribe → solve → verify → mode timeline.

This is the library's front door (the CLI, the benchmarks and the regression runner call it).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from importlib.metadata import version
from pathlib import Path

import casadi as ca
import numpy as np
import pinocchio as pin

from cto.constraints.stride import StrideParams
from cto.energy import audit
from cto.gait import feet_of, gait
from cto.io import RunRecord
from cto.modes import Timeline, timeline
from cto.nlp import Nlp
from cto.passive.terms import modes as passive_modes
from cto.physical import replay_ratios, verdict
from cto.problem import Problem, load
from cto.refine import solve_refined
from cto.result import Result
from cto.solve import Building, Built, OnEvent, Solver, extract
from cto.transcription import transcribe
from cto.verify import TOLERANCE, verify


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
        )


def versions() -> dict[str, str]:
    return {"cto": version("cto"), "casadi": ca.__version__, "pinocchio": pin.__version__, "numpy": np.__version__}


def plan(path: str | Path | Problem, on_event: OnEvent | None = None) -> Plan:
    """Solve a problem file (or a compiled problem) and check the physics of the answer."""
    problem = path if isinstance(path, Problem) else load(path)
    if on_event is not None:
        on_event(Building(problem.name))
    nlp = transcribe(problem)
    if on_event is not None:
        on_event(Built(problem, nlp))
    x0 = nlp.x0
    if problem.refine is None:
        solver = Solver(nlp, problem.ipopt, on_event)
        x, stages, log = solver.solve(problem.schedule, x0, warm=problem.warm_start)
    else:
        refined = solve_refined(problem, nlp, on_event)
        nlp, solver, x, stages, log = refined.nlp, refined.solver, refined.x, refined.stages, refined.log
    result = extract(problem, nlp, x, stages, status="pending")
    guess = nlp.layout.unpack(x0)
    result.extras |= {
        "com": problem.robot.centre_of_mass(result.q),
        "guess_com": problem.robot.centre_of_mass(guess["q"]),
        "guess_t": np.concatenate([[0.0], np.cumsum(np.array(nlp.time_steps(x0)).ravel())]),
    }
    check_physics(problem, nlp, x, result)
    modes = timeline(result, passive=passive_modes(problem, result))
    base = _advancing_joint(problem)
    if base is not None and len(problem.contacts) > 1:
        feet = feet_of(problem.robot, [(c.spec.name, c.spec.link) for c in problem.contacts])
        result.gait = gait(result, modes, feet, base).as_dict()
    return Plan(problem, nlp, result, modes, log, solver.options)


def _advancing_joint(problem: Problem) -> str | None:
    """The coordinate a ``stride`` constraint advances: the problem is locomotion along it."""
    return next((p.joint for _, p in problem.constraints if isinstance(p, StrideParams) and p.joint), None)


def check_physics(problem: Problem, nlp: Nlp, x: np.ndarray, result: Result) -> None:
    """Fill in the residuals, the energy audit, the physical verdict and the status of ``result``."""
    result.residuals = verify(problem, result, bounds_violation(nlp, x))
    books = audit(problem, result)
    result.energy = books.as_dict()
    ratios = replay_ratios(problem, result) if problem.integrator.replayable else None
    result.physical = verdict(problem.robot.total_mass, problem.gravity, books, ratios).as_list()
    result.status = status(result)


def bounds_violation(nlp: Nlp, x: np.ndarray) -> float:
    """Largest violation of a variable bound, in physical units."""
    excess = np.maximum(nlp.lbx - x, x - nlp.ubx) * nlp.layout.scales()
    return float(np.max(excess, initial=0.0))


def status(result: Result) -> str:
    """``solved`` only if Ipopt converged on the last stage, every residual is ≤ TOLERANCE and
    every physical check holds (:mod:`cto.physical`); ``solved_unphysical`` if only the last fails."""
    if not result.stages or not result.stages[-1].success:
        return "not_converged"
    assert result.residuals is not None
    if result.residuals.worst() > TOLERANCE:
        return "inaccurate"
    return "solved" if all(c["ok"] for c in result.physical) else "solved_unphysical"
