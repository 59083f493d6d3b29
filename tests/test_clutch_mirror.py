"""Clutches across the wrap of a mirrored half gait (``symmetric``'s ``passive_pairs``, seed eq. 42).

The half before knot 0 is this half mirrored, so clutch A's engagement over the interval before
knot 0 is its partner B's over interval N, and (42) at knot 0 reads l_A(q_0) (c_A,1 − c_B,N) = 0.
Checked here on the transcription's rows at a random point (robots/two_carts.urdf, a clutch per
cart, the mirror swapping them; robots/cart.urdf, whose clutch x ↦ −x maps onto itself), and on
solved twin carts (two 2 kg carts, each with the 50 N/m clutch of tests/test_clutch.py, the
mirror swapping them) against the hand recursion of tests/test_clutch.py (least effort for a
given engagement sequence, switches at rest).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pytest
import yaml
from conftest import ROBOTS
from test_clutch import H, K, cart, joint_clutch, least_effort

from cto.energy import audit, energy_steps
from cto.errors import SpecError
from cto.physical import verdict
from cto.pipeline import plan
from cto.problem import load
from cto.transcription import transcribe


def two_carts(steps: int, passive_pairs: list[list[str]], initial: dict[str, Any] | None = None) -> dict[str, Any]:
    """Two carts, a clutch on each (both about x = 0.1), the mirror swapping the carts."""
    return {
        "name": "clutch_two_carts",
        "robot": {
            "urdf": str(ROBOTS / "two_carts.urdf"),
            "actuators": [{"joint": "xa", "effort": 100.0}, {"joint": "xb", "effort": 100.0}],
        },
        "environment": {},
        "joint_limits": {"source": "off"},
        "horizon": {"steps": steps, "time_step": {"kind": "fixed", "h": H}},
        "initial": initial or {},
        "passive": [
            {"kind": "clutch", "name": "clutch_a", "joint": "xa", "stiffness": K, "rest": 0.1},
            {"kind": "clutch", "name": "clutch_b", "joint": "xb", "stiffness": K, "rest": 0.1},
            {"kind": "joint_spring", "name": "plain", "joint": "xa", "stiffness": K},
        ],
        "constraints": [{"kind": "symmetric", "pairs": [["xa", "xb"]], "passive_pairs": passive_pairs}],
        "costs": [{"kind": "effort", "weight": 1.0}],
    }


def written(tmp_path: Path, data: dict[str, Any]) -> Path:
    path = tmp_path / "problem.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def test_the_wrap_rows_take_each_clutchs_state_before_knot_0_from_its_partner(tmp_path: Path) -> None:
    """At a random point of the NLP, the switch rows of clutch A are l_A(q_k)(c_A,k+1 − c_A,k)/0.1 at
    knots 1..N−1, then the wrap l_A(q_0)(c_A,1 − c_B,N)/0.1; B's likewise with A's c_A,N; the
    changes the exact stage reads are the same differences."""
    N = 5
    nlp = transcribe(load(written(tmp_path, two_carts(N, [["clutch_a", "clutch_b"]]))))
    x = np.random.default_rng(7).uniform(-1, 1, nlp.layout.size)
    vals = nlp.layout.unpack(x)
    la, lb = vals["q"][0] - 0.1, vals["q"][1] - 0.1
    ca_, cb = vals["clutch_a.engagement"][0], vals["clutch_b.engagement"][0]
    rows = np.array(ca.Function("g", [nlp.x, nlp.p], [nlp.g])(x, 0.0)).ravel()[nlp.switch_rows]
    changes = [*np.diff(ca_), ca_[0] - cb[N - 1], *np.diff(cb), cb[0] - ca_[N - 1]]
    deflections = [*la[1:N], la[0], *lb[1:N], lb[0]]
    np.testing.assert_allclose(rows, np.multiply(deflections, changes) / 0.1, atol=1e-12)
    np.testing.assert_allclose(np.array(nlp.switches(x)).ravel(), changes, atol=1e-12)


def test_without_passive_pairs_knot_0_has_no_switch_row(tmp_path: Path) -> None:
    """Without the pairing (and no ``initial``) the clutches' state before knot 0 is unknown: only
    the N−1 interior rows per clutch."""
    nlp = transcribe(load(written(tmp_path, two_carts(5, []))))
    assert nlp.switch_rows.stop - nlp.switch_rows.start == 2 * 4


def test_a_clutch_the_mirror_maps_onto_itself_wraps_from_its_own_last_interval(tmp_path: Path) -> None:
    """The cart mirrored x ↦ −x, its clutch about x = 0 paired with itself: the wrap row is
    l(q_0)(c_1 − c_N)/0.1 with l(q_0) = x_0 (free here), after the N−1 interior rows."""
    N = 4
    data = cart(joint_clutch(None), 0.1, 0.0, N)
    data["initial"] = {}
    data["constraints"] = [{"kind": "symmetric", "flip": ["x"], "passive_pairs": [["knee", "knee"]]}]
    nlp = transcribe(load(written(tmp_path, data)))
    x = np.random.default_rng(11).uniform(-1, 1, nlp.layout.size)
    vals = nlp.layout.unpack(x)
    q, c = vals["q"][0], vals["knee.engagement"][0]
    rows = np.array(ca.Function("g", [nlp.x, nlp.p], [nlp.g])(x, 0.0)).ravel()[nlp.switch_rows]
    np.testing.assert_allclose(rows, np.multiply([*q[1:N], q[0]], [*np.diff(c), c[0] - c[N - 1]]) / 0.1, atol=1e-12)


# ---------------------------------------------------------------------------------------------
# twin carts: cart A deflected at knot 0, the mirror swapping A and B

N_TWIN = 63  # 0.63 s
A0, B0 = (0.2, 0.0), (0.0, 0.5)  # (x m, v m/s) at knot 0, given; the mirror ends A at B0 and B at A0


def twins(tmp_path: Path, paired: bool) -> Path:
    urdf = (ROBOTS / "two_carts.urdf").read_text()
    urdf = urdf.replace('<mass value="1.0"/>', '<mass value="2.0"/>').replace(
        '<mass value="3.0"/>', '<mass value="2.0"/>'
    )
    (tmp_path / "twins.urdf").write_text(urdf)
    clutch = {"kind": "clutch", "stiffness": K, "rest": 0.0}
    data = {
        "name": "twin_carts",
        "robot": {
            "urdf": "twins.urdf",
            "actuators": [{"joint": "xa", "effort": 100.0}, {"joint": "xb", "effort": 100.0}],
        },
        "environment": {},
        "joint_limits": {"source": "off"},
        "horizon": {"steps": N_TWIN, "time_step": {"kind": "fixed", "h": H}},
        "dynamics": {"integrator": "midpoint"},
        "initial": {"q": {"xa": A0[0], "xb": B0[0]}, "v": {"xa": A0[1], "xb": B0[1]}},
        "passive": [{**clutch, "name": "clutch_a", "joint": "xa"}, {**clutch, "name": "clutch_b", "joint": "xb"}],
        "constraints": [
            {
                "kind": "symmetric",
                "pairs": [["xa", "xb"]],
                **({"passive_pairs": [["clutch_a", "clutch_b"]]} if paired else {}),
            }
        ],
        "costs": [{"kind": "effort", "weight": 1.0}],
        "initial_guess": {"kind": "interpolate", "passive": {"clutch_a": "engaged"}},
    }
    path = tmp_path / f"twins_{paired}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def hand(c: np.ndarray, s0: tuple[float, float], end: tuple[float, float]) -> float:
    """A cart's least effort for engagements c (N,), its switches at rest (x = 0 there)."""
    N = len(c)
    at_rest = [(int(k), 0, 0.0) for k in np.flatnonzero(np.abs(np.diff(c)) > 0.5) + 1]
    return least_effort(list(c), s0, [(N, 0, end[0]), (N, 1, end[1]), *at_rest])


def best_hand(s0: tuple[float, float], end: tuple[float, float], first: float | None, last: float | None) -> float:
    """The least effort over the constant and single-switch engagements of a cart with c_1 =
    ``first`` and c_N = ``last`` (None: either)."""
    N = N_TWIN
    sequences = [
        np.r_[np.full(k, a), np.full(N - k, b)]
        for a in (0.0, 1.0)
        for b in (0.0, 1.0)
        for k in range(N)
        if (a == b) == (k == 0)
    ]
    return min(hand(c, s0, end) for c in sequences if first in (None, c[0]) and last in (None, c[-1]))


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_unpaired_the_twins_release_a_loaded_spring_at_the_wrap_which_the_paired_books_refuse(tmp_path: Path) -> None:
    """Without passive_pairs the plan is the hand optimum 17.7421 (c_A ≡ 1, c_B ≡ 0, both cheapest
    alone): B ends free with its spring 0.2 m off rest, and the half after it, mirrored, has A
    engaged there: ½ k 0.2² = 1 J switched in at the wrap. Under the paired problem the audit books
    that 1 J at knot 0, verify's switch product is 0.2 m, and the physical verdict refuses it."""
    r = plan(twins(tmp_path, paired=False)).result
    assert r.status == "solved"
    ca_, cb = r.extras["clutch_a.engagement"][0], r.extras["clutch_b.engagement"][0]
    np.testing.assert_allclose(ca_, 1.0, atol=1e-9)
    np.testing.assert_allclose(cb, 0.0, atol=1e-9)
    unpaired = best_hand(A0, B0, None, None) + best_hand(B0, A0, None, None)
    assert r.objective == pytest.approx(unpaired, rel=1e-9)
    assert r.energy.switching == 0.0  # unpaired, nothing precedes knot 0
    paired = load(twins(tmp_path, paired=True))
    assert energy_steps(paired, r).switching[0] == pytest.approx(0.5 * K * A0[0] ** 2, rel=1e-9)
    books = audit(paired, r)
    assert books.switching == pytest.approx(1.0, rel=1e-9)
    failing = [c.name for c in verdict(paired.robot.total_mass, paired.gravity, books).failing()]
    assert failing == ["energy stored by switching"]


@pytest.mark.slow
def test_paired_the_twins_switch_at_the_wrap_only_where_the_spring_is_at_rest(tmp_path: Path) -> None:
    """With passive_pairs: c_A,1 = c_B,N (A is 0.2 m off rest at knot 0; B is at rest there, so
    its wrap is free), every interior switch at x = 0, nothing stored by switching, and the
    objective is the hand least effort of the plan's own engagements (1e-9). It cannot beat the
    best hand sequence that keeps the wrap (25.2837 over constant and single-switch ones, A free
    until x_A = 0 at knot 42; 17.7421 unpaired), and measured it does not reach it: the relaxation
    ends at a local optimum (143.8, B engaged over the first steps)."""
    r = plan(twins(tmp_path, paired=True)).result
    assert r.status == "solved"
    assert r.verdict.ok, r.verdict
    ca_, cb = np.round(r.extras["clutch_a.engagement"][0]), np.round(r.extras["clutch_b.engagement"][0])
    np.testing.assert_allclose(r.extras["clutch_a.engagement"][0], ca_, atol=1e-9)
    assert ca_[0] == cb[-1]
    for c, row in ((ca_, 0), (cb, 1)):
        for k in np.flatnonzero(np.abs(np.diff(c)) > 0.5) + 1:
            assert abs(r.q[row, k]) <= 1e-9
    assert r.energy.switching <= 1e-12
    own = hand(ca_, A0, B0) + hand(cb, B0, A0)
    assert r.objective == pytest.approx(own, rel=1e-9)
    best = min(best_hand(A0, B0, s, None) + best_hand(B0, A0, None, s) for s in (0.0, 1.0))
    assert best == pytest.approx(25.2837, rel=1e-5)
    assert r.objective >= best * (1 - 1e-9) > best_hand(A0, B0, None, None) + best_hand(B0, A0, None, None)


# ---------------------------------------------------------------------------------------------
# the problem file


@pytest.mark.parametrize(
    ("entry", "key_path", "message"),
    [
        (
            [["clutch_a", "clutch_c"]],
            "constraints[0].passive_pairs[0][1]",
            "'clutch_c' is not a switched passive element",
        ),
        (
            [["clutch_a", "plain"]],
            "constraints[0].passive_pairs[0][1]",
            "'plain' is a joint_spring: it carries no state",
        ),
        ([["clutch_a", "clutch_b"], ["clutch_b", "clutch_b"]], "constraints[0].passive_pairs[1][0]", "appears twice"),
        ([["clutch_a"]], "constraints[0].passive_pairs[0]", ""),
    ],
)
def test_bad_passive_pairs_are_refused_at_their_key_path(
    entry: list[list[str]], key_path: str, message: str, tmp_path: Path
) -> None:
    error = refused(tmp_path, two_carts(4, entry))
    assert error.key_path == key_path, error
    assert message in error.message


def refused(tmp_path: Path, data: dict) -> SpecError:
    """The one-line error that loading ``data`` as a problem file raises."""
    with pytest.raises(SpecError) as e:
        load(written(tmp_path, data))
    return e.value


def test_the_mirror_must_take_one_clutchs_spring_onto_the_others(tmp_path: Path) -> None:
    """Rests 0 on xa and 0.1 on xb: at rest on different knots, so the wrap would be wrong."""
    data = two_carts(4, [["clutch_a", "clutch_b"]])
    data["passive"][0]["rest"] = 0.0
    error = refused(tmp_path, data)
    assert error.key_path == "constraints[0].passive_pairs[0]"
    assert "the mirror does not take 'clutch_b' onto 'clutch_a'" in error.message


def test_a_paired_clutch_may_not_also_have_an_initial_state(tmp_path: Path) -> None:
    data = two_carts(4, [["clutch_a", "clutch_b"]])
    data["passive"][1]["initial"] = "free"
    error = refused(tmp_path, data)
    assert error.key_path == "constraints[0].passive_pairs[0][1]"
    assert "drop its 'initial'" in error.message


def test_two_constraints_may_not_both_mirror_one_clutch(tmp_path: Path) -> None:
    data = two_carts(4, [["clutch_a", "clutch_b"]])
    data["constraints"].append(
        {"kind": "symmetric", "pairs": [["xa", "xb"]], "passive_pairs": [["clutch_b", "clutch_a"]]}
    )
    error = refused(tmp_path, data)
    assert error.key_path == "constraints[1].passive_pairs"
    assert "already mirrored" in error.message
