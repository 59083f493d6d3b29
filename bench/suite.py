"""The robustness suite: how many problems plan from cto's defaults (issue 21).

    python bench/suite.py                      # every problem, one at a time (minutes to an hour)
    python bench/suite.py --fast               # the fast subset (FAST below, under a minute)
    python bench/suite.py --only NAME ...      # a subset, merged into the stored JSON
    python bench/suite.py --render             # only render docs/suite.md from the JSON

Problems: every suite file (``bench/suite/*.yaml``, written as a new user would: no schedule,
no guess, no solver section), every shipped file (``problems/*``) as shipped, and each shipped
file "as a new user writes it": a copy with ``complementarity.schedule``, ``initial_guess`` and
``solver`` deleted (its paths made absolute), written to a temporary folder, never stored.
Each is solved by ``cto solve FILE -o TMP --quiet`` in a child process under a wall-clock
timeout; the result file gives the status, the physical verdict (every check of
:mod:`cto.physical` holds) and Ipopt's iterations. Results go to ``bench/results/suite.json``
after each problem (a run cut short keeps what it measured), and ``docs/suite.md`` is rendered
from that file alone: its numbers are never typed.
"""

from __future__ import annotations

import argparse
import copy
import json
import math
import os
import platform
import signal
import statistics
import subprocess
import sys
import tempfile
import time
import tomllib
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parent.parent
SUITE = ROOT / "bench" / "suite"
SHIPPED = ROOT / "problems"
RESULTS = ROOT / "bench" / "results" / "suite.json"
DOC = ROOT / "docs" / "suite.md"
TIMEOUT_S = 120.0
# Suite problems that solve quickly (seconds each): `--fast` and tests/test_suite_problems.py.
FAST = ("suite/free_fall", "suite/incline_stick", "suite/incline_slide", "suite/tall_box_tip")
# What a new user does not write: removed from a shipped file's copy for its "defaults" variant.
TUNING = (("complementarity", "schedule"), ("initial_guess",), ("solver",))
# Problems whose plans (as written) put a link through a surface: again, as written but for
# ``environment.bodies.contacts: auto`` (cto/link_contacts.py), their "auto contacts" variant.
TOUCH = ("suite/arm_push_box", "suite/gripper_lift_ball6", "suite/hopper_hop", "shipped/finger",
         "shipped/finger_no_gravity", "shipped/gripper_hit", "shipped/gripper_lift")
AUTO_CONTACTS = "auto contacts"
PATH_KEYS = ("urdf", "file")  # keys whose string values are paths relative to the problem file


def problems() -> dict[str, tuple[Path, str]]:
    """Every problem of the suite: name → (file, variant); variant "as written", "defaults" or
    AUTO_CONTACTS."""
    out: dict[str, tuple[Path, str]] = {}
    for f in sorted(SUITE.glob("*.yaml")):
        out[f"suite/{f.stem}"] = (f, "as written")
    for f in sorted([*SHIPPED.glob("*.yaml"), *SHIPPED.glob("*.toml")]):
        out[f"shipped/{f.stem}"] = (f, "as written")
        if _tuned(read(f)):
            out[f"shipped/{f.stem}:defaults"] = (f, "defaults")
    for name in TOUCH:
        out[f"{name}:auto_contacts"] = (out[name][0], AUTO_CONTACTS)
    return out


def read(path: Path) -> dict[str, Any]:
    """A problem file's data (YAML anchors resolved; TOML and YAML alike)."""
    text = path.read_text()
    return tomllib.loads(text) if path.suffix == ".toml" else yaml.safe_load(text)


def _tuned(data: dict[str, Any]) -> bool:
    return any(_has(data, keys) for keys in TUNING)


def _has(data: dict[str, Any], keys: tuple[str, ...]) -> bool:
    node: Any = data
    for k in keys:
        if not isinstance(node, dict) or k not in node:
            return False
        node = node[k]
    return True


def as_new_user(path: Path) -> dict[str, Any]:
    """``path``'s problem without the tuning keys of TUNING, its relative paths made absolute."""
    data = copy.deepcopy(read(path))
    for keys in TUNING:
        parent: Any = data
        for k in keys[:-1]:
            parent = parent.get(k, {}) if isinstance(parent, dict) else {}
        if isinstance(parent, dict):
            parent.pop(keys[-1], None)
    if data.get("complementarity") == {}:
        del data["complementarity"]
    return _absolute(data, path.parent.resolve())


def with_auto_contacts(path: Path) -> dict[str, Any]:
    """``path``'s problem as written but for ``environment.bodies.contacts: auto``, its paths absolute."""
    data = _absolute(copy.deepcopy(read(path)), path.parent.resolve())
    data.setdefault("environment", {}).setdefault("bodies", {})["contacts"] = "auto"
    return data


def _absolute(node: Any, base: Path) -> Any:
    if isinstance(node, dict):
        return {
            k: str(base / v) if k in PATH_KEYS and isinstance(v, str) else _absolute(v, base) for k, v in node.items()
        }
    if isinstance(node, list):
        return [_absolute(v, base) for v in node]
    return node


def solve(name: str, path: Path, variant: str, timeout: float) -> dict[str, Any]:
    """One ``cto solve --quiet`` in a child process: status, verdict, iterations, wall time."""
    entry: dict[str, Any] = {"name": name, "file": str(path.relative_to(ROOT)), "variant": variant}
    with tempfile.TemporaryDirectory() as tmp:
        problem = path
        if variant != "as written":
            problem = Path(tmp) / f"{path.stem}.yaml"
            data = as_new_user(path) if variant == "defaults" else with_auto_contacts(path)
            problem.write_text(yaml.safe_dump(data, sort_keys=False))
        out = Path(tmp) / "result.mcap"
        command = [sys.executable, "-m", "cto.cli", "solve", str(problem), "-o", str(out), "--quiet"]
        env = os.environ | {"PYTHONPATH": str(ROOT)}
        start = time.perf_counter()
        child = subprocess.Popen(command, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                 text=True, start_new_session=True)
        try:
            text, _ = child.communicate(timeout=timeout)
            entry["exit_code"] = child.returncode
        except subprocess.TimeoutExpired:
            os.killpg(child.pid, signal.SIGKILL)  # the child's own group: the solve and nothing else
            text, _ = child.communicate()
            entry["exit_code"] = None
        entry["wall_s"] = round(time.perf_counter() - start, 2)
        if entry["exit_code"] != 0:  # why it failed, in the child's last words (no temporary paths)
            entry["output"] = " ".join(text.split()[-40:]).replace(tmp, "TMP").replace(str(ROOT), ".")[-300:]
        entry |= _read_result(out) if out.exists() else {"status": "timeout" if entry["exit_code"] is None else "error"}
    return entry


def _read_result(path: Path) -> dict[str, Any]:
    if str(ROOT) not in sys.path:  # read with the code that wrote it (the children run with PYTHONPATH=ROOT)
        sys.path.insert(0, str(ROOT))
    from cto.io.mcap_read import read_record

    r = read_record(path).result
    failed = [c.name for c in r.verdict.failing()]
    return {
        "status": r.status,
        "physical": not failed,
        "failed_checks": failed,
        "iterations": r.iterations,
        "stages": [s.iterations for s in r.stages],
        # what each stage was and how it ended: ``1e-03 relaxed Solve_Succeeded``
        "stage_status": [f"{s.parameter:.0e} {s.method} {s.status}" for s in r.stages],
        "adaptations": list(getattr(r, "adaptations", [])),
        "objective": r.objective,
        "solve_s": round(r.solve_time, 2),
    }


def summary(entries: list[dict[str, Any]]) -> dict[str, Any]:
    """Share solved, share physical, median iterations (converged solves), geometric-mean wall time."""
    n = len(entries)
    solved = [e for e in entries if e["status"] in ("solved", "solved_unphysical")]
    iterations = [e["iterations"] for e in solved]
    walls = [max(e["wall_s"], 1e-3) for e in entries]
    return {
        "problems": n,
        "solved": len(solved),
        "physical": sum(1 for e in entries if e["status"] == "solved"),
        "median_iterations": round(statistics.median(iterations)) if iterations else None,
        "geomean_wall_s": round(math.exp(sum(map(math.log, walls)) / n), 2) if n else None,
    }


GROUPS = (
    ("suite problems (bench/suite, as a new user writes them)",
     lambda e: e["name"].startswith("suite/") and e["variant"] == "as written"),
    ("shipped problems, as shipped", lambda e: e["name"].startswith("shipped/") and e["variant"] == "as written"),
    ("shipped problems without schedule, initial_guess, solver", lambda e: e["variant"] == "defaults"),
    ("plans with a link through a surface, again with environment.bodies.contacts: auto",
     lambda e: e["variant"] == AUTO_CONTACTS),
)


def render(stored: dict[str, Any]) -> str:
    """docs/suite.md from the stored results."""
    entries = sorted(stored["problems"].values(), key=lambda e: e["name"])
    lines = [
        "# Robustness suite: what plans from the defaults",
        "",
        "Generated by `python bench/suite.py --render` from `bench/results/suite.json` (written by",
        "`python bench/suite.py`); do not edit by hand.",
        "",
        "Each problem is `cto solve FILE --quiet` in a child process with default solver settings",
        "and the default guess unless the file says otherwise, under a wall-clock timeout.",
        "`bench/suite/*.yaml` are written as a new user would (no `schedule`, no `initial_guess`, no",
        "`solver`; the first line of each says what the answer should look like); shipped files run",
        "as shipped and, where they carry any of those keys, again with them deleted; the plans that",
        "put a link through a surface run again with `environment.bodies.contacts: auto`. *solved* counts",
        "`solved` and `solved_unphysical` (Ipopt converged on the last stage, residuals ≤ 1e-6);",
        "*physical* counts `solved` (every check of the physical verdict holds as well). Median",
        "iterations are over solved runs; the time is the geometric mean of wall times (timeouts at",
        "the timeout).",
        "",
        "| group | problems | solved | physical | median iterations | geometric-mean wall time |",
        "|---|---|---|---|---|---|",
    ]
    for title, pick in (("all", lambda e: True), *GROUPS):
        s = summary([e for e in entries if pick(e)])
        if s["problems"]:
            lines.append(
                f"| {title} | {s['problems']} | {s['solved']} ({s['solved'] / s['problems']:.0%}) "
                f"| {s['physical']} ({s['physical'] / s['problems']:.0%}) | {_or_dash(s['median_iterations'])} "
                f"| {s['geomean_wall_s']} s |"
            )
    for title, pick in GROUPS:
        group = [e for e in entries if pick(e)]
        if not group:
            continue
        lines += ["", f"## {title[0].upper()}{title[1:]}", "",
                  "| problem | status | physical | iterations (per stage) | wall time | exit code | failed checks |",
                  "|---|---|---|---|---|---|---|"]
        for e in group:
            stages = f" ({' + '.join(map(str, e['stages']))})" if len(e.get("stages", [])) > 1 else ""
            physical = {True: "yes", False: "no"}.get(e.get("physical"), "—")
            lines.append(
                f"| `{e['name']}` | {e['status']} | {physical} | {_or_dash(e.get('iterations'))}{stages} "
                f"| {e['wall_s']} s | {_or_dash(e['exit_code'])} | {', '.join(e.get('failed_checks', [])) or '—'} |"
            )
    missing = [n for n in problems() if n not in stored["problems"]]
    if missing:
        names = ", ".join(f"`{n}`" for n in missing)
        lines += ["", f"Not measured (the run was cut short; `--only NAME` adds one): {names}."]
    lines += ["", f"Measured {stored.get('date', '?')} on {stored.get('cpus', '?')} cores (Python "
              f"{stored.get('python', '?')}), timeout {stored.get('timeout_s', '?')} s per solve."]
    return "\n".join(lines) + "\n"


def _or_dash(value: Any) -> str:
    return "—" if value is None else str(value)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="+", metavar="NAME", help="solve these (e.g. suite/free_fall), merge the rest")
    parser.add_argument("--fast", action="store_true", help="solve the fast subset only")
    parser.add_argument("--render", action="store_true", help="only render docs/suite.md from the stored JSON")
    parser.add_argument("--timeout", type=float, default=TIMEOUT_S, help="wall-clock limit of one solve (s)")
    parser.add_argument("--list", action="store_true", help="print the problem names and exit")
    args = parser.parse_args()
    known = problems()
    if args.list:
        print("\n".join(known))
        return
    stored = json.loads(RESULTS.read_text()) if RESULTS.exists() else {"problems": {}}
    if not args.render:
        # suite first, then shipped files as a new user writes them, then as shipped
        order = sorted(known, key=lambda n: (not n.startswith("suite/"), not n.endswith(":defaults"), n))
        names = list(args.only or (FAST if args.fast else order))
        unknown = [n for n in names if n not in known]
        if unknown:
            parser.error(f"unknown problem(s) {unknown}; `--list` prints the names")
        stored |= {"date": time.strftime("%Y-%m-%d"), "cpus": os.cpu_count(), "python": platform.python_version(),
                   "timeout_s": args.timeout}
        # names no longer in the suite are dropped
        stored["problems"] = {k: v for k, v in stored["problems"].items() if k in known}
        for name in names:
            path, variant = known[name]
            entry = solve(name, path, variant, args.timeout)
            iterations = entry.get("iterations", "—")
            print(f"{name}: {entry['status']}, {iterations} iterations, {entry['wall_s']} s", flush=True)
            stored["problems"][name] = entry
            RESULTS.parent.mkdir(parents=True, exist_ok=True)
            RESULTS.write_text(json.dumps(stored, indent=1, default=float) + "\n")
            DOC.write_text(render(stored))
    DOC.write_text(render(stored))


if __name__ == "__main__":
    main()
