"""Links a plan puts through a surface become contacts with it, and the problem is solved again.

The NLP knows the problem's contacts only; a finger's middle link may pass through the ellipse
its tip spins, a hopper's shank through the floor. The body check (:mod:`cto.bodies`) finds
that after the solve. :mod:`cto.keep_out` answers it with clearance rows, which forbid the
touch; often the task needs it (the finger spins the ellipse with its knuckle). Under
``environment.bodies.contacts: auto`` the planner instead

1. solves; if a link's samples are deeper than the check's tolerance in a surface,
2. adds the link as a contact with that surface (``geometry: link``: a contact per sample of
   its URDF geometry, :func:`cto.model.build_model`), its friction the smallest of the
   problem's contacts on that surface (of all its contacts where none is), and
3. solves the new problem from its own guess along the whole schedule (a plan with the link
   through the surface is far from any plan without: the first round's point is not a start),
4. at most :data:`ROUNDS` times, while a link goes through a surface.

Off by default, by measurement (docs/suite.md, group "plans with a link through a surface, again
with environment.bodies.contacts: auto", 2 cores, 120 s per solve): of the seven plans that put a
link through a surface, the two fingers of P2 become solved and physical (the distal link spins
the ellipse, at its target speed); arm_push_box's round fails within its caps and the earlier
plan stands; hopper_hop's shank is inside the floor at the start (not added); both grippers and
gripper_lift_ball6 time out (rounds of five link pairs, a box palm among them, from the guess).

A round's plan replaces the earlier one unless it ranks lower (:data:`cto.result.STATUS_RANK`);
the summary says what was added either way. The result file records the added contacts
(:attr:`cto.io.record.RunRecord.added_contacts`), so that checking or replaying it builds the same
physics. A link whose geometry has more samples than :data:`cto.model.MOST_LINK_CONTACTS`, or
that is inside the surface at knot 0 already (a hopper's thick shank ending at a point foot: its
contact could never hold at the given start), is not added; the note says so.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from cto.bodies import PENETRATION_DEPTH, sample_depths
from cto.geometry_samples import link_samples
from cto.model import MOST_LINK_CONTACTS
from cto.problem import Problem, compile_problem
from cto.result import Result
from cto.spec.model import ContactSpec

ROUNDS = 2  # rounds of added contacts at most
MAX_ITER = 1000  # Ipopt iterations per stage of a round at most (arm_push_box's first ran 3,000)
START_DEPTH = 1e-6  # m: a link this deep in a surface at knot 0 cannot be a contact of it (φ ≥ 0 fails there)


@dataclass(frozen=True)
class Round:
    """The problem with the round's contacts added (None: none could be), and the note the
    summary shows."""

    problem: Problem | None
    note: str


def next_round(problem: Problem, result: Result) -> Round | None:
    """The problem with a ``geometry: link`` contact for every (link, surface) the plan puts
    deeper than the body check's tolerance, or None when none is; a round without a problem
    when none of them can be added (too many samples, or inside the surface at knot 0)."""
    pf = problem.file
    samples = link_samples(problem.robot.urdf_text, str(problem.robot.urdf.parent), contact=True)[0]
    names = {c.name for c in pf.spec.contacts}
    deepest: dict[tuple[str, str], float] = {}  # the body check's samples: the verdict's depth
    for link, surface, _, depth in sample_depths(problem, result):
        key = (link, surface.params.name)
        deepest[key] = max(deepest.get(key, 0.0), float(depth.max()))
    at_start = {  # the spheres that would be the contacts
        (link, surface.params.name): float(depth.max())
        for link, surface, where, depth in sample_depths(problem, result, contact=True) if where == 0.0
    }
    added, said, skipped = [], [], []
    for (link, surface), depth in sorted(deepest.items()):
        if depth <= PENETRATION_DEPTH:
            continue
        if len(samples[link].points) > MOST_LINK_CONTACTS:
            skipped.append(f"{link} ({len(samples[link].points)} samples, more than {MOST_LINK_CONTACTS})")
            continue
        if at_start.get((link, surface), 0.0) > START_DEPTH:
            skipped.append(f"{link} (inside {surface} at the start: the geometry does not fit the problem's contacts)")
            continue
        name = _free_name(f"{link}_{surface}", names)
        names.add(name)
        added.append(ContactSpec(name=name, link=link, geometry="link", surface=surface, friction=_friction(problem, surface)))
        said.append(f"{link} on {surface} ({1000 * depth:.3g} mm deep)")
    if not added:
        return None if not skipped else Round(None, "a link through a surface: not made a contact: " + ", ".join(skipped))
    spec = replace(pf.spec, contacts=pf.spec.contacts + tuple(added))
    wider = compile_problem(replace(pf, spec=spec, added_contacts=pf.added_contacts + tuple(added)))
    note = "a link through a surface: made " + ", ".join(said) + " contacts; solved again from the guess"
    if skipped:
        note += "; not " + ", ".join(skipped)
    return Round(wider, note)


def as_entry(contact: ContactSpec) -> dict[str, object]:
    """An added contact as a problem file's entry (what the result file records)."""
    return {"name": contact.name, "link": contact.link, "geometry": contact.geometry,
            "surface": contact.surface, "friction": contact.friction}


def _friction(problem: Problem, surface: str) -> float:
    """The smallest friction coefficient of the problem's contacts on ``surface``, or of all its
    contacts where none touches it (0 where the problem has none)."""
    on = [c.spec.friction for c in problem.contacts if c.surface.name == surface]
    every = [c.spec.friction for c in problem.contacts]
    return min(on or every or [0.0])


def _free_name(name: str, taken: set[str]) -> str:
    """``name``, or ``name_2``, ``name_3``, … where it is taken."""
    out, i = name, 1
    while out in taken or any(t.startswith(out + ".") for t in taken):
        i += 1
        out = f"{name}_{i}"
    return out
