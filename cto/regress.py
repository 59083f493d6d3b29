"""Regression runs: solve problems and compare each with a stored baseline.

A baseline entry keeps what must hold (status, objective, residuals, the mode sequence of every
contact and limit row), what may grow only so far (Ipopt's iterations: the number that says a
change made a problem harder, exact on one machine and free of its load) and what is only
reported (wall time; a slowdown fails only when a limit is given). Problems are keyed by their path relative to the baseline file, so the
baseline works from any working directory. The file is JSON with sorted keys and floats rounded
to fixed significant digits, so the same results always give the same bytes.
"""

from __future__ import annotations

import json
import math
import os
import re
import time
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from contextlib import AbstractContextManager, nullcontext
from dataclasses import asdict, dataclass, field, replace
from difflib import SequenceMatcher
from pathlib import Path
from typing import Any

from cto.errors import CtoError, SpecError
from cto.modes import Timeline
from cto.paths import check_output_dir, check_output_file, write_text
from cto.result import Result
from cto.spec.parse import Where, check, parse_dataclass
from cto.verify import TOLERANCE

VERSION = 1
_DIGITS = {"objective": 10, "residual": 3, "time": 3}  # significant digits kept in the file
_RUN = re.compile(r"(\S+)\*(\d+)")


@dataclass(frozen=True, kw_only=True)
class Entry:
    """What one solve of a problem gave, as stored in the baseline.

    ``modes``: per contact or limit row, its per-step modes run-length encoded
    (``stick*2 slide+*15 stick*3``). ``wall_time``: s, load to verified result. ``slow``: a long
    solve, run only when asked (``cto regress --slow``).
    """

    problem_sha256: str
    status: str
    objective: float
    residuals: dict[str, float]  # the fields of cto.result.Residuals
    modes: dict[str, str]
    physical: dict[str, bool] = field(default_factory=dict)  # verdict check name -> held (cto.physical)
    iterations: int = field(metadata=check(minimum=0))
    wall_time: float = field(metadata=check(minimum=0.0))
    slow: bool = False

    def sequence(self, row: str) -> list[str]:
        """The modes a row goes through, repeats merged (as ``Timeline.sequence``)."""
        return [mode for mode, _ in _runs(self.modes[row])]

    def aggregate(self) -> list[tuple[str, ...]]:
        """The aggregate mode of each step: one state per row, rows in name order."""
        rows = [[mode for mode, n in _runs(self.modes[r]) for _ in range(n)] for r in sorted(self.modes)]
        return list(zip(*rows))


@dataclass(frozen=True, kw_only=True)
class Baseline:
    """The baseline file: an entry per problem, keyed by its path relative to the file."""

    version: int = VERSION
    problems: dict[str, Entry] = field(default_factory=dict)


def entry(result: Result, timeline: Timeline, problem_sha256: str, wall_time: float) -> Entry:
    """The baseline entry of a result, rounded as the file stores it."""
    residuals = asdict(result.residuals) if result.residuals is not None else {}
    return Entry(
        problem_sha256=problem_sha256,
        status=result.status,
        objective=_round(result.objective, _DIGITS["objective"]),
        residuals={k: _round(v, _DIGITS["residual"]) for k, v in residuals.items()},
        modes={
            row: " ".join(f"{s.mode}*{s.last_step - s.first_step + 1}" for s in segments)
            for row, segments in timeline.segments().items()
        },
        physical={c.name: c.ok for c in result.verdict.checks},
        iterations=result.iterations,
        wall_time=_round(wall_time, _DIGITS["time"]),
    )


def _round(x: float, digits: int) -> float:
    return float(f"{float(x):.{digits}g}")


def _runs(encoded: str) -> list[tuple[str, int]]:
    return [(m[1], int(m[2])) for m in _RUN.finditer(encoded)]


def read_baseline(path: Path) -> Baseline:
    """Read and check a baseline file; SpecError naming the file and key path if it is wrong."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except OSError as e:
        raise SpecError(path.name, "", f"cannot read the baseline ({e.strerror}); create it with --update") from None
    except json.JSONDecodeError as e:
        raise SpecError(path.name, "", f"invalid JSON at line {e.lineno}: {e.msg}") from None
    where = Where(path.name)
    baseline = parse_dataclass(Baseline, data, where)
    if baseline.version != VERSION:
        raise where.key("version").error(f"expected version {VERSION}, got {baseline.version}")
    for key, e in baseline.problems.items():
        for row, encoded in e.modes.items():
            if " ".join(f"{s}*{n}" for s, n in _runs(encoded)) != encoded or not encoded:
                at = where.key("problems").key(key).key("modes").key(row)
                raise at.error(f"expected runs of modes such as 'stick*2 slide+*15', got {encoded!r}")
    return baseline


def dumps(baseline: Baseline) -> str:
    """The file text: sorted keys, two-space indent, a final newline (``slow`` only where true)."""
    data = asdict(baseline)
    for e in data["problems"].values():
        if not e["slow"]:
            del e["slow"]
    return json.dumps(data, sort_keys=True, indent=2) + "\n"


def write_baseline(path: Path, baseline: Baseline) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text(path, dumps(baseline))


def key(problem: Path, baseline_path: Path) -> str:
    """How the baseline names ``problem``: its path relative to the baseline's folder."""
    return Path(os.path.relpath(Path(problem).resolve(), Path(baseline_path).resolve().parent)).as_posix()


def problem_path(key: str, baseline_path: Path) -> Path:
    """The problem file a baseline key names, as a path relative to where ``baseline_path`` is."""
    return Path(os.path.normpath(Path(baseline_path).parent / key))


@dataclass(frozen=True)
class Tolerances:
    """When a result still holds. ``residual_ceiling``: a residual may grow up to this (or up to
    its baseline value, if larger). ``mode_similarity``: None compares each row's mode sequence
    exactly, a number in (0, 1] is the least difflib ratio of the per-step aggregate modes.
    ``max_slowdown``: None only reports wall times, a number fails a run slower by more.
    ``iteration_growth``: a run fails with more than ``iteration_growth × baseline +
    ITERATION_SLACK`` Ipopt iterations (None only reports them). The slack keeps a small
    problem's count (a few tens) from failing on a few more iterations that another BLAS or CPU
    takes; the factor catches what matters, a change that makes a stage crawl."""

    objective_rtol: float = 1e-4
    residual_ceiling: float = TOLERANCE
    mode_similarity: float | None = None
    max_slowdown: float | None = None
    iteration_growth: float | None = 1.25


ITERATION_SLACK = 20  # iterations always allowed beyond the baseline's (Tolerances)


@dataclass(frozen=True)
class Check:
    """One compared quantity: ``status``, ``objective``, ``residuals.<name>``, ``modes`` or
    ``modes.<row>``, ``iterations``, ``wall_time`` or ``problem`` (file changed: informative)."""

    quantity: str
    baseline: Any
    current: Any
    ok: bool
    note: str = ""
    measure: float | None = None  # what was held to a limit, where it is not the value itself (a ratio)

    @property
    def changed(self) -> bool:
        return self.baseline != self.current

    def describe(self) -> str:
        text = f"{self.quantity}: {_show(self.baseline)} → {_show(self.current)}"
        return f"{text} ({self.note})" if self.note else text


def _show(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list):
        return " ".join(map(str, value)) or "(none)"
    return str(value)


_VIOLATIONS = {"min_gap": -1.0, "min_force": -1.0}  # these are violated when negative


def compare(base: Entry, now: Entry, tol: Tolerances) -> list[Check]:
    """Every check of ``now`` against ``base``, in a fixed order."""
    checks = [Check("status", base.status, now.status, now.status == base.status)]
    rel = abs(now.objective - base.objective) / abs(base.objective) if base.objective else abs(now.objective)
    ok = math.isclose(now.objective, base.objective, rel_tol=tol.objective_rtol)
    note = "" if ok else f"relative change {rel:.1e} > rtol {tol.objective_rtol:g}"
    checks.append(Check("objective", base.objective, now.objective, ok, note, rel))
    for name in sorted(set(base.residuals) | set(now.residuals)):
        sign = _VIOLATIONS.get(name, 1.0)
        b, n = base.residuals.get(name, math.nan), now.residuals.get(name, math.nan)
        ceiling = max(tol.residual_ceiling, sign * b) if not math.isnan(b) else tol.residual_ceiling
        ok = sign * n <= ceiling
        checks.append(
            Check(f"residuals.{name}", b, n, ok, "" if ok else f"{'-' if sign < 0 else ''}{name} above {ceiling:.1e}")
        )
    for name in sorted(base.physical):
        held = now.physical.get(name, False)
        ok = held or not base.physical[name]
        checks.append(Check(f"physical.{name}", base.physical[name], held, ok, "" if ok else "the physical check no longer holds"))
    checks += _modes(base, now, tol.mode_similarity)
    checks.append(_iterations(base.iterations, now.iterations, tol.iteration_growth))
    ratio = now.wall_time / base.wall_time if base.wall_time > 0 else math.inf
    slow = tol.max_slowdown is not None and ratio > tol.max_slowdown
    limit = f" > {tol.max_slowdown:g}×" if slow else ""
    checks.append(Check("wall_time", base.wall_time, now.wall_time, not slow, f"{ratio:.2f}×{limit}", ratio))
    if base.problem_sha256 != now.problem_sha256:
        checks.append(
            Check("problem", base.problem_sha256[:12], now.problem_sha256[:12], True, "the problem file changed")
        )
    return checks


def _iterations(base: int, now: int, growth: float | None) -> Check:
    limit = math.inf if growth is None else growth * base + ITERATION_SLACK
    ok = now <= limit
    note = f"{now - base:+d}" + ("" if ok else f", more than {growth:g} × {base} + {ITERATION_SLACK} = {limit:.0f}")
    return Check("iterations", base, now, ok, note, now / base if base else math.inf)


def _modes(base: Entry, now: Entry, similarity: float | None) -> list[Check]:
    if similarity is not None:
        ratio = SequenceMatcher(None, base.aggregate(), now.aggregate(), autojunk=False).ratio()
        ok = sorted(base.modes) == sorted(now.modes) and ratio >= similarity
        note = f"similarity {ratio:.3f} {'<' if ratio < similarity else '≥'} {similarity:g}"
        return [Check("modes", f"{len(base.aggregate())} steps", f"{len(now.aggregate())} steps", ok, note, ratio)]
    if sorted(base.modes) != sorted(now.modes):
        return [Check("modes", sorted(base.modes), sorted(now.modes), False, "the contact and limit rows differ")]
    return [
        Check(f"modes.{row}", base.sequence(row), now.sequence(row), base.sequence(row) == now.sequence(row))
        for row in sorted(base.modes)
    ]


@dataclass(frozen=True)
class Report:
    """The checks of one problem."""

    name: str  # the problem file as shown to the user
    checks: list[Check]
    wall_time: float

    @property
    def ok(self) -> bool:
        return all(c.ok for c in self.checks)

    def failures(self) -> list[Check]:
        return [c for c in self.checks if not c.ok]


def solve(problem: Path, output: Path) -> Entry:
    """Solve ``problem``, keep its MCAP in folder ``output`` as ``<file name>.mcap``, return its entry."""
    from cto.io import write_record
    from cto.pipeline import plan
    from cto.problem import load

    start = time.perf_counter()
    solved = plan(load(problem))
    wall_time = time.perf_counter() - start
    Path(output).mkdir(parents=True, exist_ok=True)
    write_record(Path(output) / f"{Path(problem).name}.mcap", solved.record(), model=solved.problem, mesh_dir=solved.problem.robot.urdf.parent)
    return entry(solved.result, solved.timeline, solved.problem.file.sha256, wall_time)


@dataclass(frozen=True)
class Run:
    """What one regression run did. ``solved``: each problem run, in order, with its entry now
    (``slow`` as the baseline will store it); ``reports``: each one's checks against the
    baseline (none with ``update``); ``skipped``: the baseline keys left out as slow;
    ``runs``: the folder that holds each run's MCAP."""

    solved: tuple[tuple[Path, Entry], ...]
    reports: tuple[Report, ...]
    skipped: tuple[str, ...]
    runs: Path

    @property
    def failed(self) -> int:
        """How many problems regressed."""
        return sum(not r.ok for r in self.reports)


def run(
    problems: Sequence[Path] | None,
    baseline: Path,
    tol: Tolerances,
    *,
    update: bool = False,
    output: Path | None = None,
    junit: Path | None = None,
    slow: bool = False,
    solving: Callable[[Path], AbstractContextManager[object]] = lambda _: nullcontext(),
) -> Run:
    """Solve ``problems`` (default: the baseline's, its slow entries only with ``slow``, else
    every problem file in problems/) and compare each with the baseline file; with ``update``
    store them in it instead (other entries kept; with ``slow`` the given problems are marked
    slow). Each run's MCAP goes to ``output`` (default: runs/ beside the baseline), a JUnit
    report to ``junit`` if given; every file is written by :func:`cto.paths.atomic`.

    The output paths, the baseline and every problem are checked before the first solve;
    CtoError (or OSError) if one is wrong. ``solving(path)`` is entered around each solve (a
    progress display)."""
    given = list(problems or [])
    runs = Path(output) if output is not None else Path(baseline).parent / "runs"
    check_output_dir(runs, given)
    if update:
        check_output_file(baseline, given, create_folder=True)
    if junit is not None:
        check_output_file(junit, [*given, baseline])
    known = Baseline() if update and not Path(baseline).exists() else read_baseline(baseline)
    paths, skipped = _problems(given, known.problems, baseline, update, slow)
    solved, reports = [], []
    for path in paths:
        name = key(path, baseline)
        with solving(path):
            marked = known.problems[name].slow if name in known.problems else False
            now = replace(solve(path, runs), slow=marked or (update and slow and bool(given)))
        solved.append((path, now))
        if not update:
            reports.append(Report(str(path), compare(known.problems[name], now, tol), now.wall_time))
    if update:
        write_baseline(baseline, Baseline(problems={**known.problems, **{key(p, baseline): e for p, e in solved}}))
    elif junit is not None:
        write_text(junit, junit_xml(reports))
    return Run(tuple(solved), tuple(reports), tuple(skipped), runs)


def _problems(problems: list[Path], known: dict[str, Entry], baseline: Path, update: bool,
              slow: bool) -> tuple[list[Path], list[str]]:
    """The problems to run: those given, else the baseline's (its slow entries only with
    ``slow``), else all of problems/; each checked. Also the baseline keys left out as slow."""
    skipped: list[str] = []
    if problems:
        paths = list(problems)
    elif known:
        skipped = sorted(k for k, e in known.items() if e.slow and not slow)
        paths = [problem_path(k, baseline) for k in sorted(known) if k not in skipped]
    else:
        paths = sorted(p for p in Path("problems").glob("*") if p.suffix.lower() in (".yaml", ".yml", ".toml"))
        if not paths:
            raise CtoError("no problems given and none found in problems/")
    names = [p.name for p in paths]
    for p in paths:
        if not p.is_file():
            raise CtoError(f"{p}: no such problem file")
        if names.count(p.name) > 1:
            raise CtoError(f"{p}: two problems named {p.name} would share one result file; run them separately")
        if not update and key(p, baseline) not in known:
            raise CtoError(f"{p}: not in {baseline} (add it with: cto regress --update {p})")
    return paths, skipped


def junit_xml(reports: list[Report], suite: str = "cto regress") -> str:
    """A JUnit XML report: one test case per problem, a failure listing its failed checks."""
    failures = sum(not r.ok for r in reports)
    total_time = f"{sum(r.wall_time for r in reports):.3f}"
    root = ET.Element("testsuites", name=suite, tests=str(len(reports)), failures=str(failures), time=total_time)
    ts = ET.SubElement(
        root,
        "testsuite",
        name=suite,
        tests=str(len(reports)),
        failures=str(failures),
        errors="0",
        skipped="0",
        time=total_time,
    )
    for r in reports:
        case = ET.SubElement(ts, "testcase", classname="cto.regress", name=r.name, time=f"{r.wall_time:.3f}")
        failed = r.failures()
        if failed:
            failure = ET.SubElement(case, "failure", type="regression", message="; ".join(c.describe() for c in failed))
            failure.text = "\n".join(c.describe() for c in failed)
        ET.SubElement(case, "system-out").text = "\n".join(c.describe() for c in r.checks)
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"
