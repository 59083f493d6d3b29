"""Bad problem files give one-line errors naming the file and key path, exit code 2, no traceback."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from conftest import PROBLEMS, ROBOTS, brick_data, shipped_problems
from typer.testing import CliRunner

from cto.cli import app
from cto.registry import not_one_of_message
from cto.spec.load import load_problem

runner = CliRunner()


def edit(change: Callable[[dict[str, Any]], None]) -> dict[str, Any]:
    data = brick_data()
    change(data)
    return data


def check(path: Path) -> tuple[int, str]:
    r = runner.invoke(app, ["check", str(path)])
    return r.exit_code, r.output


def set_key(path: str, value: Any) -> Callable[[dict[str, Any]], None]:
    """A change that sets a dotted key path (list indices as numbers) to ``value``."""

    def change(data: dict[str, Any]) -> None:
        keys = [int(k) if k.isdigit() else k for k in path.split(".")]
        node = data
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = value

    return change


def delete_key(path: str) -> Callable[[dict[str, Any]], None]:
    def change(data: dict[str, Any]) -> None:
        keys = [int(k) if k.isdigit() else k for k in path.split(".")]
        node = data
        for k in keys[:-1]:
            node = node[k]
        del node[keys[-1]]

    return change


CASES = {
    "unknown top-level key": (set_key("horizn", {}), "problem.yaml: horizn: unknown key (did you mean 'horizon'?"),
    "unknown nested key": (set_key("contacts.0.frictoin", 0.5), "contacts[0].frictoin: unknown key (did you mean 'friction'?"),
    "wrong type": (set_key("horizon.steps", "twenty"), "horizon.steps: expected an integer, got 'twenty'"),
    "wrong type in list": (set_key("contacts.1.point", [0.1, 0.0]), "contacts[1].point: expected a list of 3 items, got 2"),
    "missing key": (delete_key("horizon"), "horizon: missing key"),
    "missing nested key": (delete_key("contacts.2.surface"), "contacts[2].surface: missing key"),
    "unknown joint": (set_key("robot.actuators.0.joint", "xx"), "robot.actuators[0].joint: 'xx' is not a joint of brick (did you mean 'x'? joints: x, z, theta)"),
    "unknown link": (set_key("contacts.0.link", "brik"), "contacts[0].link: 'brik' is not a link of brick"),
    "unknown joint in a state": (
        set_key("initial.q.thetaa", 0.0),
        "initial.q.thetaa: 'thetaa' is not a joint (did you mean 'theta'? known: x, z, theta)",
    ),
    "unknown surface": (set_key("contacts.3.surface", "floor"), "contacts[3].surface: unknown surface 'floor' (known: ground)"),
    "negative friction": (set_key("contacts.0.friction", -0.5), "contacts[0].friction: must be ≥ 0, got -0.5"),
    "empty schedule": (set_key("complementarity.schedule", []), "complementarity.schedule: must not be empty"),
    "schedule not ending at zero": (set_key("complementarity.schedule", [1e-2, 1e-4]), "complementarity.schedule: must end at ε = 0"),
    "increasing schedule": (set_key("complementarity.schedule", [1e-4, 1e-2, 0.0]), "complementarity.schedule: ε must not increase"),
    "negative ε": (set_key("complementarity.schedule", [-1e-2, 0.0]), "complementarity.schedule: ε must be ≥ 0"),
    "unknown form": (set_key("complementarity.form", "relaxd"), "complementarity.form: unknown complementarity form 'relaxd' (did you mean 'relaxed'?"),
    "unknown cost kind": (set_key("costs.0.kind", "efort"), "costs[0].kind: unknown cost kind 'efort' (did you mean 'effort'?"),
    "unknown surface kind": (set_key("environment.surfaces.0.kind", "plain"), "environment.surfaces[0].kind: unknown surface kind 'plain' (did you mean 'plane'?"),
    "non-positive step": (set_key("horizon.time_step.h", 0.0), "horizon.time_step.h: must be > 0, got 0"),
    "impossible time-step bounds": (
        set_key("horizon.time_step", {"kind": "free_common", "h_min": 0.05, "h_max": 0.01, "guess": 0.03}),
        "horizon.time_step: impossible bounds: h_min 0.05 > h_max 0.01",
    ),
    "impossible joint-limit override": (
        set_key("joint_limits", {"override": {"x": [1.0, -1.0]}}),
        "joint_limits.override.x: impossible bounds for 'x': lower 1 ≥ upper -1",
    ),
    "initial state outside the limits": (
        set_key("joint_limits", {"override": {"x": [0.1, 1.0]}}),
        "initial.q.x: impossible bounds: 0 lies outside the joint limits [0.1, 1]",
    ),
    "non-positive effort": (set_key("robot.actuators.0.effort", 0.0), "robot.actuators[0].effort: must be > 0, got 0"),
    "duplicate contact": (set_key("contacts.1.name", "bottom_left"), "contacts[1]: duplicate contact name 'bottom_left'"),
    "missing URDF": (set_key("robot.urdf", "nowhere.urdf"), "robot.urdf: file 'nowhere.urdf' not found (paths are relative to the folder of problem.yaml)"),
}


@pytest.mark.parametrize("change, message", CASES.values(), ids=CASES.keys())
def test_bad_input_is_one_line_with_file_and_key(change: Callable, message: str, write_problem: Callable) -> None:
    code, output = check(write_problem(edit(change)))
    assert code == 2
    assert message in output
    assert "Traceback" not in output
    assert len(output.strip().splitlines()) == 1


def test_invalid_yaml_syntax(tmp_path: Path) -> None:
    path = tmp_path / "broken.yaml"
    path.write_text("name: brick\nrobot: [unclosed\n")
    code, output = check(path)
    assert code == 2 and "broken.yaml: invalid YAML at line" in output


def test_unknown_suffix(tmp_path: Path) -> None:
    path = tmp_path / "problem.json"
    path.write_text("{}")
    code, output = check(path)
    assert code == 2 and "unknown file type '.json'" in output


def test_missing_problem_file(tmp_path: Path) -> None:
    code, output = check(tmp_path / "none.yaml")
    assert code == 2 and "none.yaml: cannot read file" in output


def test_debug_shows_the_traceback(write_problem: Callable) -> None:
    path = write_problem(edit(set_key("horizon.steps", "twenty")))
    r = runner.invoke(app, ["check", str(path), "--debug"])
    assert r.exit_code == 2 and "Traceback" in r.output


# one problem of each family in the fast loop (every shipped file still loads there, in
# test_examples), all with `pytest -m slow`
@pytest.mark.parametrize("name", shipped_problems())
def test_every_shipped_problem_checks(name: str) -> None:
    code, output = check(PROBLEMS / name)
    assert code == 0, output


def test_urdf_path_is_relative_to_the_problem_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The same relative URDF path works from any working directory."""
    (tmp_path / "robots").mkdir()  # where ../robots/brick.urdf points from the working directory
    (tmp_path / "robots" / "brick.urdf").write_text("<robot name='decoy'/>")
    (tmp_path / "work").mkdir()
    for cwd in (tmp_path / "work", PROBLEMS.parent):
        monkeypatch.chdir(cwd)
        r = runner.invoke(app, ["check", os.path.relpath(PROBLEMS / "brick.yaml", cwd)])
        assert r.exit_code == 0, r.output


def brick_text() -> str:
    """problems/brick.yaml's text with the URDF path made absolute."""
    return (PROBLEMS / "brick.yaml").read_text().replace("../robots/brick.urdf", str(ROBOTS / "brick.urdf"))


@pytest.mark.parametrize("h", ["5e-2", "5.0e-2", "0.5E-1", "+5e-2"])
def test_numbers_are_read_as_yaml_1_2_reads_them(h: str, tmp_path: Path) -> None:
    text = brick_text().replace("h: 0.05}", f"h: {h}}}")
    assert f"h: {h}}}" in text
    path = tmp_path / "p.yaml"
    path.write_text(text)
    assert check(path)[0] == 0
    assert load_problem(path).spec.horizon.time_step.params["h"] == 0.05


def test_yaml_1_1_booleans_are_strings(tmp_path: Path) -> None:
    path = tmp_path / "p.yaml"
    path.write_text(brick_text().replace('source: "off"', "source: off"))  # YAML 1.1: false
    assert check(path)[0] == 0


def test_a_duplicate_key_is_an_error_with_its_key_path(tmp_path: Path) -> None:
    path = tmp_path / "p.yaml"
    text = brick_text().replace("friction: 0.5}", "friction: 0.5, friction: 0.9}", 2)
    path.write_text(text)
    code, output = check(path)
    line = 1 + text.splitlines().index(next(s for s in text.splitlines() if "friction: 0.9" in s))
    assert code == 2
    assert output == f"error: p.yaml: contacts[0].friction: duplicate key (first given at line {line})\n"


def test_a_duplicate_key_in_toml_is_an_error(tmp_path: Path) -> None:
    path = tmp_path / "p.toml"
    path.write_text('name = "a"\nname = "b"\n')
    code, output = check(path)
    assert (code, output) == (2, "error: p.toml: name: duplicate key (first given at line 1)\n")


def test_not_one_of_message_suggests_the_closest_name() -> None:
    links = ["world", "torso", "foot_left", "foot_right"]
    assert not_one_of_message("fot_left", "link", links, "walker") == (
        "'fot_left' is not a link of walker (did you mean 'foot_left'? links: world, torso, foot_left, foot_right)"
    )
    assert not_one_of_message("zzz", "link", links) == "'zzz' is not a link (known: world, torso, foot_left, foot_right)"
