"""The named row groups of g (cto.nlp.RowLayout): they tile g in the order of RowGroup, then one
group per constraint entry and per row-adding cost, and each group's rows are what its name says,
judged by the decision variables they read (the Jacobian's sparsity) and by their sizes. The
solver finds the complementarity form's rows and the switch products' rows by these names
(Nlp.form_rows, Nlp.switch_rows): a group added before them must move neither onto other rows.

Problems: the shipped brick (contacts, no passive element); the brick with a constraint and a
cost that adds rows (work slacks); a four-bar linkage (closure rows, no contact); the clutch
cart (switch products).
"""

from __future__ import annotations

from typing import Any

import casadi as ca
import numpy as np
import pytest
import yaml
from conftest import PROBLEMS, brick_data
from test_clutch import X_RELEASE, cart, joint_clutch
from test_loop_closure import four_bar

from cto.nlp import Nlp, RowGroup
from cto.passive.symbolic import variables as passive_variables
from cto.problem import Problem, load
from cto.transcription import transcribe


def brick_with_tasks() -> dict[str, Any]:
    data = brick_data()
    data["constraints"] = [{"kind": "stride", "joint": "x", "min": 0.3}]
    data["costs"] = [{"kind": "effort", "weight": 1.0}, {"kind": "cost_of_transport", "distance": "x"}]
    return data


# each case's problem data (None: the shipped brick), the kinds' groups that follow the
# transcription's, and the transcription's groups that have rows
PHYSICS = {"integration", "dynamics", "initial gap", "slack", "complementarity form"}
CASES = {
    "brick": (None, [], PHYSICS),
    "brick_tasks": (brick_with_tasks, ["constraints[0] stride", "costs.cost_of_transport"], PHYSICS),
    "four_bar": (lambda: four_bar(0.01, 8, "midpoint"), [], {"integration", "dynamics", "closure"}),
    "clutch_cart": (
        lambda: cart(joint_clutch("engaged"), X_RELEASE, 0.0, 6),
        [],
        {"integration", "dynamics", "slack", "complementarity form", "switch products"},
    ),
}
Built = tuple[Problem, Nlp, list[str], set[str]]


@pytest.fixture(scope="module", params=list(CASES))
def built(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Built:
    """(problem, its NLP, the kinds' groups and the transcription's non-empty groups expected) of each case."""
    make, kinds, filled = CASES[request.param]
    path = PROBLEMS / "brick.yaml"
    if make is not None:
        path = tmp_path_factory.mktemp(request.param) / "problem.yaml"
        path.write_text(yaml.safe_dump(make(), sort_keys=False))
    problem = load(path)
    return problem, transcribe(problem), kinds, filled


def row_reads(nlp: Nlp) -> list[set[str]]:
    """Per row of g: the names of the variable blocks it depends on."""
    owner = np.empty(nlp.layout.size, dtype=object)
    for name, block in nlp.layout.blocks.items():
        owner[block.slice] = name
    reads: list[set[str]] = [set() for _ in range(nlp.g.shape[0])]
    for r, c in zip(*ca.jacobian(nlp.g, nlp.x).sparsity().get_triplet()):
        reads[r].add(owner[c])
    return reads


def test_groups_tile_g_in_their_order(built: Built) -> None:
    """Consecutive slices from row 0 to the last row of g, the transcription's groups first and
    in RowGroup's order, then one group per constraint entry (named by its index and kind) and
    per cost that adds rows; form_rows and switch_rows are their groups."""
    _, nlp, kinds, filled = built
    slices = list(nlp.row_groups.values())
    assert [s.start for s in slices] == [0, *(s.stop for s in slices[:-1])]
    assert slices[-1].stop == nlp.g.shape[0] == len(nlp.lbg) == len(nlp.ubg)
    names = list(nlp.row_groups)
    assert names[: len(RowGroup)] == list(RowGroup)
    assert names[len(RowGroup) :] == kinds
    assert {n for n in RowGroup if nlp.row_groups[n].stop > nlp.row_groups[n].start} == filled
    assert nlp.form_rows == nlp.row_groups["complementarity form"]
    assert nlp.switch_rows == nlp.row_groups["switch products"]


def test_each_group_holds_the_rows_its_name_says(built: Built) -> None:
    """Sizes from the problem's dimensions and the variables each group reads: the integration
    and dynamics rows the states (and not the slacks), each α − G row its slack, the form only
    the pairs' two factors (α and H) and it alone ε, the initial gap and the boundary q, each
    switch product q and a passive variable, the time steps no state, each row-adding cost its
    own variables (``<name>.…``)."""
    problem, nlp, _, _ = built
    q, v = (nlp.layout.blocks[b] for b in ("q", "v"))
    N, reads = q.cols - 1, row_reads(nlp)
    rows = {name: reads[s] for name, s in nlp.row_groups.items()}
    read = {name: set().union(*r) for name, r in rows.items()}
    pairs = len(nlp.pair_index) // N
    assert len(rows["integration"]) == q.rows * N and len(rows["dynamics"]) == v.rows * N
    assert len(rows["slack"]) == len(rows["complementarity form"]) == pairs * N  # relaxed: α H ≤ ε, one row a pair
    assert len(rows["switch products"]) == nlp.switches.size1_out(0)

    assert {"q", "v"} <= read["integration"] and "v" in read["dynamics"]
    assert "slack" not in read["integration"] | read["dynamics"]
    assert all("slack" in r for r in rows["slack"])
    h_blocks = {b.name for b in nlp.layout.blocks.values() if any(c in range(b.slice.start, b.slice.stop) for c in nlp.pair_index[:, 1])}
    assert read["complementarity form"] <= {"slack"} | h_blocks
    assert read["initial gap"] <= {"q"} and read["boundary"] <= {"q"} and read["closure"] <= {"q", "v"}
    assert not read["time steps"] & {"q", "v", "u", "slack"}
    passive_blocks = {name for name, _ in passive_variables(problem)}
    assert all(r <= {"q"} | passive_blocks and r & passive_blocks for r in rows["switch products"])
    for c in problem.costs:
        if f"costs.{c.name}" in rows:
            assert all(any(b.startswith(f"{c.name}.") for b in r) for r in rows[f"costs.{c.name}"])

    in_p = set(ca.jacobian(nlp.g, nlp.p).sparsity().get_triplet()[0])
    assert in_p == set(range(nlp.form_rows.start, nlp.form_rows.stop))
