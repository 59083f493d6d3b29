"""The bad-input corpus: every file of tests/data/invalid/ is refused with its one expected line.

``expected.yaml`` maps each file to the exact stderr line; problem files are given to
``cto check``, sweep files (``sweep_*``) to ``cto batch``. A line's ``known: <cost kind>`` is
the list of names in the registry of that name (``Registry.what``), built here from the
registries, so adding a kind edits no line. URDFs in the folder are the bad robots
that some of the problem files name. A new bad file needs its line in ``expected.yaml`` (the
completeness test says so), and its first line says what is wrong with it.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from cto.cli import app
from cto.complementarity import FORMS
from cto.constraints.base import CONSTRAINTS
from cto.contacts.base import GEOMETRIES
from cto.contacts.conditions import CONDITIONS
from cto.costs.base import COSTS
from cto.friction import FRICTION_MODELS
from cto.guess import GUESSES
from cto.integrators import INTEGRATORS
from cto.passive.base import PASSIVE
from cto.registry import Registry
from cto.timesteps import TIME_STEPS

# the registries whose names a problem file's keys pick, by what their messages call them
REGISTRIES: dict[str, Registry] = {
    r.what: r
    for r in (FORMS, CONSTRAINTS, GEOMETRIES, CONDITIONS, COSTS, FRICTION_MODELS, GUESSES, INTEGRATORS, PASSIVE, TIME_STEPS)
}
KNOWN = re.compile(r"known: <([^>]+)>")
CORPUS = Path(__file__).resolve().parent / "data" / "invalid"
AS_WRITTEN: dict[str, str] = yaml.safe_load((CORPUS / "expected.yaml").read_text(encoding="utf-8"))


def known_filled(line: str) -> str:
    """``line`` with each ``known: <what>`` replaced by that registry's names, comma separated."""
    return KNOWN.sub(lambda m: "known: " + ", ".join(REGISTRIES[m.group(1)].names()), line)


EXPECTED = {name: known_filled(line) for name, line in AS_WRITTEN.items()}
INPUTS = sorted(p.name for p in CORPUS.iterdir() if p.suffix != ".urdf" and p.name != "expected.yaml")


def test_every_input_has_its_expected_line() -> None:
    assert sorted(EXPECTED) == INPUTS
    assert len(INPUTS) >= 40


def test_known_kinds_are_written_by_their_registry() -> None:
    """Every registry's list is written ``known: <what>``, none by hand: an unknown name of each
    registry has its corpus entry, and no line spells out a registry's names itself."""
    written = {m for line in AS_WRITTEN.values() for m in KNOWN.findall(line)}
    assert written == set(REGISTRIES)
    for r in REGISTRIES.values():
        assert not any(f"known: {', '.join(r.names())})" in line for line in AS_WRITTEN.values()), r.what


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
