"""Physics residuals of a result, computed independently of the solver and of cto's CasADi code.

Dynamics come from pinocchio's numerical RNEA and joint Jacobians, distances from each
geometry's numpy reference, complementarity pairs from the friction model's numpy form, the
passive elements' forces and pairs from their laws on pinocchio's Jacobians; the
integrator and the contact condition are applied to those numbers through the same
definitions the transcription uses (:mod:`cto.integrators`, :mod:`cto.contacts.conditions`).
A trajectory is *solved* only if every residual is within ``TOLERANCE``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from cto.contacts.conditions import NormalStep
from cto.model import Model
from cto.pinocchio_model import PinocchioModel
from cto.passive.terms import PassiveInterval, closure_rate, closure_residual, interval_terms, switch_residual
from cto.result import RESIDUAL_TOLERANCE, Residuals, Result, WorstRow

TOLERANCE = RESIDUAL_TOLERANCE


@dataclass(frozen=True)
class Interval:
    """The generalized forces and contact quantities of interval k (ending at knot k), numeric.

    w, delta: the step velocity and displacement Δ = h w (nv,). q_eval (nq,), v_eval (nv,): where
    eq. (7)'s inverse dynamics are evaluated. normal, tangential: (nc, nv) generalized force of each
    contact's normal force (λ_n j̄) and friction (J_relᵀ f_t); limits (nv,) that of the joint
    stops (lower minus upper). gap: (nc,) the condition's G. phi: (nc,) φ(q_k) (m).
    slip: (nc, m) the slip coordinates t_a·J_rel w (m/s) in the friction model's basis.
    passive: the passive elements' generalized forces at (q_eval, v_eval) and their pairs.
    """

    w: np.ndarray
    delta: np.ndarray
    q_eval: np.ndarray
    v_eval: np.ndarray
    normal: np.ndarray
    tangential: np.ndarray
    limits: np.ndarray
    gap: np.ndarray
    phi: np.ndarray
    slip: np.ndarray
    passive: PassiveInterval


def interval(m: PinocchioModel, result: Result, k: int) -> Interval:
    """Interval k ≥ 1 of ``result`` under its problem's integrator and contact condition."""
    problem, robot = m.problem, m.problem.robot
    nc, nv = len(problem.contacts), robot.nv
    q_prev, q, v_prev, v = result.q[:, k - 1], result.q[:, k], result.v[:, k - 1], result.v[:, k]
    h = float(result.h[k - 1])
    w = problem.integrator.step_velocity(v_prev, v)
    delta = h * w
    q_eval, v_eval = problem.integrator.evaluation(q_prev, v_prev, q, v, h, robot.integrate)
    m.at(q_prev)
    phi_prev = np.array([m.contact(i).phi for i in range(nc)])
    jn_mid = [None] * nc
    if problem.condition.needs_midpoint:
        m.at(robot.integrate(q_prev, 0.5 * delta))
        jn_mid = [m.contact(i).jn for i in range(nc)]
    m.at(q)
    model = problem.friction
    normal, tangential = np.zeros((nc, nv)), np.zeros((nc, nv))
    gap, phi, slip = np.zeros(nc), np.zeros(nc), np.zeros((nc, model.dimension))
    for i, c in enumerate(problem.contacts):
        s = m.contact(i)
        phi[i] = s.phi
        f = result.force_world[i, :, k - 1]
        lam = float(f @ s.normal)
        step = NormalStep(phi_prev=phi_prev[i], phi=s.phi, jn=s.jn, jn_mid=jn_mid[i], delta=delta, mask=c.chain)
        normal[i] = lam * problem.condition.direction(step)
        tangential[i] = s.J.T @ (f - lam * s.normal)
        gap[i] = problem.condition.gap(step)
        slip[i] = model.slip(s.normal, s.tangent_hint, s.J @ w)
    limits = np.zeros(nv)
    rows = [robot.joints[robot.joint_index[lim.joint]].idx_v for lim in problem.limits]
    np.add.at(limits, rows, result.limit_lower[:, k - 1] - result.limit_upper[:, k - 1])
    passive = interval_terms(m, problem, result, k, q_eval, v_eval)
    return Interval(w, delta, q_eval, v_eval, normal, tangential, limits, gap, phi, slip, passive)


def contact_variables(problem: Model, result: Result, i: int) -> dict[str, np.ndarray]:
    """Contact i's friction-model variables over the intervals: (N,) or (rows, N) each."""
    nc = len(problem.contacts)
    out = {}
    for var in problem.friction.variables:
        rows = result.extras[var.name][i::nc]  # entry j of contact i is row j nc + i
        out[var.name] = rows[0] if var.rows == 1 else rows
    return out


class _Worst:
    """The worst value of each named row seen so far."""

    def __init__(self) -> None:
        self.rows: dict[tuple[str, str], WorstRow] = {}

    def see(self, kind: str, name: str, values: np.ndarray | float, first_step: int | None = None) -> None:
        """``values``: a row's violation (scalar, or over steps counted from ``first_step``)."""
        a = np.atleast_1d(np.asarray(values, dtype=float))
        if not a.size:
            return
        j = int(np.argmax(a))
        step = None if first_step is None else first_step + j
        old = self.rows.get((kind, name))
        if old is None or a[j] > old.value:
            self.rows[(kind, name)] = WorstRow(kind, name, float(a[j]), step)

    def worst(self, count: int) -> list[WorstRow]:
        return sorted(self.rows.values(), key=lambda r: -r.value)[:count]


WORST_ROWS = 8  # the named rows a result keeps, worst first


def verify(problem: Model, result: Result, bounds_violation: float) -> Residuals:
    """The residuals of :func:`verify_rows`."""
    return verify_rows(problem, result, bounds_violation)[0]


def verify_rows(problem: Model, result: Result, bounds_violation: float) -> tuple[Residuals, list[WorstRow]]:
    """Residuals of eq. (7) and of every complementarity pair; ``bounds_violation`` is passed through.
    The position rows are q_k ⊖ q_{k−1} − Δ (nv,: m or rad, a quaternion's error as a rotation
    angle), the momentum rows as the transcription's; the length of every quaternion must be 1
    (counted with the position rows). With them the worst named rows (:data:`WORST_ROWS`):
    ``momentum <velocity>`` and ``position <velocity>`` per interval, ``<contact> normal (<pair>)``
    and ``<contact> friction (<pair>)`` per contact, ``limit <joint> lower/upper``."""
    m = PinocchioModel(problem)
    robot = problem.robot
    N, nc = result.N, len(problem.contacts)
    B = robot.actuation_matrix(problem.actuator_names)
    h = result.h
    gap = np.zeros((nc, N))
    slip = np.zeros((nc, problem.friction.dimension, N))
    worst_dyn = 0.0
    rows = _Worst()
    passive_pairs: list[tuple[float, float]] = []
    for k in range(1, N + 1):
        iv = interval(m, result, k)
        gap[:, k - 1], slip[:, :, k - 1] = iv.gap, iv.slip
        passive_pairs += iv.passive.pairs
        m.at(iv.q_eval)
        a = (result.v[:, k] - result.v[:, k - 1]) / h[k - 1]
        tau = pin.rnea(m.model, m.data, m.qp, iv.v_eval, a)
        tau_c = np.sum(iv.normal + iv.tangential, axis=0)
        tau_p = iv.passive.elastic + iv.passive.damping
        momentum = h[k - 1] * (tau - B @ result.u[:, k - 1] - tau_c - iv.limits - tau_p)
        position = robot.difference(result.q[:, k - 1], result.q[:, k]) - iv.delta  # q_k ⊖ q_{k−1} − Δ (nv,)
        worst_dyn = max(worst_dyn, float(np.max(np.abs(momentum))), float(np.max(np.abs(position))))
        for name, mom, pos in zip(robot.velocity_names, np.abs(momentum), np.abs(position)):
            rows.see("dynamics", f"momentum {name}", mom, k)
            rows.see("dynamics", f"position {name}", pos, k)
    closure = closure_residual(m, problem, result.q)  # loops closed at every knot
    rows.see("dynamics", "loop closure", closure)
    worst_dyn = max(worst_dyn, closure)
    if N > 0:  # the initial state moves along them: h₁ |G(q_0) v_0|, m, like the position rows
        rate = float(h[0]) * closure_rate(m, problem, result.q[:, 0], result.v[:, 0])
        rows.see("dynamics", "loop closure rate at the start", rate)
        worst_dyn = max(worst_dyn, rate)
    for j in robot.joints:  # every configuration is one: unit quaternions
        if j.rotation_slice is not None:
            norm = np.abs(np.linalg.norm(result.q[j.rotation_slice], axis=0) - 1.0)
            rows.see("dynamics", f"quaternion length {j.name}", norm, 0)
            worst_dyn = max(worst_dyn, float(np.max(norm)))
    m.at(result.q[:, 0])
    phi0 = np.array([m.contact(i).phi for i in range(nc)])
    for c, p0 in zip(problem.contacts, phi0):
        rows.see("min_gap", f"{c.spec.name} initial gap", -p0, 0)

    pairs: list[tuple[np.ndarray, np.ndarray]] = []
    for i, c in enumerate(problem.contacts):
        for pair in problem.friction.pairs(list(slip[i]), contact_variables(problem, result, i), c.spec.friction, gap[i]):
            side = "normal" if pair.units[0] == "distance" else "friction"
            _see_pair(rows, f"{c.spec.name} {side} ({pair.label})", pair.G, pair.H, 1)
            pairs.append((pair.G, pair.H))
    for i, lim in enumerate(problem.limits):
        qj = result.q[robot.coordinate_index[lim.joint], 1:]
        for side, G, H in (("lower", qj - lim.lower, result.limit_lower[i]), ("upper", lim.upper - qj, result.limit_upper[i])):
            _see_pair(rows, f"limit {lim.joint} {side}", G, H, 1)
            pairs.append((G, H))
    for g, hh in passive_pairs:
        _see_pair(rows, "passive element", np.array([g]), np.array([hh]), None)
    pairs += [(np.array([g]), np.array([hh])) for g, hh in passive_pairs]
    G = np.concatenate([g for g, _ in pairs]) if pairs else np.zeros(0)
    H = np.concatenate([hh for _, hh in pairs]) if pairs else np.zeros(0)
    min_gap = float(min(np.min(G, initial=np.inf), np.min(phi0, initial=np.inf)))
    switching = switch_residual(m, problem, result)
    rows.see("complementarity", "clutch switch products", switching)
    residuals = Residuals(
        dynamics=worst_dyn,
        # a clutch's switch products l(q_k) Δc_k (seed eq. 42) are complementarity conditions too
        complementarity=max(float(np.max(np.abs(G * H), initial=0.0)), switching),
        min_gap=min_gap if np.isfinite(min_gap) else 0.0,
        min_force=float(np.min(H, initial=0.0)),
        bounds=bounds_violation,
    )
    return residuals, rows.worst(WORST_ROWS)


def _see_pair(rows: _Worst, name: str, G: np.ndarray, H: np.ndarray, first_step: int | None) -> None:
    """A pair's |G H| and its sides' signs (violated when negative) over the steps."""
    G, H = np.asarray(G, dtype=float), np.asarray(H, dtype=float)
    rows.see("complementarity", name, np.abs(G * H), first_step)
    rows.see("min_gap", name, -G, first_step)
    rows.see("min_force", name, -H, first_step)
