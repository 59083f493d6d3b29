"""A link's URDF geometry as sample spheres and points in its frame (numpy; meshes by trimesh).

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

The body check (:mod:`cto.bodies`) measures these samples against every surface; a contact with
``geometry: link`` (:mod:`cto.model`) makes each of a link's samples (``contact``) a contact, and
the clearance rows (:mod:`cto.constraints.body_clearance`) keep them out of a surface.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from cto.io.urdf_visuals import Geometry, load_mesh, parse_urdf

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


def samples_of(
    geometry: Geometry, origin: np.ndarray | None, mesh_dir: Path | None, rods: bool = False, contact: bool = False
) -> Samples | None:
    """The samples of one URDF geometry in its link's frame (``origin`` the (4, 4) link →
    geometry transform); None for a mesh that cannot be read or a geometry of no known kind.
    ``rods``: a cylinder at least 2 r long is the spheres of its capsule (:func:`_chain`), fewer
    samples that cover it (the clearance rows', :mod:`cto.keep_out`, and the skeleton of a link
    against its own contacts' surface, :mod:`cto.bodies`). ``contact``: the samples of a link
    contact (``geometry: link``): a cylinder at least 2 r long is the spheres of the capsule
    inscribed in it (of length L − 2 r: nothing beyond its end caps, their rims left out) and a
    box its 8 corners (exact against a plane, not against a curved surface between them)."""
    if geometry.sphere is not None:
        local = Samples(np.zeros((1, 3)), np.array([float(geometry.sphere.radius)]))
    elif geometry.capsule is not None:
        local = _chain(float(geometry.capsule.radius), float(geometry.capsule.length))
    elif contact and geometry.cylinder is not None and geometry.cylinder.length >= 2 * geometry.cylinder.radius:
        r = float(geometry.cylinder.radius)  # the capsule inscribed: no sphere beyond the end caps
        local = _chain(r, float(geometry.cylinder.length) - 2 * r)
    elif rods and geometry.cylinder is not None and geometry.cylinder.length >= 2 * geometry.cylinder.radius:
        local = _chain(float(geometry.cylinder.radius), float(geometry.cylinder.length))
    elif contact and geometry.box is not None:
        half = np.asarray(geometry.box.size, dtype=float) / 2
        local = Samples(np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half, np.zeros(0))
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
        except Exception:  # qhull refuses a flat or degenerate mesh: keep every vertex  # noqa: BLE001, S110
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
def link_samples(
    urdf_text: str, mesh_dir: str, rods: bool = False, contact: bool = False
) -> tuple[dict[str, Samples], tuple[str, ...]]:
    """The samples of every link with geometry (its collisions, else its visuals), by link name,
    and the links with a mesh that cannot be read (left out). Cached per URDF text: read-only.
    ``rods``, ``contact``: as :func:`samples_of`."""
    out: dict[str, Samples] = {}
    unread: list[str] = []
    for link in parse_urdf(urdf_text).links:
        elements = link.collisions or link.visuals
        parts = [samples_of(e.geometry, e.origin, Path(mesh_dir), rods, contact) for e in elements]
        if any(p is None and e.geometry.mesh is not None for p, e in zip(parts, elements)):
            unread.append(link.name)
        found = [p for p in parts if p is not None and len(p.points)]
        if found:
            out[link.name] = Samples.join(found)
    return out, tuple(unread)
