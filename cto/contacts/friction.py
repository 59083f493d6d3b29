"""Friction models by name: the contact-force variables and complementarity pairs of a contact.

``planar`` is eqs. (8)–(16): normal force λ_z, tangential force split λ⁺ − λ⁻ along the
in-plane tangent t = ŷ × n, and the sliding-speed slack γ. The 3D polyhedral cone
(eqs. 30–34) is another model with d tangent directions; the transcription does not change.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import casadi as ca
import numpy as np

from cto.contacts.base import ContactFrame
from cto.registry import Registry

Y_AXIS = ca.DM([0.0, 1.0, 0.0])


@dataclass(frozen=True)
class Variable:
    """A per-contact decision variable: name, bounds, and whether its scale is a force."""

    name: str
    lower: float
    upper: float | None  # None: the model's max sliding speed
    is_force: bool


@dataclass(frozen=True)
class Pair:
    """A complementarity pair 0 ≤ G ⊥ H ≥ 0; H is a decision variable.

    ``units`` names the physical kind of (G, H): 'distance', 'force', 'speed' or 'position',
    from which the transcription picks the scales of the slack and of the relaxation.
    """

    label: str
    G: ca.SX
    H: ca.SX
    units: tuple[str, str]


class FrictionModel(Protocol):
    variables: tuple[Variable, ...]

    def numeric_pairs(
        self, gap: np.ndarray, psi: np.ndarray, mu: float, x: dict[str, np.ndarray]
    ) -> list[tuple[np.ndarray, np.ndarray]]: ...

    def force(self, frame: ContactFrame, x: dict[str, ca.SX]) -> ca.SX: ...

    def tangential(self, frame: ContactFrame, x: dict[str, ca.SX]) -> ca.SX: ...

    def slip(self, frame: ContactFrame) -> ca.SX: ...

    def pairs(self, frame: ContactFrame, x: dict[str, ca.SX], mu: float, gap: ca.SX) -> list[Pair]: ...


FRICTION_MODELS: Registry[FrictionModel] = Registry("friction model")


@dataclass(frozen=True)
class Planar:
    """Planar Coulomb friction in the x–z plane, eqs. (8)–(16)."""

    variables: tuple[Variable, ...] = (
        Variable("normal", 0.0, float("inf"), True),
        Variable("tangent_pos", 0.0, float("inf"), True),
        Variable("tangent_neg", 0.0, float("inf"), True),
        Variable("slip_speed", 0.0, None, False),
    )

    @staticmethod
    def tangent(frame: ContactFrame) -> ca.SX:
        return ca.cross(Y_AXIS, frame.normal)

    def slip(self, frame: ContactFrame) -> ca.SX:
        """ψ: relative tangential velocity (m/s)."""
        return ca.dot(self.tangent(frame), frame.rel_velocity)

    def tangential(self, frame: ContactFrame, x: dict[str, ca.SX]) -> ca.SX:
        return x["tangent_pos"] - x["tangent_neg"]

    def force(self, frame: ContactFrame, x: dict[str, ca.SX]) -> ca.SX:
        return x["normal"] * frame.normal + self.tangential(frame, x) * self.tangent(frame)

    def pairs(self, frame: ContactFrame, x: dict[str, ca.SX], mu: float, gap: ca.SX) -> list[Pair]:
        """``gap``: G of the normal pair, from the contact condition (φ(q_k) in the seed)."""
        psi = self.slip(frame)
        gamma = x["slip_speed"]
        return [
            Pair("gap", gap, x["normal"], ("distance", "force")),  # (8), (13)
            Pair("cone", mu * x["normal"] - x["tangent_pos"] - x["tangent_neg"], gamma, ("force", "speed")),  # (10), (14)
            Pair("slide_pos", gamma + psi, x["tangent_pos"], ("speed", "force")),  # (11), (15)
            Pair("slide_neg", gamma - psi, x["tangent_neg"], ("speed", "force")),  # (12), (16)
        ]


    def numeric_pairs(
        self, gap: np.ndarray, psi: np.ndarray, mu: float, x: dict[str, np.ndarray]
    ) -> list[tuple[np.ndarray, np.ndarray]]:
        """The same pairs from numbers, written again in numpy for :mod:`cto.verify`."""
        lp, lm, gamma = x["tangent_pos"], x["tangent_neg"], x["slip_speed"]
        return [
            (gap, x["normal"]),
            (mu * x["normal"] - lp - lm, gamma),
            (gamma + psi, lp),
            (gamma - psi, lm),
        ]


FRICTION_MODELS.register("planar")(Planar())
