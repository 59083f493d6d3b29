"""cto against crocoddyl on the same solo12 trot, measured side by side in one run, both plans
judged by one physics check (bench/contact_check.py).

    python bench/crocoddyl_trot.py               # measure, write the JSON, render the page
    python bench/crocoddyl_trot.py --repeat 1
    python bench/crocoddyl_trot.py --render      # docs/crocoddyl.md from bench/results/crocoddyl.json

The trot is ``problems/solo_trot.yaml``'s: its URDF file (the one cto resolves from
example-robot-data), N steps of h, μ, the feet and their radius, the stride. cto solves it as
written: `cto solve` finds which feet touch when. crocoddyl is given the schedule: a standard
trot of the same period (:data:`SUPPORT` knots on four feet, then FR+HL swing, the same again
with FL+HR; N = 2 (SUPPORT + swing)), each foot stepping one stride, swing height
:data:`STEP_HEIGHT`; its start state is the yaml's standing guess at rest (cto's start is free
but for x = y = 0; its plan repeats). What crocoddyl does not model: cto's periodicity, its
torque bounds (2.7 N m; crocoddyl's largest |u| is reported) and knee stops.

crocoddyl runs in its own venv (``bench/.crocoddyl-venv``, made here on first use; it pins its
own pinocchio, and its 3.2.1 wheel misreads pinocchio 4.1's model, so 4.0.0 is pinned) in a
child process, bench/crocoddyl_gait.py. Whole process: each one's wall time from start to exit
(crocoddyl's: import, build, solve; cto's: `cto solve` writing its MCAP); solve: crocoddyl's
``solve`` call, cto's Ipopt wall time over every stage. The fastest of ``--repeat`` runs of
each is kept (the machine may be shared).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from contact_check import CONE_TOL, DEPTH_TOL, HEIGHT_TOL, LOAD, NORMAL_TOL, contact_violations

ROOT = Path(__file__).resolve().parent.parent
PROBLEM = ROOT / "problems" / "solo_trot.yaml"
RESULTS = ROOT / "bench" / "results" / "crocoddyl.json"
DOC = ROOT / "docs" / "crocoddyl.md"
VENV = ROOT / "bench" / ".crocoddyl-venv"
CHILD = ROOT / "bench" / "crocoddyl_gait.py"
REQUIREMENTS = ["crocoddyl==3.2.1", "pin==4.0.0", "libpinocchio==4.0.0", "example-robot-data"]
SUPPORT = 2  # knots on four feet before each pair swings (crocoddyl's trotting example)
STEP_HEIGHT = 0.05  # m, crocoddyl's swing-foot apex above the start height
MAX_ITER = 100  # FDDP iterations
TARGET = 20.0  # issue 22: cto's whole process at most this many times crocoddyl's
FEET = {"lf": "FL", "rf": "FR", "lh": "HL", "rh": "HR"}  # crocoddyl's example's names -> cto's contacts


def venv_python() -> Path:
    """crocoddyl's venv's interpreter, the venv made (``python -m venv``, pip) when it lacks them."""
    python = VENV / "bin" / "python"
    check = [str(python), "-c", "import crocoddyl, example_robot_data"]
    if python.exists() and subprocess.run(check, check=False, capture_output=True).returncode == 0:
        return python
    subprocess.run([sys.executable, "-m", "venv", "--clear", str(VENV)], check=True)
    subprocess.run([str(python), "-m", "pip", "install", "-q", *REQUIREMENTS], check=True)
    return python


def trot() -> dict[str, object]:
    """The trot of solo_trot.yaml as crocoddyl_gait.py reads it."""
    from cto.packages import package_file
    from cto.spec.load import read_data

    _, data = read_data(PROBLEM)
    contacts = {c["name"]: c for c in data["contacts"]}
    steps, h = data["horizon"]["steps"], data["horizon"]["time_step"]["h"]
    (stride,) = [c["min"] for c in data["constraints"] if c["kind"] == "stride"]
    (mu,) = {c["friction"] for c in contacts.values()}
    (radius,) = {c["radius"] for c in contacts.values()}
    (stand,) = [s["q"] for s in data["initial_guess"]["states"] if s["knot"] == 0]
    urdf = data["robot"]["urdf"]
    return {
        "urdf": str(package_file(urdf["package"], urdf["path"])),
        "root": "root_joint",
        "feet": {croc: contacts[name]["link"] for croc, name in FEET.items()},
        "q0": stand,
        "mu": mu,
        "radius": radius,
        "h": h,
        "steps": steps,
        "support": SUPPORT,
        "swing": steps // 2 - SUPPORT,
        "stride": stride,
        "step_height": STEP_HEIGHT,
        "max_iter": MAX_ITER,
    }


def run_crocoddyl(python: Path, spec: dict[str, object]) -> dict[str, object]:
    """One whole crocoddyl process: its JSON (crocoddyl_gait.py) and its wall time."""
    start = time.perf_counter()
    done = subprocess.run([str(python), str(CHILD)], input=json.dumps(spec), capture_output=True, text=True, check=True)
    wall = time.perf_counter() - start
    out = json.loads(done.stdout)
    points, forces = np.array(out.pop("points")), np.array(out.pop("forces"))
    return {
        "process_s": wall,
        **out,
        "check": contact_violations(points, forces, spec["mu"]),
        "loaded": _schedule(forces),
    }


def run_cto(mu: float) -> dict[str, object]:
    """One whole `cto solve` process of solo_trot.yaml: times, iterations and its plan checked
    with friction ``mu`` (forces of interval k, ending at knot k, with the touching points of
    knot k)."""
    from cto.io.mcap_read import read_record

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "solo_trot.mcap"
        command = [sys.executable, "-m", "cto.cli", "solve", "--quiet", str(PROBLEM), "-o", str(out)]
        start = time.perf_counter()
        done = subprocess.run(command, check=False, cwd=ROOT, capture_output=True, text=True)
        wall = time.perf_counter() - start
        if done.returncode not in (0, 1):
            raise SystemExit(f"cto solve: exit {done.returncode}: {done.stderr.strip().splitlines()[-1:]}")
        result = read_record(out).result
    forces, points = result.force_world, result.contact_point[:, :, 1:]
    return {
        "process_s": wall,
        "solve_s": result.solve_time,
        "status": result.status,
        "iterations": sum(s.iterations for s in result.stages),
        "objective": result.objective,
        "knots": forces.shape[2],
        "max_torque": float(np.abs(result.u).max()),
        "check": contact_violations(points, forces, mu),
        "loaded": _schedule(forces),
    }


def _schedule(forces: np.ndarray) -> list[str]:
    """Per foot, a character per knot: ``#`` loaded (f_n > LOAD), ``.`` not."""
    return ["".join("#" if f > LOAD else "." for f in foot) for foot in forces[:, 2]]


def measure(repeat: int) -> dict[str, object]:
    import casadi

    python = venv_python()
    spec = trot()
    load = os.getloadavg()[0]
    croc = min((run_crocoddyl(python, spec) for _ in range(repeat)), key=lambda r: r["process_s"])
    cto_run = min((run_cto(spec["mu"]) for _ in range(repeat)), key=lambda r: r["process_s"])
    return {
        "problem": PROBLEM.name,
        "date": datetime.date.today().isoformat(),
        "machine": {
            "cpus": os.cpu_count(),
            "platform": platform.platform(),
            "python": platform.python_version(),
            "load_average": load,
        },
        "repeat": repeat,
        "trot": {k: spec[k] for k in ("mu", "radius", "h", "steps", "support", "swing", "stride", "step_height")},
        "tolerances": {
            "cone_N": CONE_TOL,
            "normal_N": NORMAL_TOL,
            "load_N": LOAD,
            "height_m": HEIGHT_TOL,
            "depth_m": DEPTH_TOL,
        },
        "crocoddyl": croc,
        "cto": {**cto_run, "versions": {"casadi": casadi.__version__}},
        "ratio": {"process": cto_run["process_s"] / croc["process_s"], "solve": cto_run["solve_s"] / croc["solve_s"]},
        "target": TARGET,
    }


def render(data: dict[str, object]) -> str:
    """docs/crocoddyl.md from the JSON that :func:`measure` wrote."""
    croc, ours, trot_, ratio = data["crocoddyl"], data["cto"], data["trot"], data["ratio"]
    met = "met" if ratio["process"] <= data["target"] else "**not met**"
    tol = data["tolerances"]

    def row(name: str, r: dict[str, object], status: str) -> str:
        c = r["check"]
        return (
            f"| {name} | {status} | {r['iterations']} | {r['process_s']:.2f} | {r['solve_s']:.3f} | {c['loaded']} of {c['samples']} "
            f"| {c['outside_cone']} | {c['worst_cone_ratio']:.2f} | {c['pulling']} | {c['loaded_off_floor']} ({c['max_loaded_height_mm']:.1f} mm) "
            f"| {c['through_floor']} ({c['max_depth_mm']:.1f} mm) | {r['max_torque']:.2f} |"
        )

    lines = [
        "# cto and crocoddyl on the same trot",
        "",
        "<!-- generated by bench/crocoddyl_trot.py --render from bench/results/crocoddyl.json: do not edit -->",
        "",
        f"solo12's trot of `problems/{data['problem']}`, solved by both in one run of `python bench/crocoddyl_trot.py`",
        f"({data['date']}; {data['machine']['cpus']} CPUs, {data['machine']['platform']}, Python {data['machine']['python']},",
        f"load average {data['machine']['load_average']:.1f}; the fastest of {data['repeat']} runs each): {trot_['steps']} steps of",
        f"{trot_['h']} s, stride {trot_['stride']} m, μ = {trot_['mu']}. crocoddyl {croc['versions']['crocoddyl']} (pinocchio",
        f"{croc['versions']['pinocchio']}, `SolverFDDP`) is *given* the schedule: its trotting example's, {trot_['support']} knots on four",
        f"feet then {trot_['swing']} with FR+HL in the air, then the same with FL+HR, swing height {trot_['step_height']} m, from the",
        f"standing pose at rest. cto (CasADi {ours['versions']['casadi']}, Ipopt) is given no schedule.",
        "",
        f"**Ratio, whole process: {ratio['process']:.0f}×** (issue 22's target: at most {data['target']:.0f}×, {met}); solve against",
        f"solve: {ratio['solve']:.0f}×.",
        "",
        "| solver | status | iterations | whole process s | solve s | loaded samples | outside the cone | worst \\|f_t\\| / μf_n | pulling | loaded off the floor (max) | through the floor (max) | max \\|u\\| N m |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
        row("crocoddyl", croc, "converged" if croc["converged"] else "not converged"),
        row("cto", ours, ours["status"]),
        "",
        "One check, `bench/contact_check.py`, judges both: per foot and knot, the lowest point of the",
        "foot (its sphere's centre − r ẑ) and the floor's force on it in world coordinates. *Outside",
        f"the cone*: \\|f_t\\| − μ f_n > {tol['cone_N']:g} N (Coulomb's circle; crocoddyl's cost is a 4-facet pyramid",
        f"around it, cto's inscribed in it); *pulling*: f_n < −{tol['normal_N']:g} N; *loaded*: f_n > {tol['load_N']:g} N; *off the",
        f"floor*: loaded and more than {1e3 * tol['height_m']:g} mm above it; *through*: more than {1e3 * tol['depth_m']:g} mm below it.",
        "crocoddyl's samples are its timed knots (the force of running model k at state x_k; the",
        "touch-down impulses are not forces); cto's, its intervals' forces with their end knot's points.",
        "solo12's torque bound is 2.7 N m: cto keeps it, crocoddyl has none.",
        "",
        "Feet loaded (`#`) at each knot, FL, FR, HL, HR:",
        "",
        "```",
        *[f"crocoddyl {foot} {s}" for foot, s in zip(FEET.values(), croc["loaded"])],
        *[f"cto       {foot} {s}" for foot, s in zip(FEET.values(), ours["loaded"])],
        "```",
        "",
    ]
    return "\n".join(lines)


def main() -> None:
    from cto.paths import atomic

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs of each solver; the fastest is kept")
    parser.add_argument("--render", action="store_true", help="only render docs/crocoddyl.md from the JSON")
    args = parser.parse_args()
    if not args.render:
        data = measure(args.repeat)
        with atomic(RESULTS) as tmp:
            tmp.write_text(json.dumps(data, indent=1) + "\n")
    with atomic(DOC) as tmp:
        tmp.write_text(render(json.loads(RESULTS.read_text())))
    print(f"wrote {DOC.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
