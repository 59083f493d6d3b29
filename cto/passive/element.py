"""What a resolved passive element is (:class:`Element`) and where it is evaluated (:class:`At`);
the equations are in :mod:`cto.passive.base`. This module imports no kind and no registry, so
the shapes every kind shares (:class:`cto.kinds.Context` holds the elements) stand below them."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from cto.friction import Pair, Variable


@dataclass(frozen=True, kw_only=True)
class PointSpec:
    """A point fixed in ``link`` (its frame, m); ``link`` left out: a point fixed in the world."""

    link: str | None = None
    point: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Forces:
    """An element's generalized force (nv,) at the evaluation point, N or N m per velocity:
    ``elastic`` the conservative part, ``damping`` the dissipative one."""

    elastic: Any
    damping: Any


class At(Protocol):
    """Where an element is evaluated: q (nq,), v (nv,), and body points (numpy or CasADi)."""

    q: Any
    v: Any

    def position(self, p: PointSpec) -> Any:
        """p_W (3,), m."""
        ...

    def jacobian(self, p: PointSpec) -> Any:
        """(3, nv): the world velocity of the material point p is J v."""
        ...

    def generalized(self, index: int, value: Any) -> Any:
        """(nv,) with ``value`` at velocity ``index`` and zeros elsewhere."""
        ...

    def zeros(self) -> Any:
        """(nv,) zeros."""
        ...


class Physics(Protocol):
    """What the transcription and the checks evaluate. ``variables``: its per-interval decision
    variables (bounds, and whether a force: the transcription scales those by m g); ``x`` maps a
    variable's name to its value (a scalar where it has one row)."""

    name: str
    kind: str
    variables: tuple[Variable, ...]

    def forces(self, at: At, x: Mapping[str, Any]) -> Forces: ...

    def pairs(self, at: At, x: Mapping[str, Any]) -> list[Pair]: ...

    def energy(self, at: At, x: Mapping[str, Any]) -> Any:
        """Its stored energy E(q), J."""
        ...


class Switching(Protocol):
    """A state carried across knots (a clutch's; :class:`cto.passive.base.Unswitched` answers
    for an element without one). ``switched``: a mirrored half gait may pair it."""

    switched: bool

    def switches(self, at: At, before: Mapping[str, Any], after: Mapping[str, Any]) -> list[Switch]:
        """The products that must vanish at a knot q (``at``) between the intervals whose
        variables are ``before`` and ``after`` (none for an element that does not switch)."""
        ...

    def initial(self) -> dict[str, float] | None:
        """The variables' values before the first interval, for :meth:`switches` at knot 0
        (None: no such state; the plan chooses the first interval's freely)."""
        ...

    def mode(self, x: Mapping[str, Any]) -> str | None:
        """The element's row of the mode timeline over an interval (None: it has none)."""
        ...


class Stepping(Protocol):
    """How the replay's LCP stepper (:mod:`cto.sim.step`) takes the element: ``applied`` a force
    of its free step (by :meth:`law`; springs, dampers), ``unilateral`` a row of its LCP (a
    :class:`Unilateral`, a tendon), ``bilateral`` a constraint of its velocity (a
    :class:`Closing`, a loop closure: its force has no law, the dynamics decide it)."""

    stepper: str

    def law(self, at: At) -> dict[str, float]:
        """The values an exact step gives the variables at ``at`` (numeric)."""
        ...


class Unilateral(Stepping, Protocol):
    """A ``unilateral`` element."""

    def lcp_row(self, at: At) -> tuple[np.ndarray, float, float]:
        """(a (nv,), g (m), k (N/m)) of the row 0 ≤ p ⊥ p/(h² k) + g/h + a·v⁺ ≥ 0 whose impulse
        p (N s) acts as aᵀ p."""
        ...


class Closing(Stepping, Protocol):
    """A ``bilateral`` element, a constraint of the mechanism. ``linear``: its g is affine in q,
    so G is constant and the start too must hold G v_0 = 0 (a mimic coupling; a four-bar's
    closure is curved)."""

    linear: bool

    def closure(self, at: At) -> tuple[list[Any], Any]:
        """Its position-level equalities g (n,) (m), zero at every knot, and the rows of their
        Jacobian G (n × (nv,)), ġ = G v."""
        ...


class Drawing(Protocol):
    """How the scene draws it (:mod:`cto.io.passive_scene`): a line of ``colour`` (RGBA)
    between the two world points (3,) of :meth:`anchors`."""

    colour: tuple[float, float, float, float]

    def anchors(self, at: At) -> tuple[Any, Any]: ...


class Guessed(Protocol):
    """Named starts of its variables (``initial_guess.passive``; empty for most kinds)."""

    guesses: Mapping[str, Mapping[str, float]]


class Element(Physics, Switching, Stepping, Drawing, Guessed, Protocol):
    """One resolved passive element (the equations are in :mod:`cto.passive.base`), by concern:
    its physics, its switching, how the stepper takes it (also a :class:`Unilateral` or a
    :class:`Closing` as its ``stepper`` says), its drawing and its named guesses."""


@dataclass(frozen=True)
class Switch:
    """A condition l Δ = 0 at a knot: ``deflection`` l (m or rad; ``unit`` names its scale ℓ in
    the transcription's table) and ``change`` Δ, the change of a binary variable across the
    knot. Relaxed to |l Δ|/ℓ ≤ ε along the schedule; the exact stage keeps l = 0 where Δ ≠ 0."""

    deflection: Any
    change: Any
    unit: str
