"""Readable summaries (rich renderables) of problems, results and mode timelines. Nothing prints here."""

from __future__ import annotations

from typing import TYPE_CHECKING

from rich.console import Group
from rich.table import Table
from rich.text import Text

from cto.diagnosis import failure, next_steps, stage_line, worst_rows
from cto.modes import MODES, Timeline
from cto.result import RESIDUAL_TOLERANCE as TOLERANCE
from cto.result import Result

if TYPE_CHECKING:  # problem_summary's arguments; a result's summary needs neither (no CasADi)
    from cto.nlp import Nlp
    from cto.problem import Problem

IPOPT_SHORT = {
    "Solve_Succeeded": "ok",
    "Solved_To_Acceptable_Level": "acceptable",
    "Maximum_Iterations_Exceeded": "max iter",
    "Restoration_Failed": "restoration failed",
    "Infeasible_Problem_Detected": "infeasible",
    "Error_In_Step_Computation": "step error",
}
STATUS_STYLE = {"solved": "bold green", "solved_unphysical": "bold magenta", "inaccurate": "bold yellow", "not_converged": "bold red"}


def fit(table: Table) -> Table:
    """``table`` with every column wrapping its cells (folding a word longer than the column)
    rather than cutting them with an ellipsis: readable in a log or a terminal 80 columns wide."""
    for column in table.columns:
        column.overflow = "fold"
        column.no_wrap = False
    return table


def problem_summary(problem: Problem, nlp: Nlp) -> Table:
    t = Table(title=f"problem {problem.name}", show_header=False, title_justify="left")
    robot = problem.robot
    t.add_row("robot", f"{robot.name}: {robot.nv} DOF{' (floating base)' if robot.floating_base else ''}, {robot.total_mass:g} kg, actuated: {', '.join(problem.actuator_names) or '-'}")
    t.add_row("contacts", ", ".join(f"{c.spec.name}→{c.surface.name} (μ {c.spec.friction:g})" for c in problem.contacts) or "-")
    t.add_row("joint limits", ", ".join(f"{lim.joint} [{lim.lower:g}, {lim.upper:g}]" for lim in problem.limits) or "-")
    t.add_row("horizon", f"{problem.steps} steps, time step: {problem.time_step[0].params.__name__.removesuffix('Params')}")
    t.add_row("costs", ", ".join(c.name for c in problem.costs) or "-")
    t.add_row("dynamics", f"integrator {problem.integrator.name} (order {problem.integrator.order}), contact condition {problem.condition.name}")
    t.add_row("complementarity", f"{problem.form.name}, {problem.form.parameter} schedule {list(problem.schedule)}")
    s = nlp.sizes
    t.add_row(
        "NLP",
        f"{s['variables']} variables, {s['constraints']} constraints ({s['equalities']} equalities), "
        f"{s['complementarity_pairs']} complementarity pairs; built in {nlp.build_time:.3f} s",
    )
    return fit(t)


def starts_line(result: Result) -> str:
    """``3 starts (solver.multistart): this plan from start 2; 1 solved 25.08, 2 solved 25.08, ...``"""
    each = ", ".join(f"{s.index + 1} {s.status} {s.objective:.6g}" for s in result.starts)
    return f"{len(result.starts)} starts (solver.multistart): this plan from start {result.chosen_start + 1}; {each}"


def result_summary(result: Result) -> Group:
    head = Table(title=f"result {result.problem}", show_header=False, title_justify="left")
    head.add_row("status", Text(result.status, style=STATUS_STYLE.get(result.status, "bold")))
    if result.plan_stats is not None:
        head.add_row("plan", Text(plan_line(result)))
    head.add_row("objective", f"{result.objective:.6g}")
    for name, value in result.costs.items():
        head.add_row(f"  {name}", f"{value:.6g}")
    head.add_row("duration", f"{result.t[-1]:.4g} s over {result.N} steps")
    head.add_row("iterations", f"{result.iterations} Ipopt iterations")
    if result.starts:
        head.add_row("starts", Text(starts_line(result)))
    for i, line in enumerate(result.adaptations):
        head.add_row("adapted" if i == 0 else "", Text(line))
    head.add_row("time", f"build {result.build_time:.3f} s, solve {result.solve_time:.3f} s")
    stages = Table(
        "#", "ε or ρ", "method", "iter", "Ipopt", "objective", "max|αH|", "s",
        title="schedule", title_justify="left",
    )
    for i, s in enumerate(result.stages):
        stages.add_row(
            str(i + 1),
            f"{s.parameter:.1e}",
            s.method,
            str(s.iterations),
            Text(IPOPT_SHORT.get(s.status, s.status), style="green" if s.success else "red"),
            f"{s.objective:.6g}",
            f"{s.complementarity:.1e}",
            f"{s.wall_time:.3f}",
        )
    parts: list[Table] = [head, stages]
    if result.residuals is not None:
        r = result.residuals
        res = Table("residual", "value", "limit", title="physics check (independent of the solver)", title_justify="left")
        for name, value, bad in (
            ("dynamics (eq. 7)", r.dynamics, r.dynamics > TOLERANCE),
            ("complementarity max |G H|", r.complementarity, r.complementarity > TOLERANCE),
            ("min G (gaps, cone, slack)", r.min_gap, r.min_gap < -TOLERANCE),
            ("min H (forces, γ)", r.min_force, r.min_force < -TOLERANCE),
            ("bounds violation", r.bounds, r.bounds > TOLERANCE),
            ("constraint rows violation", r.constraints, r.constraints > TOLERANCE),
        ):
            limit = f"≥ {-TOLERANCE:.0e}" if name.startswith("min") else f"≤ {TOLERANCE:.0e}"
            res.add_row(name, Text(f"{value:.2e}", style="red" if bad else "green"), limit)
        parts.append(res)
    found = failure(result)
    if found is not None:
        d = Table(show_header=False, title="why it failed, and what to try", title_justify="left")
        if found.first_failed and found.first_failed != found.stage:
            first = result.stages[found.first_failed - 1]
            d.add_row("first failure", f"stage {found.first_failed}/{found.stages} ({first.method}, ε = {first.parameter:g}): Ipopt {first.status}")
        d.add_row("failed stage", Text(f"{stage_line(result)}: Ipopt {found.ipopt}"))
        for i, line in enumerate(worst_rows(result)):
            d.add_row("worst rows" if i == 0 else "", Text(line, style="red"))
        for i, line in enumerate(next_steps(found)):
            d.add_row("next steps" if i == 0 else "", Text(line))  # Text: u[x] is no markup
        parts.append(d)
    if result.energy is not None:
        e = Table("energy (J)", "value", title="energy audit: ΔKE + ΔPE + ΔE_elastic = work − damping − step dissipation + discretisation", title_justify="left")
        for name, value in result.energy.as_dict().items():
            e.add_row(name.replace("_", " "), f"{value:.4g}")
        parts.append(e)
    if result.gait is not None:
        g = result.gait
        w = Table(show_header=False, title="gait", title_justify="left")
        w.add_row("stride, speed", f"{g.stride:.3g} m in {g.duration:.3g} s, {g.speed:.3g} m/s")
        w.add_row("stance", ", ".join(f"{f} {100 * s:.0f} %" for f, s in g.stance.items()))
        w.add_row("single support, flight", f"{100 * g.single_support:.0f} %, {100 * g.flight:.0f} % of the steps")
        w.add_row("sliding steps", str(g.sliding_steps))
        w.add_row("swing clearance", ", ".join(f"{f} {1000 * c:.1f} mm" for f, c in g.swing_clearance.items()))
        parts.append(w)
    if result.verdict.checks:
        v = Table("check", "value", "limit", title="physical verdict (energy audit, replay, bodies)", title_justify="left")
        for c in result.verdict.checks:
            unit = "" if c.unit == "ratio" else f" {c.unit}"
            v.add_row(c.name, Text(f"{c.value:.3g}{unit}", style="green" if c.ok else "red"), f"≤ {c.limit:.3g}{unit}")
        notes = [c.note for c in result.verdict.failing() if c.note]  # the worst offender, one line each
        if notes:
            v.caption, v.caption_justify, v.caption_style = "\n".join(notes), "left", "red"
        parts.append(v)
    return Group(*(fit(p) for p in parts))


def plan_line(result: Result) -> str:
    """Which stage produced the plan and what Ipopt said of it, one line."""
    stage = result.plan_stats
    assert stage is not None and result.residuals is not None
    where = f"from {stage_line(result)}"
    if result.status in ("solved", "solved_unphysical") and not stage.success:
        return f"{where}: residuals hold although Ipopt stopped with {stage.status}"
    return f"{where}: Ipopt {stage.status}"


def timeline_summary(tl: Timeline) -> Table:
    t = Table("row", "segments (mode start–end s)", title=f"mode timeline: {tl.distinct_modes()} distinct aggregate modes", title_justify="left")
    for name, segments in tl.segments().items():
        text = Text()
        for i, seg in enumerate(segments):
            if i:
                text.append(" → ")
            text.append(seg.mode, style=MODES[seg.mode].terminal)
            text.append(f" {seg.start:.3g}–{seg.end:.3g}")
        t.add_row(name, text)
    return fit(t)
