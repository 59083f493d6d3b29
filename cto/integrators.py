"""Time-stepping schemes of the smooth dynamics in eq. (7), by name.

Every scheme moves the configuration along a step velocity w_k over interval k (ending at knot k),

    q_k = q_{k−1} ⊕ h_k w_k,
    h_k [RNEA(q_e, v_e, (v_k − v_{k−1})/h_k) − B u_k − τ_contact − τ_limits − τ_p(q_e, v_e)] = 0,

and contact and limit forces act through the displacement Δ = h_k w_k (see
:mod:`cto.contacts.conditions`), so a generalized force τ does the work τ·Δ over a step under
every scheme; the passive elements' τ_p (:mod:`cto.passive`) is evaluated where the inverse
dynamics are. Multiplying the momentum row by w_k gives the energy balance of a step,
ΔKE + ΔPE = Σ τ·Δ − D + (discretisation rest), with D = Δvᵀ M(q_e) (w − v̄), v̄ = (v_{k−1} + v_k)/2.

``backward_euler`` (eq. 7): w = v_k, (q_e, v_e) = (q_k, v_k). First order; D = ½ Δvᵀ M Δv ≥ 0
    (it damps, and it is what an inelastic impact dissipates).
``midpoint``: w = v̄, q_e = q_{k−1} ⊕ Δ/2, v_e = v̄. Second order and symmetric; D = 0, so
    smooth motion keeps its energy up to O(h²) and impacts are not damped by the scheme.

``plus`` is q ⊕ dv: :func:`cto.symbolic.integrate` on the symbolic side, a sum on the numeric.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

from cto.registry import Registry

Plus = Callable[[Any, Any], Any]


class Integrator(Protocol):
    """``replayable``: the replay's stepper (:mod:`cto.sim.step`) moves q by h v⁺ as this scheme
    does, so its one-step position and velocity checks apply to the scheme's plans."""

    name: str
    order: int
    replayable: bool

    def step_velocity(self, v_prev: Any, v: Any) -> Any:
        """w_k (nv,)."""
        ...

    def evaluation(self, q_prev: Any, v_prev: Any, q: Any, v: Any, h: Any, plus: Plus) -> tuple[Any, Any]:
        """(q_e, v_e) where eq. (7)'s inverse dynamics are evaluated."""
        ...


@dataclass(frozen=True)
class BackwardEuler:
    name: str = "backward_euler"
    order: int = 1
    replayable: bool = True

    def step_velocity(self, v_prev: Any, v: Any) -> Any:
        return v

    def evaluation(self, q_prev: Any, v_prev: Any, q: Any, v: Any, h: Any, plus: Plus) -> tuple[Any, Any]:
        return q, v


@dataclass(frozen=True)
class Midpoint:
    name: str = "midpoint"
    order: int = 2
    replayable: bool = False

    def step_velocity(self, v_prev: Any, v: Any) -> Any:
        return 0.5 * (v_prev + v)

    def evaluation(self, q_prev: Any, v_prev: Any, q: Any, v: Any, h: Any, plus: Plus) -> tuple[Any, Any]:
        w = self.step_velocity(v_prev, v)
        return plus(q_prev, 0.5 * h * w), w


INTEGRATORS: Registry[Integrator] = Registry("integrator")
INTEGRATORS.register("backward_euler")(BackwardEuler())
INTEGRATORS.register("midpoint")(Midpoint())
