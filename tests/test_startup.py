"""Start-up cost: what `import cto.cli`, `cto --help` and `cto solve` load, each in a fresh
interpreter. Module checks, not wall-clock thresholds: a heavy import that comes back is a
regression whatever the machine's speed (the measured times are in docs/benchmarks.md)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
# what a command that neither builds nor reads a problem must not pay for (≈ 0.45 s together)
NUMERIC = ["numpy", "casadi", "pinocchio", "foxglove", "mcap", "yaml", "pydantic"]
# the mesh stack (≈ 0.9 s): only a URDF with a mesh visual needs it
MESH = ["yourdfpy", "trimesh", "scipy", "networkx", "lxml"]
# nor does any shipped command path need these
OTHER = ["matplotlib", "dask", "distributed"]


def loaded_after(code: str) -> list[str]:
    """The heavy top-level packages in ``sys.modules`` after running ``code`` in a new interpreter."""
    report = f"import json, sys\nprint(json.dumps(sorted(m for m in {NUMERIC + MESH + OTHER!r} if m in sys.modules)))"
    run = subprocess.run([sys.executable, "-c", f"{code}\n{report}"], cwd=ROOT, capture_output=True, text=True,
                         check=True)
    return json.loads(run.stdout.splitlines()[-1])


def cli(*args: str) -> str:
    """Code that runs ``cto ARGS`` in this interpreter and checks that it exits 0."""
    return f"from cto.cli import app\ntry:\n    app({list(args)!r}, prog_name='cto')\nexcept SystemExit as e:\n    assert e.code == 0, e.code"


def test_importing_the_cli_loads_no_numerics_and_no_mesh_library() -> None:
    assert loaded_after("import cto.cli") == []


def test_import_cto_loads_nothing_heavy() -> None:
    """The Python API (cto.load, cto.solve, ...) is imported on first use."""
    assert loaded_after("import cto") == []


def test_help_loads_no_numerics_and_no_mesh_library() -> None:
    assert loaded_after(cli("--help")) == []


Brick = tuple[Path, list[str], list[str]]  # a result file, what solving it loaded, what inspecting it loaded


@pytest.fixture(scope="module")
def brick(tmp_path_factory: pytest.TempPathFactory) -> Brick:
    """problems/brick.yaml solved once by `cto solve` in a fresh interpreter, for the tests below
    that read its result: the result file, what the solve loaded, and what `cto inspect` of it
    loaded (each a child of its own; a solve per test cost ~3 s each)."""
    out = tmp_path_factory.mktemp("startup") / "brick.mcap"
    solved = loaded_after(cli("solve", "problems/brick.yaml", "-q", "-o", str(out)))
    return out, solved, loaded_after(cli("inspect", str(out)))


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_solving_and_inspecting_a_robot_of_primitives_load_no_mesh_library(brick: Brick) -> None:
    _, solved, inspected = brick
    assert set(solved).isdisjoint(MESH + OTHER)
    assert set(inspected).isdisjoint(MESH + OTHER)


@pytest.mark.slow  # child processes that solve, then inspect (6 s beside a hog): CI's slow run
def test_inspecting_a_result_loads_no_casadi_and_no_pinocchio(brick: Brick) -> None:
    """Reading a result and its summary is numpy and the MCAP reader: no solver, no robot model."""
    _, _, inspected = brick
    assert set(inspected).isdisjoint(["casadi", "pinocchio", "foxglove"] + MESH + OTHER)


def test_reading_and_exporting_a_result_load_no_casadi_and_no_pinocchio(brick: Brick, tmp_path: Path) -> None:
    """`cto export` and the API's read and export are numpy and the MCAP reader, as `cto inspect` is."""
    out = brick[0]
    heavy = ["casadi", "pinocchio", "foxglove", "yaml"] + MESH + OTHER
    assert set(loaded_after(cli("export", str(out), "-o", str(tmp_path / "brick.npz")))).isdisjoint(heavy)
    api = f"import cto\nrun = cto.read({str(out)!r})\nrun.to_npz({str(tmp_path / 'a.npz')!r})\nrun.to_csv({str(tmp_path)!r})"
    assert set(loaded_after(api)).isdisjoint(heavy)


def test_replaying_a_result_loads_no_casadi(brick: Brick, tmp_path: Path) -> None:
    """`cto replay` rebuilds the physics model (cto.model) from the record and re-simulates it with
    pinocchio and the LCP stepper: the NLP side (CasADi, the kinds) is not loaded."""
    replayed = loaded_after(cli("replay", str(brick[0]), "-o", str(tmp_path / "replay.mcap")))
    assert "casadi" not in replayed and set(replayed).isdisjoint(MESH + OTHER)
