"""YAML as YAML 1.2 reads it (the core schema), with duplicate keys as errors.

PyYAML implements YAML 1.1: ``5e-2`` is a string there (a float needs a dot), ``yes``/``off``
are booleans, ``010`` is octal and ``1:30`` is 90. The core schema of YAML 1.2 has none of
that: numbers are what they look like, and only ``true``/``false`` are booleans.
"""

from __future__ import annotations

import math
import re
from typing import Any, ClassVar

import yaml

_INT = "tag:yaml.org,2002:int"
_FLOAT = "tag:yaml.org,2002:float"


class Yaml12Loader(yaml.SafeLoader):
    """``yaml.SafeLoader`` with the implicit types of the YAML 1.2 core schema."""

    yaml_implicit_resolvers: ClassVar[dict] = {}  # replaces, not extends, the YAML 1.1 resolvers


_RESOLVERS = [
    ("tag:yaml.org,2002:null", r"~|null|Null|NULL|", ["~", "n", "N", ""]),
    ("tag:yaml.org,2002:bool", r"true|True|TRUE|false|False|FALSE", list("tTfF")),
    (_INT, r"[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+", list("-+0123456789")),
    (
        _FLOAT,
        r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?|[-+]?(?:\.inf|\.Inf|\.INF)|\.nan|\.NaN|\.NAN",
        list("-+.0123456789"),
    ),
    ("tag:yaml.org,2002:merge", r"<<", ["<"]),
]
for _tag, _pattern, _first in _RESOLVERS:
    Yaml12Loader.add_implicit_resolver(_tag, re.compile(f"^(?:{_pattern})$"), _first)


def _construct_int(loader: yaml.SafeLoader, node: yaml.ScalarNode) -> int:
    text = loader.construct_scalar(node)
    return int(text, 0) if text.startswith(("0o", "0x")) else int(text)  # 010 is ten


def _construct_float(loader: yaml.SafeLoader, node: yaml.ScalarNode) -> float:
    text = loader.construct_scalar(node).lower()
    if text.lstrip("+-") == ".inf":
        return -math.inf if text.startswith("-") else math.inf
    return math.nan if text == ".nan" else float(text)


Yaml12Loader.add_constructor(_INT, _construct_int)
Yaml12Loader.add_constructor(_FLOAT, _construct_float)


class DuplicateKey(yaml.YAMLError):
    """A mapping gives one key twice: ``key_path`` names the second, ``line`` (1-based) the first."""

    def __init__(self, key_path: str, line: int) -> None:
        self.key_path = key_path
        self.line = line
        super().__init__(f"{key_path}: duplicate key (first given at line {line})")


MAX_DEPTH = 100  # levels of lists and mappings a file may nest (the loaders recurse per level)


class TooDeep(yaml.YAMLError):
    """Lists and mappings nested more than :data:`MAX_DEPTH` levels deep, first at ``line`` (1-based)."""

    def __init__(self, line: int | None) -> None:
        self.line = line
        super().__init__(f"nested more than {MAX_DEPTH} levels deep" + (f" (line {line})" if line else ""))


def _check_depth(text: str) -> None:
    """:class:`TooDeep` before composing: PyYAML's parser keeps its own stack, its composer and
    constructor recurse once per level (a file of 100000 ``[`` would end in RecursionError)."""
    depth = 0
    for event in yaml.parse(text, Loader=Yaml12Loader):
        if isinstance(event, (yaml.SequenceStartEvent, yaml.MappingStartEvent)):
            depth += 1
            if depth > MAX_DEPTH:
                raise TooDeep(event.start_mark.line + 1)
        elif isinstance(event, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
            depth -= 1


def load_yaml(text: str) -> Any:
    """The data of one YAML 1.2 document; ``yaml.YAMLError`` (or :class:`DuplicateKey`,
    :class:`TooDeep`) if invalid."""
    _check_depth(text)
    loader = Yaml12Loader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        _check_keys(node, "", set())
        return loader.construct_document(node)
    finally:
        loader.dispose()


def _check_keys(node: yaml.Node, path: str, seen_nodes: set[int]) -> None:
    """Raise :class:`DuplicateKey` for the first key given twice in any mapping below ``node``
    (a node shared through an alias is checked once, so self-reference ends)."""
    if id(node) in seen_nodes:
        return
    seen_nodes.add(id(node))
    if isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            _check_keys(item, f"{path}[{i}]", seen_nodes)
    elif isinstance(node, yaml.MappingNode):
        lines: dict[tuple[str, Any], int] = {}
        for key, value in node.value:
            name = key.value if isinstance(key, yaml.ScalarNode) else None
            at = f"{path}.{name}" if path else str(name)
            if name is not None and key.tag != "tag:yaml.org,2002:merge":
                if (key.tag, name) in lines:
                    raise DuplicateKey(at, lines[key.tag, name])
                lines[key.tag, name] = key.start_mark.line + 1
            _check_keys(value, at, seen_nodes)
