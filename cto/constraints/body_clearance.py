"""Body clearance: spheres on a link stay out of a surface at every knot and between knots.

Rows, per sample sphere (centre c in the link frame, radius r) and knot k = 1..N:

    φ_S(p_k) ≥ 0,   p_k = R_k c + o_k                      (m, the sphere's gap; knot 0 is given)

and, for a surface fixed in the world, on the chord between knots (the path the body check,
:mod:`cto.bodies`, also judges):

    φ_S(½ (p_{k−1} + p_k)) ≥ 0                             (m, k = 1..N)

with φ_S the surface's own symbolic gap of a sphere (the contact geometry's, :mod:`cto.contacts`).
The samples default to the link's URDF geometry as the body check samples it, a rod's as the
spheres of its capsule (:func:`cto.geometry_samples.link_samples` with ``rods``); ``points`` and ``radii`` give others. The planner adds entries
of this kind itself where a plan puts a link through a surface (:mod:`cto.keep_out`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from cto.constraints.base import CONSTRAINTS, ConstraintRows
from cto.kinds import Context, Kind
from cto.nlp import Vars
from cto.registry import not_one_of_message
from cto.spec.model import ContactSpec
from cto.spec.parse import Where, check
from cto.symbolic import Kinematics


@dataclass(frozen=True, kw_only=True)
class BodyClearanceParams:
    """Spheres of ``link`` (centres ``points`` (m, link frame), ``radii`` (m); default: its URDF
    geometry's samples) stay out of ``surface``."""

    link: str
    surface: str
    points: tuple[tuple[float, float, float], ...] = ()
    radii: tuple[float, ...] = field(default=(), metadata=check(minimum=0.0))


class _Point:
    """The kinematics a contact geometry reads (a point's position and velocity) of one world
    point at rest: the chord midpoint, against a surface fixed in the world."""

    def __init__(self, p_W: ca.SX) -> None:
        self.p_W = p_W

    def point_position(self, link: str, point: np.ndarray) -> ca.SX:
        return self.p_W

    def material_velocity(self, link: str, p_W: ca.SX) -> ca.SX:
        return ca.SX.zeros(3)


def spheres(x: Vars, p: BodyClearanceParams) -> tuple[np.ndarray, np.ndarray]:
    """The centres (n, 3) and radii (n,) of the entry's spheres."""
    if p.points:
        radii = np.asarray(p.radii, dtype=float) if p.radii else np.zeros(len(p.points))
        return np.asarray(p.points, dtype=float), radii
    from cto.geometry_samples import link_samples

    samples, _ = link_samples(x.robot.urdf_text, str(x.robot.urdf.parent), rods=True)
    s = samples[p.link]
    return s.points, s.radii


def body_clearance(x: Vars, p: BodyClearanceParams) -> ConstraintRows:
    surface = next(s for s in x.surfaces if s.params.name == p.surface)
    points, radii = spheres(x, p)
    robot = x.robot
    q = ca.SX.sym("q", robot.nq)
    kin = Kinematics(robot, q, ca.SX.zeros(robot.nv))
    contact = lambda c, r: ContactSpec(name="body", link=p.link, point=tuple(c), radius=float(r), surface=p.surface, friction=0.0)
    gaps, centres = [], []
    for c, r in zip(points, radii, strict=True):
        gaps.append(surface.geometry.frame(kin, contact(c, r), surface.params).phi)
        centres.append(kin.point_position(p.link, c))
    at_knot = ca.Function("body_gaps", [q], [ca.vertcat(*gaps), ca.horzcat(*centres)])
    phi, centre = at_knot.map(x.N)(x.q[:, 1:])  # (n, N), (3, n N)
    rows = [ca.vec(phi)]
    if surface.params.link is None:
        n = len(points)
        _, first = at_knot(x.q[:, 0])
        before = ca.horzcat(first, centre[:, :-n])  # (3, n N): each sphere's centre at knot k − 1
        mid = ca.SX.sym("mid", 3)
        for i, (c, r) in enumerate(zip(points, radii, strict=True)):
            chord = ca.Function("chord_gap", [mid], [surface.geometry.frame(_Point(mid), contact(c, r), surface.params).phi])
            rows.append(ca.vec(chord.map(x.N)(0.5 * (before[:, i::n] + centre[:, i::n]))))
    g = ca.vertcat(*rows)
    return ConstraintRows(g, np.zeros(g.shape[0]), np.full(g.shape[0], np.inf))


def validate(p: BodyClearanceParams, ctx: Context, where: Where) -> None:
    links = [link.name for link in ctx.robot.links]
    if p.link not in links:
        raise where.key("link").error(not_one_of_message(p.link, "link", links))
    if p.surface not in ctx.surfaces:
        raise where.key("surface").error(not_one_of_message(p.surface, "surface", list(ctx.surfaces)))
    if p.radii and len(p.radii) != len(p.points):
        raise where.key("radii").error(f"expected one radius per point ({len(p.points)}), got {len(p.radii)}")
    if not p.points:
        from cto.geometry_samples import link_samples

        samples, _ = link_samples(ctx.robot.urdf_text, str(ctx.robot.urdf.parent))
        if p.link not in samples:
            raise where.key("points").error(f"link {p.link!r} has no URDF geometry to sample: give its points")


def example(ctx: Context) -> dict[str, Any] | None:
    if not ctx.surfaces:
        return None
    link = ctx.robot.links[-1].name
    return {"link": link, "surface": ctx.surfaces[0], "points": [[0.0, 0.0, 0.0]], "radii": [0.01]}


CONSTRAINTS.register("body_clearance")(Kind(BodyClearanceParams, body_clearance, validate, example))
