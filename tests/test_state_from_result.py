"""Boundary states taken from a result file (``initial``/``final`` ``result:``), and the result
guess's ``ramp``: the NLP's bounds and guess hold the file's numbers, read here independently
with read_record, and bad entries are one line at their key (exit 2)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from conftest import PROBLEMS, ROBOTS
from typer.testing import CliRunner

from cto.cli import app
from cto.errors import CtoError
from cto.io import read_record
from cto.problem import load
from cto.transcription import transcribe

NOMINAL = PROBLEMS / "guesses" / "runner_point.mcap"


def runner_data(**changes: Any) -> dict[str, Any]:
    data = yaml.safe_load((PROBLEMS / "runner_point.yaml").read_text())
    data["robot"]["urdf"] = str(ROBOTS / "runner_point.urdf")
    data.update(changes)
    return data


def test_bounds_hold_the_results_knots_shifted_and_freed(write_problem: Callable) -> None:
    nominal = read_record(NOMINAL).result
    path = write_problem(
        runner_data(
            initial={"result": {"file": str(NOMINAL), "knot": 0}},
            final={
                "result": {"file": str(NOMINAL), "knot": -1, "shift": {"base_z": 0.2}, "free": {"q": ["base_x"]}},
                "v": {"base_x": 3.5},  # the state's own entries override the result's
            },
            initial_guess={"kind": "result", "file": str(NOMINAL), "ramp": {"base_z": 0.2}, "ramp_knots": [10, 20]},
        )
    )
    nlp = transcribe(load(path))
    lower, upper, guess = (nlp.layout.unpack(w) for w in (nlp.lbx, nlp.ubx, nlp.x0))
    for block in ("q", "v"):
        assert np.array_equal(lower[block][:, 0], nominal_block(nominal, block)[:, 0])
        assert np.array_equal(upper[block][:, 0], lower[block][:, 0])
    z, x = nominal.joint("base_z"), nominal.joint("base_x")
    expected_q = nominal.q[:, -1].copy()
    expected_q[z] += 0.2
    free = np.arange(len(expected_q)) == x
    assert np.array_equal(lower["q"][~free, -1], expected_q[~free])
    assert lower["q"][x, -1] == -np.inf and upper["q"][x, -1] == np.inf
    expected_v = nominal.v[:, -1].copy()
    expected_v[nominal.velocity("base_x")] = 3.5
    assert np.array_equal(lower["v"][:, -1], expected_v)
    # the ramp: 0 up to knot 10, 0.2 m from knot 20 on, linear between (knot 15: 0.1 m)
    rise = guess["q"][z] - nominal.q[z]
    assert np.allclose(rise[:11], 0.0) and np.allclose(rise[20:], 0.2) and rise[15] == pytest.approx(0.1)


def nominal_block(result: Any, block: str) -> np.ndarray:
    return result.q if block == "q" else result.v


@pytest.mark.parametrize(
    ("state", "key", "message"),
    [
        ({"result": {"file": str(NOMINAL), "knot": 31}}, "initial.result.knot", "-31..30, got 31"),
        ({"result": {"file": str(PROBLEMS / "guesses" / "walker_step.mcap")}}, "initial.result.file", "another robot"),
        ({"result": {"file": str(NOMINAL), "free": {"q": ["base_xx"]}}}, "initial.result.free.q[0]", "base_x"),
        ({"result": {"file": str(NOMINAL), "shift": {"hip": 0.1}}}, "initial.result.shift.hip", "not a joint"),
        ({"result": {"file": "nowhere.mcap"}}, "initial.result.file", "not found"),
    ],
)
def test_a_bad_state_result_is_one_line_at_its_key(
    state: dict[str, Any], key: str, message: str, write_problem: Callable, tmp_path: Path
) -> None:
    r = CliRunner().invoke(app, ["check", str(write_problem(runner_data(initial=state)))])
    assert r.exit_code == 2, r.output
    line = " ".join(r.output.split())
    assert key in line and message in line, r.output
    assert "Traceback" not in r.output


@pytest.mark.parametrize(("guess", "problem"), [("runner_point", "runner_point"), ("runner_stride", "runner_stride")])
def test_the_shipped_gaits_were_written_by_the_shipped_problems(guess: str, problem: str) -> None:
    """guesses/<guess>.mcap is `cto solve problems/<problem>.yaml` of the file as shipped now."""
    record = read_record(PROBLEMS / "guesses" / f"{guess}.mcap")
    assert record.problem_file == f"{problem}.yaml"
    assert record.problem_text == (PROBLEMS / f"{problem}.yaml").read_text()
    assert record.result.status == "solved"


def test_a_resampled_result_guess_is_the_result_interpolated_in_time(write_problem: Callable) -> None:
    """The nominal (N' = 30 equal steps) as the guess of 45: knot k lies at the nominal's knot
    2k/3 and the interval ending there at the nominal's interval ending at 2k/3 (clamped to the
    first before it ends), each step a 45th of the duration; without resample it is refused."""
    nominal = read_record(NOMINAL).result
    data = runner_data(initial_guess={"kind": "result", "file": str(NOMINAL), "resample": True})
    data["horizon"]["steps"] = 45
    nlp = transcribe(load(write_problem(data)))
    guess = nlp.layout.unpack(nlp.x0)
    np.testing.assert_allclose(np.array(nlp.time_steps(nlp.x0)).ravel(), (nominal.t[-1] - nominal.t[0]) / 45)
    q, u = nominal.q, nominal.u
    np.testing.assert_allclose(guess["q"][:, 3], q[:, 2], atol=1e-12)
    np.testing.assert_allclose(guess["q"][:, 1], q[:, 0] + 2 / 3 * (q[:, 1] - q[:, 0]), atol=1e-12)
    np.testing.assert_allclose(guess["q"][:, 45], q[:, 30], atol=1e-12)
    np.testing.assert_allclose(guess["u"][:, 2], u[:, 1], atol=1e-12)  # the interval ending at knot 3 = nominal 2
    np.testing.assert_allclose(guess["u"][:, 0], u[:, 0], atol=1e-12)
    np.testing.assert_allclose(guess["u"][:, 1], u[:, 0] + (u[:, 1] - u[:, 0]) / 3, atol=1e-12)
    del data["initial_guess"]["resample"]
    with pytest.raises(CtoError, match="result has 30 steps, the problem 45"):
        transcribe(load(write_problem(data)))


def test_the_step_downs_guess_is_its_coarse_plan() -> None:
    """guesses/runner_step_down_coarse.mcap is runner_step_down.yaml as shipped now with the three
    changes its header names (60 steps, h ≤ 12 ms, the flat stride lowered over its flight as the
    guess): a plan that converges but fails the replay, kept as the 80-step problem's guess."""
    text = (PROBLEMS / "runner_step_down.yaml").read_text()
    guess = text[text.index("initial_guess:") :]
    coarse = (
        text.replace("steps: 80", "steps: 60")
        .replace("h_max: 0.008", "h_max: 0.012")
        .replace(
            guess,
            "initial_guess:\n  kind: result\n  file: guesses/runner_stride.mcap\n"
            "  ramp: {base_z: -0.2}\n  ramp_knots: [25, 39]\n",
        )
    )
    record = read_record(PROBLEMS / "guesses" / "runner_step_down_coarse.mcap")
    assert record.problem_text == coarse
    assert record.result.N == 60 and record.result.status == "solved_unphysical"
