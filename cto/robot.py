"""The robot: a pinocchio model read from a URDF, plus the names and matrices cto needs.

pinocchio parses the URDF (fixed joints merged, inertias lumped); cto keeps its joints in
pinocchio's order, each with a slice of cto's configuration q (nq,) and velocity v (nv,):

- revolute, continuous, prismatic: one coordinate and one velocity, named as the joint;
- free flyer (``Robot(urdf, floating_base=True)``'s root, or a URDF ``floating`` joint):
  pinocchio's ``JointModelFreeFlyer``, q = (x, y, z, qx, qy, qz, qw) (position of the joint
  frame in its parent frame and a unit quaternion, scalar last), v = (vx, vy, vz, wx, wy, wz),
  the twist in the joint's own (LOCAL) frame, linear first; named ``<joint>.x`` … ``<joint>.qw``
  and ``<joint>.vx`` … ``<joint>.wz``;
- spherical (pinocchio's ``JointModelSpherical``; no URDF type makes one, a model built
  elsewhere can carry it): q = (qx, qy, qz, qw), v = (wx, wy, wz) local, named likewise.

So ``nq == nv`` exactly when every joint has one degree of freedom. cto's coordinates are
pinocchio's except a continuous joint, one angle θ here and (cos θ, sin θ) there:
``to_pinocchio_q`` / ``from_pinocchio_q`` map between them. ``neutral``, ``integrate`` and
``difference`` are the numeric (pinocchio) counterparts of :mod:`cto.symbolic`'s.
"""

from __future__ import annotations

import os
import sys
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from cto.errors import RobotError


def read_urdf(path: Path) -> str:
    """The URDF's text, once it is known to be well-formed XML (urdfdom's own report of a parse
    error is a numeric code)."""
    name = path.name
    try:
        text = path.read_bytes()
    except OSError as e:
        raise RobotError(f"{name}: cannot read URDF ({e.strerror})") from None
    try:
        ET.fromstring(text)
    except ET.ParseError as e:
        raise RobotError(f"{name}: not well-formed XML ({e})") from None
    try:
        return text.decode("utf-8")
    except UnicodeDecodeError as e:
        raise RobotError(f"{name}: not a UTF-8 text file (byte {e.start})") from None


def _build_model(urdf: Path, floating_base: bool, text: str | None = None) -> pin.Model:
    """pinocchio's model of ``urdf`` (of ``text`` in its place, when given), on a free-flyer
    root joint ``root_joint`` if ``floating_base``. urdfdom prints why it refuses a file on descriptor 2, apart from the
    exception; that reason becomes the one-line :class:`RobotError`."""
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as capture:
        os.dup2(capture.fileno(), 2)
        try:
            root = (pin.JointModelFreeFlyer(),) if floating_base else ()
            build = pin.buildModelFromUrdf if text is None else pin.buildModelFromXML
            model, error = build(str(urdf) if text is None else text, *root), None
        except (RuntimeError, ValueError) as e:
            model, error = None, e
        finally:
            os.dup2(saved, 2)
            os.close(saved)
        capture.seek(0)
        said = capture.read().decode("utf-8", errors="replace")
    if error is None:
        sys.stderr.write(said)  # warnings of a model that loaded are not ours to drop
        return model
    reasons = [line.removeprefix("Error:").strip() for line in said.splitlines() if line.startswith("Error:")]
    reason = reasons[0] if reasons else str(error).strip().splitlines()[0].replace(str(urdf), urdf.name)
    raise RobotError(f"{urdf.name}: cannot load URDF ({reason})")


_AXES = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}

# Joints of several degrees of freedom, by pinocchio's short name: cto's kind, and the suffixes
# naming their coordinates and velocities (``<joint>.<suffix>``).
_MULTI_DOF = {
    "FreeFlyer": ("free_flyer", ("x", "y", "z", "qx", "qy", "qz", "qw"), ("vx", "vy", "vz", "wx", "wy", "wz")),
    "Spherical": ("spherical", ("qx", "qy", "qz", "qw"), ("wx", "wy", "wz")),
}


@dataclass(frozen=True)
class Joint:
    """One movable joint: ``kind`` is 'revolute' (continuous included), 'prismatic',
    'free_flyer' or 'spherical' (see the module doc for their coordinates).

    ``parent`` indexes ``Robot.joints`` (-1 for the world); ``placement`` is the pose of the
    joint frame in the parent joint frame at zero configuration (pinocchio's jointPlacement).
    Its coordinates are ``q[idx_q : idx_q + nq]`` of cto's configuration and its velocities
    ``v[idx_v : idx_v + nv]`` (``q_slice``, ``v_slice``). ``axis`` (unit), ``continuous``,
    ``lower``, ``upper`` (m or rad) and ``effort`` (N or N m, the URDF's) describe a one-DOF
    joint; a multi-DOF joint has ``axis`` None, no limits (±inf) and effort 0: cto does not
    actuate it.
    """

    name: str
    kind: str
    axis: np.ndarray | None
    parent: int
    placement: pin.SE3
    inertia: pin.Inertia
    continuous: bool
    lower: float
    upper: float
    effort: float
    idx_q: int
    nq: int
    idx_v: int
    nv: int
    coordinate_names: tuple[str, ...]
    velocity_names: tuple[str, ...]

    @property
    def q_slice(self) -> slice:
        return slice(self.idx_q, self.idx_q + self.nq)

    @property
    def v_slice(self) -> slice:
        return slice(self.idx_v, self.idx_v + self.nv)

    @property
    def one_dof(self) -> bool:
        return self.nv == 1

    @property
    def rotation_slice(self) -> slice | None:
        """The q rows of the joint's unit quaternion (qx, qy, qz, qw): a free flyer's or spherical
        joint's last four coordinates; None for a one-DOF joint."""
        return None if self.one_dof else slice(self.idx_q + self.nq - 4, self.idx_q + self.nq)


@dataclass(frozen=True)
class Link:
    """A URDF link: the joint it moves with and its pose in that joint's frame."""

    name: str
    joint: int
    placement: pin.SE3


class Robot:
    """Kinematic tree, inertias and names of a URDF model.

    ``floating_base``: the URDF's root link moves on pinocchio's free-flyer joint, named
    ``root_joint`` (pinocchio's name), which comes first in q and v. ``model``: pinocchio's
    model of this URDF when built elsewhere, e.g. with a spherical joint (pinocchio's URDF
    parser makes none); its BODY frames are the links. ``text``: the URDF's text in place of
    the file's (a robot composed with objects, :mod:`cto.compose`); ``urdf`` still names it and
    its folder is where meshes resolve.
    """

    def __init__(
        self, urdf: Path, floating_base: bool = False, *, model: pin.Model | None = None, text: str | None = None
    ) -> None:
        if model is not None and floating_base:
            raise ValueError("give either a model or floating_base=True: a given model has its own root joint")
        self.urdf = Path(urdf)
        self.floating_base = floating_base
        self.urdf_text = read_urdf(self.urdf) if text is None else text
        self.model: pin.Model = _build_model(self.urdf, floating_base, text) if model is None else model
        self.name = self.model.name
        self.joints = self._read_joints()
        self.links = self._read_links()
        self.joint_index = {j.name: i for i, j in enumerate(self.joints)}
        self.link_index = {link.name: i for i, link in enumerate(self.links)}
        self.coordinate_index = {name: i for i, name in enumerate(self.coordinate_names)}
        self.velocity_index = {name: i for i, name in enumerate(self.velocity_names)}
        self._check_names()

    @property
    def nq(self) -> int:
        """Size of cto's configuration q (pinocchio's ``model.nq`` less one per continuous joint)."""
        return sum(j.nq for j in self.joints)

    @property
    def nv(self) -> int:
        return sum(j.nv for j in self.joints)

    @property
    def vector_space(self) -> bool:
        """Every joint has one degree of freedom: q and v have the same rows, q ⊕ dv = q + dv."""
        return all(j.one_dof for j in self.joints)

    @property
    def joint_names(self) -> list[str]:
        """Names of the joints; the names of q's and v's rows when every joint is one-DOF."""
        return [j.name for j in self.joints]

    @property
    def coordinate_names(self) -> list[str]:
        """Names of q's rows (nq): a one-DOF joint's name, ``<joint>.x`` … ``<joint>.qw`` of a free flyer."""
        return [name for j in self.joints for name in j.coordinate_names]

    @property
    def velocity_names(self) -> list[str]:
        """Names of v's rows (nv): a one-DOF joint's name, ``<joint>.vx`` … ``<joint>.wz`` of a free flyer."""
        return [name for j in self.joints for name in j.velocity_names]

    @property
    def link_names(self) -> list[str]:
        return [link.name for link in self.links]

    @property
    def total_mass(self) -> float:
        return float(sum(j.inertia.mass for j in self.joints))

    def _read_joints(self) -> list[Joint]:
        m = self.model
        joints: list[Joint] = []
        idx_q = 0
        for i in range(1, m.njoints):
            short = m.joints[i].shortname().removeprefix("JointModel")
            name = m.names[i]
            if short in _MULTI_DOF:
                kind, q_suffixes, v_suffixes = _MULTI_DOF[short]
                q_names = tuple(f"{name}.{s}" for s in q_suffixes)
                v_names = tuple(f"{name}.{s}" for s in v_suffixes)
                axis, continuous, lower, upper, effort = None, False, -np.inf, np.inf, 0.0
            else:
                kind, axis = self._one_dof_axis(short, m.joints[i], name)
                axis = axis / np.linalg.norm(axis)
                q_names = v_names = (name,)
                continuous = short.startswith("RUB") or short == "RevoluteUnboundedUnaligned"
                iq = m.idx_qs[i]
                lower = -np.inf if continuous else float(m.lowerPositionLimit[iq])
                upper = np.inf if continuous else float(m.upperPositionLimit[iq])
                effort = float(m.effortLimit[m.idx_vs[i]])
            joints.append(
                Joint(
                    name=name,
                    kind=kind,
                    axis=axis,
                    parent=m.parents[i] - 1,
                    placement=m.jointPlacements[i].copy(),
                    inertia=m.inertias[i].copy(),
                    continuous=continuous,
                    lower=lower,
                    upper=upper,
                    effort=effort,
                    idx_q=idx_q,
                    nq=len(q_names),
                    idx_v=m.idx_vs[i],
                    nv=len(v_names),
                    coordinate_names=q_names,
                    velocity_names=v_names,
                )
            )
            idx_q += len(q_names)
        return joints

    def _one_dof_axis(self, short: str, jm: pin.JointModel, name: str) -> tuple[str, np.ndarray]:
        """Kind and (not yet unit) axis of a one-DOF pinocchio joint of short name ``short``."""
        if short in ("RX", "RY", "RZ", "RUBX", "RUBY", "RUBZ"):
            return "revolute", np.array(_AXES[short[-1]])
        if short == "RevoluteUnaligned":
            return "revolute", np.array(jm.extract().axis, dtype=float)
        if short == "RevoluteUnboundedUnaligned":  # its binding has no .axis: read S
            jd = jm.createData()
            jm.calc(jd, np.array([1.0, 0.0]))
            return "revolute", np.asarray(jd.S).reshape(6)[3:].copy()
        if short in ("PX", "PY", "PZ"):
            return "prismatic", np.array(_AXES[short[-1]])
        if short == "PrismaticUnaligned":
            return "prismatic", np.array(jm.extract().axis, dtype=float)
        raise RobotError(
            f"{self.urdf.name}: joint {name!r} has type {short}; supported: revolute, continuous, prismatic, "
            "fixed, floating (free flyer), spherical (a planar base is the chain prismatic x, prismatic z, revolute y)"
        )

    def _check_names(self) -> None:
        """Coordinate and velocity names are unique, and the fixed world is not carried by a joint."""
        for names in (self.coordinate_names, self.velocity_names):
            clash = sorted({n for n in names if names.count(n) > 1})
            if clash:
                raise RobotError(f"{self.urdf.name}: joint names clash with coordinate names ({', '.join(clash)})")
        moving_world = [link for link in self.links if link.name == "world" and link.joint >= 0]
        if moving_world:
            joint = self.joints[moving_world[0].joint].name
            raise RobotError(
                f"{self.urdf.name}: link 'world' moves with joint {joint!r}; a floating base goes on the robot's own "
                "root link: remove the 'world' link and the joint that fixes the robot to it, or load without a "
                "floating base"
            )

    def _read_links(self) -> list[Link]:
        links = []
        for f in self.model.frames:
            if f.type == pin.FrameType.BODY:
                links.append(Link(name=f.name, joint=f.parentJoint - 1, placement=f.placement.copy()))
        return links

    def to_pinocchio_q(self, q: np.ndarray) -> np.ndarray:
        """cto coordinates (nq,) → pinocchio configuration (model.nq,)."""
        out = np.zeros(self.model.nq)
        for i, j in enumerate(self.joints):
            iq = self.model.idx_qs[i + 1]
            if j.continuous:
                out[iq : iq + 2] = np.cos(q[j.idx_q]), np.sin(q[j.idx_q])
            else:
                out[iq : iq + j.nq] = q[j.q_slice]
        return out

    def from_pinocchio_q(self, q_pin: np.ndarray) -> np.ndarray:
        """pinocchio configuration (model.nq,) → cto coordinates (nq,); a continuous joint's
        angle comes back in (−π, π]."""
        out = np.zeros(self.nq)
        for i, j in enumerate(self.joints):
            iq = self.model.idx_qs[i + 1]
            if j.continuous:
                out[j.idx_q] = np.arctan2(q_pin[iq + 1], q_pin[iq])
            else:
                out[j.q_slice] = q_pin[iq : iq + j.nq]
        return out

    def neutral(self) -> np.ndarray:
        """pinocchio's neutral configuration in cto coordinates (nq,): zero, identity quaternions."""
        return self.from_pinocchio_q(pin.neutral(self.model))

    def integrate(self, q: np.ndarray, dv: np.ndarray) -> np.ndarray:
        """q ⊕ dv (nq,): pinocchio's ``integrate`` (the exponential maps of SE(3) and SO(3) for free
        flyers and spherical joints); a one-DOF coordinate is a sum, a continuous angle unwrapped.
        The numeric twin of :func:`cto.symbolic.integrate`."""
        if self.vector_space:
            return q + dv
        out = self.from_pinocchio_q(pin.integrate(self.model, self.to_pinocchio_q(q), dv))
        for j in self.joints:
            if j.one_dof:
                out[j.q_slice] = q[j.q_slice] + dv[j.v_slice]
        return out

    def difference(self, q0: np.ndarray, q1: np.ndarray) -> np.ndarray:
        """dv (nv,) with q0 ⊕ dv = q1: pinocchio's ``difference`` (log6(M0⁻¹ M1) of a free flyer,
        the local rotation vector of a spherical joint, angle ≤ π); q1 − q0 for a one-DOF
        coordinate, a continuous angle unwrapped. Needs unit quaternions (pinocchio's contract).
        The numeric twin of :func:`cto.symbolic.difference`."""
        if self.vector_space:
            return q1 - q0
        out = pin.difference(self.model, self.to_pinocchio_q(q0), self.to_pinocchio_q(q1))
        for j in self.joints:
            if j.one_dof:
                out[j.v_slice] = q1[j.q_slice] - q0[j.q_slice]
        return out

    def normalize(self, q: np.ndarray) -> np.ndarray:
        """q (nq,) or (nq, K) with every quaternion scaled to unit length (a copy), e.g. after a
        linear interpolation of configurations."""
        out = np.array(q, dtype=float)
        for j in self.joints:
            if j.rotation_slice is not None:
                out[j.rotation_slice] /= np.linalg.norm(out[j.rotation_slice], axis=0)
        return out

    def centre_of_mass(self, q: np.ndarray) -> np.ndarray:
        """CoM positions (3, K) in world, m, of configurations q (nq, K) (pinocchio, numeric)."""
        data = self.model.createData()
        return np.column_stack([pin.centerOfMass(self.model, data, self.to_pinocchio_q(qk)) for qk in q.T])

    def centre_of_mass_velocity(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """CoM velocities (3, K) in world, m/s, at states q (nq, K), v (nv, K) (pinocchio, numeric)."""
        data = self.model.createData()
        out = np.empty((3, q.shape[1]))
        for k in range(q.shape[1]):
            pin.centerOfMass(self.model, data, self.to_pinocchio_q(q[:, k]), v[:, k])
            out[:, k] = data.vcom[0]
        return out

    def actuation_matrix(self, joints: list[str]) -> np.ndarray:
        """B (nv, nu): u_j acts as a generalized force on the velocity of one-DOF joint j."""
        B = np.zeros((self.nv, len(joints)))
        for col, name in enumerate(joints):
            j = self.joints[self.joint_index[name]]
            if not j.one_dof:
                raise RobotError(
                    f"{self.urdf.name}: joint {name!r} is a {j.kind} ({j.nv} velocities); "
                    "cto actuates one-DOF joints only"
                )
            B[j.idx_v, col] = 1.0
        return B

    def chain_mask(self, links: list[str | None]) -> np.ndarray:
        """(nv,) of 0.0/1.0: 1 on every velocity of the joints that move one of ``links`` (None: the world)."""
        mask = np.zeros(self.nv)
        for link in links:
            j = -1 if link is None else self.links[self.link_index[link]].joint
            while j >= 0:
                mask[self.joints[j].v_slice] = 1.0
                j = self.joints[j].parent
        return mask

    def link_frame_id(self, link: str) -> int:
        return self.model.getFrameId(link, pin.FrameType.BODY)


def feet_of(robot: Robot, contacts: list[tuple[str, str]]) -> dict[str, list[str]]:
    """Contacts ``(name, link)`` grouped by the body that carries them (links welded to one
    moving joint are one body, e.g. a foot with its toe and heel). A body of several contacts is
    named after its first link; one of a single contact by that contact (a quadruped's foot
    ``FR_foot``, not the calf it is welded to)."""
    bodies: dict[str, list[str]] = {}
    for name, link in contacts:
        joint = robot.links[robot.link_index[link]].joint
        body = next(lk.name for lk in robot.links if lk.joint == joint)
        bodies.setdefault(body, []).append(name)
    return {(names[0] if len(names) == 1 else body): names for body, names in bodies.items()}
