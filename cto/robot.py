"""The robot: a pinocchio model read from a URDF, plus the names and matrices cto needs.

pinocchio parses the URDF (fixed joints merged, inertias lumped); cto keeps one coordinate
per revolute, continuous or prismatic joint, in pinocchio's joint order, so ``nq == nv``
for the joint types supported today. ``to_pinocchio_q`` maps to pinocchio's own
configuration (a continuous joint is (cos θ, sin θ) there).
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


def _read_urdf(path: Path) -> str:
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


def _build_model(urdf: Path) -> pin.Model:
    """pinocchio's model of ``urdf``. urdfdom prints why it refuses a file on descriptor 2,
    apart from the exception; that reason becomes the one-line :class:`RobotError`."""
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as capture:
        os.dup2(capture.fileno(), 2)
        try:
            model, error = pin.buildModelFromUrdf(str(urdf)), None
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


@dataclass(frozen=True)
class Joint:
    """One movable joint: ``kind`` is 'revolute' (continuous included) or 'prismatic'.

    ``parent`` indexes ``Robot.joints`` (-1 for the world); ``placement`` is the pose of the
    joint frame in the parent joint frame at zero configuration (pinocchio's jointPlacement).
    """

    name: str
    kind: str
    axis: np.ndarray
    parent: int
    placement: pin.SE3
    inertia: pin.Inertia
    continuous: bool
    lower: float
    upper: float
    effort: float


@dataclass(frozen=True)
class Link:
    """A URDF link: the joint it moves with and its pose in that joint's frame."""

    name: str
    joint: int
    placement: pin.SE3


class Robot:
    """Kinematic tree, inertias and names of a URDF model."""

    def __init__(self, urdf: Path) -> None:
        self.urdf = Path(urdf)
        self.urdf_text = _read_urdf(self.urdf)
        self.model: pin.Model = _build_model(self.urdf)
        self.name = self.model.name
        self.joints = self._read_joints()
        self.links = self._read_links()
        self.joint_index = {j.name: i for i, j in enumerate(self.joints)}
        self.link_index = {link.name: i for i, link in enumerate(self.links)}

    @property
    def nq(self) -> int:
        return len(self.joints)

    @property
    def nv(self) -> int:
        return len(self.joints)

    @property
    def joint_names(self) -> list[str]:
        return [j.name for j in self.joints]

    @property
    def link_names(self) -> list[str]:
        return [link.name for link in self.links]

    @property
    def total_mass(self) -> float:
        return float(sum(j.inertia.mass for j in self.joints))

    def _read_joints(self) -> list[Joint]:
        m = self.model
        joints: list[Joint] = []
        for i in range(1, m.njoints):
            jm = m.joints[i]
            short = jm.shortname().removeprefix("JointModel")
            if short in ("RX", "RY", "RZ", "RUBX", "RUBY", "RUBZ"):
                kind, axis = "revolute", np.array(_AXES[short[-1]])
            elif short == "RevoluteUnaligned":
                kind, axis = "revolute", np.array(jm.extract().axis, dtype=float)
            elif short == "RevoluteUnboundedUnaligned":  # its binding has no .axis: read S
                jd = jm.createData()
                jm.calc(jd, np.array([1.0, 0.0]))
                kind, axis = "revolute", np.asarray(jd.S).reshape(6)[3:].copy()
            elif short in ("PX", "PY", "PZ"):
                kind, axis = "prismatic", np.array(_AXES[short[-1]])
            elif short == "PrismaticUnaligned":
                kind, axis = "prismatic", np.array(jm.extract().axis, dtype=float)
            else:
                raise RobotError(
                    f"{self.urdf.name}: joint {m.names[i]!r} has type {short}; supported: revolute, "
                    "continuous, prismatic, fixed (a planar base is the chain prismatic x, prismatic z, revolute y)"
                )
            continuous = short.startswith("RUB") or short == "RevoluteUnboundedUnaligned"
            iq = m.idx_qs[i]
            lower = -np.inf if continuous else float(m.lowerPositionLimit[iq])
            upper = np.inf if continuous else float(m.upperPositionLimit[iq])
            joints.append(
                Joint(
                    name=m.names[i],
                    kind=kind,
                    axis=axis / np.linalg.norm(axis),
                    parent=m.parents[i] - 1,
                    placement=m.jointPlacements[i].copy(),
                    inertia=m.inertias[i].copy(),
                    continuous=continuous,
                    lower=lower,
                    upper=upper,
                    effort=float(m.effortLimit[m.idx_vs[i]]),
                )
            )
        return joints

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
                out[iq : iq + 2] = np.cos(q[i]), np.sin(q[i])
            else:
                out[iq] = q[i]
        return out

    def centre_of_mass(self, q: np.ndarray) -> np.ndarray:
        """CoM positions (3, K) in world, m, of configurations q (nq, K) (pinocchio, numeric)."""
        data = self.model.createData()
        return np.column_stack([pin.centerOfMass(self.model, data, self.to_pinocchio_q(qk)) for qk in q.T])

    def actuation_matrix(self, joints: list[str]) -> np.ndarray:
        """B (nv, nu): u_j acts as a generalized force on joint j."""
        B = np.zeros((self.nv, len(joints)))
        for col, name in enumerate(joints):
            B[self.joint_index[name], col] = 1.0
        return B

    def chain_mask(self, links: list[str | None]) -> np.ndarray:
        """(nv,) of 0.0/1.0: 1 on every joint that moves one of ``links`` (None: the world)."""
        mask = np.zeros(self.nv)
        for link in links:
            j = -1 if link is None else self.links[self.link_index[link]].joint
            while j >= 0:
                mask[j] = 1.0
                j = self.joints[j].parent
        return mask

    def link_frame_id(self, link: str) -> int:
        return self.model.getFrameId(link, pin.FrameType.BODY)
