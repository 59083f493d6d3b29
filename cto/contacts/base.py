"""What every contact geometry provides, and the registry of geometries by surface kind.

A geometry turns a contact point (on one link) and a surface (static, or carried by another
link) into a :class:`ContactFrame`: signed distance φ(q), the surface normal, and the relative
velocity of the two material points in contact. Friction models and the transcription only
see ContactFrames, so adding a geometry is one module here.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from cto.registry import Registry
from cto.spec.model import ContactSpec
from cto.spec.parse import check

if TYPE_CHECKING:  # CasADi is imported by the symbolic functions only: verify and replay never load it
    import casadi as ca

    from cto.symbolic.kinematics import Kinematics


@dataclass(frozen=True, kw_only=True)
class SurfaceParams:
    """Fields every surface has: a name, and the link carrying it (``None``: the world)."""

    name: str = field(metadata=check(non_empty=True))
    link: str | None = None

    def tangent_hint(self, normal: Any) -> Any:
        """A direction (3,) in the surface's frame that is not parallel to the unit ``normal``
        (3,, the same frame; numpy or CasADi): the polyhedral cone's first tangent is its
        projection on the tangent plane. Geometries drawn in the x–z plane have every normal
        ⊥ ŷ; a plane and solid boxes override this."""
        return np.array([0.0, 1.0, 0.0])


@dataclass(frozen=True)
class ContactFrame:
    """Symbolic contact quantities at one knot (world coordinates).

    phi: signed distance (m), > 0 apart. normal: unit normal (3,) pointing from the surface
    towards the contact point. point: the touching point of the contact's link. rel_velocity: velocity (3,) of the point on the contact's link
    relative to the surface's material point beneath it; its Jacobian with respect to v maps
    a force on the link (and the opposite force on the surface's body) to generalized forces.
    tangent_hint: the surface's :meth:`SurfaceParams.tangent_hint` in world coordinates (3,).
    """

    phi: ca.SX
    normal: ca.SX
    point: ca.SX
    rel_velocity: ca.SX
    tangent_hint: ca.SX


class NumericSurface(Protocol):
    """Numeric reference of a geometry, independent of the CasADi code (used by verify and tests).

    Given a world point and the world pose (R, p) of the surface's frame, returns the signed
    distance, the unit normal (3,) and the nearest surface point (3,), all in world coordinates.
    """

    def __call__(
        self, params: SurfaceParams, p_W: np.ndarray, surface_pose: tuple[np.ndarray, np.ndarray]
    ) -> tuple[float, np.ndarray, np.ndarray]: ...


class NumericDistances(Protocol):
    """The signed distances (n,) of many world points ``p_W`` (n, 3) at once, as
    :class:`NumericSurface`'s first output point by point (a geometry may give it to make the
    body check, :mod:`cto.bodies`, fast; without it the check calls ``distance`` per point)."""

    def __call__(self, params: SurfaceParams, p_W: np.ndarray, surface_pose: tuple[np.ndarray, np.ndarray]) -> np.ndarray: ...


@dataclass(frozen=True)
class Geometry:
    params: type[SurfaceParams]
    frame: Callable[[Kinematics, ContactSpec, SurfaceParams], ContactFrame]
    distance: NumericSurface
    distances: NumericDistances | None = None


GEOMETRIES: Registry[Geometry] = Registry("surface kind")


def hypot_excess(a: ca.SX, b: ca.SX) -> ca.SX:
    """hypot(a, b) − max(a, b) for a, b ≥ 0 (m), the corner term of an exact box distance.

    Written as M t² / (1 + √(1 + t²)) with t = a b / M² = min/max and M = max(a, b, 1 nm):
    through the product, it and its first two derivatives vanish wherever one side is zero,
    even exactly on a face (where fmax(d, 0) has CasADi's tie slope 1/2). A regularised
    √(a² + b² + c) instead has curvature 1/√c and slope 1/2 at the face, which is where the
    exact ε = 0 stage pins closed contacts (its Jacobians there were wrong). Within 1 nm of a
    corner it reads at most 0.5 nm low."""
    import casadi as ca

    big = ca.fmax(ca.fmax(a, b), 1e-9)
    t = a * b / (big * big)
    return big * t * t / (1.0 + ca.sqrt(1.0 + t * t))


def surface_pose(kin: Kinematics, params: SurfaceParams) -> tuple[ca.SX, ca.SX]:
    """World pose (R, p) of the frame a surface is defined in."""
    import casadi as ca

    if params.link is None:
        return ca.SX.eye(3), ca.SX.zeros(3)
    return kin.link_pose(params.link)


def contact_point(kin: Kinematics, contact: ContactSpec) -> ca.SX:
    return kin.point_position(contact.link, np.asarray(contact.point))


def sphere_frame(
    kin: Kinematics, contact: ContactSpec, params: SurfaceParams, center: ca.SX, distance: ca.SX, normal: ca.SX
) -> ContactFrame:
    """The frame of a contact sphere (radius 0: a point) whose centre lies at signed ``distance``
    from the surface along the unit ``normal``: the touching point is the sphere's lowest point,
    and the surface point under it is where the equal and opposite force acts."""
    import casadi as ca

    touch = center - contact.radius * normal
    phi = distance - contact.radius
    below = touch - phi * normal
    v = kin.material_velocity(contact.link, touch)
    if params.link is not None:
        v = v - kin.material_velocity(params.link, below)
    R, _ = surface_pose(kin, params)
    hint = params.tangent_hint(R.T @ normal)
    hint = R @ (ca.DM(hint) if isinstance(hint, np.ndarray) else hint)
    return ContactFrame(phi=phi, normal=normal, point=touch, rel_velocity=v, tangent_hint=hint)
