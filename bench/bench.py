"""Benchmark of the shipped examples: NLP size, build time, solve time, Ipopt iterations per stage.

    python bench/bench.py                     # every problem in problems/
    python bench/bench.py problems/brick.yaml --repeat 5

Prints a Markdown table (docs/benchmarks.md keeps its output). Times are wall-clock medians over
``--repeat`` runs; iterations are those of the last run (they do not vary between runs).
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from cto.pipeline import check_physics
from cto.problem import load
from cto.solver import Solver, extract
from cto.transcription import transcribe

ROOT = Path(__file__).resolve().parent.parent


def bench(path: Path, repeat: int) -> dict[str, str]:
    builds, setups, solves = [], [], []
    for _ in range(repeat):
        t0 = time.perf_counter()
        problem = load(path)
        nlp = transcribe(problem)
        t1 = time.perf_counter()
        solver = Solver(nlp, problem.ipopt)
        t2 = time.perf_counter()
        x, stages, _ = solver.solve(problem.schedule, nlp.x0, warm=problem.warm_start)
        t3 = time.perf_counter()
        builds.append(t1 - t0)
        setups.append(t2 - t1)
        solves.append(t3 - t2)
    result = extract(problem, nlp, x, stages, "pending")
    result = check_physics(problem, nlp, x, result)
    s = nlp.sizes
    return {
        "problem": path.name,
        "contact condition": problem.condition.name,
        "integrator": problem.integrator.name,
        "variables": str(s["variables"]),
        "constraints": str(s["constraints"]),
        "compl. pairs": str(s["complementarity_pairs"]),
        "build s": f"{statistics.median(builds):.3f}",
        "Ipopt setup s": f"{statistics.median(setups):.3f}",
        "solve s": f"{statistics.median(solves):.3f}",
        "iterations (per stage)": f"{sum(st.iterations for st in stages)} ({' + '.join(str(st.iterations) for st in stages)})",
        "status": result.status,
        "max residual": f"{result.residuals.worst():.1e}",
        "floor work J": f"{result.energy.contact_normal_excess:.2g}",
    }


def markdown_table(rows: list[dict[str, str]]) -> str:
    """A Markdown table of rows with the same keys (the header)."""
    header = list(rows[0])
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    return "\n".join(lines + ["| " + " | ".join(row[h] for h in header) + " |" for row in rows])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("problems", nargs="*", type=Path, help="problem files (default: all of problems/)")
    parser.add_argument("--repeat", type=int, default=3, help="runs per problem (median time)")
    args = parser.parse_args()
    paths = args.problems or sorted(p for p in (ROOT / "problems").iterdir() if p.suffix in (".yaml", ".toml"))
    print(markdown_table([bench(p, args.repeat) for p in paths]))


if __name__ == "__main__":
    main()
