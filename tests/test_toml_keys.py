"""A TOML key given twice is named by its key path and the line that first gave it."""

from __future__ import annotations

import tomllib
from typing import Any

import pytest
from conftest import PROBLEMS

from cto.spec.toml_keys import TomlDuplicate, find_duplicate


def _duplicate(text: str) -> TomlDuplicate | None:
    with pytest.raises(tomllib.TOMLDecodeError) as e:
        tomllib.loads(text)
    return find_duplicate(text, str(e.value))


@pytest.mark.parametrize(
    ("text", "path", "line"),
    [
        ('a = 1\nb = 2\na = 3\n', ["a"], 1),
        ('a = 1\n"a" = 2\n', ["a"], 1),  # a quoted key is the same key
        ('"x=y" = 1\n"x=y" = 2\n', ["x=y"], 1),
        ('# a = 1\na = 1 # a = 2\n\n# hi\na = 2\n', ["a"], 2),
        ('z = 0\na = [\n 1,\n 2,\n]\nb = 1\na = [\n3,\n]\n', ["a"], 2),  # multi-line values
        ('d = """\nx = 1\n"""\nd = 2\n', ["d"], 1),
        ('[t]\nx = 1\n[u]\n[t]\n', ["t"], 1),
        ('t = 1\n[t]\n', ["t"], 1),
        ('a.b = 1\n[a]\nc = 2\n', ["a"], 1),
        ('[[c]]\nname = "l"\n[[c]]\nf = 0.5\nf = 0.6\n', ["c", 1, "f"], 4),
        ('[[c]]\nx = 1\n[[c]]\nx = 2\n[c.s]\ny = 1\n[c.s]\n', ["c", 1, "s"], 5),
        ('c = [1]\n[[c]]\nx=1\n', ["c"], 1),
        ('[h]\nts.kind = "fixed"\nts.kind = "free"\n', ["h", "ts", "kind"], 2),
        ('[h]\nts = {kind = "fixed"}\nts.h = 0.1\n', ["h", "ts"], 2),  # adding to an inline table
        ('[f.q]\nx=1\n[f]\nq.x = 2\n', ["f", "q", "x"], 2),
        ('[f.q]\nx=1\n[f]\nq = 2\n', ["f", "q"], 1),
        ('act = [\n  {joint = "x", effort = 1},\n  {joint = "x", joint = "y"},\n]\n', ["act", 1, "joint"], 3),
        ('a = {b = 1, c = {d = 1, d = 2}}\n', ["a", "c", "d"], 1),
        ('a = {b.c = 1, b.d = 2, b.c = 3}\n', ["a", "b", "c"], 1),
    ],
)
def test_the_key_given_twice_and_its_first_line(text: str, path: list, line: int) -> None:
    assert _duplicate(text) == TomlDuplicate(path, line)


def test_other_errors_name_no_key() -> None:
    assert _duplicate("a = \n") is None
    assert find_duplicate("a = 1\n", "Cannot overwrite a value") is None  # no position


def _holds(data: Any, path: list) -> bool:
    for part in path:
        try:
            data = data[part]
        except (KeyError, IndexError, TypeError):
            return False
    return True


@pytest.mark.parametrize("name", sorted(p.name for p in PROBLEMS.glob("*.toml")))
def test_every_line_of_a_shipped_toml_problem_given_twice(name: str) -> None:
    """Each key/value line repeated below itself: the key named is one that line gives (the
    file without the line lacks it) and the first line is that line. An independent check of
    the path: it is read from the data, not from the text."""
    lines = (PROBLEMS / name).read_text(encoding="utf-8").splitlines(keepends=True)
    tried = 0
    for i, line in enumerate(lines):
        if "=" not in line or line.lstrip().startswith(("#", "[")):
            continue
        try:
            tomllib.loads(line)
        except tomllib.TOMLDecodeError:
            continue  # a line of a multi-line value
        found = _duplicate("".join(lines[: i + 1] + [line] + lines[i + 1 :]))
        assert found is not None and found.line == i + 1, (i + 1, line, found)
        assert _holds(tomllib.loads("".join(lines)), found.path)
        assert not _holds(tomllib.loads("".join(lines[:i] + lines[i + 1 :])), found.path), (line, found)
        tried += 1
    assert tried >= 20
