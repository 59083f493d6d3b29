"""Outputs are never damaged: devices are written through, symlinks followed, fifos refused,
a second writer refused, a failed write keeps the old file, and bad inputs (a folder, nesting
too deep) are one line. Device nodes are made in tmp_path (as root), never the machine's own:
code that replaced a node must not break /dev/null for everyone."""

from __future__ import annotations

import errno
import fcntl
import os
import stat
from pathlib import Path

import pytest
import yaml
from conftest import PROBLEMS, short_brick_data
from test_mcap import make_record
from typer.testing import CliRunner

import cto.io.mcap_write
from cto.cli import app
from cto.io import read_record, write_record
from cto.paths import (
    OutputLockedError,
    OutputPathError,
    OutputWriteError,
    atomic,
    check_output_file,
    release_locks,
    write_text,
)

runner = CliRunner()
BRICK = str(PROBLEMS / "brick.yaml")
NULL, FULL = (1, 3), (1, 7)  # Linux's major, minor device numbers


@pytest.fixture(scope="module")
def short_brick(tmp_path_factory: pytest.TempPathFactory) -> str:
    """The brick on 10 steps (conftest.short_brick_data): what a solve writes does not depend on
    the horizon, and it solves in half the time."""
    path = tmp_path_factory.mktemp("short") / "brick.yaml"
    path.write_text(yaml.safe_dump(short_brick_data(), sort_keys=False))
    return str(path)


@pytest.fixture(autouse=True)
def _no_locks_left() -> None:
    yield
    release_locks()


def _device(tmp_path: Path, name: str, numbers: tuple[int, int]) -> Path:
    """A character device node like /dev/null (1, 3) or /dev/full (1, 7), in tmp_path."""
    node = tmp_path / name
    try:
        os.mknod(node, stat.S_IFCHR | 0o666, os.makedev(*numbers))
        with node.open("wb"):
            pass
    except OSError as e:
        pytest.skip(f"cannot make a device node here ({e.strerror})")
    return node


def _one_error_line(r, expected: str | None = None) -> str:
    lines = r.stderr.strip().splitlines()
    assert r.exit_code == 2, r.output
    assert len(lines) == 1 and lines[0].startswith("error: "), r.output
    if expected is not None:
        assert lines[0] == expected
    return lines[0]


def _leftovers(folder: Path) -> list[str]:
    """Temporary and lock files left in ``folder``."""
    return sorted(p.name for p in folder.iterdir() if p.name.startswith("."))


def test_a_character_device_is_written_through_not_replaced(tmp_path: Path) -> None:
    null = _device(tmp_path, "null", NULL)
    check_output_file(null)
    write_record(null, make_record())
    write_text(null, "text")
    assert stat.S_ISCHR(null.lstat().st_mode)
    assert _leftovers(tmp_path) == []


def test_solve_to_a_null_device_keeps_the_device(short_brick: str, tmp_path: Path) -> None:
    null = _device(tmp_path, "null", NULL)
    r = runner.invoke(app, ["solve", short_brick, "-q", "-o", str(null)])
    assert r.exit_code == 0, r.output
    assert stat.S_ISCHR(null.lstat().st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["null"]


def test_a_full_device_is_one_line(short_brick: str, tmp_path: Path) -> None:
    full = _device(tmp_path, "full", FULL)
    with pytest.raises(OutputWriteError, match=r"full: cannot write \(No space left on device\)$"):
        write_record(full, make_record())
    r = runner.invoke(app, ["solve", short_brick, "-q", "-o", str(full)])
    _one_error_line(r, f"error: {full}: cannot write (No space left on device)")
    assert stat.S_ISCHR(full.lstat().st_mode)


def test_a_symlink_is_followed(tmp_path: Path) -> None:
    (tmp_path / "data").mkdir()
    target = tmp_path / "data" / "result.mcap"
    target.write_bytes(b"old")
    link = tmp_path / "latest.mcap"
    link.symlink_to(target)
    check_output_file(link)
    assert (tmp_path / "data" / ".result.mcap.lock").exists()  # beside the target
    write_record(link, make_record())
    assert link.is_symlink() and os.readlink(link) == str(target)
    assert read_record(target).result.problem == make_record().result.problem
    assert _leftovers(tmp_path / "data") == [] and _leftovers(tmp_path) == []


def test_a_dangling_symlink_writes_its_target(tmp_path: Path) -> None:
    link = tmp_path / "out.mcap"
    link.symlink_to("made.mcap")
    write_text(check_output_file(link), "new")
    assert link.is_symlink() and (tmp_path / "made.mcap").read_text() == "new"
    missing = tmp_path / "to_nowhere.mcap"
    missing.symlink_to(tmp_path / "no" / "x.mcap")
    with pytest.raises(OutputPathError, match="does not exist"):
        check_output_file(missing)


def test_a_symlink_loop_is_refused(tmp_path: Path) -> None:
    (tmp_path / "a").symlink_to(tmp_path / "b")
    (tmp_path / "b").symlink_to(tmp_path / "a")
    r = runner.invoke(app, ["solve", BRICK, "-o", str(tmp_path / "a")])
    _one_error_line(r, f"error: {tmp_path / 'a'}: is a symlink loop; point it at a file or choose another output")


def test_a_fifo_is_refused_before_any_work(tmp_path: Path) -> None:
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    r = runner.invoke(app, ["solve", BRICK, "-o", str(fifo)])
    expected = f"error: {fifo}: is a fifo; cto writes only to a file or a character device such as /dev/null"
    _one_error_line(r, expected)
    assert stat.S_ISFIFO(fifo.lstat().st_mode)
    with pytest.raises(OutputPathError, match="is a fifo"), atomic(fifo):
        pass


def test_a_second_writer_is_refused_before_any_work(tmp_path: Path) -> None:
    out = tmp_path / "out.mcap"
    with (tmp_path / ".out.mcap.lock").open("w") as held:  # another process's lock
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
        held.write("1234\n")
        held.flush()
        expected = f"error: {out}: another cto process (pid 1234) is writing this file; wait for it or choose another output"
        for command in (["solve", BRICK], ["replay", str(tmp_path / "r.mcap")]):
            _one_error_line(runner.invoke(app, [*command, "-o", str(out)]), expected)
        with pytest.raises(OutputLockedError):
            check_output_file(out)
    assert not out.exists()


def test_the_lock_is_held_until_written_then_removed(short_brick: str, tmp_path: Path) -> None:
    out = tmp_path / "out.mcap"
    check_output_file(out)
    lock = tmp_path / ".out.mcap.lock"
    assert lock.read_text().strip() == str(os.getpid())
    with lock.open() as other, pytest.raises(BlockingIOError):
        fcntl.flock(other, fcntl.LOCK_EX | fcntl.LOCK_NB)
    write_text(out, "done")
    assert _leftovers(tmp_path) == []
    r = runner.invoke(app, ["solve", short_brick, "-q", "-o", str(out)])
    assert r.exit_code == 0, r.output
    assert _leftovers(tmp_path) == []


def test_a_full_disk_keeps_the_old_file(short_brick: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    out = tmp_path / "out.mcap"
    out.write_bytes(b"old result")

    def full(path: Path, *args: object) -> None:
        Path(path).write_bytes(b"half")
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(cto.io.mcap_write, "_write", full)
    with pytest.raises(OutputWriteError) as e:
        write_record(out, make_record())
    assert str(e.value) == f"{out}: cannot write (No space left on device); nothing was replaced"
    r = runner.invoke(app, ["solve", short_brick, "-q", "-o", str(out)])
    _one_error_line(r, f"error: {out}: cannot write (No space left on device); nothing was replaced")
    assert out.read_bytes() == b"old result"
    assert _leftovers(tmp_path) == []


def test_foxglove_write_errors_are_one_line(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    out = tmp_path / "out.mcap"
    out.write_bytes(b"old result")

    def failing(*args: object, **kwargs: object) -> None:
        raise RuntimeError("FoxgloveError: MCAP error: I/O error from writing, or reading a compression stream")

    monkeypatch.setattr(cto.io.mcap_write.foxglove, "open_mcap", failing)
    with pytest.raises(OutputWriteError, match=r"out.mcap: cannot write \(MCAP error: I/O error .*\); nothing was replaced"):
        write_record(out, make_record())
    assert out.read_bytes() == b"old result" and _leftovers(tmp_path) == []


def test_interrupt_while_writing_leaves_nothing(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    out = tmp_path / "out.mcap"
    check_output_file(out)

    def interrupted(path: Path, *args: object) -> None:
        Path(path).write_bytes(b"half")
        raise KeyboardInterrupt

    monkeypatch.setattr(cto.io.mcap_write, "_write", interrupted)
    with pytest.raises(KeyboardInterrupt):
        write_record(out, make_record())
    release_locks()  # what the CLI does when the command ends
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_deep_yaml_is_one_line(tmp_path: Path) -> None:
    deep = tmp_path / "deep.yaml"
    deep.write_text("# nested 100000 levels\n" + "[" * 100_000)
    r = runner.invoke(app, ["check", str(deep)])
    _one_error_line(r, "error: deep.yaml: nested more than 100 levels deep (line 2)")


@pytest.mark.parametrize("levels", [101, 100_000])
def test_deep_toml_is_one_line(levels: int, tmp_path: Path) -> None:
    deep = tmp_path / "deep.toml"
    deep.write_text(f'name = "deep"\nvalue = {"[" * levels}1{"]" * levels}\n')
    r = runner.invoke(app, ["check", str(deep)])
    _one_error_line(r, "error: deep.toml: nested more than 100 levels deep (line 2)")


def test_a_directory_as_the_problem_is_one_line(tmp_path: Path) -> None:
    folder = tmp_path / "problems"
    folder.mkdir()
    for command in ("solve", "check"):
        _one_error_line(runner.invoke(app, [command, str(folder)]), f"error: {folder}: is a directory, not a problem file")
    r = runner.invoke(app, ["batch", str(folder), "-o", str(tmp_path / "out")])
    _one_error_line(r, f"error: {folder}: is a directory, not a sweep file")
    assert not (tmp_path / "out").exists()
