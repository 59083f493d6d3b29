"""Output paths are checked before any work: one line, exit 2, nothing written, inputs kept."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

import pytest
from conftest import PROBLEMS, brick_data, short_brick_data
from typer.testing import CliRunner

from cto.cli import app
from cto.io import read_record
from cto.paths import OutputPathError, check_output_dir, check_output_file, safe_name

runner = CliRunner()


@pytest.fixture
def read_only_dir(tmp_path: Path) -> Path:
    """A folder nobody may write in (root ignores permission bits, so then /proc)."""
    if os.geteuid() == 0:
        return Path("/proc")
    folder = tmp_path / "locked"
    folder.mkdir(mode=0o555)
    return folder


def _one_error_line(r, *words: str) -> None:
    lines = r.output.strip().splitlines()
    assert r.exit_code == 2, r.output
    assert len(lines) == 1 and lines[0].startswith("error: "), r.output
    assert all(w in lines[0] for w in words), lines[0]


@pytest.mark.parametrize(
    ("name", "expected"),
    [("brick", "brick"), ("../../evil", "_.._evil"), ("a/b", "a_b"), ("..", "_"), ("", "_"), ("x y", "x_y")],
)
def test_safe_name_is_one_component_that_stays_in_its_folder(name: str, expected: str) -> None:
    assert safe_name(name) == expected
    assert Path(safe_name(name)).name == safe_name(name) and not safe_name(name).startswith(".")


def test_check_output_file(tmp_path: Path, read_only_dir: Path) -> None:
    assert check_output_file(tmp_path / "new.mcap") == tmp_path / "new.mcap"
    problem = tmp_path / "p.yaml"
    problem.write_text("x")
    cases = {
        tmp_path / "missing" / "out.mcap": "directory '.*missing' does not exist",
        tmp_path: "is a directory",
        problem / "out.mcap": "is not a directory",
        read_only_dir / "out.mcap": "cannot write",
        tmp_path / "." / "p.yaml": "is an input",
    }
    for path, message in cases.items():
        with pytest.raises(OutputPathError, match=message):
            check_output_file(path, [problem])


def test_check_output_dir(tmp_path: Path, read_only_dir: Path) -> None:
    assert check_output_dir(tmp_path / "a" / "b") == tmp_path / "a" / "b"  # created later
    assert not (tmp_path / "a").exists()
    (tmp_path / "file").write_text("x")
    with pytest.raises(OutputPathError, match="is a file"):
        check_output_dir(tmp_path / "file")
    with pytest.raises(OutputPathError, match="is a file"):
        check_output_dir(tmp_path / "file" / "sub")
    with pytest.raises(OutputPathError, match="cannot write"):
        check_output_dir(read_only_dir / "plots")


@pytest.mark.parametrize("where", ["missing/out.mcap", ".", "problem.yaml", "read-only"])
def test_solve_refuses_a_bad_output_before_solving(
    where: str, tmp_path: Path, write_problem: Callable, read_only_dir: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    problem = write_problem(brick_data())
    before = problem.read_text()
    target = read_only_dir / "out.mcap" if where == "read-only" else tmp_path / where
    monkeypatch.setattr("cto.pipeline.transcribe", _never_built)  # refused before the build
    r = runner.invoke(app, ["solve", str(problem), "-o", str(target)])
    _one_error_line(r, str(target))
    assert problem.read_text() == before
    assert list(tmp_path.glob("*.mcap")) == []


def _never_built(*args: object, **kwargs: object) -> None:
    raise AssertionError("the NLP was built before the refusal")


def test_solve_refuses_to_overwrite_the_robot(tmp_path: Path, write_problem: Callable) -> None:
    data = brick_data()
    urdf = tmp_path / "brick.urdf"  # a copy: a failing test must not break the shipped robot
    urdf.write_text(Path(data["robot"]["urdf"]).read_text())
    data["robot"]["urdf"] = str(urdf)
    r = runner.invoke(app, ["solve", str(write_problem(data)), "-o", str(urdf)])
    _one_error_line(r, "is an input")
    assert urdf.read_text() == Path(brick_data()["robot"]["urdf"]).read_text()


@pytest.mark.parametrize(("name", "file"), [("../../evil", "_.._evil.mcap"), ("two/parts", "two_parts.mcap")])
def test_default_result_name_stays_in_the_working_directory(
    name: str, file: str, tmp_path: Path, write_problem: Callable, monkeypatch: pytest.MonkeyPatch
) -> None:
    data = short_brick_data() | {"name": name}  # what is written, not how: the brick on 10 steps
    work = tmp_path / "a" / "b"
    work.mkdir(parents=True)
    monkeypatch.chdir(work)
    r = runner.invoke(app, ["solve", str(write_problem(data)), "--quiet"])
    assert r.exit_code == 0, r.output
    assert sorted(p.name for p in work.iterdir()) == [file]
    assert read_record(work / file).result.problem == name
    assert list(tmp_path.rglob("evil*")) == []


def test_replay_never_replaces_its_input(tmp_path: Path) -> None:
    result = tmp_path / "r.mcap"
    result.write_bytes(b"a result")
    _one_error_line(runner.invoke(app, ["replay", str(result), "-o", str(result)]), "is an input")
    _one_error_line(runner.invoke(app, ["replay", str(result), "-o", str(tmp_path / "no" / "x.mcap")]), "does not exist")
    assert result.read_bytes() == b"a result"


def test_plot_batch_and_regress_refuse_a_file_as_their_folder(tmp_path: Path) -> None:
    taken = tmp_path / "taken"
    taken.write_text("x")
    result = tmp_path / "r.mcap"
    result.write_bytes(b"a result")
    _one_error_line(runner.invoke(app, ["plot", str(result), "-o", str(taken)]), "is a file")
    sweep = PROBLEMS.parent / "sweeps" / "brick_friction.yaml"
    _one_error_line(runner.invoke(app, ["batch", str(sweep), "-o", str(taken)]), "is a file")
    brick = str(PROBLEMS / "brick.yaml")
    _one_error_line(runner.invoke(app, ["regress", brick, "-o", str(taken)]), "is a file")
    junit = tmp_path / "no" / "junit.xml"
    _one_error_line(runner.invoke(app, ["regress", brick, "--junit", str(junit)]), "does not exist")
    assert taken.read_text() == "x"
