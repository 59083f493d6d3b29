"""Lints: problems that load and build but that a solve handles badly or not at all.

Each lint is a small function of a compiled problem that yields :class:`Finding` s, registered
in :data:`LINTS`; ``cto check`` and ``cto solve`` run them all after the problem is compiled and
before the NLP is built. A finding is a *warning* (the solve may still succeed; one line on
stderr) or an *error* (it cannot: the CLI refuses the file in one line, exit 2). Everything
here is numeric (numpy and pinocchio, no CasADi).

The lints and their thresholds:

``time_scale``
    The robot's natural time T_nat = √(L/g), with L the diameter of its moving links' origins,
    its contact points and its CoM at the reference configuration (:func:`reference_q`): about
    how long it takes to fall its own size. A step h longer than ``STEP_TOO_LONG`` × T_nat lets
    the robot fall ½ g h² = 5 · 10³ L in one step with nothing in between (the step is no
    longer a discretisation of the motion), a step shorter than T_nat / ``STEP_TOO_SHORT`` moves
    it ~10⁻⁶ L per step (the rows are scaled so that Ipopt's tolerances are met by noise);
    likewise a horizon T = N h longer than ``HORIZON_TOO_LONG`` × T_nat or shorter than
    T_nat / ``HORIZON_TOO_SHORT``. Free steps warn when every allowed h lies outside. The
    shipped problems have h / T_nat between 0.01 and 0.4 and T / T_nat between 0.3 and 8, at
    least ten times inside every bound.
``steps``
    One step is an error: the start and the end are one interval apart, nothing between them
    (the brick on one step: CasADi's "NLP is overconstrained", then not_converged). Fewer than
    ``FEW_STEPS`` a warning: too few knots for a contact to make and break. CasADi's own count
    (equality rows, complementarity pairs and fixed variables against all variables) is no
    test: the four-corner brick solves on 5 steps of 0.1 s where it counts 202 against 201.
``start_inside``
    A contact point of the initial configuration deeper than ``START_DEPTH`` inside its surface,
    when the initial q fixes every coordinate that moves it: φ(q₀) ≥ 0 is a row at knot 0, and
    q₀ is held by bounds, so the NLP is infeasible (an error). A contact that a free coordinate
    moves is not judged (the solver may move it out).
``end_inside``, ``end_hovering``
    The same at a final q that fixes a contact's coordinates: deeper than ``START_DEPTH`` inside
    is an error (φ ≥ 0 at knot N); above the surface by less than ``HOVER`` a warning, since the
    contact then cannot carry load at knot N (λ φ = 0 to the residual tolerance): a stand
    written to five digits (the suite's hopper 0.46 µm above the floor ended ``inaccurate``).
``free_height``
    A floating base, or a translation-only chain of sliders from the world with one along
    gravity, whose height (or vertical velocity) at the start is given neither in ``initial``
    nor in ``final`` nor tied by a constraint that repeats the start at the end (``periodic``,
    ``symmetric``): the solver picks the start, and a start higher than the plan needs pays for
    the motion with its own potential energy (a warning).
``weak_actuator``
    An actuated joint whose effort is below its static gravity torque at the initial
    configuration (pinocchio's RNEA at v = a = 0) where nothing else can hold it: on a robot
    without a floating base and without passive elements, a joint no contact's chain reaches
    (contact forces give it no generalized force) and not at a joint limit. Its torque must be
    known: every coordinate of the initial q given, or a slider whose ancestors are all sliders
    (its load m g · axis does not depend on q). A warning: the robot cannot hold the pose, it
    may still swing or fall through the plan.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from cto.registry import Registry
from cto.result import RESIDUAL_TOLERANCE
from cto.spec import Where

if TYPE_CHECKING:
    from cto.problem import Problem

STEP_TOO_LONG = 100.0
STEP_TOO_SHORT = 1000.0
HORIZON_TOO_LONG = 1000.0
HORIZON_TOO_SHORT = 100.0
FEW_STEPS = 5
# m: the plan's gaps must hold to the residual tolerance, knot 0's too, so a fixed start deeper
# than that inside its surface can never be solved (go1_walk's SRDF stand 26 µm inside the floor:
# every stage Infeasible_Problem_Detected, 282 iterations, not_converged)
START_DEPTH = RESIDUAL_TOLERANCE
HOVER = 1e-4  # m: a fixed end this close above a surface was meant to touch it
AT_LIMIT = 1e-6  # m or rad: a joint this close to a limit may rest on it
VERTICAL = 0.5  # |cos| of the angle between a slider's axis and gravity: within 60° of vertical


@dataclass(frozen=True)
class Finding:
    """One lint's finding at a key path of the problem file."""

    where: Where
    message: str
    error: bool = False

    def __str__(self) -> str:
        path = f"{self.where.source}: {self.where.key_path}" if self.where.key_path else self.where.source
        return f"{path}: {self.message}"


Lint = Callable[["Problem"], Iterator[Finding]]
LINTS: Registry[Lint] = Registry("lint")


def lint(problem: Problem) -> list[Finding]:
    """Every registered lint's findings, in the lints' name order."""
    return [f for name in LINTS.names() for f in LINTS.get(name)(problem)]


def check(problem: Problem) -> list[Finding]:
    """The warnings of :func:`lint`; the first error, if any, raised as a SpecError."""
    findings = lint(problem)
    for f in findings:
        if f.error:
            raise f.where.error(f.message)
    return findings


def reference_q(problem: Problem) -> np.ndarray:
    """The initial configuration (nq,): the coordinates ``initial.q`` gives, pinocchio's neutral
    configuration elsewhere."""
    robot = problem.robot
    q = robot.neutral()
    for name, value in problem.initial.q.items():
        q[robot.coordinate_index[name]] = value
    return robot.normalize(q)


def characteristic_length(problem: Problem, q: np.ndarray) -> float:
    """L (m): the diameter of the moving links' origins, the contact points and the CoM at q."""
    robot = problem.robot
    model = robot.model.copy()
    data = model.createData()
    qp = robot.to_pinocchio_q(q)
    pin.forwardKinematics(model, data, qp)
    pin.updateFramePlacements(model, data)
    points = [pin.centerOfMass(model, data, qp)]
    for link in robot.links:
        if link.joint >= 0:
            points.append(data.oMf[robot.link_frame_id(link.name)].translation.copy())
    for c in problem.contacts:
        M = data.oMf[robot.link_frame_id(c.spec.link)]
        points.append(M.translation + M.rotation @ np.asarray(c.spec.point))
    p = np.array(points)
    return float(np.max(np.linalg.norm(p[:, None, :] - p[None, :, :], axis=-1)))


def _given(problem: Problem, block: str) -> set[str]:
    """The names of q's (``block`` 'q') or v's rows that the start fixes or a constraint ties to
    the end, or that the end fixes."""
    robot = problem.robot
    names = set(getattr(problem.initial, block)) | set(getattr(problem.final, block))
    for _, params in problem.constraints:
        repeats = getattr(params, "repeats", None)
        if repeats is not None:
            names |= repeats(robot.coordinate_names, robot.velocity_names)[0 if block == "q" else 1]
    return names


@LINTS.register("time_scale")
def time_scale(problem: Problem) -> Iterator[Finding]:
    g = float(np.linalg.norm(problem.gravity))
    length = characteristic_length(problem, reference_q(problem))
    if g == 0.0 or length == 0.0:  # no natural time scale
        return
    t_nat = np.sqrt(length / g)
    params = problem.time_step[1]
    h_lo, h_hi = params.step_range(problem.steps)
    where = problem.file.where().key("horizon").key("time_step")
    scale = f"the robot's natural time √(L/g) = {t_nat:.3g} s (L = {length:.3g} m)"
    step = f"h = {h_lo:g} s" if h_lo == h_hi else f"every h in [{h_lo:g}, {h_hi:g}] s"
    if h_lo > STEP_TOO_LONG * t_nat:
        yield Finding(where, f"{step} is more than {STEP_TOO_LONG:g} × {scale}: each step is longer than any motion of it")
    elif h_hi < t_nat / STEP_TOO_SHORT:
        yield Finding(where, f"{step} is less than 1/{STEP_TOO_SHORT:g} of {scale}: each step moves it by noise")
    T_lo, T_hi = problem.steps * h_lo, problem.steps * h_hi
    horizon = f"the horizon N h = {T_lo:g} s" if T_lo == T_hi else f"the horizon N h ∈ [{T_lo:g}, {T_hi:g}] s"
    if STEP_TOO_LONG * t_nat < h_lo or h_hi < t_nat / STEP_TOO_SHORT:
        return  # one line for one mistake
    if T_lo > HORIZON_TOO_LONG * t_nat:
        yield Finding(where, f"{horizon} is more than {HORIZON_TOO_LONG:g} × {scale}")
    elif T_hi < t_nat / HORIZON_TOO_SHORT:
        yield Finding(where, f"{horizon} is less than 1/{HORIZON_TOO_SHORT:g} of {scale}: nothing can happen in it")


@LINTS.register("steps")
def steps(problem: Problem) -> Iterator[Finding]:
    where = problem.file.where().key("horizon").key("steps")
    if problem.steps < 2:
        yield Finding(where, "1 step is no trajectory: the start and the end one interval apart (use at least 2, "
                      f"{FEW_STEPS} or more for contact to make and break)", error=True)
    elif problem.steps < FEW_STEPS:
        yield Finding(where, f"{problem.steps} steps are few for contact to make and break (at least {FEW_STEPS} are usual)")


@LINTS.register("start_inside")
def start_inside(problem: Problem) -> Iterator[Finding]:
    return _inside(problem, "initial", reference_q(problem), "at knot 0", "start")


@LINTS.register("end_inside")
def end_inside(problem: Problem) -> Iterator[Finding]:
    return _inside(problem, "final", final_q(problem), "at the last knot", "end")


def _inside(problem: Problem, which: str, q: np.ndarray, knot: str, end: str) -> Iterator[Finding]:
    """An error per contact that the ``which`` state fixes deeper than START_DEPTH inside its surface."""
    where = problem.file.where().key(which).key("q")
    for name, surface, phi in _fixed_gaps(problem, getattr(problem, which).q, q):
        if phi < -START_DEPTH:
            yield Finding(
                where,
                f"puts contact {name!r} {1000 * -phi:.3g} mm inside surface {surface!r}: φ ≥ 0 {knot} "
                f"cannot hold with this {end} fixed (raise it out of the surface)",
                error=True,
            )


@LINTS.register("end_hovering")
def end_hovering(problem: Problem) -> Iterator[Finding]:
    where = problem.file.where().key("final").key("q")
    for name, surface, phi in _fixed_gaps(problem, problem.final.q, final_q(problem)):
        if 0.0 < phi < HOVER:
            yield Finding(
                where,
                f"leaves contact {name!r} {1e6 * phi:.3g} µm above surface {surface!r}: it cannot carry load at the "
                "last knot (λ φ = 0); to stand there, put it on the surface to 1e-9 m",
            )


def final_q(problem: Problem) -> np.ndarray:
    """The final configuration (nq,): ``final.q``'s coordinates over :func:`reference_q`'s."""
    robot, q = problem.robot, reference_q(problem)
    for name, value in problem.final.q.items():
        q[robot.coordinate_index[name]] = value
    return robot.normalize(q)


def _fixed_gaps(problem: Problem, given_q: dict[str, float], q: np.ndarray) -> Iterator[tuple[str, str, float]]:
    """(contact, surface, φ (m)) at configuration ``q`` of every contact whose coordinates
    ``given_q`` all fixes (a contact that a free coordinate moves is not judged)."""
    from cto.pinocchio_model import PinocchioModel  # numeric: pinocchio and each geometry's numpy reference

    robot, given = problem.robot, set(given_q)
    if not problem.contacts:
        return
    model = PinocchioModel(problem)
    model.at(q)
    for i, c in enumerate(problem.contacts):
        if any(c.chain[j.idx_v] and not set(j.coordinate_names) <= given for j in robot.joints):
            continue
        yield c.spec.name, c.surface.name, float(model.contact(i).phi)


def _slider_chain(problem: Problem, index: int) -> bool:
    """Joint ``index`` and all its ancestors are prismatic: its world axis does not turn with q."""
    joints = problem.robot.joints
    while index >= 0:
        if joints[index].kind != "prismatic":
            return False
        index = joints[index].parent
    return True


def _world_axis(problem: Problem, index: int) -> np.ndarray:
    """A one-DOF joint's axis (3,) in the world at the neutral configuration."""
    robot = problem.robot
    data = robot.model.createData()
    pin.forwardKinematics(robot.model, data, pin.neutral(robot.model))
    return data.oMi[index + 1].rotation @ robot.joints[index].axis


@LINTS.register("free_height")
def free_height(problem: Problem) -> Iterator[Finding]:
    g = np.asarray(problem.gravity, dtype=float)
    if not np.any(g):
        return
    down = g / np.linalg.norm(g)
    robot = problem.robot
    q_given, v_given = _given(problem, "q"), _given(problem, "v")
    heights: list[tuple[list[str], list[str]]] = []  # (height coordinates, vertical velocities)
    for i, j in enumerate(robot.joints):
        if j.kind == "free_flyer" and j.parent < 0:
            axis = int(np.argmax(np.abs(down)))
            heights.append(([j.coordinate_names[axis]], list(j.velocity_names[:3])))
        elif j.kind == "prismatic" and _slider_chain(problem, i) and abs(_world_axis(problem, i) @ down) >= VERTICAL:
            heights.append(([j.name], [j.name]))
    at = problem.file.where().key("initial")
    for qs, vs in heights:
        if not any(n in q_given for n in qs):
            yield Finding(
                at.key("q"),
                f"the start's height {qs[0]!r} is free (given nowhere, not repeated at the end): the solver may "
                "start the robot higher than meant and spend its potential energy (give it in initial.q or final.q)",
            )
        elif not any(n in v_given for n in vs):
            yield Finding(
                at.key("v"),
                f"the start's vertical velocity ({', '.join(vs)}) is free: the solver may start the robot falling "
                "or rising (give it in initial.v or final.v)",
            )


@LINTS.register("weak_actuator")
def weak_actuator(problem: Problem) -> Iterator[Finding]:
    robot = problem.robot
    if robot.floating_base or problem.passive or any(j.kind == "free_flyer" for j in robot.joints):
        return
    q = reference_q(problem)
    model = robot.model.copy()
    model.gravity = pin.Motion(np.asarray(problem.gravity, dtype=float), np.zeros(3))
    data = model.createData()
    tau = pin.rnea(model, data, robot.to_pinocchio_q(q), np.zeros(robot.nv), np.zeros(robot.nv))
    complete = set(robot.coordinate_names) <= set(problem.initial.q)
    limits = {lim.joint: lim for lim in problem.limits}
    at = problem.file.where().key("robot").key("actuators")
    for k, a in enumerate(problem.actuators):
        i = robot.joint_index[a.joint]
        j = robot.joints[i]
        if any(c.chain[j.idx_v] for c in problem.contacts):
            continue
        if not (complete or _slider_chain(problem, i)):
            continue
        lim = limits.get(a.joint)
        if lim is not None and min(q[j.idx_q] - lim.lower, lim.upper - q[j.idx_q]) <= AT_LIMIT:
            continue
        need = abs(float(tau[j.idx_v]))
        if need > a.effort:
            unit = "N" if j.kind == "prismatic" else "N m"
            yield Finding(
                at.index(k).key("effort"),
                f"{a.effort:g} {unit} cannot hold {a.joint!r} against gravity at the start ({need:.3g} {unit} needed, "
                "and no contact can help it)",
            )
