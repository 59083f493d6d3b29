"""The replay file: the planned and the simulated robot overlaid, resampled for smooth playback.

Both trajectories are resampled at ``rate`` Hz from t[0] to t[N] (the last knot always
included) by linear interpolation of q between knots; the rollout holds its last state after
a failed step. The messages are built by :func:`replay_messages`, shared by the file writer
and the live server (:mod:`cto.io.serve`), which stamps them with its own clock;
:func:`replay_result` reads a result file, re-simulates it and writes its replay file.

| topic | schema (encoding) | content | published |
| --- | --- | --- | --- |
| `/tf` | `foxglove.FrameTransforms` (protobuf) | world → `plan/<link>` and world → `sim/<link>` for every link | every resampled time |
| `/scene/plan_robot` | `foxglove.SceneUpdate` (protobuf) | the robot's visuals in the `plan/` frames, URDF colours | once, t = 0 |
| `/scene/sim_robot` | `foxglove.SceneUpdate` (protobuf) | the same in the `sim/` frames, tinted ``SIM_COLOR`` | once, t = 0 |
| `/scene/environment` | `foxglove.SceneUpdate` (protobuf) | surfaces as in :mod:`cto.io.scene`; one carried by a link is drawn on both robots (ids `plan/<name>`, `sim/<name>`) | once, t = 0 |
| `/replay/state` | `cto.ReplayState` (json) | `t` (s); `plan`, `sim`: {joint: q} | every resampled time |
| `/replay/deviation` | `cto.ReplayDeviation` (json) | `k`, `t`; `one_step` {position, velocity, ratio, position_ratio} of the step ending at knot k (`ratio` is the velocity ratio of :mod:`cto.sim.replay`); `rollout` {position, velocity} at knot k; `flagged`. Errors are ∞-norms (m or rad, m/s or rad/s), left out where the simulator has no state (a failed LCP); all 0 at k = 0 | every knot |

Metadata ``cto.replay`` (strings): problem_name, problem_sha256, rate, consistent, flagged
(JSON list of steps), flagged_at_events (those of them next to an event), max_ratio (velocity), max_position_ratio, ratio_limit (of both),
force_fraction, rollout_steps. Log times are trajectory time in ns and every message timestamp
equals its log time.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import foxglove
import numpy as np
from foxglove import Channel, Context
from foxglove.channels import FrameTransformsChannel, SceneUpdateChannel
from foxglove.mcap import MCAPCompression, MCAPWriteOptions
from foxglove.messages import FrameTransform, FrameTransforms, SceneUpdate

from cto.io.mcap_read import read_record
from cto.io.mcap_write import foxglove_io_errors
from cto.io.record import RunRecord
from cto.io.recorded import recorded_model
from cto.io.scene import (
    ENVIRONMENT_TOPIC,
    TF_TOPIC,
    WORLD,
    Poses,
    _quaternion,
    _robot_entities,
    _surface_entity,
    _timestamp,
    _vector,
    link_poses,
    parse_urdf,
)
from cto.paths import atomic, check_output_file
from cto.sim.replay import FORCE_FRACTION, RATIO_LIMIT, Replay
from cto.sim.replay import replay as simulate

METADATA = "cto.replay"
PLAN_PREFIX, SIM_PREFIX = "plan/", "sim/"
PLAN_ROBOT_TOPIC, SIM_ROBOT_TOPIC = "/scene/plan_robot", "/scene/sim_robot"
STATE_TOPIC, DEVIATION_TOPIC = "/replay/state", "/replay/deviation"
SIM_COLOR = (0.2, 0.55, 1.0, 0.55)  # RGBA, translucent blue over the planned robot
_OPTIONS = MCAPWriteOptions(compression=MCAPCompression.Zstd)
_NUMBER = {"type": "number"}


@dataclass(frozen=True)
class ReplayMessage:
    """One message: ``time`` (ns of trajectory time) and ``build(stamp_ns)``, the message
    stamped with a given time. ``static``: scene set-up at time 0, resent by a live server."""

    time: int
    channel: Any
    build: Callable[[int], Any]
    static: bool = False


@dataclass(frozen=True)
class ReplayRun:
    """A replayed result file: ``path``, the replay MCAP written; ``record``, what the result
    file holds; ``replay``, the simulated trajectories and their per-step deviations from the
    plan (:class:`cto.sim.replay.Replay`, its verdict by ``replay.check()``)."""

    path: Path
    record: RunRecord
    replay: Replay


def replay_result(result_file: Path, output: Path | None = None, *, rate: float = 60.0) -> ReplayRun:
    """Re-simulate the plan of the result MCAP ``result_file`` under the physics its record keeps
    (:func:`cto.sim.replay.replay`) and write the replay MCAP (:func:`write_replay`, trajectories
    resampled at ``rate`` Hz) to ``output``, by default ``<result stem>_replay.mcap`` in the
    working directory. The output is checked before anything is read; CtoError if it cannot be
    written there (or is the result file), or if the result file is missing or not one."""
    target = check_output_file(output or Path(f"{Path(result_file).stem}_replay.mcap"), [result_file])
    record = read_record(result_file)
    replayed = simulate(recorded_model(record), record.result)
    write_replay(target, record, replayed, rate=rate)
    return ReplayRun(target, record, replayed)


def write_replay(path: Path, record: RunRecord, replay: Replay, *, rate: float = 60.0,
                 mesh_dir: Path | None = None) -> None:
    """Write the replay MCAP by :func:`cto.paths.atomic` (the old file or the complete new one;
    OutputWriteError if it cannot be written)."""
    with atomic(path) as tmp, foxglove_io_errors():
        ctx = Context()
        with foxglove.open_mcap(tmp, context=ctx, writer_options=_OPTIONS) as writer:
            writer.write_metadata(METADATA, _metadata(record, replay, rate))
            for m in replay_messages(ctx, record, replay, rate=rate, mesh_dir=mesh_dir):
                m.channel.log(m.build(m.time), log_time=m.time)


def resample_times(t: np.ndarray, rate: float) -> np.ndarray:
    """t[0], t[0] + 1/rate, … up to t[N], with t[N] itself always the last sample (s)."""
    count = math.floor((t[-1] - t[0]) * rate + 1e-9)
    times = t[0] + np.arange(count + 1) / rate
    return times if times[-1] >= t[-1] - 1e-12 else np.append(times, t[-1])


def resample(t: np.ndarray, q: np.ndarray, times: np.ndarray) -> np.ndarray:
    """q (nq, N+1) at knot times t, linearly interpolated at ``times``; columns with NaN (a
    stopped rollout) are dropped, so the last finite state is held."""
    valid = np.all(np.isfinite(q), axis=0)
    return np.array([np.interp(times, t[valid], row[valid]) for row in q]).reshape(len(q), len(times))


def replay_messages(ctx: Context, record: RunRecord, replay: Replay, *, rate: float,
                    mesh_dir: Path | None = None) -> list[ReplayMessage]:
    """Every message of the replay in time order (static ones first)."""
    times = resample_times(replay.t, rate)
    plan_q = resample(replay.t, record.result.q, times)
    sim_q = resample(replay.t, replay.rollout_q, times)
    ns = [round(float(t) * 1e9) for t in times]
    urdf = parse_urdf(record.urdf_text)
    robot = replay.model.robot
    knot_poses = link_poses(robot, record.result)

    environment = [
        e for params in (s.params for s in replay.model.surfaces)
        for prefix in ((PLAN_PREFIX, SIM_PREFIX) if params.link not in (None, WORLD) else ("",))
        if (e := _surface_entity(params, record, knot_poses, prefix=prefix))
    ]
    static = [
        _scene(ctx, PLAN_ROBOT_TOPIC, list(_robot_entities(urdf, mesh_dir, prefix=PLAN_PREFIX))),
        _scene(ctx, SIM_ROBOT_TOPIC, list(_robot_entities(urdf, mesh_dir, prefix=SIM_PREFIX, color=SIM_COLOR))),
        _scene(ctx, ENVIRONMENT_TOPIC, environment),
    ]
    timed = [
        *_tf_messages(ctx, link_poses(robot, record.result, plan_q), link_poses(robot, record.result, sim_q), ns),
        *_state_messages(ctx, replay.joint_names, times, plan_q, sim_q, ns),
        *_deviation_messages(ctx, replay),
    ]
    return static + sorted(timed, key=lambda m: m.time)


def _scene(ctx: Context, topic: str, entities: list[Any]) -> ReplayMessage:
    """A static SceneUpdate of ``entities`` at time 0."""
    update = SceneUpdate(entities=entities)
    return ReplayMessage(0, SceneUpdateChannel(topic, context=ctx), lambda _: update, static=True)


def _tf_messages(ctx: Context, plan: Poses, sim: Poses, ns: list[int]) -> list[ReplayMessage]:
    """``/tf``: world → plan/<link> and world → sim/<link> at every resampled time."""
    channel = FrameTransformsChannel(TF_TOPIC, context=ctx)

    def build(i: int) -> Callable[[int], FrameTransforms]:
        def message(stamp: int) -> FrameTransforms:
            return FrameTransforms(transforms=[
                FrameTransform(timestamp=_timestamp(stamp), parent_frame_id=WORLD, child_frame_id=prefix + name,
                               translation=_vector(p[i].translation), rotation=_quaternion(p[i].rotation))
                for prefix, poses in ((PLAN_PREFIX, plan), (SIM_PREFIX, sim)) for name, p in poses.items()
            ])
        return message

    return [ReplayMessage(t, channel, build(i)) for i, t in enumerate(ns)]


def _state_messages(ctx: Context, joints: list[str], times: np.ndarray, plan_q: np.ndarray, sim_q: np.ndarray,
                    ns: list[int]) -> list[ReplayMessage]:
    """``/replay/state``: both robots' joint positions at every resampled time."""
    named = {"type": "object", "properties": {j: _NUMBER for j in joints}, "required": joints}
    schema = {"title": "cto.ReplayState", "type": "object", "properties": {"t": _NUMBER, "plan": named, "sim": named},
              "required": ["t", "plan", "sim"]}
    channel = Channel(STATE_TOPIC, schema=schema, context=ctx)
    out = []
    for i, t in enumerate(ns):
        message = {"t": float(times[i]), "plan": dict(zip(joints, map(float, plan_q[:, i]), strict=True)),
                   "sim": dict(zip(joints, map(float, sim_q[:, i]), strict=True))}
        out.append(ReplayMessage(t, channel, lambda _, m=message: m))
    return out


def _deviation_messages(ctx: Context, replay: Replay) -> list[ReplayMessage]:
    """``/replay/deviation``: per knot, the one-step check of the step ending there and the rollout's error."""
    schema = {
        "title": "cto.ReplayDeviation",
        "type": "object",
        "properties": {"k": {"type": "integer"}, "t": _NUMBER,
                       "one_step": _optional("position", "velocity", "ratio", "position_ratio"),
                       "rollout": _optional("position", "velocity"), "flagged": {"type": "boolean"}},
        "required": ["k", "t", "one_step", "rollout", "flagged"],
    }
    channel = Channel(DEVIATION_TOPIC, schema=schema, context=ctx)
    position, velocity = _at_knots(replay.one_step_position), _at_knots(replay.one_step_velocity)
    ratio, flagged = _at_knots(replay.velocity_ratio), _at_knots(replay.flagged)
    position_ratio = _at_knots(replay.position_ratio)
    out = []
    for k, t in enumerate(replay.t):
        message = {
            "k": k,
            "t": float(t),
            "one_step": _finite(position=position[k], velocity=velocity[k], ratio=ratio[k],
                                position_ratio=position_ratio[k]),
            "rollout": _finite(position=replay.rollout_position[k], velocity=replay.rollout_velocity[k]),
            "flagged": bool(flagged[k]),
        }
        out.append(ReplayMessage(round(float(t) * 1e9), channel, lambda _, m=message: m))
    return out


def _optional(*names: str) -> dict[str, Any]:
    """Schema of an object of numbers, each left out where there is none (Foxglove reads no
    union types such as ["number", "null"])."""
    return {"type": "object", "properties": {n: _NUMBER for n in names}}


def _at_knots(steps: np.ndarray) -> np.ndarray:
    """Step columns 1..N → knot columns 0..N, 0 at knot 0."""
    return np.concatenate([np.zeros(1, dtype=steps.dtype), steps])


def _finite(**values: float) -> dict[str, float]:
    """The finite values as floats; infinite or NaN ones are left out."""
    return {name: float(x) for name, x in values.items() if np.isfinite(x)}


def _metadata(record: RunRecord, replay: Replay, rate: float) -> dict[str, str]:
    """The ``cto.replay`` metadata record: what was replayed and the verdict."""
    check = replay.check()
    return {
        "problem_name": record.result.problem,
        "problem_sha256": record.problem_sha256,
        "rate": repr(float(rate)),
        "consistent": json.dumps(check.consistent),
        "flagged": json.dumps(list(check.flagged)),
        "flagged_at_events": json.dumps(list(check.flagged_at_events)),
        "max_ratio": repr(check.max_velocity_ratio),
        "max_position_ratio": repr(check.max_position_ratio),
        "ratio_limit": repr(RATIO_LIMIT),
        "force_fraction": repr(FORCE_FRACTION),
        "rollout_steps": str(check.rollout_steps),
    }
