"""``cto examples``: the shipped problems listed, copied with what they need, nothing overwritten;
and the optional extras' one-line errors."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from conftest import PROBLEMS, SHIPPED, shipped_problems
from typer.testing import CliRunner

from cto.cli import app
from cto.errors import MissingExtra
from cto.problem import load

runner = CliRunner()


def test_the_list_names_every_shipped_problem_with_its_description() -> None:
    got = runner.invoke(app, ["examples"])
    assert got.exit_code == 0
    lines = got.stdout.splitlines()
    assert [line.split()[0] for line in lines] == SHIPPED
    assert any(line.startswith("brick.yaml") and "Push a brick" in line for line in lines)


@pytest.fixture(scope="module")
def copied(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """``cto examples copy --all`` into a fresh folder, once for this module."""
    dest = tmp_path_factory.mktemp("examples")
    got = runner.invoke(app, ["examples", "copy", "--all", str(dest)])
    assert got.exit_code == 0, got.output
    return dest


def test_copy_all_writes_every_shipped_problem_and_its_guesses(copied: Path) -> None:
    assert sorted(p.name for p in (copied / "problems").iterdir() if p.is_file()) == SHIPPED
    assert (copied / "problems" / "guesses" / "runner_point.mcap").is_file()


@pytest.mark.parametrize("name", shipped_problems())
def test_every_copied_problem_loads_with_its_robot_and_guesses(copied: Path, name: str) -> None:
    """Its robot, guesses and start states resolve in the copy."""
    assert load(copied / "problems" / name).steps > 0


def test_a_copy_writes_only_what_is_missing(tmp_path: Path) -> None:
    first = runner.invoke(app, ["examples", "copy", "brick.yaml", str(tmp_path)])
    assert first.exit_code == 0
    assert first.stdout.split() == [str(tmp_path / "problems" / "brick.yaml"), str(tmp_path / "robots" / "brick.urdf")]
    assert (tmp_path / "robots" / "brick.urdf").read_bytes() == (PROBLEMS.parent / "robots" / "brick.urdf").read_bytes()
    again = runner.invoke(app, ["examples", "copy", "brick.yaml", str(tmp_path)])
    assert again.exit_code == 0 and again.stdout == ""


def test_a_differing_file_stops_the_copy_before_anything_is_written(tmp_path: Path) -> None:
    (tmp_path / "robots").mkdir()
    (tmp_path / "robots" / "walker.urdf").write_text("mine")
    got = runner.invoke(app, ["examples", "copy", "--all", str(tmp_path)])
    assert got.exit_code == 2
    assert "walker.urdf: exists and differs from the shipped file; nothing was copied" in got.stderr
    assert (tmp_path / "robots" / "walker.urdf").read_text() == "mine"
    assert not (tmp_path / "problems").exists()


@pytest.mark.parametrize(
    ("args", "message"),
    [(["brick.yml", "out"], "brick.yml: not a shipped example (known: box_drop.yaml"),
     (["out"], "give NAME ... DEST or --all DEST"),
     (["--all", "brick.yaml", "out"], "give NAME ... DEST or --all DEST")],
)
def test_a_wrong_copy_is_one_line_and_exit_2(args: list[str], message: str, tmp_path: Path) -> None:
    got = runner.invoke(app, ["examples", "copy", *args])
    assert got.exit_code == 2
    assert message in got.stderr


def test_cto_plot_without_matplotlib_names_the_extra(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    for name in [m for m in sys.modules if m.split(".")[0] == "matplotlib"] + ["matplotlib"]:
        monkeypatch.setitem(sys.modules, name, None)  # an import of it fails as if not installed
    monkeypatch.delitem(sys.modules, "cto.plot", raising=False)
    got = runner.invoke(app, ["plot", str(tmp_path / "x.mcap")])
    assert got.exit_code == 2
    assert got.stderr == "error: cto plot needs matplotlib, which is not installed: pip install 'cto[plots]'\n"


def test_a_dask_cluster_without_dask_names_the_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    from cto.executors import DaskCluster

    for name in [m for m in sys.modules if m.split(".")[0] == "distributed"] + ["distributed"]:
        monkeypatch.setitem(sys.modules, name, None)
    with pytest.raises(MissingExtra, match=r"pip install 'cto\[dask\]'"):
        DaskCluster("tcp://127.0.0.1:1")
