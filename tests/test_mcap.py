"""Round trip of result files through MCAP: contents, Foxglove conventions, determinism,
atomic writes and the errors for unreadable files."""

from __future__ import annotations

import dataclasses
import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap.writer import Writer

from cto.errors import ResultFileError
from cto.io import RunRecord, mcap_write, read_record, read_topics, write_record
from cto.io.recorded import recorded_model
from cto.friction import PLANAR
from cto.modes import timeline
from cto.result import Residuals, Result, StageStats

N = 4
JOINTS = ["x", "z", "theta"]
ACTUATORS = ["x", "theta"]
CONTACTS = ["left", "right"]
LIMITS = ["theta"]
BOUNDS = (-0.5, 0.5)
ROOT = Path(__file__).resolve().parent.parent
PROBLEM_TEXT = (ROOT / "problems/brick.yaml").read_text()  # the scene draws the physics of the stored text
URDF_TEXT = (ROOT / "robots/brick.urdf").read_text()
ITERATION_KEYS = ["stage", "iteration", "objective", "inf_pr", "inf_du", "complementarity", "parameter"]


def make_result(seed: int = 0, build_time: float = 0.25, solve_time: float = 1.5) -> Result:
    """A small Result with every array of the right shape and a timeline with several modes."""
    rng = np.random.default_rng(seed)
    nq, nu, nc, nl = len(JOINTS), len(ACTUATORS), len(CONTACTS), len(LIMITS)
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.05, 0.15, N))])
    q = rng.uniform(-0.4, 0.4, (nq, N + 1))
    q[2, 2], q[2, 4] = BOUNDS  # theta at its lower stop at step 2, upper at step 4
    gap = rng.uniform(0.01, 0.1, (nc, N + 1))
    gap[:, 2:] = 0.0  # both contacts close from step 2
    slip = rng.choice([-0.5, 0.0, 0.5], (nc, N + 1))
    return Result(
        problem="synthetic",
        status="Solve_Succeeded",
        joint_names=JOINTS,
        actuator_names=ACTUATORS,
        contact_names=CONTACTS,
        limit_names=LIMITS,
        t=t,
        q=q,
        v=rng.normal(size=(nq, N + 1)),
        u=rng.normal(size=(nu, N)),
        normal_force=rng.uniform(0, 10, (nc, N)),
        tangent_force=rng.normal(size=(nc, N)),
        force_world=rng.normal(size=(nc, 3, N)),
        contact_point=rng.normal(size=(nc, 3, N + 1)),
        gap=gap,
        slip=slip,
        limit_lower=rng.uniform(0, 1, (nl, N)),
        limit_upper=rng.uniform(0, 1, (nl, N)),
        limit_bounds=np.array([BOUNDS]),
        costs={"effort": float(rng.uniform()), "time": float(rng.uniform())},
        objective=float(rng.uniform()),
        stages=[
            StageStats(1.0, 12, "Solve_Succeeded", True, 0.7, 3.0, 1e-2),
            StageStats(1e-3, 7, "Solve_Succeeded", True, 0.8, 2.5, 1e-6),
        ],
        residuals=Residuals(1e-9, 1e-8, -1e-9, 0.0, 0.0),
        nlp_size={"variables": 120, "constraints": 96},
        build_time=build_time,
        solve_time=solve_time,
        extras={"lambda_plus": rng.normal(size=(nc, N))},
    )


def make_record(**result_kwargs: Any) -> RunRecord:
    result = make_result(**result_kwargs)
    rng = np.random.default_rng(1)
    iterations = [
        {"stage": float(s), "iteration": float(i), **{k: float(rng.uniform()) for k in ITERATION_KEYS[2:]}}
        for s in range(2)
        for i in range(3)
    ]
    return RunRecord(
        result=result,
        timeline=timeline(result, PLANAR),
        problem_file="synthetic.yaml",
        problem_text=PROBLEM_TEXT,
        problem_sha256=hashlib.sha256(PROBLEM_TEXT.encode()).hexdigest(),
        urdf_name="robot.urdf",
        urdf_text=URDF_TEXT,
        solver_options={"tol": 1e-8, "max_iter": 500, "linear_solver": "mumps"},
        iterations=iterations,
        versions={"cto": "0.1.0", "casadi": "3.8.0", "pinocchio": "4.1.0"},
    )


@pytest.fixture
def record() -> RunRecord:
    return make_record()


@pytest.fixture
def written(tmp_path: Path, record: RunRecord) -> Path:
    path = tmp_path / "run.mcap"
    write_record(path, record)
    return path


def raw(path: Path) -> dict[str, Any]:
    """Everything in the file as the plain mcap reader sees it."""
    with path.open("rb") as f:
        reader = make_reader(f, validate_crcs=True)
        return {
            "summary": reader.get_summary(),
            "header": reader.get_header(),
            "metadata": {m.name: dict(m.metadata) for m in reader.iter_metadata()},
            "attachments": {a.name: a for a in reader.iter_attachments()},
            "messages": [(s, c, m) for s, c, m in reader.iter_messages(log_time_order=False)],
        }


def array_fields() -> list[str]:
    return [f.name for f in dataclasses.fields(Result) if f.type == "np.ndarray"]


# --- round trip -------------------------------------------------------------------------------


def test_arrays_and_fields_round_trip(written: Path, record: RunRecord) -> None:
    back = read_record(written).result
    for name in array_fields():
        a, b = getattr(record.result, name), getattr(back, name)
        assert a.shape == b.shape and np.array_equal(a, b), name
    assert np.array_equal(back.extras["lambda_plus"], record.result.extras["lambda_plus"])
    assert back.to_dict() == record.result.to_dict()  # scalars, stages, residuals, timings too


def test_timeline_comes_back_from_the_mode_topics(written: Path, record: RunRecord) -> None:
    back = read_record(written).timeline
    assert np.array_equal(back.t, record.timeline.t)
    assert back.contacts == record.timeline.contacts
    assert back.limits == record.timeline.limits
    assert back.limits["theta"][1] == "lower" and back.limits["theta"][3] == "upper"
    assert back.distinct_modes() > 1


def test_record_fields_round_trip(written: Path, record: RunRecord) -> None:
    back = read_record(written)
    for name in ["problem_file", "problem_text", "problem_sha256", "urdf_name", "urdf_text", "solver_options",
                 "iterations", "versions"]:
        assert getattr(back, name) == getattr(record, name), name


def test_timings_restored_from_metadata(tmp_path: Path) -> None:
    path = tmp_path / "t.mcap"
    write_record(path, make_record(build_time=0.125, solve_time=9.75))
    back = read_record(path).result
    assert (back.build_time, back.solve_time) == (0.125, 9.75)
    assert [s.wall_time for s in back.stages] == [0.7, 0.8]


# --- file contents ----------------------------------------------------------------------------


def test_metadata(written: Path, record: RunRecord) -> None:
    meta = raw(written)["metadata"]
    assert set(meta) == {"cto", "cto.timing"}
    cto = meta["cto"]
    assert all(isinstance(v, str) for m in meta.values() for v in m.values())
    assert cto["problem_name"] == "synthetic"
    assert cto["problem_file"] == "synthetic.yaml"
    assert cto["problem_sha256"] == record.problem_sha256
    assert cto["status"] == "Solve_Succeeded"
    assert float(cto["objective"]) == record.result.objective
    assert json.loads(cto["residuals"]) == dataclasses.asdict(record.result.residuals)
    assert json.loads(cto["versions"]) == record.versions
    assert cto["solver_options"] == json.dumps(record.solver_options, sort_keys=True)
    assert json.loads(cto["nlp_size"]) == record.result.nlp_size
    timing = meta["cto.timing"]
    assert float(timing["build_time"]) == 0.25 and float(timing["solve_time"]) == 1.5
    assert json.loads(timing["stage_wall_times"]) == [0.7, 0.8]


def test_attachments(written: Path, record: RunRecord) -> None:
    attachments = raw(written)["attachments"]
    assert set(attachments) == {"synthetic.yaml", "robot.urdf", "result.json"}
    assert attachments["synthetic.yaml"].media_type == "application/yaml"
    assert attachments["synthetic.yaml"].data == PROBLEM_TEXT.encode()
    assert attachments["robot.urdf"].media_type == "application/xml"
    assert attachments["robot.urdf"].data == URDF_TEXT.encode()
    expected = record.result.to_dict()
    expected["build_time"] = expected["solve_time"] = 0.0
    for stage in expected["stages"]:
        stage["wall_time"] = 0.0
    assert attachments["result.json"].data == json.dumps(expected, sort_keys=True).encode()
    assert all(a.log_time == 0 and a.create_time == 0 for a in attachments.values())


def test_toml_problem_media_type(tmp_path: Path) -> None:
    path = tmp_path / "t.mcap"
    record = make_record()
    write_record(path, dataclasses.replace(record, problem_file="synthetic.toml"), model=recorded_model(record))
    assert raw(path)["attachments"]["synthetic.toml"].media_type == "application/toml"


def test_zstd_chunks(written: Path) -> None:
    chunks = raw(written)["summary"].chunk_indexes
    assert chunks and all(c.compression == "zstd" for c in chunks)


def test_topics_and_counts(written: Path, record: RunRecord) -> None:
    topics = read_topics(written)
    knots = {
        "/state",
        "/contacts/left",
        "/contacts/right",
        "/modes/contacts/left",
        "/modes/contacts/right",
        "/modes/limits/theta",
    }
    assert set(topics) == knots | {"/solver/iterations", "/robot_description"}  # JSON topics only
    assert all(len(topics[name]) == N + 1 for name in knots)
    assert [t for t, _ in topics["/solver/iterations"]] == list(range(len(record.iterations)))
    assert [m for _, m in topics["/solver/iterations"]] == record.iterations


def test_log_times(written: Path, record: RunRecord) -> None:
    topics = read_topics(written)
    t_ns = [round(t * 1e9) for t in record.result.t]
    assert [t for t, _ in topics["/state"]] == t_ns
    assert [m["t"] for _, m in topics["/state"]] == list(record.result.t)
    messages = raw(written)["messages"]
    assert all(0 <= m.log_time <= t_ns[-1] and m.publish_time == m.log_time for _, _, m in messages)
    assert [m.log_time for _, _, m in messages] == sorted(m.log_time for _, _, m in messages)


def test_knot_values(written: Path, record: RunRecord) -> None:
    r, topics = record.result, read_topics(written)
    state = [m for _, m in topics["/state"]]
    assert state[0]["u"] == {"x": 0.0, "theta": 0.0}
    assert state[3]["u"] == {"x": r.u[0, 2], "theta": r.u[1, 2]}
    assert state[3]["q"] == dict(zip(JOINTS, r.q[:, 3], strict=True))
    assert state[3]["v"] == dict(zip(JOINTS, r.v[:, 3], strict=True))
    right = [m for _, m in topics["/contacts/right"]]
    assert right[0]["normal_force"] == 0.0 and right[0]["force"] == {"x": 0.0, "y": 0.0, "z": 0.0}
    assert right[2]["normal_force"] == r.normal_force[1, 1] and right[2]["tangent_force"] == r.tangent_force[1, 0, 1]
    assert right[2]["force"] == dict(zip("xyz", r.force_world[1, :, 1], strict=True))
    assert right[2]["point"] == dict(zip("xyz", r.contact_point[1, :, 2], strict=True))
    assert (right[2]["gap"], right[2]["slip"]) == (r.gap[1, 2], r.slip[1, 0, 2])
    modes = record.timeline.contacts["right"]
    assert [m["mode"] for m in right] == [modes[0], *modes]
    assert [m["mode"] for _, m in topics["/modes/contacts/right"]] == [modes[0], *modes]


# --- schemas ----------------------------------------------------------------------------------


def check(value: Any, schema: dict[str, Any], where: str) -> None:
    """A minimal JSON-schema check: type number/string/object, required keys, properties, enum."""
    kind = schema.get("type")
    if kind == "number":
        assert isinstance(value, (int, float)) and not isinstance(value, bool), where
    elif kind == "string":
        assert isinstance(value, str), where
        assert value in schema.get("enum", [value]), where
    elif kind == "object":
        assert isinstance(value, dict), where
        assert set(schema.get("required", [])) <= set(value), where
        for key, sub in schema.get("properties", {}).items():
            if key in value:
                check(value[key], sub, f"{where}.{key}")
    else:
        raise AssertionError(f"{where}: unexpected schema type {kind!r}")


def test_messages_match_their_schemas(written: Path) -> None:
    titles = {}
    for schema, channel, message in raw(written)["messages"]:
        if channel.message_encoding == "protobuf":  # the 3D scene: tests/test_scene.py
            continue
        assert channel.message_encoding == "json" and schema.encoding == "jsonschema"
        definition = json.loads(schema.data)
        assert definition["title"] == schema.name
        titles[channel.topic] = schema.name
        check(json.loads(message.data), definition, channel.topic)
    assert titles == {
        "/state": "cto.State",
        "/contacts/left": "cto.Contact",
        "/contacts/right": "cto.Contact",
        "/modes/contacts/left": "cto.ContactMode",
        "/modes/contacts/right": "cto.ContactMode",
        "/modes/limits/theta": "cto.LimitMode",
        "/solver/iterations": "cto.SolverIteration",
        "/robot_description": "std_msgs/String",
    }


def test_non_finite_numbers_are_written_as_null(tmp_path: Path) -> None:
    record = make_record()
    r = record.result
    r.q[JOINTS.index("z"), 1] = np.nan
    r.normal_force[CONTACTS.index("right"), 0] = np.inf  # the interval ending at knot 1
    record.iterations[2]["inf_pr"] = -np.inf
    path = tmp_path / "failed.mcap"
    write_record(path, record)

    def refuse(token: str) -> None:
        raise ValueError(f"not JSON: {token}")

    for _, channel, message in raw(path)["messages"]:
        if channel.message_encoding == "json":
            json.loads(message.data, parse_constant=refuse)
    topics = read_topics(path)
    assert topics["/state"][1][1]["q"] == {"x": float(r.q[0, 1]), "z": None, "theta": float(r.q[2, 1])}
    assert topics["/contacts/right"][1][1]["normal_force"] is None
    assert topics["/solver/iterations"][2][1]["inf_pr"] is None
    assert np.isnan(read_record(path).result.q[1, 1])  # the result itself keeps its NaN


def test_schema_check_rejects_bad_messages() -> None:
    schema = {"type": "object", "properties": {"a": {"type": "number"}, "m": {"type": "string", "enum": ["x"]}},
              "required": ["a", "m"]}
    check({"a": 1.0, "m": "x"}, schema, "ok")
    for bad in [{"a": 1.0}, {"a": "1", "m": "x"}, {"a": 1.0, "m": "y"}, []]:
        with pytest.raises(AssertionError):
            check(bad, schema, "bad")


# --- determinism ------------------------------------------------------------------------------


def test_two_writes_differ_only_in_timing(tmp_path: Path) -> None:
    a, b = tmp_path / "a.mcap", tmp_path / "b.mcap"
    write_record(a, make_record(build_time=0.1, solve_time=1.0))
    write_record(b, make_record(build_time=0.2, solve_time=2.0))
    ra, rb = raw(a), raw(b)
    assert read_topics(a) == read_topics(b)
    assert [(m.channel_id, m.log_time, m.data) for _, _, m in ra["messages"]] == [
        (m.channel_id, m.log_time, m.data) for _, _, m in rb["messages"]
    ]
    assert {n: x.data for n, x in ra["attachments"].items()} == {n: x.data for n, x in rb["attachments"].items()}
    assert ra["metadata"]["cto"] == rb["metadata"]["cto"]
    assert ra["metadata"]["cto.timing"] != rb["metadata"]["cto.timing"]


def test_equal_timing_gives_identical_bytes(tmp_path: Path) -> None:
    a, b = tmp_path / "a.mcap", tmp_path / "b.mcap"
    write_record(a, make_record())
    write_record(b, make_record())
    assert a.read_bytes() == b.read_bytes()


# --- atomic write -----------------------------------------------------------------------------


def fail(*args: Any) -> None:
    raise RuntimeError("boom")


def test_failed_write_leaves_nothing(tmp_path: Path, record: RunRecord, monkeypatch: pytest.MonkeyPatch) -> None:
    seen: list[str] = []

    def fail_midway(*args: Any) -> None:
        seen.extend(p.name for p in tmp_path.iterdir())
        fail()

    monkeypatch.setattr(mcap_write, "_iteration_messages", fail_midway)
    with pytest.raises(RuntimeError, match="boom"):
        write_record(tmp_path / "run.mcap", record)
    assert len(seen) == 1 and seen[0].startswith(".run.mcap.") and seen[0].endswith(".tmp")  # the open temp file
    assert list(tmp_path.iterdir()) == []


def test_failed_write_keeps_existing_file(written: Path, record: RunRecord, monkeypatch: pytest.MonkeyPatch) -> None:
    before = written.read_bytes()
    monkeypatch.setattr(mcap_write, "_mode_messages", fail)
    with pytest.raises(RuntimeError, match="boom"):
        write_record(written, record)
    assert written.read_bytes() == before
    assert list(written.parent.iterdir()) == [written]


def test_write_replaces_existing_file(written: Path) -> None:
    write_record(written, make_record(solve_time=42.0))
    assert read_record(written).result.solve_time == 42.0
    assert list(written.parent.iterdir()) == [written]


# --- unreadable files -------------------------------------------------------------------------


def not_cto_mcap(path: Path) -> None:
    with path.open("wb") as f:
        writer = Writer(f)
        writer.start()
        writer.add_metadata("other", {"k": "v"})
        writer.add_attachment(0, 0, "x.txt", "text/plain", b"x")
        writer.finish()


def truncated(path: Path) -> None:
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])


def corrupt_chunk(path: Path) -> None:
    chunk = raw(path)["summary"].chunk_indexes[0]
    data = bytearray(path.read_bytes())
    middle = chunk.chunk_start_offset + chunk.chunk_length // 2
    data[middle] ^= 0xFF
    path.write_bytes(bytes(data))


@pytest.mark.parametrize(
    ("damage", "message"),
    [
        (lambda p: p.unlink(), "no such file"),
        (lambda p: p.write_text("name: brick\n"), "not an MCAP file"),
        (lambda p: p.write_bytes(b""), "not an MCAP file"),
        (not_cto_mcap, "not a cto result file (no 'cto' metadata)"),
        (truncated, "truncated or corrupt MCAP file"),
        (corrupt_chunk, "truncated or corrupt MCAP file"),
    ],
    ids=["missing", "text", "empty", "not-cto", "truncated", "corrupt"],
)
def test_unreadable_files(written: Path, damage: Any, message: str) -> None:
    damage(written)
    with pytest.raises(ResultFileError) as err:
        read_record(written)
    text = str(err.value)
    assert text.startswith(f"{written}: ") and message in text and "\n" not in text


def test_directory_is_not_a_result_file(tmp_path: Path) -> None:
    with pytest.raises(ResultFileError, match="cannot read"):
        read_record(tmp_path)
