"""Scaling in N: the same problem on finer time grids (same horizon), iterations and time per iteration.

    python bench/scaling.py                          # brick N = 20 … 320, walker N = 30, 60, 120
    python bench/scaling.py brick --steps 20 80 320 --repeat 3
    python bench/scaling.py walker --steps 120 --max-iter 3000
    python bench/scaling.py brick --ipopt mumps_pivot_order=5 --ipopt linear_solver=spral
    python bench/scaling.py --refine             # each case refined from its smallest N
    python bench/scaling.py brick --steps 320 --refine 20 80

The brick (problems/brick.yaml, 20 steps of 0.05 s) keeps its 1 s horizon: h = 1/N. The walker
(problems/walker.yaml, 30 free steps h ∈ [0.01, 0.05] s, guess 0.03 s) keeps its range of
horizons: h_min, h_max and the guess are scaled by 30/N, and the guess's last key state moves to
knot N. Each case is the problem file with those values overridden at their key paths (as
``cto batch`` does), so it is validated like any problem file.

``--refine [STEPS ...]`` solves each case with ``solver.refine: {steps: STEPS}`` (default: the
case's smallest N), for every N larger than the last of them.

Prints a Markdown table (docs/benchmarks.md keeps its output). Iterations are Ipopt's, per stage (they
do not vary between runs), summed over the levels of a refined solve. Wall times are the
minimum over ``--repeat`` runs (this machine is shared: the minimum is the least disturbed):
"set-up s" builds the derivatives and the Ipopt instances, "solve s" runs the schedule; a
refined solve does both for every level, so its whole time after building the finest NLP is
under "solve s". "ms/iter" is the solve's wall time per iteration; "linear ms/iter" is Ipopt's
own time outside the NLP function evaluations and the progress callback (the KKT
factorisations and solves: CasADi's ``t_wall_*`` statistics subtracted from each Ipopt call's
wall time) per iteration.
"""

from __future__ import annotations

import argparse
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import casadi as ca
import yaml

from bench import markdown_table  # bench/bench.py, beside this script
from cto.batch import apply_overrides
from cto.pipeline import check_physics
from cto.problem import Problem, compile_problem
from cto.refine import solve_refined
from cto.solver import Solver, extract
from cto.spec.load import load_problem, read_data
from cto.spec.parse import Where
from cto.transcription import transcribe

ROOT = Path(__file__).resolve().parent.parent
FUNCTIONS = ("nlp_f", "nlp_g", "nlp_grad_f", "nlp_jac_g", "nlp_hess_l", "callback_fun")


@dataclass(frozen=True)
class Case:
    """A problem file and the overrides that put it on ``N`` steps over the same horizon."""

    file: str
    overrides: Callable[[int], dict[str, Any]]
    steps: tuple[int, ...]


def brick(N: int) -> dict[str, Any]:
    return {"horizon.steps": N, "horizon.time_step.h": 1.0 / N}


def walker(N: int) -> dict[str, Any]:
    r = 30 / N
    return {
        "horizon.steps": N,
        "horizon.time_step.h_min": 0.01 * r,
        "horizon.time_step.h_max": 0.05 * r,
        "horizon.time_step.guess": 0.03 * r,
        "initial_guess.states[1].knot": N,
    }


CASES = {
    "brick": Case("problems/brick.yaml", brick, (20, 40, 80, 160, 320)),
    "walker": Case("problems/walker.yaml", walker, (30, 60, 120)),
}


def variant(case: Case, N: int, ipopt: dict[str, Any], refine: tuple[int, ...] = ()) -> Problem:
    """The case's problem on ``N`` steps, with extra Ipopt options, refined from ``refine``."""
    path = ROOT / case.file
    _, base = read_data(path)
    data = apply_overrides(base, case.overrides(N), Where(path.name), path.name)
    solver = data.setdefault("solver", {})
    solver["ipopt"] = {**solver.get("ipopt", {}), **ipopt}
    if refine:
        solver["refine"] = {"steps": list(refine)}
    pf = load_problem(path, data)
    return compile_problem(replace(pf, text=yaml.safe_dump(data, sort_keys=True)))


class _Recording:
    """An Ipopt instance that keeps the statistics of every call (one per stage)."""

    def __init__(self, solver: ca.Function, log: list[dict[str, Any]]) -> None:
        self._solver, self._log = solver, log

    def __call__(self, **kwargs: Any) -> Any:
        t0 = time.perf_counter()
        out = self._solver(**kwargs)
        self._log.append({**self._solver.stats(), "wall": time.perf_counter() - t0})
        return out

    def stats(self) -> dict[str, Any]:
        return self._solver.stats()


def run(problem: Problem) -> dict[str, Any]:
    """Solve once; wall time of the solve, Ipopt statistics per stage and the checked result."""
    nlp = transcribe(problem)
    setup = linear = float("nan")
    if problem.refine is None:
        t0 = time.perf_counter()
        solver = Solver(nlp, problem.ipopt)
        setup = time.perf_counter() - t0
        calls: list[dict[str, Any]] = []
        solver.cold, solver.warm = _Recording(solver.cold, calls), _Recording(solver.warm, calls)
        t0 = time.perf_counter()
        x, stages, _ = solver.solve(problem.schedule, nlp.x0, warm=problem.warm_start)
        wall = time.perf_counter() - t0
        functions = sum(c.get(f"t_wall_{f}", 0.0) for c in calls for f in FUNCTIONS)
        linear = sum(c["wall"] for c in calls) - functions
    else:
        t0 = time.perf_counter()
        refined = solve_refined(problem, nlp)
        wall = time.perf_counter() - t0
        nlp, x, stages = refined.nlp, refined.x, refined.stages
    result = extract(problem, nlp, x, stages, "pending")
    result = check_physics(problem, nlp, x, result)
    return {"setup": setup, "wall": wall, "linear": linear, "stages": stages, "result": result, "sizes": nlp.sizes}


def bench(case: Case, N: int, repeat: int, ipopt: dict[str, Any], refine: tuple[int, ...] = ()) -> dict[str, str]:
    problem = variant(case, N, ipopt, tuple(r for r in refine if r < N) if refine and N > refine[-1] else ())
    runs = [run(problem) for _ in range(repeat)]
    best = min(runs, key=lambda r: r["wall"])
    stages, result = best["stages"], best["result"]
    iterations = sum(s.iterations for s in stages)
    per = lambda t: "-" if math.isnan(t) else f"{1e3 * t / max(iterations, 1):.2f}"
    return {
        "problem": Path(case.file).name,
        "N": str(N),
        "refined from": ", ".join(str(n) for n in problem.refine.steps) if problem.refine else "-",
        "variables": str(best["sizes"]["variables"]),
        "constraints": str(best["sizes"]["constraints"]),
        "iterations (per stage)": f"{iterations} ({' + '.join(str(s.iterations) for s in stages)})",
        "fine-grid iterations": str(sum(s.iterations for s in stages if " N=" not in s.method)),
        "set-up s": f"{min(r['setup'] for r in runs):.2f}" if problem.refine is None else "-",
        "solve s": f"{best['wall']:.2f}",
        "ms/iter": per(best["wall"]) if problem.refine is None else "-",
        "linear ms/iter": per(best["linear"]),
        "status": result.status,
        "objective": f"{result.objective:.6g}",
    }


def parse_option(text: str) -> tuple[str, Any]:
    name, _, value = text.partition("=")
    return name, yaml.safe_load(value)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", nargs="*", choices=[*CASES, []], help="which problems (default: all)")
    parser.add_argument("--steps", type=int, nargs="+", help="values of N (default: each case's own)")
    parser.add_argument("--repeat", type=int, default=1, help="runs per N (minimum wall time)")
    parser.add_argument("--max-iter", type=int, help="Ipopt's max_iter per stage")
    parser.add_argument("--ipopt", type=parse_option, action="append", default=[], help="an Ipopt option NAME=VALUE")
    parser.add_argument("--refine", type=int, nargs="*", help="refine from these steps (none given: the case's smallest N)")
    args = parser.parse_args()
    ipopt = dict(args.ipopt) | ({"max_iter": args.max_iter} if args.max_iter else {})
    rows = []
    for name in args.cases or list(CASES):
        case = CASES[name]
        refine = () if args.refine is None else tuple(args.refine) or case.steps[:1]
        for N in args.steps or case.steps:
            rows.append(bench(case, N, args.repeat, ipopt, refine))
            print("| " + " | ".join(rows[-1].values()) + " |", flush=True)  # progress, row by row
    print("\n" + markdown_table(rows))


if __name__ == "__main__":
    main()
