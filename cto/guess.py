"""Initial guesses by kind: ``interpolate`` through key states, or a previous ``result`` file.

A guess gives physical arrays for some variable blocks (q, v, u, contact variables); every
other block starts at its default (zero forces, zero inputs). Complementarity slacks are
set from the guess by the transcription so the slack equalities hold at the start.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np

from cto.errors import CtoError
from cto.kinds import Context, Kind, check_joints
from cto.registry import Registry
from cto.spec.model import StateSpec
from cto.spec.parse import Where, check


@dataclass(frozen=True)
class GuessInput:
    """What a guess kind may use: names, the horizon and the boundary states."""

    joint_names: list[str]
    actuator_names: list[str]
    contact_names: list[str]
    steps: int
    h: np.ndarray  # (N,) guessed time steps
    initial: StateSpec
    final: StateSpec


GuessBuild = Callable[[GuessInput, Any], dict[str, np.ndarray]]
GUESSES: Registry[Kind[GuessBuild]] = Registry("initial-guess kind")


@dataclass(frozen=True, kw_only=True)
class KeyState:
    """A state (partial, by joint name) at knot ``knot``."""

    knot: int = field(metadata=check(minimum=0))
    q: dict[str, float] = field(default_factory=dict)
    v: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True, kw_only=True)
class InterpolateParams:
    """Piecewise-linear interpolation through ``states`` (default: initial at 0, final at N).

    A coordinate given in no key state keeps its initial value (or 0). ``velocity``:
    ``finite_difference`` of the interpolated q, or the interpolated given ``v`` values.
    """

    states: tuple[KeyState, ...] = ()
    velocity: Literal["finite_difference", "interpolate"] = "finite_difference"


def interpolate(x: GuessInput, p: InterpolateParams) -> dict[str, np.ndarray]:
    states = p.states or (
        KeyState(knot=0, q=x.initial.q, v=x.initial.v),
        KeyState(knot=x.steps, q=x.final.q, v=x.final.v),
    )
    knots = np.arange(x.steps + 1)
    base_q = {j: x.initial.q.get(j, 0.0) for j in x.joint_names}
    base_v = {j: x.initial.v.get(j, 0.0) for j in x.joint_names}
    q = np.array([_through(states, "q", j, base_q[j], knots) for j in x.joint_names])
    if p.velocity == "finite_difference":
        v = np.zeros_like(q)
        v[:, 1:] = np.diff(q, axis=1) / x.h
    else:
        v = np.array([_through(states, "v", j, base_v[j], knots) for j in x.joint_names])
    return {"q": q, "v": v}


def _through(states: tuple[KeyState, ...], which: str, joint: str, default: float, knots: np.ndarray) -> np.ndarray:
    pts = sorted((s.knot, getattr(s, which)[joint]) for s in states if joint in getattr(s, which))
    if not pts:
        return np.full(len(knots), default)
    ks, vals = zip(*pts)
    return np.interp(knots, ks, vals)


def validate_interpolate(p: InterpolateParams, ctx: Context, where: Where) -> None:
    for i, s in enumerate(p.states):
        at = where.key("states").index(i)
        if s.knot > ctx.steps:
            raise at.key("knot").error(f"must be ≤ the number of steps ({ctx.steps}), got {s.knot}")
        check_joints(s.q, ctx.robot.joint_names, at.key("q"))
        check_joints(s.v, ctx.robot.joint_names, at.key("v"))


@dataclass(frozen=True, kw_only=True)
class ResultParams:
    """Start from a previous result file (MCAP written by ``cto solve``) of the same shape.

    ``shift`` adds a constant to named coordinates (e.g. ``{x: 0.3}`` to reuse a gait one
    stride further).
    """

    file: Path
    shift: dict[str, float] = field(default_factory=dict)


def from_result(x: GuessInput, p: ResultParams) -> dict[str, np.ndarray]:
    from cto.io import read_record  # result files are read only when this kind is used

    result = read_record(p.file).result
    same = (result.joint_names, result.actuator_names, result.contact_names, result.N)
    if same != (x.joint_names, x.actuator_names, x.contact_names, x.steps):
        raise CtoError(
            f"{p.file.name}: result does not match the problem (joints, actuators, contacts or number of steps differ)"
        )
    q = result.q.copy()
    for j, dq in p.shift.items():
        q[x.joint_names.index(j)] += dq
    return {
        "q": q,
        "v": result.v,
        "u": result.u,
        "limit_lower": result.limit_lower,
        "limit_upper": result.limit_upper,
        **result.extras,  # the friction model's variables by name
    }


def validate_result(p: ResultParams, ctx: Context, where: Where) -> None:
    check_joints(p.shift, ctx.robot.joint_names, where.key("shift"))


GUESSES.register("interpolate")(Kind(InterpolateParams, interpolate, validate_interpolate))
GUESSES.register("result")(Kind(ResultParams, from_result, validate_result))
