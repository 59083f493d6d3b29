"""The robustness suite (bench/suite, issue 21): every file is valid, and the fast subset's
problems that plan from the defaults today keep doing so.

Each suite file is written as a new user would: no schedule, no guess, no solver section. The
fast subset (``bench/suite.py``'s FAST) solves in seconds each; its problems are passive
simulations with known answers, so the test checks those answers as well as the status.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path
from typing import Any

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
SUITE = sorted((ROOT / "bench" / "suite").glob("*.yaml"))
_spec = importlib.util.spec_from_file_location("bench_suite", ROOT / "bench" / "suite.py")
assert _spec is not None and _spec.loader is not None
bench_suite = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench_suite)


def test_suite_has_its_problems() -> None:
    assert len(SUITE) >= 12
    for f in SUITE:
        first = f.read_text().splitlines()[0]
        assert first.startswith("# ") and len(first) > 40, f"{f.name}: the first line says what the answer looks like"
        data = bench_suite.read(f)
        assert not bench_suite._tuned(data), f"{f.name}: a suite file carries no schedule, initial_guess or solver"


@pytest.mark.parametrize("path", SUITE, ids=[f.stem for f in SUITE])
def test_suite_file_checks(path: Path) -> None:
    # in-process, as `cto check FILE` runs it (a child per file cost ~1.5 s of imports each)
    from typer.testing import CliRunner

    from cto.cli import app

    done = CliRunner().invoke(app, ["check", str(path)])
    assert done.exit_code == 0, (done.output, done.exception)


def test_new_user_variant_drops_tuning_only() -> None:
    """The runner's "defaults" copy of a shipped file loses exactly the tuning keys, and its paths
    still name the same files."""
    shipped = ROOT / "problems" / "finger_push.yaml"
    original, copy = bench_suite.read(shipped), bench_suite.as_new_user(shipped)
    assert "initial_guess" not in copy and "solver" not in copy and "schedule" not in copy.get("complementarity", {})
    assert set(original) - set(copy) <= {"initial_guess", "solver", "complementarity"}
    objects = copy["robot"]["objects"]
    assert Path(objects[0]["urdf"]).is_absolute() and Path(objects[0]["urdf"]).is_file()
    assert copy["contacts"] == original["contacts"]


@pytest.fixture(scope="module")
def fast_plans() -> dict[str, Any]:
    from cto.pipeline import plan

    return {name: plan(bench_suite.problems()[name][0]).result for name in bench_suite.FAST}


@pytest.mark.slow  # four solves, ~8 s
@pytest.mark.parametrize("name", bench_suite.FAST)
def test_fast_subset_solves_physically(name: str, fast_plans: dict[str, Any]) -> None:
    r = fast_plans[name]
    assert r.status == "solved", (name, r.status, r.verdict.failing())


@pytest.mark.slow
def test_fast_subset_known_answers(fast_plans: dict[str, Any]) -> None:
    """The passive problems' answers, from their first lines (backward Euler's first-order error allowed)."""
    g = 9.81
    r = fast_plans["suite/free_fall"]
    z = r.q[r.joint("z")]
    touch = r.t[np.argmax(z < 0.05 + 1e-6)]
    assert abs(touch - np.sqrt(2 * 0.45 / g)) < 0.03  # one step of 0.025 s
    assert abs(z[-1] - 0.05) < 1e-6

    r = fast_plans["suite/incline_stick"]
    assert np.ptp(r.q[r.joint("x")]) < 1e-6 and np.ptp(r.q[r.joint("theta")]) < 1e-6

    r = fast_plans["suite/incline_slide"]
    theta = np.radians(35.0)
    dx, dz = (r.q[r.joint(j), -1] - r.q[r.joint(j), 0] for j in ("x", "z"))
    along = -(dx * np.cos(theta) + dz * np.sin(theta))  # down the slope
    expected = 0.5 * g * (np.sin(theta) - 0.5 * np.cos(theta)) * r.t[-1] ** 2
    assert abs(along - expected) / expected < 0.15  # backward Euler: about one step of lag in 20

    r = fast_plans["suite/tall_box_tip"]
    assert abs(r.q[r.joint("theta"), -1] - np.pi / 2) < 0.05 and abs(r.q[r.joint("z"), -1] - 0.05) < 0.005
