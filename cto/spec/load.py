"""Reading problem files (YAML or TOML, one schema) into a :class:`ProblemSpec`."""

from __future__ import annotations

import hashlib
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from cto.errors import SpecError
from cto.spec.model import ProblemSpec
from cto.spec.parse import Where, parse_dataclass
from cto.spec.toml_keys import find_duplicate
from cto.spec.yaml12 import DuplicateKey, load_yaml

SUFFIXES = {".yaml": "yaml", ".yml": "yaml", ".toml": "toml"}


@dataclass(frozen=True)
class ProblemFile:
    """A parsed problem file with its text (kept for reproducibility and MCAP metadata)."""

    path: Path
    text: str
    spec: ProblemSpec

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()

    def where(self) -> Where:
        return Where(self.path.name, "", self.path.parent)


def read_data(path: Path) -> tuple[str, Any]:
    """The text and the plain data of a YAML (1.2) or TOML file; a key given twice is an error
    naming its key path (in TOML too, where :mod:`cto.spec.toml_keys` recovers it)."""
    name = path.name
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


def _duplicate(where: Where, first: int) -> SpecError:
    return where.error(f"duplicate key (first given at line {first})")


def load_problem(path: str | Path, data: Any | None = None) -> ProblemFile:
    """Read and validate a problem file's schema (types, keys, values; not yet robot names).

    ``data`` replaces the file's content when given (sweeps apply overrides this way).
    """
    path = Path(path)
    text, file_data = read_data(path)
    if data is None:
        data = file_data
    where = Where(path.name, "", path.parent.resolve())
    spec = parse_dataclass(ProblemSpec, data if data is not None else {}, where)
    return ProblemFile(path=path, text=text, spec=spec)
