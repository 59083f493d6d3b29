"""The ``slip_work`` cost: the work friction takes from sliding contacts, against the energy
audit's friction work (cto.energy, numeric, independent of the cost's formula) on solved plans
that slide, and a cost that makes a pushed brick slide less."""

from __future__ import annotations

import copy

import numpy as np
import pytest
from conftest import PROBLEMS

from cto.energy import energy_steps
from cto.pipeline import plan
from cto.problem import compile_problem
from cto.spec import load_problem
from cto.spec.load import read_data

BRICK = PROBLEMS / "brick.yaml"


def brick(weight: float) -> tuple:
    data = copy.deepcopy(read_data(BRICK)[1])
    data["costs"] = [*data["costs"], {"kind": "slip_work", "name": "slip", "weight": weight}]
    problem = compile_problem(load_problem(BRICK, data))
    return problem, plan(problem).result


@pytest.fixture(scope="module")
def watched() -> tuple:
    """The brick with the term weighted 1e-9: it watches the plan without changing it."""
    return brick(1e-9)


def test_the_term_is_the_friction_work_of_the_audit(watched: tuple) -> None:
    problem, r = watched
    assert r.status == "solved"
    friction = energy_steps(problem, r).friction  # (nc, N) J, the work of friction on each contact
    # by hand: the brick slides 0.5 m flat under μ m g = 0.5 · 1 kg · 9.81 m/s², so friction takes 2.4525 J
    assert -friction.sum() == pytest.approx(0.5 * 1.0 * 9.81 * 0.5, rel=1e-6)
    assert r.costs["slip"] / 1e-9 == pytest.approx(-friction.sum(), rel=1e-6, abs=1e-7)


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_a_brick_on_one_contact_counts_that_contact_only(watched: tuple) -> None:
    problem, _ = watched
    data = copy.deepcopy(read_data(BRICK)[1])
    first = data["contacts"][0]["name"]
    data["costs"] = [*data["costs"], {"kind": "slip_work", "name": "slip", "weight": 1e-9, "contacts": [first]}]
    one = plan(compile_problem(load_problem(BRICK, data))).result
    friction = energy_steps(problem, one).friction
    assert one.costs["slip"] / 1e-9 == pytest.approx(-friction[0].sum(), rel=1e-6, abs=1e-7)


@pytest.mark.slow  # a third brick solve
def test_weighting_it_makes_the_plan_slide_less(watched: tuple) -> None:
    """The brick must still move 0.5 m, and sliding is the only way: a weight on slip work
    cannot stop it sliding but shifts effort against it, so its friction work does not grow."""
    problem, r = watched
    _, weighted = brick(1.0)
    assert weighted.status == "solved"
    before = -energy_steps(problem, r).friction.sum()
    after = -energy_steps(problem, weighted).friction.sum()
    assert after <= before + 1e-6
    assert np.isclose(weighted.q[0, -1], 0.5)
