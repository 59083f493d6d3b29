"""`cto.verify` fed wrong trajectories: a solved brick with one thing broken at one knot or step
must show a residual above the tolerance, in the residual that belongs to what was broken."""

from __future__ import annotations

import copy

import numpy as np
import pytest
from conftest import PROBLEMS

from cto.pipeline import Plan, plan
from cto.result import Residuals, Result
from cto.verify import TOLERANCE, verify

STEP = 10  # a sliding step of the brick (index of the interval ending at knot 11)
NORMAL, TANGENT = np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0])  # the ground's n and ŷ × n


@pytest.fixture(scope="module")
def brick() -> Plan:
    solved = plan(PROBLEMS / "brick.yaml")
    assert solved.result.status == "solved"
    return solved


def residuals(brick: Plan, result: Result) -> Residuals:
    return verify(brick.problem, result, bounds_violation=0.0)


EDGE = {"tangent_pos": 0, "tangent_neg": 1}  # the planar model's edge forces λ⁺, λ⁻: rows i, nc + i


def with_forces(result: Result, step: int, **changes: dict[str, float]) -> Result:
    """A copy of ``result`` with the friction model's variables of ``step`` changed by
    ``changes[variable][contact]`` (N; ``normal``, or an edge force of :data:`EDGE`), and the
    contact forces made to agree with them."""
    r = copy.deepcopy(result)
    x = r.extras
    for name, by_contact in changes.items():
        for contact, delta in by_contact.items():
            i = r.contact_names.index(contact)
            if name == "normal":
                x["normal"][i, step] += delta
            else:
                x["friction"][EDGE[name] * len(r.contact_names) + i, step] += delta
    r.normal_force[:, step] = x["normal"][:, step]
    lam_pos, lam_neg = np.split(x["friction"][:, step], 2)
    r.tangent_force[:, 0, step] = lam_pos - lam_neg
    r.force_world[:, :, step] = np.outer(r.normal_force[:, step], NORMAL) + np.outer(r.tangent_force[:, 0, step], TANGENT)
    return r


def test_the_solved_brick_is_within_the_tolerance(brick: Plan) -> None:
    assert residuals(brick, brick.result).worst() <= TOLERANCE
    assert residuals(brick, with_forces(brick.result, STEP)).worst() <= TOLERANCE  # the forces agree as rebuilt


def test_a_wrong_position_at_one_knot(brick: Plan) -> None:
    r = copy.deepcopy(brick.result)
    r.q[r.joint("x"), STEP] += 1e-3  # 1 mm
    assert residuals(brick, r).dynamics == pytest.approx(1e-3, rel=0.1)


def test_a_wrong_normal_force(brick: Plan) -> None:
    r = with_forces(brick.result, STEP, normal={"bottom_left": 1.0})
    got = residuals(brick, r)
    assert got.dynamics == pytest.approx(r.h[STEP] * 1.0, rel=1e-3)  # h × 1 N of momentum unaccounted for


def test_a_broken_friction_cone(brick: Plan) -> None:
    # the right corner's friction moved to the left one: the same force and moment on the brick
    # (both act at the bottom face), but the left corner pulls beyond μ λ_n
    nc = len(brick.result.contact_names)
    moved = brick.result.extras["friction"][nc + 1, STEP]  # λ⁻ of bottom_right
    r = with_forces(brick.result, STEP, tangent_neg={"bottom_left": moved, "bottom_right": -moved})
    got = residuals(brick, r)
    mu, x = 0.5, r.extras
    excess = x["friction"][nc + 0, STEP] - mu * x["normal"][0, STEP]
    assert excess > 1.0
    assert got.min_gap == pytest.approx(-excess)  # the cone's slack μ λ_n − λ⁺ − λ⁻ is negative
    assert got.dynamics <= TOLERANCE


def test_a_contact_force_at_a_distance(brick: Plan) -> None:
    # 1 N of the left bottom corner's normal force moved to the top corner above it (same x: the
    # same force and moment on the brick), 0.1 m above the floor; in the first step, where the
    # bottom corner sticks well inside its cone
    r = with_forces(brick.result, 0, normal={"bottom_left": -1.0, "top_left": 1.0})
    got = residuals(brick, r)
    assert r.gap[r.contact_names.index("top_left"), 1] == pytest.approx(0.1)
    assert got.complementarity >= 0.1 * 1.0 * (1 - 1e-3)  # gap × force (the cone pair's μ λ_n γ may add more)
    assert got.min_gap >= -TOLERANCE and got.dynamics <= TOLERANCE
