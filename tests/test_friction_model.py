"""The FrictionModel protocol is all the code asks of a friction model: a model written from the
protocol alone (no :class:`cto.friction.Cone`) plans, checks, replays, draws and reads back."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from cto.arraymath import cross, dot, row
from cto.friction import FRICTION_MODELS, PLANAR, FrictionModel, Pair, Variable
from cto.io import read_record, write_record
from cto.pipeline import plan
from cto.sim.replay import replay

ROOT = Path(__file__).resolve().parent.parent
Y = np.array([0.0, 1.0, 0.0])


class TwoEdges:
    """Planar Coulomb friction written out by hand: t = ŷ × n, the edge forces (λ⁺, λ⁻) along ±t."""

    name = "two_edges"
    edges = np.array([[1.0], [-1.0]])
    directions = 2
    dimension = 1
    modes = ("open", "stick", "slide+", "slide-")
    variables = (
        Variable("normal", 1, 0.0, float("inf"), True),
        Variable("friction", 2, 0.0, float("inf"), True),
        Variable("slip_speed", 1, 0.0, None, False),
    )

    def basis(self, normal: Any, hint: Any) -> list[Any]:
        return [cross(Y, normal)]

    def slip(self, normal: Any, hint: Any, rel_velocity: Any) -> list[Any]:
        return [dot(cross(Y, normal), rel_velocity)]

    def tangential(self, friction: Any) -> list[Any]:
        return [row(friction, 0) - row(friction, 1)]

    def force(self, normal: Any, hint: Any, x: dict[str, Any]) -> Any:
        return x["normal"] * normal + self.tangential(x["friction"])[0] * cross(Y, normal)

    def pairs(self, slip: list[Any], x: dict[str, Any], mu: float, gap: Any) -> list[Pair]:
        plus, minus, gamma = row(x["friction"], 0), row(x["friction"], 1), x["slip_speed"]
        return [
            Pair("gap", gap, x["normal"], ("distance", "force")),
            Pair("cone", mu * x["normal"] - plus - minus, gamma, ("force", "speed")),
            Pair("slide_pos", gamma + slip[0], plus, ("speed", "force")),
            Pair("slide_neg", gamma - slip[0], minus, ("speed", "force")),
        ]

    def slide_modes(self, slip: np.ndarray, tol: float) -> np.ndarray:
        return np.select([slip[0] > tol, slip[0] < -tol], ["slide+", "slide-"], "stick")


def test_the_hand_written_model_answers_as_the_planar_cone() -> None:
    model: FrictionModel = TwoEdges()
    rng = np.random.default_rng(0)
    normal = np.array([0.3, 0.0, 0.95]) / np.linalg.norm([0.3, 0.0, 0.95])
    v, x = rng.normal(size=3), {"normal": 2.0, "friction": rng.uniform(0, 1, 2), "slip_speed": 0.4}
    assert model.slip(normal, None, v) == pytest.approx(PLANAR.slip(normal, None, v))
    assert model.force(normal, None, x) == pytest.approx(PLANAR.force(normal, None, x))
    ours, theirs = model.pairs([0.2], x, 0.5, 0.01), PLANAR.pairs([0.2], x, 0.5, 0.01)
    assert [(p.label, float(p.G), float(p.H)) for p in ours] == [(p.label, float(p.G), float(p.H)) for p in theirs]
    slips = np.array([[0.1, -0.1, 1e-6]])
    assert list(model.slide_modes(slips, 1e-4)) == list(PLANAR.slide_modes(slips, 1e-4))


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_a_model_of_the_protocol_alone_plans_end_to_end(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The brick pushed across the floor under ``friction: {model: two_edges}``: solved, the
    same stick → slide → stick plan as the planar cone, replayed, written and read back."""
    monkeypatch.setitem(FRICTION_MODELS._items, "two_edges", lambda directions: TwoEdges())
    text = (ROOT / "problems/brick.yaml").read_text().replace("../robots/brick.urdf", str(ROOT / "robots/brick.urdf"))
    (tmp_path / "brick.yaml").write_text(text + "friction: {model: two_edges}\n")
    ours, theirs = plan(tmp_path / "brick.yaml"), plan(ROOT / "problems/brick.yaml")
    assert isinstance(ours.problem.friction, TwoEdges)
    assert ours.result.status == "solved", ours.result.residuals
    assert ours.result.objective == pytest.approx(theirs.result.objective, rel=1e-6)
    assert ours.timeline.contacts == theirs.timeline.contacts
    assert "slide+" in ours.timeline.contacts["bottom_left"]
    assert replay(ours.problem, ours.result).check().consistent
    write_record(tmp_path / "brick.mcap", ours.record(), model=ours.problem)
    assert read_record(tmp_path / "brick.mcap").timeline.contacts == ours.timeline.contacts
