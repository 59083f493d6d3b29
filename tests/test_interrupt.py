"""Ctrl-C: a real SIGINT to a running `cto solve` stops the whole run and keeps existing files."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import yaml
from conftest import PROBLEMS, ROBOTS

from cto.interrupt import EXIT_INTERRUPTED, interrupted_path
from cto.io import read_record

# three stages of about 1, 1.5 and 2.5 s after a 3 s build on a 2-core machine: interrupted
# after the first, the second and third would still have seconds to run
PROBLEM = PROBLEMS / "walker_step.yaml"


def _interrupt_after_first_stage(tmp_path: Path, *options: str) -> tuple[int, str, float]:
    """Run `cto solve`, send SIGINT 0.3 s after stage 1 has printed (Ipopt is then inside
    stage 2); exit status, stderr after the signal, seconds from the signal to the exit."""
    command = [sys.executable, "-m", "cto.cli", "solve", str(PROBLEM), "-o", "out.mcap", *options]
    proc = subprocess.Popen(command, cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    assert proc.stderr is not None
    for line in proc.stderr:
        if "stage 1/3" in line:
            break
    else:
        raise AssertionError(f"no progress line; exit {proc.wait()}")
    time.sleep(0.3)
    sent = time.perf_counter()
    proc.send_signal(signal.SIGINT)
    _, rest = proc.communicate(timeout=120)
    return proc.returncode, rest, time.perf_counter() - sent


def test_ctrl_c_stops_every_stage_exits_130_and_leaves_the_output_alone(tmp_path: Path) -> None:
    old = tmp_path / "out.mcap"
    old.write_bytes(b"an earlier result")
    code, stderr, seconds = _interrupt_after_first_stage(tmp_path)
    assert code == EXIT_INTERRUPTED, stderr
    assert "stage 2/3" not in stderr and "stage 3/3" not in stderr
    assert "interrupted" in stderr.splitlines()[-1]
    assert seconds < 2.0, seconds  # stage 2 alone takes ~1.5 s, stage 3 ~2.5 s
    assert old.read_bytes() == b"an earlier result"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.mcap"]  # no temporary or kept file


def test_ctrl_c_during_a_long_build_exits_within_seconds(tmp_path: Path) -> None:
    data = yaml.safe_load((PROBLEMS / "walker.yaml").read_text())
    data["robot"]["urdf"] = str(ROBOTS / "walker.urdf")
    data["horizon"]["steps"] = 300  # ~20 s to build here, single CasADi calls of up to 9 s
    problem = tmp_path / "long.yaml"
    problem.write_text(yaml.safe_dump(data))
    command = [sys.executable, "-m", "cto.cli", "solve", str(problem), "-o", "out.mcap"]
    proc = subprocess.Popen(command, cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    time.sleep(4.0)  # past the imports (~1 s), inside the build
    sent = time.perf_counter()
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=120)
    assert proc.returncode == EXIT_INTERRUPTED, stderr
    assert time.perf_counter() - sent < 3.0
    assert not (tmp_path / "out.mcap").exists()


def test_keep_best_writes_the_last_iterate_beside_the_output(tmp_path: Path) -> None:
    old = tmp_path / "out.mcap"
    old.write_bytes(b"an earlier result")
    code, stderr, _ = _interrupt_after_first_stage(tmp_path, "--keep-best")
    assert code == EXIT_INTERRUPTED, stderr
    assert old.read_bytes() == b"an earlier result"
    kept = interrupted_path(old)
    assert kept.name == "out.interrupted.mcap" and str(kept.name) in stderr
    result = read_record(kept).result
    assert result.status == "interrupted"
    assert result.stages[0].success and not result.stages[-1].success
    assert result.stages[-1].iterations == 0  # the last stage was stopped before it began
