"""Output paths, checked before any work: a result is never lost after a long solve because
its file cannot be written, and an output never replaces an input."""

from __future__ import annotations

import os
import re
import tempfile
import uuid
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path

from cto.errors import CtoError


class OutputPathError(CtoError):
    """An output file or folder cannot be written, or would replace an input."""


_UNSAFE = re.compile(r"[^A-Za-z0-9_.-]+")


def safe_name(name: str) -> str:
    """``name`` as one file-name component: runs of characters other than letters, digits,
    ``_``, ``-`` and ``.`` become ``_``, and no leading dot (``../../evil`` → ``_.._evil``)."""
    cleaned = _UNSAFE.sub("_", name).lstrip(".")
    return cleaned or "_"


def check_output_file(path: Path, inputs: Iterable[Path] = (), create_folder: bool = False) -> Path:
    """``path`` if a file can be written there (by a rename from a temporary file beside it):
    its folder exists (or, with ``create_folder``, can be created) and is writable, it is not
    a folder, and it is none of ``inputs``."""
    path = Path(path)
    if path.is_dir():
        raise OutputPathError(f"{path}: is a directory (give a file name, e.g. {path / 'result.mcap'})")
    _check_not_an_input(path, inputs)
    folder = path.parent
    if create_folder:
        check_output_dir(folder)
        return path
    if not folder.is_dir():
        what = "is not a directory" if folder.exists() else "does not exist (create it first)"
        raise OutputPathError(f"{path}: directory {str(folder)!r} {what}")
    _check_writable(folder, path)
    return path


def check_output_dir(path: Path, inputs: Iterable[Path] = ()) -> Path:
    """``path`` if files can be written in it: an existing writable folder, or one that can be
    created (its nearest existing parent is a writable folder); never one of ``inputs``."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise OutputPathError(f"{path}: is a file, not a directory")
    _check_not_an_input(path, inputs)
    existing = next(p for p in (path, *path.absolute().parents) if p.exists())
    if not existing.is_dir():
        raise OutputPathError(f"{path}: {existing} is a file, not a directory")
    _check_writable(existing, path)
    return path


def _check_not_an_input(path: Path, inputs: Iterable[Path]) -> None:
    for source in inputs:
        if _same(path, Path(source)):
            raise OutputPathError(f"{path}: is an input of this command; choose another output")


def _same(a: Path, b: Path) -> bool:
    if a.exists() and b.exists():
        return os.path.samefile(a, b)
    return a.resolve() == b.resolve()


def _check_writable(folder: Path, path: Path) -> None:
    """By writing a probe file: permission bits say nothing for root or on read-only mounts."""
    try:
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as e:
        raise OutputPathError(f"{path}: cannot write in {folder} ({e.strerror or e})") from None


@contextmanager
def atomic(path: Path) -> Iterator[Path]:
    """A temporary path beside ``path`` to write to: renamed onto ``path`` when the block ends,
    removed if it raises, so ``path`` is always the old file or the complete new one."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex[:12]}.tmp")
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_text(path: Path, text: str) -> None:
    """``path.write_text(text)``, atomically (:func:`atomic`)."""
    with atomic(path) as tmp:
        tmp.write_text(text)
