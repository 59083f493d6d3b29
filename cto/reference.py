"""The problem-file reference and its JSON Schema, read off the parser's own definitions.

Every key is a field of the frozen dataclasses of :mod:`cto.spec.model` (type, default and the
bounds declared with :func:`cto.spec.parse.check`); a section parsed by its ``kind`` (a
:class:`~cto.spec.parse.Raw`) is one mapping per registered kind, with the kind's own parameter
dataclass, and a string that names a registered implementation allows the registry's names.
``python tools/docs.py`` writes the pages from here; ``tests/test_docs.py`` checks them.
"""

from __future__ import annotations

import dataclasses
import json
import re
import types
import typing
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, get_args, get_origin

from cto.complementarity import FORMS
from cto.constraints import CONSTRAINTS
from cto.contacts import GEOMETRIES
from cto.contacts.conditions import CONDITIONS
from cto.costs import COSTS
from cto.friction import FRICTION_MODELS
from cto.guess import GUESSES
from cto.integrators import INTEGRATORS
from cto.passive import PASSIVE
from cto.registry import Registry
from cto.spec import model
from cto.spec.parse import Raw, describe
from cto.timesteps import TIME_STEPS

# a section given by ``kind``: the registry whose kinds it takes (field of which dataclass)
KINDS: dict[tuple[type, str], Registry[Any]] = {
    (model.EnvironmentSpec, "surfaces"): GEOMETRIES,
    (model.HorizonSpec, "time_step"): TIME_STEPS,
    (model.ProblemSpec, "costs"): COSTS,
    (model.ProblemSpec, "constraints"): CONSTRAINTS,
    (model.ProblemSpec, "initial_guess"): GUESSES,
    (model.ProblemSpec, "passive"): PASSIVE,
}
# a string naming a registered implementation
NAMED: dict[tuple[type, str], Registry[Any]] = {
    (model.FrictionSpec, "model"): FRICTION_MODELS,
    (model.DynamicsSpec, "integrator"): INTEGRATORS,
    (model.DynamicsSpec, "contact_condition"): CONDITIONS,
    (model.ComplementaritySpec, "form"): FORMS,
}


@dataclass(frozen=True)
class Key:
    """One key of a problem file: its ``path`` (``contacts[].friction``, ``initial.q.<name>``),
    what it takes, its default (None: required; '': none, a value under a name) and bounds."""

    path: str
    type: str
    default: str | None
    bounds: str
    allowed: tuple[str, ...] = ()


def params_of(registry: Registry[Any], name: str) -> type:
    """The parameter dataclass of a registered kind."""
    return registry.get(name).params


def accepted_keys(cls: type = model.ProblemSpec, prefix: str = "") -> Iterator[Key]:
    """Every key ``cls`` accepts, depth first, with the keys of the mappings inside it (a
    kind's parameters are in :func:`kinds_markdown`, not here)."""
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):
        if not f.init:
            continue
        path = f"{prefix}{f.name}"
        tp = hints[f.name]
        named = NAMED.get((cls, f.name))
        kinds = KINDS.get((cls, f.name))
        allowed = tuple(named.names()) if named else _literal(tp)
        what = f"a mapping with `kind`: {', '.join(kinds.names())}" if kinds else describe(tp)
        if kinds and get_origin(tp) is tuple:
            what = f"a list of mappings with `kind`: {', '.join(kinds.names())}"
        yield Key(path, what, _default(f), _bounds(f.metadata), allowed)
        if kinds is not None:
            entry = f"{path}[]" if get_origin(tp) is tuple else path
            yield Key(f"{entry}.kind", "a string", None, "", tuple(kinds.names()))
        else:
            if get_origin(tp) in (dict, Mapping):  # a value under any name
                yield Key(f"{path}.<name>", describe(get_args(tp)[1]), "", _bounds(f.metadata))
            for inner, suffix in _mappings(tp):
                yield from accepted_keys(inner, f"{path}{suffix}.")


def _mappings(tp: Any) -> Iterator[tuple[type, str]]:
    """The dataclasses a value of ``tp`` may hold, with the path suffix that reaches them."""
    origin = get_origin(tp)
    if dataclasses.is_dataclass(tp):
        yield tp, ""
    elif origin in (types.UnionType, typing.Union):
        for a in get_args(tp):
            yield from _mappings(a)
    elif origin is tuple and len(get_args(tp)) == 2 and get_args(tp)[1] is Ellipsis:
        yield from ((c, f"[]{s}") for c, s in _mappings(get_args(tp)[0]))
    elif origin in (dict, Mapping):
        yield from ((c, f".<name>{s}") for c, s in _mappings(get_args(tp)[1]))


def _literal(tp: Any) -> tuple[str, ...]:
    return tuple(str(a) for a in get_args(tp)) if get_origin(tp) is Literal else ()


def _default(f: dataclasses.Field[Any]) -> str | None:
    if f.default is not dataclasses.MISSING:
        value = f.default
    elif f.default_factory is not dataclasses.MISSING:
        value = f.default_factory()
    else:
        return None
    if dataclasses.is_dataclass(value):
        return "its keys' defaults"
    return json.dumps(value, ensure_ascii=False)


def _bounds(meta: Mapping[str, Any]) -> str:
    parts = []
    for key, sign in (("minimum", "≥"), ("exclusive_minimum", ">"), ("maximum", "≤")):
        if meta.get(key) is not None:
            parts.append(f"{sign} {meta[key]:g}")
    if meta.get("non_empty"):
        parts.append("not empty")
    return ", ".join(parts)


def _cell(k: Key) -> list[str]:
    default = "required" if k.default is None else f"`{k.default}`" if k.default else "—"
    allowed = ", ".join(f"`{a}`" for a in k.allowed)
    return [f"`{k.path}`", k.type.replace("|", "\\|"), default, k.bounds, allowed]


HEADER = ["| key | type | default | bounds | allowed values |", "|---|---|---|---|---|"]


def _table(cls: type, prefix: str = "") -> list[str]:
    return HEADER + [f"| {' | '.join(_cell(k))} |" for k in accepted_keys(cls, prefix)]


def reference_markdown() -> str:
    """The problem-file reference page: every key the parser accepts, with its section's doc."""
    lines = [
        "# Problem-file reference",
        "",
        "Generated by `python tools/docs.py` from the parser's definitions (`cto/spec/model.py`,",
        "the registries of kinds); do not edit by hand. A path `a[]` is a list's entry, `a.<name>` a",
        "mapping's value under any name. Sections given by `kind` are in the",
        "[kinds reference](kinds.md); the [JSON Schema](../problem.schema.json) holds the same for",
        "editor completion (YAML: `# yaml-language-server: $schema=PATH` as the file's first line).",
        "",
        *_table(model.ProblemSpec),
        "",
        "## Sections",
        "",
    ]
    for cls, path in sections():
        doc = _doc(cls)
        if doc:
            lines += [f"**`{path or 'the file'}`** — {doc}", ""]
    return "\n".join(lines).rstrip() + "\n"


def sections(cls: type = model.ProblemSpec, path: str = "", seen: set[type] | None = None) -> Iterator[tuple[type, str]]:
    """``cls`` and every dataclass of a mapping inside it, once each (a kind's parameters not),
    with the key path where it first appears."""
    seen = set() if seen is None else seen
    if cls in seen:
        return
    seen.add(cls)
    yield cls, path
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):
        if f.init and (cls, f.name) not in KINDS:
            for inner, suffix in _mappings(hints[f.name]):
                yield from sections(inner, f"{path}.{f.name}{suffix}".lstrip("."), seen)


def _doc(cls: type) -> str:
    """A class's own docstring on one line ('' where it has none, dataclass's generated one included)."""
    doc = cls.__dict__.get("__doc__") or ""
    if doc.startswith(f"{cls.__name__}("):
        return ""
    return re.sub(r":\w+:`~?([^`]+)`", r"`\1`", " ".join(doc.split()))  # Sphinx roles as code


def kinds_markdown() -> str:
    """The kinds reference page: every registered kind of every section and named choice."""
    lines = [
        "# Kinds reference",
        "",
        "Generated by `python tools/docs.py` from the registries (`cto/registry.py`); do not edit",
        "by hand. Each kind is one module that registers itself; an unknown `kind:` in a problem",
        "file is refused with the list of the known ones.",
    ]
    for (cls, name), registry in KINDS.items():
        lines += ["", f"## `{_path_of(cls, name)}`: {registry.what}s", ""]
        for kind in registry.names():
            params = params_of(registry, kind)
            lines += [f"### `{kind}`", ""]
            doc = _doc(params)
            lines += [doc, ""] if doc else []
            lines += [*_table(params), ""]
    lines += ["## Named choices", ""]
    for (cls, name), registry in NAMED.items():
        lines.append(f"- `{_path_of(cls, name)}` ({registry.what}): {', '.join(f'`{n}`' for n in registry.names())}")
    return "\n".join(lines).rstrip() + "\n"


def _path_of(cls: type, name: str) -> str:
    """The key path of field ``name`` of ``cls`` in a problem file."""
    for k in accepted_keys():
        if k.path.rsplit(".", 1)[-1] == name and _owner(k.path) is cls:
            return k.path
    raise KeyError(f"{cls.__name__}.{name} is not reached from ProblemSpec")


def _owner(path: str) -> type:
    """The dataclass whose field the last part of ``path`` is."""
    cls: type = model.ProblemSpec
    for part in path.split(".")[:-1]:
        if part == "<name>":
            continue
        tp = typing.get_type_hints(cls)[part.removesuffix("[]")]
        cls = next(c for c, _ in _mappings(tp))
    return cls


def schema(cls: type = model.ProblemSpec) -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of a problem file."""
    out = _object(cls)
    out |= {"$schema": "https://json-schema.org/draft/2020-12/schema", "title": "cto problem file"}
    return out


def _object(cls: type, extra: Mapping[str, Any] | None = None) -> dict[str, Any]:
    hints = typing.get_type_hints(cls)
    props: dict[str, Any] = dict(extra or {})
    required = [*(extra or {})]
    for f in dataclasses.fields(cls):
        if not f.init:
            continue
        kinds, named = KINDS.get((cls, f.name)), NAMED.get((cls, f.name))
        if kinds is not None:
            one = {"oneOf": [_object(params_of(kinds, n), {"kind": {"const": n}}) for n in kinds.names()]}
            props[f.name] = {"type": "array", "items": one} if get_origin(hints[f.name]) is tuple else one
        elif named is not None:
            props[f.name] = {"enum": named.names()}
        else:
            props[f.name] = _type(hints[f.name], f.metadata)
        if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            required.append(f.name)
    out: dict[str, Any] = {"type": "object", "properties": props, "additionalProperties": False}
    if required:
        out["required"] = required
    if _doc(cls):
        out["description"] = _doc(cls)
    return out


def _type(tp: Any, meta: Mapping[str, Any]) -> dict[str, Any]:
    origin = get_origin(tp)
    if tp is Any:
        return {}
    if tp is type(None):
        return {"type": "null"}
    if tp is bool:
        return {"type": "boolean"}
    if tp in (int, float):
        out: dict[str, Any] = {"type": "integer" if tp is int else "number"}
        for key, name in (("minimum", "minimum"), ("maximum", "maximum"), ("exclusive_minimum", "exclusiveMinimum")):
            if meta.get(key) is not None:
                out[name] = meta[key]
        return out
    if tp in (str, Path):
        return {"type": "string", "minLength": 1} if meta.get("non_empty") or tp is Path else {"type": "string"}
    if origin is Literal:
        return {"enum": list(get_args(tp))}
    if origin in (types.UnionType, typing.Union):
        return {"anyOf": [_type(a, meta) for a in get_args(tp)]}
    if origin is tuple:
        args = get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return {"type": "array", "items": _type(args[0], meta)} | ({"minItems": 1} if meta.get("non_empty") else {})
        return {"type": "array", "prefixItems": [_type(a, meta) for a in args], "minItems": len(args), "maxItems": len(args)}
    if origin in (dict, Mapping):
        return {"type": "object", "additionalProperties": _type(get_args(tp)[1], meta)}
    if dataclasses.is_dataclass(tp):
        return _object(tp)
    if tp is Raw:
        raise TypeError("a kind's section must be named in cto.reference.KINDS")
    raise TypeError(f"no JSON Schema for {tp!r}")


def schema_json() -> str:
    return json.dumps(schema(), indent=1, ensure_ascii=False) + "\n"
