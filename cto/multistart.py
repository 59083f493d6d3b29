"""Several starts of one problem (``solver.multistart: K``): perturbed guesses, and which plan to keep.

Start 0 is the problem's own guess, so K starts never keep a worse plan than one. Start k ≥ 1
moves every decision variable of the guess by a smooth random curve in time, seeded by k (the
same K starts give the same plans on every machine):

    x_k = clip(x_0 + SPREAD · Σ_j a_kj sin(π j τ), lbx, ubx),   τ = column / last column,

on the scaled variables (order one: forces in units of m g, inputs of their limits), j = 1..3,
a_kj standard normal per row. The sines vanish at the first and last column, so the boundary
states stay as given; configurations move along the robot's tangent space (q ⊕ δ, unit
quaternions kept) and the time-step variables are left alone.

The plan kept is the best by status (solved, then solved_unphysical, inaccurate, not_converged),
then by objective (within a relative 1e-6: one optimum), then the lower start.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from cto.nlp import Layout
from cto.result import STATUS_RANK, Start
from cto.robot import Robot

SPREAD = 0.1  # scaled units: a tenth of each variable's scale
MODES = 3  # sines per row
OBJECTIVE_RTOL = 1e-6  # objectives closer than this (relative) are one optimum


def smooth_noise(rng: np.random.Generator, rows: int, cols: int) -> np.ndarray:
    """(rows, cols) Σ_j a_j sin(π j τ) over τ = 0..1 along the columns, zero at both ends."""
    if cols < 3:
        return np.zeros((rows, cols))
    tau = np.linspace(0.0, 1.0, cols)
    basis = np.sin(np.pi * np.arange(1, MODES + 1)[:, None] * tau[None, :])
    return rng.standard_normal((rows, MODES)) @ basis


def perturbed(layout: Layout, robot: Robot, x0: np.ndarray, lbx: np.ndarray, ubx: np.ndarray, fixed: np.ndarray, start: int) -> np.ndarray:
    """The guess of ``start`` (see the module docstring): ``x0`` itself for start 0. ``fixed``:
    indices of x left alone (the time-step variables)."""
    if start == 0:
        return x0.copy()
    rng = np.random.default_rng(start)
    x = x0.copy()
    for block in layout.blocks.values():
        if block.size == 0:
            continue
        step = SPREAD * smooth_noise(rng, robot.nv if block.name == "q" else block.rows, block.cols)
        part = x[block.slice].reshape((block.rows, block.cols), order="F")
        if block.name == "q":  # the step in m and rad, along the tangent space
            q = part * block.scale
            moved = np.column_stack([robot.integrate(q[:, k], step[:, k]) for k in range(block.cols)])
            x[block.slice] = (moved / block.scale).ravel(order="F")
        else:
            x[block.slice] = (part + step).ravel(order="F")
    x[fixed] = x0[fixed]
    return np.clip(x, lbx, ubx)


def best(starts: Sequence[Start]) -> int:
    """The position in ``starts`` of the plan to keep: the best status, then the lowest
    objective, where objectives within ``OBJECTIVE_RTOL`` of the lowest tie (the same optimum
    reached from two starts differs in round-off) and the lower start wins."""
    rank = max(STATUS_RANK.get(s.status, -1) for s in starts)
    ranked = [i for i, s in enumerate(starts) if STATUS_RANK.get(s.status, -1) == rank]
    lowest = min(starts[i].objective for i in ranked)
    tied = [i for i in ranked if starts[i].objective <= lowest + OBJECTIVE_RTOL * max(1.0, abs(lowest))]
    return min(tied, key=lambda i: starts[i].index)
