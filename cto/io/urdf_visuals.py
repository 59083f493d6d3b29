"""The visuals and collision geometry of a URDF text, read with the standard library's XML parser.

The model has the shape of yourdfpy's (``robot.links[i].visuals[j].geometry.box.size``,
``visual.material.color.rgba``, ``robot.materials``, ``visual.origin`` a (4, 4) transform or
None) and its values, bit for bit: the scene reads either the same way, and
``tests/test_urdf_visuals.py`` checks both give the same scene on every URDF at hand. Reading it
costs milliseconds; yourdfpy pulls in trimesh, scipy and networkx (~0.9 s), which the scene
still needs, lazily, for a mesh visual (:func:`load_mesh`). Only what the scene draws and the
body check measures (:mod:`cto.bodies`) is read: links (name, visuals, collisions) and the
robot's named materials; a capsule (urdfdom's extension, which yourdfpy does not read) is read
for the body check and draws nothing; a geometry of another kind than box, cylinder, sphere,
capsule or mesh is kept empty (yourdfpy refuses the file) and draws nothing. XML that the
standard parser refuses but urdfdom reads (it is laxer) is read by lxml's recovering parser
(yourdfpy's own attempt at such XML fails on a decoded text).
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

_XML_DECLARATION = re.compile(r"^\ufeff?\s*<\?xml[^>]*\?>")


@dataclass(frozen=True)
class Box:
    size: np.ndarray  # (3,) m


@dataclass(frozen=True)
class Cylinder:
    radius: float  # m; the axis is the local z
    length: float  # m


@dataclass(frozen=True)
class Sphere:
    radius: float  # m


@dataclass(frozen=True)
class Capsule:
    radius: float  # m; the axis is the local z
    length: float  # m, between the centres of the end spheres


@dataclass(frozen=True)
class Mesh:
    filename: str | None
    scale: float | np.ndarray | None  # none, one factor or (3,)


@dataclass(frozen=True)
class Geometry:
    """At most one field is set (none for a kind the scene does not draw)."""

    box: Box | None = None
    cylinder: Cylinder | None = None
    sphere: Sphere | None = None
    mesh: Mesh | None = None
    capsule: Capsule | None = None


@dataclass(frozen=True)
class Color:
    rgba: np.ndarray  # (4,) in [0, 1]


@dataclass(frozen=True)
class Material:
    name: str | None
    color: Color | None


@dataclass(frozen=True)
class Visual:
    geometry: Geometry
    origin: np.ndarray | None  # (4, 4) link → visual transform, None without <origin>
    material: Material | None


@dataclass(frozen=True)
class Collision:
    geometry: Geometry
    origin: np.ndarray | None  # (4, 4) link → collision transform, None without <origin>


@dataclass(frozen=True)
class Link:
    name: str
    visuals: list[Visual] = field(default_factory=list)
    collisions: list[Collision] = field(default_factory=list)


@dataclass(frozen=True)
class UrdfVisuals:
    links: list[Link]
    materials: list[Material]  # the robot's own, referred to by name from a visual


def parse_urdf(text: str) -> UrdfVisuals:
    """The links, visuals and materials of a URDF text (a leading XML declaration, which the
    text no longer needs once decoded, is dropped first)."""
    xml = _XML_DECLARATION.sub("", text, count=1)
    try:
        root: Any = ET.fromstring(xml)
    except ET.ParseError:
        root = _recovered(xml)
    return UrdfVisuals(
        links=[
            Link(
                e.attrib["name"],
                [_visual(v) for v in e.findall("visual")],
                [Collision(_geometry(c.find("geometry")), _origin(c.find("origin"))) for c in e.findall("collision")],
            )
            for e in root.findall("link")
        ],
        materials=[_material(e) for e in root.findall("material")],
    )


def _recovered(xml: str) -> Any:
    """The root element of XML that expat refuses and urdfdom's TinyXML2 reads (a bare ``&``, an
    undefined entity), by lxml's recovering parser (a dependency of yourdfpy; its elements read
    like ElementTree's), without comments and processing instructions."""
    from lxml import etree

    return etree.fromstring(xml.encode(), etree.XMLParser(recover=True, remove_comments=True, remove_pis=True))


def _floats(text: str) -> np.ndarray:
    return np.array([float(s) for s in text.split()])


def _geometry(element: ET.Element | None) -> Geometry:
    child = None if element is None or len(element) == 0 else element[0]  # yourdfpy reads the first child only
    if child is None:
        return Geometry()
    tag = child.tag
    if tag == "box":
        return Geometry(box=Box(np.array(child.attrib["size"].replace(",", " ").split(), dtype=np.float64)))
    if tag == "cylinder":
        return Geometry(cylinder=Cylinder(float(child.attrib["radius"]), float(child.attrib["length"])))
    if tag == "sphere":
        return Geometry(sphere=Sphere(float(child.attrib["radius"])))
    if tag == "mesh":
        return Geometry(mesh=Mesh(child.get("filename"), _scale(child.get("scale"))))
    if tag == "capsule":
        return Geometry(capsule=Capsule(float(child.attrib["radius"]), float(child.attrib["length"])))
    return Geometry()


def _scale(text: str | None) -> float | np.ndarray | None:
    values = [] if text is None else text.replace(",", " ").split()
    if not values:
        return None
    return float(values[0]) if len(values) == 1 else np.array([float(s) for s in values])


def _origin(element: ET.Element | None) -> np.ndarray | None:
    """The (4, 4) transform of ``<origin xyz rpy>``: translation, then fixed-axis roll (x),
    pitch (y), yaw (z). The operations are those of trimesh's ``compose_matrix`` (which yourdfpy
    calls), in the same order, so the matrix is the same to the bit (signs of zeros included)."""
    if element is None:
        return None
    xyz = _floats(element.get("xyz", "0 0 0"))
    roll, pitch, yaw = _floats(element.get("rpy", "0 0 0"))
    translate = np.identity(4)
    translate[:3, 3] = xyz[:3]
    sr, sp, sy = np.sin(roll), np.sin(pitch), np.sin(yaw)
    cr, cp, cy = np.cos(roll), np.cos(pitch), np.cos(yaw)
    cc, cs, sc, ss = cr * cy, cr * sy, sr * cy, sr * sy
    rotate = np.eye(4)
    rotate[:3, :3] = [
        [cp * cy, sp * sc - cs, sp * cc + ss],
        [cp * sy, sp * ss + cc, sp * cs - sc],
        [-sp, cp * sr, cp * cr],
    ]
    m = np.dot(np.dot(np.identity(4), translate), rotate)
    m /= m[3, 3]
    return m


def _material(element: ET.Element) -> Material:
    color = element.find("color")
    return Material(element.get("name"), None if color is None else Color(_floats(color.get("rgba", "1 1 1 1"))))


def _visual(element: ET.Element) -> Visual:
    material = element.find("material")
    return Visual(_geometry(element.find("geometry")), _origin(element.find("origin")),
                  None if material is None else _material(material))


def load_mesh(filename: str, mesh_dir: Path | None) -> Any:
    """The mesh file of a URDF geometry (relative paths and ``package://`` from ``mesh_dir``,
    default the current directory) as a ``trimesh.Trimesh``, or None when it cannot be found or
    read. yourdfpy and trimesh (with scipy, ~0.9 s to import) are imported here, for a URDF with
    a mesh only."""
    import trimesh
    import yourdfpy

    path = Path(yourdfpy.filename_handler_magic(filename, dir=str(mesh_dir or Path("."))))
    if not path.is_file():
        return None
    try:
        return trimesh.load(path, force="mesh")
    except (ValueError, OSError):
        return None
