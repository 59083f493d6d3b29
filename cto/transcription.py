"""Direct transcription of a contact problem into one CasADi NLP (eqs. 6–19).

Per interval k = 1..N (ending at knot k), with the integrator's step velocity w_k and
evaluation point (q_e, v_e) (:mod:`cto.integrators`; backward Euler: w = v_k, (q_e, v_e) = (q_k, v_k)):
  q_k − integrate(q_{k−1}, h_k w_k) = 0
  h_k [RNEA(q_e, v_e, (v_k − v_{k−1})/h_k) − B u_k − Σ_c (λ_n j̄_c + J_cᵀ f_t,c) − τ_limits − τ_p] = 0   (eq. 7)
  α = G(q_k, w_k, λ_k) with α ≥ 0, and 0 ≤ α ⊥ H ≥ 0 relaxed by the chosen form (eqs. 8–19, 26–29)
where the normal gap G and direction j̄ come from the contact condition
(:mod:`cto.contacts.conditions`) and friction f_t acts through the contact point's Jacobian.
The passive elements' τ_p is evaluated at (q_e, v_e), and their pairs (a tendon's) join the
others (:mod:`cto.passive`).
The per-interval pieces are one CasADi Function mapped over all intervals, so building is
fast and the graph stays small. Variables are scaled (forces by m g, inputs by their limits,
h by its guess) and the dynamics rows are divided by m g h, so Ipopt sees O(1) numbers.
The complementarity relaxation bounds the product of the *scaled* factors by ε.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any, TypeVar

import casadi as ca
import numpy as np

from cto.configuration import rotations
from cto.complementarity import Rows as ComplementarityRows
from cto.constraints.base import CONSTRAINTS, ConstraintRows
from cto.contacts.base import ContactFrame
from cto.contacts.conditions import NormalStep
from cto.costs.base import CostTerm
from cto.errors import CtoError, SpecError
from cto.friction import Pair
from cto.nlp import Layout, Nlp, RowGroup, RowLayout, Vars, set_time_steps
from cto.passive import symbolic as passive
from cto.problem import Problem
from cto.robot import Robot
from cto.spec.parse import Where
from cto.symbolic import Kinematics, integrate, rnea
from cto.symbolic.configuration import coordinate_residuals
from cto.timesteps import TimeGrid

T = TypeVar("T")


def _kind_name(kind: object) -> str:
    """The registered name of a constraint kind (its ``kind:`` in the file)."""
    return next((name for name in CONSTRAINTS if CONSTRAINTS.get(name) is kind), "constraint")


@dataclass(frozen=True)
class _Blocks:
    """The transcription's own decision variables, physical values: the time grid, q (nq, N+1),
    v (nv, N+1), u (nu, N), the friction model's contact variables by name (nc m, N), the joint
    limits' forces (nl, N) each side, and the passive elements' variables by block name."""

    grid: TimeGrid
    q: ca.SX
    v: ca.SX
    u: ca.SX
    contact: dict[str, ca.SX]
    limit_lower: ca.SX
    limit_upper: ca.SX
    passive: dict[str, ca.SX]


@dataclass(frozen=True)
class _Intervals:
    """The interval Function mapped over all N intervals (each (rows, N)): integration and
    dynamics residuals, the complementarity pairs' G and H with their slacks α = G and scales
    (pairs,), and per contact its normal rate j̄·w (m/s) and touching point (3 rows, m)."""

    integration: ca.SX
    dynamics: ca.SX
    G: ca.SX
    H: ca.SX
    alpha: ca.SX
    g_scale: np.ndarray
    h_scale: np.ndarray
    normal_velocity: ca.SX
    contact_position: ca.SX


def transcribe(problem: Problem) -> Nlp:
    """Build the NLP of ``problem`` (decision variables, objective, constraints, bounds, guess)."""
    start = time.perf_counter()
    force_scale = problem.robot.total_mass * max(float(np.linalg.norm(problem.gravity)), 9.81)
    layout = Layout()
    blocks = _variables(problem, layout, force_scale)
    intervals = _intervals(problem, layout, blocks, force_scale)
    p = ca.SX.sym(problem.form.parameter)
    comp = _complementarity_form(problem, intervals, p)
    switch, switch_change = passive.switch_rows(problem, problem.initial, blocks.q, blocks.passive, unit_scales(force_scale))
    costs, constraints = _kinds(problem, _trajectory(problem, layout, blocks, intervals))
    rows = _rows(problem, blocks, intervals, comp, switch, constraints, costs)
    cost_terms = ca.vertcat(*[b.value for b in costs]) if costs else ca.SX(0, 1)
    w = layout.symbols
    time_steps = ca.Function("h", [w], [blocks.grid.h])
    n_pairs = len(intervals.g_scale)
    g, lbg, ubg = rows.stacked()
    nlp = Nlp(
        layout=layout,
        x=w,
        p=p,
        f=ca.sum1(cost_terms) + comp.objective if costs else comp.objective,
        g=g,
        lbg=lbg,
        ubg=ubg,
        lbx=layout.lower(),
        ubx=layout.upper(),
        x0=_start(problem, layout, blocks.grid, intervals, time_steps),
        cost_terms=ca.Function("costs", [w], [cost_terms]),
        complementarity=ca.Function("complementarity", [w], [ca.vec(intervals.alpha * intervals.H)]),
        outputs=_outputs_function(problem),
        time_steps=time_steps,
        form=problem.form,
        switches=ca.Function("switches", [w], [switch_change]),
        pair_index=np.column_stack([_variable_index(ca.vec(intervals.alpha), w), _variable_index(ca.vec(intervals.H), w)]),
        cost_names=[c.name for c in problem.costs],
        row_groups=rows.groups,
    )
    nlp.sizes = {
        "variables": layout.size,
        "constraints": rows.size,
        "equalities": int(np.sum(lbg == ubg)),
        "complementarity_pairs": n_pairs * problem.steps,
        "steps": problem.steps,
    }
    nlp.build_time = time.perf_counter() - start
    return nlp


def _variables(problem: Problem, layout: Layout, force_scale: float) -> _Blocks:
    """Create the transcription's own blocks in ``layout``, in their order in x: the time-step
    kind's, q, v, u (scaled by the efforts), the contact variables and the limit forces (forces
    by m g = ``force_scale``, N), the passive elements'; the boundary states become bounds."""
    robot, N, nc, nl = problem.robot, problem.steps, len(problem.contacts), len(problem.limits)
    ts_kind, ts_params = problem.time_step
    grid = ts_kind.build(layout, N, ts_params)
    q = layout.add("q", robot.nq, N + 1)
    v = layout.add("v", robot.nv, N + 1)
    effort = np.array([a.effort for a in problem.actuators])
    u = layout.add("u", len(problem.actuators), N, lower=-effort[:, None], upper=effort[:, None], scale=effort)
    contact = {}
    for var in problem.friction.variables:
        bounds = {"lower": var.lower, "upper": problem.max_sliding_speed if var.upper is None else var.upper}
        scale = force_scale if var.is_force else 1.0
        contact[var.name] = ca.vertcat(*[layout.add(block, nc, N, scale=scale, **bounds) for block in var.blocks])
    limit_lower = layout.add("limit_lower", nl, N, lower=0.0, scale=force_scale)
    limit_upper = layout.add("limit_upper", nl, N, lower=0.0, scale=force_scale)
    passive_blocks = {  # the passive elements' variables (a tendon's tension), one block each
        name: layout.add(name, var.rows, N, lower=var.lower, upper=var.upper, scale=force_scale if var.is_force else 1.0)
        for name, var in passive.variables(problem)
    }
    _boundary_bounds(problem, layout)
    return _Blocks(grid, q, v, u, contact, limit_lower, limit_upper, passive_blocks)


def _intervals(problem: Problem, layout: Layout, blocks: _Blocks, force_scale: float) -> _Intervals:
    """The interval Function (:func:`_knot_function`) mapped over the N intervals, and the slack
    block α (pairs, N) that the complementarity pairs need (scaled by each G's unit)."""
    b, N = blocks, problem.steps
    knot, g_scale, h_scale = _knot_function(problem, force_scale, float(np.mean(b.grid.guess)))
    alpha = layout.add("slack", len(g_scale), N, lower=0.0, scale=g_scale)
    integration, dynamics, G, H, normal_velocity, contact_position = knot.map(N)(
        b.q[:, :-1], b.v[:, :-1], b.q[:, 1:], b.v[:, 1:], b.u, b.grid.h, *b.contact.values(), b.limit_lower, b.limit_upper,
        *b.passive.values(),
    )
    return _Intervals(integration, dynamics, G, H, alpha, g_scale, h_scale, normal_velocity, contact_position)


def _complementarity_form(problem: Problem, intervals: _Intervals, p: ca.SX) -> ComplementarityRows:
    """The form's rows and objective term over the pairs' *scaled* factors α/s_G and H/s_H, at
    the relaxation parameter ``p`` (ε)."""
    N = problem.steps
    scaled_alpha = intervals.alpha / ca.DM(np.tile(intervals.g_scale[:, None], (1, N)))
    scaled_H = intervals.H / ca.DM(np.tile(intervals.h_scale[:, None], (1, N)))
    return problem.form.rows(scaled_alpha, scaled_H, p)


def _trajectory(problem: Problem, layout: Layout, blocks: _Blocks, intervals: _Intervals) -> Vars:
    """The symbolic trajectory that the cost and constraint kinds are built against."""
    return Vars(
        blocks.q, blocks.v, blocks.u, blocks.grid.h, blocks.contact, intervals.normal_velocity, intervals.contact_position,
        problem.robot.coordinate_names, problem.actuator_names, problem.contact_names, layout, problem.robot,
        problem.gravity, contacts=problem.contacts, friction=problem.friction, surfaces=problem.surfaces,
    )


def _kinds(problem: Problem, trajectory: Vars) -> tuple[list[CostTerm], list[ConstraintRows]]:
    """Each cost and constraint entry built against ``trajectory`` with its entry's name, under
    which the transcription creates what the kind declares (:meth:`Vars.declare`): a cost's
    name, ``constraint_<i>``. What a kind refuses is reported at its entry in the file."""
    root = problem.file.where()
    costs = [
        _at(root.key("costs").index(i), c.kind.build, replace(trajectory, entry=c.name), c.params)
        for i, c in enumerate(problem.costs)
    ]
    constraints = [
        _at(root.key("constraints").index(i), kind.build, replace(trajectory, entry=f"constraint_{i}"), params)
        for i, (kind, params) in enumerate(problem.constraints)
    ]
    return costs, constraints


def _rows(
    problem: Problem,
    blocks: _Blocks,
    intervals: _Intervals,
    comp: ComplementarityRows,
    switch: ca.SX,
    constraints: list[ConstraintRows],
    costs: list[CostTerm],
) -> RowLayout:
    """Every row of g under its group's name: the transcription's (:class:`RowGroup`, in that
    order), then each constraint entry's ``constraints[i] <kind>`` and each row-adding cost's
    ``costs.<name>``."""
    rows = RowLayout()
    rows.add(RowGroup.INTEGRATION, intervals.integration, 0.0, 0.0)
    rows.add(RowGroup.DYNAMICS, intervals.dynamics, 0.0, 0.0)
    rows.add(RowGroup.SLACK, intervals.alpha - intervals.G, 0.0, 0.0)
    rows.add(RowGroup.FORM, comp.g, comp.lbg, comp.ubg)
    rows.add(RowGroup.INITIAL_GAP, _gaps(problem)(blocks.q[:, 0]), 0.0, np.inf)
    rows.add(RowGroup.TIME_STEPS, blocks.grid.g, blocks.grid.lbg, blocks.grid.ubg)
    rows.add(RowGroup.CLOSURE, *passive.closure_rows(problem, problem.initial, blocks.q, blocks.v))
    rows.add(RowGroup.SWITCH, switch, 0.0, 0.0)  # the solver sets these bounds at each stage
    rows.add(RowGroup.BOUNDARY, *_boundary_rows(problem, blocks.q))
    for i, ((kind, _), r) in enumerate(zip(problem.constraints, constraints, strict=True)):
        rows.add(f"constraints[{i}] {_kind_name(kind)}", r.g, r.lbg, r.ubg)
    for c, term in zip(problem.costs, costs, strict=True):
        if term.rows is not None:
            rows.add(f"costs.{c.name}", term.rows.g, term.rows.lbg, term.rows.ubg)
    return rows


def _start(problem: Problem, layout: Layout, grid: TimeGrid, intervals: _Intervals, time_steps: ca.Function) -> np.ndarray:
    """The scaled start vector: the guess kind's values (:func:`_initial_guess`) with every
    slack at its G there, clipped at 0 (α ≥ 0)."""
    x0 = _initial_guess(problem, layout, grid.guess, time_steps)
    G_of_w = ca.Function("G", [layout.symbols], [intervals.G])
    guessed = layout.unpack(x0)
    guessed["slack"] = np.maximum(np.array(G_of_w(x0)), 0.0)
    return layout.pack(guessed, x0)


def _knot_function(problem: Problem, force_scale: float, h_nominal: float) -> tuple[ca.Function, np.ndarray, np.ndarray]:
    """The residuals, complementarity G and H of one interval, and each contact's normal rate
    j̄·w (m/s; the normal force's power is λ j̄·w) and touching point (3 per contact, m) at the
    interval's end, as a CasADi Function."""
    robot, model = problem.robot, problem.friction
    n, nu, nl = robot.nv, len(problem.actuators), len(problem.limits)
    sizes = {"q_prev": robot.nq, "v_prev": n, "q": robot.nq, "v": n}
    qp, vp, qk, vk = (ca.SX.sym(s, size) for s, size in sizes.items())
    plus = lambda q, dv: integrate(q, dv, robot)  # q ⊕ dv of this robot
    uk = ca.SX.sym("u", nu)
    hk = ca.SX.sym("h")
    cv = _contact_symbols(problem)
    lo, hi = ca.SX.sym("limit_lower", nl), ca.SX.sym("limit_upper", nl)
    ps = passive.symbols(problem)

    # Contacts are evaluated at the end of the step, moving with the integrator's step
    # velocity w (a symbol here, substituted below): Δ = h w, and every force works through Δ.
    w = ca.SX.sym("w", n)
    w_of_step = problem.integrator.step_velocity(vp, vk)
    delta = hk * w
    q_eval, v_eval = problem.integrator.evaluation(qp, vp, qk, vk, hk, plus)
    condition = problem.condition
    kin = Kinematics(robot, qk, w)
    kin_prev = Kinematics(robot, qp, ca.SX.zeros(n))
    # J_n at the midpoint: a velocity symbol of its own, so the gradient does not differentiate q_m(w)
    w_mid = ca.SX.sym("w_mid", n)
    kin_mid = Kinematics(robot, plus(qp, 0.5 * delta), w_mid) if condition.needs_midpoint else None
    tau_contact = ca.SX.zeros(n)
    normal_velocity, position = [], []
    pairs: list[Pair] = []
    for i, c in enumerate(problem.contacts):
        frame = c.geometry.frame(kin, c.spec, c.surface)
        x_i = _of_contact(problem, cv, i)
        lam = x_i["normal"]
        tangential_W = model.force(frame.normal, frame.tangent_hint, x_i) - lam * frame.normal
        step = NormalStep(
            phi_prev=c.geometry.frame(kin_prev, c.spec, c.surface).phi,
            phi=frame.phi,
            jn=_normal_jacobian(frame, w),
            jn_mid=None if kin_mid is None else _normal_jacobian(c.geometry.frame(kin_mid, c.spec, c.surface), w_mid),
            delta=delta,
            mask=c.chain,
        )
        direction = condition.direction(step)
        tau_contact += ca.gradient(ca.dot(frame.rel_velocity, tangential_W), w) + lam * direction
        normal_velocity.append(ca.dot(direction, w))
        position.append(frame.point)
        slip = model.slip(frame.normal, frame.tangent_hint, frame.rel_velocity)
        pairs += model.pairs(slip, x_i, c.spec.friction, condition.gap(step))
    tau_limits = ca.SX.zeros(n)
    for i, lim in enumerate(problem.limits):
        j = robot.joints[robot.joint_index[lim.joint]]  # one-DOF: one coordinate, one velocity
        tau_limits[j.idx_v] += lo[i] - hi[i]
        pairs += [
            Pair("lower", qk[j.idx_q] - lim.lower, lo[i], ("position", "force")),
            Pair("upper", lim.upper - qk[j.idx_q], hi[i], ("position", "force")),
        ]

    tau_passive, passive_pairs = passive.interval_terms(problem, q_eval, v_eval, ps)
    pairs += passive_pairs
    B = ca.DM(robot.actuation_matrix(problem.actuator_names))
    kin_eval = Kinematics(robot, q_eval, v_eval)
    momentum = hk * (rnea(kin_eval, (vk - vp) / hk, problem.gravity) - B @ uk - tau_contact - tau_limits - tau_passive)
    integ = qk - plus(qp, hk * w)
    G = ca.vertcat(*[pr.G for pr in pairs]) if pairs else ca.SX(0, 1)
    H = ca.vertcat(*[pr.H for pr in pairs]) if pairs else ca.SX(0, 1)
    unit_scale = unit_scales(force_scale)
    g_scale = np.array([unit_scale[pr.units[0]] for pr in pairs])
    h_scale = np.array([unit_scale[pr.units[1]] for pr in pairs])
    outputs = [
        integ,
        momentum / (force_scale * h_nominal),
        G,
        H,
        ca.vertcat(*normal_velocity) if normal_velocity else ca.SX(0, 1),
        ca.vertcat(*position) if position else ca.SX(0, 1),
    ]
    outputs = ca.substitute(outputs, [w], [w_of_step])
    fn = ca.Function("interval", [qp, vp, qk, vk, uk, hk, *cv.values(), lo, hi, *ps.values()], outputs, {"cse": True})
    return fn, g_scale, h_scale


def unit_scales(force_scale: float) -> dict[str, float]:
    """The scale of each kind of quantity (:class:`cto.friction.Pair`'s units) in the
    relaxation: a pair's scaled factors' product is bounded by ε, a switch product's |l Δ|/ℓ
    too. A clutch's (:mod:`cto.passive.clutch`, where the two are measured): 'engagement' c,
    c (1 − c) ≤ 25 ε, free in [0, 1] at the default first stage ε = 1e-2; 'deflection' l (m or
    rad), |l Δc| ≤ 0.1 ε per knot."""
    return {"distance": 0.1, "force": force_scale, "speed": 1.0, "position": 1.0, "engagement": 5.0, "deflection": 0.1}


def _normal_jacobian(frame: ContactFrame, w: ca.SX) -> ca.SX:
    """J_n = nᵀ J_rel (nv,): the gradient of the normal relative speed n·v_rel in the velocity ``w``."""
    return ca.gradient(ca.dot(frame.normal, frame.rel_velocity), w)


def _variable_index(expr: ca.SX, w: ca.SX) -> np.ndarray:
    """For an expression whose rows are each one scaled decision variable: that variable's index."""
    J = ca.jacobian(expr, w).sparsity()
    rows, cols = np.array(J.get_triplet())
    if len(rows) != expr.shape[0] or len(set(rows)) != len(rows):
        raise AssertionError("every complementarity H must be a single decision variable")
    return cols[np.argsort(rows)]


def _gaps(problem: Problem) -> ca.Function:
    """φ of every contact at a configuration (used for the initial knot)."""
    robot = problem.robot
    q = ca.SX.sym("q", robot.nq)
    kin = Kinematics(robot, q, ca.SX.zeros(robot.nv))
    phis = [c.geometry.frame(kin, c.spec, c.surface).phi for c in problem.contacts]
    return ca.Function("gaps", [q], [ca.vertcat(*phis) if phis else ca.SX(0, 1)])


def _contact_symbols(problem: Problem) -> dict[str, ca.SX]:
    """One symbol column per friction-model variable: entry j of contact i in row j nc + i."""
    nc = len(problem.contacts)
    return {var.name: ca.SX.sym(var.name, nc * var.rows) for var in problem.friction.variables}


def _of_contact(problem: Problem, symbols: dict[str, ca.SX], i: int) -> dict[str, ca.SX]:
    """Contact i's entries of :func:`_contact_symbols` (a scalar where a variable has one row)."""
    nc = len(problem.contacts)
    out = {}
    for var in problem.friction.variables:
        rows = symbols[var.name][i :: nc]
        out[var.name] = rows[0] if var.rows == 1 else rows
    return out


def _outputs_function(problem: Problem) -> ca.Function:
    """Per knot and contact: gap φ (1), slip coordinates s and tangential force coordinates
    f_t (m each, the friction model's basis), the tangential relative velocity (3), the force on
    the link and the touching point (3 each), all world coordinates."""
    robot, model = problem.robot, problem.friction
    m = model.dimension
    q, v = ca.SX.sym("q", robot.nq), ca.SX.sym("v", robot.nv)
    cv = _contact_symbols(problem)
    kin = Kinematics(robot, q, v)
    phi, slip, slip_velocity, tangential, force, point = [], [], [], [], [], []
    for i, c in enumerate(problem.contacts):
        frame = c.geometry.frame(kin, c.spec, c.surface)
        x_i = _of_contact(problem, cv, i)
        s = model.slip(frame.normal, frame.tangent_hint, frame.rel_velocity)
        phi.append(frame.phi)
        slip.append(ca.vertcat(*s))
        slip_velocity.append(frame.rel_velocity - ca.dot(frame.rel_velocity, frame.normal) * frame.normal)
        tangential.append(ca.vertcat(*model.tangential(x_i["friction"])))
        force.append(model.force(frame.normal, frame.tangent_hint, x_i))
        point.append(frame.point)
    cat = lambda xs, rows: ca.horzcat(*xs) if xs else ca.SX(rows, 0)
    names = ["gap", "slip", "slip_velocity", "tangential", "force", "point"]
    return ca.Function(
        "outputs",
        [q, v, *cv.values()],
        [cat(phi, 1), cat(slip, m), cat(slip_velocity, 3), cat(tangential, m), cat(force, 3), cat(point, 3)],
        ["q", "v", *cv.keys()],
        names,
    )


def _boundary_bounds(problem: Problem, layout: Layout) -> None:
    """Initial and final states given in the file are fixed through variable bounds, except a
    final quaternion (:func:`_boundary_rows`)."""
    N, robot = problem.steps, problem.robot
    index = {"q": robot.coordinate_index, "v": robot.velocity_index}
    for block in ("q", "v"):
        b = layout.blocks[block]
        lower = np.full((b.rows, b.cols), -np.inf)
        upper = np.full((b.rows, b.cols), np.inf)
        for state, k in ((problem.initial, 0), (problem.final, N)):
            for name, value in getattr(state, block).items():
                if k == N and block == "q" and name in _rotation_coordinates(robot):
                    continue
                lower[index[block][name], k] = upper[index[block][name], k] = value
        layout.set_bounds(block, lower, upper)


def _rotation_coordinates(robot: Robot) -> set[str]:
    return {name for _, names in rotations(robot) for name in names}


def _boundary_rows(problem: Problem, q: ca.SX) -> tuple[ca.SX, np.ndarray, np.ndarray]:
    """Rows of the boundary quaternions (none for a robot of one-DOF joints). A final one is held
    by its rotation vector (:func:`cto.symbolic.configuration.coordinate_residuals`): bounds on its
    four components would be four rows on three degrees of freedom, since every knot after the
    first inherits |q| = 1 from the integrate rows. An initial one left free needs |q|² = 1."""
    robot = problem.robot
    rotation = _rotation_coordinates(robot)
    final = {name: value for name, value in problem.final.q.items() if name in rotation}
    exprs, values = coordinate_residuals(robot, q[:, -1], final)
    for joint, names in rotations(robot):
        if names[0] not in problem.initial.q:
            exprs.append(ca.sumsqr(q[joint.rotation_slice, 0]))
            values.append(1.0)
    g = ca.vertcat(*exprs) if exprs else ca.SX(0, 1)
    return g, np.array(values), np.array(values)


def _at(where: Where, build: Callable[..., T], *args: Any) -> T:
    """``build(*args)``; what a kind refuses only once it sees the NLP is reported at its entry."""
    try:
        return build(*args)
    except SpecError:
        raise
    except CtoError as e:
        raise where.error(str(e)) from None


def _initial_guess(problem: Problem, layout: Layout, h_guess: np.ndarray, time_steps: ca.Function) -> np.ndarray:
    """The scaled start vector of the guess kind's blocks; ``time_steps`` in its answer (N,)
    set the time-step variables (:func:`set_time_steps`), other blocks keep their defaults."""
    from cto.guess import STEP_LENGTHS, GuessInput, guess_values

    kind, params = problem.guess
    where = problem.file.where().key("initial_guess")
    given = GuessInput(
        joint_names=problem.robot.coordinate_names,
        actuator_names=problem.actuator_names,
        contact_names=problem.contact_names,
        steps=problem.steps,
        h=h_guess,
        initial=problem.initial,
        final=problem.final,
        robot=problem.robot,
        passive=problem.passive,
        model=problem,
    )
    values = _at(where, guess_values, kind, given, params)  # e.g. a result file that does not fit
    steps = values.pop(STEP_LENGTHS, None)
    for var in problem.friction.variables:  # a result holds a variable's entries stacked
        if var.name in values and var.rows > 1:
            stacked = np.asarray(values.pop(var.name))
            values |= dict(zip(var.blocks, np.split(stacked, var.rows) if stacked.ndim else [stacked] * var.rows))
    blocks = {k: val for k, val in values.items() if k in layout.blocks}
    for name, value in blocks.items():
        b = layout.blocks[name]
        try:
            np.broadcast_to(value, (b.rows, b.cols))
        except ValueError:
            raise where.error(
                f"the guess's {name!r} has shape {np.shape(value)}, the problem's is ({b.rows}, {b.cols}) "
                "(a result must come from the same joints, actuators, contacts and joint limits)"
            ) from None
    x0 = layout.pack(blocks)
    return x0 if steps is None else set_time_steps(time_steps, x0, np.asarray(steps, dtype=float))
