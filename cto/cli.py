"""The ``cto`` command line. Commands parse, call the library and render; only here are
errors turned into messages and exit codes (0 solved, 1 not converged, 2 bad input)."""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.console import Console
from rich.live import Live
from rich.text import Text

from cto.errors import EXIT_BAD_INPUT, EXIT_NOT_SOLVED, EXIT_SOLVED, CtoError

if TYPE_CHECKING:
    from rich.table import Table

    from cto.problem import Problem
    from cto.solver import Event

app = typer.Typer(
    help="Contact-implicit trajectory optimization: plan through contact without a mode schedule.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
)
out = Console(highlight=False)
err = Console(stderr=True, highlight=False)

Debug = Annotated[bool, typer.Option("--debug", help="Show the full traceback of an error.")]
MaxMemory = Annotated[
    float | None,
    typer.Option(
        "--max-memory",
        min=0.001,
        help="Refuse a problem whose solve is estimated to need more memory, in GB (default: $CTO_MAX_MEMORY, "
        "else half of this machine's memory).",
    ),
]


def _print_version(value: bool) -> None:
    if value:
        from importlib.metadata import version

        typer.echo(f"cto {version('cto')}")
        raise typer.Exit()


@app.callback()
def _options(
    ctx: typer.Context,
    version: Annotated[
        bool, typer.Option("--version", callback=_print_version, is_eager=True, help="Print cto's version and exit.")
    ] = False,
) -> None:
    """Contact-implicit trajectory optimization: plan through contact without a mode schedule."""
    from cto.paths import release_locks

    ctx.call_on_close(release_locks)  # a command's output locks end with it, however it ends


def _fail(e: Exception, debug: bool) -> typer.Exit:
    if debug:
        err.print_exception()
    typer.echo(f"error: {e}", err=True)  # one line, never wrapped
    return typer.Exit(EXIT_BAD_INPUT)


def _warn(problem: Problem) -> None:
    """Run the lints (:mod:`cto.lint`): a warning is one stderr line each, an error raises."""
    from cto.lint import check as lint

    for finding in lint(problem):
        typer.echo(f"warning: {finding}", err=True)  # one line, never wrapped


def _interrupted(progress: _Progress | None, debug: bool) -> typer.Exit:
    """Ctrl-C: one line, exit 130."""
    from cto.interrupt import EXIT_INTERRUPTED

    if progress is not None:
        progress.stop()
    if debug:
        err.print_exception()
    typer.echo("interrupted: nothing written", err=True)
    return typer.Exit(EXIT_INTERRUPTED)


def _inputs(problem: Problem) -> list[Path]:
    """The files a problem reads: the problem file, its URDF and any file of its initial guess."""
    import dataclasses

    _, params = problem.guess
    guess_files = [getattr(params, f.name) for f in dataclasses.fields(params)] if dataclasses.is_dataclass(params) else []
    return [problem.file.path, problem.robot.urdf, *(p for p in guess_files if isinstance(p, Path))]


class _Progress:
    """Renders solver events: the problem table once the NLP is built, then one live line per
    stage on a terminal; elsewhere (a log, a pipe) a plain line at the first iteration of a
    stage and then at the first iteration ``every`` seconds after the last line (``clock``, s,
    is injectable for tests; Ipopt reports every iteration, so a line is at most one
    iteration late)."""

    def __init__(self, console: Console, clock: Callable[[], float] | None = None, every: float = 10.0) -> None:
        import time

        self.console = console
        self.clock = clock or time.monotonic
        self.every = every
        self.live: Live | None = None
        self.stages = 0
        self.last: float | None = None  # when the last plain line was printed

    def stop(self) -> None:
        """End the live line of an unfinished stage (an interrupted run)."""
        if self.live is not None:
            self.live.stop()

    def __call__(self, event: Event) -> None:
        # CasADi and pinocchio: not for `cto --help`
        from cto.report import problem_summary
        from cto.solver import Building, Built, Iteration, StageFinished, StageStarted, StartDone

        if isinstance(event, Building):
            self.console.print(f"building the NLP of {event.problem} …")
        elif isinstance(event, Built):
            out.print(problem_summary(event.problem, event.nlp))
        elif isinstance(event, StartDone):
            s = event.start
            mark = "[green]✓[/]" if s.status == "solved" else "[red]✗[/]"
            self.console.print(
                f"{mark} start {s.index + 1} of {event.total}: {s.status}, objective {s.objective:.6g}, "
                f"{s.iterations} iterations, {s.wall_time:.2f} s"
            )
        elif isinstance(event, StageStarted):
            self.stages = event.stages
            self.last = None
            if self.console.is_terminal:
                self.live = Live(Text(""), console=self.console, refresh_per_second=8, transient=True)
                self.live.start()
        elif isinstance(event, Iteration):
            line = (
                f"stage {event.stage + 1}/{self.stages}  {event.parameter:.0e}  iter {event.iteration:4d}  "
                f"obj {event.objective: .4e}  inf_pr {event.inf_pr:.1e}  compl {event.complementarity:.1e}"
            )
            if self.live is not None:
                self.live.update(Text(line))
            elif self.last is None or self.clock() - self.last >= self.every:
                self.last = self.clock()
                self.console.print(line, markup=False, highlight=False, soft_wrap=True)
        elif isinstance(event, StageFinished):
            if self.live is not None:
                self.live.stop()
                self.live = None
            s = event.stats
            mark = "[green]✓[/]" if s.success else "[red]✗[/]"
            self.console.print(
                f"{mark} stage {event.stage + 1}/{self.stages}  parameter {s.parameter:.0e}: {s.iterations} iterations, "
                f"{s.wall_time:.2f} s, objective {s.objective:.6g}, max |αH| {s.complementarity:.1e}  ({s.status})"
            )


def _both(*consumers: Callable[[Event], None] | None) -> Callable[[Event], None]:
    """One event consumer that hands each event to every given one."""
    present = [c for c in consumers if c is not None]

    def emit(event: Event) -> None:
        for c in present:
            c(event)

    return emit


def _profile_table(data: dict) -> Table:
    from rich.table import Table

    from cto.phases import profile_rows

    table = Table(title="where the time went", title_justify="left")
    for column, justify in (("phase", "left"), ("wall s", "right"), ("share", "right"), ("CPU s", "right")):
        table.add_column(column, justify=justify)
    for row in profile_rows(data):
        table.add_row(*row)
    return table


@app.command()
def solve(
    problem: Annotated[Path, typer.Argument(help="Problem file (.yaml, .yml or .toml).")],
    output: Annotated[Path | None, typer.Option("-o", "--output", help="Result MCAP file (default: <problem name>.mcap).")] = None,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress and no tables: one summary line.")] = False,
    strict: Annotated[
        bool, typer.Option("--strict", help="Exit 1 for a plan that solved but fails the physical verdict (solved_unphysical).")
    ] = False,
    max_vars: Annotated[
        int | None,
        typer.Option(
            "--max-variables",
            min=1,
            help="Refuse a problem whose NLP would have more variables (default: $CTO_MAX_VARIABLES, else 200000).",
        ),
    ] = None,
    max_mem: MaxMemory = None,
    keep_best: Annotated[
        bool,
        typer.Option("--keep-best", help="On Ctrl-C, write the last iterate to <output stem>.interrupted.mcap."),
    ] = False,
    profile: Annotated[
        bool, typer.Option("--profile", help="Print where the wall time went: start-up, load, build, set-up, iterations (by NLP function, callback, Ipopt), checks, write.")
    ] = False,
    profile_json: Annotated[Path | None, typer.Option("--profile-json", help="Write that breakdown as JSON to this file.")] = None,
    ipopt: Annotated[
        list[str] | None,
        typer.Option("--ipopt", metavar="NAME=VALUE", help="An Ipopt option over the file's solver.ipopt (repeatable), e.g. --ipopt max_iter=500."),
    ] = None,
    scheduler: Annotated[
        str | None,
        typer.Option("--scheduler", help="Run the starts of solver.multistart on the Dask cluster of this scheduler, e.g. tcp://HOST:8786."),
    ] = None,
    debug: Debug = False,
) -> None:
    """Solve a problem and write the trajectory and its mode timeline to an MCAP file.

    Exit status: 0 solved (physics residuals within 1e-6; also solved_unphysical, a plan that
    fails the physical verdict of energy audit and replay, unless --strict), 1 not converged or
    inaccurate (the best iterate is still written, with its status), 2 bad input, 130 interrupted (Ctrl-C stops
    the build and every stage; the output is not touched; --keep-best writes the last iterate,
    status interrupted, beside it).
    """
    import contextlib
    import dataclasses
    import json

    from cto.api import load, solve
    from cto.executors import DaskCluster
    from cto.interrupt import EXIT_INTERRUPTED, Interrupt, interrupted_path

    from cto.ipopt_options import ipopt_overrides
    from cto.paths import check_output_file, safe_name, write_text
    from cto.phases import Profile
    from cto.report import result_summary, timeline_summary
    from cto.size import check_size, max_memory, max_variables

    clock = Profile()
    clock.enter()
    progress = None if quiet else _Progress(err)
    interrupt = Interrupt(finish=keep_best)
    try:
        if profile_json is not None:
            profile_json = check_output_file(profile_json, [problem])
        overrides = ipopt_overrides(ipopt or [])
        with interrupt:
            compiled = load(problem)
            if overrides:
                compiled = dataclasses.replace(compiled, ipopt={**compiled.ipopt, **overrides})
            check_size(compiled, max_variables(max_vars), max_memory(max_mem))
            _warn(compiled)
            target = check_output_file(output or Path(f"{safe_name(compiled.name)}.mcap"), _inputs(compiled))
            with contextlib.ExitStack() as stack:
                cluster = stack.enter_context(DaskCluster(scheduler)) if scheduler else None
                run = solve(compiled, on_event=interrupt.watch(_both(progress, clock)), executor=cluster)
        clock.mark("planned")
        if interrupt.requested:
            target = interrupted_path(target)
            run = run.with_status("interrupted")
        run.save(target)
        clock.mark("written")
        if profile_json is not None:
            write_text(profile_json, json.dumps(clock.as_dict(), indent=1) + "\n")
    except CtoError as e:
        raise _fail(e, debug) from None
    except Exception:
        if not interrupt.requested:
            raise
        raise _interrupted(progress, debug) from None  # CasADi may turn the interrupt into its own error
    except KeyboardInterrupt:
        raise _interrupted(progress, debug) from None
    if interrupt.requested:
        typer.echo(f"interrupted: last iterate (not a solution) written to {target}", err=True)
        raise typer.Exit(EXIT_INTERRUPTED)
    r = run.result
    if quiet:
        out.print(f"{r.problem}: {r.status}, objective {r.objective:.6g}, {r.iterations} iterations, {r.solve_time:.2f} s → {target}")
    else:
        out.print(result_summary(r))
        out.print(timeline_summary(run.timeline))
        out.print(f"wrote {target}")
    if profile:
        out.print(_profile_table(clock.as_dict()))
    accepted = r.status == "solved" or (r.status == "solved_unphysical" and not strict)
    raise typer.Exit(EXIT_SOLVED if accepted else EXIT_NOT_SOLVED)


@app.command()
def check(
    problem: Annotated[Path, typer.Argument(help="Problem file to validate.")],
    max_vars: Annotated[
        int | None,
        typer.Option("--max-variables", min=1, help="As for `cto solve`: refuse a larger NLP before building it."),
    ] = None,
    max_mem: MaxMemory = None,
    debug: Debug = False,
) -> None:
    """Validate a problem file against its robot and build its NLP, without solving.

    Lints (cto/lint.py) print a warning line each for what a solve handles badly (a time step far
    from the robot's time scale, a free start height, ...) and refuse what it cannot solve (a
    start inside a surface, a single step). Exit status: 0 valid, 2 bad input.
    """
    from cto.problem import load
    from cto.refine import check_levels
    from cto.report import problem_summary
    from cto.size import check_size, max_memory, max_variables
    from cto.transcription import transcribe

    try:
        compiled = load(problem)
        check_size(compiled, max_variables(max_vars), max_memory(max_mem))
        _warn(compiled)
        nlp = transcribe(compiled)
        check_levels(compiled, nlp)
    except CtoError as e:
        raise _fail(e, debug) from None
    out.print(problem_summary(compiled, nlp))
    out.print(f"[green]ok[/] {problem}")


@app.command()
def inspect(
    result_file: Annotated[Path, typer.Argument(help="Result MCAP written by `cto solve`.")],
    debug: Debug = False,
) -> None:
    """Print the summary and mode timeline stored in a result file."""
    from cto.io import read_record
    from cto.report import result_summary, timeline_summary

    try:
        record = read_record(result_file)
    except CtoError as e:
        raise _fail(e, debug) from None
    out.print(f"{result_file}: problem file {record.problem_file} (sha256 {record.problem_sha256[:12]}…), "
              f"cto {record.versions.get('cto', '?')}, casadi {record.versions.get('casadi', '?')}")
    out.print(result_summary(record.result))
    out.print(timeline_summary(record.timeline))


@app.command()
def plot(
    result_file: Annotated[Path, typer.Argument(help="Result MCAP written by `cto solve`.")],
    output: Annotated[
        Path | None, typer.Option("-o", "--output", help="Directory for the PNGs, created if needed (default: <result stem>_plots/ beside the result).")
    ] = None,
    debug: Debug = False,
) -> None:
    """Draw a result file as PNGs and print the path of each (existing files are replaced).

    modes.png: the mode timeline, a row per contact and joint limit, aggregate modes numbered.
    joints.png: q, v and u of every joint.
    forces.png (with contacts): normal and tangential forces, and gaps.
    com.png (when the result holds the centre of mass): its height.

    Exit status: 0 written, 2 missing or bad result file, or a directory that cannot be written.
    """
    from cto.io import read_record
    from cto.paths import check_output_dir

    try:
        from cto.plot import plot_record

        folder = check_output_dir(output or result_file.parent / f"{result_file.stem}_plots", [result_file])
        record = read_record(result_file)
        written = plot_record(record, folder)
    except CtoError as e:
        raise _fail(e, debug) from None
    for path in written:
        out.print(str(path), markup=False, soft_wrap=True)


@app.command()
def export(
    result_file: Annotated[Path, typer.Argument(help="Result MCAP written by `cto solve`.")],
    output: Annotated[Path, typer.Option("-o", "--output", help="The file to write: out.npz (named arrays) or out.csv (a row per knot).")],
    debug: Debug = False,
) -> None:
    """Export a result file's arrays for other tools, by the output's suffix (replacing it atomically).

    .npz: every array of the result under its name in its shape (t (N+1,), q (nq, N+1), u (nu, N),
    normal_force (nc, N), gap (nc, N+1), ...), the row names and the modes per step
    (contact_modes (nc, N), ...); np.load reads it without pickles.
    .csv: a header and one row per knot: t, q, v and u by name, and per contact its normal
    force, world force, gap and mode (a value of interval k on row k, row 0 empty).

    Exit status: 0 written, 2 missing or bad result file, another suffix, or a file that cannot be written.
    """
    from cto.io import read_record
    from cto.io.export import write_export
    from cto.paths import check_output_file

    try:
        target = check_output_file(output, [result_file])
        write_export(read_record(result_file), target)
    except CtoError as e:
        raise _fail(e, debug) from None
    out.print(f"wrote {target}", markup=False, soft_wrap=True)


@app.command()
def layout(
    result_file: Annotated[
        Path | None, typer.Argument(help="Result MCAP written by `cto solve` (default: a generic layout).")
    ] = None,
    debug: Debug = False,
) -> None:
    """Print a Foxglove layout for a result file: 3D scene, joint positions, contact modes, raw state.

    `cto layout RESULT.mcap > cto-layout.json`, then import the file in Foxglove or Lichtblick
    (Layouts → Import) and open the MCAP. The format is that of Foxglove Studio 1.48 and Lichtblick.

    Exit status: 0 printed, 2 missing or bad result file.
    """
    import json

    from cto.io import read_record
    from cto.layout import layout as build_layout

    try:
        record = None if result_file is None else read_record(result_file)
    except CtoError as e:
        raise _fail(e, debug) from None
    typer.echo(json.dumps(build_layout(record), indent=2))


@app.command()
def regress(
    problems: Annotated[
        list[Path] | None,
        typer.Argument(
            help="Problem files (default: those named in the baseline, else every file in problems/).",
            show_default=False,
        ),
    ] = None,
    baseline: Annotated[Path, typer.Option("--baseline", help="Baseline file (JSON).")] = Path("regress/baseline.json"),
    update: Annotated[
        bool, typer.Option("--update", help="Solve and store the results as the baseline (other entries are kept).")
    ] = False,
    output: Annotated[
        Path | None,
        typer.Option("-o", "--output", help="Folder for the MCAP of each run (default: runs/ beside the baseline)."),
    ] = None,
    rtol: Annotated[float, typer.Option("--rtol", min=0.0, help="Relative tolerance on the objective.")] = 1e-4,
    residual_ceiling: Annotated[
        float,
        typer.Option("--residual-ceiling", min=0.0, help="Largest residual that holds (or the baseline's, if larger)."),
    ] = 1e-6,
    mode_similarity: Annotated[
        float | None,
        typer.Option(
            "--mode-similarity",
            min=0.0,
            max=1.0,
            help="Least difflib ratio of the per-step modes (default: every row's sequence exactly).",
        ),
    ] = None,
    max_slowdown: Annotated[
        float | None,
        typer.Option(
            "--max-slowdown",
            min=1.0,
            help="Fail a run this many times slower than its baseline (default: report only).",
        ),
    ] = None,
    iteration_growth: Annotated[
        float,
        typer.Option(
            "--iteration-growth",
            min=0.0,
            help="Fail a run with more than this many times its baseline's Ipopt iterations, plus 20 (0: report only).",
        ),
    ] = 1.25,
    junit: Annotated[Path | None, typer.Option("--junit", help="Also write a JUnit XML report to this file.")] = None,
    slow: Annotated[
        bool,
        typer.Option("--slow", help="Also run the baseline's entries marked slow; with --update, mark the given problems slow."),
    ] = False,
    debug: Debug = False,
) -> None:
    """Solve problems and compare each with the baseline: status, objective, residuals, mode
    sequences and Ipopt's iterations (at most --iteration-growth times the baseline's, plus 20);
    wall times are reported. Entries marked slow (long solves) run only with --slow.

    Exit status: 0 all hold (or the baseline was written), 1 a regression, 2 bad input.
    """
    from rich.markup import escape

    from cto.regress import Tolerances, run

    tol = Tolerances(rtol, residual_ceiling, mode_similarity, max_slowdown, iteration_growth or None)
    try:
        done = run(problems, baseline, tol, update=update, output=output, junit=junit, slow=slow,
                   solving=lambda path: err.status(f"solving {path}", spinner="dots"))
    except (CtoError, OSError) as e:
        raise _fail(e, debug) from None
    if update:
        for path, now in done.solved:
            line = f"{path}: {now.status}, objective {now.objective:.6g}, {now.iterations} iterations"
            out.print(f"{line}, {now.wall_time:.2f} s", markup=False, soft_wrap=True)
        out.print(f"wrote {baseline} ({len(done.solved)} updated; MCAPs in {done.runs})", markup=False, soft_wrap=True)
        raise typer.Exit(EXIT_SOLVED)
    from cto.report import regress_table

    reports, skipped, failed = done.reports, done.skipped, done.failed
    out.print(regress_table(reports))
    if skipped:
        out.print(f"skipped {len(skipped)} slow entries ({', '.join(skipped)}; --slow runs them)", markup=False, soft_wrap=True)
    for r in reports:
        for c in r.checks:
            if not c.ok or c.quantity == "problem":
                mark = "[red]✗[/]" if not c.ok else "[yellow]![/]"
                out.print(f"{mark} {escape(r.name)}: {escape(c.describe())}", soft_wrap=True)
    out.print(
        f"{len(reports)} problems: {len(reports) - failed} hold, {failed} regressed; MCAPs in {done.runs}",
        markup=False,
        soft_wrap=True,
    )
    raise typer.Exit(EXIT_NOT_SOLVED if done.failed else EXIT_SOLVED)


@app.command()
def batch(
    sweep: Annotated[Path, typer.Argument(help="Sweep file (.yaml, .yml or .toml): a base problem and overrides.")],
    output: Annotated[
        Path | None,
        typer.Option("-o", "--output", help="Folder for the results (default: <sweep name>/ beside the sweep file)."),
    ] = None,
    jobs: Annotated[
        int | None,
        typer.Option(
            "-j", "--jobs", min=1, help="Local worker processes; 1 solves in this process (default: CPU cores)."
        ),
    ] = None,
    scheduler: Annotated[
        str | None, typer.Option("--scheduler", help="Run on the Dask cluster of this scheduler, e.g. tcp://HOST:8786.")
    ] = None,
    skip_failed: Annotated[
        bool, typer.Option("--skip-failed", help="On a rerun, keep variants that did not converge instead of solving them again.")
    ] = False,
    debug: Debug = False,
) -> None:
    """Solve every variant of a sweep: one MCAP per variant and summary.csv in one folder.

    Every variant is validated before any is solved; variants whose MCAP is already there for
    the same problem and converged are not solved again (with --skip-failed, nor those that did
    not converge). Exit status: 0 all solved, 1 a variant not solved
    or failed (each is listed), 2 bad input.
    """
    import os

    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from cto.batch import SOLVED, VariantDone, load_sweep, run_sweep
    from cto.executors import executor
    from cto.paths import check_output_dir, safe_name

    try:
        if output is not None:
            check_output_dir(output, [sweep])
        loaded = load_sweep(sweep)
        target = check_output_dir(output or sweep.parent / safe_name(loaded.spec.name), [sweep, loaded.spec.problem])
        columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
        with (
            executor(jobs or os.cpu_count() or 1, scheduler) as ex,
            Progress(*columns, console=err, transient=True) as bar,
        ):
            task = bar.add_task(loaded.spec.name, total=len(loaded.variants))

            def show(event: VariantDone) -> None:
                bar.update(task, completed=event.done)
                o = event.outcome
                if o.status != SOLVED:
                    bar.console.print(
                        Text.assemble(("✗ ", "red"), f"{o.name}: {o.status}" + (f": {o.error}" if o.error else ""))
                    )

            done = run_sweep(loaded, target, ex, show, skip_failed=skip_failed)
    except CtoError as e:
        raise _fail(e, debug) from None
    _print_batch_table(loaded.spec.name, loaded.paths, loaded.variants, done.outcomes)
    total = len(done.outcomes)
    solved = sum(o.status == SOLVED for o in done.outcomes)
    resumed = sum(o.resumed for o in done.outcomes)
    files = ", ".join(str(p) for p in done.summary)
    out.print(
        f"{total} variants: {solved} solved, {total - solved} not, {resumed} resumed; wrote {files}",
        markup=False,
        soft_wrap=True,
    )
    raise typer.Exit(EXIT_SOLVED if solved == total else EXIT_NOT_SOLVED)


def _print_batch_table(name: str, paths: list[str], variants: tuple, outcomes: list) -> None:
    """One row per variant (``#``: its number in ``<name>-<number>.mcap``): its overridden values,
    status, objective, worst residual, iterations, solver time."""
    import json

    from rich import box
    from rich.table import Table

    from cto.batch import SOLVED
    from cto.report import fit
    from cto.result import Residuals

    table = Table(
        box=box.SIMPLE_HEAD,
        title=f"{name}: {len(variants)} variants",
        title_justify="left",
        pad_edge=False,
        collapse_padding=True,
    )
    table.add_column("#")
    for p in paths:
        header = p.replace(".", "\n.") if len(p) > 12 else p  # long paths on several lines
        table.add_column(Text(header), justify="right", min_width=max(map(len, header.split("\n"))))
    for column in ("status", "objective", "residual", "iter", "time s"):
        table.add_column(column, justify="left" if column == "status" else "right", no_wrap=True)
    table.add_column("", min_width=7)
    for v, o in zip(variants, outcomes):
        values = [Text(json.dumps(v.overrides[p]) if p in v.overrides else "") for p in paths]
        worst = Residuals(**o.residuals).worst() if o.residuals else None
        note = "resumed" if o.resumed else (f"seed {o.seed.removeprefix(f'{name}-')}" if o.seed else "")
        table.add_row(
            Text(v.name.removeprefix(f"{name}-")),
            *values,
            Text(o.status, style="green" if o.status == SOLVED else "red"),
            f"{o.objective:.6g}" if o.objective is not None else "",
            f"{worst:.1e}" if worst is not None else "",
            str(o.iterations),
            f"{o.solve_time:.2f}",
            Text(o.error or note, style="red" if o.error else "dim"),
        )
    out.print(fit(table))


@app.command()
def replay(
    result_file: Annotated[Path, typer.Argument(help="Result MCAP written by `cto solve`.")],
    output: Annotated[
        Path | None, typer.Option("-o", "--output", help="Replay MCAP (default: <result stem>_replay.mcap).")
    ] = None,
    rate: Annotated[
        float, typer.Option("--rate", min=1.0, help="Display rate of the resampled trajectories (Hz).")
    ] = 60.0,
    serve: Annotated[
        bool, typer.Option("--serve", help="Then stream it live to Foxglove (WebSocket on 127.0.0.1) once and keep serving the last frame, until Ctrl-C.")
    ] = False,
    loop: Annotated[bool, typer.Option("--loop", help="With --serve: play it again and again, until Ctrl-C.")] = False,
    speed: Annotated[
        float, typer.Option("--speed", min=0.01, help="With --serve: playback speed, 1 = real time.")
    ] = 1.0,
    port: Annotated[
        int, typer.Option("--port", min=0, max=65535, help="With --serve: WebSocket port (0: any free one).")
    ] = 8765,
    debug: Debug = False,
) -> None:
    """Re-simulate a result's inputs with a time-stepping rigid-contact simulator (an LCP per step,
    Lemke's method): one step from every planned state and an open-loop rollout from the first.

    Prints the deviation per step and writes the planned and the simulated robot overlaid (frames
    plan/... and sim/...). A step is flagged when its one-step position or velocity error (in the
    kinetic-energy norm) exceeds what a 5 % error of the actuator bounds and of the weight would
    cause over the step (ratio > 1); the rollout is shown but does not decide. A flagged step next
    to a contact change (a touch-down, a lift-off, a stop or tendon taking load) is marked
    '(event)': the two schemes may put the event in neighbouring steps there, and the solve's
    physical verdict leaves such steps out. Exit status: 0 consistent, 1 a step flagged (at an
    event or not), 2 missing or bad result file.
    """
    from cto.io.replay_write import replay_result
    from cto.io.serve import serve_replay
    from cto.report import replay_table, replay_verdict

    try:
        done = replay_result(result_file, output, rate=rate)
    except CtoError as e:
        raise _fail(e, debug) from None
    out.print(replay_table(done.record.result, done.replay))
    out.print(replay_verdict(done.record.result, done.replay), soft_wrap=True)
    out.print(f"wrote {done.path}", markup=False, soft_wrap=True)
    if serve:
        try:
            serve_replay(
                done.record, done.replay, rate=rate, port=port, speed=speed, loop=loop,
                on_start=lambda url: err.print(f"serving on {url} (Ctrl-C stops)", markup=False, soft_wrap=True),
            )
        except CtoError as e:
            raise _fail(e, debug) from None
        err.print("stopped")
    raise typer.Exit(EXIT_SOLVED if done.replay.consistent else EXIT_NOT_SOLVED)


from cto.examples import app as examples_app  # the `cto examples` group, a module of its own

app.add_typer(examples_app, name="examples")


def main() -> None:  # pragma: no cover - console entry point
    app(prog_name="cto")


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
