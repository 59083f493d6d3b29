"""The passive elements' CasADi terms for the transcription: their symbols, the generalized
forces and pairs of one interval (eq. 7), the closure rows at the knots and the switch products,
each evaluated at a :class:`cto.passive.symbolic_at.SymbolicAt`.
"""

from __future__ import annotations

from typing import Any

import casadi as ca

from cto.friction import Pair, Variable
from cto.model import Model
from cto.passive.base import block_name
from cto.passive.element import Element
from cto.passive.symbolic_at import SymbolicAt
from cto.spec.model import StateSpec


def symbols(problem: Model) -> dict[str, ca.SX]:
    """One symbol column (rows,) per element variable, by its block name."""
    return {block_name(e, var): ca.SX.sym(block_name(e, var), var.rows) for e in problem.passive for var in e.variables}


def variables(problem: Model) -> list[tuple[str, Variable]]:
    """(block name, variable) of every element variable, in :func:`symbols`' order."""
    return [(block_name(e, var), var) for e in problem.passive for var in e.variables]


def closure_rows(problem: Model, initial: StateSpec, q: ca.SX, v: ca.SX) -> tuple[ca.SX, float, float]:
    """The ``bilateral`` elements' equalities g(q_k) = 0 (m) at knots 1..N of q (nq, N+1), and
    at knot 0 g(q_0) = 0 and, for a ``linear`` element, G v_0 = 0 (m/s; v (nv, N+1)): with G
    constant the scheme keeps G v_k = (g(q_k) − g(q_{k−1}))/h = 0 at knots 1..N, and the start
    must move along the coupling too. A curved closure (a four-bar) keeps G(q_k) v_k = O(h)
    only, so asking G(q_0) v_0 = 0 exactly of a gait whose start repeats its end would
    overconstrain it: it gets no rate row. A knot-0 row that the given values of ``initial`` (the
    boundary state) make a number is left out: a row without variables would leave Ipopt a rank-deficient
    Jacobian (q_0 given whole keeps no g(q_0) row)."""
    robot = problem.robot
    bilateral = [e for e in problem.passive if e.stepper == "bilateral"]
    if not bilateral:
        return ca.SX(0, 1), 0.0, 0.0
    qs, vs = ca.SX.sym("q", robot.nq), ca.SX.sym("v", robot.nv)
    at = SymbolicAt(robot, qs, ca.SX.zeros(robot.nv))
    parts = [e.closure(at) for e in bilateral]
    g = ca.Function("closure", [qs], [ca.vertcat(*[r for gs, _ in parts for r in gs])])
    rates = [
        ca.mtimes(ca.reshape(row, 1, robot.nv), vs) for e, (_, rows) in zip(bilateral, parts) if e.linear for row in rows
    ]
    g_dot = ca.Function("closure_rate", [qs, vs], [ca.vertcat(*rates)])
    q0, v0 = ca.SX(q[:, 0]), ca.SX(v[:, 0])
    for name, value in initial.q.items():
        q0[robot.coordinate_index[name]] = value
    for name, value in initial.v.items():
        v0[robot.velocity_index[name]] = value
    first = ca.vertcat(g(q0), g_dot(q0, v0))
    free = ca.vertcat(q[:, 0], v[:, 0])
    kept = [first[i] for i in range(first.shape[0]) if ca.depends_on(first[i], free)]
    return ca.vertcat(*kept, ca.vec(g.map(q.shape[1] - 1)(q[:, 1:]))), 0.0, 0.0


def interval_terms(problem: Model, q_eval: ca.SX, v_eval: ca.SX, syms: dict[str, ca.SX]) -> tuple[ca.SX, list[Pair]]:
    """Σ τ_p (nv,) of every element at (q_e, v_e) and their complementarity pairs."""
    tau = ca.SX.zeros(problem.robot.nv)
    pairs: list[Pair] = []
    if not problem.passive:
        return tau, pairs
    at = SymbolicAt(problem.robot, q_eval, v_eval)
    for e in problem.passive:
        x = {var.name: syms[block_name(e, var)] for var in e.variables}
        f = e.forces(at, x)
        tau += f.elastic + f.damping
        pairs += e.pairs(at, x)
    return tau, pairs


def switch_rows(
    problem: Model, initial: StateSpec, q: ca.SX, blocks: dict[str, ca.SX], scale: dict[str, float]
) -> tuple[ca.SX, ca.SX]:
    """The switch products of every element (:class:`cto.passive.element.Switch`, a clutch's
    l(q_k) (c_{k+1} − c_k) = 0) at knots 1..N−1 of q (nq, N+1) between the intervals whose
    variables are columns k−1 and k of ``blocks`` (by block name, (rows, N) each), and at knot 0
    for the elements with an initial state or a mirror predecessor (the wrap of a half gait,
    :func:`_before_first`): the rows l Δ / ℓ (ℓ = ``scale`` of the deflection's
    unit) and the changes Δ, one per row. Both (0, 1) without any."""
    N = q.shape[1] - 1
    robot = problem.robot
    qs = ca.SX.sym("q", robot.nq)
    at = SymbolicAt(robot, qs, ca.SX.zeros(robot.nv))
    rows, changes = [], []
    given = initial.q
    if set(robot.coordinate_names) <= set(given):  # a number: a row l(q_0) Δ with l(q_0) = 0 is 0 = 0
        q0 = ca.DM([given[name] for name in robot.coordinate_names])
    else:
        q0 = q[:, 0]
    for e in problem.passive:
        if not e.variables:
            continue
        before = {var.name: ca.SX.sym(f"{var.name}_before", var.rows) for var in e.variables}
        after = {var.name: ca.SX.sym(f"{var.name}_after", var.rows) for var in e.variables}
        switches = e.switches(at, before, after)
        if not switches:
            continue
        fn = ca.Function(
            "switch",
            [qs, *before.values(), *after.values()],
            [
                ca.vertcat(*[s.deflection * s.change / scale[s.unit] for s in switches]),
                ca.vertcat(*[s.change for s in switches]),
            ],
        )
        x = [blocks[block_name(e, var)] for var in e.variables]
        if N > 1:
            r, d = fn.map(N - 1)(q[:, 1:N], *[b[:, : N - 1] for b in x], *[b[:, 1:] for b in x])
            rows.append(ca.vec(r))
            changes.append(ca.vec(d))
        before = _before_first(problem, e, blocks, N)
        if before is not None:
            r, d = fn(q0, *before, *[b[:, 0] for b in x])
            free = ca.vertcat(*[b[:, 0] for b in x], *[b for b in before if isinstance(b, ca.SX)])
            keep = [i for i in range(r.shape[0]) if ca.depends_on(r[i], free)]
            rows += [r[i] for i in keep]  # a given q_0 at rest (l = 0) leaves no row: it may switch there
            changes += [d[i] for i in keep]
    if not rows:
        return ca.SX(0, 1), ca.SX(0, 1)
    return ca.vertcat(*rows), ca.vertcat(*changes)


def _before_first(problem: Model, e: Element, blocks: dict[str, ca.SX], N: int) -> list[Any] | None:
    """An element's variables before interval 1, one per variable: its mirror predecessor's
    column N−1 (interval N: ``problem.wrap``, the half before this one is this one mirrored), its
    initial state (numbers), or None (the plan chooses interval 1's freely)."""
    predecessor = problem.predecessor(e)
    if predecessor is not None:
        return [blocks[block_name(predecessor, var)][:, N - 1] for var in e.variables]
    initial = e.initial()
    return None if initial is None else [initial[var.name] for var in e.variables]
