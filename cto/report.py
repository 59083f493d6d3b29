"""Readable summaries (rich renderables) of problems, results, mode timelines, regression runs
and replays. Nothing prints here."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

from rich import box
from rich.console import Group
from rich.table import Table
from rich.text import Text

from cto.diagnosis import KEEP_OUT_ADVICE, failure, next_steps, stage_line, worst_rows
from cto.modes import MODES, Timeline
from cto.result import BODIES_CHECK, Residuals, Result
from cto.result import RESIDUAL_TOLERANCE as TOLERANCE

T = TypeVar("T")

if TYPE_CHECKING:  # for annotations: a result's summary needs no CasADi, a replay's table no pinocchio
    from cto.nlp import Nlp
    from cto.problem import Problem
    from cto.regress import Check
    from cto.regress import Report as RegressReport
    from cto.sim.replay import Replay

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
    contacts = [(c.spec.name, f"→{c.surface.name} (μ {c.spec.friction:g})") for c in problem.contacts]
    t.add_row("contacts", ", ".join(f"{name}{said}" for name, said in numbered_runs(contacts)) or "-")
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
        if g.together:
            w.add_row("feet together", ", ".join(f"{pair} {100 * s:.0f} %" for pair, s in g.together.items()))
        parts.append(w)
    if result.verdict.checks:
        v = Table("check", "value", "limit", title="physical verdict (energy audit, replay, bodies)", title_justify="left")
        for c in result.verdict.checks:
            unit = "" if c.unit == "ratio" else f" {c.unit}"
            v.add_row(c.name, Text(f"{c.value:.3g}{unit}", style="green" if c.ok else "red"), f"≤ {c.limit:.3g}{unit}")
        notes = [c.note for c in result.verdict.failing() if c.note]  # the worst offender, one line each
        if result.verdict.fails(BODIES_CHECK):
            notes.append(KEEP_OUT_ADVICE)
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
    rows = {}
    for name, segments in tl.segments().items():
        text = Text()
        for i, seg in enumerate(segments):
            if i:
                text.append(" → ")
            text.append(seg.mode, style=MODES[seg.mode].terminal)
            text.append(f" {seg.start:.3g}–{seg.end:.3g}")
        rows[name] = text
    for name, text in numbered_runs(list(rows.items())):
        t.add_row(name, text)
    return fit(t)


def numbered_runs(rows: list[tuple[str, T]]) -> list[tuple[str, T]]:
    """``rows`` with each run of consecutive rows ``p.i``, ``p.i+1``, … ``p.j`` (the contacts of
    one ``geometry: link`` entry) whose values are equal merged into one row ``p.i–j``."""
    runs: list[list[Any]] = []  # [prefix, first, last, value], or [name, None, None, value]
    for name, value in rows:
        prefix, _, index = name.rpartition(".")
        i = int(index) if prefix and index.isdigit() else None
        last = runs[-1] if runs else None
        if i is not None and last is not None and last[1] is not None and (last[0], last[2] + 1, last[3]) == (prefix, i, value):
            last[2] = i
        else:
            runs.append([prefix, i, i, value] if i is not None else [name, None, None, value])
    return [(p if lo is None else f"{p}.{lo}" if lo == hi else f"{p}.{lo}–{hi}", value) for p, lo, hi, value in runs]


def regress_table(reports: Sequence[RegressReport]) -> Table:
    """One row per problem; a changed value reads 'baseline → now', red where it fails. Short
    headers and wrapped cells: it reads whole at 80 columns (a log, a narrow terminal)."""
    table = Table(box=box.SIMPLE_HEAD, show_edge=False, padding=0)  # the box puts a space between columns
    headers = {"problem": "problem", "status": "status", "objective": "objective", "residuals": "resid.",
               "physical": "physical", "modes": "modes", "iterations": "iter", "wall_time": "time"}
    for group, header in headers.items():
        left = group in ("problem", "status", "physical", "modes")
        table.add_column(header, justify="left" if left else "right", min_width=len(header))
    rows = []
    for r in reports:
        cells = [Text(Path(r.name).stem, style="green" if r.ok else "bold red")]
        for group in list(headers)[1:]:
            cells.append(_regress_cell(group, [c for c in r.checks if c.quantity.split(".")[0] == group]))
        rows.append(cells)
        table.add_row(*cells)
    fit(table)
    for i, column in enumerate(table.columns):  # as narrow as the longest word: wrap between words
        column.max_width = max([len(column.header), *(len(w) for row in rows for w in row[i].plain.split())])
    return table


def _regress_cell(group: str, checks: list[Check]) -> Text:
    """A table cell for the checks of one group (``residuals`` covers ``residuals.<name>``, ...)."""
    failed = [c for c in checks if not c.ok]
    if not checks:  # e.g. no mode rows in a contact-free problem without limits
        return Text("-")
    first = checks[0]
    if group == "physical":
        held = sum(bool(c.current) for c in checks)
        text = " ".join(c.quantity.removeprefix("physical.") for c in failed) if failed else f"{held}/{len(checks)} hold"
        return Text(text, style="bold red" if failed else "")
    if group == "residuals":
        worst = Residuals(**{c.quantity.split(".", 1)[1]: c.current for c in checks}).worst()
        text = ", ".join(c.quantity.split(".", 1)[1] for c in failed) if failed else f"{worst:.1e}"
    elif group == "modes":
        similarity = f"{first.measure:.2f}" if first.measure is not None else "same"
        text = ", ".join(c.quantity.removeprefix("modes.") for c in failed) if failed else similarity
    elif group == "wall_time":
        text = f"{first.current:.3g}s ×{first.measure:.2g}"
    else:
        show = ("{:.6g}" if group == "objective" else "{}").format
        text = f"{show(first.baseline)} → {show(first.current)}" if first.changed else show(first.current)
    return Text(text, style="red" if failed else "")


def replay_table(result: Result, replay: Replay) -> Table:
    """A row per step k = 1..N (ending at knot k, time t_k s): the one-step and the rollout
    deviations (∞-norms, m or rad, m/s or rad/s) and the one-step ratios, red above the limit."""
    from cto.sim.replay import RATIO_LIMIT

    title = f"{result.problem}: simulated vs planned (∞-norms, m or rad, m/s or rad/s)"
    table = Table(box=box.SIMPLE_HEAD, pad_edge=False, collapse_padding=True, title=title, title_justify="left")
    for column in ("step", "t s", "one-step Δq", "Δv", "q ratio", "v ratio", "rollout Δq", "Δv", ""):
        table.add_column(column, justify="right")

    def ratio(x: float) -> Text:
        return Text(_deviation(x), style="" if x <= RATIO_LIMIT else "bold red")

    for k in range(result.N):
        flag = "flagged (event)" if replay.at_event[k] else "flagged"
        table.add_row(
            str(k + 1),
            f"{replay.t[k + 1]:.3f}",
            _deviation(replay.one_step_position[k]),
            _deviation(replay.one_step_velocity[k]),
            ratio(replay.position_ratio[k]),
            ratio(replay.velocity_ratio[k]),
            _deviation(replay.rollout_position[k + 1]),
            _deviation(replay.rollout_velocity[k + 1]),
            Text(flag, style="red") if replay.flagged[k] else "",
        )
    return table


def replay_verdict(result: Result, replay: Replay) -> str:
    """The replay's verdict, one line (rich markup): consistent or the flagged steps, the
    largest one-step ratios and how far the rollout got."""
    from cto.sim.replay import RATIO_LIMIT

    summary = replay.check()
    flagged = ", ".join(map(str, summary.flagged))
    events = summary.flagged_at_events
    at_events = f"; at an event: {', '.join(map(str, events))}" if events else ""
    verdict = "[green]consistent[/]" if summary.consistent else f"[red]flagged[/] (steps {flagged}{at_events})"
    return (
        f"{verdict}: max one-step ratio position {summary.max_position_ratio:.2g}, velocity "
        f"{summary.max_velocity_ratio:.2g} (limit {RATIO_LIMIT:g}); rollout {summary.rollout_steps}/{result.N} steps, "
        f"final Δq {_deviation(summary.rollout_position)}"
    )


def _deviation(x: float) -> str:
    """A deviation or ratio, '—' where there is none (NaN)."""
    return "—" if math.isnan(x) else f"{x:.1e}"
