"""The Python API (cto.api): load, solve, save, read and export, and the example scripts that use it."""

from __future__ import annotations

import csv
import runpy
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import PROBLEMS, ROOT, brick_data
from typer.testing import CliRunner

import cto
from cto.cli import app
from cto.errors import CtoError, ExportError, SpecError
from cto.result import Check, EnergyAudit, Verdict

EXAMPLES = sorted((ROOT / "examples").glob("*.py"))
G = 9.81  # m/s²


@pytest.fixture(scope="module")
def run() -> cto.Run:
    return cto.solve(cto.load(PROBLEMS / "brick.yaml"))


@pytest.mark.parametrize("script", EXAMPLES, ids=[p.name for p in EXAMPLES])
def test_each_example_script_runs_and_solves(
    script: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """Each script, run as its ``__main__`` from another folder, solves and writes its files (in
    this interpreter: a child per script cost ~1 s of imports each)."""
    monkeypatch.chdir(tmp_path)
    runpy.run_path(str(script), run_name="__main__")
    stdout = capsys.readouterr().out
    assert stdout.startswith("solved"), stdout
    written = [line.removeprefix("written ") for line in stdout.splitlines() if line.startswith("written ")]
    assert written and all((tmp_path / w).is_file() for w in written)


def test_the_examples_folder_has_scripts() -> None:
    assert {p.name for p in EXAMPLES} >= {"brick.py", "brick_from_data.py"}


def test_import_cto_solves_the_brick_in_five_lines(tmp_path: Path) -> None:
    run = cto.solve(cto.load(PROBLEMS / "brick.yaml"))
    run.save(tmp_path / "brick.mcap")
    run.to_npz(tmp_path / "brick.npz")
    back = cto.read(tmp_path / "brick.mcap")
    arrays = np.load(tmp_path / "brick.npz")
    # the brick ends where the problem puts it, at rest, by a push that beats friction μ m g
    assert back.status == "solved" and back.verdict.ok
    np.testing.assert_allclose(arrays["q"][:, -1], [0.5, 0.05, 0.0], atol=1e-6)
    np.testing.assert_allclose(arrays["v"][:, -1], 0.0, atol=1e-6)
    assert np.max(np.abs(arrays["u"])) > 0.5 * 1.0 * G


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_the_run_gives_arrays_by_name_and_a_typed_verdict_and_audit(run: cto.Run) -> None:
    r, N, nc = run.result, run.result.N, len(run.result.contact_names)
    assert run.time.shape == (N + 1,) and run.q.shape == (3, N + 1) and run.u.shape == (1, N)
    assert run.forces.shape == (nc, 3, N) and run.gaps.shape == (nc, N + 1)
    assert set(run.modes) == set(r.contact_names) and all(len(m) == N for m in run.modes.values())
    assert isinstance(run.verdict, Verdict) and all(isinstance(c, Check) for c in run.verdict.checks)
    assert isinstance(run.energy, EnergyAudit)
    # sliding 0.5 m on the floor costs μ m g d in friction (μ = 0.5, m = 1 kg), and the push pays it
    e = run.energy
    assert e.friction == pytest.approx(-0.5 * 1.0 * G * 0.5, rel=1e-9)
    assert e.actuator_positive >= -e.friction and e.kinetic_change == pytest.approx(0.0, abs=1e-12)
    # the world force on the four corners carries the brick's weight when it is at rest at the end
    assert run.forces[:, 2, -1].sum() == pytest.approx(1.0 * G, rel=1e-6)


def test_npz_holds_the_named_arrays_in_their_documented_shapes(run: cto.Run, tmp_path: Path) -> None:
    r, N, nc = run.result, run.result.N, len(run.result.contact_names)
    with np.load(run.to_npz(tmp_path / "out.npz")) as z:  # no pickles: every array is numbers or strings
        shapes = {k: z[k].shape for k in z.files}
        assert shapes["t"] == (N + 1,) and shapes["q"] == (3, N + 1) and shapes["v"] == (3, N + 1)
        assert shapes["u"] == (1, N) and shapes["normal_force"] == (nc, N) and shapes["force_world"] == (nc, 3, N)
        assert shapes["gap"] == (nc, N + 1) and shapes["com"] == (3, N + 1) and shapes["contact_modes"] == (nc, N)
        assert list(z["joint_names"]) == r.joint_names and list(z["contact_names"]) == r.contact_names
        assert [list(m) for m in z["contact_modes"]] == [run.modes[c] for c in r.contact_names]
        assert str(z["status"]) == "solved"
        for name in ("t", "q", "v", "u", "normal_force", "gap", "slip", "com"):
            np.testing.assert_array_equal(z[name], getattr(r, name), err_msg=name)


def test_csv_has_a_row_per_knot_and_the_interval_values_on_the_knot_they_end_at(run: cto.Run, tmp_path: Path) -> None:
    r, N = run.result, run.result.N
    written = run.to_csv(tmp_path)  # a folder: <problem>.csv in it
    assert written == tmp_path / "brick.csv"
    header, *rows = list(csv.reader(written.open()))
    assert len(rows) == N + 1
    column = {name: [row[i] for row in rows] for i, name in enumerate(header)}
    np.testing.assert_array_equal([float(x) for x in column["t"]], r.t)
    np.testing.assert_array_equal([float(x) for x in column["q[x]"]], r.q[r.joint("x")])
    assert column["u[x]"][0] == "" and [float(x) for x in column["u[x]"][1:]] == r.u[0].tolist()
    assert column["mode[bottom_left]"][1:] == run.modes["bottom_left"]
    assert [float(x) for x in column["force_world[top_left].z"][1:]] == r.force_world[2, 2].tolist()


def test_save_and_read_round_trip(run: cto.Run, tmp_path: Path) -> None:
    back = cto.read(run.save(tmp_path / "brick.mcap"))
    assert back.result.to_dict() == run.result.to_dict()
    assert back.verdict == run.verdict and back.energy == run.energy
    assert back.modes == run.modes
    assert back.record.problem_text == (PROBLEMS / "brick.yaml").read_text()


def test_read_of_a_missing_file_is_one_cto_error(tmp_path: Path) -> None:
    with pytest.raises(CtoError, match="no such file"):
        cto.read(tmp_path / "none.mcap")


def test_a_problem_given_as_data_resolves_its_paths_against_base_dir(tmp_path: Path) -> None:
    data = yaml.safe_load((PROBLEMS / "brick.yaml").read_text())  # urdf: ../robots/brick.urdf
    problem = cto.load(data, base_dir=PROBLEMS)
    assert problem.robot.urdf.resolve() == (ROOT / "robots" / "brick.urdf").resolve()
    assert problem.file.path == PROBLEMS / "brick.yaml" and yaml.safe_load(problem.file.text) == data
    with pytest.raises(CtoError, match="brick.urdf"):
        cto.load(data, base_dir=tmp_path)  # no ../robots beside it


def test_errors_in_data_name_the_problem_and_the_key() -> None:
    data = brick_data() | {"name": "slab"}
    data["horizon"]["steps"] = "many"
    with pytest.raises(SpecError, match=r"^slab\.yaml: horizon\.steps: "):
        cto.load(data)
    with pytest.raises(SpecError, match="not plain YAML data"):
        cto.load(brick_data() | {"description": Path("x")})
    with pytest.raises(TypeError, match="base_dir"):
        cto.load(PROBLEMS / "brick.yaml", base_dir=PROBLEMS)


def test_a_data_problem_solves_like_its_file(run: cto.Run) -> None:
    from_data = cto.solve(cto.load(yaml.safe_load((PROBLEMS / "brick.yaml").read_text()), base_dir=PROBLEMS))
    assert from_data.result.iterations == run.result.iterations
    np.testing.assert_array_equal(from_data.q, run.q)


def test_cli_export_writes_the_same_files_as_the_api(run: cto.Run, tmp_path: Path) -> None:
    saved = run.save(tmp_path / "brick.mcap")
    runner = CliRunner()
    for name in ("out.npz", "out.csv"):
        done = runner.invoke(app, ["export", str(saved), "-o", str(tmp_path / name)])
        assert done.exit_code == 0, done.output
    with np.load(tmp_path / "out.npz") as z, np.load(run.to_npz(tmp_path / "api.npz")) as api:
        assert z.files == api.files and all(np.array_equal(z[k], api[k]) for k in z.files)
    assert (tmp_path / "out.csv").read_text() == run.to_csv(tmp_path / "api.csv").read_text()


@pytest.mark.parametrize(
    ("target", "message"),
    [("out.txt", "cannot export to .txt"), ("missing/out.npz", "does not exist"), ("brick.mcap", "input")],
)
def test_cli_export_refuses_bad_output_in_one_line(run: cto.Run, tmp_path: Path, target: str, message: str) -> None:
    saved = run.save(tmp_path / "brick.mcap")
    done = CliRunner().invoke(app, ["export", str(saved), "-o", str(tmp_path / target)])
    assert done.exit_code == 2
    assert done.output.count("\n") == 1 and message in done.output, done.output
    assert saved.read_bytes()[:8] == b"\x89MCAP0\r\n"  # the input is untouched


def test_export_of_another_suffix_is_an_export_error(run: cto.Run, tmp_path: Path) -> None:
    from cto.io.export import write_export

    with pytest.raises(ExportError):
        write_export(run.record, tmp_path / "out")
    assert not (tmp_path / "out").exists()
