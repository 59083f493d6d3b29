"""Stream replay messages live to Foxglove over its WebSocket protocol (foxglove-sdk), on localhost.

Messages are played at their trajectory times divided by ``speed`` and stamped with the wall
clock when sent (log time and every timestamp inside), so the viewer's live clock and the
transforms agree and a loop never goes back in time. The static scene set-up is sent at the
start of every pass and again whenever a client subscribes to a channel (the protocol keeps no
history, so a viewer that connects mid-pass still gets the robots). After a single pass the
server stays up until Ctrl-C, holding the last frame: a viewer that subscribes then gets the
scene and the robots where the trajectory ends. Connect Foxglove to ``ws://127.0.0.1:<port>``.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence

import foxglove
from foxglove import Context
from foxglove.websocket import ChannelView, Client, ServerListener

from cto.errors import CtoError
from cto.io.record import RunRecord
from cto.io.replay_write import ReplayMessage, replay_messages
from cto.sim.replay import Replay

HOST = "127.0.0.1"
DEFAULT_PORT = 8765
_POLL = 0.1  # s, longest wait between checks for a new subscriber


class _Subscriptions(ServerListener):
    """Notes a new subscription, so the static messages are sent again (the other callbacks
    keep ServerListener's no-op defaults)."""

    def __init__(self) -> None:
        self.new = threading.Event()

    def on_subscribe(self, client: Client, channel: ChannelView) -> None:
        self.new.set()


def serve(ctx: Context, messages: Sequence[ReplayMessage], *, port: int = DEFAULT_PORT, speed: float = 1.0,
          loop: bool = False, on_start: Callable[[str], None] | None = None) -> None:
    """Serve ``messages`` (built on ``ctx``) on ws://127.0.0.1:``port`` (0: any free port) in
    real time × ``speed`` until interrupted: once, then holding the last frame, or, with
    ``loop``, again and again. ``on_start`` gets the URL once listening. Returns on
    KeyboardInterrupt (Ctrl-C), the server stopped; CtoError if the port cannot be bound."""
    if speed <= 0:
        raise ValueError(f"speed must be > 0, got {speed}")
    listener = _Subscriptions()
    try:
        server = foxglove.start_server(name="cto replay", host=HOST, port=port, context=ctx, server_listener=listener)
    except RuntimeError as e:
        raise CtoError(f"cannot serve on {HOST}:{port}: {e}") from None
    try:
        if on_start is not None:
            on_start(f"ws://{HOST}:{server.port}")
        _play(messages, speed, listener)
        while loop:
            _play(messages, speed, listener)
        _hold(messages, listener)
    except KeyboardInterrupt:
        pass
    finally:
        server.stop()


def serve_replay(record: RunRecord, replay: Replay, *, rate: float = 60.0, port: int = DEFAULT_PORT,
                 speed: float = 1.0, loop: bool = False, on_start: Callable[[str], None] | None = None) -> None:
    """Serve what the replay file of ``record`` and ``replay`` holds (trajectories resampled at
    ``rate`` Hz) by :func:`serve`, with its ``port``, ``speed``, ``loop`` and ``on_start``."""
    ctx = Context()
    serve(ctx, replay_messages(ctx, record, replay, rate=rate), port=port, speed=speed, loop=loop, on_start=on_start)


def _play(messages: Sequence[ReplayMessage], speed: float, listener: _Subscriptions) -> None:
    """One pass: static messages now, the others when their time comes."""
    static = [m for m in messages if m.static]
    timed = [m for m in messages if not m.static]
    _send(static)
    start = time.monotonic()
    first = min((m.time for m in timed), default=0)
    for m in timed:
        due = start + (m.time - first) / 1e9 / speed
        while (left := due - time.monotonic()) > 0:
            if listener.new.wait(min(left, _POLL)):
                listener.new.clear()
                _send(static)
        _send([m])


def _hold(messages: Sequence[ReplayMessage], listener: _Subscriptions) -> None:
    """Until interrupted: send the static messages and the last message of every channel again
    whenever a client subscribes."""
    last = {id(m.channel): m for m in messages if not m.static}  # the last one of each channel wins
    final = [m for m in messages if m.static] + list(last.values())
    while True:
        if listener.new.wait(_POLL):
            listener.new.clear()
            _send(final)


def _send(messages: Sequence[ReplayMessage]) -> None:
    stamp = time.time_ns()
    for m in messages:
        m.channel.log(m.build(stamp), log_time=stamp)

