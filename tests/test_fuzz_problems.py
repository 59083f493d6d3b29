"""Property-based fuzzing of the loader: mutants of every shipped problem never crash `cto check`.

Each example takes one problem of problems/, changes one to three things (deletes or renames a key,
replaces a value by a string, a negative, a huge number, NaN, null, a list or a mapping,
duplicates a list entry, or deletes/duplicates/truncates a line of the text) and runs
`cto check` in-process (3 mutants of each in the fast loop, 60 with `pytest -m slow`). Whatever the mutant, the exit code is 0, 1 or 2, no exception escapes
the CLI and no traceback is printed; a refusal is one line. `check` builds the NLP of every
mutant that compiles: that is where a result guess of another shape crashed (now in the corpus).
"""

from __future__ import annotations

import copy
import functools
import math
import tempfile
from pathlib import Path
from typing import Any

import pytest
import yaml
from conftest import shipped_problems
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from cto.cli import app
from cto.spec.load import read_data

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = sorted(p for p in (ROOT / "problems").iterdir() if p.suffix in (".yaml", ".toml"))
NUMBERS = [-1, -1e-3, 0, 1, 1e-300, 1e300, 10**30, math.nan, math.inf]
REPLACEMENTS = ["x", "", *NUMBERS, None, True, [], {}, [1, 2], {"kind": "x"}]
KeyPath = tuple  # a key path into the data: keys and list indices


def _absolute(data: dict[str, Any], folder: Path) -> dict[str, Any]:
    """The file paths of a problem made absolute, so a mutant loads from anywhere."""
    data = copy.deepcopy(data)
    if isinstance(data["robot"]["urdf"], str):  # a package's file ({package, path}) is found from anywhere
        data["robot"]["urdf"] = str((folder / data["robot"]["urdf"]).resolve())
    guess = data.get("initial_guess") or {}
    if "file" in guess:
        guess["file"] = str((folder / guess["file"]).resolve())
    return data


NAMES = [p.name for p in SHIPPED]


@functools.cache
def base_data(name: str) -> dict[str, Any]:
    """problems/<name> as data with absolute paths, read on first use (not while collecting)."""
    path = ROOT / "problems" / name
    return _absolute(read_data(path)[1], path.parent)


def _places(node: Any, here: KeyPath = ()) -> list[KeyPath]:
    """Every key path below ``node`` (not the root itself)."""
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else []
    out = []
    for key, child in items:
        out.append((*here, key))
        out += _places(child, (*here, key))
    return out


def _mutate(data: dict[str, Any], place: KeyPath, how: str, value: Any) -> dict[str, Any]:
    data = copy.deepcopy(data)
    *parent_path, last = place
    parent = data
    for key in parent_path:
        parent = parent[key]
    if how == "delete":
        del parent[last]
    elif how == "rename" and isinstance(parent, dict):
        parent[f"{last}_"] = parent.pop(last)
    elif how == "duplicate" and isinstance(parent, list):
        parent.insert(last, copy.deepcopy(parent[last]))
    else:
        parent[last] = value
    return data


def _text_mutant(text: str, how: str, line: int) -> str:
    lines = text.splitlines(keepends=True)
    i = line % max(len(lines), 1)
    if how == "delete line":
        return "".join(lines[:i] + lines[i + 1 :])
    if how == "duplicate line":
        return "".join(lines[: i + 1] + lines[i:])
    return text[: len(text) * i // max(len(lines), 1)]  # truncated


@st.composite
def mutants(draw: st.DrawFn, name: str) -> str:
    """The YAML text of one mutant of problem ``name``."""
    base = base_data(name)
    if draw(st.integers(0, 4)) == 0:
        how = draw(st.sampled_from(["delete line", "duplicate line", "truncate"]))
        return _text_mutant(yaml.safe_dump(base, sort_keys=False), how, draw(st.integers(0, 500)))
    for _ in range(draw(st.integers(1, 3))):
        places = _places(base)
        if not places:
            break
        place = draw(st.sampled_from(places))
        how = draw(st.sampled_from(["delete", "rename", "duplicate", "replace"]))
        base = _mutate(base, place, how, draw(st.sampled_from(REPLACEMENTS)))
    return yaml.safe_dump(base, sort_keys=False)


@pytest.mark.parametrize("name", shipped_problems())  # the fast families here, every file in CI's slow run
@settings(max_examples=3, deadline=None, derandomize=True, database=None)  # the same 3 every time
@given(data=st.data())
def test_a_mutant_never_crashes_check(name: str, data: st.DataObject) -> None:
    _check_never_crashes(data.draw(mutants(name)))


@pytest.mark.slow
@pytest.mark.parametrize("name", NAMES)
@settings(max_examples=60, deadline=None, derandomize=True, database=None)  # the same 60 in CI every time
@given(data=st.data())
def test_sixty_mutants_never_crash_check(name: str, data: st.DataObject) -> None:
    _check_never_crashes(data.draw(mutants(name)))


def _check_never_crashes(text: str) -> None:
    """`cto check` of the mutant ``text``: exit 0, 1 or 2, no escaped exception, no traceback,
    a refusal in one line."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "mutant.yaml"
        path.write_text(text, encoding="utf-8")
        result = CliRunner().invoke(app, ["check", str(path)])
    assert result.exit_code in (0, 1, 2), text
    assert result.exception is None or isinstance(result.exception, SystemExit), (text, repr(result.exception))
    assert "Traceback" not in result.output
    if result.exit_code == 2:
        assert len(result.stderr.splitlines()) == 1 and result.stderr.startswith("error: mutant.yaml"), result.stderr
