"""One step of a time-stepping rigid-contact simulator (Stewart–Trinkle / Anitescu–Potra).

Given (q, v) at the start of a step of length h and the input u held over it, the velocity at
its end solves, with everything but the passive elements evaluated at q (semi-implicit, velocity
level):

    M(q) (v⁺ − v) = h (B u − c(q, v) + τ_p(q⁺, v⁺)) + N̂ᵀ p_n + Dᵀ p_d + Lᵀ p_l − ∇Lᵀ p_t + Gᵀ p_g   (impulses p, N s)
    G v⁺ = −g(q)/h − h ½ vᵀ ∇²g v                     loop closures (bilateral: p_g is free in sign)
    0 ≤ p_n ⊥ φ(q)/h + N̂ v⁺ ≥ 0                      normal: the linearised gap stays open
    0 ≤ p_d ⊥ γ E + D v⁺ ≥ 0                          friction along each of the cone's d edges
    0 ≤ γ   ⊥ μ p_n − Eᵀ p_d ≥ 0                       γ (m/s): the sliding speed
    0 ≤ p_l ⊥ (q − lower)/h + v⁺_j ≥ 0, (upper − q)/h − v⁺_j ≥ 0   joint limits
    0 ≤ p_t ⊥ p_t/(h² k) + (L₀ − L)/h − ∇L·v⁺ ≥ 0    each tendon (its impulse acts as −∇L p_t)
    q⁺ = q ⊕ h v⁺                                      (q + h v⁺ for one-DOF joints; Robot.integrate)

N̂ = nᵀ J and D's rows e_jᵀ J per contact, J the contact point's relative-velocity Jacobian
and e_j the edges of the problem's friction model (:mod:`cto.friction`: ±t with t = ŷ × n for
the planar one, the polyhedral cone's d edges otherwise), so p_d's rows are the planner's edge
forces β_j times h. Substituting v⁺ gives one LCP in (p_n, p_d, p_l, p_t, γ), solved by
Lemke's method. M comes from pinocchio's CRBA, c = RNEA(q, v, 0) (gravity and Coriolis),
φ, n, J from :class:`cto.pinocchio_model.PinocchioModel`.

Passive elements (:mod:`cto.passive`). A tendon is the compliant unilateral row above (L and ∇L
at q, L⁺ ≈ L + h ∇L·v⁺, p_t = h T: the planner's pair 0 ≤ T − k (L⁺ − L₀) ⊥ T ≥ 0 divided by
h k; :meth:`cto.passive.tendon.Tendon.lcp_row`), so a cable that goes taut within a step does so
here too. A loop closure's equalities g (:mod:`cto.passive.loop_closure`, Jacobian G) are
eliminated: v_free already satisfies that row (g(q + h v⁺) = 0 to O(h³), as the planner's
g(q_k) = 0 at every knot; the curvature term by a second difference along v), and every impulse
acts through the
projected inverse P = M⁻¹ − M⁻¹ Gᵀ (G M⁻¹ Gᵀ)⁺ G M⁻¹ in place of M⁻¹, which keeps it (so the LCP
is over the contacts of the closed mechanism). Springs and dampers give τ_p
(:func:`cto.passive.terms.applied_force`), applied in the free step linearly implicitly,
τ_p(q⁺, v⁺) ≈ τ_p(q, v) + K h v⁺ + C (v⁺ − v) with K = ∂τ_p/∂q and C = ∂τ_p/∂v at the start
(central differences; a clutch's spring with the plan's engagement, held over the step like u,
since the clutch is the plan's decision), i.e. with the effective mass M − h C − h² K in place of M everywhere
above: on a linear spring this is backward Euler itself, so a plan's
springs are checked to round-off instead of to the O(h² k v) by which an explicit spring would
differ (a ratio of about h ω / 5 % per step, ω² = k/m: every plan with a stiff spring would be
flagged).

A contact whose gap after a free step, φ + h min(0, N̂ v_free), exceeds ``margin`` cannot close
within the step and is left out; the linearisation of a curved surface is poor that far away
anyway.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin

from cto.model import Model
from cto.passive.terms import closure_curvature, closures, lcp_rows, linearization
from cto.sim.lcp import INACCURATE, LcpSolution, lemke
from cto.pinocchio_model import PinocchioModel

MARGIN = 0.05  # m; contacts farther than this after a free step are left out of the LCP
REGULARIZATION = (1e-9, 1e-7, 1e-5)  # relative compliances tried when Lemke's answer on the plain LCP is inaccurate


@dataclass(frozen=True)
class StepResult:
    """The state after one step, the impulses that produced it and the LCP's outcome.

    q, v: (nq,), (nv,); NaN when the LCP failed. normal: (nc,) N s per contact; tangent:
    (nc, m) N s, the friction impulse in the model's tangent basis (planar: along t, λ⁺ − λ⁻);
    0 for a contact left out. limit: (nl,) N s or N m s, lower minus upper stop. The LCP's own
    unknowns, as the planner's variables times h where they are forces: edges (d, nc) N s, the
    impulse along each cone edge (the planner's β_j h; row j of contact i); slip_speed (nc,) m/s,
    γ; limit_lower, limit_upper (nl,) the two stops' impulses (≥ 0); all 0 for a contact left out.
    """

    q: np.ndarray
    v: np.ndarray
    normal: np.ndarray
    tangent: np.ndarray
    limit: np.ndarray
    lcp: LcpSolution
    edges: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    slip_speed: np.ndarray = field(default_factory=lambda: np.zeros(0))
    limit_lower: np.ndarray = field(default_factory=lambda: np.zeros(0))
    limit_upper: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @property
    def ok(self) -> bool:
        return self.lcp.ok


class Simulator:
    """The time stepper of one problem: its robot, gravity, actuators, contacts and limits."""

    def __init__(self, problem: Model, margin: float = MARGIN) -> None:
        self.problem = problem
        self.margin = margin
        self.pin = PinocchioModel(problem)
        robot = problem.robot
        self.B = robot.actuation_matrix(problem.actuator_names)
        self.mu = np.array([c.spec.friction for c in problem.contacts])
        limited = [robot.joints[robot.joint_index[lim.joint]] for lim in problem.limits]  # one-DOF each
        self.limit_rows = [j.idx_v for j in limited]  # of v
        self.limit_coordinates = [j.idx_q for j in limited]  # of q
        self.lower = np.array([lim.lower for lim in problem.limits])
        self.upper = np.array([lim.upper for lim in problem.limits])
        nl = len(problem.limits)
        self.L = np.zeros((2 * nl, robot.nv))  # lower stops (+e_j), then upper stops (−e_j)
        self.L[np.arange(nl), self.limit_rows] = 1.0
        self.L[nl + np.arange(nl), self.limit_rows] = -1.0

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """M(q) (nv, nv), kg or kg m²."""
        m = self.pin
        M = pin.crba(m.model, m.data, m.robot.to_pinocchio_q(q))
        return np.triu(M) + np.triu(M, 1).T

    def gravity(self, q: np.ndarray) -> np.ndarray:
        """g(q) = RNEA(q, 0, 0) (nv,): the generalised force (N or N m) that holds q against gravity."""
        m = self.pin
        zero = np.zeros(m.robot.nv)
        return pin.rnea(m.model, m.data, m.robot.to_pinocchio_q(q), zero, zero).copy()

    def step(
        self,
        q: np.ndarray,
        v: np.ndarray,
        u: np.ndarray,
        h: float,
        given: Mapping[str, Mapping[str, Any]] | None = None,
    ) -> StepResult:
        """Advance (q, v) by h (s) with the input u (nu,) held constant; ``given``: the plan's
        passive variables of the step that have no law, by element (a clutch's engagement,
        :func:`cto.passive.terms.planned`), held like u."""
        m = self.pin
        nc, nl, nv = len(self.problem.contacts), len(self.limit_rows), len(v)
        m.at(q)
        contacts = [m.contact(i) for i in range(nc)]
        M = self.mass_matrix(q)
        c = pin.rnea(m.model, m.data, m.qp, v, np.zeros(nv))
        # passive elements, linearly implicit: τ_p(q⁺, v⁺) ≈ τ_p + K h v⁺ + C (v⁺ − v)
        tau_p, K, C = linearization(m, self.problem, q, v, given)
        M = M - h * C - h * h * K
        # loop closures: G v⁺ = −g(q)/h − h ½ vᵀ∇²g v, through the projected inverse (solve) and the
        # correction (lift)
        G_c, g_c = closures(m, self.problem, q)
        target = -g_c / h - h * closure_curvature(m, self.problem, q, v)
        solve, lift = _projected(M, G_c)
        v_free = v + solve(h * (self.B @ np.asarray(u, dtype=float) - c + tau_p + h * K @ v)) - lift(G_c @ v - target)

        tendons, slack, stiffness = lcp_rows(m, self.problem, q)
        model = self.problem.friction
        d = model.directions
        phi = np.array([s.phi for s in contacts])
        normal_rows = np.array([s.jn for s in contacts]).reshape(nc, nv)
        # edge rows e_jᵀ J, edge-major: row j * nc + i is edge j of contact i
        edge_rows = np.zeros((d, nc, nv))
        for i, s in enumerate(contacts):
            basis = model.basis(s.normal, s.tangent_hint)
            for j in range(d):
                edge_rows[j, i] = sum(e * t for e, t in zip(model.edges[j], basis)) @ s.J
        active = np.flatnonzero(phi + h * np.minimum(0.0, normal_rows @ v_free) <= self.margin)
        na = len(active)
        A = np.vstack([normal_rows[active], *[edge_rows[j, active] for j in range(d)], self.L, tendons])
        qj = q[self.limit_coordinates]
        gaps = np.concatenate([phi[active], np.zeros(d * na), qj - self.lower, self.upper - qj, slack])
        W = A @ solve(A.T)
        W[len(A) - len(slack) :, len(A) - len(slack) :] += np.diag(1.0 / (h * h * stiffness))  # compliance
        lcp_M, lcp_q = _contact_lcp(W, gaps / h + A @ v_free, self.mu[active], d)

        solution = lemke(lcp_M, lcp_q)
        # Redundant contacts (a cube's four coplanar corners and a fingertip) make W singular and
        # Lemke's pivots near zero: when its answer misses the LCP, a compliance of r · max W_ii on
        # every row makes W positive definite, the smallest r of REGULARIZATION that solves it
        # (a velocity error of at most r · max W_ii · |p|: 1.5e-4 m/s on the finger's cube at 1e-5)
        k, scale = len(A), float(np.max(np.diag(W), initial=1.0))
        for r in REGULARIZATION if solution.status == INACCURATE else ():
            regularized = lcp_M.copy()
            regularized[:k, :k] += r * scale * np.eye(k)
            solution = lemke(regularized, lcp_q)
            if solution.ok:
                break
        normal, tangent, limit = np.zeros(nc), np.zeros((nc, model.dimension)), np.zeros(nl)
        if not solution.ok:
            nan = np.full(nv, np.nan)
            return StepResult(nan, nan, normal, tangent, limit, solution)
        p = solution.z[: len(A)]
        v_next = v_free + solve(A.T @ p)
        normal[active] = p[:na]
        edges = p[na : (d + 1) * na].reshape(d, na)
        tangent[active] = np.column_stack(model.tangential(edges))
        lower, upper = p[(d + 1) * na : (d + 1) * na + nl], p[(d + 1) * na + nl : (d + 1) * na + 2 * nl]
        limit[:] = lower - upper
        all_edges, gamma = np.zeros((d, nc)), np.zeros(nc)
        all_edges[:, active] = edges
        gamma[active] = solution.z[len(A) : len(A) + na]
        return StepResult(
            self.problem.robot.integrate(q, h * v_next), v_next, normal, tangent, limit, solution,
            edges=all_edges, slip_speed=gamma, limit_lower=lower.copy(), limit_upper=upper.copy(),
        )


def _projected(M: np.ndarray, G: np.ndarray) -> tuple[Callable[[np.ndarray], np.ndarray], Callable[[np.ndarray], Any]]:
    """For constraints G v = r (G (n, nv)): X ↦ P X with P = M⁻¹ − M⁻¹ Gᵀ S⁺ G M⁻¹ (S = G M⁻¹ Gᵀ;
    G P = 0: an impulse through P keeps G v), and r ↦ M⁻¹ Gᵀ S⁺ r, the velocity change that
    corrects G v by r; M⁻¹ and 0 without constraints."""
    if not len(G):
        return (lambda X: np.linalg.solve(M, X)), (lambda r: 0.0)
    MiGt = np.linalg.solve(M, G.T)
    S_inv = np.linalg.pinv(G @ MiGt)

    def solve(X: np.ndarray) -> np.ndarray:
        Y = np.linalg.solve(M, X)
        return Y - MiGt @ (S_inv @ (G @ Y))

    return solve, lambda r: MiGt @ (S_inv @ r)


def _contact_lcp(W: np.ndarray, b: np.ndarray, mu: np.ndarray, d: int) -> tuple[np.ndarray, np.ndarray]:
    """The LCP in z = (p_n, p_d, p_l, γ) for na = len(mu) contacts with d edges each.

    W = A M⁻¹ Aᵀ and b = gaps/h + A v_free over the rows A = (N̂, D, L), D edge-major; the
    edge rows get + γ E, and the γ rows are μ p_n − Eᵀ p_d.
    """
    na, k = len(mu), len(b)
    E = np.vstack([np.eye(na)] * d)
    M = np.zeros((k + na, k + na))
    M[:k, :k] = W
    M[na : (d + 1) * na, k:] = E
    M[k:, :na] = np.diag(mu)
    M[k:, na : (d + 1) * na] = -E.T
    return M, np.concatenate([b, np.zeros(na)])
