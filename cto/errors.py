"""Errors of cto. The CLI turns these into one-line messages and exit codes."""

from __future__ import annotations

# the exit codes of every command: solved (or consistent), not solved (or a step flagged), bad input
EXIT_SOLVED, EXIT_NOT_SOLVED, EXIT_BAD_INPUT = 0, 1, 2


class CtoError(Exception):
    """Base of every error cto raises on purpose."""


class SpecError(CtoError):
    """A problem file is wrong: names the file, the key path and what was expected."""

    def __init__(self, source: str, key_path: str, message: str) -> None:
        self.source = source
        self.key_path = key_path
        self.message = message
        where = f"{source}: {key_path}" if key_path else source
        super().__init__(f"{where}: {message}")


class RobotError(CtoError):
    """A robot model cannot be loaded or does not fit the problem."""


class MissingExtra(CtoError):
    """An optional dependency is not installed: names the extra that brings it."""

    def __init__(self, what: str, extra: str, module: str | None) -> None:
        package = (module or extra).split(".")[0]
        super().__init__(f"{what} needs {package}, which is not installed: pip install 'cto[{extra}]'")


class ResultFileError(CtoError):
    """A result file (MCAP) is missing, unreadable or not written by cto."""


class ExportError(CtoError):
    """A result cannot be exported as asked (e.g. an output format cto does not write)."""
