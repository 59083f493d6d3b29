"""Solving the NLP along the relaxation schedule: one NLP, Ipopt, primal–dual warm starts.

Failure is a value: ``solve`` always returns a :class:`Result` whose ``status`` says what
happened; progress is reported as events to a callback (the CLI renders them).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import casadi as ca
import numpy as np

from cto.nlp import Nlp
from cto.passive.terms import extras as passive_extras
from cto.problem import Problem
from cto.result import Result, StageStats, Start

# Measured on the brick and the walker (see DESIGN.md): MUMPS without permuting scaling is
# ~3x cheaper per iteration; a tight bound_relax_factor keeps complementarity exact under
# large forces; the warm stages start close to the solution, so a small barrier parameter
# and small pushes keep Ipopt from walking away from it.
IPOPT_DEFAULTS: dict[str, Any] = {
    "linear_solver": "mumps",
    "mumps_permuting_scaling": 0,
    # AMF ordering: MUMPS's automatic choice takes METIS for larger KKT systems (the brick past
    # N = 80, the walker past N = 30), whose factors are 25-30 % larger there and grow faster
    # than N; AMF's grow linearly (bench/scaling.py). It is what the automatic choice already
    # picks for every shipped problem.
    "mumps_pivot_order": 2,
    "mu_strategy": "adaptive",
    "bound_relax_factor": 1e-10,
    "tol": 1e-8,
    "constr_viol_tol": 1e-9,
    "max_iter": 3000,
    "print_level": 0,
    "sb": "yes",
}
IPOPT_WARM: dict[str, Any] = {
    "warm_start_init_point": "yes",
    "mu_init": 1e-4,
    "warm_start_bound_push": 1e-6,
    "warm_start_bound_frac": 1e-6,
    "warm_start_slack_bound_push": 1e-6,
    "warm_start_slack_bound_frac": 1e-6,
    "warm_start_mult_bound_push": 1e-6,
}
# Feasible_Point_Found: Ipopt solved a square problem (as many equalities as free variables: an
# active-set stage of a passive problem, a simulation) through restoration; its feasible point is
# its solution.
SUCCESS = {"Solve_Succeeded", "Solved_To_Acceptable_Level", "Feasible_Point_Found"}
# An exact stage whose fixed active set is right took 7-223 iterations on the shipped problems
# and the brick up to N = 160; a wrong one (read off a relaxed optimum that spreads a stick-slide
# switch over several intervals: the brick at N >= 80, the step-up and gap walkers) has no
# multipliers and ran the whole max_iter = 3000 before the relaxed fallback, which starts from the
# same point whatever the attempt did (bench/scaling.py, docs/benchmarks.md "Scaling in N").
ACTIVE_SET_MAX_ITER = 500
# A wrong active set also shows early: its primal infeasibility wanders (box3d_slide: between 0.01
# and 0.2 for 500 iterations, from 1.08) where a right one falls, superlinearly near the end. The
# attempt is stopped once its best infeasibility has not fallen STALL_FACTOR-fold within the last
# STALL_WINDOW iterations while still above STALL_FEASIBLE (a feasible point that only polishes
# its multipliers is left alone). The relaxed fallback starts from the same point whatever the
# attempt did, so stopping a hopeless attempt early changes the iterations, not the plan. The
# window, measured on the 21 suite and shipped problems with an active-set stage: a window of 25
# stops two right active sets (walker_gap's at 39 of its 58 iterations, walker's at 61 of 111),
# 50 none; 75 keeps a margin and stops the four wrong ones (box3d_slide, box3d_slide_spin,
# box3d_tumble, arm_push_box) after 107-131 iterations instead of 411-500.
STALL_WINDOW = 75
STALL_FACTOR = 10.0
STALL_FEASIBLE = 1e-6
# The relaxed stage at ε = 0 (the fallback) has no multipliers at its solution, and Ipopt may
# then spend thousands of iterations on dual infeasibility at a point whose primal part hardly
# moves (Go1 trotting, problems/go1_gait.yaml: from iteration ~1,140 to its end at 2,085 the
# objective fell by 1.5e-5 relatively, inf_pr below 3e-8, complementarity 6e-8 to 8e-8 all
# along). The stage is stopped once, over the last SETTLE_WINDOW iterations, its objective has
# changed by at most SETTLE_OBJECTIVE relatively, its primal infeasibility stayed at most
# STALL_FEASIBLE and its best complementarity has not fallen STALL_FACTOR-fold: the plan is then
# judged by its residuals and verdict (:mod:`cto.pipeline`), as it would be at max_iter.
SETTLE_WINDOW = 200
SETTLE_OBJECTIVE = 1e-5
# The penalty rule (Adaptation.penalty): ρ = PENALTY_FACTOR × the largest relaxed-row multiplier;
# a right active set read off the penalised optimum took 4-8 iterations on the problems measured,
# a wrong one ran to the cap or ended infeasible within 24.
PENALTY_FACTOR = 10.0
PENALTY_FLOOR = 1.0  # ρ at least this: a passive problem's objective is 0 and its multipliers ~1e-7
PENALTY_MAX_ITER = 500
PENALTY_ACTIVE_SET_MAX_ITER = 50


@dataclass(frozen=True)
class Adaptation:
    """How the schedule answers a stage that fails; a stage that succeeds changes nothing, so a
    schedule whose stages all succeed runs exactly as written. At most ``insertions`` stages are
    inserted in one solve (the rules share them); past that a failure is handed on as before
    (the next stage starts from the failed stage's end point). Measured with bench/suite.py on
    the suite and the shipped files without their tuning (docs/suite.md, issue 21).

    - **backtrack** (a relaxed stage ε > 0 fails after one that succeeded at ε_good > ε:
      infeasible, restoration failed, the iteration cap): go back to that stage's end point and
      solve at √(ε_good ε) first, then at ε again. A failed first stage is handed on as before:
      retrying it from the guess at 10 ε, 100 ε, … found go1_walk infeasible up to ε = 10 (its
      infeasibility is not the relaxation's) and cost 3.6x the iterations.
    - **cap** (``relaxed_max_iter``): a relaxed stage ε > 0 after one that succeeded is stopped
      after this many iterations (Ipopt's ``max_iter`` still applies where smaller), so a stuck
      stage hands over to backtracking early instead of running to max_iter (arm_push_box's
      ε = 1e-3 ran 3,000); None: no cap of our own. Not the first stage: there is nothing to go
      back to, and box_drop's first stage converges after 2,253.
    - **exact** (the active-set attempt at ε = 0 fails after a relaxed stage that succeeded at
      ε_good): solve at ``exact_factor`` ε_good from that stage's end point and fix the active set
      read off there, with at most ``exact_retry_max_iter`` iterations (a right active set took
      5-12 on the suite), once per solve; then the plain relaxed ε = 0 fallback as before.
      Repeating it (ε/10, /100, /1000) found no active set on box3d_slide_spin and finger_push
      and cost 500 iterations each time. Measured once: box_push 1,532 → 294 iterations,
      gripper_lift 1,338 → 548, tall_box_tip 191 → 158, arm_push_box solved (with backtrack);
      but finger_push 1,046 → 1,446, box3d_slide_spin 529 → 644, box3d_tumble 1,053 → 1,147
      (where the plain fallback is cheap). Off by default (``exact_retries = 0``): it helps three
      problems and hurts three, and a retried active set may end at Ipopt's acceptable level,
      a less exact plan than the fallback's (the passive tipping box's normal-work identity held
      to 5e-7 J instead of 1e-9).
    - **penalty** (the active-set attempt at ε = 0 fails, after a relaxed stage at ε_r > 0): from
      that stage's end point, solve at ε_r again with ρ Σ α_i H_i added to the objective, ρ ten
      times the largest multiplier of the relaxed rows α_i H_i ≤ ε_r there (an exact ℓ1 penalty
      is exact once ρ exceeds the multipliers), then fix the active set read off that point, at
      most :data:`PENALTY_ACTIVE_SET_MAX_ITER` iterations; if that fails too, the plain relaxed
      ε = 0 fallback from the first attempt's start, as before. Where the objective is constant
      (a passive problem: a simulation) the penalised stage comes first, before any active-set
      attempt: every point of the relaxed set is optimal there, so the active set read off the
      relaxed optimum is arbitrary, and ρ is at least :data:`PENALTY_FLOOR` (the multipliers are
      ~1e-7). Measured from the defaults: tall_box_tip 86 → 40 iterations, box3d_slide 172 → 58,
      box3d_tumble 217 → 98, box3d_slide_spin 179 → 50 (free_fall, the inclines and box_drop pay
      11-14 more). With a cost, after a failed attempt (the shipped files without their schedule
      and guess): box_push 1,532 → 293 iterations (objective 39.352 → 39.325), gripper_lift
      1,328 → 549 (8.887 → 8.907); where the active set read off the penalised point fails too,
      the penalised stage and that attempt are lost: finger_push 649 → 945, the Go1 trot
      (problems/go1_gait.yaml) 1,647 → 2,042.
    """

    insertions: int = 3
    relaxed_max_iter: int | None = 1000
    penalty: bool = True
    exact_factor: float = 0.1
    exact_retries: int = 0
    exact_retry_max_iter: int = 100

    def backtrack(self, p: float, good: tuple[_Start, float] | None, stage: StageStats, inserted: int) -> float | None:
        """The ε to insert before retrying the failed relaxed stage at ``p`` (None: no retry)."""
        if stage.success or p <= 0 or inserted >= self.insertions or good is None or good[1] <= p:
            return None
        return float(np.sqrt(good[1] * p))

    def smaller_before_exact(self, good: tuple[_Start, float] | None, inserted: int, retried: int) -> float | None:
        """The ε to solve at before retrying a failed active-set attempt (None: the fallback)."""
        if good is None or good[1] <= 0 or inserted >= self.insertions or retried >= self.exact_retries:
            return None
        return self.exact_factor * good[1]


ADAPTATION = Adaptation()


@dataclass(frozen=True)
class Building:
    """The NLP of ``problem`` is about to be built (transcription and derivatives):
    seconds on large problems, before any stage starts."""

    problem: str


@dataclass(frozen=True)
class StageStarted:
    stage: int
    stages: int
    parameter: float


@dataclass(frozen=True)
class Iteration:
    stage: int
    iteration: int
    parameter: float
    objective: float
    inf_pr: float
    complementarity: float


@dataclass(frozen=True)
class StageFinished:
    stage: int
    stats: StageStats


@dataclass(frozen=True)
class Built:
    """The NLP is built, before any stage: the renderer shows the problem table (with its size) then."""

    problem: Problem
    nlp: Nlp


@dataclass(frozen=True)
class StartDone:
    """One start of a multistart solve (``solver.multistart``) has ended, of ``total``."""

    start: Start
    total: int


@dataclass(frozen=True)
class SolverReady:
    """The derivatives (gradient, Jacobian, Hessian of the Lagrangian) and both Ipopt instances
    are built: the end of the set-up."""


@dataclass(frozen=True)
class RunTimed:
    """Where one Ipopt run of stage ``stage`` spent its ``wall`` seconds (``cpu``: this process's
    CPU seconds over it): ``evaluations`` (wall s) by NLP function (``f``, ``g``, ``grad_f``,
    ``jac_g``, ``hess_l``: CasADi's own clocks) and ``callback`` (wall s), cto's progress
    callback once per iteration; the rest is Ipopt itself (its linear solver and its algebra)."""

    stage: int
    wall: float
    cpu: float
    iterations: int
    evaluations: dict[str, float]
    callback: float


Event = Building | Built | StartDone | SolverReady | StageStarted | Iteration | RunTimed | StageFinished


@dataclass(frozen=True)
class _Start:
    """A primal–dual point to start a stage from."""

    x: np.ndarray
    lam_x: np.ndarray
    lam_g: np.ndarray
OnEvent = Callable[[Event], None]


def stalled(infeasibility: list[float]) -> bool:
    """The best primal infeasibility of a stage so far (``infeasibility``, one per iteration) has
    not fallen :data:`STALL_FACTOR`-fold over the last :data:`STALL_WINDOW` iterations and is
    still above :data:`STALL_FEASIBLE`."""
    if len(infeasibility) <= STALL_WINDOW:
        return False
    best = min(infeasibility)
    before = min(infeasibility[: len(infeasibility) - STALL_WINDOW])
    return best > STALL_FEASIBLE and best * STALL_FACTOR > before


def settled(objective: list[float], infeasibility: list[float], complementarity: list[float]) -> bool:
    """Over the last :data:`SETTLE_WINDOW` iterations (one entry each) the objective has changed
    by at most :data:`SETTLE_OBJECTIVE` relatively, every primal infeasibility is at most
    :data:`STALL_FEASIBLE`, and the best complementarity has not fallen :data:`STALL_FACTOR`-fold."""
    if len(objective) <= SETTLE_WINDOW:
        return False
    window = slice(len(objective) - SETTLE_WINDOW, None)
    f = objective[window]
    flat = max(f) - min(f) <= SETTLE_OBJECTIVE * max(1.0, abs(f[-1]))
    feasible = max(infeasibility[window]) <= STALL_FEASIBLE
    before = min(complementarity[: len(complementarity) - SETTLE_WINDOW])
    return flat and feasible and min(complementarity) * STALL_FACTOR > before


class _Progress(ca.Callback):
    """Ipopt's intermediate callback: reports each iteration as an :class:`Iteration` event."""

    def __init__(self, nlp: Nlp, report: Callable[[np.ndarray, float, np.ndarray], bool]) -> None:
        ca.Callback.__init__(self)
        self._n = {"x": nlp.x.shape[0], "g": nlp.g.shape[0], "p": 1}
        self._report = report
        self.construct("progress", {})

    def get_n_in(self) -> int:
        return ca.nlpsol_n_out()

    def get_n_out(self) -> int:
        return 1

    def get_name_in(self, i: int) -> str:
        return ca.nlpsol_out(i)

    def get_name_out(self, i: int) -> str:
        return "ret"

    def get_sparsity_in(self, i: int) -> ca.Sparsity:
        name = ca.nlpsol_out(i)
        size = {"f": 1, "x": self._n["x"], "lam_x": self._n["x"], "g": self._n["g"], "lam_g": self._n["g"]}.get(name, 1)
        return ca.Sparsity.dense(size, 1)

    def eval(self, arg: list[ca.DM]) -> list[ca.DM]:
        names = [ca.nlpsol_out(i) for i in range(ca.nlpsol_n_out())]
        values = dict(zip(names, arg))
        stop = self._report(np.array(values["x"]).ravel(), float(values["f"]), np.array(values["g"]).ravel())
        return [ca.DM(1 if stop else 0)]  # non-zero: Ipopt stops with User_Requested_Stop


class Solver:
    """The Ipopt instances of one NLP: ``cold`` for the first stage, ``warm`` for the rest."""

    def __init__(
        self, nlp: Nlp, ipopt: dict[str, Any], on_event: OnEvent | None = None, adapt: Adaptation | None = None,
        numbered_after: int = 0,
    ) -> None:
        """``adapt``: the rules that answer a failed stage (None: the schedule runs as written,
        failures and all). ``numbered_after``: the stages of the plan before this solver's (a
        refinement's coarser levels, an earlier round's): its notes number stages after them."""
        self.nlp = nlp
        self.numbered_after = numbered_after
        self.adapt = adapt
        self.on_event = on_event
        self.options = {**IPOPT_DEFAULTS, **ipopt}
        self._stage = 0
        self._parameter = 0.0
        self._iteration = 0
        self._limit: int | None = None  # iterations of the current stage before it is stopped
        self._trace: list[float] = []
        self._infeasibility: list[float] = []  # the current stage's inf_pr per iteration
        self._objective: list[float] = []  # and its objective
        self._stall = False  # the current stage is stopped when it stalls (an active-set attempt)
        self._settle = False  # or when it settles (the relaxed stage at the exact parameter)
        self._lbg, self._ubg = nlp.lbg, nlp.ubg  # the bounds on g of the stage being solved
        # the end point of every run of the last ``solve``, one per StageStats it returned (a
        # failed active-set attempt included): the pipeline may take an earlier exact one as the plan
        self.iterates: list[np.ndarray] = []
        problem = {"x": nlp.x, "p": nlp.p, "f": nlp.f, "g": nlp.g}
        self._callback = _Progress(nlp, self._report)
        self._derivatives = derivatives(nlp)
        self.constant_objective = not ca.depends_on(nlp.f, nlp.x)  # a passive problem: nothing to minimise
        common: dict[str, Any] = {
            "print_time": False,
            "error_on_fail": False,
            "iteration_callback": self._callback,
            **self._derivatives,
        }
        self.cold = ca.nlpsol("cto_cold", "ipopt", problem, {**common, "ipopt": self.options})
        self.warm = ca.nlpsol("cto_warm", "ipopt", problem, {**common, "ipopt": {**IPOPT_WARM, **self.options}})
        self._emit(SolverReady())

    def _report(self, x: np.ndarray, f: float, g: np.ndarray) -> bool:
        nlp = self.nlp
        inf_pr = float(np.max(np.maximum(self._lbg - g, 0) + np.maximum(g - self._ubg, 0), initial=0.0))
        comp = float(np.max(np.abs(np.array(nlp.complementarity(x))), initial=0.0))
        self._trace.append(comp)
        self._infeasibility.append(inf_pr)
        self._objective.append(f)
        self._emit(Iteration(self._stage, self._iteration, self._parameter, f, inf_pr, comp))
        self._iteration += 1
        return (
            (self._limit is not None and self._iteration > self._limit)
            or (self._stall and stalled(self._infeasibility))
            or (self._settle and settled(self._objective, self._infeasibility, self._trace))
        )

    def solve(
        self, schedule: tuple[float, ...], x0: np.ndarray, warm: bool = False
    ) -> tuple[np.ndarray, list[StageStats], list[dict[str, float]]]:
        """Run the schedule from ``x0``; returns the last iterate, stage stats and per-iteration log
        (every run's end point is kept in :attr:`iterates`).

        The stage at the form's ``exact_at`` parameter (ε = 0 for ``relaxed``) is first tried
        with the active set of the previous stage fixed: each pair's smaller side is bounded to
        0, which makes complementarity exact and the NLP regular (at ε = 0 the relaxed NLP has
        no multipliers and Ipopt spends its iterations chasing dual infeasibility). If that
        fails, or runs past :data:`ACTIVE_SET_MAX_ITER`, the stage is solved as the plain relaxed
        NLP from the same start. Without any pair (a contact-free problem without joint limits)
        there is no active set to fix.

        Failed stages are answered by the rules of :attr:`adapt` (:class:`Adaptation`): each
        stage it inserts carries its reason in ``StageStats.adapted``. A schedule whose stages
        all succeed runs exactly as written.

        ``warm``: ``x0`` is already near a solution (a coarser grid's optimum, :mod:`cto.refine`,
        or a result under ``solver.warm_start``), so the first stage too uses the warm Ipopt
        options and may be the exact stage.
        """
        nlp = self.nlp
        rules = self.adapt
        initial = _Start(x0, np.zeros_like(x0), np.zeros(nlp.g.shape[0]))
        start = initial
        # the last stage that Ipopt solved: (its end point, its parameter); None before any
        good: tuple[_Start, float] | None = None
        queue: list[tuple[float, str]] = [(p, "") for p in schedule]  # (parameter, why it was inserted)
        inserted = retried = 0  # stages inserted by any rule; retries of the active set
        stages: list[StageStats] = []
        log: list[dict[str, float]] = []
        self.iterates = []
        i = 0
        while i < len(queue):
            p, why = queue[i]
            self._emit(StageStarted(i, len(queue), p))
            lbg, ubg = self._stage_bounds(p)
            cold = start is initial and not warm
            exact = nlp.form.exact_at is not None and p == nlp.form.exact_at
            if not cold and exact and nlp.pair_index.size:
                relaxed_p = queue[i - 1][0] if i > 0 else 0.0
                penalise = rules is not None and rules.penalty and relaxed_p > 0
                first: list[tuple[_Start, StageStats]] = []
                if penalise and self.constant_objective:
                    # rule "penalty", first where the objective is constant (a simulation): any point
                    # of the relaxed set is optimal, and the active set read off it is arbitrary
                    first = self._penalty_then_active_set(i, p, relaxed_p, start, lbg, ubg, log, None, self.numbered_after + len(stages))
                found = self._exact_of(first, stages)
                if found is None:
                    ubx, fixed_lbg, fixed_ubg = self._fix_active_set(start.x, lbg, ubg)
                    limit = ACTIVE_SET_MAX_ITER if not retried or rules is None else rules.exact_retry_max_iter
                    attempt = self._run(i, p, start, ubx, (fixed_lbg, fixed_ubg), "active set", log, cold, limit)
                    found = self._exact_of([attempt], stages)
                    failed = attempt[1]
                if found is None:
                    smaller = rules.smaller_before_exact(good, inserted, retried) if rules is not None else None
                    if smaller is not None:
                        # rule "exact": a smaller relaxed stage first, then the active set again
                        assert good is not None
                        said = failed.status if not failed.success else f"complementarity {failed.complementarity:.0e}"
                        note = (
                            f"stage {self.numbered_after + len(stages)} (active set, ε {p:g}) failed ({said}); "
                            f"inserted ε {smaller:.1e} after ε {good[1]:.1e} and retried the active set"
                        )
                        queue[i + 1 : i + 1] = [(smaller, note), (p, note)]
                        inserted, retried = inserted + 1, retried + 1
                        start = good[0]
                        i += 1
                        continue
                    if penalise and not first:
                        # rule "penalty": the products penalised at the relaxed ε, then the active set
                        runs = self._penalty_then_active_set(i, p, relaxed_p, start, lbg, ubg, log, failed, self.numbered_after + len(stages))
                        found = self._exact_of(runs, stages)
                if found is None:
                    found = self._run(i, p, start, nlp.ubx, (lbg, ubg), "relaxed", log, cold)
                end, stage = found
                stage = replace(stage, adapted=_joined(why, stage.adapted))
            else:
                # only where backtracking has a point to go back to: box_drop's first stage needs
                # 2,253 iterations, and stopped at 1,000 the plan was not_converged
                cap = rules.relaxed_max_iter if rules is not None and not exact and good is not None else None
                end, stage = self._run(i, p, start, nlp.ubx, (lbg, ubg), "relaxed", log, cold, cap)
                stage = replace(stage, adapted=_joined(why, stage.adapted))
            stages.append(stage)
            self.iterates.append(end.x)
            self._emit(StageFinished(i, stage))
            retry = rules.backtrack(p, good, stage, inserted) if rules is not None and not exact else None
            if retry is not None:
                # rule "backtrack": from the last good point at an ε between it and the failed one
                assert good is not None
                note = f"stage {self.numbered_after + len(stages)} (ε {p:.1e}) failed ({stage.status}); inserted ε {retry:.1e} after ε {good[1]:.1e} and retried"
                queue[i + 1 : i + 1] = [(retry, note), (p, note)]
                inserted += 1
                start = good[0]
                i += 1
                continue
            if stage.success:
                good = (end, p)
            start = end
            i += 1
        return start.x, stages, log

    def _run(
        self,
        i: int,
        p: float,
        start: _Start,
        ubx: np.ndarray,
        g_bounds: tuple[np.ndarray, np.ndarray],
        method: str,
        log: list,
        cold: bool = False,
        limit: int | None = None,
        instance: Any = None,
    ) -> tuple[_Start, StageStats]:
        nlp = self.nlp
        self._stage, self._parameter, self._iteration, self._trace, self._limit = i, p, 0, [], limit
        self._infeasibility, self._objective, self._stall = [], [], method == "active set"
        self._settle = method == "relaxed" and p == nlp.form.exact_at
        solver = instance if instance is not None else self.cold if cold else self.warm
        self._lbg, self._ubg = g_bounds
        t0, c0 = time.perf_counter(), time.process_time()
        sol = solver(x0=start.x, p=p, lbx=nlp.lbx, ubx=ubx, lbg=self._lbg, ubg=self._ubg, lam_x0=start.lam_x, lam_g0=start.lam_g)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        stats = solver.stats()
        end = _Start(*(np.array(sol[k]).ravel() for k in ("x", "lam_x", "lam_g")))
        status = str(stats.get("return_status", "unknown"))
        stage = StageStats(
            parameter=p,
            iterations=int(stats.get("iter_count", 0)),
            status=status,
            success=status in SUCCESS,
            wall_time=wall,
            objective=float(sol["f"]),
            complementarity=float(np.max(np.abs(np.array(nlp.complementarity(end.x))), initial=0.0)),
            method=method,
        )
        if status == "User_Requested_Stop" and self._settle and settled(self._objective, self._infeasibility, self._trace):
            note = f"stage at ε {p:g} stopped after {stage.iterations} iterations: objective, feasibility and complementarity"
            stage = replace(stage, adapted=f"{note} unchanged for {SETTLE_WINDOW} (Ipopt chasing multipliers)")
        log += _iteration_log(i, p, stats, self._trace)
        self._emit(RunTimed(i, wall, cpu, stage.iterations, _evaluation_times(stats), float(stats.get("t_wall_callback_fun", 0.0))))
        return end, stage

    def _exact_of(self, runs: list[tuple[_Start, StageStats]], stages: list[StageStats]) -> tuple[_Start, StageStats] | None:
        """The last of ``runs`` if it is an exact plan (Ipopt solved it, complementarity ≤ 1e-9),
        the runs before it kept in ``stages`` and :attr:`iterates`; None with all of them kept."""
        last = runs[-1] if runs and runs[-1][1].success and runs[-1][1].complementarity <= 1e-9 else None
        for end, run in runs[:-1] if last is not None else runs:
            stages.append(run)
            self.iterates.append(end.x)
        return last

    def _penalty_then_active_set(
        self, i: int, p: float, relaxed_p: float, start: _Start, lbg: np.ndarray, ubg: np.ndarray, log: list,
        failed: StageStats | None, number: int,
    ) -> list[tuple[_Start, StageStats]]:
        """Rule "penalty" (:class:`Adaptation`): the relaxed stage at ``relaxed_p`` again from
        ``start`` with ρ Σ α H in the objective, then, if Ipopt solved it, the active set read
        off its end point; the runs made (the last one the attempt that decides). ``failed``: the
        active-set attempt that failed before (None: none was made, the objective is constant)."""
        nlp = self.nlp
        multipliers = np.abs(start.lam_g[nlp.form_rows])
        rho = max(PENALTY_FACTOR * float(np.max(multipliers, initial=0.0)), PENALTY_FLOOR)
        if failed is None:
            why = "the objective is constant (a simulation: the relaxed optimum's active set is arbitrary)"
        else:
            said = failed.status if not failed.success else f"complementarity {failed.complementarity:.0e}"
            why = f"stage {number} (active set, ε {p:g}) failed ({said})"
        note = f"{why}; solved ε {relaxed_p:.0e} again with the products penalised (ρ {rho:.2g}) and fixed the active set read off there"
        bounds = self._stage_bounds(relaxed_p)
        end, stage = self._run(i, relaxed_p, start, nlp.ubx, bounds, "penalty", log, limit=PENALTY_MAX_ITER, instance=self._penalised_instance(rho))
        runs = [(end, replace(stage, adapted=note))]
        if stage.success:
            ubx, fixed_lbg, fixed_ubg = self._fix_active_set(end.x, lbg, ubg)
            after, attempt = self._run(i, p, end, ubx, (fixed_lbg, fixed_ubg), "active set", log, limit=PENALTY_ACTIVE_SET_MAX_ITER)
            runs.append((after, replace(attempt, adapted=note)))
        return runs

    def _penalised_instance(self, rho: float) -> Any:
        """The warm Ipopt instance of the NLP with ρ Σ α_i H_i added to its objective (built when
        the rule fires: its derivatives composed by :func:`penalised_derivatives`, f and g
        through the cold instance's own functions, so the NLP's graph is not built again)."""
        nlp = self.nlp
        grad_f, hess_lag = penalised_derivatives(self._derivatives, nlp, rho)
        x, p = ca.MX.sym("x", nlp.x.shape[0]), ca.MX.sym("p", nlp.p.shape[0])
        f = grad_f(x, p)[0]
        g = self.cold.get_function("nlp_g")(x, p)
        options = {
            "print_time": False,
            "error_on_fail": False,
            "iteration_callback": self._callback,
            "grad_f": grad_f,
            "jac_g": self._derivatives["jac_g"],
            "hess_lag": hess_lag,
            "ipopt": {**IPOPT_WARM, **self.options},
        }
        return ca.nlpsol("cto_penalised", "ipopt", {"x": x, "p": p, "f": f, "g": g}, options)

    def _stage_bounds(self, p: float) -> tuple[np.ndarray, np.ndarray]:
        """The bounds on g at parameter p: the switch products' rows within ±band(p)."""
        lbg, ubg = self.nlp.lbg.copy(), self.nlp.ubg.copy()
        band = self.nlp.form.band(p)
        lbg[self.nlp.switch_rows], ubg[self.nlp.switch_rows] = -band, band
        return lbg, ubg

    def _fix_active_set(self, x: np.ndarray, lbg: np.ndarray, ubg: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Upper bounds on x with the smaller (scaled) side of every pair fixed to 0, and bounds
        on g with the form's rows released (complementarity now holds through the bounds) and
        each switch product's row kept as l = 0 where its change |Δ| > ½ (a clutch that
        switches) and released where the fixed pairs hold Δ at 0 (a row 0 = 0 would leave Ipopt
        a row of zeros)."""
        ia, ih = self.nlp.pair_index.T
        zero_alpha = x[ia] <= x[ih]
        ubx = self.nlp.ubx.copy()
        ubx[ia[zero_alpha]] = 0.0
        ubx[ih[~zero_alpha]] = 0.0
        lbg, ubg = lbg.copy(), ubg.copy()
        ubg[self.nlp.form_rows] = np.inf
        rows = np.arange(len(ubg))[self.nlp.switch_rows]
        if rows.size and self.nlp.switches is not None:
            still = np.abs(np.array(self.nlp.switches(x)).ravel()) <= 0.5
            lbg[rows[still]], ubg[rows[still]] = -np.inf, np.inf
        return ubx, lbg, ubg

    def _emit(self, event: Event) -> None:
        if self.on_event is not None:
            self.on_event(event)


def penalised_derivatives(derivatives: dict[str, ca.Function], nlp: Nlp, rho: float) -> tuple[ca.Function, ca.Function]:
    """``grad_f`` and ``hess_lag`` (as :func:`derivatives` names them) of f + ρ Σ α_i H_i over the
    NLP's pairs, composed from the NLP's own: the gradient gains ρ H_i at α_i and ρ α_i at H_i,
    the Hessian's upper triangle λ_f ρ at each pair's (α_i, H_i) entry; nothing derived again."""
    ia, ih = (list(map(int, c)) for c in nlp.pair_index.T)
    n = nlp.x.shape[0]
    x, p = ca.MX.sym("x", n), ca.MX.sym("p", nlp.p.shape[0])
    lam_f, lam_g = ca.MX.sym("lam_f"), ca.MX.sym("lam_g", nlp.g.shape[0])
    pick = lambda rows, cols: ca.DM(ca.Sparsity.triplet(n, n, rows, cols), 1.0)
    f, grad = derivatives["grad_f"](x, p)
    swap = pick(ia + ih, ih + ia)  # (swap @ x)[α_i] = H_i, (swap @ x)[H_i] = α_i
    objective = f + rho * ca.dot(x[ia], x[ih])
    grad_f = ca.Function("penalised_grad_f", [x, p], [objective, grad + rho * ca.mtimes(swap, x)], ["x", "p"], ["f", "grad_f_x"])
    upper = pick([min(a, b) for a, b in zip(ia, ih)], [max(a, b) for a, b in zip(ia, ih)])
    hess = derivatives["hess_lag"](x, p, lam_f, lam_g) + lam_f * rho * upper
    hess_lag = ca.Function("penalised_hess_l", [x, p, lam_f, lam_g], [hess], ["x", "p", "lam_f", "lam_g"], ["triu_hess_gamma_x_x"])
    return grad_f, hess_lag


def _joined(*notes: str) -> str:
    """The non-empty notes of a stage, joined."""
    return "; ".join(n for n in notes if n)


def derivatives(nlp: Nlp) -> dict[str, ca.Function]:
    """Exact gradient, constraint Jacobian and Lagrangian Hessian, built once for both Ipopt
    instances (letting each nlpsol derive them doubles the set-up time)."""
    x, p = nlp.x, nlp.p
    lam_f, lam_g = ca.SX.sym("lam_f"), ca.SX.sym("lam_g", nlp.g.shape[0])
    hessian = ca.triu(ca.hessian(lam_f * nlp.f + ca.dot(lam_g, nlp.g), x)[0])
    return {
        "grad_f": ca.Function("nlp_grad_f", [x, p], [nlp.f, ca.gradient(nlp.f, x)], ["x", "p"], ["f", "grad_f_x"]),
        "jac_g": ca.Function("nlp_jac_g", [x, p], [nlp.g, ca.jacobian(nlp.g, x)], ["x", "p"], ["g", "jac_g_x"]),
        "hess_lag": ca.Function(
            "nlp_hess_l", [x, p, lam_f, lam_g], [hessian], ["x", "p", "lam_f", "lam_g"], ["triu_hess_gamma_x_x"]
        ),
    }


NLP_FUNCTIONS = ("f", "g", "grad_f", "jac_g", "hess_l")


def _evaluation_times(stats: dict[str, Any]) -> dict[str, float]:
    """Wall seconds in each NLP function over one Ipopt run, from CasADi's ``t_wall_nlp_*``."""
    return {name: float(stats.get(f"t_wall_nlp_{name}", 0.0)) for name in NLP_FUNCTIONS}


def _iteration_log(stage: int, parameter: float, stats: dict[str, Any], trace: list[float]) -> list[dict[str, float]]:
    """Ipopt's own per-iteration numbers, with the complementarity residual seen by the callback."""
    it = stats.get("iterations", {})
    rows = zip(it.get("obj", []), it.get("inf_pr", []), it.get("inf_du", []), trace)
    return [
        {
            "stage": stage,
            "parameter": parameter,
            "iteration": k,
            "objective": float(o),
            "inf_pr": float(a),
            "inf_du": float(b),
            "complementarity": c,
        }
        for k, (o, a, b, c) in enumerate(rows)
    ]


def extract(
    problem: Problem, nlp: Nlp, x: np.ndarray, stages: list[StageStats], status: str, plan_stage: int | None = None
) -> Result:
    """Named arrays of a solution vector, the end point of ``stages[plan_stage]`` (None: the last)."""
    vals = nlp.layout.unpack(x)
    N = problem.steps
    h = np.array(nlp.time_steps(x)).ravel()
    nc, m = len(problem.contacts), problem.friction.dimension
    contact = {var.name: np.vstack([vals[b] for b in var.blocks]) for var in problem.friction.variables}
    knots = [np.hstack([np.zeros((a.shape[0], 1)), a]) for a in contact.values()]
    # slip at knot k is that of the step ending there (the integrator's step velocity, as the
    # friction pairs see it); knot 0 has no step and uses v_0
    v = vals["v"]
    w = np.hstack([v[:, :1], problem.integrator.step_velocity(v[:, :-1], v[:, 1:])])
    outputs = (np.array(o) for o in nlp.outputs.map(N + 1)(vals["q"], w, *knots))
    # mapped outputs are concatenated knot after knot: column k * nc + i is contact i at knot k
    per_knot = lambda a, rows: a.reshape(rows, N + 1, nc).transpose(2, 0, 1)
    gap, slip, slip_velocity, tangential, force, point = (
        per_knot(a, rows) for a, rows in zip(outputs, (1, m, 3, m, 3, 3))
    )
    costs = dict(zip(nlp.cost_names, np.array(nlp.cost_terms(x)).ravel().tolist()))
    return Result(
        problem=problem.name,
        status=status,
        joint_names=problem.robot.coordinate_names,
        velocity_names=problem.robot.velocity_names,
        floating_base=problem.robot.floating_base,
        actuator_names=problem.actuator_names,
        contact_names=problem.contact_names,
        limit_names=[lim.joint for lim in problem.limits],
        t=np.concatenate([[0.0], np.cumsum(h)]),
        q=vals["q"],
        v=vals["v"],
        u=vals["u"],
        normal_force=vals["normal"],
        tangent_force=tangential[:, :, 1:],
        force_world=force[:, :, 1:],
        contact_point=point,
        gap=gap[:, 0, :],
        slip=slip,
        slip_velocity=slip_velocity,
        limit_lower=vals["limit_lower"],
        limit_upper=vals["limit_upper"],
        limit_bounds=np.array([[lim.lower, lim.upper] for lim in problem.limits]).reshape(-1, 2),
        costs=costs,
        objective=float(sum(costs.values())),
        stages=stages,
        nlp_size=dict(nlp.sizes),
        build_time=nlp.build_time,
        solve_time=sum(s.wall_time for s in stages),
        extras=contact | passive_extras(problem, vals),
        plan_stage=plan_stage,
    )
