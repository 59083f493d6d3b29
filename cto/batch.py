"""Sweeps: one base problem, many variants made by overriding values at dotted key paths.

A sweep file names the base problem and either a ``grid`` (path → list of values; every
combination is a variant) or ``variants`` (a list of path → value mappings)::

    name: brick_friction
    problem: ../problems/brick.yaml      # relative to the sweep file
    grid:
      "contacts[*].friction": [0.3, 0.5, 0.7]
      final.q.x: [0.4, 0.5]

A path is keys joined by ``.``, each optionally followed by ``[i]`` (one item of a list) or
``[*]`` (every item). Every path must exist in the base problem, and every variant is validated
as a problem before any is solved. Each variant is written to ``<name>-<index>.mcap`` with its
own problem text (the variant's data as YAML with sorted keys), so the result file's
``problem_sha256`` identifies the variant: a re-run skips variants whose file is already there
with that hash and a converged status (``solved`` or ``solved_unphysical``); the others (not
converged, inaccurate) are solved again unless ``skip_failed``. With ``warm_start: true`` each
variant starts from the result of its nearest solved neighbour (:func:`warm_start_rounds`).
"""

from __future__ import annotations

import copy
import csv
import difflib
import hashlib
import itertools
import json
import re
from collections.abc import Callable, Mapping
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import yaml

from cto.errors import CtoError, ResultFileError
from cto.executors import Executor
from cto.paths import atomic
from cto.result import Result
from cto.spec.load import load_problem, read_data
from cto.spec.parse import Where, check, parse_dataclass

SUMMARY_CSV = "summary.csv"
SUMMARY_PARQUET = "summary.parquet"
ERROR = "error"  # the status of a variant that gave no result at all
SOLVED = "solved"
CONVERGED = (SOLVED, "solved_unphysical")  # a rerun keeps these: solving again gives the same
_FILE_NAME = re.compile(r"[A-Za-z0-9_.-]+")


@dataclass(frozen=True, kw_only=True)
class SweepSpec:
    """A sweep file. ``grid`` and ``variants`` are alternatives: give exactly one."""

    name: str = field(metadata=check(non_empty=True))
    description: str = ""
    problem: Path
    grid: dict[str, tuple[Any, ...]] = field(default_factory=dict, metadata=check(non_empty=True))
    variants: tuple[dict[str, Any], ...] = ()
    warm_start: bool = False


@dataclass(frozen=True)
class Variant:
    """One problem of a sweep: the base data with ``overrides`` applied."""

    index: int
    name: str
    overrides: dict[str, Any]  # path → value, in the order applied
    data: dict[str, Any]
    text: str  # the canonical problem text (:func:`canonical_text`)

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()


@dataclass(frozen=True)
class Sweep:
    path: Path
    spec: SweepSpec
    variants: tuple[Variant, ...]

    @property
    def paths(self) -> list[str]:
        """Every overridden path, in order of first appearance."""
        return list(dict.fromkeys(p for v in self.variants for p in v.overrides))


def canonical_text(data: Any) -> str:
    """The problem text of a variant: its data as YAML with sorted keys (same data, same text)."""
    return yaml.safe_dump(data, sort_keys=True, allow_unicode=True)


def load_sweep(path: str | Path) -> Sweep:
    """Read a sweep file, expand its variants and validate each against the robot (no solving)."""
    from cto.problem import compile_problem

    path = Path(path)
    _, data = read_data(path, what="sweep file")
    where = Where(path.name, "", path.parent.resolve())
    spec = parse_dataclass(SweepSpec, data if data is not None else {}, where)
    if not _FILE_NAME.fullmatch(spec.name):
        raise where.key("name").error(
            f"expected letters, digits, '_', '-' or '.' (it names the result files), got {spec.name!r}"
        )
    if bool(spec.grid) == bool(spec.variants):
        raise where.error("give either 'grid' (every combination of values) or 'variants' (a list of overrides)")
    _, base = read_data(spec.problem)
    if spec.grid:
        combos = [dict(zip(spec.grid, values)) for values in itertools.product(*spec.grid.values())]
        places = [where.key("grid")] * len(combos)
    else:
        combos = list(spec.variants)
        places = [where.key("variants").index(i) for i in range(len(combos))]
    width = max(3, len(str(len(combos) - 1)))
    variants = []
    for i, (overrides, at) in enumerate(zip(combos, places)):
        varied = apply_overrides(base, overrides, at, spec.problem.name)
        variant = Variant(i, f"{spec.name}-{i:0{width}d}", overrides, varied, canonical_text(varied))
        try:
            compile_problem(load_problem(spec.problem, varied))
        except CtoError as e:
            raise at.error(f"variant {variant.name} ({describe(overrides)}): {e}") from None
        variants.append(variant)
    return Sweep(path, spec, tuple(variants))


def describe(overrides: Mapping[str, Any]) -> str:
    """``contacts[*].friction=0.3, final.q.x=0.4``"""
    return ", ".join(f"{p}={json.dumps(v, default=str)}" for p, v in overrides.items())


def apply_overrides(base: Any, overrides: Mapping[str, Any], where: Where, source: str) -> Any:
    """A copy of ``base`` with each value set at its path; SpecError at ``where.<path>`` if a
    path is malformed or does not exist in ``base`` (a file named ``source``)."""
    data = copy.deepcopy(base)
    for path, value in overrides.items():
        for container, key in _places(data, path, where.key(path), source):
            container[key] = copy.deepcopy(value)
    return data


_PART = re.compile(r"([^.\[\]]+)((?:\[(?:\*|\d+)\])*)")
_INDEX = re.compile(r"\[(\*|\d+)\]")


def parse_path(path: str) -> list[str | int | None]:
    """The steps of a key path: a key (str), an index (int) or every item (None, for ``[*]``)."""
    steps: list[str | int | None] = []
    for part in path.split("."):
        match = _PART.fullmatch(part)
        if match is None:
            raise ValueError(path)
        steps.append(match[1])
        steps += [None if i == "*" else int(i) for i in _INDEX.findall(match[2])]
    return steps


def _places(data: Any, path: str, where: Where, source: str) -> list[tuple[Any, str | int]]:
    """The (container, key) of every place ``path`` names in ``data``."""
    try:
        steps = parse_path(path)
    except ValueError:
        raise where.error("not a key path (keys joined by '.', each optionally followed by [i] or [*])") from None
    nodes: list[tuple[Any, Any, str, Any]] = [(None, None, "", data)]  # container, key, concrete path, value
    for step in steps:
        found = []
        for _, _, at, node in nodes:
            here = at or "the top level"
            if isinstance(step, str):
                if not isinstance(node, Mapping):
                    raise where.error(f"not in {source}: {here} is not a mapping")
                if step not in node:
                    keys = [str(k) for k in node]
                    close = difflib.get_close_matches(step, keys, n=1)
                    hint = f"did you mean {close[0]!r}? " if close else ""
                    raise where.error(f"not in {source}: {here} has no key {step!r} ({hint}keys: {', '.join(keys)})")
                found.append((node, step, f"{at}.{step}" if at else step, node[step]))
                continue
            if not isinstance(node, list):
                raise where.error(f"not in {source}: {here} is not a list")
            if step is not None and step >= len(node):
                raise where.error(f"not in {source}: {here} has {len(node)} items, no index {step}")
            if not node:
                raise where.error(f"not in {source}: {here} is an empty list")
            indices = range(len(node)) if step is None else [step]
            found += [(node, i, f"{at}[{i}]", node[i]) for i in indices]
        nodes = found
    return [(container, key) for container, key, _, _ in nodes]


@dataclass(frozen=True)
class Job:
    """One variant to solve, as plain data (it travels to worker processes and machines)."""

    name: str
    problem: str  # absolute path of the base problem file (relative paths inside resolve from it)
    data: dict[str, Any]  # the variant's data
    output: str  # absolute path of the MCAP to write
    seed: str | None = None  # absolute path of the MCAP to start from


@dataclass(frozen=True)
class Outcome:
    """What one variant gave: a row of the summary (the trajectory is in its MCAP)."""

    name: str
    status: str  # solved, inaccurate, not_converged, or ERROR (no result: see ``error``)
    objective: float | None
    costs: dict[str, float]
    residuals: dict[str, float]  # the fields of cto.result.Residuals
    iterations: int
    solve_time: float  # s, the solver's wall time over all stages
    error: str = ""
    seed: str = ""  # the variant whose result was the initial guess
    resumed: bool = False  # read from an up-to-date MCAP, not solved in this run
    # the physical verdict's failing checks (cto.physical); None: no verdict (an ERROR)
    failed_checks: tuple[str, ...] | None = None

    @property
    def physical(self) -> bool | None:
        """Every check of the physical verdict holds (None: no verdict)."""
        return None if self.failed_checks is None else not self.failed_checks

    @property
    def verdict(self) -> str:
        """``ok``, the failing checks' names joined by ``;`` (``floor_work;replay``), or ``""``."""
        return "" if self.failed_checks is None else ";".join(self.failed_checks) or "ok"


def _outcome(name: str, result: Result, seed: str = "", resumed: bool = False) -> Outcome:
    return Outcome(
        name=name,
        status=result.status,
        objective=float(result.objective),
        costs=dict(result.costs),
        residuals=asdict(result.residuals) if result.residuals is not None else {},
        iterations=result.iterations,
        solve_time=float(result.solve_time),
        seed=seed,
        resumed=resumed,
        failed_checks=tuple(c["name"] for c in result.physical if not c["ok"]) if result.physical else None,
    )


def run_job(job: Job) -> Outcome:
    """Solve one variant and write its MCAP; any failure becomes an ERROR outcome."""
    from cto.io import write_record
    from cto.pipeline import plan
    from cto.problem import compile_problem

    seed = Path(job.seed).stem if job.seed else ""
    data = job.data if job.seed is None else {**job.data, "initial_guess": {"kind": "result", "file": job.seed}}
    try:
        problem = compile_problem(replace(load_problem(job.problem, data), text=canonical_text(job.data)))
        solved = plan(problem)
        write_record(Path(job.output), solved.record(), model=solved.problem, mesh_dir=solved.problem.robot.urdf.parent)
    except Exception as e:  # noqa: BLE001  (one broken variant is reported in the summary; it must not stop the others)
        message = str(e) if isinstance(e, CtoError) else f"{type(e).__name__}: {e}"
        return Outcome(job.name, ERROR, None, {}, {}, 0, 0.0, error=message, seed=seed)
    return _outcome(job.name, solved.result, seed)


@dataclass(frozen=True)
class SweepRun:
    """The outcome of every variant, in variant order, and the summary files written."""

    outcomes: list[Outcome]
    summary: list[Path]


@dataclass(frozen=True)
class VariantDone:
    """Progress event: one more variant finished (or was found up to date)."""

    outcome: Outcome
    done: int
    total: int


def run_sweep(
    sweep: Sweep,
    output: Path,
    executor: Executor,
    on_event: Callable[[VariantDone], None] | None = None,
    skip_failed: bool = False,
) -> SweepRun:
    """Solve every variant not already up to date in folder ``output``, then write the summary.

    Up to date: its MCAP holds this very variant and converged, or, with ``skip_failed``, holds
    it with any status (a variant that gave no MCAP at all is always solved again)."""
    output = Path(output).resolve()
    output.mkdir(parents=True, exist_ok=True)
    total = len(sweep.variants)
    outcomes: dict[int, Outcome] = {}

    def finished(index: int, outcome: Outcome) -> None:
        outcomes[index] = outcome
        if on_event is not None:
            on_event(VariantDone(outcome, len(outcomes), total))

    for v in sweep.variants:
        resumed = _up_to_date(v, _mcap(output, v))
        if resumed is not None and (skip_failed or resumed.status in CONVERGED):
            finished(v.index, resumed)
    dist = _distances(sweep) if sweep.spec.warm_start else None
    rounds = _rounds(dist) if dist is not None else [list(range(total))]
    earlier: list[int] = []
    for indices in rounds:
        todo = [i for i in indices if i not in outcomes]
        seeds = [_seed(dist[i], earlier, outcomes) if dist is not None else None for i in todo]
        jobs = [_job(sweep, sweep.variants[i], output, seed) for i, seed in zip(todo, seeds)]
        for k, outcome in executor.run(run_job, jobs):
            finished(todo[k], outcome)
        earlier += indices
    ordered = [outcomes[i] for i in range(total)]
    return SweepRun(ordered, write_summary(output, summary_rows(sweep, ordered)))


def _job(sweep: Sweep, variant: Variant, output: Path, seed: int | None) -> Job:
    seed_file = str(_mcap(output, sweep.variants[seed])) if seed is not None else None
    return Job(variant.name, str(sweep.spec.problem), variant.data, str(_mcap(output, variant)), seed_file)


def _mcap(output: Path, variant: Variant) -> Path:
    return output / f"{variant.name}.mcap"


def _up_to_date(variant: Variant, mcap: Path) -> Outcome | None:
    """The outcome stored in ``mcap`` if it holds this very variant; None means solve it."""
    from cto.io import read_record

    if not mcap.is_file():
        return None
    try:
        record = read_record(mcap)
    except ResultFileError:
        return None  # unreadable: solve again and replace it
    if record.problem_sha256 != variant.sha256:
        return None
    return _outcome(variant.name, record.result, resumed=True)


def warm_start_rounds(sweep: Sweep) -> list[list[int]]:
    """Variant indices in rounds run one after the other, for warm starts.

    Round 0 is variant 0. The others join one by one, nearest first, each one round after its
    nearest neighbour among those already placed (Prim's spanning tree grown from variant 0), so
    when its round comes a close neighbour has been solved. Each round runs in parallel.
    """
    return _rounds(_distances(sweep))


def _rounds(dist: list[list[float]]) -> list[list[int]]:
    depth = {0: 0}
    best = {j: (dist[0][j], 0) for j in range(1, len(dist))}  # variant → (distance, nearest placed variant)
    while best:
        j = min(best, key=lambda k: (best[k][0], k))
        _, parent = best.pop(j)
        depth[j] = depth[parent] + 1
        for k in best:
            if dist[j][k] < best[k][0]:
                best[k] = (dist[j][k], j)
    return [sorted(i for i, d in depth.items() if d == r) for r in range(max(depth.values()) + 1)]


def _seed(dist: list[float], earlier: list[int], outcomes: dict[int, Outcome]) -> int | None:
    """The solved variant of an earlier round nearest to the one ``dist`` measures from, if any."""
    solved = [j for j in earlier if outcomes[j].status == SOLVED]
    return min(solved, key=lambda j: (dist[j], j)) if solved else None


def _distances(sweep: Sweep) -> list[list[float]]:
    """Euclidean distances between variants in override space. Numbers are scaled by their range
    over the sweep so that every path weighs alike; other values are 0 apart if equal, else 1."""
    spans = {}
    for p in sweep.paths:
        numbers = [v.overrides[p] for v in sweep.variants if _is_number(v.overrides.get(p))]
        spans[p] = ((max(numbers) - min(numbers)) or 1.0) if numbers else 1.0

    def gap(p: str, a: Any, b: Any) -> float:
        if _is_number(a) and _is_number(b):
            return (a - b) / spans[p]
        return 0.0 if a == b else 1.0

    missing = object()  # a path a variant does not override differs from every value
    coords = [[v.overrides.get(p, missing) for p in sweep.paths] for v in sweep.variants]
    return [[sum(gap(p, x, y) ** 2 for p, x, y in zip(sweep.paths, a, b)) ** 0.5 for b in coords] for a in coords]


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


RESIDUALS = ("dynamics", "complementarity", "min_gap", "min_force", "bounds")


def summary_rows(sweep: Sweep, outcomes: list[Outcome]) -> list[dict[str, Any]]:
    """One flat row per variant: its overrides, status, physical verdict (``physical`` true or
    false, ``verdict`` ``ok`` or the failing checks' names), costs, residuals, iterations and time."""
    cost_names = sorted({c for o in outcomes for c in o.costs})
    rows = []
    for v, o in zip(sweep.variants, outcomes):
        row: dict[str, Any] = {"variant": v.name}
        row |= {p: _scalar(v.overrides[p]) if p in v.overrides else None for p in sweep.paths}
        row |= {"status": o.status, "physical": o.physical, "verdict": o.verdict, "objective": o.objective}
        row |= {f"cost.{c}": o.costs.get(c) for c in cost_names}
        row |= {f"residual.{r}": o.residuals.get(r) for r in RESIDUALS}
        row |= {"iterations": o.iterations, "solve_time": o.solve_time, "seed": o.seed, "resumed": o.resumed}
        row |= {"error": o.error, "file": f"{v.name}.mcap" if o.status != ERROR else ""}
        rows.append(row)
    return rows


def _scalar(value: Any) -> Any:
    """Lists and mappings as JSON text, so that every column holds scalars."""
    return json.dumps(value) if isinstance(value, (list, dict)) else value


def write_summary(output: Path, rows: list[dict[str, Any]]) -> list[Path]:
    """``summary.csv``, and ``summary.parquet`` too when pyarrow is installed; the paths written."""
    path = output / SUMMARY_CSV
    with atomic(path) as tmp, tmp.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]) if rows else ["variant"])
        writer.writeheader()
        writer.writerows(rows)
    try:
        import pyarrow
        import pyarrow.parquet
    except ImportError:
        return [path]
    with atomic(output / SUMMARY_PARQUET) as tmp:
        pyarrow.parquet.write_table(pyarrow.Table.from_pylist(rows), tmp)
    return [path, output / SUMMARY_PARQUET]
