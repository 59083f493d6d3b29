"""Loop closures: a planar four-bar linkage (robots/four_bar.urdf, a tree of three pins; the
problem's loop_closure holds the coupler's far end to the rocker's far end in x and z) swinging
under gravity from rest, with no input.

Hand kinematics, independent of pinocchio and of cto: a pin turning by θ about +y carries its
link's +x axis to e(θ) = (cos θ, −sin θ) in (x, z). With O2 = (0, 0), O4 = (d, 0), the crank
tip A = a e(θ₂), the coupler end B = A + b e(θ₂ + θ₃) and the rocker end C = O4 + c e(θ₄),
closing the loop is B = C: given the crank angle, B is an intersection of the circles (A, b) and
(O4, c), one of two branches. So the mechanism has one degree of freedom (mobility 3 − 2 = 1),
and every knot's θ₃, θ₄ follow from its θ₂.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from conftest import ROBOTS

from cto.errors import SpecError
from cto.passive.terms import closure_residual, closures
from cto.physical import replay_ratios
from cto.pipeline import Plan
from cto.problem import load
from cto.sim.replay import replay
from cto.pinocchio_model import PinocchioModel
from cto.verify import TOLERANCE, verify

D, A_LEN, B_LEN, C_LEN = 0.4, 0.1, 0.35, 0.3  # m, robots/four_bar.urdf
THETA2_0 = 1.2  # rad: the crank's start, below the ground line


def e(theta: float) -> np.ndarray:
    return np.array([math.cos(theta), -math.sin(theta)])


def assembly(theta2: float, near: np.ndarray | None = None) -> tuple[float, float, np.ndarray]:
    """(θ₃, θ₄, B) closing the loop at crank angle θ₂: B the intersection of the circles (A, b)
    and (O4, c) nearest ``near`` (default: the one above the line from A to O4)."""
    A, O4 = A_LEN * e(theta2), np.array([D, 0.0])
    dist = float(np.linalg.norm(O4 - A))
    along = (B_LEN**2 - C_LEN**2 + dist**2) / (2 * dist)
    across = math.sqrt(B_LEN**2 - along**2)
    u = (O4 - A) / dist
    n = np.array([-u[1], u[0]])
    candidates = [A + along * u + across * n, A + along * u - across * n]
    B = max(candidates, key=lambda p: p[1]) if near is None else min(candidates, key=lambda p: np.linalg.norm(p - near))
    phi3 = math.atan2(-(B[1] - A[1]), B[0] - A[0])
    theta4 = math.atan2(-B[1], B[0] - D)
    return phi3 - theta2, theta4, B


def four_bar(h: float, steps: int, integrator: str, axes: tuple[str, ...] = ("x", "z")) -> dict[str, Any]:
    theta3, theta4, _ = assembly(THETA2_0)
    closure = {"kind": "loop_closure", "name": "pin", "a": {"link": "coupler", "point": [B_LEN, 0.0, 0.0]},
               "b": {"link": "rocker", "point": [C_LEN, 0.0, 0.0]}, "axes": list(axes)}
    return {
        "name": "four_bar",
        "robot": {"urdf": str(ROBOTS / "four_bar.urdf")},
        "environment": {"gravity": [0.0, 0.0, -9.81]},
        "joint_limits": {"source": "off"},
        "horizon": {"steps": steps, "time_step": {"kind": "fixed", "h": h}},
        "dynamics": {"integrator": integrator},
        "initial": {"q": {"crank_joint": THETA2_0, "coupler_joint": theta3, "rocker_joint": theta4},
                    "v": {"crank_joint": 0.0, "coupler_joint": 0.0, "rocker_joint": 0.0}},
        "passive": [closure],
    }


@pytest.mark.parametrize("integrator", ["midpoint", "backward_euler"])
def test_four_bar_stays_closed_and_moves_with_one_degree_of_freedom(plans: Callable[..., Plan], integrator: str) -> None:
    """At every knot the coupler's end is on the rocker's (verify: ≤ 1e-10 m), and θ₃, θ₄ are the
    hand assembly of the knot's θ₂ on the start's branch (1e-8 rad): the plan moves along the
    linkage's one degree of freedom, and it does move (the crank swings by more than 0.5 rad)."""
    r = plans(f"fb_{integrator}", four_bar(0.005, 100, integrator)).result
    assert r.status == "solved", (r.residuals, r.verdict)
    assert r.residuals.dynamics <= 1e-10
    theta2, theta3, theta4 = r.q
    assert np.ptp(theta2) > 0.5
    near = None
    for k in range(r.N + 1):
        t3, t4, near = assembly(float(theta2[k]), near)
        assert abs(math.remainder(theta3[k] - t3, 2 * math.pi)) <= 1e-8
        assert abs(math.remainder(theta4[k] - t4, 2 * math.pi)) <= 1e-8


def test_four_bar_closure_has_rank_two_and_its_force_is_the_pin_load(plans: Callable[..., Plan]) -> None:
    """The two closure rows are independent along the motion (σ_min of G ≥ 0.05 m), so the three
    pins keep 3 − 2 = 1 degree of freedom; the pin carries load, and verify sees it: the same plan
    with the pin force zeroed has an eq. (7) residual a thousand times the tolerance."""
    p = plans("fb_midpoint", four_bar(0.005, 100, "midpoint"))
    r = p.result
    m = PinocchioModel(p.problem)
    for k in range(0, r.N + 1, 10):
        G, g = closures(m, p.problem, r.q[:, k])
        sigma = np.linalg.svd(G, compute_uv=False)
        assert G.shape == (2, 3) and sigma[-1] >= 0.05 and np.max(np.abs(g)) <= 1e-10
    force = r.extras["pin.force"]
    assert np.max(np.abs(force)) > 0.5  # newtons: the pin carries load
    free = dict(r.extras) | {"pin.force": np.zeros_like(force)}
    unloaded = type(r)(**{**r.__dict__, "extras": free})
    assert verify(p.problem, unloaded, 0.0).dynamics >= 1e3 * TOLERANCE


@pytest.mark.slow
def test_four_bar_energy_and_replay(plans: Callable[..., Plan]) -> None:
    """Midpoint: KE + PE is kept to the scheme's order (the pin force's discrete work is in the
    rest, ≤ 1 % of the energy that flows). Backward Euler: the replay's stepper keeps
    G v⁺ = −g/h − h ½ vᵀ∇²g v with the projected inverse mass, so one step from a knot leaves the
    loop open by O(h³) only (8 times less per halving of h, ± 25 %), and its open-loop rollout
    stays closed within 1e-5 m; the velocities differ from the plan's by the O(h²) of two
    first-order schemes (the crank whirls at 9 rad/s): the verdict's ratio halves with h."""
    mid = plans("fb_midpoint", four_bar(0.005, 100, "midpoint")).result
    assert abs(mid.energy.discretisation) <= 0.01 * mid.energy.throughput
    ratios, opened = [], []
    for h, steps in ((0.005, 100), (0.0025, 200)):
        p = plans(f"fb_be_{steps}", four_bar(h, steps, "backward_euler"))
        r = p.result
        assert r.status == "solved", (r.residuals, r.verdict)
        ratios.append(max(replay_ratios(p.problem, r)))
        run = replay(p.problem, r)
        m = PinocchioModel(p.problem)
        opened.append(closure_residual(m, p.problem, run.one_step_q))
        assert run.rollout_steps == r.N and closure_residual(m, p.problem, run.rollout_q) <= 1e-5
    assert ratios[0] <= 0.5 and 1.6 <= ratios[0] / ratios[1] <= 2.5
    assert 6.0 <= opened[0] / opened[1] <= 10.0


@pytest.mark.parametrize(
    ("axes", "message"),
    [(("x", "x"), "an axis is given twice"),
     (("x", "y", "z"), "the y component of p_a − p_b never changes (it is 0 m): leave 'y' out")],
)
def test_closure_axes_that_cannot_hold_are_refused(axes: tuple[str, ...], message: str, tmp_path: Path) -> None:
    path = tmp_path / "p.yaml"
    path.write_text(yaml.safe_dump(four_bar(0.01, 4, "midpoint", axes)))
    with pytest.raises(SpecError) as err:
        load(path)
    assert err.value.key_path == "passive[0].axes" and message in err.value.message
