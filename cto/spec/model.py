"""The problem-file schema: frozen dataclasses, one per section.

Sections whose shape depends on a ``kind`` (surfaces, costs, constraints, time step, initial
guess, passive elements) are kept as :class:`Raw` here and parsed by the module that owns the kind, so a new
kind is one module. Units are SI; angles in radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from cto.spec.parse import Raw, Where, check


@dataclass(frozen=True, kw_only=True)
class Actuator:
    """An actuated joint: generalized force u on ``joint`` with |u| ≤ ``effort`` (N or N m)."""

    joint: str
    effort: float = field(metadata=check(exclusive_minimum=0.0))


@dataclass(frozen=True, kw_only=True)
class PackageFile:
    """A file of an installed Python package, its path matched as a suffix of the package's
    files (:mod:`cto.packages`), e.g. ``{package: example-robot-data, path: robots/solo_description/robots/solo12.urdf}``."""

    package: str = field(metadata=check(non_empty=True))
    path: str = field(metadata=check(non_empty=True))


@dataclass(frozen=True, kw_only=True)
class ObjectSpec:
    """A free body the robot may touch, from its own URDF: its root link moves on a free-flyer
    joint ``name`` (coordinates ``<name>.x`` … ``<name>.qw``, its pose in the world; see
    :mod:`cto.compose`)."""

    name: str = field(metadata=check(non_empty=True))
    urdf: Path | PackageFile


@dataclass(frozen=True, kw_only=True)
class RobotSpec:
    """``floating_base``: the URDF's root link moves freely on pinocchio's free-flyer joint
    ``root_joint`` (coordinates ``root_joint.x`` … ``root_joint.qw``, velocities ``root_joint.vx`` …
    ``root_joint.wz`` in the base's own frame; see :mod:`cto.robot`). ``objects``: free bodies
    added to a fixed-base robot, each on its own free-flyer joint."""

    urdf: Path | PackageFile  # a file (relative to the problem file) or a package's file
    floating_base: bool = False
    actuators: tuple[Actuator, ...] = ()
    objects: tuple[ObjectSpec, ...] = ()


@dataclass(frozen=True, kw_only=True)
class BodyPair:
    """A link allowed through one surface (``surface``) by the body check."""

    link: str
    surface: str


@dataclass(frozen=True, kw_only=True)
class BodiesSpec:
    """The body check (:mod:`cto.bodies`): ``ignore`` lists what may pass through a surface, a
    link name (through every surface) or a ``{link, surface}`` pair. ``keep_out``: a plan that
    puts a link through a surface is solved again with that link kept out (:mod:`cto.keep_out`;
    off by default: measured in that module's docstring). ``contacts: auto``: such a link
    becomes a contact with that surface instead (its whole geometry, ``geometry: link``) and the
    problem is solved again (:mod:`cto.link_contacts`)."""

    ignore: tuple[str | BodyPair, ...] = ()
    keep_out: bool = False
    contacts: Literal["off", "auto"] = "off"


@dataclass(frozen=True, kw_only=True)
class EnvironmentSpec:
    gravity: tuple[float, float, float] = (0.0, 0.0, -9.81)
    surfaces: tuple[Raw, ...] = field(default=(), metadata=check(non_empty=True))
    bodies: BodiesSpec = BodiesSpec()


@dataclass(frozen=True, kw_only=True)
class ContactSpec:
    """A point (optionally a sphere of ``radius``) on ``link`` that may touch ``surface``; with
    ``geometry: link`` the whole link's URDF geometry, as the spheres and points that sample it
    (:mod:`cto.geometry_samples`), each a contact named ``<name>.<i>`` (``point`` and ``radius``
    are then not given)."""

    name: str = field(metadata=check(non_empty=True))
    link: str
    point: tuple[float, float, float] = (0.0, 0.0, 0.0)
    radius: float = field(default=0.0, metadata=check(minimum=0.0))
    geometry: Literal["point", "link"] = "point"
    surface: str
    friction: float = field(metadata=check(minimum=0.0))


@dataclass(frozen=True, kw_only=True)
class FrictionSpec:
    """Friction model kind (``planar``, or ``polyhedral`` with ``directions`` d ≥ 3 cone edges,
    default 4) and the bound on the sliding-speed slack γ (m/s).

    γ is undetermined while a contact is open; without a bound it drifts and spoils the
    complementarity residual at ε = 0.
    """

    model: str = "planar"
    directions: int | None = field(default=None, metadata=check(minimum=3))
    max_sliding_speed: float = field(default=10.0, metadata=check(exclusive_minimum=0.0))


@dataclass(frozen=True, kw_only=True)
class JointLimitsSpec:
    """Joint limits enforced as complementarity (eqs. 17–19).

    ``source: urdf`` takes the limits of ``joints`` (default: the actuated joints) from the
    URDF, ``override`` replaces them per joint, ``source: off`` enforces none.
    """

    source: Literal["urdf", "off"] = "urdf"
    joints: tuple[str, ...] | None = None
    override: dict[str, tuple[float, float]] = field(default_factory=dict)


@dataclass(frozen=True, kw_only=True)
class HorizonSpec:
    steps: int = field(metadata=check(minimum=1))
    time_step: Raw


QUATERNION_TOLERANCE = 1e-3  # a given quaternion may be this far from unit length (it is normalised)


@dataclass(frozen=True, kw_only=True)
class PoseSpec:
    """The pose of a free-flyer joint in its parent frame (for ``root_joint``: the base in the
    world), or the orientation of a spherical joint, given under the joint's name in a ``q``:
    ``position`` (x, y, z) in m, and the orientation either as ``rpy`` (roll, pitch, yaw in
    rad: R = Rz(yaw) Ry(pitch) Rx(roll), pinocchio's ``rpyToMatrix``) or as a unit
    ``quaternion`` (qx, qy, qz, qw), scalar last; or single coordinates by their suffix (``z``,
    ``qw``: what TOML's dotted key ``root_joint.z = 0.2`` becomes). A part left out is left free.
    """

    position: tuple[float, float, float] | None = None
    rpy: tuple[float, float, float] | None = None
    quaternion: tuple[float, float, float, float] | None = None
    x: float | None = None
    y: float | None = None
    z: float | None = None
    qx: float | None = None
    qy: float | None = None
    qz: float | None = None
    qw: float | None = None

    def validate(self, where: Where) -> None:
        _one_form(self, where, "position", ("position",), ("x", "y", "z"))
        _one_form(self, where, "orientation", ("rpy", "quaternion"), ("qx", "qy", "qz", "qw"))
        if not self.coordinates() and self.rpy is None:
            raise where.error("an empty pose: give 'position', 'rpy', 'quaternion' or coordinates x … qw")
        if self.quaternion is not None:
            norm = math.sqrt(sum(c * c for c in self.quaternion))
            if abs(norm - 1.0) > QUATERNION_TOLERANCE:
                raise where.key("quaternion").error(
                    f"must be a unit quaternion (qx, qy, qz, qw), got length {norm:.6g}"
                )

    def coordinates(self) -> dict[str, float]:
        """The coordinates it gives by suffix (x … qw), all but an ``rpy`` (which
        :func:`cto.configuration.resolve_q` turns into a quaternion)."""
        out = {s: getattr(self, s) for s in ("x", "y", "z", "qx", "qy", "qz", "qw") if getattr(self, s) is not None}
        for vector, suffixes in ((self.position, ("x", "y", "z")), (self.quaternion, ("qx", "qy", "qz", "qw"))):
            if vector is not None:
                out |= dict(zip(suffixes, vector))
        return out


@dataclass(frozen=True, kw_only=True)
class TwistSpec:
    """The velocity of a free-flyer joint (or a spherical joint's angular velocity) under the
    joint's name in a ``v``, in the joint's own frame (pinocchio's convention): ``linear``
    (vx, vy, vz) in m/s and ``angular`` (wx, wy, wz) in rad/s, or single components by suffix."""

    linear: tuple[float, float, float] | None = None
    angular: tuple[float, float, float] | None = None
    vx: float | None = None
    vy: float | None = None
    vz: float | None = None
    wx: float | None = None
    wy: float | None = None
    wz: float | None = None

    def validate(self, where: Where) -> None:
        _one_form(self, where, "linear velocity", ("linear",), ("vx", "vy", "vz"))
        _one_form(self, where, "angular velocity", ("angular",), ("wx", "wy", "wz"))
        if not self.velocities():
            raise where.error("an empty twist: give 'linear', 'angular' or components vx … wz")

    def velocities(self) -> dict[str, float]:
        """The components it gives by suffix (vx … wz)."""
        out = {s: getattr(self, s) for s in ("vx", "vy", "vz", "wx", "wy", "wz") if getattr(self, s) is not None}
        for vector, suffixes in ((self.linear, ("vx", "vy", "vz")), (self.angular, ("wx", "wy", "wz"))):
            if vector is not None:
                out |= dict(zip(suffixes, vector))
        return out


def _one_form(spec: Any, where: Where, what: str, wholes: tuple[str, ...], parts: tuple[str, ...]) -> None:
    """``spec`` gives ``what`` at most once: one of ``wholes``, or any of its components ``parts``."""
    given = [n for n in (*wholes, *parts) if getattr(spec, n) is not None]
    if len(given) > 1 and any(n in wholes for n in given):
        raise where.key(given[1]).error(
            f"give the {what} once: {' or '.join(repr(w) for w in wholes)}, or its components {', '.join(parts)}"
        )


@dataclass(frozen=True, kw_only=True)
class CoordinateNames:
    """Positions ``q`` and velocities ``v`` by coordinate and velocity name (those a symmetry
    excludes, those a state taken from a result leaves free)."""

    q: tuple[str, ...] = ()
    v: tuple[str, ...] = ()


@dataclass(frozen=True, kw_only=True)
class StateFromResult:
    """The whole state at knot ``knot`` (negative: from the end, -1 the last) of a result file
    (MCAP written by ``cto solve``) of the same robot, e.g. a nominal gait's start to string
    motions together (seed §4.4). ``shift`` adds to named coordinates (m or rad: a step's
    height on ``base_z``); ``free`` leaves coordinates and velocities unset (a stride's
    ``base_x``). Entries of the state's own ``q`` and ``v`` override the result's."""

    file: Path
    knot: int = 0
    shift: dict[str, float] = field(default_factory=dict)
    free: CoordinateNames = CoordinateNames()


@dataclass(frozen=True, kw_only=True)
class StateSpec:
    """A (partial) state: positions ``q`` by coordinate name (a one-DOF joint's name, or
    ``root_joint.z``, ``root_joint.qw``, …), or a free flyer's pose by its joint's name
    (:class:`PoseSpec`), and velocities ``v`` by velocity name (a one-DOF joint's name, or
    ``root_joint.vx`` … ``root_joint.wz``, the base's twist in its own frame) or a free flyer's
    twist by its joint's name (:class:`TwistSpec`); ``result`` takes them from a result file
    (:class:`StateFromResult`). Once the problem is compiled
    (:mod:`cto.configuration`), both hold numbers only, a quaternion whole and of unit length."""

    q: dict[str, float | PoseSpec] = field(default_factory=dict)
    v: dict[str, float | TwistSpec] = field(default_factory=dict)
    result: StateFromResult | None = None


@dataclass(frozen=True, kw_only=True)
class DynamicsSpec:
    """The time discretisation of eq. (7) and the normal contact condition, by name.

    ``integrator``: backward_euler (the seed's eq. 7) or midpoint (see cto/integrators.py).
    ``contact_condition``: position (the seed's eqs. 8, 13), velocity (Stewart–Trinkle) or
    discrete_gradient (the floor does no positive work; see cto/contacts/conditions.py).
    """

    integrator: str = "backward_euler"
    contact_condition: str = "discrete_gradient"


@dataclass(frozen=True, kw_only=True)
class ComplementaritySpec:
    """Relaxation form of 0 ≤ G ⊥ H ≥ 0 and its parameter schedule (ε, or ρ for ``penalty``)."""

    form: str = "relaxed"
    schedule: tuple[float, ...] | None = None
    # answer a failed stage by inserting stages (cto.solver.Adaptation); false: run the schedule
    # exactly as written, failures and all
    adapt: bool = True


@dataclass(frozen=True, kw_only=True)
class RefineSpec:
    """Mesh refinement: solve the problem on ``steps`` steps (coarser grids over the same
    horizon, increasing, each fewer than ``horizon.steps``) first, each level's optimum the warm
    start of the next (see cto/refine.py). ``schedule``: the relaxation schedule of every level
    after the first (default: the form's, e.g. [1e-4, 0] for ``relaxed``); the first level
    runs the whole ``complementarity.schedule``."""

    steps: tuple[int, ...] = field(metadata=check(minimum=2, non_empty=True))
    schedule: tuple[float, ...] | None = None


@dataclass(frozen=True, kw_only=True)
class SolverSpec:
    """Ipopt options passed through unchanged (they override cto's tuned defaults), mesh
    refinement, and ``warm_start``: the initial guess is already near a solution (a result of
    the same or a neighbouring problem), so the first stage too runs with Ipopt's warm-start
    options (small barrier parameter and bound pushes, which keep the guess instead of pushing
    it into the interior) and, if the schedule starts at the exact value (ε = 0), it is the
    exact stage with the active set read off the guess (see cto/solver.py)."""

    ipopt: dict[str, Any] = field(default_factory=dict)
    refine: RefineSpec | None = None
    warm_start: bool = False
    multistart: int = field(default=1, metadata=check(minimum=1, doc="starts solved, each from the guess moved by a smooth random curve (the first start is the guess itself); the best plan is kept (cto/multistart.py)"))


@dataclass(frozen=True, kw_only=True)
class ProblemSpec:
    """A whole problem file, validated for types and shapes (names are checked against the robot later)."""

    name: str = field(metadata=check(non_empty=True))
    description: str = ""
    robot: RobotSpec
    environment: EnvironmentSpec
    contacts: tuple[ContactSpec, ...] = ()
    friction: FrictionSpec = FrictionSpec()
    joint_limits: JointLimitsSpec = JointLimitsSpec()
    horizon: HorizonSpec
    dynamics: DynamicsSpec = DynamicsSpec()
    initial: StateSpec = StateSpec()
    final: StateSpec = StateSpec()
    costs: tuple[Raw, ...] = ()
    constraints: tuple[Raw, ...] = ()
    complementarity: ComplementaritySpec = ComplementaritySpec()
    solver: SolverSpec = SolverSpec()
    initial_guess: Raw | None = None
    passive: tuple[Raw, ...] = ()  # springs, dampers, tendons by kind (cto/passive/)
