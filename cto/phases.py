"""Where the time of one ``cto solve`` goes, phase by phase (``cto solve --profile``, bench/phases.py).

Phases, in order, each in wall seconds and in this process's CPU seconds (on a shared machine the
CPU seconds are the steadier measure; start-up's are the interpreter's own):

- ``start-up``: the interpreter and the imports, up to the command's first line (wall: Linux
  only, from the process's start time, to the kernel's 10 ms clock ticks);
- ``load``: the problem file, its URDF, the checks and lints, up to ``Building``;
- ``build``: the symbolic transcription (``Building`` → ``Built``);
- ``set-up``: the derivatives and both Ipopt instances (``Built`` → ``SolverReady``);
- ``iterations``: every Ipopt run, its wall time split into the NLP functions' evaluations
  (``f``, ``g``, ``grad_f``, ``jac_g``, ``hess_l``), cto's progress callback, and Ipopt itself
  (its linear solver and its own algebra: the rest of the run);
- ``checks``: everything after the set-up that is not an Ipopt run (the between-stage work, a
  refined solve's finer levels, the physics checks, the energy audit and the replay);
- ``write``: the result file.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field
from typing import Any

from cto.solve import NLP_FUNCTIONS, Building, Built, Event, RunTimed, SolverReady

PHASES = ("start-up", "load", "build", "set-up", "iterations", "checks", "write")


def process_age() -> float | None:
    """Wall seconds since this process started (Linux: /proc), None where that cannot be read."""
    try:
        with open("/proc/self/stat") as f:
            started = int(f.read().rsplit(")", 1)[1].split()[19])  # field 22: starttime, in clock ticks
        with open("/proc/uptime") as f:
            uptime = float(f.read().split()[0])
        return max(uptime - started / os.sysconf("SC_CLK_TCK"), 0.0)
    except (OSError, ValueError, IndexError):
        return None


@dataclass
class Profile:
    """A solver-event consumer that timestamps the phases (see the module docstring) on both
    clocks; the command marks ``entry``, ``planned`` and ``written`` itself."""

    marks: dict[str, tuple[float, float]] = field(default_factory=dict)  # name -> (wall, CPU) s
    runs: list[RunTimed] = field(default_factory=list)
    startup: tuple[float | None, float] = (None, 0.0)

    def enter(self) -> None:
        """The command's first line: start-up ends."""
        self.startup = (process_age(), time.process_time())
        self.mark("entry")

    def mark(self, name: str) -> None:
        self.marks.setdefault(name, (time.perf_counter(), time.process_time()))

    def __call__(self, event: Event) -> None:
        if isinstance(event, Building):
            self.mark("building")
        elif isinstance(event, Built):
            self.mark("built")
        elif isinstance(event, SolverReady):
            self.mark("ready")
        elif isinstance(event, RunTimed):
            self.runs.append(event)

    def phases(self, clock: int) -> dict[str, float | None]:
        """Seconds per phase on ``clock`` (0 wall, 1 CPU); None for a phase whose ends were
        not seen (an interrupted solve, start-up's wall time off Linux)."""
        m = self.marks
        between = lambda a, b: m[b][clock] - m[a][clock] if a in m and b in m else None  # noqa: E731
        runs = sum(r.cpu if clock else r.wall for r in self.runs)
        after_setup = between("ready", "planned")
        return {
            "start-up": self.startup[clock],
            "load": between("entry", "building"),
            "build": between("building", "built"),
            "set-up": between("built", "ready"),
            "iterations": runs,
            "checks": None if after_setup is None else after_setup - runs,
            "write": between("planned", "written"),
        }

    def iterations(self) -> dict[str, Any]:
        """The Ipopt runs together: their iterations, and wall seconds in each NLP function, in
        the progress callback and in Ipopt itself."""
        evaluations = {name: sum(r.evaluations.get(name, 0.0) for r in self.runs) for name in NLP_FUNCTIONS}
        callback = sum(r.callback for r in self.runs)
        wall = sum(r.wall for r in self.runs)
        return {
            "count": sum(r.iterations for r in self.runs),
            "runs": len(self.runs),
            "evaluations": evaluations,
            "callback": callback,
            "ipopt": wall - sum(evaluations.values()) - callback,
        }

    def as_dict(self) -> dict[str, Any]:
        wall, cpu = self.phases(0), self.phases(1)
        total = lambda p: sum(v for v in p.values() if v is not None)  # noqa: E731
        return {"wall": wall, "cpu": cpu, "total": {"wall": total(wall), "cpu": total(cpu)}, "iterations": self.iterations()}


def profile_rows(data: dict[str, Any]) -> list[tuple[str, str, str, str]]:
    """(phase, wall s, share of the wall total, CPU s) rows of :meth:`Profile.as_dict`, the
    iterations' wall time split under them with milliseconds per iteration."""
    total = data["total"]["wall"] or 1.0
    its = data["iterations"]
    count = max(its["count"], 1)
    seconds = lambda s: "–" if s is None else f"{s:.3f}"  # noqa: E731
    share = lambda s: "" if s is None else f"{100 * s / total:.1f} %"  # noqa: E731
    rows = []
    for name in PHASES:
        wall, cpu = data["wall"][name], data["cpu"][name]
        label = f"iterations ({its['count']} in {its['runs']} runs)" if name == "iterations" else name
        rows.append((label, seconds(wall), share(wall), seconds(cpu)))
        if name == "iterations":
            parts = {**{f"eval {k}": v for k, v in its["evaluations"].items()}, "progress callback": its["callback"], "Ipopt itself": its["ipopt"]}
            rows += [(f"  {part}", seconds(s), share(s), f"{1e3 * s / count:.2f} ms/it") for part, s in parts.items()]
    rows.append(("total", seconds(data["total"]["wall"]), "100 %", seconds(data["total"]["cpu"])))
    return rows
