"""Contact geometries, one module per surface kind; importing this package registers them."""

from cto.contacts import boxes, ellipse, plane, terrain  # noqa: F401  (registration)
from cto.contacts.base import GEOMETRIES, ContactFrame, Geometry, SurfaceParams

__all__ = ["GEOMETRIES", "ContactFrame", "Geometry", "SurfaceParams"]
