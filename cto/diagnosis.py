"""Why a solve failed and what to try: facts read off a :class:`Result`, and one table of rules.

A rule matches the failure's facts (the stage that produced the plan, what Ipopt said of it,
the schedule, the actuators at their limits) and gives short next steps; every matching rule
speaks, in the table's order. ``docs/troubleshooting.md`` lists the rules rendered from the
same table (:func:`troubleshooting_markdown`; a test keeps the two equal). Nothing prints here.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from cto.result import RESIDUAL_TOLERANCE, Result

FAILED = ("not_converged", "inaccurate")
MAX_ROWS = 5  # worst rows shown
ITERATION_CAPS = {"Maximum_Iterations_Exceeded", "Maximum_CpuTime_Exceeded", "Maximum_WallTime_Exceeded"}


@dataclass(frozen=True)
class Failure:
    """The facts of a failed result that the rules read. ``stage``: 1-based number of the stage
    that produced the plan, of ``stages``; ``parameter``: its ε; ``schedule``: every stage's ε,
    once each, in order; ``previous_ok``: the stage before it (at another ε) converged;
    ``saturated``: the actuators at their effort limit in some interval (``u[x] (effort 20)``);
    ``first_failed``, ``first_ipopt``, ``first_parameter``: the first stage that Ipopt did not
    solve (1-based; 0 and "" when every stage converged), what Ipopt said and its ε."""

    status: str
    ipopt: str
    stage: int
    stages: int
    method: str
    parameter: float
    first: bool
    previous_ok: bool
    schedule: tuple[float, ...]
    saturated: tuple[str, ...]
    first_failed: int = 0
    first_ipopt: str = ""
    first_parameter: float = 0.0
    starts: int = 1

    @property
    def exact(self) -> bool:
        return self.parameter == 0.0

    def said(self, *statuses: str) -> bool:
        """Ipopt said one of ``statuses`` of the plan's stage or of the first failed one."""
        return self.ipopt in statuses or self.first_ipopt in statuses

    def fields(self) -> dict[str, str]:
        """The placeholders of the advice templates."""
        at = self.first_parameter if self.first_failed else self.parameter
        return {
            "schedule": _schedule(_with_intermediate(self.schedule, self.schedule.index(at))),
            "smaller": _schedule(_smaller_last(self.schedule)),
            "saturated": ", ".join(self.saturated) or "none",
            "ending": _schedule((*self.schedule, 0.0)),
        }


@dataclass(frozen=True)
class Rule:
    """When ``applies`` to the failure, say ``advice`` (templates over :meth:`Failure.fields`).
    ``symptom`` names the case in docs/troubleshooting.md."""

    symptom: str
    applies: Callable[[Failure], bool]
    advice: tuple[str, ...]


# docs/troubleshooting.md renders every placeholder with these (a solve renders the failure's own values)
EXAMPLE_FIELDS = {
    "schedule": "[1.0e-2, 1.0e-3, 1.0e-4, 0.0]",
    "smaller": "[1.0e-2, 1.0e-3, 1.0e-5, 0.0]",
    "saturated": "u[x] (effort 20)",
    "ending": "[…, 0.0]",
}

RULES: tuple[Rule, ...] = (
    Rule(
        "infeasible in a relaxed stage",
        lambda f: f.first_ipopt == "Infeasible_Problem_Detected" and f.first_parameter != 0.0,
        (
            "the boundary states (initial, final) may contradict each other or the horizon",
            "or the actuators are too weak: raise their effort (at their limit: {saturated})",
        ),
    ),
    Rule(
        "iteration cap",
        lambda f: f.said(*ITERATION_CAPS),
        (
            "raise solver.ipopt.max_iter (default 3000)",
            "or add an intermediate ε stage: complementarity: {{schedule: {schedule}}}",
        ),
    ),
    Rule(
        "exact stage failed after a converged relaxed one",
        lambda f: f.exact and not f.first and f.previous_ok and not f.said(*ITERATION_CAPS),
        (
            "end the schedule with a smaller ε before 0: complementarity: {{schedule: {smaller}}}",
            "or try dynamics: {{contact_condition: position}}",
        ),
    ),
    Rule(
        "restoration failed",
        lambda f: f.said("Restoration_Failed"),
        (
            "start from a better initial guess, e.g. a coarser solve (fewer horizon.steps)",
            "as initial_guess: {{kind: result, file: coarse.mcap}}",
        ),
    ),
    Rule(
        "a failure from one start",
        lambda f: f.starts == 1 and f.schedule[-1] == 0.0,
        ("solve from several perturbed guesses and keep the best plan: solver: {{multistart: 4}}",),
    ),
    Rule(
        "the schedule does not end at ε = 0",
        lambda f: f.schedule[-1] != 0.0,
        ("a relaxed plan is not exact: end the schedule with 0, complementarity: {{schedule: {ending}}}",),
    ),
)


# said under the verdict of a plan that puts a link through a surface (the NLP knows contacts only)
KEEP_OUT_ADVICE = (
    "let the link touch: a contact {name, link, geometry: link, surface, friction} (its whole URDF geometry), "
    "or environment: {bodies: {contacts: auto}} to add it and solve again; or keep it out: a body_clearance "
    "constraint, or environment: {bodies: {keep_out: true}}"
)


def failure(result: Result) -> Failure | None:
    """The facts of ``result`` if it failed (``not_converged`` or ``inaccurate``), else None."""
    stage = result.plan_stats
    if result.status not in FAILED or stage is None:
        return None
    n = result.plan_stage_number
    earlier = [s for s in result.stages[: n - 1] if s.parameter != stage.parameter]
    failed = next((i for i, s in enumerate(result.stages) if not s.success), None)
    first = result.stages[failed] if failed is not None else None
    return Failure(
        status=result.status,
        ipopt=stage.status,
        stage=n,
        stages=len(result.stages),
        method=stage.method,
        parameter=stage.parameter,
        first=not earlier,
        previous_ok=bool(earlier) and earlier[-1].success,
        schedule=tuple(dict.fromkeys(s.parameter for s in result.stages)),
        saturated=result.saturated,
        first_failed=0 if failed is None else failed + 1,
        first_ipopt="" if first is None else first.status,
        first_parameter=0.0 if first is None else first.parameter,
        starts=max(1, len(result.starts)),
    )


def next_steps(f: Failure) -> list[str]:
    """The advice of every rule that applies to ``f``, in the table's order."""
    values = f.fields()
    return [line.format(**values) for rule in RULES if rule.applies(f) for line in rule.advice]


def worst_rows(result: Result, count: int = MAX_ROWS) -> list[str]:
    """The worst named rows beyond tolerance, one short line each: ``dynamics: momentum x at 12: 3.2e-02``."""
    rows = [r for r in result.worst_rows if r.value > RESIDUAL_TOLERANCE][:count]
    return [f"{r.kind}: {r.name}" + (f" at {r.step}" if r.step is not None else "") + f": {r.value:.1e}" for r in rows]


def stage_line(result: Result) -> str:
    """``stage 3/3 (active set, ε = 0)``: the stage whose iterate is the plan."""
    stage = result.plan_stats
    assert stage is not None
    return f"stage {result.plan_stage_number}/{len(result.stages)} ({stage.method}, ε = {stage.parameter:g})"


def troubleshooting_markdown() -> str:
    """The list of rules that docs/troubleshooting.md keeps, line for line."""
    lines = []
    for rule in RULES:
        advice = "; ".join(line.format(**EXAMPLE_FIELDS) for line in rule.advice)
        lines.append(f"- **{rule.symptom}**: {advice}")
    return "\n".join(lines)


def _schedule(values: tuple[float, ...]) -> str:
    return "[" + ", ".join("0.0" if v == 0 else f"{v:.1e}" for v in values) + "]"


def _with_intermediate(schedule: tuple[float, ...], i: int) -> tuple[float, ...]:
    """``schedule`` with a stage between stage i and the one before: their geometric mean, or a
    tenth of the previous ε before an exact stage (or 1e-2 before a first stage)."""
    before = schedule[i - 1] if i > 0 else None
    here = schedule[i]
    if before is None:
        return (max(10 * here, 1e-2), *schedule) if here else (1e-2, *schedule)
    middle = (before * here) ** 0.5 if here > 0 else before / 10
    return (*schedule[:i], middle, *schedule[i:])


def _smaller_last(schedule: tuple[float, ...]) -> tuple[float, ...]:
    """``schedule`` with an ε a hundred times smaller than the last relaxed one before 0."""
    relaxed = [v for v in schedule if v > 0]
    return (*relaxed, (relaxed[-1] if relaxed else 1.0) / 100, 0.0)
