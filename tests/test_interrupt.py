"""Ctrl-C: a real SIGINT to a running `cto solve` stops the whole run and keeps existing files."""

from __future__ import annotations

import pytest
import signal
import subprocess
import sys
import time
from pathlib import Path

import yaml
from conftest import PROBLEMS, ROBOTS, ROOT

from cto.interrupt import EXIT_INTERRUPTED, interrupted_path
from cto.io import read_record

# three stages of about 1, 1.5 and 2.5 s after a 3 s build on a 2-core machine: interrupted
# after the first, the second and third would still have seconds to run
PROBLEM = PROBLEMS / "walker_step.yaml"


def _start(command: list[str], cwd: Path) -> subprocess.Popen[str]:
    return subprocess.Popen(command, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def _wait_for(proc: subprocess.Popen[str], text: str) -> None:
    """Read the child's stderr until a line holds ``text`` (an event, not a delay: the child may be
    slow on a busy machine); fail if it ends first."""
    assert proc.stderr is not None
    for line in proc.stderr:
        if text in line:
            return
    raise AssertionError(f"no line with {text!r}; exit {proc.wait()}")


def _interrupt_after_first_stage(tmp_path: Path, *options: str) -> tuple[int, str]:
    """Run `cto solve`, send SIGINT as soon as stage 1 has printed (Ipopt is then setting up or
    inside stage 2); exit status and stderr after the signal."""
    command = [sys.executable, "-m", "cto.cli", "solve", str(PROBLEM), "-o", "out.mcap", *options]
    proc = _start(command, tmp_path)
    _wait_for(proc, "stage 1/3  parameter")  # the line of stage 1 finished, not its progress lines
    proc.send_signal(signal.SIGINT)
    _, rest = proc.communicate(timeout=600)
    return proc.returncode, rest


@pytest.mark.slow  # a build and a stage of the walker in a child, ~6 s; the Ctrl-C during a build below stays fast
def test_ctrl_c_stops_every_stage_exits_130_and_leaves_the_output_alone(tmp_path: Path) -> None:
    old = tmp_path / "out.mcap"
    old.write_bytes(b"an earlier result")
    code, stderr = _interrupt_after_first_stage(tmp_path)
    assert code == EXIT_INTERRUPTED, stderr
    assert "stage 2/3  parameter" not in stderr and "stage 3/3" not in stderr  # no later stage ran to its end
    assert "interrupted" in stderr.splitlines()[-1]
    assert old.read_bytes() == b"an earlier result"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.mcap"]  # no temporary or kept file


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_ctrl_c_during_a_long_build_exits_within_seconds(tmp_path: Path) -> None:
    data = yaml.safe_load((PROBLEMS / "walker.yaml").read_text())
    data["robot"]["urdf"] = str(ROBOTS / "walker.urdf")
    data["horizon"]["steps"] = 300  # ~20 s to build here, single CasADi calls of up to 9 s
    problem = tmp_path / "long.yaml"
    problem.write_text(yaml.safe_dump(data))
    command = [sys.executable, "-m", "cto.cli", "solve", str(problem), "-o", "out.mcap"]
    proc = _start(command, tmp_path)
    _wait_for(proc, "building the NLP")  # past the imports, Ctrl-C handled by cto, inside the build
    sent = time.perf_counter()
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=600)
    assert proc.returncode == EXIT_INTERRUPTED, stderr
    # the watchdog ends a CasADi call within GRACE (1 s); an uninterrupted build takes ~20 s on a
    # quiet machine, so 10 s tells the two apart even beside a CPU hog
    assert time.perf_counter() - sent < 10.0
    assert not (tmp_path / "out.mcap").exists()


@pytest.mark.slow
def test_keep_best_writes_the_last_iterate_beside_the_output(tmp_path: Path) -> None:
    old = tmp_path / "out.mcap"
    old.write_bytes(b"an earlier result")
    code, stderr = _interrupt_after_first_stage(tmp_path, "--keep-best")
    assert code == EXIT_INTERRUPTED, stderr
    assert old.read_bytes() == b"an earlier result"
    kept = interrupted_path(old)
    assert kept.name == "out.interrupted.mcap" and str(kept.name) in stderr
    result = read_record(kept).result
    assert result.status == "interrupted"
    assert result.stages[0].success and not result.stages[-1].success
    assert result.stages[-1].iterations == 0  # the last stage was stopped before it began


def _children(pid: int) -> list[int]:
    """The processes whose parent is ``pid`` (Linux /proc)."""
    out = []
    for status in Path("/proc").glob("[0-9]*/status"):
        try:
            fields = dict(line.split(":\t", 1) for line in status.read_text().splitlines() if ":\t" in line)
        except OSError:  # the process ended while we looked
            continue
        if int(fields.get("PPid", "0")) == pid:
            out.append(int(status.parent.name))
    return out


@pytest.mark.slow
def test_ctrl_c_to_a_multistart_solve_stops_its_worker_processes(tmp_path: Path) -> None:
    """SIGINT to `cto solve` alone (as a supervisor sends it, not the terminal's process group)
    while its starts run in worker processes: exit 130 and no worker left solving."""
    data = yaml.safe_load((ROOT / "bench" / "suite" / "hopper_hop.yaml").read_text())
    data["robot"]["urdf"] = str(ROOT / "robots" / "hopper.urdf")
    data["solver"] = {"multistart": 3}  # two workers on two cores: starts 2 and 3 run after start 1
    problem = tmp_path / "hopper.yaml"
    problem.write_text(yaml.safe_dump(data))
    proc = _start([sys.executable, "-m", "cto.cli", "solve", str(problem), "-o", "out.mcap"], tmp_path)
    _wait_for(proc, "start 1 of 3")
    workers = [p for p in _children(proc.pid) if "spawn_main" in Path(f"/proc/{p}/cmdline").read_text(errors="replace")]
    assert workers  # the pool's processes, still solving
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=120)  # a worker left running holds stderr open: this times out
    assert proc.returncode == EXIT_INTERRUPTED, stderr
    deadline = time.monotonic() + 30.0  # a killed process leaves /proc once reaped (by init here)
    while any(Path(f"/proc/{p}").exists() and "spawn_main" in Path(f"/proc/{p}/cmdline").read_text(errors="replace") for p in workers):
        assert time.monotonic() < deadline, "a worker process outlived the interrupted solve"
        time.sleep(0.1)
    assert not (tmp_path / "out.mcap").exists()
