"""Re-simulate a plan's inputs with the time stepper of :mod:`cto.sim.step` and compare.

Two checks, both driven by the stored inputs u and time steps h of the plan:

* **one-step**: from every planned knot (q_k, v_k), one simulator step with u and h of the
  interval ending at knot k+1, compared with (q_{k+1}, v_{k+1});
* **open-loop rollout**: the simulator alone from (q_0, v_0) through every interval.

Why a perfect plan and the simulator still differ. The planner is backward Euler at the
position level: M, c, J and the input act at the end of the interval, (q_{k+1}, v_{k+1}), and
the gap complements the force as φ(q_{k+1}) λ = 0. The simulator evaluates everything at the
start, (q_k, v_k), and keeps the *linearised* gap φ(q_k) + h ∂φ/∂q v⁺ ≥ 0. In free motion the
two velocities differ by exactly h (f(q_k, v_k) − f(q_{k+1}, v_{k+1})), f = M⁻¹(Bu − c + forces),
which is O(h²) (on the finger's free phases this identity holds to 1e-16). At a contact the
linearised and the true gap after the step differ by ½ h² v⁺ᵀ ∇²φ v⁺, so the positions the two
accept differ by O(h²) on a curved surface or for a turning body (not for the brick on flat
ground, which agrees to round-off). The open-loop rollout compounds these differences; an
unstable motion (the finger's passive swing) drifts far from a correct plan, so the rollout is
reported but does not decide the verdict.

Verdict. Errors are measured in the kinetic-energy norm ‖x‖_M = √(xᵀ M(q_k) x), so that joints
of different units add up, against what a small force error would cause over the step. A force
error F changes the simulator's velocity by h M⁻¹ F and, through q⁺ = q + h v⁺, its position by
h² M⁻¹ F, so the two ratios of step k are

    velocity_ratio_k = ‖v_sim − v_{k+1}‖_M / ‖h M⁻¹ F_ref‖_M
    position_ratio_k = ‖q_sim − q_{k+1}‖_M / (h ‖h M⁻¹ F_ref‖_M),
    F_ref = FORCE_FRACTION (|B| effort + |g(q_k)| + max_j |τ_p(q_j, v_j)|),

a 5 % error of every actuator's effort bound plus 5 % of the weight each joint carries
(g = RNEA(q, 0, 0)) and of the largest force the passive elements put on it over the plan
(τ_p, :mod:`cto.passive`: a spring's load is a load like the weight, but it passes through 0
twice a period, where a reference at the knot would flag any rounding). A step is *flagged*
when either ratio exceeds RATIO_LIMIT = 1; a failed LCP counts as ratio ∞ (and with neither
actuators, gravity nor springs any deviation above round-off is flagged). Why both: q_sim = q_k + h v_sim, so

    q_sim − q_{k+1} = h (v_sim − v_{k+1}) − d_k,   d_k = q_{k+1} − q_k − h v_{k+1},

and a plan that keeps its own kinematic constraint (d_k ≈ 0: eq. (7)'s backward-Euler position
rows, which this check assumes) has position ratio = velocity ratio; the position ratio differs
by at most ‖d_k‖_M / (h² ‖M⁻¹ F_ref‖_M) and sees what the velocity check cannot: knots whose
positions do not follow from their velocities (a plan whose positions jump 4.8 m per step at
consistent velocities; the brick flags a kinematic defect along x above 2.8 mm, h² times the
reference acceleration at h = 0.05 s).

Measured on the shipped problems (max ratio; position and velocity ratios agree to 1e-11, their
kinematic defects being ≤ 1.4e-12 m): brick 5.7e-10, finger 0.32 (its O(h²) discretisation gap
at h = 0.04 s, though its one-step velocity error reaches 8 rad/s on the light distal link),
finger_no_gravity 0.25, walker_step 0.12, gripper_lift 1.9, flagged at step 13 alone. There the
kinetic and potential energy rise by 0.41 J while the actuators do 0.19 J: the left fingertip
and the ball touch at both ends of the step, yet 8 N push them apart while the contact normal
turns within the step (the tip approaches at 1.3 m/s along the start's normal and separates at
1.9 m/s along the end's), so the finger spins up from 0.8 to 21 rad/s and the ball from 2.2 to
17 rad/s: the end-of-step contact condition's loophole of docs/examples/walker.md. The
simulator's velocity-level contact at the start gives no such push. Flagged copies: the brick
with u + 2 N on three sliding intervals (10 % of its 20 N bound) velocity ratio 1.8, the finger
with + 0.1 N m on the distal joint over three free-flight intervals 1.4 (on the proximal joint
0.85: the reference loads both actuators at once, so the smallest flagged error depends on
direction). A perturbation absorbed by static friction or a stop is no physical inconsistency
and is not flagged: the simulator then produces the planned motion too.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cto.model import Model
from cto.passive.terms import applied_force, event_forces, planned
from cto.result import RESIDUAL_TOLERANCE, Result
from cto.sim.step import Simulator

FORCE_FRACTION = 0.05  # of each actuator's effort bound and of the gravity load: the reference force error
RATIO_LIMIT = 1.0  # a step whose position or velocity ratio exceeds this is flagged
EVENT_LOAD = 1e-6  # of the weight m |g|: a force above it is loaded (see event_steps)


@dataclass(frozen=True)
class ReplayCheck:
    """The verdict of a replay in a few numbers.

    max_position_ratio, max_velocity_ratio: the largest one-step ratios (∞ where an LCP failed,
    0 without steps); flagged: the steps k = 1..N (ending at knot k) either ratio flags;
    flagged_at_events: those of them next to an event (:func:`event_steps`);
    rollout_position, rollout_velocity: ∞-norm errors of the open-loop rollout at knot N (m or
    rad, m/s or rad/s), NaN when it stopped early; rollout_steps: the steps it completed.
    """

    max_position_ratio: float
    max_velocity_ratio: float
    flagged: tuple[int, ...]
    flagged_at_events: tuple[int, ...]
    rollout_position: float
    rollout_velocity: float
    rollout_steps: int

    @property
    def consistent(self) -> bool:
        return not self.flagged


@dataclass(frozen=True)
class Replay:
    """The simulated trajectories and their deviations from the plan.

    Step k (k = 1..N) ends at knot k; its arrays have N columns (column k−1). one_step_q/_v
    (nq, N), (nv, N): the state the simulator reaches from planned knot k−1. rollout_q/_v
    (nq, N+1), (nv, N+1): the open-loop rollout, NaN after a step whose LCP failed.
    ``joint_names``: q's rows. Errors are ∞-norms over joints (m or rad, m/s or rad/s; a
    configuration's through q_plan ⊖ q_sim, a quaternion's as an angle): one_step_position/_velocity (N,), ∞ where the step's LCP failed,
    and rollout_position/_velocity (N+1,), NaN after the rollout stopped. position_ratio,
    velocity_ratio (N,): see the module docstring. at_event (N,) bool: the steps next to an event
    (:func:`event_steps`).
    """

    t: np.ndarray
    joint_names: list[str]
    one_step_q: np.ndarray
    one_step_v: np.ndarray
    rollout_q: np.ndarray
    rollout_v: np.ndarray
    one_step_position: np.ndarray
    one_step_velocity: np.ndarray
    position_ratio: np.ndarray
    velocity_ratio: np.ndarray
    rollout_position: np.ndarray
    rollout_velocity: np.ndarray
    at_event: np.ndarray
    model: Model  # the physics it was simulated under (the scene of the replay file draws its robot and surfaces)

    @property
    def flagged(self) -> np.ndarray:
        """(N,) bool: steps whose position or velocity ratio exceeds RATIO_LIMIT (or is NaN)."""
        return ~(self.position_ratio <= RATIO_LIMIT) | ~(self.velocity_ratio <= RATIO_LIMIT)

    @property
    def consistent(self) -> bool:
        return not bool(np.any(self.flagged))

    @property
    def rollout_steps(self) -> int:
        """How many steps the rollout completed (N unless an LCP failed)."""
        return int(np.sum(np.all(np.isfinite(self.rollout_q[:, 1:]), axis=0)))

    def check(self) -> ReplayCheck:
        """The verdict in a few numbers."""
        return ReplayCheck(
            max_position_ratio=float(np.max(self.position_ratio, initial=0.0)),
            max_velocity_ratio=float(np.max(self.velocity_ratio, initial=0.0)),
            flagged=tuple(int(k) + 1 for k in np.flatnonzero(self.flagged)),
            flagged_at_events=tuple(int(k) + 1 for k in np.flatnonzero(self.flagged & self.at_event)),
            rollout_position=float(self.rollout_position[-1]),
            rollout_velocity=float(self.rollout_velocity[-1]),
            rollout_steps=self.rollout_steps,
        )


def replay(problem: Model, result: Result) -> Replay:
    """One-step checks and the open-loop rollout of ``result``'s inputs (see the module docstring)."""
    sim = Simulator(problem)
    one = one_step(problem, result, sim)
    roll_q, roll_v = _rollout(sim, result)
    return Replay(
        model=problem,
        t=result.t,
        joint_names=list(result.joint_names),
        one_step_q=one.q,
        one_step_v=one.v,
        rollout_q=roll_q,
        rollout_v=roll_v,
        one_step_position=_position_deviation(problem, one.q, result.q[:, 1:], missing=np.inf),
        one_step_velocity=_deviation(one.v, result.v[:, 1:], missing=np.inf),
        position_ratio=one.position_error / (result.h * one.reference),
        velocity_ratio=one.velocity_error / one.reference,
        rollout_position=_position_deviation(problem, roll_q, result.q, missing=np.nan),
        rollout_velocity=_deviation(roll_v, result.v, missing=np.nan),
        at_event=event_steps(problem, result),
    )


def event_steps(problem: Model, result: Result) -> np.ndarray:
    """(N,) bool: the steps next to an event, a change of the set of loaded contacts, stops and
    unilateral passive forces (a touch-down, a lift-off, a tendon going taut) between two
    consecutive steps; both steps are marked. Loaded: a force above EVENT_LOAD m |g|. There two
    first-order schemes may put the event in neighbouring steps, so a step's disagreement can
    be the event's timing rather than a physical inconsistency."""
    forces = [result.normal_force, result.limit_lower, result.limit_upper, *event_forces(problem, result)]
    weight = problem.robot.total_mass * float(np.linalg.norm(problem.gravity))
    loaded = np.vstack(forces) > EVENT_LOAD * weight
    change = np.any(loaded[:, 1:] != loaded[:, :-1], axis=0)  # (N−1,): between steps k and k+1
    near = np.zeros(result.N, dtype=bool)
    near[1:] |= change
    near[:-1] |= change
    return near


@dataclass(frozen=True)
class OneStep:
    """One simulator step from every planned knot k with the plan's u and h (column k; the
    step ends at knot k+1). q, v (nq, N), (nv, N): the state reached, NaN where the LCP failed.
    In the kinetic-energy norm of M(q_k), (N,): position_error ‖q_sim ⊖ q_{k+1}‖_M and velocity_error
    ‖v_sim − v_{k+1}‖_M (∞ where the LCP failed), change ‖v_{k+1} − v_k‖_M (the plan's own
    velocity change) and reference ‖h M⁻¹ F_ref‖_M, at least the velocity error that momentum
    residuals within the verification tolerance can make, 1e-6 N s (Σ_ij |M⁻¹_ij|)^½."""

    q: np.ndarray
    v: np.ndarray
    position_error: np.ndarray
    velocity_error: np.ndarray
    change: np.ndarray
    reference: np.ndarray


def one_step(problem: Model, result: Result, sim: Simulator | None = None) -> OneStep:
    """The one-step replay of every interval of ``result`` (see :class:`OneStep`)."""
    sim = Simulator(problem) if sim is None else sim
    robot = problem.robot
    N, nq, nv = result.N, result.q.shape[0], result.v.shape[0]
    effort = np.array([a.effort for a in problem.actuators])
    one_q, one_v = np.full((nq, N), np.nan), np.full((nv, N), np.nan)
    position_error, velocity_error = np.full(N, np.inf), np.full(N, np.inf)
    change, reference = np.zeros(N), np.zeros(N)
    springs = passive_load(sim, problem, result)
    for k in range(N):
        q, h = result.q[:, k], float(result.h[k])
        M = sim.mass_matrix(q)
        force = FORCE_FRACTION * (np.abs(sim.B) @ effort + np.abs(sim.gravity(q)) + springs)
        # what the dynamics' residual tolerance alone allows, |r_i| ≤ RESIDUAL_TOLERANCE N s per row:
        # without actuators or gravity (a collision in free space) the force reference is 0
        allowance = RESIDUAL_TOLERANCE * np.sqrt(np.sum(np.abs(np.linalg.inv(M))))
        reference[k] = max(h * np.sqrt(force @ np.linalg.solve(M, force)), allowance)
        change[k] = _norm(M, result.v[:, k + 1] - result.v[:, k])
        step = sim.step(q, result.v[:, k], result.u[:, k], h, planned(problem, result, k))
        if not step.ok:
            continue
        one_q[:, k], one_v[:, k] = step.q, step.v
        position_error[k] = _norm(M, robot.difference(result.q[:, k + 1], step.q))
        velocity_error[k] = _norm(M, step.v - result.v[:, k + 1])
    return OneStep(one_q, one_v, position_error, velocity_error, change, reference)


def passive_load(sim: Simulator, problem: Model, result: Result) -> np.ndarray:
    """(nv,) the largest |τ_p| of the passive elements over the plan's knots (0 without any)."""
    if not problem.passive:
        return np.zeros(problem.robot.nv)
    forces = [  # knot k with the plan's variables of the step ending there (knot 0: of step 1)
        np.abs(applied_force(sim.pin, problem, q, v, given=planned(problem, result, max(k - 1, 0))))
        for k, (q, v) in enumerate(zip(result.q.T, result.v.T))
    ]
    return np.max(forces, axis=0)


def _norm(M: np.ndarray, x: np.ndarray) -> float:
    """‖x‖_M = √(xᵀ M x), the kinetic-energy norm."""
    return float(np.sqrt(x @ M @ x))


def _rollout(sim: Simulator, result: Result) -> tuple[np.ndarray, np.ndarray]:
    """q, v (nq, N+1) of the open-loop rollout from knot 0; NaN after a failed LCP."""
    (nq, nv), N = (result.q.shape[0], result.v.shape[0]), result.N
    q, v = np.full((nq, N + 1), np.nan), np.full((nv, N + 1), np.nan)
    q[:, 0], v[:, 0] = result.q[:, 0], result.v[:, 0]
    for k in range(N):
        step = sim.step(q[:, k], v[:, k], result.u[:, k], float(result.h[k]), planned(sim.problem, result, k))
        if not step.ok:
            break
        q[:, k + 1], v[:, k + 1] = step.q, step.v
    return q, v


def _position_deviation(problem: Model, simulated: np.ndarray, planned: np.ndarray, missing: float) -> np.ndarray:
    """:func:`_deviation` of configurations, through ``planned ⊖ simulated`` (a quaternion's
    error as a rotation angle, rad)."""
    robot = problem.robot
    if robot.vector_space:
        return _deviation(simulated, planned, missing)
    finite = np.all(np.isfinite(simulated), axis=0)
    change = np.zeros((robot.nv, simulated.shape[1]))
    for k in np.flatnonzero(finite):
        change[:, k] = robot.difference(planned[:, k], simulated[:, k])
    return np.where(finite, np.max(np.abs(change), axis=0, initial=0.0), missing)


def _deviation(simulated: np.ndarray, planned: np.ndarray, missing: float) -> np.ndarray:
    """Per column ∞-norm of the difference; ``missing`` where the simulation has no state."""
    error = np.max(np.abs(simulated - planned), axis=0, initial=0.0)
    return np.where(np.all(np.isfinite(simulated), axis=0), error, missing)
