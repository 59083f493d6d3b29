"""A problem file checked against its robot: every name resolved, every kind parsed.

``compile_problem`` (its physics through :func:`cto.model.build_model`) is the whole validation (``cto check`` runs exactly this); what it
returns is trusted by the transcription.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from itertools import pairwise
from pathlib import Path
from typing import Any

from cto.complementarity import FORMS, Form
from cto.configuration import resolve_q, resolve_v
from cto.constraints.base import CONSTRAINTS, ConstraintBuild  # the package import registers every kind
from cto.costs.base import COSTS, CostBuild  # likewise
from cto.errors import ResultFileError
from cto.guess import GUESSES, GuessBuild, InterpolateParams, SimulateParams
from cto.ipopt_options import check_ipopt_options
from cto.kinds import Kind, check_coordinates, check_velocities, parse_kind
from cto.model import JointLimit, Model, build_model, unique
from cto.passive.mimic import check_states
from cto.robot import Robot
from cto.spec import ProblemFile, Where, load_problem
from cto.spec.model import RefineSpec, StateFromResult, StateSpec
from cto.timesteps import TIME_STEPS, TimeStepBuild


@dataclass(frozen=True)
class NamedCost:
    name: str
    kind: Kind[CostBuild]
    params: Any


@dataclass(frozen=True)
class Refinement:
    """Mesh refinement (:mod:`cto.refine`): the coarser levels' steps, increasing, each fewer
    than the problem's, and the relaxation schedule of every level after the first."""

    steps: tuple[int, ...]
    schedule: tuple[float, ...]


@dataclass(frozen=True, kw_only=True)
class Problem(Model):
    """A :class:`cto.model.Model` (the physics, all that verify, the energy audit and replay
    read) with what the transcription adds: the grid, costs, constraints, the complementarity
    form and its schedule, boundary states, the guess and the solver's options."""

    steps: int
    time_step: tuple[Kind[TimeStepBuild], Any]
    costs: tuple[NamedCost, ...]
    constraints: tuple[tuple[Kind[ConstraintBuild], Any], ...]
    form: Form
    schedule: tuple[float, ...]
    initial: StateSpec
    final: StateSpec
    guess: tuple[Kind[GuessBuild], Any]
    ipopt: dict[str, Any]
    refine: Refinement | None = None
    adapt: bool = True  # complementarity.adapt: failed stages are answered (cto.solver.Adaptation)
    warm_start: bool = False  # the guess is near a solution: the first stage starts warm (cto/solver.py)
    multistart: int = 1  # solver.multistart: starts solved, the best plan kept (cto/multistart.py)
    keep_out: bool = False  # environment.bodies.keep_out: links a plan puts through a surface are kept out (cto/keep_out.py)
    touch: bool = False  # environment.bodies.contacts: auto: such links become contacts (cto/link_contacts.py)


def load(path: str | Path) -> Problem:
    """Read, validate and resolve a problem file."""
    return compile_problem(load_problem(path))


def compile_problem(pf: ProblemFile) -> Problem:
    """The problem of a file: its physics model (:func:`cto.model.build_model`), then every
    kind, state, schedule and solver option, checked in the order the file gives them.

    A passive problem (no actuators, no element whose start a guess names) whose file gives no
    ``initial_guess`` starts from its simulation (``simulate``, inputs zero: the LCP stepper's
    rollout, :mod:`cto.guess`), which already makes and breaks the contacts the plan does, so its
    default schedule skips the form's first, widest stage (the relaxed form: ε 1e-3, 0). Measured on the eight passive
    problems (bench/suite and box_drop): 3,652 iterations in all from the interpolation and the
    full schedule, 930 from the simulation and the full schedule, 772 from this (box_drop
    2,291 → 67, tall_box_tip 191 → 86, box3d_tumble 665 → 217; box3d_slide 174 → 172)."""
    model = build_model(pf)
    spec, root, robot, limits = pf.spec, pf.where(), model.robot, model.limits
    ctx = model.context(spec.horizon.steps)
    initial, final = (_state(getattr(spec, which), robot, limits, root.key(which)) for which in ("initial", "final"))
    check_states(model.passive, {"initial": initial, "final": final}, root)  # a mimic's q_f = m q_l + o

    try:
        form = FORMS.get(spec.complementarity.form)
    except KeyError as e:
        raise root.key("complementarity").key("form").error(e.args[0]) from None
    # the plan is the simulation; an element whose start the guess must name (a clutch: engaged or
    # free) leaves the choice to the file
    passive_default = spec.initial_guess is None and not model.actuators and not any(e.guesses for e in model.passive)
    if spec.complementarity.schedule is not None:
        schedule = spec.complementarity.schedule
    else:
        schedule = form.default_schedule[1:] if passive_default else form.default_schedule
    form.check_schedule(schedule, root.key("complementarity").key("schedule"))

    costs = []
    for raw in spec.costs:
        kind, params = parse_kind(COSTS, raw, ctx)
        costs.append(NamedCost(params.name or raw.kind, kind, params))
    unique([c.name for c in costs], root.key("costs"), "cost name", " (set 'name' to tell them apart)")
    constraints = tuple(parse_kind(CONSTRAINTS, raw, ctx) for raw in spec.constraints)
    wrap = _wrap(constraints, root.key("constraints"))
    time_step = parse_kind(TIME_STEPS, spec.horizon.time_step, ctx)
    if passive_default:
        guess = (GUESSES.get("simulate"), SimulateParams())
    elif spec.initial_guess is None:
        guess = (GUESSES.get("interpolate"), InterpolateParams())
    else:
        guess = parse_kind(GUESSES, spec.initial_guess, ctx)
    check_ipopt_options(spec.solver.ipopt, root.key("solver").key("ipopt"))
    refine = _refinement(spec.solver.refine, spec.horizon.steps, form, schedule, root.key("solver").key("refine"))
    if spec.environment.bodies.contacts == "auto" and (spec.solver.refine is not None or spec.solver.multistart > 1):
        which = "refine" if spec.solver.refine is not None else "multistart"
        raise root.key("environment").key("bodies").key("contacts").error(
            f"auto cannot be combined with solver.{which} (the added contacts change the NLP); give the links as contacts (geometry: link)"
        )
    if spec.solver.multistart > 1 and spec.solver.refine is not None:
        raise root.key("solver").key("multistart").error("cannot be combined with solver.refine (a refined solve builds its own guesses); drop one of them")

    return Problem(
        **{f.name: getattr(model, f.name) for f in fields(Model) if f.name != "wrap"},
        wrap=wrap,
        steps=spec.horizon.steps,
        time_step=time_step,
        costs=tuple(costs),
        constraints=constraints,
        form=form,
        schedule=tuple(float(s) for s in schedule),
        initial=initial,
        final=final,
        guess=guess,
        ipopt=dict(spec.solver.ipopt),
        refine=refine,
        adapt=spec.complementarity.adapt,
        warm_start=spec.solver.warm_start,
        multistart=spec.solver.multistart,
        keep_out=spec.environment.bodies.keep_out,
        touch=spec.environment.bodies.contacts == "auto",
    )


def _wrap(constraints: tuple[tuple[Kind[ConstraintBuild], Any], ...], where: Where) -> tuple[tuple[str, str], ...]:
    """``Model.wrap``: the (element, predecessor) pairs of every constraint that closes a half gait
    on its mirror (its parameters' ``passive_wrap()``, the symmetric kind's ``passive_pairs``); an
    element given two predecessors is an error at the second constraint."""
    out: dict[str, str] = {}
    for i, (_, params) in enumerate(constraints):
        for element, before in getattr(params, "passive_wrap", tuple)():
            if element in out:
                raise (
                    where.index(i)
                    .key("passive_pairs")
                    .error(f"{element!r} is already mirrored by an earlier constraint")
                )
            out[element] = before
    return tuple(out.items())


def _refinement(
    spec: RefineSpec | None, steps: int, form: Form, schedule: tuple[float, ...], where: Where
) -> Refinement | None:
    if spec is None:
        return None
    at = where.key("steps")
    for i, (a, b) in enumerate(pairwise(spec.steps)):
        if b <= a:
            raise at.index(i + 1).error(f"the levels must increase, got {b} after {a}")
    if spec.steps[-1] >= steps:
        raise at.index(len(spec.steps) - 1).error(
            f"a level must have fewer steps than horizon.steps ({steps}), got {spec.steps[-1]}"
        )
    default = form.refine_schedule if form.refine_schedule is not None else schedule[-1:]
    fine = default if spec.schedule is None else spec.schedule
    form.check_schedule(fine, where.key("schedule"))
    return Refinement(spec.steps, tuple(float(s) for s in fine))


def _state(state: StateSpec, robot: Robot, limits: tuple[JointLimit, ...], where: Where) -> StateSpec:
    """``state`` with its q in numbers by coordinate name (:func:`cto.configuration.resolve_q`),
    over the state its ``result`` takes from a result file, if any (:func:`_from_result`)."""
    q0, v0 = ({}, {}) if state.result is None else _from_result(state.result, robot, where.key("result"))
    q = q0 | resolve_q(robot, state.q, where.key("q"))
    v = v0 | resolve_v(robot, state.v, where.key("v"))
    for lim in limits:
        if lim.joint in q and not lim.lower <= q[lim.joint] <= lim.upper:
            raise (
                where.key("q")
                .key(lim.joint)
                .error(
                    f"impossible bounds: {q[lim.joint]:g} lies outside the joint limits [{lim.lower:g}, {lim.upper:g}]"
                )
            )
    return StateSpec(q=q, v=v)


def _from_result(spec: StateFromResult, robot: Robot, where: Where) -> tuple[dict[str, float], dict[str, float]]:
    """q and v by name at knot ``spec.knot`` of a result of the same robot, shifted, less the free names."""
    from cto.io import read_record  # result files are read only when a state names one

    check_coordinates(spec.shift, robot, where.key("shift"))
    check_coordinates(spec.free.q, robot, where.key("free").key("q"))
    check_velocities(spec.free.v, robot, where.key("free").key("v"))
    try:
        result = read_record(spec.file).result
    except ResultFileError as e:
        raise where.key("file").error(str(e)) from None
    if (result.joint_names, result.velocity_names) != (robot.coordinate_names, robot.velocity_names):
        raise where.key("file").error(
            f"{spec.file.name} is a result of another robot (its coordinates: {', '.join(result.joint_names)})"
        )
    if not -result.N - 1 <= spec.knot <= result.N:
        raise where.key("knot").error(f"must be a knot of the result, -{result.N + 1}..{result.N}, got {spec.knot}")
    q = {n: float(x) + spec.shift.get(n, 0.0) for n, x in zip(result.joint_names, result.q[:, spec.knot])}
    v = {n: float(x) for n, x in zip(result.velocity_names, result.v[:, spec.knot])}
    return (
        {n: x for n, x in q.items() if n not in spec.free.q},
        {n: x for n, x in v.items() if n not in spec.free.v},
    )
