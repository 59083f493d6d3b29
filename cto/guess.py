"""Initial guesses by kind: ``interpolate`` through key states, a previous ``result`` file, or a
``simulate``d rollout of the plant (the LCP time stepper of :mod:`cto.sim.step`).

A guess gives physical arrays for some variable blocks (q, v, u, contact variables) and may
give the step lengths (key :data:`STEP_LENGTHS`, (N,) s), which set the time-step variables;
every other block starts at its default (zero forces, zero inputs, the time-step kind's
guess). Every kind also takes ``passive``: a named start for a passive element's variables
over every interval, one of those the element declares (``Element.guesses``: a clutch's
``engaged`` or ``free``, c = 1 or 0), over what the kind gives (a result's engagements).
Complementarity slacks are set from the guess by the transcription so the slack equalities
hold at the start.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from cto.configuration import IDENTITY, interpolate_quaternion, resolve_q, resolve_v, rotations
from cto.errors import CtoError
from cto.kinds import Context, Kind, check_coordinates
from cto.passive.base import block_name
from cto.passive.element import Element
from cto.passive.mimic import follow
from cto.registry import Registry, not_one_of_message
from cto.robot import Robot
from cto.spec.model import PoseSpec, StateSpec, TwistSpec
from cto.spec.parse import Where, check

if TYPE_CHECKING:
    from cto.model import Model


@dataclass(frozen=True)
class GuessInput:
    """What a guess kind may use: names (``joint_names``: q's rows, the robot's coordinate
    names), the horizon and the boundary states (resolved: numbers by coordinate name), and
    the robot (for its velocity names and how its configurations combine)."""

    joint_names: list[str]
    actuator_names: list[str]
    contact_names: list[str]
    steps: int
    h: np.ndarray  # (N,) guessed time steps
    initial: StateSpec
    final: StateSpec
    robot: Robot
    passive: tuple[Element, ...] = ()
    model: Model | None = None  # the problem's physics, for kinds that simulate it


GuessBuild = Callable[[GuessInput, Any], dict[str, np.ndarray]]
STEP_LENGTHS = "time_steps"  # a guess's step lengths (N,), s: not a block, they set the time-step variables
GUESSES: Registry[Kind[GuessBuild]] = Registry("initial-guess kind")


@dataclass(frozen=True, kw_only=True)
class GuessParams:
    """The keys of every guess kind: ``passive``, element name → one of its named guesses."""

    passive: dict[str, str] = field(default_factory=dict)


def guess_values(kind: Kind[GuessBuild], x: GuessInput, p: GuessParams) -> dict[str, np.ndarray]:
    """What ``kind`` guesses, with the named starts of ``p.passive`` over it: each element's
    variables (rows, N) constant at the values its named guess declares."""
    values = kind.build(x, p)
    elements = {e.name: e for e in x.passive}
    for name, state in p.passive.items():
        e = elements[name]
        for var in e.variables:
            if var.name in e.guesses[state]:
                values[block_name(e, var)] = np.full((var.rows, x.steps), e.guesses[state][var.name])
    return values


def validate_passive(p: GuessParams, ctx: Context, where: Where) -> None:
    """Each name of ``passive`` an element with named guesses, each value one of them."""
    elements = {e.name: e for e in ctx.passive}
    named = [name for name, e in elements.items() if e.guesses]
    for name, state in p.passive.items():
        at = where.key("passive").key(name)
        if name not in elements:
            raise at.error(not_one_of_message(name, "passive element with a named guess", named))
        e = elements[name]
        if not e.guesses:
            raise at.error(
                f"{name!r} is a {e.kind}: it takes no named guess (elements that do: {', '.join(named) or 'none'})"
            )
        if state not in e.guesses:
            raise at.error(f"must be one of {', '.join(e.guesses)} (the guesses of a {e.kind}), got {state!r}")


@dataclass(frozen=True, kw_only=True)
class KeyState:
    """A state at knot ``knot``, partial as ``initial`` (q by coordinate or a free flyer's pose,
    v by velocity name)."""

    knot: int = field(metadata=check(minimum=0))
    q: dict[str, float | PoseSpec] = field(default_factory=dict)
    v: dict[str, float | TwistSpec] = field(default_factory=dict)


@dataclass(frozen=True, kw_only=True)
class InterpolateParams(GuessParams):
    """Piecewise-linear interpolation through ``states`` (default: initial at 0, final at N).

    A coordinate given in no key state keeps its initial value (or 0; a quaternion the
    identity; a mimic joint's follower its coupling m q_l + o, :mod:`cto.passive.mimic`). A
    quaternion is interpolated along the shorter arc between the key states that give it (slerp),
    the base's position like any other coordinate. ``velocity``: ``finite_difference`` of the
    interpolated q (robot.difference / h: the twist that integrates one knot into the next, in the
    base frame), or the interpolated given ``v`` values.
    """

    states: tuple[KeyState, ...] = ()
    velocity: Literal["finite_difference", "interpolate"] = "finite_difference"


def interpolate(x: GuessInput, p: InterpolateParams) -> dict[str, np.ndarray]:
    robot = x.robot
    if p.states:
        where = Where("initial_guess")  # validated: resolving cannot raise here
        states = [(s.knot, resolve_q(robot, s.q, where), resolve_v(robot, s.v, where)) for s in p.states]
    else:
        states = [(0, x.initial.q, x.initial.v), (x.steps, x.final.q, x.final.v)]
    knots = np.arange(x.steps + 1)
    rotation = {n: (j, names) for j, names in rotations(robot) for n in names}
    q = np.zeros((robot.nq, len(knots)))
    for i, name in enumerate(robot.coordinate_names):
        if name not in rotation:
            q[i] = _through([(k, qs) for k, qs, _ in states], name, x.initial.q.get(name, 0.0), knots)
    for joint, names in rotations(robot):
        points = sorted(
            ((k, np.array([qs[n] for n in names])) for k, qs, _ in states if names[0] in qs), key=lambda p: p[0]
        )
        start = np.array([x.initial.q.get(n, i) for n, i in zip(names, IDENTITY)])
        q[joint.rotation_slice] = interpolate_quaternion(points or [(0, start)], knots)
    q = follow(x.passive, robot, q, {name for _, qs, _ in states for name in qs})  # mimic followers on their leaders
    if p.velocity == "finite_difference":
        v = np.zeros((robot.nv, len(knots)))
        v[:, 1:] = np.column_stack([robot.difference(q[:, k - 1], q[:, k]) for k in knots[1:]]) / x.h
    else:
        vs = [(k, v_k) for k, _, v_k in states]
        v = np.array([_through(vs, j, x.initial.v.get(j, 0.0), knots) for j in robot.velocity_names])
    return {"q": q, "v": v}


def _through(states: list[tuple[int, Mapping[str, float]]], name: str, default: float, knots: np.ndarray) -> np.ndarray:
    """Row ``name`` at ``knots``, linear through the (knot, values) that give it, else ``default``."""
    pts = sorted((k, values[name]) for k, values in states if name in values)
    if not pts:
        return np.full(len(knots), default)
    ks, vals = zip(*pts)
    return np.interp(knots, ks, vals)


def validate_interpolate(p: InterpolateParams, ctx: Context, where: Where) -> None:
    validate_passive(p, ctx, where)
    for i, s in enumerate(p.states):
        at = where.key("states").index(i)
        if s.knot > ctx.steps:
            raise at.key("knot").error(f"must be ≤ the number of steps ({ctx.steps}), got {s.knot}")
        resolve_q(ctx.robot, s.q, at.key("q"))
        resolve_v(ctx.robot, s.v, at.key("v"))


@dataclass(frozen=True, kw_only=True)
class ResultParams(GuessParams):
    """Start from a previous result file (MCAP written by ``cto solve``) of the same shape:
    its states, inputs, contact and joint-stop forces and its step lengths (a free time step
    starts where the result's ended; without them a gait is started off its own dynamics).

    ``shift`` adds a constant to named coordinates (e.g. ``{x: 0.3}`` to reuse a gait one
    stride further); ``ramp`` adds to named coordinates a value growing linearly from 0 at
    knot 0 to the one given at knot N (e.g. ``{base_z: 0.2}``: a flat gait as the guess of one
    up a 20 cm step), or only between the two knots ``ramp_knots`` (constant outside: a flight
    phase that climbs while both stances stay on their floors).

    ``resample: true`` lets the result have another number of steps N′: every array is
    interpolated linearly in the normalised time s = (t − t_0)/T onto N equal steps of the
    result's duration T (knot arrays at s = k/N, interval arrays at their ends s = k/N,
    k = 1..N; each step T/N), and ``ramp_knots`` count the new knots. Coordinates are
    interpolated as numbers, so a robot with a quaternion in q is refused.
    """

    file: Path
    shift: dict[str, float] = field(default_factory=dict)
    ramp: dict[str, float] = field(default_factory=dict)
    ramp_knots: tuple[int, int] | None = None
    resample: bool = False


def from_result(x: GuessInput, p: ResultParams) -> dict[str, np.ndarray]:
    from cto.io import read_record  # result files are read only when this kind is used

    result = read_record(p.file).result
    same = (result.joint_names, result.actuator_names, result.contact_names)
    if same != (x.joint_names, x.actuator_names, x.contact_names):
        raise CtoError(f"{p.file.name}: result does not match the problem (joints, actuators or contacts differ)")
    if result.N != x.steps and not p.resample:
        raise CtoError(
            f"{p.file.name}: result has {result.N} steps, the problem {x.steps} (resample: true interpolates it onto them)"
        )
    arrays = {
        "q": result.q,
        "v": result.v,
        "u": result.u,
        "limit_lower": result.limit_lower,
        "limit_upper": result.limit_upper,
        STEP_LENGTHS: np.diff(result.t),
        **result.extras,  # the friction model's variables by name
    }
    if p.resample:
        arrays = _resampled(arrays, result.t, x.steps)
    q = arrays["q"].copy()
    for j, dq in p.shift.items():
        q[x.joint_names.index(j)] += dq
    first, last = p.ramp_knots or (0, x.steps)
    for j, dq in p.ramp.items():
        q[x.joint_names.index(j)] += dq * np.interp(np.arange(x.steps + 1), [first, last], [0.0, 1.0])
    return arrays | {"q": q}


def _resampled(arrays: dict[str, np.ndarray], t: np.ndarray, steps: int) -> dict[str, np.ndarray]:
    """``arrays`` of a result at times ``t`` (N′+1,) on ``steps`` equal steps of its duration:
    knot arrays (last axis N′+1) at s = k/N, interval arrays (last axis N′, the value of the
    interval ending at t[k+1]) at s = k/N, k = 1..N; the step lengths T/N."""
    s = (t - t[0]) / (t[-1] - t[0])
    knots = np.linspace(0.0, 1.0, steps + 1)

    def along(a: np.ndarray, at: np.ndarray, new: np.ndarray) -> np.ndarray:
        flat = a.reshape(-1, a.shape[-1])
        return np.array([np.interp(new, at, row) for row in flat]).reshape(*a.shape[:-1], len(new))

    out = {}
    for name, a in arrays.items():
        knot_array = a.shape[-1] == len(t)
        out[name] = along(a, s, knots) if knot_array else along(a, s[1:], knots[1:])
    out[STEP_LENGTHS] = np.full(steps, (t[-1] - t[0]) / steps)
    return out


def validate_result(p: ResultParams, ctx: Context, where: Where) -> None:
    validate_passive(p, ctx, where)
    check_coordinates(p.shift, ctx.robot, where.key("shift"))
    check_coordinates(p.ramp, ctx.robot, where.key("ramp"))
    if p.ramp_knots is not None and not 0 <= p.ramp_knots[0] < p.ramp_knots[1] <= ctx.steps:
        raise where.key("ramp_knots").error(f"must be two knots 0 <= a < b <= {ctx.steps}, got {list(p.ramp_knots)}")
    if p.resample and ctx.robot.nq != ctx.robot.nv:
        raise where.key("resample").error("interpolates coordinates as numbers: not for a robot with a quaternion in q")


@dataclass(frozen=True, kw_only=True)
class SimulateParams(GuessParams):
    """Roll the plant forward from the initial state with the LCP time stepper of
    :mod:`cto.sim.step` (Stewart–Trinkle, Lemke) over the guessed time steps, under ``inputs``:

    * ``zero`` (default): u = 0, the passive motion;
    * ``gravity``: u = Bᵀ g(q_0) held over the horizon, g = RNEA(q_0, 0, 0) the generalised
      gravity force at the initial pose, clipped to each actuator's effort bound;
    * ``track``: computed-torque PD tracking of :func:`interpolate`'s default poses (initial to
      final state, finite-difference velocities): over the step from knot k,
      u = clip(Bᵀ (g(q_k) + M(q_k) (ω² (q_ref,k+1 ⊖ q_k) + 2 ω (v_ref,k+1 − v_k)))), the gains
      those of a critically damped (ζ = 1) second-order error on every coordinate scaled by the
      mass matrix, ω = TRACK_RATE / h̄ (h̄ the mean guessed step, rad/s): the error decays as
      (1 + ω t) e^{−ω t}, to 5 % in about 23 steps, slow enough for the semi-implicit stepper
      (ω h = 0.2 ≪ 2).

    The rollout fills q, v, u and every contact variable from the stepper's answer: normal and
    edge forces are its impulses / h, the sliding speed its γ, joint-stop forces its stop
    impulses / h (the transcription then sets the complementarity slacks from them). The
    initial state is the file's; a coordinate it leaves out starts where :func:`interpolate`
    starts it (0, a quaternion the identity), a velocity at 0. A step whose LCP fails ends the
    rollout: the later knots hold its last state with zero forces.

    How close this is to the NLP's answer: the stepper evaluates M, c, J at the start of each step
    and keeps the *linearised* gap φ(q_k) + h ∂φ/∂q v⁺ ≥ 0 (semi-implicit, velocity level), the
    transcription is backward Euler at the end of the step with the problem's contact condition
    (:mod:`cto.sim.replay` spells out the difference): the two trajectories differ by O(h²) per
    step in free flight and on curved or turning contacts, and agree to round-off for a flat
    body on flat ground. A passive problem therefore starts at its answer up to that difference.
    """

    inputs: Literal["zero", "gravity", "track"] = "zero"


TRACK_RATE = 0.2  # ω h̄ of the ``track`` inputs' PD gains (SimulateParams)


def simulate(x: GuessInput, p: SimulateParams) -> dict[str, np.ndarray]:
    from cto.sim.step import Simulator  # the stepper (and pinocchio's model) only when this kind is used

    if x.model is None:
        raise CtoError("the simulate guess needs the problem's physics (GuessInput.model)")
    model, robot, N = x.model, x.robot, x.steps
    sim = Simulator(model)
    reference = interpolate(x, InterpolateParams())
    q = np.zeros((robot.nq, N + 1))
    v = np.zeros((robot.nv, N + 1))
    q[:, 0] = reference["q"][:, 0]
    v[:, 0] = [x.initial.v.get(name, 0.0) for name in robot.velocity_names]
    nc, nl, d = len(model.contacts), len(model.limits), model.friction.directions
    effort = np.array([a.effort for a in model.actuators])
    out = {
        "u": np.zeros((len(effort), N)),
        "normal": np.zeros((nc, N)),
        "friction": np.zeros((d * nc, N)),
        "slip_speed": np.zeros((nc, N)),
        "limit_lower": np.zeros((nl, N)),
        "limit_upper": np.zeros((nl, N)),
    }
    omega = TRACK_RATE / float(np.mean(x.h))
    hold = np.clip(sim.B.T @ sim.gravity(q[:, 0]), -effort, effort) if p.inputs == "gravity" else None
    failed = False
    for k in range(N):
        h = float(x.h[k])
        if failed:
            q[:, k + 1], v[:, k + 1] = q[:, k], np.zeros(robot.nv)
            continue
        if p.inputs == "track":
            error = robot.difference(q[:, k], reference["q"][:, k + 1])
            accel = omega**2 * error + 2.0 * omega * (reference["v"][:, k + 1] - v[:, k])
            u = np.clip(sim.B.T @ (sim.gravity(q[:, k]) + sim.mass_matrix(q[:, k]) @ accel), -effort, effort)
        else:
            u = hold if hold is not None else np.zeros(len(effort))
        step = sim.step(q[:, k], v[:, k], u, h)
        if not step.ok:
            failed = True
            q[:, k + 1], v[:, k + 1] = q[:, k], np.zeros(robot.nv)
            continue
        q[:, k + 1], v[:, k + 1] = step.q, step.v
        out["u"][:, k] = u
        out["normal"][:, k] = step.normal / h
        out["friction"][:, k] = step.edges.reshape(-1) / h  # edge-major: row j nc + i
        out["slip_speed"][:, k] = np.clip(step.slip_speed, 0.0, model.max_sliding_speed)
        out["limit_lower"][:, k] = step.limit_lower / h
        out["limit_upper"][:, k] = step.limit_upper / h
    return {"q": q, "v": v, **out}


GUESSES.register("interpolate")(Kind(InterpolateParams, interpolate, validate_interpolate))
GUESSES.register("result")(Kind(ResultParams, from_result, validate_result))
GUESSES.register("simulate")(Kind(SimulateParams, simulate, validate_passive))
