"""The physics of a URDF, checked when it loads: each refusal is one line naming a link or joint.

pinocchio loads a URDF whose numbers are nonsense (a negative mass, a zero joint axis, NaN);
the nonsense then surfaces deep in the build or as an unphysical solve. These pure functions
read the URDF's XML (no pinocchio, no CasADi) and say what is wrong in the URDF's own names.

The rules (``problems`` returns the broken ones, links first, then joints, in file order).
A link *moves* when a non-fixed joint is on the path to it from the root link, or when the root
itself moves (a floating base, or an object of ``robot.objects``, which rides a floating joint).
Links joined by ``fixed`` joints are one rigid *body*, as pinocchio lumps them; its *top link*
is the child of the moving joint above it (or the moving root).

- **Masses are numbers.** Every ``<mass value>`` is finite and ≥ 0, and every ``<inertia>``
  value finite.
- **Every moving joint carries mass.** The links at and below the child of each non-fixed
  joint (below the root, for a moving root) have total mass > 0; otherwise the mass matrix is
  singular along that joint. The line names the lowest such link: "has no <inertial>" or
  "mass must be > 0 and finite, got 0". So a massless link is fine when it is welded to a
  massive one, or is a massless link between joints that carries a massive one (the planar base
  slider_x → slider_z → body of ``robots/``, pinocchio's bodies of mass 0 that it is fine with).
- **Bodies' inertias are positive semi-definite.** The inertia I (3×3, kg m²) of each moving
  body about its centre of mass, lumped over its welded links (each link's ``<inertia>`` about
  its CoM rotated into the top link's axes, plus m d d parallel-axis terms), has principal
  moments λ1 ≤ λ2 ≤ λ3 with λ1 ≥ −1e-9 · (the largest |entry| of any ``<inertia>`` of the
  file): round-off only. Semi-definite, not definite: a point mass or a thin rod has a zero
  moment, and a chain's mass matrix can be invertible regardless. Lumping matters: tiago's
  antennas, welded to its base, are indefinite on their own.
- **A body that turns freely has physical moments.** For the root body on a floating base (and
  an object's), which rotates about every axis, λ1 + λ2 ≥ λ3 · (1 − 1e-3), the triangle
  inequality of a rigid body; 1e-3 relative covers the 4–5 significant digits files are written
  with (a flat plate has λ1 + λ2 = λ3 exactly). It is not required of links on joints: planar
  robots (``robots/brick.urdf``, ``tall_box.urdf``) give placeholder moments about axes they
  never turn about, and real hands (allegro) break it by 25 % on fingertip links; their dynamics
  stay well-posed.
- **Joint axes are directions.** A revolute, continuous or prismatic joint's ``<axis xyz>``
  (default 1 0 0) is finite with norm > 1e-9 (cto and pinocchio make it unit).
- **Numbers are finite.** Every ``<origin xyz rpy>`` (of joints, and of links' inertial, visual
  and collision elements), every ``<limit>`` attribute (lower, upper, effort, velocity) and
  ``<dynamics>`` attribute (damping, friction) is finite.
- **A mimic joint follows a joint of its file.** pinocchio ignores ``<mimic>`` and gives the
  joint a coordinate of its own; cto keeps it and adds the coupling q_f = m q_l + o as a
  constraint (:mod:`cto.passive.mimic`; panda's and talos's grippers). So the follower is
  one-DOF (revolute, continuous or prismatic), its ``<mimic joint>`` names a one-DOF joint of
  the same file other than itself, and ``multiplier`` and ``offset`` are finite. A
  ``<mimic>`` on a fixed joint is not judged: the joint has no coordinate, and the tag says
  nothing.

Text that does not parse as a number is not judged here: urdfdom refuses it when pinocchio
reads the file.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np

from cto.errors import RobotError
from cto.registry import not_one_of_message

# Relative tolerance on the principal moments (of their sum, the trace), and the least norm of
# a joint axis.
INERTIA_RTOL = 1e-9
TRIANGLE_RTOL = 1e-3
AXIS_MIN_NORM = 1e-9

_ONE_DOF = ("revolute", "continuous", "prismatic")


@dataclass(frozen=True)
class _Inertial:
    """A link's ``<inertial>``: mass (kg; None when missing or not a number) and the inertia
    about the centre of mass (3, 3) (None when an entry is missing or not a number)."""

    mass: float | None
    inertia: np.ndarray | None
    origin: ET.Element | None


def check_urdf(text: str, file: str, floating_base: bool) -> None:
    """Raise :class:`RobotError` ``"<file>: <first problem>"`` if the URDF ``text`` breaks a
    rule of the module doc; ``floating_base``: its root link moves."""
    found = problems(ET.fromstring(text), floating_base)
    if found:
        raise RobotError(f"{file}: {found[0]}")


def problems(robot: ET.Element, floating_base: bool) -> list[str]:
    """Every broken rule of the module doc, one line each (``"link 'arm': …"``), in file order:
    links first, then joints. ``robot``: the URDF's ``<robot>`` element."""
    return [*link_problems(robot, floating_base), *joint_problems(robot)]


def link_problems(robot: ET.Element, floating_base: bool) -> list[str]:
    """Broken rules on masses and inertias (see the module doc)."""
    elements = {e.get("name", ""): e for e in robot.findall("link")}
    inertials = {name: _inertial(e) for name, e in elements.items()}
    tree = _Tree(robot, list(elements), floating_base)
    found = []
    for name, e in elements.items():
        found += _finite_origins(e, f"link {name!r}")
        i = inertials[name]
        if i is not None and i.mass is not None and not (math.isfinite(i.mass) and i.mass >= 0):
            found.append(_mass_line(name, i.mass))
        if i is not None and i.inertia is not None and not np.all(np.isfinite(i.inertia)):
            values = _list(i.inertia[np.triu_indices(3)])
            found.append(f"link {name!r}: the inertia must be finite, got {values} (ixx ixy ixz iyy iyz izz)")
    if found:
        return found  # a sum with NaN or a negative mass in it says nothing more
    mass = {name: (i.mass or 0.0) if i is not None else 0.0 for name, i in inertials.items()}
    carried = {top: sum(mass[m] for m in tree.below(top)) for top in tree.moving_tops}
    for top in tree.moving_tops:
        deeper = [t for t in tree.moving_tops if t != top and top in tree.above(t) and carried[t] == 0]
        if carried[top] == 0 and not deeper:
            found.append(_massless_line(top, inertials[top], tree.below(top)))
    if found:
        return found
    given = [i.inertia for i in inertials.values() if i is not None and i.inertia is not None]
    scale = max((float(np.max(np.abs(inertia))) for inertia in given), default=0.0)
    for top in tree.moving_tops:
        members = tree.body(top)
        moments = np.linalg.eigvalsh(_lumped_inertia(members, inertials, tree))  # ascending
        welded = [m for m in members if m != top]
        where = f"link {top!r}" + (f" (with the links welded to it: {_names(welded)})" if welded else "")
        if moments[0] < -INERTIA_RTOL * scale:
            found.append(
                f"{where}: the inertia about the CoM must be positive semi-definite, "
                f"its principal moments are {_list(moments)}"
            )
        elif top in tree.free and moments[0] + moments[1] < moments[2] * (1 - TRIANGLE_RTOL):
            found.append(
                f"{where}: the principal moments of inertia {_list(moments)} break the triangle inequality "
                f"({_g(moments[0])} + {_g(moments[1])} < {_g(moments[2])}); no rigid body has them, and a body "
                "that turns freely needs all three"
            )
    return found


def joint_problems(robot: ET.Element) -> list[str]:
    """Broken rules on joints: axes, finite numbers, mimic leaders (see the module doc)."""
    found = []
    kinds = {j.get("name", ""): j.get("type", "") for j in robot.findall("joint")}
    for j in robot.findall("joint"):
        name, kind = j.get("name", ""), j.get("type", "")
        where = f"joint {name!r}"
        mimic = j.find("mimic")
        if mimic is not None and kind != "fixed":
            found += _mimic_problems(where, name, kind, mimic, kinds)
        found += _finite_origins(j, where)
        if kind in _ONE_DOF:
            axis_element = j.find("axis")
            axis = _numbers(axis_element.get("xyz") if axis_element is not None else None, 3)
            if axis is not None and not (np.all(np.isfinite(axis)) and np.linalg.norm(axis) > AXIS_MIN_NORM):
                found.append(f"{where}: a {kind} joint's axis must be a finite nonzero direction, got {_list(axis)}")
        for tag, keys in (("limit", ("lower", "upper", "effort", "velocity")), ("dynamics", ("damping", "friction"))):
            for element in j.findall(tag):
                for key in keys:
                    value = _number(element.get(key))
                    if value is not None and not math.isfinite(value):
                        found.append(f"{where}: <{tag} {key}> must be finite, got {value}")
    return found


def _mimic_problems(where: str, name: str, kind: str, mimic: ET.Element, kinds: dict[str, str]) -> list[str]:
    """The rule on a ``<mimic>`` of the non-fixed joint ``name`` of type ``kind`` (see the module
    doc); ``kinds``: every joint's type by name."""
    leader = mimic.get("joint", "")
    if kind not in _ONE_DOF:
        return [f"{where}: a {kind} joint cannot mimic another; a mimic joint is revolute, continuous or prismatic"]
    if leader == name:
        return [f"{where} mimics itself; <mimic joint> names the joint it follows"]
    if leader not in kinds:
        others = [k for k in kinds if k != name]
        if not others:
            return [f"{where}: <mimic joint> {leader!r} is not a joint of the file, which has no other joint"]
        return [f"{where}: <mimic joint> {not_one_of_message(leader, 'joint of the file', others)}"]
    if kinds[leader] not in _ONE_DOF:
        return [f"{where} mimics {leader!r}, a {kinds[leader]} joint; the leader is revolute, continuous or prismatic"]
    found = []
    for key in ("multiplier", "offset"):
        value = _number(mimic.get(key))
        if value is not None and not math.isfinite(value):
            found.append(f"{where}: <mimic {key}> must be finite, got {value}")
    return found


class _Tree:
    """The links of a URDF as pinocchio will see them: each link's parent and the joint to it,
    and the rigid bodies (links welded by fixed joints) that move. Links off the tree (a joint
    naming a missing link, a cycle) are left out: urdfdom refuses those."""

    def __init__(self, robot: ET.Element, links: list[str], floating_base: bool) -> None:
        self.parent: dict[str, tuple[str, ET.Element]] = {}
        for j in robot.findall("joint"):
            p, c = j.find("parent"), j.find("child")
            if p is not None and c is not None and c.get("link") in links and p.get("link") in links:
                self.parent[c.get("link", "")] = (p.get("link", ""), j)
        self.links = [link for link in links if self._rooted(link)]
        roots = [link for link in self.links if link not in self.parent]
        self.top = {link: self._top(link) for link in self.links}
        moving = {link for link in self.links if link in self.parent and self.parent[link][1].get("type") != "fixed"}
        if floating_base:
            moving |= set(roots)
        self.moving_tops = [link for link in self.links if link in moving]
        self.free = set(roots) if floating_base else set()  # bodies that turn about every axis

    def _rooted(self, link: str) -> bool:
        seen = set()
        while link in self.parent:
            if link in seen:
                return False
            seen.add(link)
            link = self.parent[link][0]
        return True

    def _top(self, link: str) -> str:
        while link in self.parent and self.parent[link][1].get("type") == "fixed":
            link = self.parent[link][0]
        return link

    def above(self, link: str) -> list[str]:
        """The links above ``link``, nearest first."""
        found = []
        while link in self.parent:
            link = self.parent[link][0]
            found.append(link)
        return found

    def below(self, link: str) -> list[str]:
        """``link`` and every link it carries, in file order."""
        return [m for m in self.links if m == link or link in self.above(m)]

    def body(self, top: str) -> list[str]:
        """The links welded to ``top`` (itself first)."""
        return [top] + [m for m in self.links if m != top and self.top[m] == top]

    def pose_in_top(self, link: str) -> tuple[np.ndarray, np.ndarray]:
        """Rotation (3, 3) and position (3,) of ``link``'s frame in its body's top link frame."""
        rotation, position = np.eye(3), np.zeros(3)
        while link != self.top[link]:
            parent, joint = self.parent[link]
            r, p = _origin(joint)
            rotation, position = r @ rotation, r @ position + p
            link = parent
        return rotation, position


def _lumped_inertia(members: list[str], inertials: dict[str, _Inertial | None], tree: _Tree) -> np.ndarray:
    """The (3, 3) inertia about their common CoM of the welded links ``members``, in the top
    link's axes (kg m²): Σ R Iᵢ Rᵀ + mᵢ (|dᵢ|² 1 − dᵢ dᵢᵀ), dᵢ = cᵢ − c (parallel axes)."""
    parts = []
    for m in members:
        i = inertials[m]
        if i is None:
            continue
        link_r, link_p = tree.pose_in_top(m)
        element = i.origin
        r, p = (np.eye(3), np.zeros(3)) if element is None else _origin_of(element)
        inertia = i.inertia if i.inertia is not None else np.zeros((3, 3))
        parts.append((i.mass or 0.0, link_r @ p + link_p, (link_r @ r) @ inertia @ (link_r @ r).T))
    total = sum(m for m, _, _ in parts)
    com = sum((m * c for m, c, _ in parts), np.zeros(3)) / total if total > 0 else np.zeros(3)
    lumped = np.zeros((3, 3))
    for m, c, inertia in parts:
        d = c - com
        lumped += inertia + m * (d @ d * np.eye(3) - np.outer(d, d))
    return lumped


def _origin(element: ET.Element) -> tuple[np.ndarray, np.ndarray]:
    """Rotation and position of the ``<origin>`` child of ``element`` (identity when none)."""
    o = element.find("origin")
    return (np.eye(3), np.zeros(3)) if o is None else _origin_of(o)


def _origin_of(o: ET.Element) -> tuple[np.ndarray, np.ndarray]:
    """URDF's ``<origin xyz rpy>``: R = Rz(yaw) Ry(pitch) Rx(roll); unreadable values as 0."""
    xyz = _numbers(o.get("xyz"), 3)
    rpy = _numbers(o.get("rpy"), 3)
    roll, pitch, yaw = rpy if rpy is not None else (0.0, 0.0, 0.0)
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx, (xyz if xyz is not None else np.zeros(3))


def _massless_line(top: str, inertial: _Inertial | None, carried: list[str]) -> str:
    """A moving link that carries no mass (nor do the links below it)."""
    others = [m for m in carried if m != top]
    rest = f" (nor do the links it carries: {_names(others)})" if others else ""
    if inertial is None or inertial.mass is None:
        return f"link {top!r} has no <inertial>; a moving link needs mass > 0{rest}"
    return _mass_line(top, inertial.mass) + rest


def _inertial(link: ET.Element) -> _Inertial | None:
    element = link.find("inertial")
    if element is None:
        return None
    mass_element = element.find("mass")
    mass = _number(mass_element.get("value")) if mass_element is not None else None
    inertia_element = element.find("inertia")
    inertia = None
    if inertia_element is not None:
        values = [_number(inertia_element.get(k, "0")) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")]
        if all(v is not None for v in values):
            xx, xy, xz, yy, yz, zz = values
            inertia = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]], dtype=float)
    return _Inertial(mass, inertia, element.find("origin"))


def _finite_origins(element: ET.Element, where: str) -> list[str]:
    """Non-finite ``<origin>`` values of a joint, or anywhere in a link."""
    origins = element.findall("origin") if element.tag == "joint" else element.findall("./*/origin")
    found = []
    for o in origins:
        for key in ("xyz", "rpy"):
            values = _numbers(o.get(key), 3)
            if values is not None and not np.all(np.isfinite(values)):
                inside = "" if element.tag == "joint" else f"<{_parent_tag(element, o)}> "
                found.append(f"{where}: {inside}<origin {key}> must be finite, got {_list(values)}")
    return found


def _parent_tag(link: ET.Element, origin: ET.Element) -> str:
    return next(child.tag for child in link if origin in list(child))


def _mass_line(link: str, mass: float) -> str:
    return f"link {link!r}: mass must be > 0 and finite, got {_g(mass)}"


def _number(text: str | None) -> float | None:
    try:
        return float(text) if text is not None else None
    except ValueError:
        return None


def _numbers(text: str | None, n: int) -> np.ndarray | None:
    """``n`` numbers of a space-separated attribute; None when missing or not ``n`` numbers."""
    if text is None:
        return None
    values = [_number(t) for t in text.split()]
    if len(values) != n or any(v is None for v in values):
        return None
    return np.array(values, dtype=float)


def _names(names: list[str]) -> str:
    return ", ".join(names[:3]) + (f", … ({len(names)} links)" if len(names) > 3 else "")


def _g(x: float) -> str:
    return f"{x:.6g}"


def _list(values: np.ndarray) -> str:
    return "[" + ", ".join(_g(float(v)) for v in values) + "]"
