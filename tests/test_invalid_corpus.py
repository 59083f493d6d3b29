"""The bad-input corpus: every file of tests/data/invalid/ is refused with its one expected line.

``expected.yaml`` maps each file to the exact stderr line; problem files are given to
``cto check``, sweep files (``sweep_*``) to ``cto batch``. URDFs in the folder are the bad robots
that some of the problem files name. A new bad file needs its line in ``expected.yaml`` (the
completeness test says so), and its first line says what is wrong with it.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from cto.cli import app

CORPUS = Path(__file__).resolve().parent / "data" / "invalid"
EXPECTED: dict[str, str] = yaml.safe_load((CORPUS / "expected.yaml").read_text(encoding="utf-8"))
INPUTS = sorted(p.name for p in CORPUS.iterdir() if p.suffix != ".urdf" and p.name != "expected.yaml")


def test_every_input_has_its_expected_line() -> None:
    assert sorted(EXPECTED) == INPUTS
    assert len(INPUTS) >= 40


@pytest.mark.parametrize("name", INPUTS)
def test_bad_input_is_refused_in_one_line(name: str, tmp_path: Path) -> None:
    path = CORPUS / name
    args = ["batch", str(path), "-o", str(tmp_path / "out")] if name.startswith("sweep_") else ["check", str(path)]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2, result.output
    assert result.stderr.splitlines() == [EXPECTED[name]]
    assert name in EXPECTED[name] and "Traceback" not in result.output
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("name", ["urdf_dangling_joint.yaml", "urdf_not_a_robot.yaml"])
def test_urdf_parser_noise_stays_off_the_terminal(name: str) -> None:
    """urdfdom prints its reasons on descriptor 2 itself, which CliRunner cannot see."""
    command = [sys.executable, "-m", "cto.cli", "check", str(CORPUS / name)]
    run = subprocess.run(command, check=False, capture_output=True, text=True)
    assert run.returncode == 2
    assert run.stderr.splitlines() == [EXPECTED[name]]
