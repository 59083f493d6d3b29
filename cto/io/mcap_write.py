"""Write a :class:`~cto.io.record.RunRecord` as an MCAP file that opens in Foxglove.

Knot k = 0..N is logged at ``log_time = round(t[k] * 1e9)`` ns (trajectory time, starting at
0). Inputs and forces belong to the interval ending at knot k (see :mod:`cto.result`), so at
k = 0 they are 0.0. All topics are JSON with a jsonschema named by its ``title``; a number that is not finite
(NaN or ±inf, in a failed result) is written as ``null``:

| topic | schema | fields | published |
| --- | --- | --- | --- |
| `/state` | `cto.State` | `t` (s); `q`: {coordinate: value}, `v`: {velocity: value} (a joint's name each, or `root_joint.x` … `root_joint.qw`, `root_joint.vx` … `root_joint.wz`); `u`: {actuator: value} | every knot; `u` of the interval ending at knot k, all 0.0 at k = 0 |
| `/contacts/<contact>` | `cto.Contact` | `normal_force`, `tangent_force` (N; planar: signed along t, polyhedral: magnitude); `gap` (m); `slip` (m/s, likewise); `slip_velocity` {x, y, z} (m/s, world, tangential relative velocity; absent in results from before it was stored); `force` {x, y, z} (N, world, on the link); `point` {x, y, z} (m, world); `mode` | every knot; forces of the interval ending at knot k, 0.0 at k = 0; `mode` as on `/modes/contacts/<contact>` |
| `/modes/contacts/<contact>` | `cto.ContactMode` | `mode`: open, stick, slide+ or slide- (planar friction), slide (polyhedral) | every knot: the mode of step k, at k = 0 that of step 1 |
| `/modes/limits/<joint>` | `cto.LimitMode` | `mode`: free, lower or upper | as `/modes/contacts/<contact>` |
| `/modes/passive/<element>` | `cto.PassiveMode` | `mode`: free or engaged (a clutch, `cto.passive.clutch`); only elements with a mode row | as `/modes/contacts/<contact>` |
| `/solver/iterations` | `cto.SolverIteration` | `stage`, `iteration`, `objective`, `inf_pr`, `inf_du`, `complementarity`, `parameter` | one per Ipopt iteration, at log time = its index in ns (so the time range is not stretched) |

Metadata ``cto`` (all values strings): problem_name, problem_file, problem_sha256, urdf_name,
status, objective, and residuals, versions, solver_options, nlp_size as JSON with sorted keys.
Metadata ``cto.timing``: build_time, solve_time, stage_wall_times (a JSON list); the only part
that differs between two runs of the same problem. Attachments (log and create time 0): the
problem file, the URDF and ``result.json`` (``Result.to_dict()`` with wall times set to 0.0).
The file is written zstd-compressed to a temporary file and renamed into place (:func:`cto.paths.atomic`).

The 3D scene (protobuf ``/tf``, ``/scene/robot``, ``/scene/environment``, ``/scene/contacts`` and
the JSON ``/robot_description``) is described in :mod:`cto.io.scene`.
"""

from __future__ import annotations

import errno
import json
import math
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Protocol

import foxglove
import numpy as np
from foxglove import Channel, Context
from foxglove.mcap import MCAPCompression, MCAPWriteOptions, MCAPWriter

from cto.io.record import (
    CONTACT_MODE_PREFIX,
    CONTACT_PREFIX,
    ITERATION_KEYS,
    ITERATIONS_TOPIC,
    LIMIT_MODE_PREFIX,
    METADATA,
    PASSIVE_MODE_PREFIX,
    RESULT_ATTACHMENT,
    STATE_TOPIC,
    TIMING_METADATA,
    RunRecord,
)
from cto.io.recorded import recorded_model
from cto.io.scene import scene_messages
from cto.model import Model
from cto.modes import CONTACT_MODES, LIMIT_MODES, PASSIVE_MODES
from cto.paths import atomic
from cto.result import Result, along_tangent

_OPTIONS = MCAPWriteOptions(compression=MCAPCompression.Zstd)
_MEDIA_TYPES = {".yaml": "application/yaml", ".yml": "application/yaml", ".toml": "application/toml"}
_NUMBER = {"type": "number"}  # also for the nulls of json_safe: Foxglove reads no union types
_VECTOR = {
    "type": "object",
    "properties": {axis: _NUMBER for axis in "xyz"},
    "required": list("xyz"),
}


class _Channel(Protocol):
    """A JSON ``foxglove.Channel`` or a typed one from ``foxglove.channels``."""

    def log(self, msg: Any, *, log_time: int | None = None) -> None: ...


@dataclass(frozen=True)
class _Logged:
    """One message to log: written after sorting all messages by log time."""

    log_time: int  # ns
    channel: _Channel
    message: Any


def write_record(path: Path, record: RunRecord, *, model: Model | None = None, mesh_dir: Path | None = None) -> None:
    """Write ``record`` to ``path`` by :func:`cto.paths.atomic`: ``path`` is either the old file
    or the complete new one (a character device is written through); OutputWriteError if it
    cannot be written.
    ``model``: the physics ``record`` was solved with, which the scene draws (left out: the
    record's own, :func:`cto.io.recorded.recorded_model`, a SpecError where its problem text does
    not load). ``mesh_dir``: where the URDF's relative mesh paths start (its directory)."""
    model = recorded_model(record) if model is None else model
    with atomic(path) as tmp, foxglove_io_errors():
        _write(tmp, record, model, mesh_dir)


@contextmanager
def foxglove_io_errors() -> Iterator[None]:
    """foxglove's failed writes as the OSError they wrap: it raises ``RuntimeError("FoxgloveError:
    MCAP error: I/O error from writing…")`` and keeps no errno (a full disk reads so too)."""
    try:
        yield
    except RuntimeError as e:
        text = str(e)
        if text.startswith("FoxgloveError") and "I/O error" in text:
            raise OSError(errno.EIO, text.removeprefix("FoxgloveError: ")) from e
        raise


def _write(path: Path, record: RunRecord, model: Model, mesh_dir: Path | None) -> None:
    """The file's contents; one Context per file keeps channels of other files out."""
    ctx = Context()
    with foxglove.open_mcap(path, context=ctx, writer_options=_OPTIONS) as writer:
        writer.write_metadata(METADATA, _metadata(record))
        writer.write_metadata(TIMING_METADATA, _timing(record.result))
        _attach(writer, record)
        messages = [
            *_state_messages(ctx, record.result),
            *_contact_messages(ctx, record),
            *_mode_messages(ctx, record),
            *_iteration_messages(ctx, record.iterations),
            *(_Logged(*m) for m in scene_messages(ctx, record, model, mesh_dir)),
        ]
        for m in sorted(messages, key=lambda m: m.log_time):
            m.channel.log(json_safe(m.message) if isinstance(m.message, dict) else m.message, log_time=m.log_time)


def json_safe(value: Any) -> Any:
    """``value`` with every non-finite float (NaN, ±inf) replaced by ``None``: JSON has no such
    numbers, and Python's ``json`` would write the invalid tokens ``NaN`` and ``Infinity``."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    return value


def _json(value: Any) -> str:
    return json.dumps(value, sort_keys=True)


def _metadata(record: RunRecord) -> dict[str, str]:
    """The ``cto`` metadata record: what was solved and how it went (no wall times)."""
    r = record.result
    return {
        "problem_name": r.problem,
        "problem_file": record.problem_file,
        "problem_sha256": record.problem_sha256,
        "urdf_name": record.urdf_name,
        "status": r.status,
        "objective": repr(float(r.objective)),
        "residuals": _json(asdict(r.residuals) if r.residuals is not None else None),
        "versions": _json(record.versions),
        "solver_options": _json(record.solver_options),
        "nlp_size": _json(r.nlp_size),
        "added_contacts": _json(list(record.added_contacts)),
    }


def _timing(result: Result) -> dict[str, str]:
    """The ``cto.timing`` metadata record: the wall times, kept apart so the rest is reproducible."""
    return {
        "build_time": repr(float(result.build_time)),
        "solve_time": repr(float(result.solve_time)),
        "stage_wall_times": _json([float(s.wall_time) for s in result.stages]),
    }


def _attach(writer: MCAPWriter, record: RunRecord) -> None:
    """Attach the problem file, the URDF and the full result, all at time 0."""
    suffix = Path(record.problem_file).suffix.lower()
    files = [
        (record.problem_file, _MEDIA_TYPES.get(suffix, "text/plain"), record.problem_text.encode()),
        (record.urdf_name, "application/xml", record.urdf_text.encode()),
        (RESULT_ATTACHMENT, "application/json", _result_json(record.result)),
    ]
    for name, media_type, data in files:
        writer.attach(log_time=0, create_time=0, name=name, media_type=media_type, data=data)


def _result_json(result: Result) -> bytes:
    """``result.to_dict()`` as sorted JSON with the wall times zeroed, so the bytes are reproducible."""
    data = result.to_dict()
    data["build_time"] = data["solve_time"] = 0.0
    for stage in data["stages"]:
        stage["wall_time"] = 0.0
    return json.dumps(data, sort_keys=True).encode()


def _schema(title: str, properties: dict[str, Any]) -> dict[str, Any]:
    return {"title": title, "type": "object", "properties": properties, "required": list(properties)}


def _named_schema(names: list[str]) -> dict[str, Any]:
    return {"type": "object", "properties": {n: _NUMBER for n in names}, "required": list(names)}


def _named(names: list[str], values: np.ndarray) -> dict[str, float]:
    return {n: float(x) for n, x in zip(names, values, strict=True)}


def _vector(values: np.ndarray) -> dict[str, float]:
    return _named(["x", "y", "z"], values)


def _knot_times(result: Result) -> list[int]:
    return [round(float(t) * 1e9) for t in result.t]


def _at_knots(interval_values: np.ndarray) -> np.ndarray:
    """Interval columns 1..N → knot columns 0..N, with zeros at knot 0."""
    zeros = np.zeros_like(interval_values[..., :1])
    return np.concatenate([zeros, interval_values], axis=-1)


def _modes_at_knots(steps: list[str]) -> list[str]:
    """Step modes 1..N → knot modes 0..N; knot 0 takes step 1's mode."""
    return [steps[0], *steps]


def _state_messages(ctx: Context, result: Result) -> list[_Logged]:
    """``/state``: positions, velocities and inputs at every knot."""
    schema = _schema(
        "cto.State",
        {
            "t": _NUMBER,
            "q": _named_schema(result.joint_names),
            "v": _named_schema(result.velocity_names),
            "u": _named_schema(result.actuator_names),
        },
    )
    channel = Channel(STATE_TOPIC, schema=schema, context=ctx)
    u = _at_knots(result.u)
    return [
        _Logged(
            ns,
            channel,
            {
                "t": float(result.t[k]),
                "q": _named(result.joint_names, result.q[:, k]),
                "v": _named(result.velocity_names, result.v[:, k]),
                "u": _named(result.actuator_names, u[:, k]),
            },
        )
        for k, ns in enumerate(_knot_times(result))
    ]


def _contact_messages(ctx: Context, record: RunRecord) -> list[_Logged]:
    """``/contacts/<name>``: forces, gap, slip, point and mode of each contact at every knot."""
    r = record.result
    schema = _schema(
        "cto.Contact",
        {
            "normal_force": _NUMBER,
            "tangent_force": _NUMBER,
            "gap": _NUMBER,
            "slip": _NUMBER,
            **({"slip_velocity": _VECTOR} if r.slip_velocity.size else {}),
            "force": _VECTOR,
            "point": _VECTOR,
            "mode": {"type": "string", "enum": list(CONTACT_MODES)},
        },
    )
    normal, force = _at_knots(r.normal_force), _at_knots(r.force_world)
    tangent, slip = _at_knots(along_tangent(r.tangent_force)), along_tangent(r.slip)
    out = []
    for i, name in enumerate(r.contact_names):
        channel = Channel(CONTACT_PREFIX + name, schema=schema, context=ctx)
        modes = _modes_at_knots(record.timeline.contacts[name])
        for k, ns in enumerate(_knot_times(r)):
            message = {
                "normal_force": float(normal[i, k]),
                "tangent_force": float(tangent[i, k]),
                "gap": float(r.gap[i, k]),
                "slip": float(slip[i, k]),
                "force": _vector(force[i, :, k]),
                "point": _vector(r.contact_point[i, :, k]),
                "mode": modes[k],
            }
            if r.slip_velocity.size:  # files before it was stored have none
                message["slip_velocity"] = _vector(r.slip_velocity[i, :, k])
            out.append(_Logged(ns, channel, message))
    return out


def _mode_messages(ctx: Context, record: RunRecord) -> list[_Logged]:
    """``/modes/contacts/<name>``, ``/modes/limits/<joint>`` and ``/modes/passive/<element>``: one string per knot, the shape
    Foxglove's State Transitions panel plots."""
    rows = [
        (CONTACT_MODE_PREFIX, "cto.ContactMode", CONTACT_MODES, record.timeline.contacts),
        (LIMIT_MODE_PREFIX, "cto.LimitMode", LIMIT_MODES, record.timeline.limits),
        (PASSIVE_MODE_PREFIX, "cto.PassiveMode", PASSIVE_MODES, record.timeline.passive),
    ]
    times = _knot_times(record.result)
    out = []
    for prefix, title, modes, steps_by_name in rows:
        schema = _schema(title, {"mode": {"type": "string", "enum": list(modes)}})
        for name, steps in steps_by_name.items():
            channel = Channel(prefix + name, schema=schema, context=ctx)
            out += [_Logged(ns, channel, {"mode": m}) for ns, m in zip(times, _modes_at_knots(steps), strict=True)]
    return out


def _iteration_messages(ctx: Context, iterations: list[dict[str, float]]) -> list[_Logged]:
    """``/solver/iterations``: one message per Ipopt iteration at log time = its index (ns)."""
    schema = _schema("cto.SolverIteration", {k: _NUMBER for k in ITERATION_KEYS})
    channel = Channel(ITERATIONS_TOPIC, schema=schema, context=ctx)
    return [_Logged(i, channel, {k: float(it[k]) for k in ITERATION_KEYS}) for i, it in enumerate(iterations)]
