"""The shape shared by every ``kind:`` of costs, constraints and time steps.

A kind declares its parameters as a frozen dataclass (parsed with file/key-path errors), an
optional ``validate`` that checks names against the robot, and a ``build`` function over the
symbolic trajectory.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Generic, TypeVar

from cto.errors import SpecError
from cto.registry import Registry, not_one_of_message
from cto.robot import Robot
from cto.spec.parse import Raw, Where, parse_dataclass

if TYPE_CHECKING:
    from cto.passive.element import Element

B = TypeVar("B")


@dataclass(frozen=True)
class Context:
    """What a kind may check its names (and its need of gravity) against."""

    robot: Robot
    actuators: list[str]
    contacts: list[str]
    steps: int
    gravity: tuple[float, float, float] = (0.0, 0.0, -9.81)  # m/s²
    passive: tuple[Element, ...] = ()  # the resolved passive elements (empty while they are being resolved)
    surfaces: tuple[str, ...] = ()  # the environment's surface names


@dataclass(frozen=True)
class Kind(Generic[B]):
    """``example(ctx)``: a valid entry of the kind (a mapping without ``kind``) on the problem
    of ``ctx``, or None where the kind has none there; the contract tests build every
    registered kind from it (tests/test_kind_contract.py)."""

    params: type
    build: B
    validate: Callable[[Any, Context, Where], None] | None = None
    example: Callable[[Context], dict[str, Any] | None] | None = None


def parse_kind(registry: Registry[Kind[B]], raw: Raw, ctx: Context) -> tuple[Kind[B], Any]:
    """Look up ``raw.kind`` and parse its parameters; errors name the file and key path."""
    try:
        kind = registry.get(raw.kind)
    except KeyError as e:
        raise raw.where.key("kind").error(e.args[0]) from None
    params = parse_dataclass(kind.params, raw.params, raw.where)
    if kind.validate is not None:
        kind.validate(params, ctx, raw.where)
    return kind, params


def check_joints(names: Any, known: list[str], where: Where, what: str = "joint") -> None:
    """Every name must be one of ``known``."""
    for i, name in enumerate(names):
        if name not in known:
            at = where.index(i) if isinstance(names, (list, tuple)) else where.key(name)
            raise SpecError(at.source, at.key_path, not_one_of_message(name, what, known))


def check_knots(knots: tuple[int, ...] | None, steps: int, where: Where) -> None:
    """Every knot of ``knots`` (None: all) must be one of 1..``steps``."""
    for i, k in enumerate(knots or ()):
        if not 1 <= k <= steps:
            raise where.index(i).error(f"must be a knot 1..{steps}, got {k}")


def row_word(robot: Robot, block: str) -> str:
    """What messages call a name of q's rows (``block`` 'q') or v's ('v'): 'joint' on a robot of
    one-DOF joints, where the rows are the joints; 'coordinate' or 'velocity' on one with a
    floating base."""
    if robot.vector_space:
        return "joint"
    return "coordinate" if block == "q" else "velocity"


def check_coordinates(names: Any, robot: Robot, where: Where) -> None:
    """Every name is one of the robot's coordinate names (q's rows)."""
    check_joints(names, robot.coordinate_names, where, row_word(robot, "q"))


def check_velocities(names: Any, robot: Robot, where: Where) -> None:
    """Every name is one of the robot's velocity names (v's rows)."""
    check_joints(names, robot.velocity_names, where, row_word(robot, "v"))
