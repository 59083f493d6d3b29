"""Friction models by name: a contact's force variables, its complementarity pairs, its
tangent basis, slip and modes. One class covers both models of the seed.

A model has m tangent directions t_a (a basis of the contact's tangent plane, or its in-plane
line) and d cone edges e_j = Σ_a E[j, a] t_a. Per contact and interval the variables are the
normal force λ_n ≥ 0, the edge forces β_j ≥ 0 (``friction``, d rows) and the sliding-speed
slack γ ≥ 0 (``slip_speed``); the force on the contact's link is f = λ_n n + Σ_j β_j e_j, its
tangential coordinates f_t = Eᵀ β (m,), and with the slip s_a = t_a · v_rel (m/s):

    0 ≤ G ⊥ λ_n ≥ 0                      G from the contact condition (eqs. 8, 13)
    0 ≤ μ λ_n − Σ_j β_j ⊥ γ ≥ 0         the cone (eqs. 10, 14; 31, 33)
    0 ≤ γ + e_j · v_rel ⊥ β_j ≥ 0       each edge (eqs. 11–12, 15–16; 32, 34)

``planar`` (eqs. 8–16): m = 1, t = ŷ × n (the x–z plane), edges ±t (β = (λ⁺, λ⁻)).
``polyhedral`` (eqs. 30–34): m = 2, t₁ the surface's tangent hint projected on the tangent
plane and normalised, t₂ = n × t₁, and d ≥ 3 edges e_j = cos θ_j t₁ + sin θ_j t₂,
θ_j = 2π j / d: the inscribed pyramid, whose friction is μ λ_n along an edge and
μ λ_n cos(π/d) midway between two (0.707 μ λ_n for d = 4, 0.924 for d = 8).

Every formula takes numpy arrays or CasADi expressions (:mod:`cto.arraymath`), so the solver's
rows and :mod:`cto.verify` use one definition, and reading a result needs no CasADi.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from cto.arraymath import combine, cross, dot, normalize, row
from cto.registry import Registry

Y_AXIS = np.array([0.0, 1.0, 0.0])


@dataclass(frozen=True)
class Variable:
    """A per-contact decision variable with ``rows`` entries per contact: bounds, and whether
    its scale is a force. ``upper`` None: the problem's max sliding speed. A block of nc
    contacts holds entry j of contact i in row j nc + i (entry-major, as the LCP's rows)."""

    name: str
    rows: int
    lower: float
    upper: float | None
    is_force: bool

    @property
    def blocks(self) -> list[str]:
        """The NLP's variable blocks (nc, N) of this variable: its name, or ``name_j`` per entry.
        One block per entry keeps the planar model's edge forces as the two blocks λ⁺, λ⁻ that
        they always were (Ipopt's path, hence which local optimum it finds, depends on the order)."""
        return [self.name] if self.rows == 1 else [f"{self.name}_{j}" for j in range(self.rows)]


@dataclass(frozen=True)
class Pair:
    """A complementarity pair 0 ≤ G ⊥ H ≥ 0; H is a decision variable.

    ``units`` names the physical kind of (G, H): 'distance', 'force', 'speed' or 'position',
    from which the transcription picks the scales of the slack and of the relaxation.
    """

    label: str
    G: Any
    H: Any
    units: tuple[str, str]


class FrictionModel(Protocol):
    """A friction model: every member that the transcription, the checks, the replay's stepper
    and the mode timeline read (:class:`Cone` is the seed's two). Shapes: d cone edges, m tangent
    directions; every formula takes numpy arrays or CasADi expressions unless it says numeric."""

    name: str

    @property
    def edges(self) -> np.ndarray:
        """E (d, m): edge j of the cone is Σ_a E[j, a] t_a (the stepper's friction rows)."""
        ...

    @property
    def directions(self) -> int:
        """d, the number of cone edges (the rows of ``friction``)."""
        ...

    @property
    def dimension(self) -> int:
        """m, the number of tangent directions (the rows of a contact's slip and tangent force)."""
        ...

    @property
    def variables(self) -> tuple[Variable, ...]:
        """A contact's variables per interval; ``normal`` and ``friction`` among them."""
        ...

    @property
    def modes(self) -> tuple[str, ...]:
        """The modes :meth:`slide_modes` gives a contact of this model, with open."""
        ...

    def basis(self, normal: Any, hint: Any) -> list[Any]:
        """The m unit tangents (3,) at a contact with unit ``normal`` (3,) and tangent ``hint`` (3,)."""
        ...

    def slip(self, normal: Any, hint: Any, rel_velocity: Any) -> list[Any]:
        """s (m,), m/s: the relative velocity (3,) in the tangent basis."""
        ...

    def tangential(self, friction: Any) -> list[Any]:
        """f_t (m,), N: the ``friction`` variable (d,) (or (d, K) numeric) in tangent coordinates."""
        ...

    def force(self, normal: Any, hint: Any, x: dict[str, Any]) -> Any:
        """f (3,), N: the force on the contact's link from its variables ``x``."""
        ...

    def pairs(self, slip: list[Any], x: dict[str, Any], mu: float, gap: Any) -> list[Pair]:
        """The contact's complementarity pairs from its slip (m,), variables, μ and the condition's gap G."""
        ...

    def slide_modes(self, slip: np.ndarray, tol: float) -> np.ndarray:
        """Numeric: the mode (K,) of each closed step from its slip (m, K), m/s; stick below ``tol``."""
        ...


@dataclass(frozen=True)
class Cone:
    """Coulomb friction with a polyhedral cone; see the module docstring.

    ``edges``: E (d, m). ``planar``: the basis is t = ŷ × n (m = 1), else (t₁, t₂) from the hint.
    """

    name: str
    edges: np.ndarray
    planar: bool

    @property
    def directions(self) -> int:
        """d, the number of cone edges."""
        return self.edges.shape[0]

    @property
    def dimension(self) -> int:
        """m, the number of tangent directions."""
        return self.edges.shape[1]

    @property
    def variables(self) -> tuple[Variable, ...]:
        return (
            Variable("normal", 1, 0.0, float("inf"), True),
            Variable("friction", self.directions, 0.0, float("inf"), True),
            Variable("slip_speed", 1, 0.0, None, False),
        )

    @property
    def modes(self) -> tuple[str, ...]:
        """The modes :func:`slide_modes` gives a contact of this model, with open."""
        return ("open", "stick", "slide+", "slide-") if self.planar else ("open", "stick", "slide")

    def basis(self, normal: Any, hint: Any) -> list[Any]:
        """The m unit tangents (3,) at a contact with unit ``normal`` (3,) and tangent ``hint`` (3,)."""
        if self.planar:
            return [cross(Y_AXIS, normal)]
        t1 = normalize(hint - dot(hint, normal) * normal)
        return [t1, cross(normal, t1)]

    def slip(self, normal: Any, hint: Any, rel_velocity: Any) -> list[Any]:
        """s (m,): the relative velocity's tangential coordinates, m/s."""
        return [dot(t, rel_velocity) for t in self.basis(normal, hint)]

    def tangential(self, friction: Any) -> list[Any]:
        """f_t = Eᵀ β (m,), N: the edge forces β (d,) (or (d, K) numeric) in tangent coordinates."""
        rows = [row(friction, j) for j in range(self.directions)]
        return [combine(self.edges[:, a], rows) for a in range(self.dimension)]

    def force(self, normal: Any, hint: Any, x: dict[str, Any]) -> Any:
        """f (3,), N: the force on the contact's link."""
        f_t = self.tangential(x["friction"])
        return x["normal"] * normal + combine(np.ones(self.dimension), [f * t for f, t in zip(f_t, self.basis(normal, hint))])

    def pairs(self, slip: list[Any], x: dict[str, Any], mu: float, gap: Any) -> list[Pair]:
        """The contact's pairs from its slip coordinates s (m,), its variables and the condition's gap G."""
        beta, gamma = x["friction"], x["slip_speed"]
        cone = mu * x["normal"]
        for j in range(self.directions):
            cone = cone - row(beta, j)
        out = [
            Pair("gap", gap, x["normal"], ("distance", "force")),
            Pair("cone", cone, gamma, ("force", "speed")),
        ]
        labels = ("slide_pos", "slide_neg") if self.planar else [f"slide_{j}" for j in range(self.directions)]
        for j, label in enumerate(labels):
            out.append(Pair(label, gamma + combine(self.edges[j], slip), row(beta, j), ("speed", "force")))
        return out

    def slide_modes(self, slip: np.ndarray, tol: float) -> np.ndarray:
        """The mode (K,) of each closed step from its slip s (m, K), m/s: stick, or (planar)
        slide+ along +t and slide- along −t, or (polyhedral) slide."""
        if self.planar:
            s = slip[0]
            return np.where(s > tol, "slide+", np.where(s < -tol, "slide-", "stick"))
        return np.where(np.linalg.norm(slip, axis=0) > tol, "slide", "stick")


def polyhedral(directions: int) -> Cone:
    """The inscribed pyramid with ``directions`` edges (eqs. 30–34)."""
    theta = 2.0 * np.pi * np.arange(directions) / directions
    edges = np.column_stack([np.cos(theta), np.sin(theta)])
    edges[np.abs(edges) < 1e-15] = 0.0  # exact zeros keep the rows sparse
    return Cone("polyhedral", edges, planar=False)


PLANAR = Cone("planar", np.array([[1.0], [-1.0]]), planar=True)
DEFAULT_DIRECTIONS = 4


def _planar(directions: int | None) -> Cone:
    if directions is not None:
        raise ValueError("the planar model has its two edges ±t in the x–z plane; directions applies to model: polyhedral")
    return PLANAR


# name → the model for a number of directions (None: the model's own; ValueError: it takes none)
FRICTION_MODELS: Registry[Callable[[int | None], FrictionModel]] = Registry("friction model")
FRICTION_MODELS.register("planar")(_planar)
FRICTION_MODELS.register("polyhedral")(lambda directions: polyhedral(directions or DEFAULT_DIRECTIONS))


def model_of(name: str, directions: int | None) -> FrictionModel:
    """The friction model ``name`` with ``directions`` edges; KeyError with the known names,
    ValueError where the model takes no ``directions``."""
    return FRICTION_MODELS.get(name)(directions)
