"""Normal contact conditions by name: the gap G in 0 ≤ G ⊥ λ_n ≥ 0, and the generalized
direction j̄ through which λ_n enters eq. (7).

Per contact and interval k (ending at knot k): Δ = h_k w_k is the step's displacement in
velocity space (w_k the integrator's step velocity, so q_k = q_{k−1} ⊕ Δ), φ_k = φ(q_k), and
J_n(q) = ∂φ/∂q = nᵀ J_rel (1, nv). The work of the normal force over the step is
W_n = λ_n j̄·Δ (J), and with r = φ_k − φ_{k−1} − J_n(q_k) Δ = −½ Δᵀ∇²φ Δ + O(|Δ|³):

``position`` (the seed's eqs. 8, 13): G = φ_k, j̄ = J_n(q_k).
    W_n = λ (φ_k − φ_{k−1}) − λ r: at φ_k λ = 0, W_n = −λ φ_{k−1} − λ r, and −λ r > 0 whenever a
    loaded point turns towards the surface (a pivoting foot, a tipping box): the floor works.
``velocity`` (Stewart–Trinkle, Anitescu–Potra): G = φ_{k−1} + J_n(q_k) Δ, j̄ = J_n(q_k).
    W_n = λ G − λ φ_{k−1} ≤ λ G (≤ ε per pair): no work while φ_{k−1} ≥ 0. The knots are not
    held out of the surface: a loaded, turning point ends the step at φ_k = r (it sinks by
    the curvature term), and pushing back out of that penetration next step brings λ |r| in.
``discrete_gradient``: G = φ_k, and j̄ = J_n(q_m) + c (W Δ)ᵀ, with q_m = q_{k−1} ⊕ Δ/2,
    c = (φ_k − φ_{k−1} − J_n(q_m) Δ) / (Δᵀ W Δ + δ²), W = diag(1 on the joints that move the
    contact's link or the surface's link). Then j̄ Δ = φ_k − φ_{k−1} − ρ, ρ = δ² c (a
    Gonzalez-type discrete gradient; the midpoint makes the numerator O(|Δ|³), so c → 0 and
    the NLP stays smooth as Δ → 0), and W_n = λ φ_k − λ φ_{k−1} − λ ρ ≤ λ φ_k: no positive work
    beyond the relaxation, the knots never penetrate, loaded rotation is free. |ρ| ≤ κ₃ δ³ with
    κ₃ the third derivative of φ along Δ; with δ = DELTA it is below 1e-12 J for every shipped robot.

The same functions evaluate symbolic (CasADi) and numeric (numpy) steps, so the solver's rows
and :mod:`cto.verify`/:mod:`cto.energy` apply one definition.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from cto.arraymath import dot
from cto.registry import Registry

DELTA = 1e-6  # regularisation δ of the discrete gradient (units of Δ: m or rad)


@dataclass(frozen=True)
class NormalStep:
    """One contact over one interval. Scalars or (nv,) vectors, all CasADi or all numpy.

    phi_prev, phi: φ(q_{k−1}), φ(q_k) (m). jn: J_n(q_k) (nv,). jn_mid: J_n(q_m) (nv,), or None
    for conditions that do not need it. delta: Δ (nv,). mask: W's diagonal (nv,) of 0/1.
    """

    phi_prev: Any
    phi: Any
    jn: Any
    jn_mid: Any
    delta: Any
    mask: np.ndarray


class Condition(Protocol):
    """A normal contact condition: the gap G and the direction j̄ of one NormalStep."""

    name: str
    needs_midpoint: bool

    def gap(self, s: NormalStep) -> Any: ...

    def direction(self, s: NormalStep) -> Any: ...


@dataclass(frozen=True)
class Position:
    name: str = "position"
    needs_midpoint: bool = False

    def gap(self, s: NormalStep) -> Any:
        return s.phi

    def direction(self, s: NormalStep) -> Any:
        return s.jn


@dataclass(frozen=True)
class Velocity:
    name: str = "velocity"
    needs_midpoint: bool = False

    def gap(self, s: NormalStep) -> Any:
        return s.phi_prev + dot(s.jn, s.delta)

    def direction(self, s: NormalStep) -> Any:
        return s.jn


@dataclass(frozen=True)
class DiscreteGradient:
    name: str = "discrete_gradient"
    needs_midpoint: bool = True

    def gap(self, s: NormalStep) -> Any:
        return s.phi

    def direction(self, s: NormalStep) -> Any:
        w_delta = s.mask * s.delta
        c = (s.phi - s.phi_prev - dot(s.jn_mid, s.delta)) / (dot(w_delta, s.delta) + DELTA**2)
        return s.jn_mid + c * w_delta


CONDITIONS: Registry[Condition] = Registry("contact condition")
CONDITIONS.register("position")(Position())
CONDITIONS.register("velocity")(Velocity())
CONDITIONS.register("discrete_gradient")(DiscreteGradient())
