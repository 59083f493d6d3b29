"""The 3D scene of a result file: link poses, robot geometry, surfaces, contacts and the URDF.

Everything is derived from the record and the physics it was solved with (a
:class:`cto.model.Model`: the plan's own, or :func:`cto.io.recorded.recorded_model` of a record
read back, which fails loudly on a problem text it cannot load): link poses from the model's
robot and ``result.q`` (pinocchio forward kinematics), the surfaces and passive elements from the
model, so a record read back and written again gives the same scene. The fixed frame is ``world``; knot k is logged at
``log_time = round(t[k] * 1e9)`` ns and every message timestamp equals its log time.

| topic | schema (encoding) | content | published |
| --- | --- | --- | --- |
| `/tf` | `foxglove.FrameTransforms` (protobuf) | world → every link (parent `world`, child the link; a link named `world` is the fixed frame itself) | every knot |
| `/scene/robot` | `foxglove.SceneUpdate` (protobuf) | one entity per link with visuals, id and frame the link, `frame_locked`: URDF boxes, cylinders, spheres; meshes embedded as GLB | once, t = 0 |
| `/scene/environment` | `foxglove.SceneUpdate` (protobuf) | one entity per surface, id its name, in the frame of its link (or `world`): plane → thin box whose top face is the plane, covering every contact point plus 0.5 m; terrain → a box per block (steps, gaps), cut in x to the contact points plus 0.5 m; ellipse → elliptic cylinder along y with a spoke along its x axis (to see it turn); boxes → a box per solid box | once, t = 0 |
| `/scene/contacts` | `foxglove.SceneUpdate` (protobuf) | one entity per contact, id its name, in `world`: a sphere at the contact point coloured by mode (`cto.modes.MODES`: open grey, stick green, slide+ and slide orange, slide- purple); a red arrow along the force on the link (interval ending at knot k; none at k = 0), length = force × `m_per_N`; while sliding, a thin arrow in the mode's colour along the slip velocity (the link's tangential velocity relative to the surface), `SLIP_ARROW` m long; metadata `mode` and `m_per_N` | every knot |
| `/scene/passive` | `foxglove.SceneUpdate` (protobuf) | one entity per passive element (spring, tendon, damper), id its name, in `world`: a line between its anchors, grey while a tendon is slack (:mod:`cto.io.passive_scene`); none without elements | every knot |
| `/robot_description` | `std_msgs/String` (json) | `{"data": <URDF text>}` | once, t = 0 |

``m_per_N`` is the largest of 1, 2 or 5 × 10ⁿ m/N that draws the file's median force at most
0.1 m long (the median of the forces above 5 % of the largest; 0.01 when there is no force),
the same for every message of a file, so arrows are comparable within a file.
Keep Foxglove's URDF layer (fed by ``/robot_description``) hidden, as cto's layout does: it adds
the URDF's joint transforms at zero angles, which re-parent the links and freeze the robot.
Relative mesh paths of the URDF are resolved against ``mesh_dir`` (the URDF's directory; default
the current directory); a mesh that cannot be found or read is left out of the scene. The URDF's
visuals are read with the standard library (:mod:`cto.io.urdf_visuals`); yourdfpy and trimesh
are imported only to load a mesh.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
from foxglove import Channel, Context
from foxglove.channels import FrameTransformsChannel, SceneUpdateChannel
from foxglove.messages import (
    ArrowPrimitive,
    Color,
    CubePrimitive,
    CylinderPrimitive,
    FrameTransform,
    FrameTransforms,
    KeyValuePair,
    ModelPrimitive,
    Pose,
    Quaternion,
    SceneEntity,
    SceneUpdate,
    SpherePrimitive,
    Timestamp,
    Vector3,
)

from cto.contacts import SurfaceParams
from cto.contacts.boxes import BoxesParams
from cto.contacts.ellipse import EllipseParams
from cto.contacts.plane import PlaneParams
from cto.contacts.terrain import TerrainParams
from cto.io.passive_scene import passive_messages
from cto.io.record import RunRecord
from cto.io.urdf_visuals import Geometry, UrdfVisuals, load_mesh, parse_urdf
from cto.model import Model
from cto.modes import MODES
from cto.result import Result
from cto.robot import Robot

WORLD = "world"
TF_TOPIC = "/tf"
ROBOT_TOPIC = "/scene/robot"
ENVIRONMENT_TOPIC = "/scene/environment"
CONTACTS_TOPIC = "/scene/contacts"
ROBOT_DESCRIPTION_TOPIC = "/robot_description"

TYPICAL_ARROW = 0.1  # m, the median force's arrow is at most this long
CONTACT_DIAMETER = 0.02  # m
PLANE_MARGIN = 0.5  # m beyond the contact points
PLANE_THICKNESS = 0.01  # m
ELLIPSE_DEPTH = 0.04  # m, along y
_DEFAULT_COLOR = (0.7, 0.7, 0.7, 1.0)
_SURFACE_COLOR = (0.45, 0.5, 0.55, 1.0)
_ELLIPSE_COLOR = (0.3, 0.55, 0.85, 1.0)
_SPOKE_COLOR = (0.1, 0.2, 0.4, 1.0)
_FORCE_COLOR = (0.9, 0.15, 0.15, 1.0)
SLIP_ARROW = 0.06  # m, the sliding direction's arrow

Logged = tuple[int, Any, Any]  # (log_time ns, channel, message)
Poses = dict[str, list[pin.SE3]]  # link → world pose at every knot


def scene_messages(ctx: Context, record: RunRecord, model: Model, mesh_dir: Path | None = None) -> list[Logged]:
    """Every message of the scene topics, unsorted; ``model``: the physics ``record`` was solved with."""
    poses = link_poses(model.robot, record.result)
    times = [round(float(t) * 1e9) for t in record.result.t]
    urdf = parse_urdf(record.urdf_text)
    description = Channel(
        ROBOT_DESCRIPTION_TOPIC,
        schema={"title": "std_msgs/String", "type": "object", "properties": {"data": {"type": "string"}},
                "required": ["data"]},
        context=ctx,
    )
    return [
        *_tf_messages(ctx, poses, times),
        (0, SceneUpdateChannel(ROBOT_TOPIC, context=ctx), SceneUpdate(entities=list(_robot_entities(urdf, mesh_dir)))),
        (0, SceneUpdateChannel(ENVIRONMENT_TOPIC, context=ctx),
         SceneUpdate(entities=[e for s in model.surfaces if (e := _surface_entity(s.params, record, poses))])),
        *_contact_messages(ctx, record, times),
        *passive_messages(ctx, record, model.passive, poses, times),
        (0, description, {"data": record.urdf_text}),
    ]


def link_poses(robot: Robot, result: Result, q: np.ndarray | None = None) -> Poses:
    """World pose of every link of ``robot`` at every knot of ``result`` (q matched by joint name).
    ``q``: other configurations (rows as ``result.q``, any number of columns) to pose instead."""
    q = result.q if q is None else q
    rows = [result.joint(name) for name in robot.coordinate_names]
    data = robot.model.createData()
    frames = {link.name: robot.link_frame_id(link.name) for link in robot.links if link.name != WORLD}
    poses: Poses = {name: [] for name in frames}
    for k in range(q.shape[1]):
        pin.framesForwardKinematics(robot.model, data, robot.to_pinocchio_q(robot.normalize(q[rows, k])))
        for name, frame in frames.items():
            poses[name].append(data.oMf[frame].copy())
    return poses


def force_scale(force_world: np.ndarray) -> float:
    """m/N: the largest 1, 2 or 5 × 10ⁿ that draws the median force ≤ TYPICAL_ARROW long, the
    median over the forces above 5 % of the largest (0.01 when there is no force). Non-finite
    forces (a failed solve's iterate) are left out: the file of a failed solve is still written."""
    norms = np.linalg.norm(force_world, axis=1)
    norms = norms[np.isfinite(norms)]
    largest = float(np.max(norms, initial=0.0))
    if largest <= 1e-9:
        return 0.01
    forces = norms[norms > 0.05 * largest]
    limit = TYPICAL_ARROW / float(np.median(forces))
    exponent = math.floor(math.log10(limit))
    return max(m * 10.0**exponent for m in (1, 2, 5) if m * 10.0**exponent <= limit * (1 + 1e-12))


def _timestamp(ns: int) -> Timestamp:
    return Timestamp(sec=ns // 10**9, nsec=ns % 10**9)


def _color(rgba: tuple[float, ...] | np.ndarray) -> Color:
    r, g, b, a = (float(c) for c in rgba)
    return Color(r=r, g=g, b=b, a=a)


def _vector(v: np.ndarray) -> Vector3:
    return Vector3(x=float(v[0]), y=float(v[1]), z=float(v[2]))


def _quaternion(rotation: np.ndarray) -> Quaternion:
    x, y, z, w = (float(c) for c in pin.Quaternion(rotation).coeffs())
    return Quaternion(x=x, y=y, z=z, w=w)


def _pose(rotation: np.ndarray, translation: np.ndarray) -> Pose:
    return Pose(position=_vector(translation), orientation=_quaternion(rotation))


def _tf_messages(ctx: Context, poses: Poses, times: list[int]) -> list[Logged]:
    """``/tf``: world → every link at every knot."""
    channel = FrameTransformsChannel(TF_TOPIC, context=ctx)
    return [
        (ns, channel, FrameTransforms(transforms=[
            FrameTransform(timestamp=_timestamp(ns), parent_frame_id=WORLD, child_frame_id=name,
                           translation=_vector(p[k].translation), rotation=_quaternion(p[k].rotation))
            for name, p in poses.items()
        ]))
        for k, ns in enumerate(times)
    ]


def _robot_entities(urdf: UrdfVisuals, mesh_dir: Path | None, *, prefix: str = "",
                    color: tuple[float, float, float, float] | None = None) -> Iterator[SceneEntity]:
    """One frame-locked entity per link with visual geometry; ``prefix`` goes before every frame
    and id, ``color`` (RGBA) replaces every visual's colour. ``urdf`` may also be yourdfpy's
    ``URDF.robot``, which has the same shape (the tests compare both)."""
    materials = {m.name: m.color.rgba for m in urdf.materials if m.color is not None}
    for link in urdf.links:
        shapes: dict[str, list[Any]] = {"cubes": [], "cylinders": [], "spheres": [], "models": []}
        for visual in link.visuals:
            material = visual.material
            rgba = _DEFAULT_COLOR
            if material is not None:
                rgba = material.color.rgba if material.color is not None else materials.get(material.name, rgba)
            rgba = rgba if color is None else color
            origin = np.eye(4) if visual.origin is None else visual.origin
            shape = _shape(visual.geometry, _pose(origin[:3, :3], origin[:3, 3]), _color(rgba), mesh_dir)
            if shape is not None:
                shapes[shape[0]].append(shape[1])
        if any(shapes.values()):
            yield SceneEntity(timestamp=_timestamp(0), frame_id=_prefixed(prefix, link.name), id=prefix + link.name,
                              frame_locked=True, **shapes)


def _shape(geometry: Geometry, pose: Pose, color: Color, mesh_dir: Path | None) -> tuple[str, Any] | None:
    """A URDF geometry as (SceneEntity field, primitive); a cylinder's axis is its local z, as in both."""
    if geometry.box is not None:
        return "cubes", CubePrimitive(pose=pose, size=_vector(geometry.box.size), color=color)
    if geometry.cylinder is not None:
        d, length = 2 * float(geometry.cylinder.radius), float(geometry.cylinder.length)
        return "cylinders", CylinderPrimitive(pose=pose, size=Vector3(x=d, y=d, z=length), bottom_scale=1.0,
                                              top_scale=1.0, color=color)
    if geometry.sphere is not None:
        d = 2 * float(geometry.sphere.radius)
        return "spheres", SpherePrimitive(pose=pose, size=Vector3(x=d, y=d, z=d), color=color)
    if geometry.mesh is not None:
        mesh = load_mesh(geometry.mesh.filename, mesh_dir)
        if mesh is None:
            return None
        scale = np.broadcast_to(np.asarray(1.0 if geometry.mesh.scale is None else geometry.mesh.scale, float), (3,))
        return "models", ModelPrimitive(pose=pose, scale=_vector(scale), color=color, override_color=True,
                                        media_type="model/gltf-binary", data=_glb_bytes(mesh))
    return None


def _glb_bytes(mesh: Any) -> bytes:
    """GLB of a ``trimesh.Trimesh``, rotated so that the viewer's glTF Y-up → Z-up turn brings it
    back to the URDF's axes."""
    import trimesh

    mesh = mesh.copy()
    mesh.apply_transform(trimesh.transformations.rotation_matrix(-math.pi / 2, [1.0, 0.0, 0.0]))
    return bytes(mesh.export(file_type="glb"))


def _prefixed(prefix: str, frame: str) -> str:
    """A link's frame under ``prefix``; the fixed frame ``world`` is shared."""
    return frame if frame == WORLD else prefix + frame


def _surface_frame(params: SurfaceParams, poses: Poses, k: int) -> pin.SE3:
    return pin.SE3.Identity() if params.link is None or params.link == WORLD else poses[params.link][k]


def _surface_entity(params: SurfaceParams, record: RunRecord, poses: Poses, *, prefix: str = "") -> SceneEntity | None:
    """A surface drawn in the frame it is defined in (None for a kind without a drawing); ``prefix``
    goes before the id and a link frame."""
    draw = _SURFACES.get(type(params))
    if draw is None:
        return None
    frame = _prefixed(prefix, WORLD if params.link is None else params.link)
    return SceneEntity(timestamp=_timestamp(0), frame_id=frame, id=prefix + params.name, frame_locked=True,
                       **draw(params, record, poses))


def _local_points(params: SurfaceParams, record: RunRecord, poses: Poses) -> np.ndarray:
    """Every contact point at every knot in the surface's frame, (M, 3)."""
    points = record.result.contact_point
    return np.array([
        _surface_frame(params, poses, k).actInv(points[i, :, k])
        for i in range(points.shape[0]) for k in range(points.shape[2])
    ]).reshape(-1, 3)


def _plane(params: PlaneParams, record: RunRecord, poses: Poses) -> dict[str, list[Any]]:
    """A thin box under the plane, spanning every contact point (in the plane's frame) + margin."""
    n = np.asarray(params.normal, float) / np.linalg.norm(params.normal)
    t1 = np.array([1.0, 0.0, 0.0]) - n[0] * n
    if np.linalg.norm(t1) < 1e-6:
        t1 = np.array([0.0, 1.0, 0.0]) - n[1] * n
    t1 /= np.linalg.norm(t1)
    rotation = np.column_stack([t1, np.cross(n, t1), n])
    local = _local_points(params, record, poses) - np.asarray(params.point)
    uv = local @ rotation[:, :2] if len(local) else np.zeros((1, 2))
    lo, hi = uv.min(axis=0), uv.max(axis=0)
    mid, span = (lo + hi) / 2, hi - lo + 2 * PLANE_MARGIN
    center = np.asarray(params.point) + rotation[:, :2] @ mid - n * PLANE_THICKNESS / 2
    size = Vector3(x=float(span[0]), y=float(span[1]), z=PLANE_THICKNESS)
    return {"cubes": [CubePrimitive(pose=_pose(rotation, center), size=size, color=_color(_SURFACE_COLOR))]}


def _terrain(params: TerrainParams, record: RunRecord, poses: Poses) -> dict[str, list[Any]]:
    """One box per block, cut in x to the contact points + margin (blocks outside are left out)
    and as deep in y as the contact points + margin."""
    local = _local_points(params, record, poses)
    xy = local[:, :2] if len(local) else np.zeros((1, 2))
    lo, hi = xy.min(axis=0) - PLANE_MARGIN, xy.max(axis=0) + PLANE_MARGIN
    cubes = []
    for block in params.blocks:
        x0, x1 = max(block.x[0], lo[0]), min(block.x[1], hi[0])
        if x1 <= x0:
            continue
        center = np.array([(x0 + x1) / 2, (lo[1] + hi[1]) / 2, (block.top + block.bottom) / 2])
        size = Vector3(x=x1 - x0, y=float(hi[1] - lo[1]), z=block.top - block.bottom)
        cubes.append(CubePrimitive(pose=_pose(np.eye(3), center), size=size, color=_color(_SURFACE_COLOR)))
    return {"cubes": cubes}


def _boxes(params: BoxesParams, record: RunRecord, poses: Poses) -> dict[str, list[Any]]:
    """One cube primitive per solid box, in the surface's frame."""
    return {"cubes": [
        CubePrimitive(pose=_pose(np.eye(3), b.center), size=Vector3(x=float(b.half[0] * 2), y=float(b.half[1] * 2),
                      z=float(b.half[2] * 2)), color=_color(_SURFACE_COLOR))
        for b in params.boxes
    ]}


def _ellipse(params: EllipseParams, record: RunRecord, poses: Poses) -> dict[str, list[Any]]:
    """An elliptic cylinder along y (a along x, b along z) and a spoke from its centre along +x."""
    a, b = params.semi_axes
    center = np.asarray(params.center, float)
    along_y = pin.rpy.rpyToMatrix(math.pi / 2, 0.0, 0.0)  # local z (the cylinder axis) → −y, local y → z
    body = CylinderPrimitive(pose=_pose(along_y, center), size=Vector3(x=2 * a, y=2 * b, z=ELLIPSE_DEPTH),
                             bottom_scale=1.0, top_scale=1.0, color=_color(_ELLIPSE_COLOR))
    spoke = CubePrimitive(pose=_pose(np.eye(3), center + [a / 2, 0.0, 0.0]),
                          size=Vector3(x=a, y=ELLIPSE_DEPTH * 1.1, z=0.1 * b), color=_color(_SPOKE_COLOR))
    return {"cylinders": [body], "cubes": [spoke]}


_SURFACES: dict[type, Callable[[Any, RunRecord, Poses], dict[str, list[Any]]]] = {
    PlaneParams: _plane,
    TerrainParams: _terrain,
    EllipseParams: _ellipse,
    BoxesParams: _boxes,
}


def _contact_messages(ctx: Context, record: RunRecord, times: list[int]) -> list[Logged]:
    """``/scene/contacts``: per knot, every contact's point coloured by mode and its force arrow."""
    r = record.result
    channel = SceneUpdateChannel(CONTACTS_TOPIC, context=ctx)
    scale = force_scale(r.force_world)
    diameter = Vector3(x=CONTACT_DIAMETER, y=CONTACT_DIAMETER, z=CONTACT_DIAMETER)
    out: list[Logged] = []
    for k, ns in enumerate(times):
        entities = []
        for i, name in enumerate(r.contact_names):
            steps = record.timeline.contacts[name]
            mode = steps[max(k - 1, 0)]  # knot k shows step k's mode, knot 0 step 1's
            colour = MODES[mode].scene
            assert colour is not None, f"{mode!r} is not a contact mode"
            point = r.contact_point[i, :, k]
            sphere = SpherePrimitive(pose=_pose(np.eye(3), point), size=diameter, color=_color(colour))
            force = r.force_world[i, :, k - 1] if k > 0 else np.zeros(3)
            arrows = _arrow(point, force, scale)
            if mode.startswith("slide") and r.slip_velocity.size:
                slip = r.slip_velocity[i, :, max(k, 1)]  # the step whose mode is shown
                arrows += _arrow(point, slip, SLIP_ARROW / np.linalg.norm(slip), colour, thin=True)
            entities.append(SceneEntity(
                timestamp=_timestamp(ns), frame_id=WORLD, id=name, spheres=[sphere],
                arrows=arrows,
                metadata=[KeyValuePair(key="mode", value=mode), KeyValuePair(key="m_per_N", value=repr(scale))],
            ))
        out.append((ns, channel, SceneUpdate(entities=entities)))
    return out


def _arrow(
    tail: np.ndarray, force: np.ndarray, scale: float, color: tuple[float, ...] = _FORCE_COLOR, thin: bool = False
) -> list[ArrowPrimitive]:
    """An arrow from ``tail`` along ``force``, ``|force| * scale`` long (none for a zero force);
    ``thin``: half the diameter."""
    length = float(np.linalg.norm(force)) * scale
    if length < 1e-6:
        return []
    rotation = pin.Quaternion.FromTwoVectors(np.array([1.0, 0.0, 0.0]), force / np.linalg.norm(force)).matrix()
    head = min(0.25 * length, 0.03)
    width = (0.5 if thin else 1.0) * CONTACT_DIAMETER
    return [ArrowPrimitive(pose=_pose(rotation, tail), shaft_length=length - head, head_length=head,
                           shaft_diameter=0.3 * width, head_diameter=0.6 * width, color=_color(color))]
