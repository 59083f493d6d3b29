"""The command line end to end: exit codes, the result file, reading it back."""

from __future__ import annotations

from collections.abc import Callable
from importlib.metadata import version
from pathlib import Path

import numpy as np
import pytest
import typer
import yaml
from conftest import PROBLEMS, brick_data, short_brick_data
from typer.testing import CliRunner

from cto.cli import app
from cto.io import read_record, read_topics

runner = CliRunner()


def test_solve_writes_a_result_that_inspect_reads(tmp_path: Path) -> None:
    out = tmp_path / "brick.mcap"
    r = runner.invoke(app, ["solve", str(PROBLEMS / "brick.yaml"), "-o", str(out)])
    assert r.exit_code == 0, r.output
    assert "solved" in r.output and "stick" in r.output
    record = read_record(out)
    assert record.result.status == "solved"
    assert record.timeline.sequence("bottom_left") == ["stick", "slide+", "stick"]
    assert record.problem_text == (PROBLEMS / "brick.yaml").read_text()
    assert len(record.iterations) >= record.result.iterations
    shown = runner.invoke(app, ["inspect", str(out)])
    assert shown.exit_code == 0
    assert "bottom_left" in shown.output and "slide+" in shown.output and "solved" in shown.output


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_two_runs_write_the_same_messages(tmp_path: Path) -> None:
    problem = tmp_path / "brick.yaml"  # on 10 steps: the same messages twice whatever the horizon
    problem.write_text(yaml.safe_dump(short_brick_data(), sort_keys=False))
    a, b = tmp_path / "a.mcap", tmp_path / "b.mcap"
    for path in (a, b):
        assert runner.invoke(app, ["solve", str(problem), "-o", str(path), "--quiet"]).exit_code == 0
    assert read_topics(a) == read_topics(b)


def test_not_converged_exits_1_and_still_writes_the_best_iterate(tmp_path: Path, write_problem: Callable) -> None:
    data = brick_data()
    data["solver"] = {"ipopt": {"max_iter": 3}}
    out = tmp_path / "short.mcap"
    r = runner.invoke(app, ["solve", str(write_problem(data)), "-o", str(out), "--quiet"])
    assert r.exit_code == 1
    assert "not_converged" in r.output
    assert read_record(out).result.status == "not_converged"


def test_bad_input_exits_2_and_writes_nothing(tmp_path: Path, write_problem: Callable) -> None:
    data = brick_data()
    data["contacts"][0]["friction"] = -1.0
    out = tmp_path / "never.mcap"
    r = runner.invoke(app, ["solve", str(write_problem(data)), "-o", str(out)])
    assert r.exit_code == 2 and "contacts[0].friction" in r.output
    assert not out.exists() and list(tmp_path.glob("*.mcap")) == []


def test_inspect_of_a_non_result_file_exits_2(tmp_path: Path) -> None:
    path = tmp_path / "junk.mcap"
    path.write_bytes(b"not an mcap file at all")
    r = runner.invoke(app, ["inspect", str(path)])
    assert r.exit_code == 2 and "junk.mcap" in r.output


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_result_file_state_matches_the_result(tmp_path: Path) -> None:
    out = tmp_path / "brick.mcap"
    runner.invoke(app, ["solve", str(PROBLEMS / "brick.yaml"), "-o", str(out), "--quiet"])
    record = read_record(out)
    states = read_topics(out)["/state"]
    x = np.array([msg["q"]["x"] for _, msg in states])
    np.testing.assert_allclose(x, record.result.q[record.result.joint("x")])
    assert [t for t, _ in states] == [round(t * 1e9) for t in record.result.t]


def test_every_command_has_help() -> None:
    """-h and --help: the command's usage line, the first line of its docstring and every option."""
    group = typer.main.get_command(app)
    assert sorted(group.commands) == ["batch", "check", "examples", "export", "inspect", "layout", "plot", "regress", "replay", "solve"]
    for name, command in group.commands.items():
        for flag in ("-h", "--help"):
            r = runner.invoke(app, [name, flag], prog_name="cto", env={"COLUMNS": "200"})
            assert r.exit_code == 0, r.output
            assert f"Usage: cto {name} [OPTIONS]" in r.output
            assert " ".join(command.help.split("\n\n")[0].split()) in " ".join(r.output.replace("│", " ").split())
            for param in command.params:
                assert any(opt in r.output for opt in param.opts if opt.startswith("-")) or not param.opts[0].startswith("-")


def test_version_and_top_level_help() -> None:
    r = runner.invoke(app, ["--version"])
    assert r.exit_code == 0 and r.output == f"cto {version('cto')}\n"
    r = runner.invoke(app, ["-h"], prog_name="cto", env={"COLUMNS": "200"})
    assert r.exit_code == 0 and "Usage: cto [OPTIONS] COMMAND" in r.output and "replay" in r.output


def test_progress_in_a_log_is_a_line_every_ten_seconds() -> None:
    """Not a terminal: a line at a stage's first iteration, then at the first one 10 s (of the
    injected clock) after the last line; no live display."""
    import io

    from rich.console import Console

    from cto.cli import _Progress
    from cto.solver import Iteration, StageStarted

    now = [0.0]
    buffer = io.StringIO()
    progress = _Progress(Console(file=buffer, width=200), clock=lambda: now[0])
    for stage in range(2):
        progress(StageStarted(stage, 2, 10.0 ** -(stage + 2)))
        for i in range(100):
            now[0] += 0.3  # 0.3 s an iteration: a line every 34 iterations
            progress(Iteration(stage, i, 10.0 ** -(stage + 2), 1.5, 1e-3, 1e-4))
    lines = buffer.getvalue().splitlines()
    assert [(line.split()[1], int(line.split("iter")[1].split()[0])) for line in lines] == [
        ("1/2", 0), ("1/2", 34), ("1/2", 68), ("2/2", 0), ("2/2", 34), ("2/2", 68)
    ]
    assert "inf_pr 1.0e-03" in lines[0] and "1e-02" in lines[0]


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_solve_shows_the_problem_table_before_the_first_stage(tmp_path: Path) -> None:
    path = tmp_path / "brick.yaml"
    path.write_text(yaml.safe_dump(brick_data(), sort_keys=False))
    r = CliRunner().invoke(app, ["solve", str(path), "-o", str(tmp_path / "brick.mcap")])
    assert r.exit_code == 0, r.output
    assert r.output.index("problem brick") < r.output.index("stage 1/3") < r.output.index("result brick")
    assert "NLP" in r.output and r.output.count("problem brick") == 1
