"""Keep bodies out of surfaces: constraint generation from the body check.

The NLP knows the problem's contacts only; the rest of a link may pass through a surface (a
finger's middle link through the ellipse it spins, a gripper's palm through the floor). The
body check (:mod:`cto.bodies`) finds that after the solve. Constraining every sample of every
link against every surface up front would add rows that almost all plans never need, so the
planner adds them where a plan needs them, as a cutting-plane method does:

1. solve; if a link's samples reach into a surface (depth > 0 at a knot or chord midpoint),
2. add a ``body_clearance`` entry (:mod:`cto.constraints.body_clearance`) per such (link,
   surface) with the link's samples that come within :data:`NEAR` of it (at most
   :data:`MOST_SAMPLES`, the deepest; against a surface of the link's own contacts its skeleton's,
   radius 0, as the body check judges it), and solve again from the plan along the last
   :data:`TAIL` stages of the schedule;
3. repeat, at most :data:`ROUNDS` times, while a link goes through a surface.

Each round says in the summary what it kept out (the first stage of a round carries the note);
a round whose plan ranks below the one before it is on record, and the earlier plan stands.

Off by default (``environment.bodies.keep_out: true`` turns it on), by measurement on the seven
problems whose default plans put a link through a surface (2 cores, beside other solves):

* finger_no_gravity (distal through the ellipse): solved and physical, 597 iterations, 29 s
  (was 89) -- but the physical optimum found leaves the ellipse at rest (objective 9, the
  spin cost of no spin, against 0.001 with the link through it);
* finger: 892 iterations, 29 s, still unphysical (energy from the discretisation) and not
  spinning either; with the rod's surface samples instead of its capsule's spheres it once
  ended solved, spinning it at part speed (objective 3.24), 888 iterations, 86 s;
* gripper_lift (both fingers 31-33 mm into the ball): still unphysical, 2,635 iterations, 184 s;
  gripper_lift_ball6: still unphysical, 6,479 iterations, 840 s;
* arm_push_box (the lower link 411 mm under the floor): the round failed (6,000 iterations of
  iteration caps), the earlier plan stands, 165 s instead of 22;
* hopper_hop (the shank 12 mm into the floor): still inaccurate, 1,469 iterations.

Solving the whole schedule again from the problem's guess with the rows (instead of the tail
from the plan) did no better: arm_push_box infeasible at the first stage, finger unphysical.
A plan whose link is far through a surface is far from any plan that keeps it out, and the
problem's contacts (a fingertip alone, to spin an ellipse the finger's links are in the way
of) often cannot do the task physically: the honest fix is then a contact on the link.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from cto.bodies import deepest
from cto.constraints.base import CONSTRAINTS
from cto.constraints.body_clearance import BodyClearanceParams
from cto.geometry_samples import link_samples
from cto.problem import Problem
from cto.result import BODIES_CHECK, Result

ROUNDS = 2  # rounds of added clearance rows at most
NEAR = 0.02  # m: a link's samples this close to the surface it went through are kept out too
MOST_SAMPLES = 32  # per (link, surface) and round, the deepest
TAIL = 2  # the re-solve runs the schedule's last stages from the plan: (ε_last relaxed, exact)
MAX_ITER = 1000  # Ipopt iterations per stage of a round at most (gripper_lift_ball6's ran 3,000 twice)


@dataclass(frozen=True)
class Round:
    """The problem with the round's entries added, and the note the summary shows."""

    problem: Problem
    note: str


def needed(result: Result) -> bool:
    """Whether the plan puts a link through a surface beyond the body check's tolerance."""
    return result.verdict.fails(BODIES_CHECK)


def next_round(problem: Problem, result: Result) -> Round | None:
    """The problem with clearance entries for every (link, surface) the plan passes through
    (samples already kept out are not added again), or None when there are none to add."""
    kind = CONSTRAINTS.get("body_clearance")
    kept: dict[tuple[str, str], set[tuple[float, ...]]] = {}  # (link, surface) -> sample centres already kept out
    for k, p in problem.constraints:
        if k is kind and p.points:
            kept.setdefault((p.link, p.surface), set()).update(_key(c) for c in np.asarray(p.points))
    samples = link_samples(problem.robot.urdf_text, str(problem.robot.urdf.parent), True)[0]
    own = {(c.spec.link, c.surface.name) for c in problem.contacts}  # checked by the skeleton: radii 0
    added, said = [], []
    for (link, surface), depth in sorted(deepest(problem, result, rods=True).items()):
        if depth.max() <= 0.0:
            continue
        points = samples[link].points
        old = kept.get((link, surface), set())
        fresh = [i for i in np.argsort(-depth) if depth[i] > -NEAR and _key(points[i]) not in old]
        chosen = fresh[:MOST_SAMPLES]
        if not chosen:
            continue
        centres = tuple(tuple(float(c) for c in points[i]) for i in chosen)
        radii = tuple(0.0 if (link, surface) in own else float(samples[link].radii[i]) for i in chosen)
        added.append((kind, BodyClearanceParams(link=link, surface=surface, points=centres, radii=radii)))
        said.append(f"{link} out of {surface} ({len(chosen)} samples, {1000 * float(depth.max()):.3g} mm deep)")
    if not added:
        return None
    note = "a link through a surface: kept " + ", ".join(said) + "; solved again from the plan"
    return Round(replace(problem, constraints=problem.constraints + tuple(added)), note)


def _key(point: np.ndarray) -> tuple[float, ...]:
    """A sample centre (3,) as a set key, rounded to 1e-12 m."""
    return tuple(float(c) for c in np.round(point, 12))
