"""A model's passive elements as a whole: their numeric terms for verify, the energy audit, the
LCP replay and the result (resolving them from the file is :mod:`cto.passive.compile`, the
symbolic terms are :mod:`cto.passive.symbolic`). No CasADi here.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from cto.model import Model
from cto.passive.base import NumericAt, block_name, values_of
from cto.passive.element import Element
from cto.pinocchio_model import PinocchioModel
from cto.result import Result


@dataclass(frozen=True)
class PassiveInterval:
    """The passive terms of one interval, numeric: ``elastic``, ``damping`` (nv,) the summed
    generalized forces at the evaluation point; ``pairs`` [(G, H)] of every element's pairs."""

    elastic: np.ndarray
    damping: np.ndarray
    pairs: list[tuple[float, float]]


def interval_terms(
    m: PinocchioModel, problem: Model, result: Result, k: int, q_eval: np.ndarray, v_eval: np.ndarray
) -> PassiveInterval:
    """Interval k ≥ 1 of ``result``: its elements at (q_e, v_e) with the result's variables."""
    nv = problem.robot.nv
    elastic, damping, pairs = np.zeros(nv), np.zeros(nv), []
    if problem.passive:
        at = NumericAt(m, q_eval, v_eval)
        for e in problem.passive:
            x = values_of(e, result.extras, k - 1)
            f = e.forces(at, x)
            elastic += f.elastic
            damping += f.damping
            pairs += [(float(p.G), float(p.H)) for p in e.pairs(at, x)]
    return PassiveInterval(elastic, damping, pairs)


def step_energy(m: PinocchioModel, problem: Model, result: Result, k: int) -> float:
    """ΔE_elastic (J) of step k ≥ 1: Σ of the elements' stored energy at q_k less that at q_{k−1},
    both with the step's own variables (a clutch's engagement c_k); what switching between steps
    stores is :func:`switch_energy`'s."""
    if not problem.passive:
        return 0.0
    nv = problem.robot.nv
    xs = [values_of(e, result.extras, k - 1) for e in problem.passive]
    end = NumericAt(m, result.q[:, k], np.zeros(nv))
    after = sum(e.energy(end, x) for e, x in zip(problem.passive, xs))
    start = NumericAt(m, result.q[:, k - 1], np.zeros(nv))
    return float(after - sum(e.energy(start, x) for e, x in zip(problem.passive, xs)))


def switch_energy(m: PinocchioModel, problem: Model, result: Result) -> np.ndarray:
    """(N,) the stored energy (J) that the elements gain by switching at knots 0..N−1: at knot k,
    E(q_k) with interval k+1's variables less E(q_k) with interval k's (at knot 0, with the
    elements' initial state or, on a mirrored half gait, their predecessor's over interval N: the
    wrap; 0 where there is neither). A clutch that switches at rest gains 0."""
    out = np.zeros(result.N)
    for k, at, e, before, after in _across_knots(m, problem, result):
        out[k] += float(e.energy(at, after) - e.energy(at, before))
    return out


def switch_residual(m: PinocchioModel, problem: Model, result: Result) -> float:
    """max |l(q_k) Δ_k| over every element's switch products (:class:`cto.passive.element.Switch`)
    at knots 0..N−1 (m or rad; 0 without any)."""
    products = [
        abs(float(s.deflection) * float(s.change))
        for _, at, e, before, after in _across_knots(m, problem, result)
        for s in e.switches(at, before, after)
    ]
    return max(products, default=0.0)


def _across_knots(m: PinocchioModel, problem: Model, result: Result) -> Iterator[tuple[int, NumericAt, Element, dict, dict]]:
    """(k, the knot q_k, element, its variables before and after knot k) for knots 0..N−1 of the
    elements with variables (before knot 0: the element's initial state, or its mirror
    predecessor's over interval N (``problem.wrap``), where it has one)."""
    held = [e for e in problem.passive if e.variables]
    nv = problem.robot.nv
    for k in range(result.N if held else 0):
        at = NumericAt(m, result.q[:, k], np.zeros(nv))
        for e in held:
            before = _before_first(problem, e, result) if k == 0 else values_of(e, result.extras, k - 1)
            if before is not None:
                yield k, at, e, before, values_of(e, result.extras, k)


def _before_first(problem: Model, e: Element, result: Result) -> dict | None:
    """An element's variables before interval 1: its predecessor's over interval N where the
    half gait wraps onto its mirror (the half before is this one mirrored), else its initial state."""
    predecessor = problem.predecessor(e)
    return e.initial() if predecessor is None else values_of(predecessor, result.extras, result.N - 1)


def modes(problem: Model, result: Result) -> dict[str, list[str]]:
    """The mode timeline's passive rows: per element that has one (a clutch: engaged or free),
    its mode over each interval 1..N."""
    rows: dict[str, list[str]] = {}
    for e in problem.passive:
        states = [e.mode(values_of(e, result.extras, k)) for k in range(result.N)]
        if states and all(s is not None for s in states):
            rows[e.name] = [str(s) for s in states]
    return rows


def planned(problem: Model, result: Result, column: int) -> dict[str, dict[str, object]]:
    """The plan's variables of every element over interval ``column + 1``, by element name: what
    the replay applies where an element has no law (a clutch's engagement)."""
    return {e.name: values_of(e, result.extras, column) for e in problem.passive if e.variables}


def applied_force(
    m: PinocchioModel,
    problem: Model,
    q: np.ndarray,
    v: np.ndarray,
    elements: Sequence[Element] | None = None,
    given: Mapping[str, Mapping[str, object]] | None = None,
) -> np.ndarray:
    """Σ τ_p (nv,) at (q, v) of ``elements`` (default: all but the ``bilateral`` ones, whose
    force has no law) with their variables at their law (a tendon's tension max(0, k (L − L₀)));
    a variable without a law (a clutch's engagement) from ``given`` (:func:`planned`)."""
    elements = [e for e in problem.passive if e.stepper != "bilateral"] if elements is None else elements
    given = {} if given is None else given
    out = np.zeros(problem.robot.nv)
    if elements:
        at = NumericAt(m, q, v)
        for e in elements:
            f = e.forces(at, {**given.get(e.name, {}), **e.law(at)})
            out += f.elastic + f.damping
    return out


def linearization(
    m: PinocchioModel,
    problem: Model,
    q: np.ndarray,
    v: np.ndarray,
    given: Mapping[str, Mapping[str, object]] | None = None,
    step: float = 1e-6,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """τ_p (nv,) of :func:`applied_force` at (q, v) of the ``applied`` elements (``given``: the
    plan's variables that have no law), and
    its derivatives K = ∂τ_p/∂q (through q ⊕ δ e_j) and C = ∂τ_p/∂v (nv, nv), by central
    differences of step δ; all zero without such elements."""
    nv = problem.robot.nv
    K, C = np.zeros((nv, nv)), np.zeros((nv, nv))
    free = [e for e in problem.passive if e.stepper == "applied"]
    if not free:
        return np.zeros(nv), K, C
    plus = problem.robot.integrate
    tau = lambda q_, v_: applied_force(m, problem, q_, v_, free, given)
    for j in range(nv):
        e = np.zeros(nv)
        e[j] = step
        K[:, j] = tau(plus(q, e), v) - tau(plus(q, -e), v)
        C[:, j] = tau(q, v + e) - tau(q, v - e)
    return tau(q, v), K / (2 * step), C / (2 * step)


def lcp_rows(m: PinocchioModel, problem: Model, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The ``unilateral`` elements' rows at q (:meth:`cto.passive.element.Unilateral.lcp_row`): a
    (n, nv), g (n,) m and k (n,) N/m."""
    nv = problem.robot.nv
    rows = [e.lcp_row(NumericAt(m, q, np.zeros(nv))) for e in problem.passive if e.stepper == "unilateral"]
    if not rows:
        return np.zeros((0, nv)), np.zeros(0), np.zeros(0)
    a, g, k = zip(*rows)
    return np.array(a), np.array(g), np.array(k)


def closures(
    m: PinocchioModel, problem: Model, q: np.ndarray, linear_only: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """The ``bilateral`` elements' equalities at q (:meth:`cto.passive.element.Closing.closure`):
    G (n, nv) and g (n,) m, stacked (``linear_only``: of the ``linear`` elements alone)."""
    nv = problem.robot.nv
    bilateral = [e for e in problem.passive if e.stepper == "bilateral" and (e.linear or not linear_only)]
    if not bilateral:
        return np.zeros((0, nv)), np.zeros(0)
    at = NumericAt(m, q, np.zeros(nv))
    parts = [e.closure(at) for e in bilateral]
    return np.vstack([G for _, G in parts]), np.concatenate([np.asarray(g, dtype=float) for g, _ in parts])


def closure_curvature(m: PinocchioModel, problem: Model, q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """½ vᵀ ∇²g v (n,), m/s²: the second-order term of g(q ⊕ h v) = g + h G v + h² (½ vᵀ ∇²g v) + …,
    by a central second difference along v (step 1e-4 m of the fastest coordinate)."""
    speed = float(np.max(np.abs(v), initial=0.0))
    if speed == 0.0 or not any(e.stepper == "bilateral" for e in problem.passive):
        return np.zeros(len(closures(m, problem, q)[1]))
    eps = 1e-4 / speed
    plus = closures(m, problem, problem.robot.integrate(q, eps * v))[1]
    minus = closures(m, problem, problem.robot.integrate(q, -eps * v))[1]
    return (plus - 2 * closures(m, problem, q)[1] + minus) / (2 * eps**2)


def closure_residual(m: PinocchioModel, problem: Model, q: np.ndarray) -> float:
    """max |g(q_k)| over the knots q (nq, K) of every ``bilateral`` element, m (0 without any)."""
    if not any(e.stepper == "bilateral" for e in problem.passive):
        return 0.0
    return max(float(np.max(np.abs(closures(m, problem, qk)[1]), initial=0.0)) for qk in q.T)


def closure_rate(m: PinocchioModel, problem: Model, q: np.ndarray, v: np.ndarray) -> float:
    """max |G v| of every ``linear`` bilateral element at the state (q, v), m/s (0 without any):
    the rate at which it leaves its coupling (at knot 0; the scheme keeps it 0 at the others;
    a curved closure's is O(h) and not judged, :func:`cto.passive.symbolic.closure_rows`)."""
    G, _ = closures(m, problem, q, linear_only=True)
    return float(np.max(np.abs(G @ v), initial=0.0))


def extras(problem: Model, blocks: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The elements' variables (rows, N) from a solution's blocks, for ``Result.extras``."""
    return {block_name(e, var): blocks[block_name(e, var)] for e in problem.passive for var in e.variables}



def event_forces(problem: Model, result: Result) -> list[np.ndarray]:
    """The elements' unilateral force variables (rows, N) of ``result`` (a tendon's tension, ≥ 0):
    where one becomes or stops being loaded, the step is an event like a touch-down."""
    return [
        result.extras[block_name(e, var)] for e in problem.passive for var in e.variables if var.is_force and var.lower == 0
    ]
