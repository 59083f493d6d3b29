"""The ``clutch`` passive kind (seed eqs. 41–42) against hand computations.

robots/cart.urdf: a 2 kg cart on a horizontal rail (gravity does no work), here with an
actuator on its rail (100 N, never at its bound) and the effort cost h Σ u². A clutch connects a
50 N/m spring about x = 0 (ω = 5 rad/s). The hand references solve the same discrete problem
independently of cto: for a given sequence of engagements c_k the midpoint rule of a linear
spring is a linear recursion in (x, v, u),

    x_k − x_{k−1} = h (v_{k−1} + v_k)/2,   m (v_k − v_{k−1}) = h (u_k − c_k k (x_{k−1} + x_k)/2),

so each knot is affine in u and the least effort subject to linear end conditions is a
least-norm problem (:func:`least_effort`); a plan that may switch once is the best of these
over the knot of the switch, with x = 0 there (eq. 42).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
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
from cto.io import read_record, write_record
from cto.io.passive_scene import PASSIVE_TOPIC
from cto.modes import PASSIVE_MODES
from cto.passive.clutch import CLUTCH_MODES
from cto.physical import replay_ratios
from cto.pipeline import Plan
from cto.plot import modes_figure
from cto.problem import load
from cto.sim.replay import one_step
from cto.transcription import transcribe

M, K, OMEGA = 2.0, 50.0, 5.0  # kg, N/m, rad/s
H = 0.01  # s


def cart(
    clutch: dict[str, Any] | None,
    x0: float,
    v0: float,
    steps: int,
    final: dict[str, Any] | None = None,
    integrator: str = "midpoint",
    costs: bool = True,
    h: float = H,
) -> dict[str, Any]:
    data: dict[str, Any] = {
        "name": "clutch_cart",
        "robot": {"urdf": str(ROBOTS / "cart.urdf"), "actuators": [{"joint": "x", "effort": 100.0}] if costs else []},
        "environment": {},
        "joint_limits": {"source": "off"},
        "horizon": {"steps": steps, "time_step": {"kind": "fixed", "h": h}},
        "dynamics": {"integrator": integrator},
        "initial": {"q": {"x": x0}, "v": {"x": v0}},
        "passive": [] if clutch is None else [{"kind": "clutch", "name": "knee", **clutch}],
    }
    if final is not None:
        data["final"] = final
    if costs:
        data["costs"] = [{"kind": "effort", "weight": 1.0}]
    return data


def joint_clutch(initial: str | None) -> dict[str, Any]:
    return {"joint": "x", "stiffness": K, "rest": 0.0, **({} if initial is None else {"initial": initial})}


def least_effort(c: list[float], s0: tuple[float, float], ends: list[tuple[int, int, float]]) -> float:
    """min h Σ u² of the midpoint recursion above with engagements c (N,) from s0 = (x_0, v_0),
    subject to ``ends``: (knot, 0 for x or 1 for v, value)."""
    N = len(c)
    free, forced = [np.asarray(s0, dtype=float)], [np.zeros((2, N))]  # s_k = free_k + forced_k u
    for j in range(N):
        A = np.array([[1.0, -H / 2], [H * c[j] * K / 2, M]])
        B = np.array([[1.0, H / 2], [-H * c[j] * K / 2, M]])
        step = np.linalg.solve(A, B)
        free.append(step @ free[-1])
        forced.append(step @ forced[-1])
        forced[-1][:, j] += np.linalg.solve(A, [0.0, H])
    E = np.array([forced[k][i] for k, i, _ in ends])
    f = np.array([value - free[k][i] for k, i, value in ends])
    u = E.T @ np.linalg.solve(E @ E.T, f)
    return float(H * u @ u)


def switches(c: np.ndarray) -> np.ndarray:
    """The knots 1..N−1 where the engagement of the two intervals that share them differs."""
    return np.flatnonzero(np.abs(np.diff(c)) > 0.5) + 1


# ---------------------------------------------------------------------------------------------
# 1. a plan that wants the spring engages it where it is at rest

X_COAST, V_COAST, N_COAST = -0.2, 1.0, 51  # reaches x = 0 at t = 0.2 s; T = 0.51 s


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_a_plan_engages_the_clutch_only_at_rest_and_lets_the_spring_stop_the_cart(solve: Callable[..., Plan]) -> None:
    """The cart coasts towards the spring's rest at 1 m/s and must stand still at T = 0.51 s. Without
    the clutch the actuator must take out m v₀: least effort (m v₀)²/T = 7.843 J·s/s. With it, the
    cart coasts to x = 0 (knot 20), the clutch engages there, and the spring stops it in about a
    quarter period π/(2ω) = 0.314 s; the actuator only trims the rest. The plan is the best
    single switch of the hand recursion (over every knot), to 1e-9 relative."""
    p = solve("coast", cart(joint_clutch("free"), X_COAST, V_COAST, N_COAST, {"v": {"x": 0.0}}))
    r = p.result
    c = r.extras["knee.engagement"][0]
    assert list(switches(c)) == [20] and c[0] < 1e-9 and c[-1] > 1 - 1e-9
    assert np.all(np.minimum(c, 1 - c) <= 1e-9)  # eq. (41): binary
    assert abs(r.q[0, 20]) <= 1e-9  # eq. (42): at rest where it switches
    best = min(
        least_effort([0.0] * k + [1.0] * (N_COAST - k), (X_COAST, V_COAST), [(k, 0, 0.0), (N_COAST, 1, 0.0)])
        for k in range(1, N_COAST)
    )
    unclutched = (M * V_COAST) ** 2 / (N_COAST * H)
    assert least_effort([0.0] * N_COAST, (X_COAST, V_COAST), [(N_COAST, 1, 0.0)]) == pytest.approx(unclutched, rel=1e-9)
    assert r.objective == pytest.approx(best, rel=1e-9)
    assert r.objective < 2e-3 * unclutched
    # the books: switching at rest stores nothing, and the midpoint rule keeps the spring's energy
    assert r.energy.switching <= 1e-12
    assert abs(r.energy.discretisation) <= 1e-12
    steps = energy_steps(p.problem, r)
    dx = np.diff(r.q[0])
    np.testing.assert_allclose(steps.elastic, c * 0.5 * K * (r.q[0, 1:] ** 2 - r.q[0, :-1] ** 2), atol=1e-14)
    assert np.all(steps.elastic[:20] == 0.0) and np.max(np.abs(dx)) > 0
    assert r.residuals.complementarity <= 1e-12 and r.residuals.dynamics <= 1e-12


def test_the_timeline_scene_and_result_file_show_the_engagement(solve: Callable[..., Plan], tmp_path: Path) -> None:
    """Timeline row 'knee': free over steps 1–20, engaged after; it survives the MCAP round trip;
    the scene's line is grey while free, the clutch's colour once engaged; the plot has its row."""
    protobuf = pytest.importorskip("mcap_protobuf.decoder", reason="needs mcap-protobuf-support (the test extra)")
    p = solve("coast", cart(joint_clutch("free"), X_COAST, V_COAST, N_COAST, {"v": {"x": 0.0}}))
    assert p.timeline.passive == {"knee": ["free"] * 20 + ["engaged"] * 31}
    assert [s.mode for s in p.timeline.segments()["knee"]] == ["free", "engaged"]
    path = tmp_path / "coast.mcap"
    write_record(path, p.record())
    back = read_record(path)
    assert back.timeline.passive == p.timeline.passive
    np.testing.assert_array_equal(back.result.extras["knee.engagement"], p.result.extras["knee.engagement"])
    with path.open("rb") as f:
        reader = make_reader(f, decoder_factories=[protobuf.DecoderFactory()])
        frames = [d for _, _, _, d in reader.iter_decoded_messages(topics=[PASSIVE_TOPIC])]
    for k, mode in ((0, "free"), (20, "free"), (21, "engaged"), (51, "engaged")):
        (entity,) = frames[k].entities
        color = entity.lines[0].color
        assert {kv.key: kv.value for kv in entity.metadata}["mode"] == mode
        assert (color.r == color.g == color.b) == (mode == "free")
    figure = modes_figure(p.timeline, "coast")
    assert [t.get_text() for t in figure.axes[0].get_yticklabels()] == ["aggregate", "knee"]
    assert CLUTCH_MODES == PASSIVE_MODES


# ---------------------------------------------------------------------------------------------
# 2. a deflected spring cannot be engaged: the plan pays instead

X_RELEASE, N_RELEASE = 0.2, 31  # from rest at x = 0.2 to x = 0 in 0.31 s, about a quarter period


@pytest.mark.parametrize(("initial", "engaged"), [("free", False), ("engaged", True), (None, True)])
def test_a_deflected_spring_cannot_be_engaged_and_the_actuator_pays(
    solve: Callable[..., Plan], initial: str | None, engaged: bool
) -> None:
    """From rest at x = 0.2 to x = 0 in 0.31 s. Engaged from the start, the spring does it nearly
    alone (least effort 0.0117); free at the start it can never engage (x = 0 only at the end), so
    the actuator moves the cart (16.1, the double integrator's least effort); left to the plan,
    it starts engaged."""
    r = solve(f"release_{initial}", cart(joint_clutch(initial), X_RELEASE, 0.0, N_RELEASE, {"q": {"x": 0.0}})).result
    c = r.extras["knee.engagement"][0]
    np.testing.assert_allclose(c, 1.0 if engaged else 0.0, atol=1e-9)
    hand = least_effort([float(engaged)] * N_RELEASE, (X_RELEASE, 0.0), [(N_RELEASE, 0, 0.0)])
    assert r.objective == pytest.approx(hand, rel=1e-9)
    other = least_effort([float(not engaged)] * N_RELEASE, (X_RELEASE, 0.0), [(N_RELEASE, 0, 0.0)])
    assert (hand < 1e-3 * other) if engaged else (hand > 1e3 * other)
    assert r.energy.switching == 0.0


# ---------------------------------------------------------------------------------------------
# 3. an engaged clutch is its spring


def test_an_engaged_clutched_spring_between_two_points_oscillates_at_two_pi_root_m_over_k(
    solve: Callable[..., Plan],
) -> None:
    """A clutch on a spring from the cart to a world point 0.5 m along the rail, rest length 0.4 m
    (at rest at x = 0.1), engaged, no actuator: a passive spring–mass from x = 0.2. Over a
    quarter period the deflection never vanishes, so it cannot let go; the fitted one-step map has
    the midpoint period T (1 + (h ω)²/12), T = 2π √(m/k) = 1.2566 s, and modulus 1."""
    h, N = 0.02, 15
    clutch = {
        "a": {"link": "cart"},
        "b": {"point": [0.5, 0.0, 0.0]},
        "stiffness": K,
        "rest_length": 0.4,
        "initial": "engaged",
    }
    r = solve("point_spring", cart(clutch, 0.2, 0.0, N, costs=False, h=h)).result
    np.testing.assert_allclose(r.extras["knee.engagement"][0], 1.0, atol=1e-9)
    S = np.vstack([r.q[0] - 0.1, r.v[0]])
    mu = np.linalg.eigvals(S[:, 1:] @ np.linalg.pinv(S[:, :-1]))
    period = 2 * math.pi * h / float(np.max(np.angle(mu)))
    T, hw2 = 2 * math.pi * math.sqrt(M / K), (h * OMEGA) ** 2
    assert abs(period / T - 1 - hw2 / 12) <= hw2**2 / 40
    np.testing.assert_allclose(np.abs(mu), 1.0, atol=1e-9)


# ---------------------------------------------------------------------------------------------
# 4. the replay takes the engagement from the plan


def test_the_replay_applies_the_plans_engagement(solve: Callable[..., Plan]) -> None:
    """Backward Euler: the stepper's linearly implicit spring is the plan's step, so every one-step
    ratio is round-off; with the engagement of every step set to 0 the stepper misses the spring's
    impulse h k x_{k+1} on every engaged step, a velocity error of h k |x_{k+1}|/m (√m |·| in the
    M-norm). The audit's rest is backward Euler's spring term −c_k ½ k Δx² per step, exactly."""
    p = solve("coast_be", cart(joint_clutch("free"), X_COAST, V_COAST, N_COAST, {"v": {"x": 0.0}}, "backward_euler"))
    r = p.result
    c = r.extras["knee.engagement"][0]
    (k,) = switches(c)
    assert abs(r.q[0, k]) <= 1e-9
    assert max(replay_ratios(p.problem, r)) <= 1e-9
    steps = energy_steps(p.problem, r)
    np.testing.assert_allclose(steps.rest, -c * 0.5 * K * np.diff(r.q[0]) ** 2, atol=1e-12)
    assert np.max(one_step(p.problem, r).velocity_error) <= 1e-12
    never_engaged = replace(r, extras=r.extras | {"knee.engagement": np.zeros_like(r.extras["knee.engagement"])})
    missed = one_step(p.problem, never_engaged).velocity_error
    np.testing.assert_allclose(missed, math.sqrt(M) * c * H * K * np.abs(r.q[0, 1:]) / M, atol=1e-12)
    assert np.max(missed) > 0.01


# ---------------------------------------------------------------------------------------------
# 5. the transcription's switch rows are the numeric products


def test_switch_rows_are_the_products_of_deflection_and_change(tmp_path: Path) -> None:
    """At a random point of the NLP, the rows that the solver bounds by ±ε are l(q_k) (c_{k+1} − c_k)/0.1
    for knots 1..N−1, then l(q_0)(c_1 − c_0)/0.1 with c_0 = 1 (initial: engaged); the changes the
    exact stage reads are c_{k+1} − c_k."""
    path = tmp_path / "rows.yaml"
    path.write_text(yaml.safe_dump(cart(joint_clutch("engaged"), X_RELEASE, 0.0, 6), sort_keys=False))
    nlp = transcribe(load(path))
    x = np.random.default_rng(3).uniform(-1, 1, nlp.layout.size)
    vals = nlp.layout.unpack(x)
    q, c = vals["q"][0], vals["knee.engagement"][0]
    rows = np.array(ca.Function("g", [nlp.x, nlp.p], [nlp.g])(x, 0.0)).ravel()[nlp.switch_rows]
    hand = np.concatenate([q[1:6] * np.diff(c), [X_RELEASE * (c[0] - 1.0)]]) / 0.1  # q_0 is given
    np.testing.assert_allclose(rows, hand, atol=1e-12)
    np.testing.assert_allclose(np.array(nlp.switches(x)).ravel(), [*np.diff(c), c[0] - 1.0], atol=1e-12)


def test_a_given_initial_state_at_rest_adds_no_row(tmp_path: Path) -> None:
    """q_0 given at the spring's rest: l(q_0) = 0, so the clutch may switch at knot 0 and that row
    would be 0 = 0 (a row of zeros for Ipopt): it is left out."""
    path = tmp_path / "rest.yaml"
    path.write_text(yaml.safe_dump(cart(joint_clutch("free"), 0.0, 1.0, 6), sort_keys=False))
    nlp = transcribe(load(path))
    assert nlp.switch_rows.stop - nlp.switch_rows.start == 5


# ---------------------------------------------------------------------------------------------
# 6. the problem file


@pytest.mark.parametrize(
    ("entry", "key_path", "message"),
    [
        ({"stiffness": K}, "passive[0]", "give one of them"),
        ({"joint": "x", "a": {"link": "cart"}, "stiffness": K}, "passive[0]", "give one of them"),
        ({"joint": "y", "stiffness": K}, "passive[0].joint", "'y' is not a joint of cart"),
        ({"joint": "x", "stiffness": 0.0}, "passive[0].stiffness", "must be > 0"),
        ({"joint": "x", "stiffness": K, "rest_length": 0.1}, "passive[0].rest_length", "has 'rest'"),
        (
            {"a": {"link": "cart"}, "b": {}, "stiffness": K, "rest": 0.1, "rest_length": 0.1},
            "passive[0].rest",
            "has 'rest_length'",
        ),
        ({"a": {"link": "cart"}, "b": {}, "stiffness": K}, "passive[0].rest_length", "missing"),
        ({"a": {"link": "cart"}, "stiffness": K, "rest_length": 0.1}, "passive[0].b", "needs both a and b"),
        ({"joint": "x", "stiffness": K, "initial": "on"}, "passive[0].initial", "engaged"),
        ({"joint": "x", "stiffnes": K}, "passive[0].stiffnes", "did you mean 'stiffness'?"),
    ],
)
def test_bad_clutch_entries_are_refused_at_their_key_path(
    entry: dict[str, Any], key_path: str, message: str, tmp_path: Path
) -> None:
    path = tmp_path / "bad.yaml"
    data = cart(None, 0.1, 0.0, 4)
    data["passive"] = [{"kind": "clutch", **entry}]
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(SpecError) as e:
        load(path)
    assert e.value.key_path == key_path, e.value
    assert message in e.value.message
