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

Geometry is the URDF's, sampled as spheres and points (:mod:`cto.geometry_samples`).

A sample at p_W of radius r penetrates surface S by r − φ_S(p_W) (φ the surface's own numeric
signed distance, :mod:`cto.contacts`). The plan fails the check when some sample penetrates
deeper than ``PENETRATION_DEPTH``.

Which pairs (link, surface) are checked: every pair whose relative pose can change (the link
and the surface's carrier, the world or a link, are not one rigid body: a fixed link against a
world surface, or a link against a surface it carries, is the problem's own scene), except

* the samples of a link near one of its own contacts on that surface (within
  ``OWN_CONTACT_REACH``, sphere to sphere): the contact model is the authority there (a foot's
  collision sphere may differ a little from the contact's point and radius); a contact with
  ``geometry: link`` covers its whole link. The rest of such a link is checked by its skeleton:
  the centres of the spheres that stand for it (a rod's capsule's, :mod:`cto.geometry_samples`
  with ``rods``: its axis), their radii dropped: a drawing's thickness about contact points on its axis
  (a runner's toe segment lying on the floor, its rim 12 mm below the points) is the contact
  model's, a rod with a contact at one end swinging through the floor about it is not.
  The contact's own point is judged by the residuals at the knots (φ ≥ 0); between knots its
  chord may cut a terrain corner by a few millimetres (runner_step_up: 5.65 mm between knots
  50 and 51), which this check does not judge (docs/concepts.md: which results replay cleanly);
* what the problem lets through: ``environment.bodies.ignore`` (a link, or a link and a surface).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin

from cto.geometry_samples import Samples, link_samples
from cto.model import Model, Surface
from cto.result import Result

# The planner's contacts are points or spheres and its links volumes whose URDF geometry is a
# drawing of the part, not the contact model: a link may touch a surface by a few millimetres of
# its modelled rubber, shell or rounding. 5 mm lets that through and refuses a body through the
# floor (the knee: 84 mm).
PENETRATION_DEPTH = 0.005  # m
# A foot's collision sphere, a toe's rounding: a link's geometry within this of one of its
# contacts on a surface (sphere to sphere) is that contact's to judge, the rest of the link is checked
OWN_CONTACT_REACH = 0.02  # m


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


def checked_pairs(model: Model, links: set[str] | dict[str, Any]) -> list[tuple[str, Surface]]:
    """The (link, surface) pairs of the module docstring, among ``links`` (those with geometry)."""
    robot = model.robot
    ignored = set(model.body_ignore)

    def body(link: str | None) -> int:
        return -1 if link is None else robot.links[robot.link_index[link]].joint

    pairs = []
    for link in robot.links:
        if link.name not in links:
            continue
        for s in model.surfaces:
            name = s.params.name
            if body(s.params.link) == link.joint:
                continue
            if (link.name, None) in ignored or (link.name, name) in ignored:
                continue
            pairs.append((link.name, s))
    return pairs


def own_contact_samples(model: Model, link: str, surface: str, samples: Samples) -> np.ndarray:
    """(n,) bool: the link's samples within ``OWN_CONTACT_REACH`` of one of its contacts on
    ``surface`` (sphere to sphere, in the link frame): that contact's to judge (module docstring);
    all of them where the link's contacts on it are its whole geometry (``geometry: link``)."""
    own = [c.spec for c in model.contacts if c.spec.link == link and c.surface.name == surface]
    if any(c.geometry == "link" for c in own):
        return np.ones(len(samples.points), dtype=bool)  # the whole link is the contacts' (geometry: link)
    near = np.zeros(len(samples.points), dtype=bool)
    for c in own:
        gap = np.linalg.norm(samples.points - np.asarray(c.point, dtype=float), axis=1) - samples.radii - c.radius
        near |= gap <= OWN_CONTACT_REACH
    return near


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


def sample_depths(
    model: Model, result: Result, rods: bool = False, contact: bool = False
) -> Iterator[tuple[str, Surface, float, np.ndarray]]:
    """(link, surface, where, depth (n,) m of each of the link's samples) at every knot (where =
    k) and chord midpoint (k + 0.5) at which the link's bounding sphere reaches the surface
    (the samples of :func:`link_samples` with ``rods`` and ``contact``).
    Against a surface of its own contacts, a link's samples are its skeleton (the centres of the
    spheres of :func:`link_samples` with ``rods``, their radii dropped) and those near its
    contacts are left out (−inf; module docstring)."""
    robot = model.robot
    samples, _ = link_samples(robot.urdf_text, str(robot.urdf.parent), rods, contact)
    skeletons, _ = link_samples(robot.urdf_text, str(robot.urdf.parent), rods=True)
    contact_pairs = {(c.spec.link, c.surface.name) for c in model.contacts}
    probes, exempt = [], []
    for link, s in checked_pairs(model, samples):
        if (link, s.params.name) in contact_pairs:
            skeleton = skeletons[link]
            probes.append((link, Samples(skeleton.points, np.zeros(len(skeleton.points))), s))
            exempt.append(own_contact_samples(model, link, s.params.name, skeleton))
        else:
            probes.append((link, samples[link], s))
            exempt.append(np.zeros(len(samples[link].points), dtype=bool))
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
        for (link, s, surface), (centre, radius), own in zip(probes, spheres, exempt):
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
            depth = s.radii - phi
            depth[own] = -np.inf
            if np.isfinite(depth).any():
                yield link, surface, where, depth
