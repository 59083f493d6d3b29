"""Whole bodies against the environment: no link of a plan may pass through a surface.

The planner's contacts are points (or spheres) on named links; nothing in the NLP keeps the rest
of a link, or a link without a contact, out of the floor. This check does, numerically
(numpy and pinocchio, no CasADi), on every link's geometry against every surface of the
environment, at every knot and between knots on the straight chord of every sample point from
its place at knot k to its place at knot k + 1 (its midpoint). The plan defines the knots only;
the chord is the path that assumes least about the motion between them. It cannot dip into a
floor that both ends clear (a half-space is convex), but it does pass through a ball or a block
that the motion swings past or around. The midpoint *configuration* q_k ⊕ ½ (q_{k+1} ⊖ q_k)
was tried first and rejected: at h = 8 ms the runners' tarsi, rotating fast near the floor, sank
6-7 mm below it there while clearing it at both knots and on the chord (the sagitta of a
rotation, not a motion the plan makes).

Geometry is the URDF's: a link's ``<collision>`` elements, or its ``<visual>`` ones when it has
none, each represented by sample points in the link frame with a radius (:func:`samples_of`):

* sphere: its centre, radius r (exact);
* capsule: spheres of its radius along its axis, at most r apart (exact against a plane);
* box: the points of a lattice on its faces, corners, edges and faces included, at most
  ``SPACING`` apart (the corners make it exact against a plane);
* cylinder: rings of ``RIM_POINTS`` points on its side, at most ``SPACING`` apart along the
  axis (both rims included), and the cap centres and half-radius rings: against a plane a rim
  point is at most r (1 − cos(π/RIM_POINTS)) (0.9 % of r) above the true lowest point;
* mesh: its vertices (scaled), at most ``MESH_POINTS`` of them: the convex hull's vertices
  (exact against a plane), thinned when there are more to the extremes along the axes and the
  diagonals of the link frame and then farthest-point samples. Meshes are
  loaded lazily (trimesh), once per file.

A sample at p_W of radius r penetrates surface S by r − φ_S(p_W) (φ the surface's own numeric
signed distance, :mod:`cto.contacts`). The plan fails the check when some sample penetrates
deeper than ``PENETRATION_DEPTH``.

Which pairs (link, surface) are checked: every pair whose relative pose can change (the link
and the surface's carrier, the world or a link, are not one rigid body: a fixed link against a
world surface, or a link against a surface it carries, is the problem's own scene), except

* a link against the surface of one of its own contacts: the contact model is the authority
  there (a foot's collision sphere may differ a little from the contact's point and radius).
  The contact's own point is judged by the residuals at the knots (φ ≥ 0); between knots its
  chord may cut a terrain corner by a few millimetres (runner_step_up: 5.65 mm between knots
  50 and 51), which this check does not judge (docs/concepts.md: which results replay cleanly);
* what the problem lets through: ``environment.bodies.ignore`` (a link, or a link and a surface).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from cto.io.urdf_visuals import Geometry, load_mesh, parse_urdf
from cto.model import Model, Surface
from cto.result import Result

# The planner's contacts are points or spheres and its links volumes whose URDF geometry is a
# drawing of the part, not the contact model: a link may touch a surface by a few millimetres of
# its modelled rubber, shell or rounding. 5 mm lets that through and refuses a body through the
# floor (the knee: 84 mm).
PENETRATION_DEPTH = 0.005  # m
SPACING = 0.02  # m, the largest distance between neighbouring samples of a box or a cylinder side
MAX_PER_EDGE = 9  # samples along one edge of a box or the axis of a cylinder, whatever its size
RIM_POINTS = 24  # samples around a cylinder
MESH_POINTS = 256  # samples of one mesh at most


@dataclass(frozen=True)
class Samples:
    """Points (n, 3) in a link's frame (m) and their radii (n,) (m)."""

    points: np.ndarray
    radii: np.ndarray

    @staticmethod
    def join(parts: list[Samples]) -> Samples:
        return Samples(np.vstack([s.points for s in parts]), np.concatenate([s.radii for s in parts]))


@dataclass(frozen=True)
class Penetration:
    """The worst sample of a plan: ``depth`` (m, > 0 inside the surface) of ``link`` in
    ``surface`` at ``knot`` (k, or k + 0.5 at the midpoint of the step from knot k to k + 1);
    depth 0 and no link when no sample is inside a surface. ``unchecked``: links whose mesh
    could not be read (they are left out)."""

    depth: float = 0.0
    link: str | None = None
    surface: str | None = None
    knot: float | None = None
    unchecked: tuple[str, ...] = field(default=())

    def line(self) -> str:
        """``link FR_calf through ground: 84 mm at knot 12`` (empty when nothing penetrates)."""
        if self.link is None or self.knot is None:
            return ""
        k = int(self.knot)
        at = f"at knot {k}" if self.knot == k else f"between knots {k} and {k + 1}"
        return f"link {self.link} through {self.surface}: {1000 * self.depth:.3g} mm {at}"

    def as_dict(self) -> dict[str, Any]:
        return {"link": self.link, "surface": self.surface, "knot": self.knot, "depth": self.depth,
                "unchecked": list(self.unchecked)}


def samples_of(
    geometry: Geometry, origin: np.ndarray | None, mesh_dir: Path | None, rods: bool = False
) -> Samples | None:
    """The samples of one URDF geometry in its link's frame (``origin`` the (4, 4) link →
    geometry transform); None for a mesh that cannot be read or a geometry of no known kind.
    ``rods``: a cylinder at least 2 r long is the spheres of its capsule (:func:`_chain`), fewer
    samples that cover it (the clearance rows', :mod:`cto.keep_out`)."""
    if geometry.sphere is not None:
        local = Samples(np.zeros((1, 3)), np.array([float(geometry.sphere.radius)]))
    elif geometry.capsule is not None:
        local = _chain(float(geometry.capsule.radius), float(geometry.capsule.length))
    elif rods and geometry.cylinder is not None and geometry.cylinder.length >= 2 * geometry.cylinder.radius:
        local = _chain(float(geometry.cylinder.radius), float(geometry.cylinder.length))
    elif geometry.box is not None:
        local = Samples(_box_surface(np.asarray(geometry.box.size, dtype=float)), np.zeros(0))
    elif geometry.cylinder is not None:
        local = Samples(_cylinder_surface(float(geometry.cylinder.radius), float(geometry.cylinder.length)), np.zeros(0))
    elif geometry.mesh is not None and geometry.mesh.filename:
        vertices = _mesh_vertices(geometry.mesh.filename, str(mesh_dir or Path(".")))
        if vertices is None:
            return None
        scale = 1.0 if geometry.mesh.scale is None else np.asarray(geometry.mesh.scale, dtype=float)
        local = Samples(vertices * scale, np.zeros(0))
    else:
        return None
    radii = local.radii if local.radii.size else np.zeros(len(local.points))
    if origin is None:
        return Samples(local.points, radii)
    return Samples(local.points @ origin[:3, :3].T + origin[:3, 3], radii)


def _chain(r: float, length: float) -> Samples:
    """Spheres of radius r along the z axis, centres from −length/2 to length/2 at most r apart:
    their union holds the capsule of that axis but for valleys r (1 − √¾) (13 % of r) deep."""
    n = max(2, int(np.ceil(length / max(r, 1e-9))) + 1) if length > 0 else 1
    z = np.linspace(-length / 2, length / 2, min(n, 4 * MAX_PER_EDGE))
    return Samples(np.column_stack([np.zeros_like(z), np.zeros_like(z), z]), np.full(len(z), r))


def _ticks(length: float) -> np.ndarray:
    n = int(np.clip(np.ceil(length / SPACING) + 1, 2, MAX_PER_EDGE))
    return np.linspace(-length / 2, length / 2, n)


def _box_surface(size: np.ndarray) -> np.ndarray:
    """Lattice points (n, 3) on the faces of a box of ``size`` (3,) centred at the origin."""
    axes = [_ticks(s) for s in size]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    on_face = np.zeros(len(grid), dtype=bool)
    for i in range(3):
        on_face |= np.isclose(np.abs(grid[:, i]), size[i] / 2)
    return grid[on_face]


def _cylinder_surface(radius: float, length: float) -> np.ndarray:
    """Rings on the side of a cylinder (axis z, centred) and points on its caps (n, 3)."""
    angle = np.linspace(0.0, 2 * np.pi, RIM_POINTS, endpoint=False)
    ring = np.column_stack([np.cos(angle), np.sin(angle)])
    side = [np.column_stack([radius * ring, np.full(RIM_POINTS, z)]) for z in _ticks(length)]
    caps = [np.array([[0.0, 0.0, z]]) for z in (-length / 2, length / 2)]
    caps += [np.column_stack([0.5 * radius * ring[::2], np.full(RIM_POINTS // 2, z)]) for z in (-length / 2, length / 2)]
    return np.vstack(side + caps)


@lru_cache(maxsize=128)
def _mesh_vertices(filename: str, mesh_dir: str) -> np.ndarray | None:
    """At most ``MESH_POINTS`` vertices (n, 3) of a mesh file, unscaled (see the module docstring)."""
    mesh = load_mesh(filename, Path(mesh_dir))
    if mesh is None or len(mesh.vertices) == 0:
        return None
    vertices = np.asarray(mesh.vertices, dtype=float)
    if len(vertices) > MESH_POINTS:
        try:
            vertices = np.asarray(mesh.convex_hull.vertices, dtype=float)
        except Exception:  # qhull refuses a flat or degenerate mesh: keep every vertex  # noqa: BLE001
            pass
    return _farthest_points(vertices, MESH_POINTS)


def _farthest_points(points: np.ndarray, count: int) -> np.ndarray:
    """``count`` of ``points`` (n, 3): the extreme points along the 26 directions of the axes, the
    face diagonals and the corner diagonals (exact against a plane so aligned), then each the
    farthest from those chosen before (deterministic)."""
    if len(points) <= count:
        return points
    directions = np.array([d for d in np.ndindex(3, 3, 3) if d != (1, 1, 1)], dtype=float) - 1.0
    chosen = list(dict.fromkeys(int(i) for i in np.argmax(points @ directions.T, axis=0)))[:count]
    distance = np.min(np.linalg.norm(points[:, None, :] - points[chosen][None, :, :], axis=2), axis=1)
    while len(chosen) < count:
        chosen.append(int(np.argmax(distance)))
        distance = np.minimum(distance, np.linalg.norm(points - points[chosen[-1]], axis=1))
    return points[chosen]


@lru_cache(maxsize=16)
def link_samples(urdf_text: str, mesh_dir: str, rods: bool = False) -> tuple[dict[str, Samples], tuple[str, ...]]:
    """The samples of every link with geometry (its collisions, else its visuals), by link name,
    and the links with a mesh that cannot be read (left out). Cached per URDF text: read-only.
    ``rods``: as :func:`samples_of`."""
    out: dict[str, Samples] = {}
    unread: list[str] = []
    for link in parse_urdf(urdf_text).links:
        elements = link.collisions or link.visuals
        parts = [samples_of(e.geometry, e.origin, Path(mesh_dir), rods) for e in elements]
        if any(p is None and e.geometry.mesh is not None for p, e in zip(parts, elements)):
            unread.append(link.name)
        found = [p for p in parts if p is not None and len(p.points)]
        if found:
            out[link.name] = Samples.join(found)
    return out, tuple(unread)


def checked_pairs(model: Model, links: set[str] | dict[str, Any]) -> list[tuple[str, Surface]]:
    """The (link, surface) pairs of the module docstring, among ``links`` (those with geometry)."""
    robot = model.robot
    own = {(c.spec.link, c.surface.name) for c in model.contacts}
    ignored = set(model.body_ignore)

    def body(link: str | None) -> int:
        return -1 if link is None else robot.links[robot.link_index[link]].joint

    pairs = []
    for link in robot.links:
        if link.name not in links:
            continue
        for s in model.surfaces:
            name = s.params.name
            if body(s.params.link) == link.joint or (link.name, name) in own:
                continue
            if (link.name, None) in ignored or (link.name, name) in ignored:
                continue
            pairs.append((link.name, s))
    return pairs


def knots(model: Model, result: Result) -> list[tuple[int, np.ndarray]]:
    """(k, q_k) of every knot whose configuration is finite (a failed iterate's may not be)."""
    q = model.robot.normalize(np.asarray(result.q, dtype=float))
    finite = np.all(np.isfinite(q), axis=0)
    return [(k, q[:, k]) for k in range(q.shape[1]) if finite[k]]


def penetration(model: Model, result: Result) -> Penetration:
    """The deepest sample of any checked link in any surface at the plan's knots and on the
    straight chords between them (module docstring)."""
    _, unread = link_samples(model.robot.urdf_text, str(model.robot.urdf.parent))
    worst = Penetration(unchecked=unread)
    for link, surface, where, depth in sample_depths(model, result):
        i = int(np.argmax(depth))
        if depth[i] > worst.depth:
            worst = Penetration(float(depth[i]), link, surface.params.name, where, unread)
    return worst


def deepest(model: Model, result: Result, rods: bool = False) -> dict[tuple[str, str], np.ndarray]:
    """Per checked pair (link, surface name) that comes near: each sample's greatest depth (m,
    > 0 inside) over the knots and chords where the pair's bounding spheres meet (the samples of
    :func:`link_samples` with ``rods``)."""
    out: dict[tuple[str, str], np.ndarray] = {}
    for link, surface, _, depth in sample_depths(model, result, rods):
        key = (link, surface.params.name)
        out[key] = depth if key not in out else np.maximum(out[key], depth)
    return out


def sample_depths(model: Model, result: Result, rods: bool = False) -> Iterator[tuple[str, Surface, float, np.ndarray]]:
    """(link, surface, where, depth (n,) m of each of the link's samples) at every knot (where =
    k) and chord midpoint (k + 0.5) at which the link's bounding sphere reaches the surface."""
    robot = model.robot
    samples, _ = link_samples(robot.urdf_text, str(robot.urdf.parent), rods)
    probes = [(link, samples[link], s) for link, s in checked_pairs(model, samples)]
    if not probes:
        return
    # a bounding sphere per probe: a surface's φ is a distance (1-Lipschitz), so samples whose
    # sphere's centre is farther from the surface than its radius cannot touch it; the chord
    # midpoints of the samples lie in the sphere of the same radius about the centres' midpoint
    spheres = []
    for _, s, _ in probes:
        centre = s.points.mean(axis=0)
        spheres.append((centre, float(np.max(np.linalg.norm(s.points - centre, axis=1) + s.radii))))
    carriers = {link for link, _, _ in probes} | {s.params.link for _, _, s in probes if s.params.link is not None}
    frames = {link: robot.link_frame_id(link) for link in carriers}
    data = robot.model.createData()
    poses: dict[int, dict[str, tuple[np.ndarray, np.ndarray]]] = {}
    for k, q in knots(model, result):
        pin.framesForwardKinematics(robot.model, data, robot.to_pinocchio_q(q))
        poses[k] = {link: (data.oMf[f].rotation.copy(), data.oMf[f].translation.copy()) for link, f in frames.items()}
    # (where, knots whose link poses place the samples): at knot k itself, and at the middle of
    # the straight chord of each sample from knot k to knot k + 1
    places = [(float(k), (k,)) for k in poses] + [(k + 0.5, (k, k + 1)) for k in poses if k + 1 in poses]
    for where, ks in places:
        for (link, s, surface), (centre, radius) in zip(probes, spheres):
            if surface.params.link is not None and len(ks) == 2:
                continue  # a moving surface's chord would need its own pose between knots
            pose = (np.eye(3), np.zeros(3)) if surface.params.link is None else poses[ks[0]][surface.params.link]
            mid = sum(poses[k][link][0] @ centre + poses[k][link][1] for k in ks) / len(ks)
            if surface.geometry.distance(surface.params, mid, pose)[0] > radius:
                continue
            p_W = sum(s.points @ poses[k][link][0].T + poses[k][link][1] for k in ks) / len(ks)
            if surface.geometry.distances is not None:
                phi = np.asarray(surface.geometry.distances(surface.params, p_W, pose), dtype=float)
            else:
                phi = np.array([surface.geometry.distance(surface.params, x, pose)[0] for x in p_W])
            yield link, surface, where, s.radii - phi
