"""Keeping links out of surfaces: the ``body_clearance`` rows against the numeric geometry at
knots and chord midpoints, the rounds of :mod:`cto.keep_out` on hand-built plans, and a solve
whose link goes through a surface without them."""

from __future__ import annotations

import copy
import re
from typing import Any

import casadi as ca
import numpy as np
import pytest
from conftest import PROBLEMS
from test_bodies import trajectory

from cto import keep_out
from cto.bodies import PENETRATION_DEPTH, penetration
from cto.errors import SpecError
from cto.geometry_samples import link_samples
from cto.problem import Problem, compile_problem
from cto.spec import load_problem
from cto.spec.load import read_data
from cto.transcription import transcribe

FINGER = PROBLEMS / "finger.toml"


def finger(**changes: Any) -> Problem:
    data = copy.deepcopy(read_data(FINGER)[1])
    data["horizon"]["steps"] = 4
    for key, value in changes.items():
        data[key] = value
    return compile_problem(load_problem(FINGER, data))


def rows_at(problem: Problem, q: np.ndarray, name: str) -> np.ndarray:
    """The rows of group ``name`` at the trajectory q (nq, N+1), other variables zero."""
    nlp = transcribe(problem)
    x = nlp.layout.pack({"q": q}, np.zeros(nlp.layout.size))
    g = np.array(ca.Function("g", [nlp.x, nlp.p], [nlp.g])(x, 0.0)).ravel()
    return g[nlp.row_groups[name]]


def ellipse_gap(problem: Problem, q: np.ndarray, link: str, point: np.ndarray, radius: float) -> float:
    """A sphere's gap to the finger's ellipse by the numeric geometry (pinocchio, no CasADi)."""
    import pinocchio as pin

    robot = problem.robot
    surface = next(s for s in problem.surfaces if s.params.name == "ellipse")
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, robot.to_pinocchio_q(q))
    M = data.oMf[robot.link_frame_id(link)]
    E = data.oMf[robot.link_frame_id("ellipse")]
    p_W = M.rotation @ point + M.translation
    return surface.geometry.distance(surface.params, p_W, (E.rotation, E.translation))[0] - radius


def test_rows_are_each_spheres_gap_at_knots_one_to_n() -> None:
    points, radii = [[0.0, 0.0, 0.03], [0.0, 0.0, -0.02]], [0.007, 0.0]
    entry = {"kind": "body_clearance", "link": "distal", "surface": "ellipse", "points": points, "radii": radii}
    problem = finger(constraints=[entry])
    rng = np.random.default_rng(5)
    q = rng.uniform(-1.5, 1.5, (problem.robot.nq, problem.steps + 1))
    g = rows_at(problem, q, "constraints[0] body_clearance")
    # the ellipse rides on a link: knot rows only, knot k's spheres together, knots 1..N
    assert g.shape == (len(points) * problem.steps,)
    by_hand = [ellipse_gap(problem, q[:, k], "distal", np.array(c), r) for k in range(1, problem.steps + 1) for c, r in zip(points, radii)]
    np.testing.assert_allclose(g, by_hand, atol=1e-9)


def test_a_world_surface_has_rows_on_the_chords_too() -> None:
    """Against the fixed plane z = −0.25: the chord midpoint's gap is the mean of the ends' (a
    plane's gap is affine), one row per sphere and interval after the knot rows."""
    data = copy.deepcopy(read_data(FINGER)[1])
    data["horizon"]["steps"] = 3
    data["environment"]["surfaces"].append({"name": "table", "kind": "plane", "point": [0, 0, -0.25], "normal": [0, 0, 1]})
    data["constraints"] = [{"kind": "body_clearance", "link": "fingertip", "surface": "table"}]
    problem = compile_problem(load_problem(FINGER, data))
    (radius,) = link_samples(problem.robot.urdf_text, str(problem.robot.urdf.parent), True)[0]["fingertip"].radii
    rng = np.random.default_rng(7)
    q = rng.uniform(-1.5, 1.5, (problem.robot.nq, problem.steps + 1))
    g = rows_at(problem, q, "constraints[0] body_clearance")
    import pinocchio as pin

    data_ = problem.robot.model.createData()
    z = []
    for k in range(problem.steps + 1):
        pin.framesForwardKinematics(problem.robot.model, data_, problem.robot.to_pinocchio_q(q[:, k]))
        z.append(data_.oMf[problem.robot.link_frame_id("fingertip")].translation[2])
    knots = [z[k] + 0.25 - radius for k in range(1, problem.steps + 1)]
    chords = [0.5 * (z[k - 1] + z[k]) + 0.25 - radius for k in range(1, problem.steps + 1)]
    np.testing.assert_allclose(g, knots + chords, atol=1e-12)


@pytest.mark.parametrize(
    "entry, message",
    [
        ({"link": "distl", "surface": "ellipse"}, "constraints[0].link: 'distl' is not a link"),
        ({"link": "distal", "surface": "elipse"}, "constraints[0].surface: 'elipse' is not a surface"),
        ({"link": "distal", "surface": "ellipse", "points": [[0, 0, 0]], "radii": [0.1, 0.2]}, "constraints[0].radii: expected one radius per point (1), got 2"),
        ({"link": "palm", "surface": "ellipse"}, "constraints[0].points: link 'palm' has no URDF geometry to sample"),
    ],
)
def test_a_bad_entry_is_refused_at_its_key(entry: dict, message: str) -> None:
    with pytest.raises(SpecError, match=re.escape(message)):
        finger(constraints=[{"kind": "body_clearance", **entry}])


def test_a_round_keeps_out_the_link_that_went_through_and_only_that() -> None:
    problem = finger()
    rest = np.array([0.7, -1.4, 0.0])[:, None].repeat(problem.steps + 1, axis=1)
    assert penetration(problem, trajectory(problem, rest)).depth <= 0
    assert keep_out.next_round(problem, trajectory(problem, rest)) is None
    through = rest.copy()
    through[:2, 2] = [-0.3, 0.2]  # knot 2: the finger swung down into the ellipse
    plan = trajectory(problem, through)
    worst = penetration(problem, plan)
    assert worst.depth > PENETRATION_DEPTH
    more = keep_out.next_round(problem, plan)
    assert more is not None
    added = more.problem.constraints[len(problem.constraints):]
    assert {(p.link, p.surface) for _, p in added} <= {("proximal", "ellipse"), ("distal", "ellipse")}
    assert worst.link in {p.link for _, p in added}
    assert all(0 < len(p.points) <= keep_out.MOST_SAMPLES and len(p.radii) == len(p.points) for _, p in added)
    assert "kept" in more.note and worst.link in more.note
    # a second round adds no sample twice
    again = keep_out.next_round(more.problem, plan)
    if again is not None:
        for (_, p), (_, q_) in zip(added, again.problem.constraints[len(more.problem.constraints):]):
            assert not set(map(tuple, p.points)) & set(map(tuple, q_.points))


def test_the_added_rows_hold_the_samples_they_name_out_of_the_surface() -> None:
    """Each added sphere's row is its gap: negative at the knot that went through."""
    problem = finger()
    q = np.array([0.7, -1.4, 0.0])[:, None].repeat(problem.steps + 1, axis=1)
    q[:2, 2] = [-0.3, 0.2]
    more = keep_out.next_round(problem, trajectory(problem, q))
    assert more is not None
    i = len(problem.constraints)
    g = rows_at(more.problem, q, f"constraints[{i}] body_clearance")
    assert g.min() < -PENETRATION_DEPTH


@pytest.mark.slow  # two solves of the finger, ~45 s
def test_keep_out_takes_the_finger_out_of_the_ellipse_it_went_through() -> None:
    """finger_no_gravity's default plan spins the ellipse with the distal link inside it; with
    ``keep_out`` the planner adds clearance rows for that link and the plan keeps it out."""
    from cto.pipeline import plan
    from cto.result import BODIES_CHECK

    path = PROBLEMS / "finger_no_gravity.toml"
    data = read_data(path)[1]
    through = plan(compile_problem(load_problem(path, data))).result
    assert BODIES_CHECK in [c.name for c in through.verdict.failing()]
    data = copy.deepcopy(data)
    data["environment"].setdefault("bodies", {})["keep_out"] = True
    kept = plan(compile_problem(load_problem(path, data)))
    r = kept.result
    assert any("kept distal out of ellipse" in a for a in r.adaptations)
    assert r.verdict.check(BODIES_CHECK).ok and r.residuals.worst() <= 1e-6
    assert any(p.link == "distal" for _, p in kept.problem.constraints)
    assert r.status == "solved"
