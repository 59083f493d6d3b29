"""`cto regress`: a changed problem is caught, the baseline file is stable, tolerances do what they say."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import pytest
from conftest import ROOT, brick_data
from typer.testing import CliRunner

from cto.cli import app
import cto.regress
from cto.errors import CtoError, SpecError
from cto.io import read_record
from cto.regress import Baseline, Entry, Tolerances, compare, dumps, entry, junit_xml, read_baseline, solve
from cto.regress import Report as RegressReport

runner = CliRunner()


def _entry(**changes: object) -> Entry:
    """A made-up brick-like entry: two sliding corners, two open ones, 20 steps."""
    base = Entry(
        problem_sha256="0" * 64,
        status="solved",
        objective=25.0762,
        residuals={"bounds": 0.0, "complementarity": 1e-12, "dynamics": 1e-16, "min_force": 0.0, "min_gap": -1e-13},
        modes={"left": "stick*2 slide+*15 stick*3", "right": "stick*2 slide+*15 stick*3", "top": "open*20"},
        iterations=66,
        wall_time=0.3,
    )
    return replace(base, **changes)


def _failed(checks: list) -> list[str]:
    return [c.quantity for c in checks if not c.ok]


@pytest.mark.slow
def test_a_changed_friction_in_a_copy_is_caught(tmp_path: Path, write_problem: Callable) -> None:
    data = brick_data()
    problem = write_problem(data, "brick.yaml")
    baseline = tmp_path / "regress" / "baseline.json"
    made = runner.invoke(app, ["regress", "--update", "--baseline", str(baseline), str(problem)])
    assert made.exit_code == 0, made.output
    assert read_baseline(baseline).problems.keys() == {"../brick.yaml"}

    held = runner.invoke(app, ["regress", "--baseline", str(baseline)])  # default: the baseline's problems
    assert held.exit_code == 0, held.output
    assert "1 hold, 0 regressed" in held.output

    for contact in data["contacts"]:
        contact["friction"] = 0.6
    write_problem(data, "brick.yaml")
    junit = tmp_path / "report.xml"
    caught = runner.invoke(app, ["regress", "--baseline", str(baseline), "--junit", str(junit)])
    assert caught.exit_code == 1, caught.output
    assert "objective: 25.0762 → " in caught.output and "0 hold, 1 regressed" in caught.output
    assert "the problem file changed" in caught.output
    suite = ET.parse(junit).getroot().find("testsuite")
    assert suite.get("tests") == "1" and suite.get("failures") == "1"
    assert "objective" in suite.find("testcase/failure").get("message")
    assert (tmp_path / "regress" / "runs" / "brick.yaml.mcap").is_file()  # the run is kept


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_baseline_round_trip_is_stable(tmp_path: Path) -> None:
    solved = solve(ROOT / "problems" / "brick.yaml", tmp_path)
    text = dumps(Baseline(problems={"../problems/brick.yaml": solved}))
    path = tmp_path / "baseline.json"
    path.write_text(text)
    read_back = read_baseline(path).problems["../problems/brick.yaml"]
    assert read_back == solved
    assert dumps(read_baseline(path)) == text
    # an independent second solve holds against the entry read back, and equals it but for the wall time
    (tmp_path / "again").mkdir()
    second = solve(ROOT / "problems" / "brick.yaml", tmp_path / "again")
    assert _failed(compare(read_back, second, Tolerances())) == []
    assert replace(second, wall_time=read_back.wall_time) == read_back
    # and so does the committed baseline, written by another run on another day
    shipped = read_baseline(ROOT / "regress" / "baseline.json").problems["../problems/brick.yaml"]
    assert _failed(compare(shipped, second, Tolerances())) == []
    # the kept result file gives the same entry: everything but the wall time is reproducible
    record = read_record(tmp_path / "brick.yaml.mcap")
    again = entry(record.result, record.timeline, record.problem_sha256, solved.wall_time)
    assert again == solved
    assert solved.sequence("bottom_left") == ["stick", "slide+", "stick"]


def test_objective_rtol() -> None:
    base = _entry()
    assert _failed(compare(base, _entry(objective=25.0762 * (1 + 5e-5)), Tolerances())) == []
    assert _failed(compare(base, _entry(objective=25.0762 * (1 + 5e-4)), Tolerances())) == ["objective"]
    assert _failed(compare(base, _entry(objective=25.0762 * (1 + 5e-4)), Tolerances(objective_rtol=1e-3))) == []
    assert _failed(compare(base, _entry(status="inaccurate"), Tolerances())) == ["status"]


def test_residuals_have_absolute_ceilings() -> None:
    base = _entry()
    grown = dict(base.residuals, dynamics=5e-7, min_gap=-5e-7)  # worse than the baseline, within 1e-6
    assert _failed(compare(base, _entry(residuals=grown), Tolerances())) == []
    broken = dict(base.residuals, dynamics=2e-6, min_gap=-2e-6)
    assert _failed(compare(base, _entry(residuals=broken), Tolerances())) == ["residuals.dynamics", "residuals.min_gap"]
    assert _failed(compare(base, _entry(residuals=broken), Tolerances(residual_ceiling=1e-5))) == []
    # a baseline already above the ceiling regresses only if it gets worse still
    loose = _entry(residuals=dict(base.residuals, dynamics=1e-3))
    assert _failed(compare(loose, _entry(residuals=dict(base.residuals, dynamics=9e-4)), Tolerances())) == []


def test_modes_exact_or_by_similarity() -> None:
    base = _entry()
    shifted = _entry(modes=dict(base.modes, left="stick*3 slide+*14 stick*3"))  # same sequence, one step later
    assert _failed(compare(base, shifted, Tolerances())) == []
    lost = _entry(modes=dict(base.modes, left="stick*2 slide+*18"))  # never sticks again
    assert _failed(compare(base, lost, Tolerances())) == ["modes.left"]
    checks = compare(base, lost, Tolerances(mode_similarity=0.8))
    assert _failed(checks) == [] and 0.8 < checks[[c.quantity for c in checks].index("modes")].measure < 1.0
    assert _failed(compare(base, lost, Tolerances(mode_similarity=0.9))) == ["modes"]
    renamed = _entry(modes={"left": base.modes["left"], "other": "open*20"})
    assert _failed(compare(base, renamed, Tolerances())) == ["modes"]


def test_wall_time_fails_only_with_a_slowdown_limit() -> None:
    base, slow = _entry(), _entry(wall_time=0.9)
    assert _failed(compare(base, slow, Tolerances())) == []
    assert _failed(compare(base, slow, Tolerances(max_slowdown=2.0))) == ["wall_time"]
    assert _failed(compare(base, slow, Tolerances(max_slowdown=4.0))) == []


def test_iterations_may_grow_by_a_factor_and_a_slack() -> None:
    base = _entry()  # 66 iterations: the guard is 1.25 × 66 + 20 = 102.5
    assert _failed(compare(base, _entry(iterations=102), Tolerances())) == []
    assert _failed(compare(base, _entry(iterations=40), Tolerances())) == []  # fewer is never a regression
    checks = compare(base, _entry(iterations=103), Tolerances())
    assert _failed(checks) == ["iterations"]
    assert "more than 1.25 × 66 + 20 = 102" in next(c.note for c in checks if c.quantity == "iterations")
    assert _failed(compare(base, _entry(iterations=5000), Tolerances(iteration_growth=None))) == []


def test_junit_xml_lists_each_failed_check() -> None:
    good = RegressReport("a.yaml", compare(_entry(), _entry(), Tolerances()), 0.3)
    bad = RegressReport("b.yaml", compare(_entry(), _entry(status="not_converged", objective=1.0), Tolerances()), 0.4)
    root = ET.fromstring(junit_xml([good, bad]))
    cases = {c.get("name"): c for c in root.iter("testcase")}
    assert root.get("tests") == "2" and root.get("failures") == "1"
    assert cases["a.yaml"].find("failure") is None
    assert cases["b.yaml"].find("failure").text.splitlines()[0].startswith("status: solved → not_converged")


def test_bad_input_exits_2(tmp_path: Path, write_problem: Callable) -> None:
    problem = write_problem(brick_data(), "brick.yaml")
    missing = runner.invoke(app, ["regress", "--baseline", str(tmp_path / "none.json"), str(problem)])
    assert missing.exit_code == 2 and "none.json" in missing.output and "--update" in missing.output
    baseline = tmp_path / "b.json"
    baseline.write_text(dumps(Baseline()))
    unknown = runner.invoke(app, ["regress", "--baseline", str(baseline), str(problem)])
    assert unknown.exit_code == 2 and "not in" in unknown.output
    baseline.write_text(dumps(Baseline(problems={"brick.yaml": _entry(modes={"left": "stick 2"})})))
    with pytest.raises(SpecError, match=r"b.json: problems.brick.yaml.modes.left: expected runs of modes"):
        read_baseline(baseline)
    baseline.write_text('{"problems": {}, "versoin": 1}')
    typo = runner.invoke(app, ["regress", "--baseline", str(baseline), str(problem)])
    assert typo.exit_code == 2 and "b.json: versoin: unknown key (did you mean 'version'?" in typo.output


def test_shipped_baseline_is_stable_and_names_shipped_problems() -> None:
    path = ROOT / "regress" / "baseline.json"
    baseline = read_baseline(path)
    assert dumps(baseline) == path.read_text()
    assert baseline.problems and all((path.parent / key).is_file() for key in baseline.problems)


def test_regress_and_batch_have_help() -> None:
    for command in ("regress", "batch"):
        r = runner.invoke(app, [command, "--help"])
        assert r.exit_code == 0 and "Usage" in r.output and "Exit status" in r.output


def test_slow_entries_run_only_when_asked(tmp_path: Path) -> None:
    """An entry stored with --update --slow is left out of a plain run (and said so) and run by --slow."""
    baseline, runs = tmp_path / "baseline.json", tmp_path / "runs"
    problem = ROOT / "problems" / "double_pendulum.yaml"
    stored = runner.invoke(app, ["regress", "--update", "--slow", str(problem), "--baseline", str(baseline), "-o", str(runs)])
    assert stored.exit_code == 0, stored.output
    assert next(iter(read_baseline(baseline).problems.values())).slow
    plain = runner.invoke(app, ["regress", "--baseline", str(baseline), "-o", str(runs)])
    assert plain.exit_code == 0 and "0 problems" in plain.output and "skipped 1 slow entries" in plain.output
    asked = runner.invoke(app, ["regress", "--slow", "--baseline", str(baseline), "-o", str(runs)])
    assert asked.exit_code == 0 and "1 problems: 1 hold" in asked.output
    updated = runner.invoke(app, ["regress", "--update", "--baseline", str(baseline), "-o", str(runs)])
    assert updated.exit_code == 0 and next(iter(read_baseline(baseline).problems.values())).slow  # the mark is kept


def test_run_compares_with_a_tiny_baseline_and_returns_its_typed_report(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The library's run, without the CLI and without a solve (a stub stands in): one problem
    holds, one regressed, the slow one is skipped, the JUnit report written; a problem the
    baseline lacks is refused before anything is solved or written."""
    problems = {name: tmp_path / f"{name}.yaml" for name in ("a", "b", "c")}
    for path in problems.values():
        path.write_text("stub: 1\n")
    baseline = tmp_path / "baseline.json"
    baseline.write_text(dumps(Baseline(problems={"a.yaml": _entry(), "b.yaml": _entry(), "c.yaml": _entry(slow=True)})))
    solved: list[str] = []

    def stub(problem: Path, output: Path) -> Entry:
        solved.append(Path(problem).name)
        return _entry(objective=30.0) if Path(problem).name == "b.yaml" else _entry()

    monkeypatch.setattr(cto.regress, "solve", stub)
    junit = tmp_path / "report.xml"
    done = cto.regress.run(None, baseline, Tolerances(), junit=junit)
    assert isinstance(done, cto.regress.Run) and solved == ["a.yaml", "b.yaml"]
    assert [path.name for path, _ in done.solved] == ["a.yaml", "b.yaml"]
    assert [r.ok for r in done.reports] == [True, False] and done.failed == 1
    assert _failed(done.reports[1].checks) == ["objective"]
    assert done.skipped == ("c.yaml",) and done.runs == tmp_path / "runs"
    assert ET.parse(junit).getroot().get("failures") == "1"

    solved.clear()
    unknown = tmp_path / "d.yaml"
    unknown.write_text("stub: 1\n")
    with pytest.raises(CtoError, match="not in .*cto regress --update"):
        cto.regress.run([problems["a"], unknown], baseline, Tolerances(), junit=tmp_path / "other.xml")
    assert solved == [] and not (tmp_path / "other.xml").exists()


def _render(renderable: object) -> list[str]:
    """The lines of ``renderable`` on a console 80 columns wide (what a log or a pipe gets)."""
    import io

    from rich.console import Console

    console = Console(width=80, record=True, file=io.StringIO(), color_system=None)
    console.print(renderable)
    return console.export_text().splitlines()


def test_the_regress_table_reads_whole_at_80_columns() -> None:
    """Long names and changed values ('baseline → now') on every column wrap, none is cut."""
    from cto.report import regress_table

    base = _entry(physical={"floor_work": True, "replay": True})
    worse = _entry(
        status="not_converged", objective=31.23456789, iterations=400, wall_time=12.5,
        residuals={**base.residuals, "dynamics": 1e-3}, physical={"floor_work": False, "replay": False},
        modes={**base.modes, "left": "stick*3 slide+*14 stick*3"},
    )
    tol = Tolerances()
    reports = [
        RegressReport("problems/runner_long_stride.yaml", compare(base, worse, tol), 12.5),
        RegressReport("problems/brick.yaml", compare(base, base, tol), 0.3),
    ]
    lines = _render(regress_table(reports))
    text = "\n".join(lines)
    assert all(len(line) <= 80 for line in lines), text
    assert "…" not in text
    for word in ("runner_long_stride", "not_converged", "31.2346", "floor_work", "replay", "dynamics", "400"):
        assert word in text, text


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_the_solve_summary_reads_whole_at_80_columns(plans: Callable) -> None:
    from cto.report import problem_summary, result_summary, timeline_summary

    p = plans("brick", brick_data())
    for renderable in (problem_summary(p.problem, p.nlp), result_summary(p.result), timeline_summary(p.timeline)):
        lines = _render(renderable)
        assert all(len(line) <= 80 for line in lines) and "…" not in "\n".join(lines), "\n".join(lines)
