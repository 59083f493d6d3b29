"""Start-up: whole-process wall time of CLI commands, and where `cto solve problems/brick.yaml` spends it.

    python bench/startup.py                  # 7 runs of each command
    python bench/startup.py --repeat 15

Each command runs in a fresh interpreter (``python -m cto.cli ...``, from the repository root);
its wall time includes the interpreter's start. Prints two Markdown tables (docs/benchmarks.md keeps
their output): the minimum and median over ``--repeat`` runs of each command (the machine is
shared: the minimum is the least disturbed run), then the brick's solve cut into phases, each
the minimum over the runs, measured in a fresh interpreter that does what ``cto solve`` does step
by step. Python's bytecode cache matters: with ``PYTHONDONTWRITEBYTECODE`` set, cto's own
modules are compiled again on every start; the first line says which.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

PHASES = r"""
import sys, time
marks = [("interpreter start", time.perf_counter())]
def mark(name): marks.append((name, time.perf_counter()))
import numpy; mark("import numpy")
import casadi; mark("import casadi")
import pinocchio; mark("import pinocchio")
import typer, rich.console; mark("import typer, rich")
import pydantic; mark("import pydantic (typer's argument coercion)")
import foxglove, mcap.reader; mark("import foxglove, mcap")
from cto.pipeline import check_physics
from cto.problem import load
from cto.solver import Solver, extract
from cto.transcription import transcribe
from cto.io import write_record
from cto.report import problem_summary
import cto.cli; mark("import cto's modules")
problem = load("problems/brick.yaml"); mark("load the problem file")
nlp = transcribe(problem); mark("build the NLP")
solver = Solver(nlp, problem.ipopt); mark("Ipopt set-up (derivatives, 2 nlpsol)")
x, stages, log = solver.solve(problem.schedule, nlp.x0); mark("Ipopt, 3 stages")
result = extract(problem, nlp, x, stages, status="pending")
result = check_physics(problem, nlp, x, result); mark("physics check (residuals, energy, replay)")
from cto.modes import timeline
from cto.pipeline import Plan
record = Plan(problem, nlp, result, timeline(result, problem.friction), log, solver.options).record()
write_record(sys.argv[1], record, model=problem, mesh_dir=problem.robot.urdf.parent); mark("write the MCAP (scene included)")
for (_, a), (name, b) in zip(marks, marks[1:]):
    print(f"{name}\t{b - a}")
"""


def wall(argv: list[str]) -> float:
    t0 = time.perf_counter()
    subprocess.run(argv, cwd=ROOT, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def commands(folder: Path) -> list[tuple[str, list[str]]]:
    result = folder / "brick.mcap"
    cli = [sys.executable, "-m", "cto.cli"]
    subprocess.run([*cli, "solve", "problems/brick.yaml", "-q", "-o", str(result)], cwd=ROOT, check=True,
                   stdout=subprocess.DEVNULL)
    return [
        ("cto --help", [*cli, "--help"]),
        ("cto check problems/brick.yaml", [*cli, "check", "problems/brick.yaml"]),
        ("cto solve problems/brick.yaml", [*cli, "solve", "problems/brick.yaml", "-o", str(folder / "again.mcap")]),
        ("cto inspect brick.mcap", [*cli, "inspect", str(result)]),
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7, help="runs of each command")
    args = parser.parse_args()
    cached = "off (PYTHONDONTWRITEBYTECODE)" if os.environ.get("PYTHONDONTWRITEBYTECODE") else "on"
    print(f"bytecode cache {cached}, {args.repeat} runs each\n")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        print("| command | min s | median s |\n|---|---|---|")
        for name, argv in commands(folder):
            times = [wall(argv) for _ in range(args.repeat)]
            print(f"| `{name}` | {min(times):.2f} | {statistics.median(times):.2f} |")
        start = min(wall([sys.executable, "-c", "pass"]) for _ in range(args.repeat))
        phases: dict[str, list[float]] = {"interpreter start (python -c pass)": [start]}
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            run = subprocess.run([sys.executable, "-c", PHASES, str(folder / "phases.mcap")], cwd=ROOT, check=True,
                                 capture_output=True, text=True)
            total = time.perf_counter() - t0
            rows = [line.split("\t") for line in run.stdout.splitlines()]
            for name, seconds in rows:
                phases.setdefault(name, []).append(float(seconds))
            rest = total - start - sum(float(s) for _, s in rows)
            phases.setdefault("exit (freeing CasADi's graphs, Ipopt, the modules)", []).append(rest)
        print("\n| `cto solve problems/brick.yaml`, phase | min ms |\n|---|---|")
        for name, times in phases.items():
            print(f"| {name} | {1000 * min(times):.0f} |")


if __name__ == "__main__":
    main()
