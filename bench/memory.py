"""Peak memory of ``cto check`` and ``cto solve`` against the size guard's estimate (cto/size.py).

    python bench/memory.py                              # every case at its own step counts
    python bench/memory.py brick walker --steps 20 200 --max-iter 20

Each case is a shipped problem on N steps over the same horizon: every number of its
``horizon.time_step`` (h, or h_min, h_max and the guess) scaled by N₀/N, and a guess's key
state at the last knot moved to knot N. It is written to a temporary file and run by the CLI
in a child process, whose peak resident memory is its ``ru_maxrss`` (``os.wait4``; KiB on
Linux). ``--max-iter`` caps Ipopt's iterations per stage (default 20: the peak comes with the
symbolic derivatives and the two Ipopt instances, before the first iteration; a full solve of
the brick at N = 200 peaks 8 % higher), so the long cases end in minutes. Prints a Markdown
table of the estimate (variables, Jacobian and Hessian non-zeros, memory) and the measured
peaks; docs/commands.md's size-guard paragraph quotes it.
"""

from __future__ import annotations

import argparse
import copy
import os
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import yaml

from cto.problem import load
from cto.size import estimate
from cto.spec.load import read_data

ROOT = Path(__file__).resolve().parent.parent
CASES: dict[str, tuple[str, tuple[int, ...]]] = {
    "brick": ("problems/brick.yaml", (20, 200, 2000)),
    "double_pendulum": ("problems/double_pendulum.yaml", (40, 400, 4000)),
    "finger": ("problems/finger.toml", (25, 250)),
    "box_push": ("problems/box_push.yaml", (20, 200)),
    "gripper_hit": ("problems/gripper_hit.yaml", (20, 200)),
    "walker": ("problems/walker.yaml", (30, 300)),
}


def on_steps(data: dict[str, Any], N: int) -> dict[str, Any]:
    """The problem ``data`` on ``N`` steps over the same horizon."""
    out = copy.deepcopy(data)
    horizon = out["horizon"]
    ratio = horizon["steps"] / N
    for key, value in horizon["time_step"].items():
        if isinstance(value, (int, float)):
            horizon["time_step"][key] = value * ratio
    for state in (out.get("initial_guess") or {}).get("states", []):
        if state.get("knot") == horizon["steps"]:
            state["knot"] = N
    horizon["steps"] = N
    return out


def write_case(case: str, N: int, max_iter: int | None, folder: Path) -> Path:
    """The case on ``N`` steps as a YAML file in ``folder`` (its robot's path made absolute)."""
    path = ROOT / CASES[case][0]
    _, data = read_data(path)
    data = on_steps(data, N)
    data["robot"]["urdf"] = str((path.parent / data["robot"]["urdf"]).resolve())
    if max_iter is not None:
        data.setdefault("solver", {}).setdefault("ipopt", {})["max_iter"] = max_iter
    out = folder / f"{case}_{N}.yaml"
    out.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return out


def peak_mb(args: list[str]) -> tuple[float, int]:
    """Peak resident memory (MB) of ``cto ARGS`` in a child process, and its exit status."""
    child = subprocess.Popen([sys.executable, "-m", "cto.cli", *args], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(child.pid, 0)
    return usage.ru_maxrss * 1024 / 1e6, os.waitstatus_to_exitcode(status)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("cases", nargs="*", help=f"of {', '.join(CASES)} (default: all)")
    parser.add_argument("--steps", type=int, nargs="+", help="step counts (default: each case's own)")
    parser.add_argument("--max-iter", type=int, default=20, help="Ipopt's max_iter per stage (default 20)")
    args = parser.parse_args()
    if unknown := set(args.cases) - set(CASES):
        parser.error(f"unknown cases {sorted(unknown)}")
    no_limit = ["--max-variables", "1000000000", "--max-memory", "1000000"]
    print("| problem | N | variables ≥ | Jacobian nnz | Hessian nnz | estimate MB | check MB | solve MB | estimate / solve |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for case in args.cases or list(CASES):
            for N in args.steps or CASES[case][1]:
                path = write_case(case, N, args.max_iter, Path(tmp))
                size = estimate(load(path))
                check, _ = peak_mb(["check", str(path), *no_limit])
                solve, code = peak_mb(["solve", str(path), "-q", "-o", str(Path(tmp) / "out.mcap"), *no_limit])
                failed = "" if code in (0, 1) else f" (exit {code})"
                print(
                    f"| {case} | {N} | {size.variables:,} | {size.jacobian:,} | {size.hessian:,} | {size.memory / 1e6:,.0f} "
                    f"| {check:,.0f} | {solve:,.0f}{failed} | {size.memory / 1e6 / solve:.2f} |",
                    flush=True,
                )


if __name__ == "__main__":
    main()
