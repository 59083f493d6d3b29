"""Ctrl-C for a whole run: the first SIGINT stops the build and every solver stage, not only
Ipopt's current one.

CasADi catches an exception raised while Ipopt runs (in its interrupt check or in the
iteration callback) and ends only that stage; the next stage would start. So the handler
also sets a flag, and the event hook of :meth:`Interrupt.watch` raises again at the next
solver event until the run has unwound.

Python runs a signal handler only between bytecodes, and one CasADi call of a large build
(a Hessian, an ``nlpsol``) can take many seconds. CasADi releases the GIL there, so a
watchdog thread woken by the signal (``signal.set_wakeup_fd``) ends the process if the run
has not unwound within :data:`GRACE` seconds. Nothing is being written at that point: output
files are written after the ``with`` block.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
from pathlib import Path
from types import FrameType, TracebackType
from typing import Self

from cto.paths import release_locks
from cto.solver import Event, Iteration, OnEvent, StageStarted

EXIT_INTERRUPTED = 130  # 128 + SIGINT, what a shell reports for a Ctrl-C
GRACE = 1.0  # s from Ctrl-C to a forced exit while the run does not unwind
_STOP_WATCHDOG = b"\0"  # no signal has number 0


class Interrupt:
    """SIGINT handling for the span of a ``with`` block (the main thread's only).

    ``finish=False``: the run stops by a ``KeyboardInterrupt`` that reaches the caller.
    ``finish=True``: once solving has started, the current and every later Ipopt stage are
    stopped at their next iteration and the run returns normally with its last iterate;
    ``requested`` tells the caller it was interrupted. A second Ctrl-C always raises.
    """

    def __init__(self, finish: bool = False) -> None:
        self.finish = finish
        self.requested = False
        self._solving = False
        self._unwound = threading.Event()

    def __enter__(self) -> Self:
        self._read, self._write = os.pipe()
        os.set_blocking(self._write, False)
        self._previous_fd = signal.set_wakeup_fd(self._write)
        self._previous = signal.signal(signal.SIGINT, self._handle)
        self._watchdog = threading.Thread(target=self._watch, name="cto-interrupt", daemon=True)
        self._watchdog.start()
        return self

    def __exit__(self, kind: type[BaseException] | None, e: BaseException | None, tb: TracebackType | None) -> None:
        self._unwound.set()
        signal.signal(signal.SIGINT, self._previous)
        signal.set_wakeup_fd(self._previous_fd)
        os.write(self._write, _STOP_WATCHDOG)
        self._watchdog.join()
        os.close(self._read)
        os.close(self._write)

    def _stops_now(self, count: int) -> bool:
        """Whether the ``count``-th Ctrl-C ends the run (rather than its stages, with ``finish``)."""
        return count > 1 or not (self.finish and self._solving)

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        again = self.requested
        self.requested = True
        if self._stops_now(2 if again else 1):
            raise KeyboardInterrupt

    def _watch(self) -> None:
        count = 0
        while True:
            for byte in os.read(self._read, 64):
                if byte == _STOP_WATCHDOG[0]:
                    return
                if byte != signal.SIGINT:
                    continue
                count += 1
                if self._stops_now(count) and not self._unwound.wait(GRACE):
                    sys.stderr.write("interrupted: nothing written\n")
                    sys.stderr.flush()
                    release_locks()  # os._exit runs no atexit handler
                    os._exit(EXIT_INTERRUPTED)

    def watch(self, on_event: OnEvent | None) -> OnEvent:
        """``on_event`` behind a check of the flag: raises ``KeyboardInterrupt`` at every event
        once interrupted (with ``finish``, only inside Ipopt's callback, which stops the stage)."""

        def watched(event: Event) -> None:
            self._solving = self._solving or isinstance(event, StageStarted)
            if self.requested and (not self.finish or isinstance(event, Iteration)):
                raise KeyboardInterrupt
            if on_event is not None:
                on_event(event)

        return watched


def interrupted_path(target: Path) -> Path:
    """Where ``--keep-best`` puts an interrupted run: ``out.mcap`` → ``out.interrupted.mcap``."""
    return target.with_name(f"{target.stem}.interrupted{target.suffix or '.mcap'}")
