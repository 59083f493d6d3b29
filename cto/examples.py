"""``cto examples``: the shipped problem files, listed and copied out of the package.

They are package data (``cto/shipped/``: ``problems/`` with the result files some start from,
and ``robots/``); a copy keeps that layout, so a problem's relative paths (``../robots/…``,
``guesses/…``) hold in the copy as in the package.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Annotated, Any

import typer

from cto.errors import EXIT_BAD_INPUT, CtoError

SHIPPED = Path(__file__).parent / "shipped"
PROBLEMS = SHIPPED / "problems"
PATH_KEYS = ("urdf", "file")  # keys whose string values are paths relative to the problem file


def names() -> list[str]:
    """The shipped problem files' names (``brick.yaml``)."""
    return sorted(p.name for p in PROBLEMS.iterdir() if p.suffix in (".yaml", ".toml"))


def description(name: str) -> str:
    """A shipped problem's ``description`` ('' where it has none)."""
    from cto.spec.load import read_data

    _, data = read_data(PROBLEMS / name)
    return str(data.get("description", "")).split("\n")[0] if isinstance(data, dict) else ""


def needs(name: str) -> list[Path]:
    """The files a copy of problem ``name`` must hold, relative to the package's ``shipped``:
    the problem and every file it names by a relative path."""
    from cto.spec.load import read_data

    _, data = read_data(PROBLEMS / name)
    files_ = [(PROBLEMS / name).relative_to(SHIPPED)]
    for value in _paths(data):  # lexically: problems/ and robots/ are links in a checkout
        files_.append(Path(os.path.normpath(PROBLEMS / value)).relative_to(SHIPPED))
    return files_


def _paths(data: Any) -> Iterator[str]:
    if isinstance(data, dict):
        for key, value in data.items():
            if key in PATH_KEYS and isinstance(value, str):
                yield value
            else:
                yield from _paths(value)
    elif isinstance(data, list):
        for item in data:
            yield from _paths(item)


def copy(chosen: list[str], dest: Path) -> list[Path]:
    """Copy problems ``chosen`` and the files they need into ``dest`` (``dest/problems/…``,
    ``dest/robots/…``); returns the files written. A file already there with the same bytes is
    left as it is; one that differs is an error before anything is written."""
    unknown = [n for n in chosen if n not in names()]
    if unknown:
        raise CtoError(f"{unknown[0]}: not a shipped example (known: {', '.join(names())})")
    wanted = sorted({f for n in chosen for f in needs(n)})
    clash = [f for f in wanted if (dest / f).exists() and (dest / f).read_bytes() != (SHIPPED / f).read_bytes()]
    if clash:
        raise CtoError(f"{dest / clash[0]}: exists and differs from the shipped file; nothing was copied")
    written = []
    for f in wanted:
        if not (dest / f).exists():
            (dest / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(SHIPPED / f, dest / f)
            written.append(dest / f)
    return written


app = typer.Typer(
    help="List the shipped example problems, or copy them out (with their robots) to solve or edit.",
    invoke_without_command=True,
    context_settings={"help_option_names": ["-h", "--help"]},
)


@app.callback()
def _list(ctx: typer.Context) -> None:
    """List the shipped example problems (`cto examples copy NAME DEST` copies one)."""
    if ctx.invoked_subcommand is None:
        for name in names():
            typer.echo(f"{name:28} {description(name)}")


@app.command("copy")
def _copy(
    args: Annotated[list[str], typer.Argument(help="NAME ... DEST: the problems to copy (e.g. brick.yaml), then the folder.")],
    every: Annotated[bool, typer.Option("--all", help="Copy every shipped problem.")] = False,
) -> None:
    """Copy example problems and the files they need into DEST (DEST/problems, DEST/robots);
    nothing already there is overwritten."""
    *chosen, dest = args
    if every == bool(chosen):
        typer.echo("error: give NAME ... DEST or --all DEST", err=True)
        raise typer.Exit(EXIT_BAD_INPUT)
    try:
        written = copy(names() if every else chosen, Path(dest))
    except CtoError as e:
        typer.echo(f"error: {e}", err=True)
        raise typer.Exit(EXIT_BAD_INPUT) from None
    for path in written:
        typer.echo(path)
    first = Path(dest) / "problems" / (chosen or names())[0]
    typer.echo(f"{len(written)} files written; solve one with: cto solve {first}", err=True)
