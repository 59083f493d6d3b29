"""Passive elements (joint springs and dampers, linear springs, tendons, the URDF's dampers)
against hand computations.

The problems are passive simulations (no actuators, a fixed initial state, no final state, no
costs): the NLP's only solution is the simulated trajectory, so its knots can be compared with
the closed form of the integrator's own recursion and with the continuous physics. robots/cart.urdf
is a 2 kg cart on a horizontal rail (gravity does no work), robots/two_carts.urdf two carts of
1 kg and 3 kg on parallel rails. Every expected number is derived here from the masses,
stiffnesses, dampings and time steps, never copied from a run.

Linear oscillator x'' = −ω² x − 2ζ x' (ω² = k/m, ζ = c/(2m)), state s = (x, v):
* midpoint rule: s_{k+1} = (I − h A/2)⁻¹ (I + h A/2) s_k, A = [[0, 1], [−ω², −2ζ]], whose
  eigenvalues μ = (1 + h λ/2)/(1 − h λ/2) of λ = −ζ ± i ω_d give log μ / h = λ + h² λ³/12 + O(h⁴):
  the period and the decay rate are the continuous ones up to h² |λ|³/12 (|λ| = ω);
* backward Euler: s_{k+1} = (I − h A)⁻¹ s_k, μ = 1/(1 − h λ): undamped, |μ| = 1/√(1 + h²ω²)
  and arg μ = atan(h ω), so the period is 2π h / atan(h ω) = T (1 + (h ω)²/3 + …).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pytest
import yaml
from conftest import ROBOTS
from mcap.reader import make_reader

from cto.energy import energy_steps
from cto.errors import SpecError
from cto.io import write_record
from cto.io.passive_scene import PASSIVE_TOPIC
from cto.passive import PASSIVE, NumericAt
from cto.passive.element import Closing, Drawing, Element, Guessed, Physics, Stepping, Switching, Unilateral
from cto.passive.symbolic_at import SymbolicAt
from cto.physical import replay_ratios
from cto.pipeline import Plan
from cto.problem import load
from cto.sim.replay import replay
from cto.pinocchio_model import PinocchioModel
from cto.verify import verify

M_CART = 2.0  # robots/cart.urdf
M_A, M_B = 1.0, 3.0  # robots/two_carts.urdf
RAIL_OFFSET = (0.5, 0.1)  # cart_b's rail: 0.5 m further along x, 0.1 m higher


def cart(passive: list[dict[str, Any]], x0: float, v0: float, h: float, steps: int, integrator: str,
         urdf: Path = ROBOTS / "cart.urdf") -> dict[str, Any]:
    return {
        "name": "cart",
        "robot": {"urdf": str(urdf)},
        "environment": {},
        "joint_limits": {"source": "off"},
        "horizon": {"steps": steps, "time_step": {"kind": "fixed", "h": h}},
        "dynamics": {"integrator": integrator},
        "initial": {"q": {"x": x0}, "v": {"x": v0}},
        "passive": passive,
    }


def two_carts(passive: list[dict[str, Any]], h: float, steps: int, integrator: str) -> dict[str, Any]:
    return {
        "name": "two_carts",
        "robot": {"urdf": str(ROBOTS / "two_carts.urdf")},
        "environment": {},
        "joint_limits": {"source": "off"},
        "horizon": {"steps": steps, "time_step": {"kind": "fixed", "h": h}},
        "dynamics": {"integrator": integrator},
        "initial": {"q": {"xa": 0.05, "xb": 0.0}, "v": {"xa": 0.5, "xb": -0.1}},
        "passive": passive,
    }


def fitted_step(x: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The eigenvalues of the linear one-step map Φ that best carries (x_k, v_k) to (x_{k+1}, v_{k+1})."""
    S = np.vstack([x, v])
    Phi = S[:, 1:] @ np.linalg.pinv(S[:, :-1])
    return np.linalg.eigvals(Phi)


def recursion(A: np.ndarray, s0: np.ndarray, h: float, steps: int, integrator: str) -> np.ndarray:
    """The integrator's own recursion of s' = A s from s0: (2, steps + 1)."""
    I = np.eye(2)
    Phi = np.linalg.solve(I - h * A / 2, I + h * A / 2) if integrator == "midpoint" else np.linalg.inv(I - h * A)
    out = [s0]
    for _ in range(steps):
        out.append(Phi @ out[-1])
    return np.array(out).T


# ---------------------------------------------------------------------------------------------
# 1. a spring–mass oscillator: period 2π √(m/k)

K_SPRING, H_SM, N_SM, X0 = 50.0, 0.02, 80, 0.1  # ω = 5 rad/s, h ω = 0.1, 1.27 periods
OMEGA = math.sqrt(K_SPRING / M_CART)
SPRING = [{"kind": "joint_spring", "name": "rail_spring", "joint": "x", "stiffness": K_SPRING, "rest": 0.0}]


@pytest.mark.parametrize("integrator", ["midpoint", "backward_euler"])
def test_spring_mass_follows_the_integrators_recursion(solve: Callable[..., Plan], integrator: str) -> None:
    r = solve(f"sm_{integrator}", cart(SPRING, X0, 0.0, H_SM, N_SM, integrator)).result
    A = np.array([[0.0, 1.0], [-(OMEGA**2), 0.0]])
    hand = recursion(A, np.array([X0, 0.0]), H_SM, N_SM, integrator)
    np.testing.assert_allclose(r.q[0], hand[0], atol=1e-9)
    np.testing.assert_allclose(r.v[0], hand[1], atol=1e-8)
    assert r.residuals.dynamics <= 1e-10


def test_spring_mass_period_is_two_pi_root_m_over_k(solve: Callable[..., Plan]) -> None:
    """Midpoint: the measured period is T (1 + (h ω)²/12) to O((h ω)⁴), T = 2π √(m/k) = 1.2566 s;
    the amplitude is kept (|μ| = 1). A spring of 2k would give T/√2, 29 % off."""
    r = solve("sm_midpoint", cart(SPRING, X0, 0.0, H_SM, N_SM, "midpoint")).result
    mu = fitted_step(r.q[0], r.v[0])
    period = 2 * math.pi * H_SM / float(np.max(np.angle(mu)))
    T = 2 * math.pi * math.sqrt(M_CART / K_SPRING)
    hw2 = (H_SM * OMEGA) ** 2
    assert abs(period / T - 1 - hw2 / 12) <= hw2**2 / 40  # the next term is (h ω)⁴/80 · …
    assert abs(period / T - 1) <= 1.01 * hw2 / 12  # 8.4e-4 of T
    np.testing.assert_allclose(np.abs(mu), 1.0, atol=1e-9)


def test_backward_euler_damps_the_spring_mass_by_its_recursion(solve: Callable[..., Plan]) -> None:
    """Backward Euler: |μ| = 1/√(1 + h²ω²) per step, period 2π h / atan(h ω); the audit books
    the scheme's loss: D_step = ½ m Δv² and the spring's own −½ k Δx² in the rest, exactly."""
    p = solve("sm_backward_euler", cart(SPRING, X0, 0.0, H_SM, N_SM, "backward_euler"))
    r = p.result
    mu = fitted_step(r.q[0], r.v[0])
    hw = H_SM * OMEGA
    np.testing.assert_allclose(np.abs(mu), 1 / math.sqrt(1 + hw**2), rtol=1e-9)
    np.testing.assert_allclose(float(np.max(np.angle(mu))), math.atan(hw), rtol=1e-9)
    s = energy_steps(p.problem, r)
    dx, dv = np.diff(r.q[0]), np.diff(r.v[0])
    np.testing.assert_allclose(s.dissipation, 0.5 * M_CART * dv**2, atol=1e-12)
    np.testing.assert_allclose(s.rest, -0.5 * K_SPRING * dx**2, atol=1e-10)
    np.testing.assert_allclose(s.elastic, 0.5 * K_SPRING * np.diff(r.q[0] ** 2), atol=1e-12)


def test_midpoint_spring_mass_keeps_its_energy_and_the_audit_closes(solve: Callable[..., Plan]) -> None:
    """KE + E_elastic is constant (½ k x₀² = 0.25 J) and ΔKE + ΔE_elastic = 0 per step: the rest is
    round-off, with the elastic energy booked from the hand formula ½ k x²."""
    p = solve("sm_midpoint", cart(SPRING, X0, 0.0, H_SM, N_SM, "midpoint"))
    r = p.result
    total = 0.5 * M_CART * r.v[0] ** 2 + 0.5 * K_SPRING * r.q[0] ** 2
    np.testing.assert_allclose(total, 0.5 * K_SPRING * X0**2, atol=1e-10)
    s = energy_steps(p.problem, r)
    np.testing.assert_allclose(s.elastic, 0.5 * K_SPRING * np.diff(r.q[0] ** 2), atol=1e-12)
    assert np.max(np.abs(s.rest)) <= 1e-10
    assert np.max(np.abs(s.dissipation)) <= 1e-12
    assert abs(r.energy.elastic_change + r.energy.kinetic_change) <= 1e-10


# ---------------------------------------------------------------------------------------------
# 2. a damped oscillator: decay rate c/(2m)

C_DAMP = 1.0  # N s/m: ζ = 0.25 1/s, ω_d = √(ω² − ζ²)
DAMPED = [{"kind": "joint_spring", "joint": "x", "stiffness": K_SPRING, "rest": 0.0, "damping": C_DAMP}]


def test_damped_oscillator_decays_at_c_over_2m(solve: Callable[..., Plan]) -> None:
    """Midpoint: log μ / h = λ + h² λ³/12, so the measured rate and frequency are −ζ and ω_d
    within h² ω³/12 = 4.2e-3 1/s (|λ| = ω). Without the damper the rate would be 0, with 2c −2ζ."""
    p = solve("damped", cart(DAMPED, X0, 0.0, H_SM, N_SM, "midpoint"))
    r = p.result
    zeta = C_DAMP / (2 * M_CART)
    omega_d = math.sqrt(OMEGA**2 - zeta**2)
    lam = np.log(fitted_step(r.q[0], r.v[0])) / H_SM
    tol = 1.01 * H_SM**2 * OMEGA**3 / 12
    assert abs(float(np.mean(lam.real)) + zeta) <= tol
    assert abs(float(np.max(lam.imag)) - omega_d) <= tol
    A = np.array([[0.0, 1.0], [-(OMEGA**2), -2 * zeta]])
    np.testing.assert_allclose(r.q[0], recursion(A, np.array([X0, 0.0]), H_SM, N_SM, "midpoint")[0], atol=1e-9)


def test_damper_loss_closes_the_audit(solve: Callable[..., Plan]) -> None:
    """Per step the damper takes c v̄² h (midpoint: v_e = w = v̄) and that is all the energy lost:
    ΔKE + ΔE_elastic = −D_damping to round-off."""
    p = solve("damped", cart(DAMPED, X0, 0.0, H_SM, N_SM, "midpoint"))
    r = p.result
    s = energy_steps(p.problem, r)
    v_bar = 0.5 * (r.v[0, 1:] + r.v[0, :-1])
    np.testing.assert_allclose(s.damping, C_DAMP * v_bar**2 * H_SM, atol=1e-12)
    np.testing.assert_allclose(s.kinetic + s.elastic, -s.damping, atol=1e-10)
    assert np.max(np.abs(s.rest)) <= 1e-10


# ---------------------------------------------------------------------------------------------
# 3. a linear spring between two moving bodies


K_LINK, C_LINK, REST_LINK = 30.0, 0.0, 0.5
LINK_SPRING = [{
    "kind": "spring", "name": "coupler",
    "a": {"link": "cart_a", "point": [0.0, 0.0, RAIL_OFFSET[1]]}, "b": {"link": "cart_b"},
    "stiffness": K_LINK, "rest_length": REST_LINK, "damping": C_LINK,
}]


def test_spring_between_two_carts_oscillates_at_the_reduced_mass(solve: Callable[..., Plan]) -> None:
    """The points lie on one horizontal line (a on cart_a at the height of cart_b's rail), L =
    0.5 + x_b − x_a: the relative coordinate oscillates at ω_r = √(k/μ), μ = m_a m_b/(m_a + m_b)
    = 0.75 kg, within h² ω_r³/12, and the total momentum stays what it was (internal forces)."""
    h, steps = 0.01, 120
    r = solve("carts_mid", two_carts(LINK_SPRING, h, steps, "midpoint")).result
    momentum = M_A * r.v[0] + M_B * r.v[1]
    np.testing.assert_allclose(momentum, M_A * 0.5 + M_B * -0.1, atol=1e-10)
    rel, rel_v = r.q[1] - r.q[0], r.v[1] - r.v[0]
    omega_r = math.sqrt(K_LINK * (M_A + M_B) / (M_A * M_B))
    lam = np.log(fitted_step(rel, rel_v)) / h
    assert abs(float(np.max(lam.imag)) - omega_r) <= 1.01 * h**2 * omega_r**3 / 12
    assert r.residuals.dynamics <= 1e-10


def test_verify_and_replay_need_the_springs(solve: Callable[..., Plan], tmp_path: Path) -> None:
    """Backward Euler plan with a damped coupler: verify's eq. (7) residual is round-off and the
    LCP replay agrees to round-off (the stepper treats a linear spring implicitly, as backward Euler
    does); the same plan checked against the problem without its spring fails both."""
    damped = [LINK_SPRING[0] | {"damping": 0.4}]
    p = solve("carts_be", two_carts(damped, 0.01, 60, "backward_euler"))
    r = p.result
    assert r.residuals.dynamics <= 1e-12
    position, velocity = replay_ratios(p.problem, r)
    assert max(position, velocity) <= 1e-8
    bare_data = two_carts([], 0.01, 60, "backward_euler")
    bare_path = tmp_path / "bare.yaml"
    bare_path.write_text(yaml.safe_dump(bare_data))
    bare = load(bare_path)
    assert verify(bare, r, 0.0).dynamics >= 1e-3
    assert min(replay_ratios(bare, r)) >= 0.99  # the simulator misses the whole velocity change
    assert not replay(bare, r).check().consistent


def bungee(point: list[float], rpy: list[float], h: float, steps: int, integrator: str) -> dict[str, Any]:
    """robots/free_box.urdf (2 kg) on a floating base hanging from (0, 0, 1) by a spring fixed at
    ``point`` of the box, let go at rest 3 cm above its equilibrium height."""
    return {
        "name": "bungee",
        "robot": {"urdf": str(ROBOTS / "free_box.urdf"), "floating_base": True},
        "environment": {"gravity": [0.0, 0.0, -G]},
        "joint_limits": {"source": "off"},
        "horizon": {"steps": steps, "time_step": {"kind": "fixed", "h": h}},
        "dynamics": {"integrator": integrator},
        "initial": {"q": {"root_joint": {"position": [0.0, 0.0, Z_EQ + 0.03], "rpy": rpy}},
                    "v": {"root_joint": {"linear": [0.0, 0.0, 0.0], "angular": [0.0, 0.0, 0.0]}}},
        "passive": [{"kind": "spring", "name": "bungee", "a": {"link": "box", "point": point},
                     "b": {"point": [0.0, 0.0, 1.0]}, "stiffness": K_BUNGEE, "rest_length": 0.5}],
    }


G, K_BUNGEE, M_BOX = 9.81, 200.0, 2.0
Z_EQ = 1.0 - 0.05 - (0.5 + M_BOX * G / K_BUNGEE)  # the top centre hangs m g / k below the rest length


@pytest.mark.slow
def test_a_free_box_on_a_spring_bobs_at_root_k_over_m_about_its_sag(solve: Callable[..., Plan]) -> None:
    """Hung at its top centre the box only bobs: z − z_eq follows the midpoint recursion of
    ω = √(k/m) = 10 rad/s (fitted within h² ω³/12), about z_eq = 1 − 0.05 − (L₀ + m g/k)."""
    h, steps = 0.01, 80
    r = solve("bungee_mid", bungee([0.0, 0.0, 0.05], [0.0, 0.0, 0.0], h, steps, "midpoint")).result
    z, vz = r.q[r.joint("root_joint.z")], r.v[r.velocity_names.index("root_joint.vz")]
    lam = np.log(fitted_step(z - Z_EQ, vz)) / h
    omega = math.sqrt(K_BUNGEE / M_BOX)
    assert abs(float(np.max(lam.imag)) - omega) <= 1.01 * h**2 * omega**3 / 12
    np.testing.assert_allclose(np.abs(np.exp(lam * h)), 1.0, atol=1e-9)
    assert r.residuals.dynamics <= 1e-10


@pytest.mark.slow
def test_a_tilted_free_box_swinging_on_a_spring_verifies_and_replays(solve: Callable[..., Plan]) -> None:
    """Hung off-centre and tilted the box swings and turns in 3D: verify's residual is round-off,
    the LCP stepper agrees within the O(h²) per step by which two first-order schemes differ on a
    turning body (measured: the verdict's ratio 0.15, 0.075, 0.038 at h = 10, 5, 2.5 ms), and the
    audit closes with backward Euler's rest, a loss."""
    p = solve("bungee_be", bungee([0.1, 0.05, 0.05], [0.2, -0.1, 0.3], 0.005, 80, "backward_euler"))
    r = p.result
    assert r.residuals.dynamics <= 1e-10
    assert np.ptp(r.q[r.joint("root_joint.x")]) > 0.005  # it does swing
    assert replay(p.problem, r).check().consistent
    assert max(replay_ratios(p.problem, r)) <= 0.1
    assert r.energy.discretisation <= 0.0 <= -r.energy.discretisation <= 0.05 * r.energy.throughput


# ---------------------------------------------------------------------------------------------
# 4. a tendon that goes slack

K_TENDON, REST_TENDON, ANCHOR = 200.0, 0.4, -0.3  # ω = 10 rad/s; taut from x = 0.1
TENDON = [{"kind": "tendon", "name": "cable", "a": {"link": "cart"}, "b": {"point": [ANCHOR, 0.0, 0.0]},
           "stiffness": K_TENDON, "rest_length": REST_TENDON}]
H_T, N_T, V0 = 0.005, 120, 1.0  # h ω = 0.05


@pytest.mark.parametrize("integrator", ["midpoint", "backward_euler"])
def test_tendon_pulls_only_when_stretched(solve: Callable[..., Plan], integrator: str) -> None:
    """T = 0 while L(q_e) < L₀ and T = k (L(q_e) − L₀) > 0 while stretched, L = x − (−0.3)."""
    p = solve(f"tendon_{integrator}", cart(TENDON, 0.0, V0, H_T, N_T, integrator))
    r = p.result
    T = r.extras["cable.tension"][0]
    q_eval = 0.5 * (r.q[0, 1:] + r.q[0, :-1]) if integrator == "midpoint" else r.q[0, 1:]
    stretch = q_eval - ANCHOR - REST_TENDON
    slack, taut = stretch < -1e-9, stretch > 1e-9
    assert slack.sum() >= 30 and taut.sum() >= 50  # both happen: slack, a bounce, slack again
    np.testing.assert_allclose(T[slack], 0.0, atol=1e-8)
    np.testing.assert_allclose(T[taut], K_TENDON * stretch[taut], atol=1e-8)
    assert np.all(T[taut] > 0)
    assert r.residuals.dynamics <= 1e-10


def test_tendon_bounce_lasts_half_a_period_and_returns_the_speed(solve: Callable[..., Plan]) -> None:
    """Midpoint: taut for π √(m/k) = 0.314 s (within the two steps where it switches), leaving at
    −v₀: each switching step may err by at most ½ k (h v₀)² of energy (the force at the midpoint is
    0 or k (L − L₀) with |L − L₀| ≤ h v₀/2), so |v_exit²/v₀² − 1| ≤ 2 (h ω)² = 0.005."""
    r = solve("tendon_midpoint", cart(TENDON, 0.0, V0, H_T, N_T, "midpoint")).result
    T = r.extras["cable.tension"][0]
    duration = H_T * np.count_nonzero(T > 0)
    half_period = math.pi * math.sqrt(M_CART / K_TENDON)
    assert abs(duration - half_period) <= 2 * H_T
    assert r.v[0, -1] < 0 and T[-1] == 0.0
    assert abs(r.v[0, -1] ** 2 / V0**2 - 1) <= 2 * (H_T * math.sqrt(K_TENDON / M_CART)) ** 2


def test_tendon_plan_replays_and_its_energy_is_stored(solve: Callable[..., Plan]) -> None:
    """Backward Euler: the replay's LCP stepper, whose tendon is a compliant unilateral row, agrees
    at every step, the two where the cable switches included, and its open-loop rollout lands on
    the plan; the audit stores ½ k max(0, L − L₀)² at every knot."""
    p = solve("tendon_backward_euler", cart(TENDON, 0.0, V0, H_T, N_T, "backward_euler"))
    r = p.result
    check = replay(p.problem, r).check()
    assert check.consistent and max(check.max_position_ratio, check.max_velocity_ratio) <= 1e-9
    assert check.rollout_position <= 1e-9 and check.rollout_steps == N_T
    s = energy_steps(p.problem, r)
    stored = 0.5 * K_TENDON * np.maximum(0.0, r.q[0] - ANCHOR - REST_TENDON) ** 2
    np.testing.assert_allclose(s.elastic, np.diff(stored), atol=1e-12)
    assert np.max(stored) > 0.5 * 0.5 * M_CART * V0**2  # most of the kinetic energy went into the cable


# ---------------------------------------------------------------------------------------------
# 5. gravity, a curved path and every kind at once: the audit closes to the scheme's order


def pendulum(h: float, steps: int) -> dict[str, Any]:
    return {
        "name": "sprung_pendulum",
        "robot": {"urdf": str(ROBOTS / "double_pendulum.urdf")},
        "environment": {},
        "joint_limits": {"source": "off"},
        "horizon": {"steps": steps, "time_step": {"kind": "fixed", "h": h}},
        "dynamics": {"integrator": "midpoint"},
        "initial": {"q": {"shoulder": 0.6, "elbow": -0.4}, "v": {"shoulder": 0.0, "elbow": 0.0}},
        "passive": [
            {"kind": "joint_spring", "joint": "elbow", "stiffness": 4.0, "rest": 0.2, "damping": 0.05},
            {"kind": "spring", "a": {"link": "tip"}, "b": {"point": [0.6, 0.0, -0.6]}, "stiffness": 20.0,
             "rest_length": 0.3, "damping": 0.2},
            {"kind": "tendon", "a": {"link": "upper", "point": [0.0, 0.0, -0.25]}, "b": {"point": [-0.5, 0.0, 0.0]},
             "stiffness": 80.0, "rest_length": 0.6},
        ],
    }


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_audit_closes_to_second_order_with_gravity_and_every_kind(solve: Callable[..., Plan]) -> None:
    """Midpoint, 1 s: the rest ΔKE + ΔPE + ΔE_el − W + D is O(h²) over the horizon (O(h³) per
    step, the switching steps of the tendon aside): halving h quarters it (ratio 4 ± 1.5), and it is
    small against the energy that flows (≤ 1 % of the throughput at h = 0.02 s)."""
    rests = []
    for h, steps in ((0.02, 50), (0.01, 100)):
        r = solve(f"pendulum_{steps}", pendulum(h, steps)).result
        assert r.residuals.dynamics <= 1e-9
        assert r.energy.passive_damping > 0
        rests.append(abs(r.energy.discretisation))
        assert rests[-1] <= 0.01 * r.energy.throughput
    assert 2.5 <= rests[0] / rests[1] <= 5.5


# ---------------------------------------------------------------------------------------------
# 6. every registered kind: the planner's CasADi terms are verify's numbers, E's gradient is the
#    elastic force, a damper never adds energy


def _element(kind: str, robot_urdf: Path, tmp_path: Path) -> tuple[Any, Any] | None:
    entry = PASSIVE.get(kind).example
    robot_spec = {"urdf": str(robot_urdf), "floating_base": robot_urdf.name == "free_box.urdf"}
    data = {
        "name": "contract", "robot": robot_spec, "environment": {}, "joint_limits": {"source": "off"},
        "horizon": {"steps": 2, "time_step": {"kind": "fixed", "h": 0.01}}, "passive": [],
    }
    path = tmp_path / "contract.yaml"
    path.write_text(yaml.safe_dump(data))
    robot = load(path).robot
    params = None if entry is None else entry(robot)
    if params is None:
        return None
    data["passive"] = [{"kind": kind, **params}]
    path.write_text(yaml.safe_dump(data))
    problem = load(path)
    return (problem, problem.passive) if problem.passive else None


def protocol_members(protocol: type) -> set[str]:
    """The attributes and methods a Protocol class asks for, its bases' included."""
    return {
        name for klass in protocol.__mro__ if klass.__dict__.get("_is_protocol")
        for name in (*klass.__dict__.get("__annotations__", {}), *(n for n, v in vars(klass).items() if callable(v)))
        if not name.startswith("_")
    }


STEPPER_PROTOCOLS = {"applied": (), "unilateral": (Unilateral,), "bilateral": (Closing,)}


def test_the_element_protocol_is_its_concerns() -> None:
    assert protocol_members(Element) == protocol_members(Physics) | protocol_members(Switching) | protocol_members(
        Stepping
    ) | protocol_members(Drawing) | protocol_members(Guessed)
    assert {"forces", "anchors", "colour", "switches", "law", "guesses"} <= protocol_members(Element)
    assert {"lcp_row", "closure", "linear"}.isdisjoint(protocol_members(Element))


@pytest.mark.parametrize("kind", PASSIVE.names())
@pytest.mark.parametrize("urdf", ["double_pendulum.urdf", "two_carts.urdf", "free_box.urdf"])
def test_every_kind_has_every_member_of_its_protocols(kind: str, urdf: str, tmp_path: Path) -> None:
    """An element answers all of :class:`Element`, and a unilateral or bilateral one the members
    its stepper reads too (the stepper, the closure rows and the scene call them by name)."""
    built = _element(kind, ROBOTS / urdf, tmp_path)
    if built is None:
        pytest.skip(f"{kind} has no example on {urdf} (it adds nothing there)")
    for e in built[1]:
        protocols = (Element, *STEPPER_PROTOCOLS[e.stepper])
        missing = {name for p in protocols for name in protocol_members(p) if not hasattr(e, name)}
        assert not missing, f"{e.name} ({e.kind}) lacks {sorted(missing)}"
        assert len(e.colour) == 4 and all(0.0 <= c <= 1.0 for c in e.colour)


@pytest.mark.parametrize("kind", PASSIVE.names())
@pytest.mark.parametrize("urdf", ["double_pendulum.urdf", "two_carts.urdf", "free_box.urdf"])
def test_every_kind_symbolic_equals_numeric_and_derives_from_its_energy(kind: str, urdf: str, tmp_path: Path) -> None:
    built = _element(kind, ROBOTS / urdf, tmp_path)
    if built is None:
        pytest.skip(f"{kind} has no example on {urdf} (it adds nothing there)")
    problem, elements = built
    robot = problem.robot
    m = PinocchioModel(problem)
    rng = np.random.default_rng(7)
    q_s, v_s = ca.SX.sym("q", robot.nq), ca.SX.sym("v", robot.nv)
    sym_at = SymbolicAt(robot, q_s, v_s)
    for e in elements:
        x_s = {var.name: ca.SX.sym(var.name, var.rows) for var in e.variables}
        f = e.forces(sym_at, x_s)
        pairs = e.pairs(sym_at, x_s)
        outs = [f.elastic, f.damping, *[ca.vertcat(pr.G, pr.H) for pr in pairs]]
        fn = ca.Function("element", [q_s, v_s, *x_s.values()], outs)
        for _ in range(10):
            q = robot.integrate(robot.neutral(), rng.uniform(-1.5, 1.5, robot.nv))
            v = rng.uniform(-2.0, 2.0, robot.nv)
            top = {var.name: min(var.upper, 20.0) for var in e.variables}
            x = {var.name: rng.uniform(0.0, top[var.name], var.rows) if var.rows > 1
                 else float(rng.uniform(0.0, top[var.name])) for var in e.variables}
            at = NumericAt(m, q, v)
            num = e.forces(at, x)
            got = [np.array(o).ravel() for o in fn(q, v, *x.values())]
            np.testing.assert_allclose(got[0], num.elastic, atol=1e-9)
            np.testing.assert_allclose(got[1], num.damping, atol=1e-9)
            for g, pr in zip(got[2:], e.pairs(at, x)):
                np.testing.assert_allclose(g, [pr.G, pr.H], atol=1e-9)
            assert num.damping @ v <= 1e-12  # a damper only takes energy out
            if e.stepper == "bilateral":  # a constraint force Gᵀ λ, G = dg/dδ along q ⊕ δ e_j
                G = np.vstack(e.closure(at)[1])
                np.testing.assert_allclose(num.elastic, G.T @ np.atleast_1d(x["force"]), atol=1e-12)
                for j in range(robot.nv):
                    d = np.zeros(robot.nv)
                    d[j] = 1e-6
                    g_plus = np.array(e.closure(NumericAt(m, robot.integrate(q, d), v))[0])
                    g_minus = np.array(e.closure(NumericAt(m, robot.integrate(q, -d), v))[0])
                    np.testing.assert_allclose((g_plus - g_minus) / 2e-6, G[:, j], atol=1e-7)
                continue
            # the elastic force with the law's variables is −dE/dδ along q ⊕ δ e_j (the power of τ is τ·v)
            # (variables without a law, a clutch's engagement, as drawn: E = c ½ k l² and τ = c τ_spring)
            held = {**x, **e.law(at)}
            law = e.forces(at, held).elastic
            grad = np.zeros(robot.nv)
            for j in range(robot.nv):
                d = np.zeros(robot.nv)
                d[j] = 1e-6
                plus, minus = robot.integrate(q, d), robot.integrate(q, -d)
                grad[j] = (e.energy(NumericAt(m, plus, v), held) - e.energy(NumericAt(m, minus, v), held)) / 2e-6
            np.testing.assert_allclose(law, -grad, atol=1e-6 * (1 + np.max(np.abs(grad))))


# ---------------------------------------------------------------------------------------------
# 7. the URDF's <dynamics>


def _damped_urdf(tmp_path: Path, damping: float, friction: float) -> Path:
    text = (ROBOTS / "cart.urdf").read_text().replace(
        '<limit lower="-10"', f'<dynamics damping="{damping}" friction="{friction}"/>\n    <limit lower="-10"'
    )
    path = tmp_path / "damped_cart.urdf"
    path.write_text(text)
    return path


def _load(data: dict[str, Any], tmp_path: Path) -> Any:
    path = tmp_path / "problem.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return load(path)


def test_urdf_dynamics_is_refused_unless_the_file_says_what_to_do(tmp_path: Path) -> None:
    urdf = _damped_urdf(tmp_path, 0.5, 0.3)
    with pytest.raises(SpecError) as e:
        _load(cart(SPRING, X0, 0.0, H_SM, 4, "midpoint", urdf), tmp_path)
    assert e.value.key_path == "robot.urdf"
    assert "damping on x 0.5; friction on x 0.3" in e.value.message and "urdf_dynamics" in e.value.message
    with pytest.raises(SpecError) as e:
        _load(cart([*SPRING, {"kind": "urdf_dynamics"}], X0, 0.0, H_SM, 4, "midpoint", urdf), tmp_path)
    assert e.value.key_path == "passive[1].friction"
    assert "Coulomb joint friction" in e.value.message and "friction: ignore" in e.value.message


def test_urdf_damping_is_read_into_a_joint_damper(solve: Callable[..., Plan], tmp_path: Path) -> None:
    """damping: read gives the plan of an explicit joint damper c = 0.5; ignore the undamped one."""
    urdf = _damped_urdf(tmp_path, C_DAMP, 0.3)
    read = solve("urdf_read", cart([*SPRING, {"kind": "urdf_dynamics", "friction": "ignore"}], X0, 0.0, H_SM, N_SM,
                                   "midpoint", urdf))
    assert [e.name for e in read.problem.passive] == ["rail_spring", "urdf_dynamics_1.x"]
    damped = solve("damped", cart(DAMPED, X0, 0.0, H_SM, N_SM, "midpoint")).result
    np.testing.assert_allclose(read.result.q, damped.q, atol=1e-10)
    ignored = solve("urdf_ignore", cart([*SPRING, {"kind": "urdf_dynamics", "damping": "ignore", "friction": "ignore"}],
                                        X0, 0.0, H_SM, N_SM, "midpoint", urdf))
    undamped = solve("sm_midpoint", cart(SPRING, X0, 0.0, H_SM, N_SM, "midpoint")).result
    np.testing.assert_allclose(ignored.result.q, undamped.q, atol=1e-10)


# ---------------------------------------------------------------------------------------------
# 8. the problem file


@pytest.mark.parametrize(
    ("entry", "key_path", "message"),
    [
        ({"kind": "sprung"}, "passive[0].kind", "unknown passive element kind 'sprung' (did you mean 'spring'?"),
        ({"kind": "joint_spring", "joint": "y", "stiffness": 1.0}, "passive[0].joint", "'y' is not a joint of cart"),
        ({"kind": "joint_spring", "joint": "x"}, "passive[0]", "does nothing"),
        ({"kind": "spring", "a": {"link": "cartt"}, "b": {}, "stiffness": 1.0, "rest_length": 0.1}, "passive[0].a.link",
         "did you mean 'cart'?"),
        ({"kind": "tendon", "a": {"link": "cart"}, "b": {"link": "cart", "point": [0.1, 0, 0]}, "stiffness": 1.0,
          "rest_length": 0.1}, "passive[0].b", "both fixed to the body of joint 'x'"),
        ({"kind": "tendon", "a": {"link": "cart"}, "b": {}, "stiffness": 0.0, "rest_length": 0.1},
         "passive[0].stiffness", "must be > 0"),
        ({"kind": "spring", "a": {"link": "cart"}, "b": {}, "stiffness": 1.0, "rest_length": 0.1, "damper": 1.0},
         "passive[0].damper", "did you mean 'damping'?"),
    ],
)
def test_bad_entries_are_refused_at_their_key_path(entry: dict[str, Any], key_path: str, message: str,
                                                  tmp_path: Path) -> None:
    with pytest.raises(SpecError) as e:
        _load(cart([entry], X0, 0.0, H_SM, 4, "midpoint"), tmp_path)
    assert e.value.key_path == key_path
    assert message in e.value.message


def test_two_entries_of_one_name_are_refused(tmp_path: Path) -> None:
    with pytest.raises(SpecError) as e:
        _load(cart([SPRING[0], SPRING[0]], X0, 0.0, H_SM, 4, "midpoint"), tmp_path)
    assert e.value.key_path == "passive[1]" and "duplicate passive element name 'rail_spring'" in e.value.message


# ---------------------------------------------------------------------------------------------
# 9. the Foxglove scene


def test_scene_draws_each_element_between_its_anchors(solve: Callable[..., Plan], tmp_path: Path) -> None:
    """/scene/passive: the tendon's line runs from the cart's centre to the anchor, grey while slack;
    the joint spring's from the rail's origin (the world) to the cart's centre of mass."""
    protobuf = pytest.importorskip("mcap_protobuf.decoder", reason="needs mcap-protobuf-support (the test extra)")
    both = [*TENDON, {"kind": "joint_spring", "joint": "x", "stiffness": 1.0}]
    p = solve("scene", cart(both, 0.0, V0, H_T, N_T, "midpoint"))
    path = tmp_path / "scene.mcap"
    write_record(path, p.record())
    with path.open("rb") as f:
        reader = make_reader(f, decoder_factories=[protobuf.DecoderFactory()])
        frames = [(m.log_time, d) for _, _, m, d in reader.iter_decoded_messages(topics=[PASSIVE_TOPIC])]
    r = p.result
    assert [t for t, _ in frames] == [round(float(t) * 1e9) for t in r.t]
    T = r.extras["cable.tension"][0]
    for k in (0, 40, 119):
        cable, spring = frames[k][1].entities
        assert (cable.id, spring.id) == ("cable", "joint_spring_1")
        a, b = ([pt.x, pt.y, pt.z] for pt in cable.lines[0].points)
        np.testing.assert_allclose(a, [r.q[0, k], 0, 0], atol=1e-12)
        np.testing.assert_allclose(b, [ANCHOR, 0, 0], atol=1e-12)
        color = cable.lines[0].color
        assert (color.r == color.g) == (T[max(k - 1, 0)] <= 1e-6 * T.max())  # grey while slack
        a, b = ([pt.x, pt.y, pt.z] for pt in spring.lines[0].points)
        np.testing.assert_allclose(a, [0, 0, 0], atol=1e-12)
        np.testing.assert_allclose(b, [r.q[0, k], 0, 0], atol=1e-12)
    assert T[39] > 1 and T[0] < 1e-9 and T[118] < 1e-9  # the knots above see both colours
