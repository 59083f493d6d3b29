"""The 3D scene of result files (cto.io.scene) read back with an independent reader (mcap + the
protobuf schemas in the file), checked against pinocchio and the record; and the layouts."""

from __future__ import annotations

import dataclasses
import hashlib
import io
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
import pytest
from mcap.decoder import DecoderFactory as _DecoderFactory
from mcap.reader import make_reader
from typer.testing import CliRunner

from cto.cli import app
from cto.errors import SpecError
from cto.io import RunRecord, read_record, write_record
from cto.io.recorded import recorded_model
from cto.io.scene import (
    CONTACT_DIAMETER,
    ELLIPSE_DEPTH,
    PLANE_MARGIN,
    PLANE_THICKNESS,
    force_scale,
)
from cto.layout import PLOT, RAW, STATES, THREE_D, layout
from cto.friction import PLANAR
from cto.modes import MODES, timeline
from cto.result import Result, StageStats

ROOT = Path(__file__).resolve().parent.parent
N = 5
SCENE_TOPICS = {
    "/tf": ("foxglove.FrameTransforms", "protobuf"),
    "/scene/robot": ("foxglove.SceneUpdate", "protobuf"),
    "/scene/environment": ("foxglove.SceneUpdate", "protobuf"),
    "/scene/contacts": ("foxglove.SceneUpdate", "protobuf"),
    "/robot_description": ("std_msgs/String", "json"),
}
MESH_URDF = """<robot name="tool">
  <material name="steel"><color rgba="0.2 0.3 0.4 1"/></material>
  <link name="base">
    <visual><origin xyz="0 0 0.1" rpy="0.5 0 0"/><geometry><mesh filename="meshes/bar.stl" scale="2 2 2"/></geometry>
      <material name="steel"/></visual>
  </link>
  <link name="arm">
    <inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/missing.stl"/></geometry></visual>
  </link>
  <joint name="swing" type="revolute">
    <parent link="base"/><child link="arm"/><origin xyz="0.1 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
"""
TOOL_PROBLEM = """name: tool
robot: {urdf: tool.urdf}
environment: {surfaces: [{name: ground, kind: plane}]}
horizon: {steps: 5, time_step: {kind: fixed, h: 0.1}}
"""


class _JsonDecoderFactory(_DecoderFactory):
    def decoder_for(self, message_encoding: str, schema: Any) -> Any:
        return json.loads if message_encoding == "json" else None


def make_record(urdf: Path, problem: Path, joints: list[str], contacts: list[str], seed: int = 0) -> RunRecord:
    """A record of random knots for a shipped robot and problem (no solve): joints in the given order."""
    rng = np.random.default_rng(seed)
    nq, nc = len(joints), len(contacts)
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.05, 0.15, N))])
    gap = rng.uniform(0.0, 0.01, (nc, N + 1))
    gap[:, 2:4] = 0.0
    force = rng.normal(size=(nc, 3, N))
    force[:, :, 0] = 0.0  # no force in the first interval: no arrow at knot 1
    result = Result(
        problem=problem.stem, status="solved", joint_names=joints, actuator_names=[], contact_names=contacts,
        limit_names=[], t=t, q=rng.uniform(-1.0, 1.0, (nq, N + 1)), v=np.zeros((nq, N + 1)), u=np.zeros((0, N)),
        normal_force=rng.uniform(0.0, 5.0, (nc, N)), tangent_force=np.zeros((nc, N)), force_world=force,
        contact_point=rng.normal(scale=0.2, size=(nc, 3, N + 1)), gap=gap,
        slip=rng.choice([-0.5, 0.0, 0.5], (nc, N + 1)), limit_lower=np.zeros((0, N)), limit_upper=np.zeros((0, N)),
        limit_bounds=np.zeros((0, 2)), costs={}, objective=0.0,
        stages=[StageStats(0.0, 1, "Solve_Succeeded", True, 0.0, 0.0, 0.0)],
    )
    text = problem.read_text()
    return RunRecord(
        result=result, timeline=timeline(result, PLANAR), problem_file=problem.name, problem_text=text,
        problem_sha256=hashlib.sha256(text.encode()).hexdigest(), urdf_name=urdf.name, urdf_text=urdf.read_text(),
        solver_options={}, iterations=[], versions={},
    )


@pytest.fixture(scope="module")
def finger() -> RunRecord:
    # pinocchio's order is ellipse, proximal, distal: the scene must map q by name
    return make_record(ROOT / "robots/finger.urdf", ROOT / "problems/finger.toml", ["proximal", "distal", "ellipse"],
                       ["fingertip"])


@pytest.fixture(scope="module")
def brick() -> RunRecord:
    return make_record(ROOT / "robots/brick.urdf", ROOT / "problems/brick.yaml", ["x", "z", "theta"],
                       ["bottom_left", "top_right"], seed=1)


@pytest.fixture(scope="module")
def tool(tmp_path_factory: pytest.TempPathFactory) -> tuple[RunRecord, Path]:
    """A fixed-base robot (root link 'base') with a mesh visual and a missing one; its mesh folder."""
    import trimesh  # the mesh stack (~1 s), imported by the tests that use it, not while collecting

    folder = tmp_path_factory.mktemp("tool")
    (folder / "meshes").mkdir()
    trimesh.creation.box(extents=[0.01, 0.02, 0.08]).export(folder / "meshes/bar.stl")
    (folder / "tool.urdf").write_text(MESH_URDF)
    (folder / "tool.yaml").write_text(TOOL_PROBLEM)
    return make_record(folder / "tool.urdf", folder / "tool.yaml", ["swing"], []), folder


def scene(path: Path) -> dict[str, list[tuple[int, Any, Any]]]:
    """Scene topic → [(log_time, channel, decoded message)], decoded from the file's own schemas."""
    protobuf = pytest.importorskip("mcap_protobuf.decoder", reason="needs mcap-protobuf-support (the test extra)")
    out: dict[str, list[tuple[int, Any, Any]]] = {}
    with path.open("rb") as f:
        reader = make_reader(f, decoder_factories=[protobuf.DecoderFactory(), _JsonDecoderFactory()])
        for schema, channel, message, decoded in reader.iter_decoded_messages(topics=list(SCENE_TOPICS)):
            assert (schema.name, channel.message_encoding) == SCENE_TOPICS[channel.topic]
            out.setdefault(channel.topic, []).append((message.log_time, channel, decoded))
    return out


def written(tmp_path: Path, record: RunRecord, name: str = "run.mcap", mesh_dir: Path | None = None) -> Path:
    path = tmp_path / name
    write_record(path, record, mesh_dir=mesh_dir)
    return path


def knot_ns(record: RunRecord) -> list[int]:
    return [round(float(t) * 1e9) for t in record.result.t]


def ns(stamp: Any) -> int:
    return stamp.seconds * 10**9 + stamp.nanos


def xyz(v: Any) -> np.ndarray:
    return np.array([v.x, v.y, v.z])


def rotation(q: Any) -> np.ndarray:
    return pin.Quaternion(q.w, q.x, q.y, q.z).matrix()


def rgba(c: Any) -> tuple[float, ...]:
    return (c.r, c.g, c.b, c.a)


def pinocchio_placements(urdf: Path, record: RunRecord, k: int) -> dict[str, pin.SE3]:
    """World placement of every body frame at knot k, from pinocchio alone (not cto.robot)."""
    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    q = pin.neutral(model)
    r = record.result
    for name, value in zip(r.joint_names, r.q[:, k], strict=True):
        joint = model.joints[model.getJointId(name)]
        if joint.nq == 2:  # continuous: (cos, sin)
            q[joint.idx_q : joint.idx_q + 2] = math.cos(value), math.sin(value)
        else:
            q[joint.idx_q] = value
    pin.framesForwardKinematics(model, data, q)
    return {f.name: data.oMf[i] for i, f in enumerate(model.frames) if f.type == pin.FrameType.BODY}


# --- topics -----------------------------------------------------------------------------------


def test_every_scene_topic_decodes_with_the_mcap_reader(tmp_path: Path, finger: RunRecord) -> None:
    topics = scene(written(tmp_path, finger))
    assert set(topics) == set(SCENE_TOPICS)
    counts = {name: len(messages) for name, messages in topics.items()}
    assert counts == {"/tf": N + 1, "/scene/contacts": N + 1, "/scene/robot": 1, "/scene/environment": 1,
                      "/robot_description": 1}
    assert [t for t, _, _ in topics["/scene/contacts"]] == knot_ns(finger)
    once = ("/scene/robot", "/scene/environment", "/robot_description")
    assert all(t == 0 for name in once for t, _, _ in topics[name])
    assert topics["/robot_description"][0][2] == {"data": finger.urdf_text}


def test_tf_has_every_link_at_every_knot_at_its_placement(tmp_path: Path, finger: RunRecord) -> None:
    tf = scene(written(tmp_path, finger))["/tf"]
    assert [t for t, _, _ in tf] == knot_ns(finger)
    for k, (t, _, message) in enumerate(tf):
        expected = pinocchio_placements(ROOT / "robots/finger.urdf", finger, k)
        del expected["world"]  # the fixed frame itself
        assert [x.child_frame_id for x in message.transforms] == list(expected)
        for x in message.transforms:
            assert x.parent_frame_id == "world" and ns(x.timestamp) == t
            placement = expected[x.child_frame_id]
            assert np.allclose(xyz(x.translation), placement.translation, atol=1e-12)
            assert np.allclose(rotation(x.rotation), placement.rotation, atol=1e-12)


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_a_root_link_other_than_world_gets_a_transform(tmp_path: Path, tool: tuple[RunRecord, Path]) -> None:
    record, folder = tool
    tf = scene(written(tmp_path, record, mesh_dir=folder))["/tf"]
    for k, (_, _, message) in enumerate(tf):
        expected = pinocchio_placements(folder / "tool.urdf", record, k)
        assert [x.child_frame_id for x in message.transforms] == ["base", "arm"] == list(expected)
        arm = message.transforms[1]
        assert np.allclose(rotation(arm.rotation), expected["arm"].rotation, atol=1e-12)


# --- robot ------------------------------------------------------------------------------------


def test_robot_entities_are_the_urdf_visuals_locked_to_their_links(tmp_path: Path, finger: RunRecord) -> None:
    [(_, _, update)] = scene(written(tmp_path, finger))["/scene/robot"]
    entities = {e.id: e for e in update.entities}
    assert list(entities) == ["proximal", "distal", "fingertip"]  # links without visuals have none
    assert all(e.frame_id == e.id and e.frame_locked and ns(e.timestamp) == 0 for e in entities.values())
    [rod] = entities["proximal"].cylinders
    assert np.allclose(xyz(rod.size), [0.016, 0.016, 0.12]) and np.allclose(xyz(rod.pose.position), [0, 0, -0.06])
    assert (rod.bottom_scale, rod.top_scale) == (1.0, 1.0)  # a cylinder, not a cone
    assert np.allclose(rgba(rod.color), [0.6, 0.6, 0.65, 1.0])
    [tip] = entities["fingertip"].spheres
    assert np.allclose(xyz(tip.size), [0.016] * 3) and np.allclose(rgba(tip.color), [0.95, 0.55, 0.1, 1.0])


@pytest.mark.parametrize("declaration", ['<?xml version="1.0" encoding="utf-8"?>', '\ufeff<?xml version="1.0" encoding="UTF-8" ?>'])
def test_a_urdf_that_declares_its_encoding_gives_the_same_scene(
    tmp_path: Path, finger: RunRecord, declaration: str
) -> None:
    # lxml refuses a str with an encoding declaration; most third-party URDFs begin with one
    body = finger.urdf_text.split("?>", 1)[1] if finger.urdf_text.startswith("<?xml") else finger.urdf_text
    declared = dataclasses.replace(finger, urdf_text=f"{declaration}\n{body}")
    [(_, _, robot)] = scene(written(tmp_path, declared, "declared.mcap"))["/scene/robot"]
    assert [e.id for e in robot.entities] == ["proximal", "distal", "fingertip"]
    assert str(robot) == str(scene(written(tmp_path, finger))["/scene/robot"][0][2])  # each file decodes to its own classes


def test_boxes_keep_their_size_and_colour(tmp_path: Path, brick: RunRecord) -> None:
    [(_, _, update)] = scene(written(tmp_path, brick))["/scene/robot"]
    [entity] = update.entities
    [box] = entity.cubes
    assert entity.frame_id == "brick" and np.allclose(xyz(box.size), [0.2, 0.1, 0.1])
    assert np.allclose(rgba(box.color), [0.72, 0.25, 0.18, 1.0])


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_meshes_are_embedded_as_glb_with_origin_scale_and_colour(tmp_path: Path, tool: tuple[RunRecord, Path]) -> None:
    record, folder = tool
    [(_, _, update)] = scene(written(tmp_path, record, mesh_dir=folder))["/scene/robot"]
    [entity] = update.entities  # the missing mesh of 'arm' is left out
    [model] = entity.models
    assert entity.id == "base" and model.media_type == "model/gltf-binary" and model.override_color
    assert np.allclose(rgba(model.color), [0.2, 0.3, 0.4, 1.0]) and np.allclose(xyz(model.scale), [2, 2, 2])
    assert np.allclose(xyz(model.pose.position), [0, 0, 0.1])
    assert np.allclose(rotation(model.pose.orientation), pin.rpy.rpyToMatrix(0.5, 0, 0))
    import trimesh

    glb = trimesh.load(io.BytesIO(model.data), file_type="glb", force="mesh")
    glb.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, [1, 0, 0]))  # the viewer's Y-up → Z-up
    assert np.allclose(glb.extents, [0.01, 0.02, 0.08])


def test_without_a_mesh_dir_relative_meshes_are_left_out(tmp_path: Path, tool: tuple[RunRecord, Path]) -> None:
    record, _ = tool
    [(_, _, update)] = scene(written(tmp_path, record))["/scene/robot"]
    assert list(update.entities) == []


# --- environment ------------------------------------------------------------------------------


def test_the_ellipse_is_a_cylinder_along_y_locked_to_its_link(tmp_path: Path, finger: RunRecord) -> None:
    [(_, _, update)] = scene(written(tmp_path, finger))["/scene/environment"]
    [entity] = update.entities
    assert (entity.id, entity.frame_id, entity.frame_locked) == ("ellipse", "ellipse", True)
    [body] = entity.cylinders
    assert np.allclose(xyz(body.size), [0.2, 0.12, ELLIPSE_DEPTH])
    R = rotation(body.pose.orientation)
    assert np.allclose(R @ [0, 0, 1], [0, -1, 0]) and np.allclose(R @ [0, 1, 0], [0, 0, 1])  # axis y, b along z
    [spoke] = entity.cubes
    assert np.allclose(xyz(spoke.pose.position), [0.05, 0, 0])


def test_the_ground_is_a_thin_box_under_the_plane_covering_the_contacts(tmp_path: Path, brick: RunRecord) -> None:
    [(_, _, update)] = scene(written(tmp_path, brick))["/scene/environment"]
    [entity] = update.entities
    [box] = entity.cubes
    assert (entity.id, entity.frame_id) == ("ground", "world")
    center, size = xyz(box.pose.position), xyz(box.size)
    assert np.allclose(rotation(box.pose.orientation), np.eye(3))
    assert math.isclose(center[2] + size[2] / 2, 0.0, abs_tol=1e-12) and size[2] == PLANE_THICKNESS
    points = brick.result.contact_point
    for axis in (0, 1):
        lo, hi = points[:, axis].min(), points[:, axis].max()
        assert np.isclose(center[axis] - size[axis] / 2, lo - PLANE_MARGIN)
        assert np.isclose(center[axis] + size[axis] / 2, hi + PLANE_MARGIN)


def test_terrain_blocks_are_boxes_cut_to_the_contacts(tmp_path: Path, brick: RunRecord) -> None:
    terrain = brick.problem_text.replace(
        "{name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}",
        "{name: ground, kind: terrain, blocks: [{x: [-10, 0.1], top: 0.0}, {x: [0.2, 10], top: 0.1, bottom: -0.5},"
        " {x: [20, 30], top: 0.0}]}",
    )
    assert terrain != brick.problem_text
    [(_, _, update)] = scene(written(tmp_path, dataclasses.replace(brick, problem_text=terrain)))["/scene/environment"]
    [entity] = update.entities
    points = brick.result.contact_point
    lo, hi = points[:, 0].min() - PLANE_MARGIN, points[:, 0].max() + PLANE_MARGIN
    boxes = [(xyz(c.pose.position), xyz(c.size)) for c in entity.cubes]
    assert len(boxes) == 2  # the block at x = 20..30 lies beyond every contact
    (c0, s0), (c1, s1) = boxes
    assert np.allclose([c0[0] - s0[0] / 2, c0[0] + s0[0] / 2, c0[2] + s0[2] / 2, s0[2]], [lo, 0.1, 0.0, 1.0])
    assert np.allclose([c1[0] - s1[0] / 2, c1[0] + s1[0] / 2, c1[2] + s1[2] / 2, s1[2]], [0.2, hi, 0.1, 0.6])
    assert np.isclose(s0[1], points[:, 1].max() - points[:, 1].min() + 2 * PLANE_MARGIN)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("name: tool\n", "robot: missing key"),
        ("name: [tool\n", "invalid YAML"),
        (TOOL_PROBLEM.replace("kind: plane", "kind: plain"), "did you mean 'plane'"),
    ],
)
def test_a_stored_problem_that_does_not_load_is_refused_not_drawn_empty(
    tmp_path: Path, tool: tuple[RunRecord, Path], text: str, message: str
) -> None:
    """Without the plan's model the scene is drawn from the stored text through the loader: a text
    it cannot load is an error naming the file, and nothing is written."""
    record, folder = tool
    with pytest.raises(SpecError, match=message) as refused:
        written(tmp_path, dataclasses.replace(record, problem_text=text), mesh_dir=folder)
    assert str(refused.value).startswith("tool.yaml")
    assert not (tmp_path / "run.mcap").exists()


# --- contacts ---------------------------------------------------------------------------------


def test_contacts_are_spheres_coloured_by_mode_with_force_arrows(tmp_path: Path, brick: RunRecord) -> None:
    r = brick.result
    scale = force_scale(r.force_world)
    messages = scene(written(tmp_path, brick))["/scene/contacts"]
    for k, (t, _, update) in enumerate(messages):
        assert [e.id for e in update.entities] == r.contact_names
        for i, entity in enumerate(update.entities):
            mode = brick.timeline.contacts[entity.id][max(k - 1, 0)]
            assert entity.frame_id == "world" and ns(entity.timestamp) == t and not entity.frame_locked
            assert {m.key: m.value for m in entity.metadata} == {"mode": mode, "m_per_N": repr(scale)}
            [sphere] = entity.spheres
            assert np.allclose(xyz(sphere.pose.position), r.contact_point[i, :, k])
            assert np.allclose(xyz(sphere.size), [CONTACT_DIAMETER] * 3)
            assert np.allclose(rgba(sphere.color), MODES[mode].scene)
            if k <= 1:  # no force at knot 0, and none in the first interval of this record
                assert list(entity.arrows) == []
                continue
            [arrow] = entity.arrows
            force = r.force_world[i, :, k - 1]
            assert np.allclose(xyz(arrow.pose.position), r.contact_point[i, :, k])
            assert np.allclose(rotation(arrow.pose.orientation) @ [1, 0, 0], force / np.linalg.norm(force))
            assert math.isclose(arrow.shaft_length + arrow.head_length, np.linalg.norm(force) * scale)


@pytest.mark.parametrize(
    ("forces", "scale"),
    [([], 0.01), ([0.0], 0.01), ([1.0], 0.1), ([3.0], 0.02), ([0.4], 0.2), ([70.0, 80.0, 900.0, 0.001], 0.001),
     ([math.nan, 3.0], 0.02), ([math.inf], 0.01)],  # a failed solve's iterate: its file is still written
)
def test_force_scale_draws_the_median_force_at_most_a_decimetre_long(forces: list[float], scale: float) -> None:
    force_world = np.zeros((1, 3, len(forces)))
    force_world[0, 2] = forces
    assert force_scale(force_world) == pytest.approx(scale)


# --- determinism ------------------------------------------------------------------------------


def raw_scene(path: Path) -> list[tuple[str, int, bytes]]:
    with path.open("rb") as f:
        return [(c.topic, m.log_time, m.data) for _, c, m in make_reader(f).iter_messages(topics=list(SCENE_TOPICS))]


def test_same_record_same_scene_messages(tmp_path: Path, finger: RunRecord) -> None:
    a, b = written(tmp_path, finger, "a.mcap"), written(tmp_path, finger, "b.mcap")
    assert raw_scene(a) == raw_scene(b)
    again = written(tmp_path, read_record(a), "again.mcap")  # the scene is derived from the record alone
    assert raw_scene(again) == raw_scene(a)


def test_a_different_trajectory_moves_the_links(tmp_path: Path, finger: RunRecord) -> None:
    other = dataclasses.replace(finger, result=dataclasses.replace(finger.result, q=finger.result.q + 0.1))
    a, b = raw_scene(written(tmp_path, finger, "a.mcap")), raw_scene(written(tmp_path, other, "b.mcap"))
    assert [m for m in a if m[0] == "/tf"] != [m for m in b if m[0] == "/tf"]
    assert [m for m in a if m[0] != "/tf"] == [m for m in b if m[0] != "/tf"]


# --- layout -----------------------------------------------------------------------------------


def test_layout_of_a_result_names_its_joints_contacts_and_topics(tmp_path: Path, brick: RunRecord) -> None:
    path = written(tmp_path, brick)
    data = layout(read_record(path))
    panels = data["configById"]
    assert set(panels) == {THREE_D, PLOT, STATES, RAW}
    assert [p["value"] for p in panels[PLOT]["paths"]] == ["/state.q.x", "/state.q.z", "/state.q.theta"]
    assert [p["value"] for p in panels[STATES]["paths"]] == ["/modes/contacts/bottom_left.mode",
                                                             "/modes/contacts/top_right.mode"]
    three_d = panels[THREE_D]
    assert {t for t, c in three_d["topics"].items() if c["visible"]} == {"/scene/robot", "/scene/environment",
                                                                         "/scene/contacts"}
    with path.open("rb") as f:
        topics = {c.topic for c in make_reader(f).get_summary().channels.values()}
    assert set(three_d["topics"]) <= topics and {"/state", "/modes/contacts/bottom_left"} <= topics
    assert three_d["followTf"] == "world" and set(three_d["transforms"]) == {
        "frame:world", "frame:base_x", "frame:base_z", "frame:brick"}

    def leaves(node: Any) -> list[str]:
        return [node] if isinstance(node, str) else leaves(node["first"]) + leaves(node["second"])

    assert sorted(leaves(data["layout"])) == sorted(panels)


def test_generic_layout_has_the_same_panels_and_no_result_names() -> None:
    data = layout()
    assert set(data["configById"]) == {THREE_D, PLOT, STATES, RAW}
    assert data["configById"][PLOT]["paths"] == [] and data["configById"][STATES]["paths"] == []
    assert data["configById"][THREE_D]["transforms"] == {}


def test_cto_layout_prints_the_layout_json(tmp_path: Path, brick: RunRecord) -> None:
    path = written(tmp_path, brick)
    runner = CliRunner()
    for args, expected in [([str(path)], layout(read_record(path))), ([], layout())]:
        run = runner.invoke(app, ["layout", *args])
        assert run.exit_code == 0 and json.loads(run.output) == expected
    bad = runner.invoke(app, ["layout", str(tmp_path / "missing.mcap")])
    assert bad.exit_code == 2 and "no such file" in bad.output


def test_a_result_file_written_before_keeps_its_scene_when_written_again(tmp_path: Path) -> None:
    """A shipped result file (written by an earlier cto) read back and written without the plan's
    model: the scene comes from its stored problem through the loader, every surface and passive
    element drawn."""
    record = read_record(ROOT / "problems/guesses/runner_point.mcap")
    model = recorded_model(record)
    assert model.passive and model.surfaces
    path = written(tmp_path, record, mesh_dir=ROOT / "robots")
    [(_, _, environment)] = scene(path)["/scene/environment"]
    assert [e.id for e in environment.entities] == [s.params.name for s in model.surfaces]
    protobuf = pytest.importorskip("mcap_protobuf.decoder", reason="needs mcap-protobuf-support (the test extra)")
    with path.open("rb") as f:
        passive = [m for *_, m in make_reader(f, decoder_factories=[protobuf.DecoderFactory()]).iter_decoded_messages(
            topics=["/scene/passive"])]
    assert len(passive) == record.result.N + 1
    assert [e.id for e in passive[0].entities] == [e.name for e in model.passive]
