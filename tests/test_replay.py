"""Re-simulation of plans with the LCP time stepper: physics of one step, the one-step position and
velocity checks and the rollout on the solved brick and finger, the replay file, live streaming and
`cto replay`."""

from __future__ import annotations

import _thread
import copy
import dataclasses
import json
import re
import signal
import socket
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import foxglove
import numpy as np
import pinocchio as pin
import pytest
import yaml
from conftest import PROBLEMS
from mcap.decoder import DecoderFactory as _DecoderFactory
from mcap.reader import make_reader
from typer.testing import CliRunner

import cto.io.serve as serve_module
from cto.cli import app
from cto.errors import CtoError
from cto.io import RunRecord, write_record
from cto.io.replay_write import (
    DEVIATION_TOPIC,
    PLAN_ROBOT_TOPIC,
    SIM_COLOR,
    SIM_ROBOT_TOPIC,
    ReplayRun,
    replay_messages,
    replay_result,
    resample_times,
    write_replay,
)
from cto.io.serve import serve
from cto.modes import timeline
from cto.pipeline import plan
from cto.problem import Problem, load
from cto.result import Result, StageStats
from cto.io.recorded import recorded_model
from cto.sim.replay import RATIO_LIMIT, Replay, ReplayCheck, event_steps, replay
from cto.sim.step import Simulator

runner = CliRunner()
ROLLOUT_TOLERANCE = 1e-6  # m and m/s: measured 3.3e-12 m, 3.2e-11 m/s on the brick
G, MU = 9.81, 0.5
BRICK_MASS, BRICK_EFFORT, BRICK_H = 1.0, 20.0, 0.05  # kg, N, s
# the brick's reference position error h² ‖M⁻¹ F_ref‖_M, F_ref = 5 % of (effort on x, weight on z): 2.78 mm
BRICK_POSITION_REFERENCE = BRICK_H**2 * 0.05 * np.hypot(BRICK_EFFORT, BRICK_MASS * G) / np.sqrt(BRICK_MASS)


class _JsonDecoderFactory(_DecoderFactory):
    def decoder_for(self, message_encoding: str, schema: Any) -> Any:
        return json.loads if message_encoding == "json" else None


@pytest.fixture(scope="module")
def brick() -> tuple[Problem, RunRecord]:
    solved = plan(PROBLEMS / "brick.yaml")
    assert solved.result.status == "solved"
    return solved.problem, solved.record()


@pytest.fixture(scope="module")
def brick_replay(brick: tuple[Problem, RunRecord]) -> Replay:
    problem, record = brick
    return replay(problem, record.result)


def with_inputs(record: RunRecord, du: float, intervals: slice, row: int = 0) -> RunRecord:
    """A copy of ``record`` whose stored input ``row`` is changed by ``du`` on ``intervals``."""
    result = copy.deepcopy(record.result)
    result.u[row, intervals] += du
    return dataclasses.replace(record, result=result)


def with_offset(record: RunRecord, dq: float, knots: slice, row: int = 0) -> RunRecord:
    """A copy of ``record`` whose stored positions ``row`` are moved by ``dq`` at ``knots``
    (velocities, inputs and forces kept)."""
    result = copy.deepcopy(record.result)
    result.q[row, knots] += dq
    return dataclasses.replace(record, result=result)


def decoded(path: Path) -> dict[str, list[tuple[int, Any]]]:
    protobuf = pytest.importorskip("mcap_protobuf.decoder", reason="needs mcap-protobuf-support (the test extra)")
    out: dict[str, list[tuple[int, Any]]] = {}
    with path.open("rb") as f:
        reader = make_reader(f, decoder_factories=[protobuf.DecoderFactory(), _JsonDecoderFactory()])
        for _, channel, message, value in reader.iter_decoded_messages(log_time_order=True):
            out.setdefault(channel.topic, []).append((message.log_time, value))
    return out


# --- one step of the simulator ---


def test_sliding_block_stops_after_v2_over_2_mu_g(brick: tuple[Problem, RunRecord]) -> None:
    problem, _ = brick
    sim, h, v0 = Simulator(problem), 0.005, 1.0
    q, v = np.array([0.0, 0.05, 0.0]), np.array([v0, 0.0, 0.0])
    for _ in range(100):
        step = sim.step(q, v, np.zeros(1), h)
        assert step.ok
        if v[0] > MU * G * h:  # sliding: Coulomb friction decelerates at μg, the total normal force is mg
            assert step.v[0] == pytest.approx(v[0] - MU * G * h, abs=1e-9)
            assert step.normal.sum() / h == pytest.approx(G, abs=1e-9)
        q, v = step.q, step.v
    assert v == pytest.approx(np.zeros(3), abs=1e-9)
    assert q[1:] == pytest.approx([0.05, 0.0], abs=1e-12)  # neither sinks nor tips
    assert q[0] == pytest.approx(v0**2 / (2 * MU * G), abs=v0 * h)  # stopping distance, O(h)


def test_push_below_the_friction_bound_does_not_move_a_resting_block(brick: tuple[Problem, RunRecord]) -> None:
    problem, _ = brick
    step = Simulator(problem).step(np.array([0.0, 0.05, 0.0]), np.zeros(3), np.array([0.9 * MU * G]), 0.05)
    assert step.ok and step.v == pytest.approx(np.zeros(3), abs=1e-12)
    assert step.tangent.sum() / 0.05 == pytest.approx(-0.9 * MU * G)


def test_free_step_is_explicit_euler_of_pinocchio_aba() -> None:
    problem = load(PROBLEMS / "finger.toml")
    sim = Simulator(problem)
    q, v, u, h = np.array([0.0, 0.7, -1.4]), np.array([0.5, -1.0, 2.0]), np.array([0.05, -0.02]), 0.01
    step = sim.step(q, v, u, h)
    model = sim.pin.model
    a = pin.aba(model, model.createData(), problem.robot.to_pinocchio_q(q), v, sim.B @ u)
    assert step.ok and step.normal == pytest.approx([0.0])
    np.testing.assert_allclose(step.v, v + h * a, atol=1e-12)
    np.testing.assert_allclose(step.q, q + h * step.v, atol=1e-15)


def test_joint_limit_stops_at_the_bound() -> None:
    problem = load(PROBLEMS / "finger.toml")
    upper = next(lim.upper for lim in problem.limits if lim.joint == "proximal")
    step = Simulator(problem).step(np.array([0.0, upper - 0.01, -1.4]), np.array([0.0, 5.0, 0.0]), np.zeros(2), 0.01)
    assert step.ok
    assert step.q[1] == pytest.approx(upper, abs=1e-12)  # 5 rad/s would pass it by 0.04 rad
    assert step.limit[0] < 0  # the upper stop pushes back


# --- the checks on solved plans ---


def test_one_step_check_passes_the_solved_brick(brick_replay: Replay) -> None:
    assert brick_replay.consistent
    assert np.max(brick_replay.velocity_ratio) < 1e-6
    assert np.max(brick_replay.position_ratio) < 1e-6
    assert np.max(brick_replay.one_step_velocity) < 1e-8


def test_one_step_check_flags_perturbed_inputs(brick: tuple[Problem, RunRecord]) -> None:
    problem, record = brick
    corrupted = with_inputs(record, 2.0, slice(6, 9))  # +2 N while sliding (10 % of the bound)
    checked = replay(problem, corrupted.result)
    assert not checked.consistent
    assert list(np.flatnonzero(checked.flagged) + 1) == [7, 8, 9]
    assert checked.velocity_ratio[6:9] == pytest.approx(1.8, abs=0.05)
    assert checked.position_ratio[6:9] == pytest.approx(checked.velocity_ratio[6:9], rel=1e-6)  # d_k = 0
    assert checked.one_step_velocity[6:9] == pytest.approx(2.0 * 0.05 / 1.0)  # h Δu / m


def test_input_absorbed_by_static_friction_is_not_flagged(brick: tuple[Problem, RunRecord]) -> None:
    problem, record = brick
    checked = replay(problem, with_inputs(record, 2.0, slice(0, 2)).result)  # |u| < μ m g while sticking
    assert checked.consistent


def test_positions_that_jump_at_consistent_velocities_are_flagged(
    brick: tuple[Problem, RunRecord], brick_replay: Replay
) -> None:
    problem, record = brick
    jumped = replay(problem, with_offset(record, 4.8, slice(11, None)).result)  # every knot from 11 on
    assert list(np.flatnonzero(jumped.flagged) + 1) == [11]  # only the step into knot 11
    assert jumped.position_ratio[10] == pytest.approx(4.8 / BRICK_POSITION_REFERENCE, rel=1e-3)
    np.testing.assert_allclose(jumped.velocity_ratio, brick_replay.velocity_ratio, atol=1e-6)  # blind to it

    one_knot = replay(problem, with_offset(record, 4.8, slice(11, 12)).result)
    assert list(np.flatnonzero(one_knot.flagged) + 1) == [11, 12]  # into knot 11 and out of it
    assert np.max(one_knot.velocity_ratio) < 1e-6


def test_position_check_flags_a_jump_of_more_than_its_reference(brick: tuple[Problem, RunRecord]) -> None:
    problem, record = brick
    assert BRICK_POSITION_REFERENCE == pytest.approx(2.78e-3, abs=1e-5)
    small = replay(problem, with_offset(record, 0.7 * BRICK_POSITION_REFERENCE, slice(11, None)).result)
    large = replay(problem, with_offset(record, 1.3 * BRICK_POSITION_REFERENCE, slice(11, None)).result)
    assert small.consistent and small.position_ratio[10] == pytest.approx(0.7, rel=1e-3)
    assert list(np.flatnonzero(large.flagged) + 1) == [11]


def test_replay_check_sums_up_the_verdict(brick: tuple[Problem, RunRecord], brick_replay: Replay) -> None:
    problem, record = brick
    check = replay(problem, record.result).check()
    assert check == brick_replay.check() and check.consistent
    assert check.max_position_ratio == pytest.approx(np.max(brick_replay.position_ratio))
    assert check.max_velocity_ratio == pytest.approx(np.max(brick_replay.velocity_ratio))
    assert check.rollout_steps == 20 and check.rollout_position < ROLLOUT_TOLERANCE
    assert check.rollout_velocity < ROLLOUT_TOLERANCE
    jumped = replay(problem, with_offset(record, 4.8, slice(11, None)).result).check()
    assert isinstance(jumped, ReplayCheck) and jumped.flagged == (11,) and not jumped.consistent
    assert jumped.max_position_ratio > 1000 and jumped.max_velocity_ratio < 1e-6
    with pytest.raises(dataclasses.FrozenInstanceError):
        jumped.flagged = ()  # type: ignore[misc]


def test_flagged_steps_next_to_a_contact_change_are_marked_at_an_event(brick: tuple[Problem, RunRecord]) -> None:
    """The brick slides loaded throughout: no events. Its planned normal force zeroed from step 6
    on (a lift-off between steps 5 and 6, by hand) marks exactly steps 5 and 6; a position jump
    at knot 5 flags the steps into and out of it, both at that event, and a jump at knot 12
    flags steps 12 and 13, away from it."""
    problem, record = brick
    assert not event_steps(problem, record.result).any()
    lifted = copy.deepcopy(record.result)
    lifted.normal_force[:, 5:] = 0.0
    assert list(np.flatnonzero(event_steps(problem, lifted)) + 1) == [5, 6]
    jumped = copy.deepcopy(lifted)
    jumped.q[0, 5] += 4.8
    check = replay(problem, jumped).check()
    assert check.flagged == (5, 6) and check.flagged_at_events == (5, 6) and not check.consistent
    jumped.q[0, 5] -= 4.8
    jumped.q[0, 12] += 4.8
    check = replay(problem, jumped).check()
    assert check.flagged == (12, 13) and check.flagged_at_events == ()


def test_open_loop_rollout_of_the_brick_matches_the_plan(brick_replay: Replay) -> None:
    assert brick_replay.rollout_steps == 20
    assert np.max(brick_replay.rollout_position) < ROLLOUT_TOLERANCE
    assert np.max(brick_replay.rollout_velocity) < ROLLOUT_TOLERANCE


@pytest.mark.slow
def test_finger_plan_is_consistent_despite_its_coarse_step() -> None:
    solved = plan(PROBLEMS / "finger.toml")
    checked = replay(solved.problem, solved.result)
    assert checked.consistent
    assert 0.05 < np.max(checked.velocity_ratio) < 0.5 * RATIO_LIMIT  # measured 0.32: the O(h²) gap, h = 0.04 s
    assert checked.position_ratio == pytest.approx(checked.velocity_ratio, rel=1e-6)  # its kinematics hold
    corrupted = with_inputs(solved.record(), 0.1, slice(10, 13), row=1)  # +0.1 N m on distal in free flight
    assert not replay(solved.problem, corrupted.result).consistent


# --- the replay file ---


def test_resample_times_ends_on_the_last_knot() -> None:
    assert resample_times(np.array([0.0, 0.5, 1.0]), 4.0) == pytest.approx([0, 0.25, 0.5, 0.75, 1.0])
    assert resample_times(np.array([0.0, 0.3]), 10.0) == pytest.approx([0, 0.1, 0.2, 0.3])
    assert resample_times(np.array([0.0, 0.35]), 10.0)[-2:] == pytest.approx([0.3, 0.35])


def test_replay_file_has_both_robots_at_the_resampled_rate(
    tmp_path: Path, brick: tuple[Problem, RunRecord], brick_replay: Replay
) -> None:
    _, record = brick
    path = tmp_path / "replay.mcap"
    write_replay(path, record, brick_replay, rate=60.0)
    topics = decoded(path)
    tf = topics["/tf"]
    assert len(tf) == 61  # 1 s at 60 Hz, both ends
    assert np.diff([t for t, _ in tf]) == pytest.approx(1e9 / 60, abs=1)
    for t, message in tf:
        frames = {x.child_frame_id: x for x in message.transforms}
        assert {"plan/brick", "sim/brick"} <= set(frames)
        assert all(x.parent_frame_id == "world" for x in message.transforms)
        assert all(x.timestamp.seconds * 10**9 + x.timestamp.nanos == t for x in message.transforms)
    last = {x.child_frame_id: x.translation for x in tf[-1][1].transforms}
    assert (last["plan/brick"].x, last["sim/brick"].x) == pytest.approx((0.5, 0.5), abs=1e-6)
    middle = {x.child_frame_id: x.translation.x for x in tf[30][1].transforms}  # t = 0.5 s, a knot
    assert middle["plan/brick"] == pytest.approx(record.result.q[0, 10], abs=1e-12)

    (plan_robot,), (sim_robot,) = topics[PLAN_ROBOT_TOPIC], topics[SIM_ROBOT_TOPIC]
    assert [e.frame_id for e in plan_robot[1].entities] == ["plan/brick"]
    assert [e.frame_id for e in sim_robot[1].entities] == ["sim/brick"]
    color = sim_robot[1].entities[0].cubes[0].color
    assert (color.r, color.g, color.b, color.a) == pytest.approx(SIM_COLOR)
    deviation = topics[DEVIATION_TOPIC]
    assert [m["k"] for _, m in deviation] == list(range(21))
    assert not any(m["flagged"] for _, m in deviation)
    assert deviation[7][1]["one_step"]["ratio"] == pytest.approx(brick_replay.velocity_ratio[6])
    assert deviation[7][1]["one_step"]["position_ratio"] == pytest.approx(brick_replay.position_ratio[6])
    with path.open("rb") as f:
        (metadata,) = [m.metadata for m in make_reader(f).iter_metadata() if m.name == "cto.replay"]
    assert float(metadata["max_position_ratio"]) == pytest.approx(np.max(brick_replay.position_ratio))
    assert float(metadata["max_ratio"]) == pytest.approx(np.max(brick_replay.velocity_ratio))


def test_a_record_whose_states_and_guess_come_from_result_files_replays(
    brick: tuple[Problem, RunRecord], brick_replay: Replay
) -> None:
    """Boundary states and guesses taken from result files (the runner's terrain variants) name
    them relative to the problem's folder, which a record does not keep: `cto replay` must not
    look for them, and the physics it rebuilds is the same."""
    record = brick[1]
    data = yaml.safe_load(record.problem_text)
    data["initial"] = {"result": {"file": "guesses/not_beside_the_record.mcap", "knot": 0}}
    data["final"] = {"result": {"file": "guesses/not_beside_the_record.mcap", "knot": -1}}
    data["initial_guess"] = {"kind": "result", "file": "guesses/not_beside_the_record.mcap"}
    moved = dataclasses.replace(record, problem_text=yaml.safe_dump(data))
    again = replay(recorded_model(moved), record.result)
    np.testing.assert_array_equal(again.velocity_ratio, brick_replay.velocity_ratio)


def test_link_carried_surface_is_drawn_on_both_robots(tmp_path: Path) -> None:
    problem = load(PROBLEMS / "finger.toml")  # the ellipse is carried by the link 'ellipse'
    N = 2
    result = Result(
        problem="finger", status="solved", joint_names=problem.robot.joint_names, actuator_names=["proximal", "distal"],
        contact_names=["fingertip"], limit_names=["proximal", "distal"], t=np.array([0.0, 0.04, 0.08]),
        q=np.tile(np.array([[0.0], [0.7], [-1.4]]), (1, N + 1)), v=np.zeros((3, N + 1)), u=np.zeros((2, N)),
        normal_force=np.zeros((1, N)), tangent_force=np.zeros((1, N)), force_world=np.zeros((1, 3, N)),
        contact_point=np.zeros((1, 3, N + 1)), gap=np.full((1, N + 1), 0.01), slip=np.zeros((1, N + 1)),
        limit_lower=np.zeros((2, N)), limit_upper=np.zeros((2, N)), limit_bounds=np.array([[-1.6, 1.6], [-2.2, 2.2]]),
        costs={}, objective=0.0, stages=[StageStats(0.0, 1, "Solve_Succeeded", True, 0.0, 0.0, 0.0)],
    )
    record = RunRecord(
        result=result, timeline=timeline(result, problem.friction), problem_file="finger.toml", problem_text=problem.file.text,
        problem_sha256=problem.file.sha256, urdf_name=problem.robot.urdf.name, urdf_text=problem.robot.urdf_text,
        solver_options={}, iterations=[], versions={},
    )
    path = tmp_path / "finger_replay.mcap"
    write_replay(path, record, replay(recorded_model(record), result), rate=50.0)
    (environment,) = decoded(path)["/scene/environment"]
    assert sorted((e.id, e.frame_id) for e in environment[1].entities) == [
        ("plan/ellipse", "plan/ellipse"), ("sim/ellipse", "sim/ellipse")]


# --- live streaming ---


@pytest.fixture(autouse=True)
def ctrl_c_raises() -> Iterator[None]:
    """Python's own SIGINT handler, which ``_thread.interrupt_main`` (the tests' Ctrl-C) calls. A
    process started in the background by a shell without job control inherits SIGINT ignored,
    and Python then installs no handler: the interrupt did nothing and the serve tests waited for
    it forever (a CI rehearsal launched with ``nohup … &``; py-spy showed serve's hold loop)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


WAIT = 120.0  # s, longest wait for an event of the server (never reached unless it hangs)


@pytest.fixture
def held(monkeypatch: pytest.MonkeyPatch) -> threading.Event:
    """Set when a single pass is over and the server starts holding the last frame."""
    event = threading.Event()
    real = serve_module._hold

    def hold(*args: Any) -> None:
        event.set()
        real(*args)

    monkeypatch.setattr(serve_module, "_hold", hold)
    return event


class ctrl_c_after(threading.Thread):  # noqa: N801  (used like a function)
    """A thread that presses Ctrl-C once every event is set (after ``then()``, if given): the
    tests wait on what the server does, never on a delay. Ctrl-C comes anyway after
    :data:`WAIT`, so a server that never gets there fails the test (``join``) instead of hanging it."""

    def __init__(self, *events: threading.Event, then: Any = None) -> None:
        super().__init__(daemon=True)
        self.events, self.then, self.reached = events, then, False
        self.start()

    def run(self) -> None:
        self.reached = all(event.wait(WAIT) for event in self.events)
        if self.reached and self.then is not None:
            self.then()
        _thread.interrupt_main()

    def join(self, timeout: float | None = None) -> None:
        super().join(timeout)
        assert self.reached, "the server never got there"


def test_serve_streams_every_message_with_wall_clock_stamps(
    tmp_path: Path, brick: tuple[Problem, RunRecord], brick_replay: Replay, held: threading.Event
) -> None:
    _, record = brick
    ctx = foxglove.Context()
    messages = replay_messages(ctx, record, brick_replay, rate=30.0)
    urls: list[str] = []
    thread = ctrl_c_after(held)  # Ctrl-C once the pass is over
    with foxglove.open_mcap(tmp_path / "live.mcap", context=ctx):  # a second sink sees what clients see
        serve(ctx, messages, port=0, speed=5.0, on_start=urls.append)
    thread.join()
    topics = decoded(tmp_path / "live.mcap")
    tf = topics["/tf"]
    assert len(tf) == 31 and len(topics[SIM_ROBOT_TOPIC]) == 1
    times = np.array([t for t, _ in tf])
    assert times[0] > 1.6e18  # wall clock, not trajectory time
    assert (times[-1] - times[0]) / 1e9 >= 0.2 - 1e-3  # 1 s of trajectory at 5×: never early (late if busy)
    stamp = tf[-1][1].transforms[0].timestamp
    assert stamp.seconds * 10**9 + stamp.nanos == times[-1]
    assert re.fullmatch(r"ws://127\.0\.0\.1:\d+", urls[0])


def test_serve_without_loop_holds_the_last_frame_until_ctrl_c(
    tmp_path: Path, brick: tuple[Problem, RunRecord], brick_replay: Replay, held: threading.Event,
    monkeypatch: pytest.MonkeyPatch
) -> None:
    listeners: list[serve_module._Subscriptions] = []
    resent = threading.Event()
    real_send = serve_module._send

    class Recorded(serve_module._Subscriptions):
        def __init__(self) -> None:
            super().__init__()
            listeners.append(self)

    def send(messages: Any) -> None:
        real_send(messages)
        if held.is_set():
            resent.set()

    def late_viewer() -> None:  # what the server calls when a viewer subscribes after the pass
        listeners[0].on_subscribe(None, None)

    monkeypatch.setattr(serve_module, "_Subscriptions", Recorded)
    monkeypatch.setattr(serve_module, "_send", send)
    _, record = brick
    ctx = foxglove.Context()
    messages = replay_messages(ctx, record, brick_replay, rate=30.0)
    subscribed = threading.Event()
    viewer = ctrl_c_after(held, then=lambda: (late_viewer(), subscribed.set(), resent.wait(WAIT)))
    with foxglove.open_mcap(tmp_path / "live.mcap", context=ctx):
        serve(ctx, messages, port=0, speed=5.0)
    viewer.join()
    assert resent.is_set()  # still serving after the pass: the late viewer was answered, then Ctrl-C
    topics = decoded(tmp_path / "live.mcap")
    assert len(topics["/tf"]) == 32 and len(topics[SIM_ROBOT_TOPIC]) == 2  # the late viewer got scene and frame
    pose = [[(tf.translation.x, tf.translation.z) for tf in m.transforms] for _, m in topics["/tf"][-2:]]
    assert pose[0] == pose[1]  # the frame held is the last one


def test_serve_stops_cleanly_on_ctrl_c(brick: tuple[Problem, RunRecord], brick_replay: Replay) -> None:
    _, record = brick
    ctx = foxglove.Context()
    urls: list[str] = []
    listening = threading.Event()
    thread = ctrl_c_after(listening)  # what Ctrl-C does, while it loops

    def started(url: str) -> None:
        urls.append(url)
        listening.set()

    serve(ctx, replay_messages(ctx, record, brick_replay, rate=30.0), port=0, loop=True, on_start=started)
    thread.join()
    port = int(urls[0].rsplit(":", 1)[1])
    assert port_frees(port, within=WAIT)  # the server's stop() closes its socket asynchronously


def port_frees(port: int, within: float) -> bool:
    """Whether 127.0.0.1:port can be bound within ``within`` seconds (polled)."""
    deadline = time.monotonic() + within
    while True:
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
                return True
            except OSError:
                if time.monotonic() > deadline:
                    return False
        time.sleep(0.02)


# --- the command ---


def test_replay_result_returns_the_per_step_deviations_of_a_result_file(
    tmp_path: Path, brick: tuple[Problem, RunRecord], monkeypatch: pytest.MonkeyPatch
) -> None:
    """The library's replay of a result file, without the CLI: the replay file written (by
    default beside the working directory), the per-step deviations returned; an output that is
    the result file itself is refused before anything is read or written."""
    _, record = brick
    result_file = tmp_path / "brick.mcap"
    write_record(result_file, record)
    monkeypatch.chdir(tmp_path)
    done = replay_result(result_file, rate=30.0)
    assert isinstance(done, ReplayRun) and done.path == Path("brick_replay.mcap") and done.path.is_file()
    N = done.record.result.N
    assert N == record.result.N == 20
    assert done.replay.one_step_position.shape == done.replay.one_step_velocity.shape == (N,)
    assert done.replay.rollout_position.shape == (N + 1,)
    assert done.replay.consistent and np.max(done.replay.velocity_ratio) <= RATIO_LIMIT
    before = result_file.read_bytes()
    with pytest.raises(CtoError, match="is an input of this command"):
        replay_result(result_file, result_file)
    assert result_file.read_bytes() == before


def test_cli_exit_codes(tmp_path: Path, brick: tuple[Problem, RunRecord]) -> None:
    _, record = brick
    good, bad = tmp_path / "brick.mcap", tmp_path / "corrupted.mcap"
    write_record(good, record)
    write_record(bad, with_inputs(record, 2.0, slice(6, 9)))

    r = runner.invoke(app, ["replay", str(good), "-o", str(tmp_path / "good_replay.mcap")])
    assert r.exit_code == 0, r.output
    assert "consistent" in r.output and (tmp_path / "good_replay.mcap").is_file()
    r = runner.invoke(app, ["replay", str(bad), "-o", str(tmp_path / "bad_replay.mcap"), "--rate", "30"])
    assert r.exit_code == 1, r.output
    assert "flagged (steps 7, 8, 9)" in r.output
    write_record(jumped := tmp_path / "jumped.mcap", with_offset(record, 4.8, slice(11, None)))
    r = runner.invoke(app, ["replay", str(jumped), "-o", str(tmp_path / "jumped_replay.mcap"), "--rate", "30"])
    assert r.exit_code == 1 and "flagged (steps 11)" in r.output, r.output
    for path in (PROBLEMS / "brick.yaml", tmp_path / "missing.mcap"):
        r = runner.invoke(app, ["replay", str(path), "-o", str(tmp_path / "x.mcap")])
        assert r.exit_code == 2 and r.output.startswith("error: ")
    assert not (tmp_path / "x.mcap").exists()


def test_cli_serve_keeps_serving_until_ctrl_c(
    tmp_path: Path, brick: tuple[Problem, RunRecord], held: threading.Event
) -> None:
    _, record = brick
    write_record(tmp_path / "brick.mcap", record)
    thread = ctrl_c_after(held)  # Ctrl-C once the pass is over and the command holds the last frame
    r = runner.invoke(app, ["replay", str(tmp_path / "brick.mcap"), "-o", str(tmp_path / "r.mcap"), "--serve",
                            "--speed", "20", "--port", "0", "--rate", "20"])
    thread.join()
    assert r.exit_code == 0, r.output
    assert "serving on ws://127.0.0.1:" in r.output and "(Ctrl-C stops)" in r.output and "stopped" in r.output
    assert "until Ctrl-C" in runner.invoke(app, ["replay", "--help"]).output


def test_cli_serve_on_a_busy_port_exits_2(tmp_path: Path, brick: tuple[Problem, RunRecord]) -> None:
    _, record = brick
    write_record(tmp_path / "brick.mcap", record)
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        r = runner.invoke(app, ["replay", str(tmp_path / "brick.mcap"), "-o", str(tmp_path / "r.mcap"), "--serve",
                                "--port", str(port)])
    assert r.exit_code == 2 and f"error: cannot serve on 127.0.0.1:{port}" in r.output


def test_replay_json_schemas_use_only_types_foxglove_reads(
    tmp_path: Path, brick: tuple[Problem, RunRecord], brick_replay: Replay
) -> None:
    # Foxglove Studio reports 'Unsupported type ["number","null"]' for union types (seen in the real viewer)
    _, record = brick
    write_replay(tmp_path / "replay.mcap", record, brick_replay)

    def types(node: Any) -> list[Any]:
        """Every value of a "type" key in a JSON schema."""
        if isinstance(node, list):
            return [t for v in node for t in types(v)]
        if not isinstance(node, dict):
            return []
        own = [node["type"]] if "type" in node else []
        return own + [t for k, v in node.items() if k != "type" for t in types(v)]

    with (tmp_path / "replay.mcap").open("rb") as f:
        summary = make_reader(f).get_summary()
    schemas = [json.loads(s.data) for s in summary.schemas.values() if s.encoding == "jsonschema"]
    assert len(schemas) == 2
    assert all(isinstance(t, str) for schema in schemas for t in types(schema))
