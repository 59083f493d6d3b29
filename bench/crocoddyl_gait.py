"""crocoddyl's solo12 trot, run in crocoddyl's own venv (bench/crocoddyl_trot.py makes it and
starts this file there): never imported into cto's process, since crocoddyl pins its own
pinocchio.

    bench/.crocoddyl-venv/bin/python bench/crocoddyl_gait.py < trot.json > solved.json

Reads the trot from stdin (JSON written by crocoddyl_trot.py: the URDF, the feet's frames and
radius, the start configuration by joint name, μ, h, knots) and builds it with crocoddyl's
quadrupedal gait example (``crocoddyl.utils.quadruped.SimpleQuadrupedalGaitProblem``):
``DifferentialActionModelContactFwdDynamics`` with a ``ContactModel3D`` per stance foot, a
4-facet friction cone cost (``ResidualModelContactFrictionCone`` under an
``ActivationModelQuadraticBarrier``), swing-foot and CoM tracking, state and control
regularisation, explicit Euler steps of h, and an impulse model (no duration) at each
touch-down. The schedule is given: its ``createTrottingProblem``, ``support`` knots of four
feet then ``swing`` knots of FR+HL in the air, the same again with FL+HR; every step is the
stride long (the example's half first step is switched off), so the base advances one stride
per period. Solved by ``SolverFDDP`` from the start state held still (quasi-static controls).

Writes JSON to stdout: times (s), iterations, the versions, and per timed knot k (the running
models with a duration; the force of model k acts at state x_k) each foot's lowest point
(frame − r ẑ, m) and floor force (world, N; zero in the air).
"""

from __future__ import annotations

import json
import sys
import time

import crocoddyl
import numpy as np
import pinocchio
from crocoddyl.utils.quadruped import SimpleQuadrupedalGaitProblem

FREE_FLYER = ("x", "y", "z", "qx", "qy", "qz", "qw")  # pinocchio's order of a free-flyer's q


def configuration(model: pinocchio.Model, named: dict[str, float], root: str) -> np.ndarray:
    """q (nq,) from values by cto's joint names (``root.x`` ... ``root.qw``, then joint names)."""
    q = pinocchio.neutral(model)
    for name, value in named.items():
        joint, _, axis = name.partition(".")
        offset = FREE_FLYER.index(axis) if joint == root else 0
        q[model.joints[model.getJointId(joint)].idx_q + offset] = value
    return q


def main() -> None:
    spec = json.load(sys.stdin)
    start = time.perf_counter()
    model = pinocchio.buildModelFromUrdf(spec["urdf"], pinocchio.JointModelFreeFlyer(), spec["root"])
    q0 = configuration(model, spec["q0"], spec["root"])
    model.referenceConfigurations["standing"] = q0  # the example's regularisation reference
    x0 = np.concatenate([q0, np.zeros(model.nv)])
    gait = SimpleQuadrupedalGaitProblem(model, *(spec["feet"][name] for name in ("lf", "rf", "lh", "rh")))
    gait.mu = spec["mu"]
    gait.firstStep = False
    problem = gait.createTrottingProblem(
        x0, spec["stride"], spec["step_height"], spec["h"], spec["swing"], spec["support"]
    )
    solver = crocoddyl.SolverFDDP(problem)
    built = time.perf_counter()
    converged = solver.solve([x0] * (problem.T + 1), problem.quasiStatic([x0] * problem.T), spec["max_iter"], False)
    solved = time.perf_counter()

    data = model.createData()
    frames = [model.getFrameId(spec["feet"][name]) for name in ("lf", "rf", "lh", "rh")]
    below = np.array([0.0, 0.0, spec["radius"]])  # a sphere foot's lowest point is r under its frame
    points, forces, torques = [], [], []
    for x, u, action, datum in zip(solver.xs, solver.us, problem.runningModels, problem.runningDatas):
        if not hasattr(action, "differential"):
            continue  # an impulse model: a touch-down of no duration, its impulse is not a force
        pinocchio.framesForwardKinematics(model, data, x[: model.nq])
        points.append([data.oMf[i].translation - below for i in frames])
        contacts = datum.differential.multibody.contacts.contacts
        # the example names a foot's ContactModel3D "<frame>_contact"; in LOCAL_WORLD_ALIGNED its
        # data keeps λ, the world-aligned force, as f.linear
        names = [f"{model.frames[i].name}_contact" for i in frames]
        forces.append([np.array(contacts[n].f.linear) if n in contacts else np.zeros(3) for n in names])
        torques.append(np.abs(u).max())
    json.dump(
        {
            "converged": bool(converged),
            "iterations": solver.iter,
            "cost": solver.cost,
            "build_s": built - start,
            "solve_s": solved - built,
            "knots": len(points),
            "points": np.transpose(points, (1, 2, 0)).tolist(),  # (4, 3, K) m
            "forces": np.transpose(forces, (1, 2, 0)).tolist(),  # (4, 3, K) N
            "max_torque": float(max(torques)),
            "versions": {"crocoddyl": crocoddyl.__version__, "pinocchio": pinocchio.__version__},
        },
        sys.stdout,
    )


if __name__ == "__main__":
    main()
