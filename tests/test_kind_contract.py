"""Every registered cost and constraint kind, and every fast shipped problem, at the default guess.

What a new user writes first is a problem with no ``initial_guess``, no ``solver`` and no
schedule: the default guess (interpolation from the initial to the final state) must then give
Ipopt finite numbers, f, g, ∇f and ∇g, or it stops at iteration 0 ("NaN detected for output
grad_f_x"). The kinds are found through their registries and built from their own ``example``
entries (:class:`cto.kinds.Kind`), so a new kind is tested without editing a list here.
"""

from __future__ import annotations

import copy
import functools
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pytest
from conftest import FAST_SHIPPED, PROBLEMS

from cto.constraints import CONSTRAINTS
from cto.costs import COSTS
from cto.kinds import Context
from cto.problem import Problem, compile_problem
from cto.spec import load_problem
from cto.spec.load import read_data
from cto.transcription import transcribe

# the problems a kind's example is tried on, in order: the first one it has an example on is used
HOSTS = ("walker.yaml", "gripper_lift.yaml")


def without_guess(data: dict[str, Any]) -> dict[str, Any]:
    """A problem's data as a new user writes it first: no guess, no solver options, no schedule."""
    data = copy.deepcopy(data)
    data.pop("initial_guess", None)
    data.pop("solver", None)
    if isinstance(data.get("complementarity"), dict):
        data["complementarity"].pop("schedule", None)
    return data


def _problem(name: str, data: dict[str, Any]) -> Problem:
    """``data`` as if it were problems/<name> (its relative paths resolve there)."""
    return compile_problem(load_problem(PROBLEMS / name, data))


SHORT = 6  # steps of the host problems: a non-finite row shows on any horizon, and building ∇g is what costs


@functools.cache
def _host_context(host: str) -> Context:
    """The names a kind's example is written against: the host's robot, contacts and horizon,
    without its own costs and constraints (compiled once per host)."""
    data = _host_data(host) | {"costs": [], "constraints": []}
    return _problem(host, data).context(data["horizon"]["steps"])


def _host_data(name: str) -> dict[str, Any]:
    data = without_guess(read_data(PROBLEMS / name)[1])
    data["horizon"]["steps"] = min(data["horizon"]["steps"], SHORT)
    return data


def _non_finite(problem: Problem) -> dict[str, int]:
    """How many entries of f, g, ∇f and ∇g are inf or NaN at the NLP's start x0 (ε at its first stage)."""
    nlp = transcribe(problem)
    fn = ca.Function("at_guess", [nlp.x, nlp.p], [nlp.f, nlp.g, ca.gradient(nlp.f, nlp.x), ca.jacobian(nlp.g, nlp.x)])
    values = fn(nlp.x0, 1e-2)
    names = ("f", "g", "grad_f", "jac_g")
    return {n: int(np.sum(~np.isfinite(np.array(v.full())))) for n, v in zip(names, values)}


def _kinds() -> list[Any]:
    return [pytest.param(COSTS, name, "costs", id=f"cost-{name}") for name in COSTS.names()] + [
        pytest.param(CONSTRAINTS, name, "constraints", id=f"constraint-{name}") for name in CONSTRAINTS.names()
    ]


@pytest.mark.parametrize("registry, name, section", _kinds())
def test_every_kind_is_finite_at_the_default_guess(registry: Any, name: str, section: str) -> None:
    """The kind's example alone (no other cost or constraint) on the first host it fits."""
    kind = registry.get(name)
    assert kind.example is not None, f"{name} has no example entry (cto.kinds.Kind.example)"
    for host in HOSTS:
        entry = kind.example(_host_context(host))
        if entry is not None:
            data = _host_data(host) | {"costs": [], "constraints": []}  # the kind alone, on the host's robot
            break
    else:
        pytest.fail(f"{name}'s example fits none of {', '.join(HOSTS)}")
    data["costs"] = [{"kind": name, **entry}] if section == "costs" else []
    data["constraints"] = [{"kind": name, **entry}] if section == "constraints" else []
    bad = _non_finite(_problem(host, data))
    assert not any(bad.values()), f"{name} on {host} at the default guess: non-finite entries {bad}"


@pytest.mark.parametrize("name", sorted(n for n in FAST_SHIPPED if Path(n).suffix == ".yaml"))
def test_shipped_problem_without_its_guess_is_finite(name: str) -> None:
    """Each fast shipped problem with its guess, solver and schedule removed (walker_step and
    runner_point divided by a distance of 0 through the cost of transport)."""
    bad = _non_finite(_problem(name, _host_data(name)))
    assert not any(bad.values()), f"{name} at the default guess: non-finite entries {bad}"
