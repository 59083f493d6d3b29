"""The solved trajectory as named numpy arrays, with solver statistics and residuals.

Knot k = 0..N has time ``t[k]``; interval k (k = 1..N) ends at knot k. Inputs and forces
live on intervals (column k-1 acts over [t[k-1], t[k]] and is evaluated at knot k, as in
backward Euler). Arrays are (rows named by ``*_names``, columns over knots or intervals).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

RESIDUAL_TOLERANCE = 1e-6  # a result is *solved* only if every residual of :class:`Residuals` is within it


@dataclass(frozen=True)
class EnergyAudit:
    """Energies in J over the whole trajectory (the first nine and the last two balance; the
    others are checks).

    contact_normal_excess: Σ over steps and contacts of max(0, W_n − max(0, λ_n G)), the normal
    work beyond the relaxation's allowance. friction_positive, limits_positive: Σ of positive
    per-step work. throughput: gross actuator work + Σ |ΔPE_k| + Σ |ΔE_elastic,k|, the scale
    that the discretisation rest is judged against. elastic_change: ΔE_elastic of the passive
    elements (cto.passive); passive_damping: their dampers' loss (≥ 0); switching: Σ_k |energy
    stored by switching at knot k| (a clutch engaging or letting go of a deflected spring; 0 at rest).
    """

    actuator_positive: float
    actuator_negative: float
    kinetic_change: float
    potential_change: float
    contact_normal: float
    friction: float
    limits: float
    step_dissipation: float
    discretisation: float
    contact_normal_excess: float
    friction_positive: float
    limits_positive: float
    throughput: float
    elastic_change: float = 0.0
    passive_damping: float = 0.0
    switching: float = 0.0

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


@dataclass
class StageStats:
    """One stage of the relaxation schedule."""

    parameter: float
    iterations: int
    status: str
    success: bool
    wall_time: float
    objective: float
    complementarity: float
    method: str = "relaxed"  # or "active set": solved with each pair's zero side fixed
    # why the schedule's adaptation (cto.solve.Adaptation) inserted this stage; "" for a stage
    # of the schedule as written
    adapted: str = ""


@dataclass
class Residuals:
    """Physics residuals computed by :mod:`cto.verify`, independently of the solver.

    dynamics: max |eq. (7)| (position rows in m, momentum rows in N s). complementarity:
    max_i |G_i H_i|, and the clutches' switch products max_k |l(q_k) Δc_k| (m or rad). min_gap / min_force: smallest G and H (negative means violated).
    bounds: largest violation of a variable bound (inputs, γ, time steps, boundary states).
    constraints: largest violation of a task row of the NLP (the constraint entries, boundary
    rows, time-step rows, costs' rows) in the row's own units; 0 in files written before it.
    """

    dynamics: float
    complementarity: float
    min_gap: float
    min_force: float
    bounds: float
    constraints: float = 0.0

    def worst(self) -> float:
        return max(self.dynamics, self.complementarity, -self.min_gap, -self.min_force, self.bounds, self.constraints)


@dataclass(frozen=True)
class WorstRow:
    """One named row among the worst of a result: ``kind`` the residual it counts in
    (``dynamics``, ``complementarity``, ``min_gap``, ``min_force``, ``bounds``, ``constraints``),
    ``name`` the row (``momentum x``, ``bottom_left normal (gap)``, ``u[x]``, ``constraints[0] waypoint``),
    ``step`` the interval or knot (None when the row has none), ``value`` its violation (> 0 is bad
    beyond TOLERANCE; min_gap and min_force as the negative minimum's magnitude)."""

    kind: str
    name: str
    value: float
    step: int | None = None

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class Result:
    """A trajectory of one problem. See the module docstring for the array conventions.

    ``joint_names`` name q's rows (the robot's coordinate names: its joints when every joint
    has one degree of freedom, ``root_joint.x`` … ``root_joint.qw`` for a floating base) and
    ``velocity_names`` v's (``root_joint.vx`` … ``root_joint.wz``; the same as ``joint_names``
    in files written before floating bases). ``floating_base``: the robot was loaded with
    one (``Robot(urdf, floating_base=True)``), so a reader can rebuild it from the URDF.
    """

    problem: str
    status: str
    joint_names: list[str]
    actuator_names: list[str]
    contact_names: list[str]
    limit_names: list[str]
    t: np.ndarray  # (N+1,) s
    q: np.ndarray  # (nq, N+1), rows joint_names
    v: np.ndarray  # (nv, N+1), rows velocity_names
    u: np.ndarray  # (nu, N)
    normal_force: np.ndarray  # (nc, N) N
    tangent_force: np.ndarray  # (nc, m, N) N, f_t in the friction model's tangent basis (planar: λ⁺ − λ⁻ along t)
    force_world: np.ndarray  # (nc, 3, N) N, the force on the contact's link, world frame
    contact_point: np.ndarray  # (nc, 3, N+1) m, world position of the touching point
    gap: np.ndarray  # (nc, N+1) m, signed distance φ
    slip: np.ndarray  # (nc, m, N+1) m/s, relative tangential velocity in the tangent basis
    limit_lower: np.ndarray  # (nl, N) N or N m, force of the lower stop
    limit_upper: np.ndarray  # (nl, N), force of the upper stop
    limit_bounds: np.ndarray  # (nl, 2)
    costs: dict[str, float]
    objective: float
    stages: list[StageStats]
    residuals: Residuals | None = None
    nlp_size: dict[str, int] = field(default_factory=dict)
    build_time: float = 0.0
    solve_time: float = 0.0
    extras: dict[str, np.ndarray] = field(default_factory=dict)
    energy: dict[str, float] = field(default_factory=dict)  # cto.energy.EnergyAudit, J
    physical: list[dict[str, Any]] = field(default_factory=list)  # cto.physical.Check.as_dict() each
    gait: dict[str, Any] = field(default_factory=dict)  # cto.gait.GaitSummary of a locomotion problem
    # (nc, 3, N+1) m/s, the relative tangential velocity in world coordinates; empty in files
    # written before it was stored
    slip_velocity: np.ndarray = field(default_factory=lambda: np.zeros(0))
    velocity_names: list[str] = field(default_factory=list)
    floating_base: bool = False
    # the index in ``stages`` of the stage whose iterate is this trajectory (None: the last, as in
    # files written before it was stored)
    plan_stage: int | None = None
    # the worst named rows of the physics check and the task rows (WorstRow.as_dict each), worst first
    worst_rows: list[dict[str, Any]] = field(default_factory=list)
    # the actuators at their effort limit in some interval, ``u[x] (20 N)`` each
    saturated: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        if not self.velocity_names:
            self.velocity_names = list(self.joint_names)
        # a planar result may give slip and tangential force without their basis axis (nc, K)
        for name in ("slip", "tangent_force"):
            a = np.asarray(getattr(self, name))
            if a.ndim == 2:
                setattr(self, name, a[:, None, :])

    @property
    def N(self) -> int:
        return len(self.t) - 1

    @property
    def h(self) -> np.ndarray:
        return np.diff(self.t)

    @property
    def plan_stats(self) -> StageStats | None:
        """The stage whose iterate is this trajectory (None without stages)."""
        if not self.stages:
            return None
        return self.stages[-1 if self.plan_stage is None else self.plan_stage]

    @property
    def plan_stage_number(self) -> int:
        """The 1-based number of :attr:`plan_stats` in the schedule table."""
        return len(self.stages) if self.plan_stage is None else self.plan_stage + 1

    @property
    def adaptations(self) -> list[str]:
        """Why stages were inserted into the schedule, once per rule that fired, in order."""
        return list(dict.fromkeys(s.adapted for s in self.stages if s.adapted))

    @property
    def iterations(self) -> int:
        return sum(s.iterations for s in self.stages)

    def joint(self, name: str) -> int:
        """The row of q of coordinate ``name``."""
        return self.joint_names.index(name)

    def velocity(self, name: str) -> int:
        """The row of v of velocity ``name``."""
        return self.velocity_names.index(name)

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-able data (arrays as nested lists)."""
        out = asdict(self)
        for k, v in list(out.items()):
            if isinstance(v, np.ndarray):
                out[k] = _encode(v)
        out["extras"] = {k: _encode(np.asarray(v)) for k, v in self.extras.items()}
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Result:
        arrays = {k for k, f in cls.__dataclass_fields__.items() if f.type == "np.ndarray"}
        values = dict(data)
        for k in arrays:
            if k in values:
                values[k] = _decode(values[k])
        values["stages"] = [StageStats(**s) for s in values["stages"]]
        values["residuals"] = Residuals(**values["residuals"]) if values.get("residuals") else None
        values["extras"] = {k: _decode(v) for k, v in values.get("extras", {}).items()}
        _upgrade(values)
        return cls(**values)


def along_tangent(a: np.ndarray) -> np.ndarray:
    """(nc, m, K) tangent coordinates → (nc, K): the coordinate along t where m = 1 (planar,
    signed), else the magnitude."""
    return a[:, 0, :] if a.shape[1] == 1 else np.linalg.norm(a, axis=1)


def _upgrade(values: dict[str, Any]) -> None:
    """Files written before the friction models shared one form (planar only) named the edge
    forces ``tangent_pos``/``tangent_neg`` (their slip and tangential force, without a basis
    axis, are upgraded by ``__post_init__``)."""
    extras = values.get("extras", {})
    if "tangent_pos" in extras and "friction" not in extras:
        pos, neg = extras.pop("tangent_pos"), extras.pop("tangent_neg")
        extras["friction"] = np.vstack([pos, neg])


def _encode(a: np.ndarray) -> dict[str, Any]:
    return {"shape": list(a.shape), "data": a.ravel().tolist()}


def _decode(d: dict[str, Any]) -> np.ndarray:
    return np.asarray(d["data"], dtype=float).reshape(d["shape"])
