"""The problem-file schema: frozen dataclasses, one per section.

Sections whose shape depends on a ``kind`` (surfaces, costs, constraints, time step, initial
guess) are kept as :class:`Raw` here and parsed by the module that owns the kind, so a new
kind is one module. Units are SI; angles in radians.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cto.spec.parse import Raw, check


@dataclass(frozen=True, kw_only=True)
class Actuator:
    """An actuated joint: generalized force u on ``joint`` with |u| ≤ ``effort`` (N or N m)."""

    joint: str
    effort: float = field(metadata=check(exclusive_minimum=0.0))


@dataclass(frozen=True, kw_only=True)
class RobotSpec:
    urdf: Path
    actuators: tuple[Actuator, ...] = ()


@dataclass(frozen=True, kw_only=True)
class EnvironmentSpec:
    gravity: tuple[float, float, float] = (0.0, 0.0, -9.81)
    surfaces: tuple[Raw, ...] = field(default=(), metadata=check(non_empty=True))


@dataclass(frozen=True, kw_only=True)
class ContactSpec:
    """A point (optionally a sphere of ``radius``) on ``link`` that may touch ``surface``."""

    name: str = field(metadata=check(non_empty=True))
    link: str
    point: tuple[float, float, float] = (0.0, 0.0, 0.0)
    radius: float = field(default=0.0, metadata=check(minimum=0.0))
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

    source: str = "urdf"
    joints: tuple[str, ...] | None = None
    override: dict[str, tuple[float, float]] = field(default_factory=dict)


@dataclass(frozen=True, kw_only=True)
class HorizonSpec:
    steps: int = field(metadata=check(minimum=1))
    time_step: Raw


@dataclass(frozen=True, kw_only=True)
class StateSpec:
    """A (partial) state by joint name: positions ``q`` and velocities ``v``."""

    q: dict[str, float] = field(default_factory=dict)
    v: dict[str, float] = field(default_factory=dict)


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


@dataclass(frozen=True, kw_only=True)
class SolverSpec:
    """Ipopt options passed through unchanged (they override cto's tuned defaults)."""

    ipopt: dict[str, Any] = field(default_factory=dict)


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
