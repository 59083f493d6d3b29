"""`cto batch`: overrides at key paths, variants validated up front, resume, executors agree."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

import pytest
import yaml
from conftest import ROOT, brick_data, short_brick_data
from typer.testing import CliRunner

from cto.batch import (
    SUMMARY_CSV,
    apply_overrides,
    canonical_text,
    load_sweep,
    run_sweep,
    warm_start_rounds,
    write_summary,
)
from cto.cli import app
from cto.errors import CtoError, SpecError
from cto.executors import DaskCluster, LocalPool
from cto.io import read_record
from cto.spec.parse import Where

runner = CliRunner()
TIMING = ("solve_time", "resumed")  # the only columns that may differ between two runs


def _base(folder: Path) -> Path:
    """The brick with an explicit Ipopt section, so sweeps can override its iteration limit; on
    10 steps (conftest.short_brick_data): a batch's bookkeeping does not depend on the horizon."""
    data = short_brick_data()
    data["solver"] = {"ipopt": {"max_iter": 3000}}
    path = folder / "brick.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.fixture
def base(tmp_path: Path) -> Path:
    return _base(tmp_path)


def _sweep(tmp_path: Path, body: dict[str, Any], name: str = "sweep.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump({"name": "s", "problem": "brick.yaml", **body}, sort_keys=False))
    return path


def _rows(folder: Path, drop: tuple[str, ...] = TIMING) -> list[dict[str, str]]:
    with (folder / SUMMARY_CSV).open() as f:
        return [{k: v for k, v in row.items() if k not in drop} for row in csv.DictReader(f)]


def test_overrides_reach_every_item_or_one() -> None:
    data = brick_data()
    where = Where("sweep.yaml").key("grid")
    varied = apply_overrides(
        data, {"contacts[*].friction": 0.3, "contacts[1].point": [0, 0, 0], "final.q.x": 0.4}, where, "brick.yaml"
    )
    assert [c["friction"] for c in varied["contacts"]] == [0.3] * 4
    assert [c["point"] for c in varied["contacts"]][:3] == [[-0.1, 0, -0.05], [0, 0, 0], [-0.1, 0, 0.05]]
    assert varied["final"]["q"]["x"] == 0.4
    assert data["contacts"][0]["friction"] == 0.5  # the base is not changed


@pytest.mark.parametrize(
    ("path", "message"),
    [
        (
            "contacts[*].frction",
            "grid.contacts[*].frction: not in brick.yaml: contacts[0] has no key 'frction' (did you mean 'friction'?",
        ),
        (
            "horizn.steps",
            "grid.horizn.steps: not in brick.yaml: the top level has no key 'horizn' (did you mean 'horizon'?",
        ),
        ("contacts[7].friction", "not in brick.yaml: contacts has 4 items, no index 7"),
        ("final.q.x[0]", "not in brick.yaml: final.q.x is not a list"),
        ("contacts[x]", "grid.contacts[x]: not a key path"),
    ],
)
def test_an_override_path_must_exist_in_the_base(path: str, message: str) -> None:
    with pytest.raises(SpecError, match="^sweep.yaml: ") as e:
        apply_overrides(brick_data(), {path: 1.0}, Where("sweep.yaml").key("grid"), "brick.yaml")
    assert message in str(e.value)


def test_grid_is_every_combination() -> None:
    sweep = load_sweep(ROOT / "sweeps" / "brick_friction.yaml")
    assert [v.name for v in sweep.variants] == [f"brick_friction-00{i}" for i in range(6)]
    assert sweep.paths == ["contacts[*].friction", "final.q.x"]
    assert [tuple(v.overrides.values()) for v in sweep.variants] == [
        (mu, x) for mu in (0.3, 0.5, 0.7) for x in (0.4, 0.5)
    ]
    last = sweep.variants[-1]
    assert last.data["contacts"][3]["friction"] == 0.7 and last.data["final"]["q"]["x"] == 0.5
    assert yaml.safe_load(last.text) == last.data and last.text == canonical_text(last.data)
    assert len({v.sha256 for v in sweep.variants}) == 6


def test_every_variant_is_validated_before_any_runs(tmp_path: Path, base: Path) -> None:
    sweep = _sweep(tmp_path, {"variants": [{"contacts[*].friction": 0.3}, {"contacts[0].friction": -1.0}]})
    r = runner.invoke(app, ["batch", str(sweep), "-o", str(tmp_path / "out"), "-j", "1"])
    assert r.exit_code == 2
    where = "sweep.yaml: variants[1]: variant s-001 (contacts[0].friction=-1.0): "
    assert where + "brick.yaml: contacts[0].friction: must be ≥ 0" in r.output
    assert not (tmp_path / "out").exists()


def test_sweep_file_errors_name_the_key(tmp_path: Path, base: Path) -> None:
    with pytest.raises(SpecError, match=r"sweep.yaml: gird: unknown key \(did you mean 'grid'\?"):
        load_sweep(_sweep(tmp_path, {"gird": {"final.q.x": [0.4]}}))
    with pytest.raises(SpecError, match="sweep.yaml: give either 'grid'"):
        load_sweep(_sweep(tmp_path, {"grid": {"final.q.x": [0.4]}, "variants": [{"final.q.x": 0.5}]}))
    with pytest.raises(SpecError, match=r"sweep.yaml: grid.final.q.x: must not be empty"):
        load_sweep(_sweep(tmp_path, {"grid": {"final.q.x": []}}))
    with pytest.raises(SpecError, match=r"sweep.yaml: problem: file 'nowhere.yaml' not found"):
        load_sweep(_sweep(tmp_path, {"problem": "nowhere.yaml", "grid": {"final.q.x": [0.4]}}))


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_resume_skips_finished_variants(tmp_path: Path, base: Path) -> None:
    path = _sweep(tmp_path, {"grid": {"final.q.x": [0.4, 0.5]}})
    out = tmp_path / "out"
    with LocalPool(1) as pool:
        first = run_sweep(load_sweep(path), out, pool)
    assert [o.status for o in first.outcomes] == ["solved", "solved"]
    record = read_record(out / "s-000.mcap")
    assert record.problem_sha256 == load_sweep(path).variants[0].sha256
    assert yaml.safe_load(record.problem_text)["final"]["q"]["x"] == 0.4
    stamps = {p.name: p.stat().st_mtime_ns for p in out.glob("*.mcap")}

    again = runner.invoke(app, ["batch", str(path), "-o", str(out), "-j", "1"])
    assert again.exit_code == 0, again.output
    assert "2 variants: 2 solved, 0 not, 2 resumed" in again.output
    assert {p.name: p.stat().st_mtime_ns for p in out.glob("*.mcap")} == stamps
    assert _rows(out) == [{k: v for k, v in row.items() if k not in TIMING} for row in _rows(out, ())]

    _sweep(tmp_path, {"grid": {"final.q.x": [0.4, 0.45]}})  # variant 1 changed: only it is solved again
    with LocalPool(1) as pool:
        third = run_sweep(load_sweep(path), out, pool)
    assert [o.resumed for o in third.outcomes] == [True, False]
    assert (out / "s-000.mcap").stat().st_mtime_ns == stamps["s-000.mcap"]
    assert (out / "s-001.mcap").stat().st_mtime_ns != stamps["s-001.mcap"]


@pytest.fixture(scope="module")
def one_failed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Any, Path]:
    """`cto batch` of two variants of the brick, the second stopped after one Ipopt iteration:
    the run's CLI result and its output folder, read by the two tests below (one batch for both)."""
    folder = tmp_path_factory.mktemp("one_failed")
    _base(folder)
    path = _sweep(folder, {"variants": [{"final.q.x": 0.4}, {"solver.ipopt.max_iter": 1}]})
    return runner.invoke(app, ["batch", str(path), "-o", str(folder / "out"), "-j", "1"]), folder / "out"


def test_a_failed_variant_is_reported_not_dropped(one_failed: tuple[Any, Path]) -> None:
    r, out = one_failed
    assert r.exit_code == 1
    assert "s-001: not_converged" in r.output and "1 solved, 1 not" in r.output
    rows = _rows(out)
    assert [(row["variant"], row["status"]) for row in rows] == [("s-000", "solved"), ("s-001", "not_converged")]


@pytest.mark.slow
def test_a_rerun_retries_unconverged_variants_unless_skip_failed(tmp_path: Path, base: Path) -> None:
    path = str(_sweep(tmp_path, {"variants": [{"final.q.x": 0.4}, {"solver.ipopt.max_iter": 1}]}))
    out = tmp_path / "out"
    first = runner.invoke(app, ["batch", path, "-o", str(out), "-j", "1"])
    assert first.exit_code == 1 and "s-001: not_converged" in first.output
    stamps = {p.name: p.stat().st_mtime_ns for p in out.glob("*.mcap")}
    assert sorted(stamps) == ["s-000.mcap", "s-001.mcap"]  # the unconverged best iterate is kept

    again = runner.invoke(app, ["batch", path, "-o", str(out), "-j", "1"])
    assert again.exit_code == 1 and "1 solved, 1 not, 1 resumed" in again.output
    assert (out / "s-000.mcap").stat().st_mtime_ns == stamps["s-000.mcap"]
    assert (out / "s-001.mcap").stat().st_mtime_ns != stamps["s-001.mcap"]  # solved again
    assert [row["resumed"] for row in _rows(out, ())] == ["True", "False"]

    stamps = {p.name: p.stat().st_mtime_ns for p in out.glob("*.mcap")}
    skipped = runner.invoke(app, ["batch", path, "-o", str(out), "-j", "1", "--skip-failed"])
    assert skipped.exit_code == 1 and "1 solved, 1 not, 2 resumed" in skipped.output
    assert {p.name: p.stat().st_mtime_ns for p in out.glob("*.mcap")} == stamps
    assert [(row["status"], row["resumed"]) for row in _rows(out, ())] == [
        ("solved", "True"),
        ("not_converged", "True"),
    ]


def test_batch_writes_the_summary_as_parquet_too(one_failed: tuple[Any, Path]) -> None:
    import pyarrow.parquet

    r, out = one_failed
    assert "summary.parquet" in r.output
    table = pyarrow.parquet.read_table(out / "summary.parquet").to_pylist()
    csv_rows = _rows(out, ())
    assert [row["variant"] for row in table] == ["s-000", "s-001"]
    assert [row["status"] for row in table] == ["solved", "not_converged"]
    assert table[0]["final.q.x"] == 0.4 and table[1]["solver.ipopt.max_iter"] == 1  # typed, not text
    assert (table[0]["physical"], table[0]["verdict"]) == (True, "ok")  # the physical verdict's columns
    assert (csv_rows[0]["physical"], csv_rows[0]["verdict"]) == ("True", "ok")
    failing = table[1]["verdict"].split(";")  # one Ipopt iteration: far from physical
    assert table[1]["physical"] is (failing == ["ok"]) and all(failing)
    for row, text in zip(table, csv_rows):
        assert set(row) == set(text)
        assert row["objective"] == pytest.approx(float(text["objective"]), rel=1e-12)
        assert row["iterations"] == int(text["iterations"])


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_warm_start_seeds_each_variant_from_its_nearest_solved_neighbour(tmp_path: Path, base: Path) -> None:
    grid = load_sweep(ROOT / "sweeps" / "brick_friction.yaml")
    # (μ, x) with μ in 0.3, 0.5, 0.7 and x in 0.4, 0.5, both scaled to their range: μ steps are nearer
    assert warm_start_rounds(grid) == [[0], [1, 2], [3, 4], [5]]
    path = _sweep(tmp_path, {"grid": {"final.q.x": [0.5, 0.45]}, "warm_start": True})
    with LocalPool(1) as pool:
        done = run_sweep(load_sweep(path), tmp_path / "out", pool)
    assert [(o.status, o.seed) for o in done.outcomes] == [("solved", ""), ("solved", "s-000")]
    assert [row["seed"] for row in _rows(tmp_path / "out")] == ["", "s-000"]


@pytest.mark.slow
def test_dask_gives_the_same_summary_as_the_local_pool(tmp_path: Path, base: Path) -> None:
    distributed = pytest.importorskip("distributed")
    path = str(_sweep(tmp_path, {"grid": {"contacts[*].friction": [0.4, 0.6]}}))
    local = runner.invoke(app, ["batch", path, "-o", str(tmp_path / "local"), "-j", "2"])
    assert local.exit_code == 0, local.output
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        dask = runner.invoke(
            app, ["batch", path, "-o", str(tmp_path / "dask"), "--scheduler", cluster.scheduler_address]
        )
    assert dask.exit_code == 0, dask.output
    assert _rows(tmp_path / "dask") == _rows(tmp_path / "local")
    assert [row["status"] for row in _rows(tmp_path / "local")] == ["solved", "solved"]
    for name in ("s-000.mcap", "s-001.mcap"):
        a, b = read_record(tmp_path / "local" / name), read_record(tmp_path / "dask" / name)
        assert a.problem_sha256 == b.problem_sha256 and a.result.objective == b.result.objective


def test_an_unreachable_scheduler_is_a_cto_error() -> None:
    pytest.importorskip("distributed")
    with pytest.raises(CtoError, match="cannot connect to the Dask scheduler at tcp://127.0.0.1:9"):
        DaskCluster("tcp://127.0.0.1:9", timeout=0.25)  # nothing listens there: any wait gives up


def test_the_summary_is_also_parquet_when_pyarrow_is_installed(tmp_path: Path) -> None:
    from pyarrow import parquet  # in the test extra
    rows = [
        {"variant": "s-000", "final.q.x": 0.4, "status": "solved", "objective": 22.4, "error": ""},
        {"variant": "s-001", "final.q.x": 0.5, "status": "error", "objective": None, "error": "boom"},
    ]
    assert [p.name for p in write_summary(tmp_path, rows)] == [SUMMARY_CSV, "summary.parquet"]
    assert parquet.read_table(tmp_path / "summary.parquet").to_pylist() == rows


@pytest.mark.slow
def test_a_walker_started_from_its_neighbours_gait_needs_far_fewer_iterations(tmp_path: Path) -> None:
    """The 0.33 m-stride walker, solved cold and started from the solved 0.30 m one (docs/benchmarks.md, "Batch
    warm starts": 953 against 153 iterations on this machine): a neighbour's gait must save at
    least half, and both plans must be physical."""
    shipped = yaml.safe_load((ROOT / "sweeps" / "walker_stride.yaml").read_text())
    strides = {"constraints[1].min": shipped["grid"]["constraints[1].min"][:2]}
    runs = {}
    for warm in (False, True):
        body = {"name": "w", "problem": str(ROOT / "problems" / "walker.yaml"), "grid": strides, "warm_start": warm}
        path = tmp_path / f"warm_{warm}.yaml"
        path.write_text(yaml.safe_dump(body))
        with LocalPool(1) as pool:
            runs[warm] = run_sweep(load_sweep(path), tmp_path / f"out_{warm}", pool).outcomes
    cold, seeded = runs[False][1], runs[True][1]
    assert seeded.seed == "w-000" and cold.seed == ""
    assert cold.status == seeded.status == "solved"
    assert seeded.iterations < 0.5 * cold.iterations, (seeded.iterations, cold.iterations)
