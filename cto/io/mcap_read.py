"""Read a result file written by :mod:`cto.io.mcap_write` back into a :class:`RunRecord`.

Uses only the ``mcap`` package (not foxglove-sdk). The result comes from the ``result.json``
attachment with its wall times restored from the ``cto.timing`` metadata; the mode timeline and
the solver iterations come from their topics, so they are what a viewer of the file sees.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, BinaryIO

from mcap.reader import make_reader

from cto.errors import ResultFileError
from cto.io.record import (
    CONTACT_MODE_PREFIX,
    ITERATIONS_TOPIC,
    LIMIT_MODE_PREFIX,
    METADATA,
    PASSIVE_MODE_PREFIX,
    RESULT_ATTACHMENT,
    TIMING_METADATA,
    RunRecord,
)
from cto.modes import Timeline
from cto.result import Result

_MAGIC = b"\x89MCAP0\r\n"

Topics = dict[str, list[tuple[int, dict[str, Any]]]]


@dataclass
class _Contents:
    """The raw parts of a file: metadata records, attachments and decoded JSON messages."""

    metadata: dict[str, dict[str, str]]
    attachments: dict[str, bytes]
    topics: Topics


def read_topics(path: Path) -> Topics:
    """Every JSON topic of the file: topic → [(log_time ns, decoded message)] in log-time order.
    Topics in other encodings are left out."""
    return _load(Path(path)).topics


def read_record(path: Path) -> RunRecord:
    """The record written by :func:`cto.io.write_record`; ResultFileError if the file is missing,
    not MCAP, not written by cto, or damaged."""
    path = Path(path)
    contents = _load(path)
    if METADATA not in contents.metadata:
        raise ResultFileError(f"{path}: not a cto result file (no '{METADATA}' metadata)")
    info = contents.metadata[METADATA]
    result = _result(contents, path)
    return RunRecord(
        result=result,
        timeline=_timeline(contents.topics, result, path),
        problem_file=info["problem_file"],
        problem_text=_attachment(contents, info["problem_file"], path),
        problem_sha256=info["problem_sha256"],
        urdf_name=info["urdf_name"],
        urdf_text=_attachment(contents, info["urdf_name"], path),
        solver_options=json.loads(info["solver_options"]),
        iterations=[m for _, m in contents.topics.get(ITERATIONS_TOPIC, [])],
        versions=json.loads(info["versions"]),
        added_contacts=tuple(json.loads(info.get("added_contacts", "[]"))),
    )


def _load(path: Path) -> _Contents:
    """Read the whole file, turning every way it can be unreadable into a ResultFileError."""
    with _open(path) as f:
        if f.read(len(_MAGIC)) != _MAGIC:
            raise ResultFileError(f"{path}: not an MCAP file")
        f.seek(0)
        try:
            return _contents(f)
        except OSError as e:
            raise ResultFileError(f"{path}: cannot read ({e.strerror or e})") from None
        except Exception as e:  # noqa: BLE001  (on damaged input the mcap reader raises many unrelated types)
            raise ResultFileError(f"{path}: truncated or corrupt MCAP file ({type(e).__name__})") from None


def _open(path: Path) -> BinaryIO:
    try:
        return path.open("rb")
    except FileNotFoundError:
        raise ResultFileError(f"{path}: no such file") from None
    except OSError as e:
        raise ResultFileError(f"{path}: cannot read ({e.strerror or e})") from None


def _contents(f: BinaryIO) -> _Contents:
    reader = make_reader(f, validate_crcs=True)
    metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
    attachments = {a.name: a.data for a in reader.iter_attachments()}
    topics: Topics = {}
    for _, channel, message in reader.iter_messages(log_time_order=True):
        if channel.message_encoding == "json":
            topics.setdefault(channel.topic, []).append((message.log_time, json.loads(message.data)))
    return _Contents(metadata, attachments, topics)


def _incomplete(path: Path, what: str) -> ResultFileError:
    return ResultFileError(f"{path}: incomplete cto result file (no {what})")


def _attachment(contents: _Contents, name: str, path: Path) -> str:
    if name not in contents.attachments:
        raise _incomplete(path, f"attachment '{name}'")
    return contents.attachments[name].decode()


def _result(contents: _Contents, path: Path) -> Result:
    """The result attachment with the wall times of the ``cto.timing`` metadata put back."""
    if TIMING_METADATA not in contents.metadata:
        raise _incomplete(path, f"'{TIMING_METADATA}' metadata")
    data = json.loads(_attachment(contents, RESULT_ATTACHMENT, path))
    timing = contents.metadata[TIMING_METADATA]
    data["build_time"] = float(timing["build_time"])
    data["solve_time"] = float(timing["solve_time"])
    for stage, wall_time in zip(data["stages"], json.loads(timing["stage_wall_times"]), strict=True):
        stage["wall_time"] = float(wall_time)
    return Result.from_dict(data)


def _timeline(topics: Topics, result: Result, path: Path) -> Timeline:
    """The per-step modes as published (knot k's message is step k's mode; knot 0 is dropped)."""

    def steps(topic: str) -> list[str]:
        if topic not in topics:
            raise _incomplete(path, f"topic '{topic}'")
        return [m["mode"] for _, m in topics[topic][1:]]

    return Timeline(
        t=result.t,
        contacts={name: steps(CONTACT_MODE_PREFIX + name) for name in result.contact_names},
        limits={name: steps(LIMIT_MODE_PREFIX + name) for name in result.limit_names},
        passive={name: steps(PASSIVE_MODE_PREFIX + name) for name in _passive_rows(topics, result)},
    )


def _passive_rows(topics: Topics, result: Result) -> list[str]:
    """The passive elements with a mode row (files from before there were any have none), in the
    order of their variables in the result (the writer's order)."""
    found = {t.removeprefix(PASSIVE_MODE_PREFIX) for t in topics if t.startswith(PASSIVE_MODE_PREFIX)}
    order = list(dict.fromkeys(key.rsplit(".", 1)[0] for key in result.extras))
    return [n for n in order if n in found] + sorted(found - set(order))
