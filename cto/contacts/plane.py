"""Point (or sphere) against a plane through ``point`` with normal ``normal``."""

from __future__ import annotations

from dataclasses import dataclass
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
from cto.spec.parse import Where

if TYPE_CHECKING:  # CasADi is imported by the symbolic functions only: verify and replay never load it
    from cto.symbolic.kinematics import Kinematics


@dataclass(frozen=True, kw_only=True)
class PlaneParams(SurfaceParams):
    point: tuple[float, float, float] = (0.0, 0.0, 0.0)
    normal: tuple[float, float, float] = (0.0, 0.0, 1.0)

    def validate(self, where: Where) -> None:
        """The normal is normalised where it is used, so it needs a length."""
        if not np.linalg.norm(self.normal) > 1e-9:
            raise where.key("normal").error(f"must have a non-zero length (e.g. [0, 0, 1]), got {list(self.normal)}")

    def tangent_hint(self, normal: object = None) -> np.ndarray:
        """The coordinate axis least aligned with the normal (x for a floor)."""
        hint = np.zeros(3)
        hint[int(np.argmin(np.abs(self.normal)))] = 1.0
        return hint


def plane_frame(kin: Kinematics, contact: ContactSpec, params: PlaneParams) -> ContactFrame:
    import casadi as ca

    R, p = surface_pose(kin, params)
    n_local = np.asarray(params.normal) / np.linalg.norm(params.normal)
    n = R @ ca.DM(n_local)
    origin = p + R @ ca.DM(params.point)
    center = contact_point(kin, contact)
    return sphere_frame(kin, contact, params, center, ca.dot(n, center - origin), n)


def plane_distance(
    params: PlaneParams, p_W: np.ndarray, surface: tuple[np.ndarray, np.ndarray]
) -> tuple[float, np.ndarray, np.ndarray]:
    R, p = surface
    n = R @ (np.asarray(params.normal) / np.linalg.norm(params.normal))
    phi = float(n @ (p_W - (p + R @ np.asarray(params.point))))
    return phi, n, p_W - phi * n


def plane_distances(params: PlaneParams, p_W: np.ndarray, surface: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """:func:`plane_distance`'s φ of points p_W (n, 3) at once (n,)."""
    R, p = surface
    n = R @ (np.asarray(params.normal) / np.linalg.norm(params.normal))
    return (np.asarray(p_W) - (p + R @ np.asarray(params.point))) @ n


GEOMETRIES.register("plane")(Geometry(PlaneParams, plane_frame, plane_distance, plane_distances))
