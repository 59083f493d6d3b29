"""The mode timeline: which contacts are open, sticking or sliding, which joint limits are
active and which clutches engaged at every step, merged into segments."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from cto.friction import FrictionModel
from cto.result import Result



@dataclass(frozen=True)
class ModeLook:
    """Where a mode stands and how it is shown. ``rows``: the timeline rows that have it
    (``contacts``, ``limits``, ``passive``). ``plot``: its colour in the pictures (hex sRGB,
    :mod:`cto.plot`); ``scene``: its RGBA in the 3D scene (:mod:`cto.io.scene`; None: the scene
    does not draw it); ``terminal``: its rich style in the summaries (:mod:`cto.report`; "" plain)."""

    rows: tuple[str, ...]
    plot: str
    scene: tuple[float, float, float, float] | None
    terminal: str


# every mode of every row, in display order: a new mode (a friction model's, a passive kind's) is one line here
MODES: dict[str, ModeLook] = {
    "open": ModeLook(("contacts",), "#e3e3e3", (0.6, 0.6, 0.6, 1.0), "white"),
    "stick": ModeLook(("contacts",), "#2ca02c", (0.2, 0.75, 0.3, 1.0), "green"),
    "slide+": ModeLook(("contacts",), "#ff7f0e", (1.0, 0.55, 0.1, 1.0), "yellow"),
    "slide-": ModeLook(("contacts",), "#a23bb5", (0.7, 0.3, 0.9, 1.0), "magenta"),
    "slide": ModeLook(("contacts",), "#ff7f0e", (1.0, 0.55, 0.1, 1.0), "yellow"),
    "free": ModeLook(("limits", "passive"), "#cfdbe6", None, "white"),
    "lower": ModeLook(("limits",), "#17becf", None, "cyan"),
    "upper": ModeLook(("limits",), "#d62728", None, "red"),
    "engaged": ModeLook(("passive",), "#8c564b", None, ""),
}


def _modes_of(row: str) -> tuple[str, ...]:
    return tuple(name for name, look in MODES.items() if row in look.rows)


CONTACT_MODES = _modes_of("contacts")  # every friction model's (FrictionModel.modes)
LIMIT_MODES = _modes_of("limits")
# a passive element's row (a clutch's, cto.passive.clutch.CLUTCH_MODES: kinds import no checks,
# and reading a result imports no kinds; tests/test_clutch.py checks that the two agree)
PASSIVE_MODES = _modes_of("passive")


@dataclass(frozen=True)
class Tolerances:
    """A contact is closed when φ ≤ gap (m) and its normal force exceeds ``force`` (N): touching
    without force is open. A closed contact slides when its slip speed exceeds ``slip`` (m/s)
    (planar: slide+ or slide- by the sign of t·v). A joint is at a stop
    when within ``limit`` (rad or m) of it."""

    gap: float = 1e-5
    force: float = 1e-6
    slip: float = 1e-4
    limit: float = 1e-5


@dataclass(frozen=True)
class Segment:
    mode: str
    start: float  # s
    end: float  # s
    first_step: int  # interval index 1..N
    last_step: int


@dataclass(frozen=True)
class Timeline:
    """Per-step modes (columns are intervals 1..N) and their segments, by row name."""

    t: np.ndarray  # (N+1,)
    contacts: dict[str, list[str]]
    limits: dict[str, list[str]]
    passive: dict[str, list[str]] = field(default_factory=dict)  # by element name: a clutch's engaged / free

    def rows(self) -> dict[str, list[str]]:
        return {**self.contacts, **self.limits, **self.passive}

    def segments(self) -> dict[str, list[Segment]]:
        return {name: merge(states, self.t) for name, states in self.rows().items()}

    def aggregate(self) -> list[tuple[str, ...]]:
        """The aggregate mode of each step (one state per row)."""
        rows = list(self.rows().values())
        return [tuple(r[k] for r in rows) for k in range(len(self.t) - 1)]

    def distinct_modes(self) -> int:
        return len(set(self.aggregate()))

    def sequence(self, name: str) -> list[str]:
        """The order of modes a row goes through (repeats merged): e.g. stick, slide+, stick."""
        return [s.mode for s in merge(self.rows()[name], self.t)]


def merge(states: list[str], t: np.ndarray) -> list[Segment]:
    """Runs of equal states; step k covers [t[k-1], t[k]]."""
    segments: list[Segment] = []
    start = 0
    for k in range(1, len(states) + 1):
        if k == len(states) or states[k] != states[start]:
            segments.append(Segment(states[start], float(t[start]), float(t[k]), start + 1, k))
            start = k
    return segments


def timeline(
    result: Result, friction: FrictionModel, tol: Tolerances = Tolerances(), passive: dict[str, list[str]] | None = None
) -> Timeline:
    """Classify every step of ``result`` (knot k = 1..N, where interval k's forces act), a closed
    contact's by ``friction`` (the model it was solved with, :meth:`FrictionModel.slide_modes`);
    ``passive``: the passive elements' rows (:func:`cto.passive.terms.modes`)."""
    contacts = {}
    for i, name in enumerate(result.contact_names):
        gap, slip = result.gap[i, 1:], result.slip[i, :, 1:]
        is_open = (gap > tol.gap) | (result.normal_force[i] <= tol.force)
        states = np.where(is_open, "open", friction.slide_modes(slip, tol.slip))
        contacts[name] = [str(s) for s in states]
    limits = {}
    for i, name in enumerate(result.limit_names):
        j = result.joint(name)
        q = result.q[j, 1:]
        lo, hi = result.limit_bounds[i]
        states = np.where(q - lo <= tol.limit, "lower", np.where(hi - q <= tol.limit, "upper", "free"))
        limits[name] = [str(s) for s in states]
    return Timeline(t=result.t, contacts=contacts, limits=limits, passive=dict(passive or {}))

