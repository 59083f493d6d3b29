"""Code generation of the NLP functions: C compile time against the time it saves per iteration.

    python bench/codegen.py                                  # brick and walker, -O0 and -O1
    python bench/codegen.py problems/brick.yaml --levels 0 1 2 --repeat 3

Each problem is solved as ``cto solve`` does (:class:`cto.solver.Solver`), once with CasADi's
virtual machine evaluating f, g and the derivative functions (today), and once with every one of
them JIT-compiled by CasADi's ``shell`` compiler (the system's ``cc``) with the given flags.
Reported: the compile time (the Ipopt set-up, which the compilation is part of), the solve's
wall time (minimum over ``--repeat``), iterations, and the NLP functions' wall time per
iteration (CasADi's ``t_wall_nlp_*`` of every Ipopt call). Prints a Markdown table.
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import casadi as ca

import cto.solver
from cto.problem import Problem, load
from cto.solver import Solver
from cto.transcription import transcribe

ROOT = Path(__file__).resolve().parent.parent
FUNCTIONS = ("nlp_f", "nlp_g", "nlp_grad_f", "nlp_jac_g", "nlp_hess_l")


class Recorder:
    """An Ipopt instance that sums CasADi's per-function wall times over all its calls."""

    def __init__(self, function: ca.Function) -> None:
        self.function = function
        self.seconds = 0.0

    def __call__(self, **kwargs: Any) -> Any:
        out = self.function(**kwargs)
        stats = self.function.stats()
        self.seconds += sum(stats.get(f"t_wall_{k}", 0.0) for k in FUNCTIONS)
        return out

    def stats(self) -> dict[str, Any]:
        return self.function.stats()


@contextmanager
def compiled(flags: str) -> Iterator[None]:
    """Solvers built inside get every NLP function JIT-compiled with ``flags`` (sources and
    objects in a temporary folder; the loaded libraries outlive it)."""
    derivatives, nlpsol, cwd = cto.solver.derivatives, ca.nlpsol, os.getcwd()
    tmp = tempfile.TemporaryDirectory()
    jit_options = {"flags": flags.split(), "directory": tmp.name + os.sep, "cleanup": False}
    jit = {"jit": True, "compiler": "shell", "jit_options": jit_options, "jit_cleanup": False}  # the folder goes

    def compiled_derivatives(nlp: Any) -> dict[str, ca.Function]:
        out = {}
        for key, fn in derivatives(nlp).items():
            args = [fn.sx_in(i) for i in range(fn.n_in())]
            out[key] = ca.Function(fn.name(), args, fn.call(args), fn.name_in(), fn.name_out(), jit)
        return out

    cto.solver.derivatives = compiled_derivatives
    ca.nlpsol = lambda name, plugin, problem, options: nlpsol(name, plugin, problem, {**options, **jit})  # f and g
    os.chdir(tmp.name)  # the generated C files are written to the working folder
    try:
        yield
    finally:
        cto.solver.derivatives, ca.nlpsol = derivatives, nlpsol
        os.chdir(cwd)
        tmp.cleanup()


def measure(problem: Problem, flags: str | None, repeat: int) -> dict[str, str]:
    nlp = transcribe(problem)
    t0 = time.perf_counter()
    if flags is None:
        solver = Solver(nlp, problem.ipopt)
    else:
        with compiled(flags):
            solver = Solver(nlp, problem.ipopt)
    setup = time.perf_counter() - t0
    solver.cold, solver.warm = Recorder(solver.cold), Recorder(solver.warm)
    walls = []
    for _ in range(repeat):
        solver.cold.seconds = solver.warm.seconds = 0.0
        t0 = time.perf_counter()
        _, stages, _ = solver.solve(problem.schedule, nlp.x0)
        walls.append(time.perf_counter() - t0)
    iterations = sum(s.iterations for s in stages)
    functions = solver.cold.seconds + solver.warm.seconds
    return {
        "problem": problem.file.path.name,
        "functions": "interpreted (CasADi VM)" if flags is None else f"compiled, cc {flags}",
        "set-up s (incl. compile)": f"{setup:.2f}",
        "solve s": f"{min(walls):.3f}",
        "iterations": str(iterations),
        "objective": f"{stages[-1].objective:.6g}",
        "functions ms/iter": f"{1e3 * functions / max(iterations, 1):.3f}",
        "functions share of solve": f"{100 * functions / walls[-1]:.0f} %",
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("problems", nargs="*", type=Path, help="problem files (default: brick.yaml, walker.yaml)")
    parser.add_argument("--levels", nargs="+", default=["0", "1"], help="cc optimisation levels (-O0, -O1, ...), one build each")
    parser.add_argument("--repeat", type=int, default=3, help="solves per build (minimum wall time)")
    args = parser.parse_args()
    if shutil.which("cc") is None:
        parser.exit(1, "no C compiler (cc) on PATH: CasADi cannot compile the NLP functions here\n")
    paths = args.problems or [ROOT / "problems" / "brick.yaml", ROOT / "problems" / "walker.yaml"]
    rows = []
    for path in paths:
        problem = load(path)
        for flags in [None, *(f"-O{level}" for level in args.levels)]:
            rows.append(measure(problem, flags, args.repeat))
            print(rows[-1], flush=True)
    header = list(rows[0])
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    for row in rows:
        print("| " + " | ".join(row[h] for h in header) + " |")


if __name__ == "__main__":
    main()
