"""Output paths, checked before any work: a result is never lost after a long solve because
its file cannot be written, an output never replaces an input, and two cto processes never
write one file (:func:`lock_output`). :func:`atomic` is the one way every output is written:
the old file or the complete new one, a device written through, never a node replaced."""

from __future__ import annotations

import atexit
import errno
import fcntl
import os
import re
import shutil
import stat
import tempfile
import uuid
from collections.abc import Iterable, Iterator
from contextlib import contextmanager, suppress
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
    """``path`` if a file can be written there by :func:`atomic`, and locked against another
    cto process writing it (:func:`lock_output`) until :func:`atomic` has written it or the
    process ends.

    A regular file or a new name: its folder exists (or, with ``create_folder``, can be
    created) and is writable. A symlink is followed to its target, which must pass the same
    checks (a dangling link whose target's folder exists is fine; a loop is refused). A
    character device (``/dev/null``) is accepted as it is and never locked. A folder, a fifo,
    a socket or a block device is refused, and so is any of ``inputs``."""
    path = Path(path)
    kind = _kind(path)
    if kind == "directory":
        raise OutputPathError(f"{path}: is a directory (give a file name, e.g. {path / 'result.mcap'})")
    if kind not in ("regular", "character device", "missing"):
        raise OutputPathError(
            f"{path}: is a {kind}; cto writes only to a file or a character device such as /dev/null"
        )
    target = _target(path)
    _check_not_an_input(path, target, inputs)
    if kind == "character device":
        return path
    folder = target.parent
    if create_folder:
        check_output_dir(folder)
        if folder.is_dir():  # a folder still to be created is not made just for the lock
            lock_output(path)
        return path
    if not folder.is_dir():
        what = "is not a directory" if folder.exists() else "does not exist (create it first)"
        where = f" (the target of the link, {target})" if target != path else ""
        raise OutputPathError(f"{path}: directory {str(folder)!r}{where} {what}")
    _check_writable(folder, path)
    lock_output(path)
    return path


def check_output_dir(path: Path, inputs: Iterable[Path] = ()) -> Path:
    """``path`` if files can be written in it: an existing writable folder, or one that can be
    created (its nearest existing parent is a writable folder); never one of ``inputs``."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise OutputPathError(f"{path}: is a file, not a directory")
    _check_not_an_input(path, path, inputs)
    existing = next(p for p in (path, *path.absolute().parents) if p.exists())
    if not existing.is_dir():
        raise OutputPathError(f"{path}: {existing} is a file, not a directory")
    _check_writable(existing, path)
    return path


def _kind(path: Path) -> str:
    """What ``path`` is once symlinks are followed: ``regular``, ``directory``, ``character
    device``, ``fifo``, ``socket``, ``block device`` or ``missing`` (a new name or a dangling
    link); OutputPathError for a symlink loop."""
    try:
        mode = os.stat(path).st_mode
    except (FileNotFoundError, NotADirectoryError):  # the folder's own check names what is wrong
        return "missing"
    except OSError as e:
        if e.errno == errno.ELOOP:
            raise OutputPathError(f"{path}: is a symlink loop; point it at a file or choose another output") from None
        raise OutputPathError(f"{path}: cannot write ({e.strerror or e})") from None
    kinds = {stat.S_ISREG: "regular", stat.S_ISDIR: "directory", stat.S_ISCHR: "character device",
             stat.S_ISFIFO: "fifo", stat.S_ISSOCK: "socket", stat.S_ISBLK: "block device"}
    return next((name for test, name in kinds.items() if test(mode)), "special file")


def _target(path: Path) -> Path:
    """The file that writing ``path`` replaces: ``path`` itself, or for a symlink (also a chain
    of them, also dangling) the path it finally points to, which the link keeps naming."""
    return Path(os.path.realpath(path)) if path.is_symlink() else path


def _check_not_an_input(path: Path, target: Path, inputs: Iterable[Path]) -> None:
    for source in inputs:
        if _same(target, Path(source)):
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


class OutputLockedError(OutputPathError):
    """Another process holds the lock of an output file."""


class OutputWriteError(CtoError):
    """Writing an output failed (a full disk, an I/O error): the old file, if any, is intact."""


_LOCKS: dict[Path, tuple[int, Path]] = {}  # target → (open descriptor holding flock, lock file)


def _lock_file(target: Path) -> Path:
    return target.with_name(f".{target.name}.lock")


def lock_output(path: Path) -> None:
    """Take an exclusive ``flock`` on ``.NAME.lock`` beside the file that writing ``path``
    replaces (a symlink's target), held until :func:`atomic` has written it, :func:`release_locks`
    or the process ends; OutputLockedError naming the holder's pid if another process holds it.
    A character device is not locked; a lock this process holds already is kept.

    The lock file is removed by its holder, while holding it; a process that locked a file
    removed meanwhile (its inode is no longer the name's) tries again, so two never both hold one."""
    path = Path(path)
    if _kind(path) == "character device":
        return
    target = _target(path).absolute()
    if target in _LOCKS:
        return
    lock = _lock_file(target)
    while True:
        try:
            fd = os.open(lock, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as e:
            raise OutputPathError(f"{path}: cannot create its lock file {lock.name} ({e.strerror or e})") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = _read_pid(fd)
            os.close(fd)
            who = f" (pid {holder})" if holder else ""
            raise OutputLockedError(
                f"{path}: another cto process{who} is writing this file; wait for it or choose another output"
            ) from None
        try:
            same = os.path.samestat(os.fstat(fd), os.stat(lock))
        except FileNotFoundError:
            same = False
        if same:
            break
        os.close(fd)  # its holder removed it between our open and our lock
    os.ftruncate(fd, 0)
    os.write(fd, f"{os.getpid()}\n".encode())
    _LOCKS[target] = (fd, lock)


def _read_pid(fd: int) -> str:
    try:
        text = os.pread(fd, 32, 0).decode().strip()
    except (OSError, UnicodeDecodeError):
        return ""
    return text if text.isdigit() else ""


def release_lock(path: Path) -> None:
    """Remove and release the lock :func:`lock_output` took for ``path``, if this process holds it."""
    held = _LOCKS.pop(_target(Path(path)).absolute(), None)
    if held is not None:
        fd, lock = held
        with suppress(OSError):
            lock.unlink()  # while still holding it: see lock_output
        os.close(fd)


def release_locks() -> None:
    """Release every output lock this process holds (the CLI's commands end with this)."""
    for target in list(_LOCKS):
        release_lock(target)


atexit.register(release_locks)
os.register_at_fork(after_in_child=_LOCKS.clear)  # a forked worker must not remove its parent's locks


@contextmanager
def atomic(path: Path) -> Iterator[Path]:
    """A temporary path to write the whole new content of ``path`` to; when the block ends it
    becomes ``path``. The one way cto writes an output file:

    - a regular file or a new name: the temporary file is beside it and replaces it by
      ``os.replace``, so ``path`` is always the old file or the complete new one;
    - a symlink is followed: the link stays and its target (for a dangling link, the name it
      points to) is replaced that way, the temporary file beside the target;
    - a character device (``/dev/null``, ``/dev/full``, ``/dev/stdout`` on a terminal) is
      never replaced: the temporary file is in the system's temporary folder and its bytes
      are copied through to the device, opened for writing;
    - anything else (a fifo, a socket, a block device; refused before any work by
      :func:`check_output_file`) raises OutputPathError.

    An OSError (a full disk, ENOSPC or EDQUOT, or any other) in the block, the rename or the
    copy raises OutputWriteError in one line: nothing was replaced (a writer whose library wraps
    its I/O errors turns them back into OSError in the block). The temporary file is removed whatever happens (Ctrl-C too),
    and the lock of ``path`` (:func:`lock_output`) is released once written."""
    path = Path(path)
    kind = _kind(path)
    if kind == "character device":
        with tempfile.TemporaryDirectory(prefix="cto-") as folder:
            tmp = Path(folder) / path.name
            with _reported(path, None):
                yield tmp
                with tmp.open("rb") as source, open(os.open(path, os.O_WRONLY | os.O_CLOEXEC), "wb") as device:
                    shutil.copyfileobj(source, device)
        return
    if kind not in ("regular", "missing"):
        raise OutputPathError(f"{path}: is a {kind}; cto writes only to a file or a character device such as /dev/null")
    target = _target(path)
    tmp = target.with_name(f".{target.name}.{uuid.uuid4().hex[:12]}.tmp")
    try:
        with _reported(path, target):
            yield tmp
            os.replace(tmp, target)
    finally:
        tmp.unlink(missing_ok=True)
    release_lock(path)


@contextmanager
def _reported(path: Path, target: Path | None) -> Iterator[None]:
    """OSError as OutputWriteError naming ``path``; ``target``: the file kept (None: a device)."""
    try:
        yield
    except OSError as e:
        kept = "" if target is None else "; nothing was replaced"
        raise OutputWriteError(f"{path}: cannot write ({_reason(e, target)}){kept}") from e


def _reason(e: OSError, target: Path | None) -> str:
    """The OS's words for ``e``; a vague I/O error on a full disk says so."""
    if e.errno in (None, errno.EIO) and target is not None:
        with suppress(OSError):
            if os.statvfs(target.parent).f_bavail == 0:
                return os.strerror(errno.ENOSPC)
    return e.strerror or str(e) or type(e).__name__


def write_text(path: Path, text: str) -> None:
    """``path.write_text(text)``, atomically (:func:`atomic`)."""
    with atomic(path) as tmp:
        tmp.write_text(text)
