"""The docs pages that are generated agree with their sources, and the problem-file reference and
JSON Schema agree with what the parser accepts."""

from __future__ import annotations

import copy
import re
import sys
from pathlib import Path
from typing import Any

import jsonschema
import pytest
from conftest import PROBLEMS, ROOT

from cto import reference
from cto.diagnosis import RULES, troubleshooting_markdown
from cto.errors import SpecError
from cto.spec.load import read_data
from cto.spec.parse import Where, parse_dataclass

sys.path.insert(0, str(ROOT / "tools"))
import docs  # tools/docs.py

SUITE = ROOT / "bench" / "suite"
FILES = sorted([*PROBLEMS.glob("*.yaml"), *PROBLEMS.glob("*.toml"), *SUITE.glob("*.yaml"), ROOT / "tests" / "data" / "brick.toml"])


@pytest.mark.parametrize("page", sorted(docs.PAGES), ids=lambda p: str(p.relative_to(ROOT)))
def test_a_generated_page_is_what_its_source_renders(page: Path) -> None:
    assert page.read_text() == docs.PAGES[page](), f"{page.relative_to(ROOT)}: run python tools/docs.py"


def test_the_troubleshooting_page_lists_the_rules() -> None:
    text = (ROOT / "docs" / "troubleshooting.md").read_text()
    assert troubleshooting_markdown() in text
    assert len(troubleshooting_markdown().splitlines()) == len(RULES)


def _allowed(cls: type) -> set[str]:
    """The keys the parser accepts in a mapping of ``cls``, from its unknown-key error."""
    with pytest.raises(SpecError) as e:
        parse_dataclass(cls, {"no_such_key": 0}, Where("f.yaml"))
    return set(re.search(r"allowed: (.*)\)$", e.value.message).group(1).split(", "))


def _mappings() -> list[type]:
    """The dataclass of every mapping of a problem file, each kind's parameters too."""
    kinds = [reference.params_of(r, n) for r in reference.KINDS.values() for n in r.names()]
    return [c for c, _ in reference.sections()] + kinds


@pytest.mark.parametrize("cls", _mappings(), ids=lambda c: c.__name__)
def test_the_reference_lists_exactly_the_keys_the_parser_accepts(cls: type) -> None:
    assert {k.path for k in reference.accepted_keys(cls) if "." not in k.path} == _allowed(cls)


def _paths(data: Any, prefix: str = "") -> list[str]:
    """Key paths as the reference writes them, with a kind's own keys as ``kind:NAME.key``."""
    out = []
    if isinstance(data, dict):
        kind = data.get("kind")
        for key, value in data.items():
            path = f"{prefix}{key}"
            if isinstance(kind, str) and key != "kind":
                path = f"kind:{kind}.{key}"
            out.append(path)
            out += _paths(value, f"{path}.")
    elif isinstance(data, list):
        for item in data:
            out += _paths(item, f"{prefix[:-1]}[].")
    return out


def _known() -> set[str]:
    known = {k.path for k in reference.accepted_keys()}
    for registry in reference.KINDS.values():
        for name in registry.names():
            known |= {f"kind:{name}.{k.path}" for k in reference.accepted_keys(reference.params_of(registry, name))}
    return known


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_key_of_a_shipped_file_is_in_the_reference(path: Path) -> None:
    _, data = read_data(path)
    known = re.compile("|".join(re.escape(k).replace(re.escape("<name>"), r"[^.\[\]]+") for k in _known()))
    assert [p for p in _paths(data) if not known.fullmatch(p)] == []


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_a_shipped_file_is_valid_under_the_json_schema(path: Path) -> None:
    _, data = read_data(path)
    jsonschema.Draft202012Validator(reference.schema()).validate(data)


def test_the_json_schema_refuses_what_the_parser_refuses() -> None:
    _, data = read_data(PROBLEMS / "brick.yaml")
    validator = jsonschema.Draft202012Validator(reference.schema())
    for mutate in (
        lambda d: d.update(horizn=d.pop("horizon")),
        lambda d: d["contacts"][0].update(friction=-1.0),
        lambda d: d["costs"][0].update(kind="efort"),
        lambda d: d["dynamics"].update(integrator="rk4"),
        lambda d: d["horizon"]["time_step"].update(h_min=0.01),
    ):
        bad = copy.deepcopy(data)
        mutate(bad)
        assert not validator.is_valid(bad)
