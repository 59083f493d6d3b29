"""``urdf_dynamics``: what to do with the URDF's ``<dynamics damping="..." friction="...">``.

pinocchio reads both attributes into ``model.damping`` and ``model.friction`` (one entry per
velocity). cto never drops them silently: a URDF with a non-zero value on a joint is refused
(at ``robot.urdf``) unless the problem file has one entry of this kind, which says

* ``damping: read`` (default): every non-zero damping c becomes a joint damper
  τ_j = −c v_j (N m s/rad or N s/m; :mod:`cto.passive.joint_spring` with k = 0), named
  ``<entry>.<joint>``; ``damping: ignore`` plans without them;
* ``friction: ignore``: plan without the URDF's Coulomb joint friction (N m or N), which cto
  does not model; ``friction: refuse`` (default) refuses a URDF that has some.

The shipped URDFs have no ``<dynamics>`` tag; example-robot-data's have many (damping 0.5 and
friction 1.0 on some joints, for instance).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from cto.kinds import Context
from cto.passive.base import PASSIVE, PassiveKind, PassiveParams
from cto.passive.joint_spring import JointSpring, joint_spring
from cto.robot import Robot
from cto.spec.parse import Raw, Where


@dataclass(frozen=True, kw_only=True)
class UrdfDynamicsParams(PassiveParams):
    damping: Literal["read", "ignore"] = "read"
    friction: Literal["refuse", "ignore"] = "refuse"


def declared(robot: Robot, which: str) -> dict[str, float]:
    """The joints with a non-zero ``which`` ('damping' or 'friction') in the URDF: name → value."""
    values = np.asarray(getattr(robot.model, which), dtype=float)
    return {j.name: float(values[j.idx_v]) for j in robot.joints if j.one_dof and values[j.idx_v] != 0.0}


def _listing(values: dict[str, float]) -> str:
    return ", ".join(f"{name} {value:g}" for name, value in values.items())


def validate(p: UrdfDynamicsParams, ctx: Context, where: Where) -> None:
    friction = declared(ctx.robot, "friction")
    if friction and p.friction == "refuse":
        raise where.key("friction").error(
            f"{ctx.robot.urdf.name} has <dynamics friction> on {_listing(friction)} (Coulomb joint friction, "
            "which cto does not model); set 'friction: ignore' to plan without it"
        )


def build(p: UrdfDynamicsParams, robot: Robot, name: str) -> tuple[JointSpring, ...]:
    if p.damping == "ignore":
        return ()
    return tuple(joint_spring(robot, f"{name}.{joint}", joint, 0.0, 0.0, c) for joint, c in declared(robot, "damping").items())


def require_entry(robot: Robot, raws: Sequence[Raw], where: Where) -> None:
    """Refuse a URDF with non-zero <dynamics> values when no entry says what to do with them."""
    if any(raw.kind == "urdf_dynamics" for raw in raws):
        return
    values = {which: declared(robot, which) for which in ("damping", "friction")}
    found = "; ".join(f"{which} on {_listing(v)}" for which, v in values.items() if v)
    if found:
        raise where.error(
            f"{robot.urdf.name}: <dynamics> gives {found}; say what to do with it: "
            "passive: [{kind: urdf_dynamics, damping: read or ignore, friction: ignore}]"
        )


def example(robot: Robot) -> dict[str, Any] | None:
    return {"friction": "ignore"}


PASSIVE.register("urdf_dynamics")(PassiveKind(UrdfDynamicsParams, build, validate, example))
