"""NLP solver backends side by side on the same NLPs: Ipopt's linear solvers and orderings, fatrop.

    python bench/backends.py                                   # six problems, every backend
    python bench/backends.py problems/brick.yaml --backends mumps,metis,fatrop --repeat 5

Each problem is built once; every backend then solves the whole ε schedule from the same guess
with cto's stage logic (:class:`cto.solver.Solver`: cold first stage, warm later stages, the
active-set ε = 0 stage). Backends are interleaved within each round (this machine is shared:
wall times are the minimum over ``--repeat`` rounds). "linear %" and "functions %" are the
shares of the solver's time spent in the KKT solves and in the NLP function evaluations: for
Ipopt its ``print_timing_statistics`` (PDSystemSolverTotal, Function Evaluations, of
OverallAlgorithm) from one more run; for fatrop its compute_sd_time (the Riccati solves) and
CasADi's ``t_wall_nlp_*``, of the calls' wall time. "lifted" is Ipopt on the NLP in fatrop's
stage-by-stage form (:func:`fatrop_lift.lift`): the check that the lift keeps the optimum.
fatrop runs once, in a child process stopped after ``--limit`` seconds (it can loop for minutes
in one stage), at most 500 iterations per stage. "same optimum" compares with the first backend
as ``cto regress`` does (objective rtol 1e-4, every contact's and limit's mode sequence, residual
ceilings, the physical verdict's checks). Prints a Markdown table.
"""

from __future__ import annotations

import argparse
import contextlib
import multiprocessing
import os
import re
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from fatrop_lift import LiftedSolver, NotStaged, fatrop_options, lift

from cto.modes import timeline
from cto.nlp import Nlp
from cto.pipeline import check_physics
from cto.problem import Problem, load
from cto.regress import Tolerances, compare, entry
from cto.solver import IPOPT_WARM, Solver, StageFinished, extract
from cto.transcription import transcribe

ROOT = Path(__file__).resolve().parent.parent
# the double pendulum has no contacts: a plain optimal control problem, the control for fatrop
PROBLEMS = ("brick.yaml", "finger.toml", "gripper_lift.yaml", "walker.yaml", "box_push.yaml", "double_pendulum.yaml")


@dataclass(frozen=True)
class Backend:
    """A way to solve the stages: Ipopt options on top of cto's, or a builder of its own."""

    name: str
    ipopt: dict[str, Any] = field(default_factory=dict)
    build: Callable[[Nlp, Problem], Solver] | None = None
    isolated: bool = False  # run once, in a child process stopped after --limit seconds

    def solver(self, nlp: Nlp, problem: Problem, extra: dict[str, Any] | None = None) -> Solver:
        if self.build is not None:
            return self.build(nlp, problem)
        return Solver(nlp, {**problem.ipopt, **self.ipopt, **(extra or {})})


FATROP_MAX_ITER = 500  # per stage: fatrop crawls on these NLPs (docs/benchmarks.md), 3000 would take minutes


def fatrop_solver(nlp: Nlp, problem: Problem) -> Solver:
    """cto's stage logic with both instances replaced by fatrop on the lifted NLP (fatrop 1.1.8
    in CasADi 3.8 takes no warm-start options; the warm stages only start at a small μ)."""
    staged = lift(nlp, problem.steps)  # NotStaged: reported in the table
    solver = Solver(nlp, problem.ipopt)
    o = solver.options
    common = {"tol": o["tol"], "constr_viol_tol": o["constr_viol_tol"], "max_iter": min(o["max_iter"], FATROP_MAX_ITER)}
    solver.cold = LiftedSolver(staged, "cto_cold_fatrop", "fatrop", fatrop_options(staged, common))
    warm = {**common, "mu_init": IPOPT_WARM["mu_init"]}
    solver.warm = LiftedSolver(staged, "cto_warm_fatrop", "fatrop", fatrop_options(staged, warm))
    return solver


def lifted_ipopt_solver(nlp: Nlp, problem: Problem) -> Solver:
    """Ipopt + MUMPS with cto's options on the NLP lifted for fatrop: the lift's check."""
    staged = lift(nlp, problem.steps)
    solver = Solver(nlp, problem.ipopt)
    solver.cold = LiftedSolver(staged, "cto_cold_lifted", "ipopt", {"ipopt": solver.options})
    solver.warm = LiftedSolver(staged, "cto_warm_lifted", "ipopt", {"ipopt": {**IPOPT_WARM, **solver.options}})
    return solver


BACKENDS = {
    b.name: b
    for b in (
        # cto's defaults: MUMPS, AMF ordering (what MUMPS's automatic choice, 7, takes on the
        # shipped problems), no permuting scaling. SCOTCH (3) and PORD (4) are not in the
        # wheel's MUMPS, which then falls back to AMF.
        Backend("mumps"),
        Backend("amd", {"mumps_pivot_order": 0}),
        Backend("metis", {"mumps_pivot_order": 5}),
        Backend("qamd", {"mumps_pivot_order": 6}),
        Backend("spral", {"linear_solver": "spral"}),
        Backend("lifted", build=lifted_ipopt_solver),  # Ipopt on fatrop's form of the NLP
        Backend("fatrop", build=fatrop_solver, isolated=True),  # it can hang (docs/benchmarks.md)
    )
}


@dataclass
class Run:
    """One backend on one problem."""

    backend: str
    setup: float = np.inf
    wall: float = np.inf
    iterations: list[int] = field(default_factory=list)
    linear: float = np.nan  # share of the solver's time
    functions: float = np.nan
    status: str = ""
    objective: float = np.nan
    same: str = ""
    note: str = ""


def solve_once(solver: Solver, problem: Problem) -> tuple[float, np.ndarray, list]:
    t0 = time.perf_counter()
    x, stages, _ = solver.solve(problem.schedule, solver.nlp.x0)
    return time.perf_counter() - t0, x, stages


_TIMING = {
    key: re.compile(rf"^ *{label}\.*: .*wall: +([0-9.eE+-]+)\)", re.MULTILINE)
    for key, label in (("total", "OverallAlgorithm"), ("linear", "PDSystemSolverTotal"), ("functions", "Function Evaluations"))
}


@contextlib.contextmanager
def stdout_to(path: Path) -> Iterator[None]:
    """Send the process's own stdout (where Ipopt prints) to ``path`` for the block."""
    sys.stdout.flush()
    saved = os.dup(1)
    with open(path, "wb") as f:
        os.dup2(f.fileno(), 1)
    try:
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


def ipopt_shares(backend: Backend, nlp: Nlp, problem: Problem) -> tuple[float, float]:
    """(linear, functions) shares of Ipopt's own time over the whole schedule, from one more run
    with its timing statistics."""
    solver = backend.solver(nlp, problem, {"print_timing_statistics": "yes", "print_level": 3})
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "ipopt.txt"
        with stdout_to(out):
            solve_once(solver, problem)
        text = out.read_text(errors="replace")
    sums = {key: sum(float(v) for v in pattern.findall(text)) for key, pattern in _TIMING.items()}
    return sums["linear"] / sums["total"], sums["functions"] / sums["total"]


def lifted_shares(solver: Solver) -> tuple[float, float]:
    """(linear, functions) shares of a lifted solver's calls over every run so far (linear:
    fatrop's Riccati solves, nan for Ipopt on the lifted NLP)."""
    seconds = {k: solver.cold.seconds[k] + solver.warm.seconds[k] for k in solver.cold.seconds}
    return seconds["linear"] / seconds["total"], seconds["functions"] / seconds["total"]


def isolated(solver: Solver, problem: Problem, limit: float) -> tuple[float, np.ndarray, list, tuple[float, float]] | str:
    """Solve in a forked child; (wall, x, stages, shares), or why there is no answer."""
    parent, child = multiprocessing.get_context("fork").Pipe(duplex=False)

    def work() -> None:
        solver.on_event = lambda e: child.send(("stage", e.stats)) if isinstance(e, StageFinished) else None
        wall, x, stages = solve_once(solver, problem)
        child.send(("done", (wall, x, stages, lifted_shares(solver))))

    process = multiprocessing.get_context("fork").Process(target=work, daemon=True)
    process.start()
    finished: list[str] = []
    deadline = time.monotonic() + limit
    said = lambda: f"after stages {' + '.join(finished)}, " if finished else ""
    try:
        while parent.poll(max(deadline - time.monotonic(), 0.0)):
            kind, value = parent.recv()
            if kind == "done":
                return value
            finished.append(f"{value.iterations}{'' if value.success else ' (not converged)'}")
        return f"{said()}no answer from stage {len(finished) + 1} within {limit:g} s"
    except EOFError:
        return f"{said()}the solver process died"
    finally:
        process.kill()
        process.join()


def bench(path: Path, names: list[str], repeat: int, limit: float) -> list[Run]:
    problem = load(path)
    nlp = transcribe(problem)
    runs = {name: Run(name) for name in names}
    solvers: dict[str, Solver] = {}
    for name in names:
        t0 = time.perf_counter()
        try:
            solvers[name] = BACKENDS[name].solver(nlp, problem)
        except NotStaged as e:
            runs[name].note = "cannot be fed: " + str(e)
            continue
        runs[name].setup = time.perf_counter() - t0
    results: dict[str, tuple[np.ndarray, list]] = {}
    for name in [n for n in solvers if BACKENDS[n].isolated]:
        answer = isolated(solvers[name], problem, limit)
        if isinstance(answer, str):
            runs[name].note = answer
            continue
        runs[name].wall, x, stages, (runs[name].linear, runs[name].functions) = answer
        results[name] = (x, stages)
    plain = [n for n in solvers if not BACKENDS[n].isolated]
    for r in range(repeat):
        for name in plain[r % len(plain) :] + plain[: r % len(plain)]:  # rotate the order
            wall, x, stages = solve_once(solvers[name], problem)
            runs[name].wall = min(runs[name].wall, wall)
            results[name] = (x, stages)
    reference = None
    for name in [n for n in names if n in results]:
        x, stages = results[name]
        result = extract(problem, nlp, x, stages, "pending")
        result = check_physics(problem, nlp, x, result)
        now = entry(result, timeline(result, problem.friction), problem.file.sha256, runs[name].wall)
        run = runs[name]
        run.iterations = [s.iterations for s in stages]
        run.status, run.objective = result.status, result.objective
        if BACKENDS[name].build is None:
            run.linear, run.functions = ipopt_shares(BACKENDS[name], nlp, problem)
        elif not BACKENDS[name].isolated:  # an isolated one's came from its child
            run.linear, run.functions = lifted_shares(solvers[name])
        if reference is None:
            reference, run.same = now, "reference"
        else:
            failed = [c.quantity for c in compare(reference, now, Tolerances()) if not c.ok]
            run.same = "yes" if not failed else "no: " + ", ".join(failed[:3]) + (" …" if len(failed) > 3 else "")
    return [runs[name] for name in names]


def row(problem: str, run: Run) -> list[str]:
    if run.note:
        return [problem, run.backend, run.note] + [""] * 8
    total = sum(run.iterations)
    pct = lambda v: f"{100 * v:.0f} %" if np.isfinite(v) else ""
    return [
        problem,
        run.backend,
        run.status,
        f"{total} ({' + '.join(map(str, run.iterations))})",
        f"{run.setup:.2f}",
        f"{run.wall:.2f}",
        f"{1e3 * run.wall / max(total, 1):.1f}",
        pct(run.linear),
        pct(run.functions),
        f"{run.objective:.6g}",
        run.same,
    ]


HEADER = ["problem", "backend", "status", "iterations (per stage)", "setup s", "solve s", "ms/iter", "linear %", "functions %", "objective", "same optimum"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("problems", nargs="*", type=Path, help=f"problem files (default: {', '.join(PROBLEMS)})")
    parser.add_argument("--backends", default=",".join(BACKENDS), help=f"comma-separated, the first is the reference (known: {', '.join(BACKENDS)})")
    parser.add_argument("--repeat", type=int, default=3, help="rounds (minimum wall time)")
    parser.add_argument("--limit", type=float, default=120.0, help="s: the most an isolated backend (fatrop) may take")
    args = parser.parse_args()
    names = args.backends.split(",")
    unknown = [n for n in names if n not in BACKENDS]
    if unknown:
        parser.error(f"unknown backend {unknown[0]!r} (known: {', '.join(BACKENDS)})")
    paths = args.problems or [ROOT / "problems" / p for p in PROBLEMS]
    print("| " + " | ".join(HEADER) + " |")
    print("|" + "|".join("---" for _ in HEADER) + "|", flush=True)
    for path in paths:
        for run in bench(path, names, args.repeat, args.limit):
            print("| " + " | ".join(row(path.name, run)) + " |", flush=True)


if __name__ == "__main__":
    main()
