"""Point (or sphere) against an ellipse in the x–z plane of the link that carries it.

The shortest distance to an ellipse has no closed form. φ(q) is computed from the
closest-point parameter s found by a fixed number of Newton steps on the stationarity
condition, started from the exact answer for points on the ellipse (s₀ = atan2(a z, b x)).
The steps are unrolled in the expression, so φ stays a smooth function of q with exact
derivatives for Ipopt, and no extra decision variables are needed. Converges to machine
precision for points outside or near the ellipse (tested against brute force).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from cto.contacts.base import (
    GEOMETRIES,
    ContactFrame,
    Geometry,
    SurfaceParams,
    contact_point,
    sphere_frame,
    surface_pose,
)
from cto.spec.model import ContactSpec
from cto.spec.parse import check

if TYPE_CHECKING:  # CasADi is imported by the symbolic functions only: verify and replay never load it
    import casadi as ca

    from cto.symbolic.kinematics import Kinematics


NEWTON_STEPS = 6
CENTRE = 1e-9  # m: a point this close to the centre is taken this far along x (see ellipse_frame)


@dataclass(frozen=True, kw_only=True)
class EllipseParams(SurfaceParams):
    """Ellipse with centre ``center`` and semi-axes (a along the link's x, b along its z), m."""

    center: tuple[float, float, float] = (0.0, 0.0, 0.0)
    semi_axes: tuple[float, float] = field(metadata=check(exclusive_minimum=0.0))


def closest_parameter(a: float, b: float, x: ca.SX, z: ca.SX) -> ca.SX:
    """s with (a cos s, b sin s) the point of the ellipse nearest to (x, z)."""
    import casadi as ca

    s = ca.atan2(a * z, b * x)
    for _ in range(NEWTON_STEPS):
        g = a * x * ca.sin(s) - b * z * ca.cos(s) + (b * b - a * a) * ca.sin(s) * ca.cos(s)
        dg = a * x * ca.cos(s) + b * z * ca.sin(s) + (b * b - a * a) * ca.cos(2 * s)
        s = s - g / dg
    return s


def ellipse_frame(kin: Kinematics, contact: ContactSpec, params: EllipseParams) -> ContactFrame:
    import casadi as ca

    R, p = surface_pose(kin, params)
    a, b = params.semi_axes
    center = p + R @ ca.DM(params.center)
    tip = contact_point(kin, contact)
    local = R.T @ (tip - center)
    # the centre has no nearest point: atan2(0, 0) and, on a circle, Newton's dg vanish there and
    # give NaN derivatives (an interpolated guess that passes a contact point through a ball's
    # centre); within CENTRE of it the point is taken at (CENTRE, 0), nowhere else is φ changed
    near_centre = local[0] ** 2 + local[2] ** 2 < CENTRE**2
    local = ca.vertcat(ca.if_else(near_centre, CENTRE, local[0]), local[1], ca.if_else(near_centre, 0.0, local[2]))
    s = closest_parameter(a, b, local[0], local[2])
    on_ellipse = ca.vertcat(a * ca.cos(s), 0, b * ca.sin(s))
    n_local = ca.vertcat(b * ca.cos(s), 0, a * ca.sin(s))
    n_local = n_local / ca.norm_2(n_local)
    return sphere_frame(kin, contact, params, tip, ca.dot(n_local, local - on_ellipse), R @ n_local)


def ellipse_distance(
    params: EllipseParams, p_W: np.ndarray, surface: tuple[np.ndarray, np.ndarray]
) -> tuple[float, np.ndarray, np.ndarray]:
    """Signed distance by dense sampling and golden-section refinement (no Newton steps)."""
    R, p = surface
    a, b = params.semi_axes
    local = R.T @ (p_W - (p + R @ np.asarray(params.center)))
    x, z = local[0], local[2]
    s = np.linspace(-np.pi, np.pi, 4001)
    d2 = (x - a * np.cos(s)) ** 2 + (z - b * np.sin(s)) ** 2
    i = int(np.argmin(d2))
    lo, hi = s[i] - 2 * np.pi / 4000, s[i] + 2 * np.pi / 4000
    dist = lambda t: (x - a * np.cos(t)) ** 2 + (z - b * np.sin(t)) ** 2
    ratio = (np.sqrt(5) - 1) / 2
    for _ in range(80):
        m1, m2 = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
        lo, hi = (lo, m2) if dist(m1) < dist(m2) else (m1, hi)
    s_best = 0.5 * (lo + hi)
    d = float(np.sqrt(dist(s_best)))
    inside = (x / a) ** 2 + (z / b) ** 2 < 1.0
    n_local = np.array([b * np.cos(s_best), 0.0, a * np.sin(s_best)])
    n_local /= np.linalg.norm(n_local)
    closest = p + R @ (np.asarray(params.center) + np.array([a * np.cos(s_best), 0.0, b * np.sin(s_best)]))
    return (-d if inside else d), R @ n_local, closest


GEOMETRIES.register("ellipse")(Geometry(EllipseParams, ellipse_frame, ellipse_distance))
