"""The ``cto`` command line. Commands parse, call the library and render; only here are
errors turned into messages and exit codes (0 solved, 1 not converged, 2 bad input)."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.live import Live
from rich.text import Text

from cto.errors import CtoError
from cto.solve import Event, Iteration, StageFinished, StageStarted

app = typer.Typer(
    help="Contact-implicit trajectory optimization: plan through contact without a mode schedule.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
out = Console(highlight=False)
err = Console(stderr=True, highlight=False)

EXIT_SOLVED, EXIT_NOT_SOLVED, EXIT_BAD_INPUT = 0, 1, 2
Debug = Annotated[bool, typer.Option("--debug", help="Show the full traceback of an error.")]


def _fail(e: Exception, debug: bool) -> typer.Exit:
    if debug:
        err.print_exception()
    typer.echo(f"error: {e}", err=True)  # one line, never wrapped
    return typer.Exit(EXIT_BAD_INPUT)


class _Progress:
    """Renders solver events as one live line per stage."""

    def __init__(self, console: Console) -> None:
        self.console = console
        self.live: Live | None = None
        self.stages = 0

    def __call__(self, event: Event) -> None:
        if isinstance(event, StageStarted):
            self.stages = event.stages
            self.live = Live(Text(""), console=self.console, refresh_per_second=8, transient=True)
            self.live.start()
        elif isinstance(event, Iteration) and self.live is not None:
            self.live.update(
                Text(
                    f"stage {event.stage + 1}/{self.stages}  {event.parameter:.0e}  iter {event.iteration:4d}  "
                    f"obj {event.objective: .4e}  inf_pr {event.inf_pr:.1e}  compl {event.complementarity:.1e}"
                )
            )
        elif isinstance(event, StageFinished) and self.live is not None:
            self.live.stop()
            s = event.stats
            mark = "[green]✓[/]" if s.success else "[red]✗[/]"
            self.console.print(
                f"{mark} stage {event.stage + 1}/{self.stages}  parameter {s.parameter:.0e}: {s.iterations} iterations, "
                f"{s.wall_time:.2f} s, objective {s.objective:.6g}, max |αH| {s.complementarity:.1e}  ({s.status})"
            )


@app.command()
def solve(
    problem: Annotated[Path, typer.Argument(help="Problem file (.yaml, .yml or .toml).")],
    output: Annotated[Path | None, typer.Option("-o", "--output", help="Result MCAP file (default: <problem name>.mcap).")] = None,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress and no tables: one summary line.")] = False,
    debug: Debug = False,
) -> None:
    """Solve a problem and write the trajectory and its mode timeline to an MCAP file.

    Exit status: 0 solved (physics residuals within 1e-6), 1 not converged or inaccurate (the
    best iterate is still written, with its status), 2 bad input.
    """
    from cto.io import write_record
    from cto.pipeline import plan
    from cto.problem import load
    from cto.report import problem_summary, result_summary, timeline_summary

    try:
        compiled = load(problem)
        target = output or Path(f"{compiled.name}.mcap")
        result = plan(compiled, on_event=None if quiet else _Progress(err))
        write_record(target, result.record())
    except CtoError as e:
        raise _fail(e, debug) from None
    r = result.result
    if quiet:
        out.print(f"{r.problem}: {r.status}, objective {r.objective:.6g}, {r.iterations} iterations, {r.solve_time:.2f} s → {target}")
    else:
        out.print(problem_summary(result.problem, result.nlp))
        out.print(result_summary(r))
        out.print(timeline_summary(result.timeline))
        out.print(f"wrote {target}")
    raise typer.Exit(EXIT_SOLVED if r.status == "solved" else EXIT_NOT_SOLVED)


@app.command()
def check(
    problem: Annotated[Path, typer.Argument(help="Problem file to validate.")],
    debug: Debug = False,
) -> None:
    """Validate a problem file against its robot and build its NLP, without solving."""
    from cto.problem import load
    from cto.report import problem_summary
    from cto.transcription import transcribe

    try:
        compiled = load(problem)
        nlp = transcribe(compiled)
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
        Path | None, typer.Option("-o", "--output", help="Directory for the PNGs, created if needed (default: <result stem>_plots).")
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
    from cto.plot import plot_record

    try:
        record = read_record(result_file)
        written = plot_record(record, output or Path(f"{result_file.stem}_plots"))
    except CtoError as e:
        raise _fail(e, debug) from None
    for path in written:
        out.print(str(path), markup=False, soft_wrap=True)


def main() -> None:  # pragma: no cover - console entry point
    app(prog_name="cto")


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
