"""Which key a TOML file gives twice, from the error ``tomllib`` raises.

``tomllib`` refuses a key given twice ("Cannot overwrite a value", "Cannot declare ('t',)
twice", "Duplicate inline table key 'k'", …) with a line and column but no key path. The
path is recovered with ``tomllib`` itself, so quoting, dotted keys and arrays of tables are
read as TOML reads them:

- the statement that failed starts at the last line above which the file still parses;
- its table is where a probe key lands when appended to that part of the file (the last
  ``[[array]]`` entry included); its key is the text before ``=`` (or inside the header's
  brackets), parsed as a key; a key repeated inside one inline table is found by scanning
  the statement's braces and brackets;
- the duplicate is the longest start of that path the file already held, and it was first
  given at the first line by which the file held it.
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass
from typing import Any

Path = list[str | int]

_POSITION = re.compile(r"\(at line (\d+), column (\d+)\)$")
_DUPLICATE = ("Cannot overwrite a value", "Cannot declare", "Cannot redefine", "Cannot mutate", "Duplicate inline table key")
_PROBE = "__cto_probe__"


@dataclass(frozen=True)
class TomlDuplicate:
    """A key given twice: ``path`` (the parts of its key path) and the 1-based ``line`` of its first definition."""

    path: Path
    line: int


def find_duplicate(text: str, message: str) -> TomlDuplicate | None:
    """The duplicate key behind ``tomllib``'s error ``message`` on ``text``; None if it is
    another error or the key cannot be told."""
    at = _POSITION.search(message)
    if not message.startswith(_DUPLICATE) or at is None:
        return None
    lines = text.splitlines(keepends=True)
    line = int(at.group(1))
    start, held = _complete(lines, min(line, len(lines)) - 1)
    start += 1  # the failing statement's first line
    before = "".join(lines[: start - 1])
    offset = len(before)
    end = sum(len(x) for x in lines[: line - 1]) + int(at.group(2)) - 1
    statement = text[offset:end]
    if statement.lstrip().startswith("["):
        keys = _keys(_header(statement))
        path = _resolve(held, keys) if keys else None
    else:
        equals = _outside_strings(statement, "=")
        if equals is None:
            return None
        key_text, value = statement[:equals], statement[equals + 1 :]
        keys = _keys(key_text)
        table = _probe_table(before)
        if keys is None or table is None:
            return None
        inner = _repeated_inline_key(value)
        if inner is not None:
            inner_path, first_offset = inner
            first = text.count("\n", 0, offset + len(key_text) + 1 + first_offset) + 1
            return TomlDuplicate(table + keys + inner_path, first)
        path = table + keys
    if path is None:
        return None
    while path and not _holds(held, path):
        path = path[:-1]
    if not path:
        return None
    # the first m whose complete part (lines[:m] back to where it parses) holds the path:
    # monotone in m, since TOML never takes a key back, so a bisection finds it
    low, high = 0, start - 1
    while low < high:
        mid = (low + high) // 2
        if _holds(_complete(lines, mid)[1], path):
            high = mid
        else:
            low = mid + 1
    return TomlDuplicate(path, _complete(lines, low - 1)[0] + 1)


def _complete(lines: list[str], m: int) -> tuple[int, dict[str, Any]]:
    """The longest start ``lines[:k]`` (k ≤ m) that parses, as (k, its data)."""
    for k in range(m, -1, -1):
        data = _parse("".join(lines[:k]))
        if data is not None:
            return k, data
    return 0, {}


def _parse(text: str) -> dict[str, Any] | None:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError:
        return None


def _keys(text: str) -> list[str] | None:
    """The parts of a (dotted, maybe quoted) TOML key."""
    data = _parse(f"{text.strip()} = 0")
    if data is None:
        return None
    parts: list[str] = []
    while isinstance(data, dict) and len(data) == 1:
        key, data = next(iter(data.items()))
        parts.append(key)
    return parts


def _header(statement: str) -> str:
    """The key inside a ``[table]`` or ``[[array]]`` header."""
    body = statement.lstrip().lstrip("[")
    end = _outside_strings(body, "]")
    return body[:end] if end is not None else body


def _outside_strings(text: str, char: str) -> int | None:
    """The index of the first ``char`` in ``text`` outside quotes."""
    quote = None
    for i, c in enumerate(text):
        if quote:
            if c == quote:
                quote = None
        elif c in "\"'":
            quote = c
        elif c == char:
            return i
    return None


def _probe_table(before: str) -> Path | None:
    """The path of the table a key/value line after ``before`` goes into."""
    data = _parse(f"{before}\n{_PROBE} = 0\n")
    return None if data is None else _find_probe(data, [])


def _find_probe(node: Any, path: Path) -> Path | None:
    if isinstance(node, dict):
        if _PROBE in node:
            return path
        items: Any = node.items()
    elif isinstance(node, list):
        items = enumerate(node)
    else:
        return None
    for key, value in items:
        found = _find_probe(value, [*path, key])
        if found is not None:
            return found
    return None


def _resolve(data: Any, keys: list[str]) -> Path:
    """A header's keys as a path: a key that names an array of tables means its last entry."""
    path: Path = []
    for i, key in enumerate(keys):
        path.append(key)
        data = data.get(key) if isinstance(data, dict) else None
        if isinstance(data, list) and data and i < len(keys) - 1:
            path.append(len(data) - 1)
            data = data[-1]
    return path


def _holds(data: Any, path: Path) -> bool:
    for part in path:
        if isinstance(part, int):
            if not (isinstance(data, list) and part < len(data)):
                return False
        elif not (isinstance(data, dict) and part in data):
            return False
        data = data[part]
    return True


def _repeated_inline_key(value: str) -> tuple[Path, int] | None:
    """A key given twice inside one inline table of ``value``: its path within the value and
    the offset of its first definition; None if there is none."""
    # one entry per open bracket: '[' with the index of its current item, or '{' with the key
    # of its current entry and the keys given so far (and where)
    stack: list[tuple[str, Path, dict[tuple[str, ...], int]]] = []
    entry = 0  # where the current inline-table entry began
    i = 0
    while i < len(value):
        c = value[i]
        if c in "\"'":
            quote = c * 3 if value.startswith(c * 3, i) else c
            i = _string_end(value, i + len(quote), quote)
            continue
        if c == "#":
            newline = value.find("\n", i)
            i = len(value) if newline < 0 else newline
            continue
        if c == "[":
            stack.append(("[", [0], {}))
        elif c == "{":
            stack.append(("{", [], {}))
            entry = i + 1
        elif c in "]}" and stack:
            stack.pop()
        elif c == "," and stack:
            kind, part, seen = stack[-1]
            if kind == "[":
                stack[-1] = (kind, [int(part[0]) + 1], seen)
            else:
                entry = i + 1
        elif c == "=" and stack and stack[-1][0] == "{":
            text = value[entry:i]
            keys = _keys(text)
            if keys:
                seen = stack[-1][2]
                if tuple(keys) in seen:
                    return [p for _, part, _ in stack[:-1] for p in part] + keys, seen[tuple(keys)]
                seen[tuple(keys)] = entry + len(text) - len(text.lstrip())
                stack[-1] = ("{", list(keys), seen)
        i += 1
    return None


def _string_end(text: str, i: int, quote: str) -> int:
    """The index just after the string whose body starts at ``i`` and ends with ``quote``."""
    while i < len(text):
        if quote[0] == '"' and text[i] == "\\":
            i += 2
            continue
        if text.startswith(quote, i):
            return i + len(quote)
        i += 1
    return i
