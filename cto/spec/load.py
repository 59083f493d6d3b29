"""Reading problem files (YAML or TOML, one schema) into a :class:`ProblemSpec`."""

from __future__ import annotations

import hashlib
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from cto.errors import SpecError
from cto.spec.model import ContactSpec, ProblemSpec
from cto.spec.parse import Where, parse_dataclass
from cto.spec.toml_keys import find_duplicate
from cto.spec.yaml12 import MAX_DEPTH, DuplicateKey, TooDeep, load_yaml

SUFFIXES = {".yaml": "yaml", ".yml": "yaml", ".toml": "toml"}


@dataclass(frozen=True)
class ProblemFile:
    """A parsed problem file with its text (kept for reproducibility and MCAP metadata)."""

    path: Path
    text: str
    spec: ProblemSpec
    # contacts the planner added to the text's (environment.bodies.contacts: auto,
    # cto.link_contacts); spec.contacts holds them after the text's own
    added_contacts: tuple[ContactSpec, ...] = ()

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()

    def where(self) -> Where:
        return Where(self.path.name, "", self.path.parent)


def read_data(path: Path, what: str = "problem file") -> tuple[str, Any]:
    """The text and the plain data of a YAML (1.2) or TOML file; a key given twice is an error
    naming its key path (in TOML too, where :mod:`cto.spec.toml_keys` recovers it), and so is
    nesting deeper than :data:`~cto.spec.yaml12.MAX_DEPTH` levels. ``what``: the file's role,
    for the message when ``path`` is a folder."""
    name = path.name
    if path.is_dir():
        raise SpecError(str(path), "", f"is a directory, not a {what}")
    syntax = SUFFIXES.get(path.suffix.lower())
    if syntax is None:
        raise SpecError(name, "", f"unknown file type {path.suffix!r} (expected .yaml, .yml or .toml)")
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise SpecError(name, "", f"cannot read file ({e.strerror})") from None
    except UnicodeDecodeError as e:
        raise SpecError(name, "", f"not a UTF-8 text file (byte {e.start})") from None
    try:
        data = load_yaml(text) if syntax == "yaml" else tomllib.loads(text)
        if syntax == "toml" and _depth(data) > MAX_DEPTH:
            raise TooDeep(_toml_deep_line(text))
    except RecursionError:
        raise SpecError(name, "", str(TooDeep(_toml_deep_line(text) if syntax == "toml" else None))) from None
    except TooDeep as e:
        raise SpecError(name, "", str(e)) from None
    except DuplicateKey as e:
        raise _duplicate(Where(name, e.key_path), e.line) from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = f" at line {mark.line + 1}" if mark is not None else ""
        raise SpecError(name, "", f"invalid YAML{line}: {getattr(e, 'problem', e)}") from None
    except tomllib.TOMLDecodeError as e:
        duplicate = find_duplicate(text, str(e))
        if duplicate is None:
            raise SpecError(name, "", f"invalid TOML: {e}") from None
        where = Where(name)
        for part in duplicate.path:
            where = where.index(part) if isinstance(part, int) else where.key(part)
        raise _duplicate(where, duplicate.line) from None
    return text, data


def _depth(data: Any) -> int:
    """Levels of lists and mappings in ``data`` (0 for a scalar), counted without recursion."""
    deepest, todo = 0, [(data, 0)]
    while todo:
        item, level = todo.pop()
        if isinstance(item, (list, dict)):
            deepest = max(deepest, level + 1)
            todo.extend((child, level + 1) for child in (item.values() if isinstance(item, dict) else item))
    return deepest


def _toml_deep_line(text: str) -> int | None:
    """The line where TOML's ``[`` and ``{`` first nest deeper than MAX_DEPTH (a table header
    counts as one level); strings and comments skipped roughly, which is enough to point there."""
    depth, quote = 0, ""
    for number, line in enumerate(text.splitlines(), 1):
        escaped = False
        for char in line:
            if quote:
                escaped, ends = char == "\\" and not escaped and quote == '"', char == quote and not escaped
                quote = "" if ends else quote
            elif char in "\"'":
                quote = char
            elif char == "#":
                break
            elif char in "[{":
                depth += 1
                if depth > MAX_DEPTH:
                    return number
            elif char in "]}":
                depth -= 1
    return None


def _duplicate(where: Where, first: int) -> SpecError:
    return where.error(f"duplicate key (first given at line {first})")


def load_problem(path: str | Path, data: Any | None = None) -> ProblemFile:
    """Read and validate a problem file's schema (types, keys, values; not yet robot names).

    ``data`` replaces the file's content when given (sweeps apply overrides this way).
    """
    path = Path(path)
    text, file_data = read_data(path)
    return parse_problem(file_data if data is None else data, path, text)


def parse_problem(data: Any, path: Path, text: str) -> ProblemFile:
    """Validate the plain data of a problem whose file is (or would be) ``path``: its name is
    the errors' first word and its folder where the data's relative paths start; ``text`` is
    kept as the problem's text."""
    where = Where(path.name, "", path.parent.resolve())
    spec = parse_dataclass(ProblemSpec, data if data is not None else {}, where)
    return ProblemFile(path=path, text=text, spec=spec)
