"""cto's NLP in the stage-by-stage form of fatrop, and a solver over it for :class:`cto.solver.Solver`.

fatrop (CasADi's ``nlpsol`` plugin) is an interior-point method whose linear algebra is a
Riccati recursion over the stages of an optimal control problem. It needs the NLP written as

    x = [X_0, U_0, X_1, U_1, …, X_K],   g = [X_1 − F_0(X_0, U_0), c_0(X_0, U_0), X_2 − F_1(…), c_1, …, c_K(X_K)]

every path row c_s reading only stage s, the gap-closing rows X_{s+1} − F_s with an identity
on X_{s+1}, and a Lagrangian Hessian without entries between stages. cto's transcription is
implicit (backward Euler: the rows of interval k read the knots k−1 and k at once) and keeps
each variable block for all knots together, so no permutation of x and g has that shape.
:func:`lift` gets it by copying instead of reordering: a variable lives in the stage
where it first appears (its *home*: interval k's forces, inputs and slacks, and knot k's q
and v, live in stage k−1), and every later stage that reads it gets a copy as a state,
carried by a gap-closing row X_{s+1, j} = X_{s, j} (or = U_{s, j} at its home). The lifted
NLP has the same solutions; one free h or the knot-0 state of a mirror constraint become
states carried over the whole horizon. What cannot be lifted so is an objective whose
Hessian couples stages (the cost of transport divides the work of every interval by the
stride): :class:`NotStaged` says which.

Measured (``bench/backends.py``, docs/benchmarks.md): Ipopt on the lifted NLP finds the same optima, and
fatrop solves the contact-free double pendulum as Ipopt does (28 iterations, the same optimum),
but on every contact problem fatrop regularises its Hessian in nearly every iteration (the
complementarity pairs are degenerate), crawls, and does not converge; cto does not use it, and
the lift lives here, beside the bench that measures it.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from cto.errors import CtoError
from cto.nlp import Nlp


class NotStaged(CtoError):
    """The NLP cannot be written stage by stage (the reason says where it couples stages)."""


@dataclass(frozen=True)
class Staged:
    """An NLP lifted stage by stage (module docstring).

    ``home`` (n,): index in the lifted x of each original variable; ``source`` (n',): the
    original variable each lifted one is or copies; ``row`` (m,): index in the
    lifted g of each original row; ``nx``, ``nu``, ``ng`` (K+1,): states, controls and path rows
    of each stage, in fatrop's sense.
    """

    x: ca.SX
    g: ca.SX
    f: ca.SX
    p: ca.SX
    home: np.ndarray
    source: np.ndarray
    row: np.ndarray
    nx: list[int]
    nu: list[int]
    ng: list[int]

    @property
    def N(self) -> int:
        return len(self.nx) - 1

    def lift_x(self, value: np.ndarray, copies: float | None = None) -> np.ndarray:
        """A lifted vector from an original one: a copy gets the value of what it copies
        (``copies`` instead, if given: ±inf bounds, 0 multipliers)."""
        out = np.asarray(value, dtype=float)[self.source]
        if copies is not None:
            out[np.setdiff1d(np.arange(out.size), self.home)] = copies
        return out

    def lift_g(self, value: np.ndarray, gap: float) -> np.ndarray:
        """A lifted row vector: the original rows' values, ``gap`` on the gap-closing rows."""
        out = np.full(self.g.shape[0], gap, dtype=float)
        out[self.row] = value
        return out


def lift(nlp: Nlp, steps: int) -> Staged:
    """The stage-by-stage form of ``nlp`` (module docstring); raises :class:`NotStaged`."""
    n, m = nlp.x.shape[0], nlp.g.shape[0]
    J = ca.jacobian(nlp.g, nlp.x).sparsity()
    rows_of, cols_of = (np.array(a, dtype=int) for a in J.get_triplet())
    home = _home_stages(nlp, steps, rows_of, cols_of, m)
    row_stage = np.zeros(m, dtype=int)
    np.maximum.at(row_stage, rows_of, home[cols_of])
    last = home.copy()
    np.maximum.at(last, cols_of, row_stage[rows_of])
    K = int(max(home.max(initial=0), row_stage.max(initial=0)))

    x_orig = [nlp.x[i] for i in range(n)]
    x_parts: list[ca.SX] = []
    g_parts: list[ca.SX] = []
    sources: list[int] = []
    home_index, row_index = np.empty(n, dtype=int), np.empty(m, dtype=int)
    states = [[i for i in range(n) if home[i] < s <= last[i]] for s in range(K + 2)]
    copies = {(s, i): ca.SX.sym(f"copy_{s}_{i}") for s in range(K + 1) for i in states[s]}
    nx, nu, ng = [], [], []
    for s in range(K + 1):
        controls = [i for i in range(n) if home[i] == s]
        home_index[controls] = len(sources) + len(states[s]) + np.arange(len(controls))
        x_parts += [copies[s, i] for i in states[s]] + [x_orig[i] for i in controls]
        sources += states[s] + controls
        # first the gap-closing rows into the next stage's states, in their order:
        # X_{s+1,i} = X_{s,i} or, at i's home, U_{s,i}; then this stage's own rows
        g_parts += [copies[s + 1, i] - (copies[s, i] if home[i] < s else x_orig[i]) for i in states[s + 1]]
        path = np.flatnonzero(row_stage == s)
        row_index[path] = sum(p.shape[0] for p in g_parts) + np.arange(path.size)
        if path.size:
            read = [x_orig[i] for i in states[s]]
            copy = [copies[s, i] for i in states[s]]
            rows = nlp.g[path.tolist()]
            g_parts.append(ca.substitute(rows, ca.vertcat(*read), ca.vertcat(*copy)) if read else rows)
        nx.append(len(states[s]))
        nu.append(len(controls))
        ng.append(int(path.size))
    _check_objective(nlp, home)
    return Staged(
        x=ca.vertcat(*x_parts),
        g=ca.vertcat(*g_parts),
        f=nlp.f,
        p=nlp.p,
        home=home_index,
        source=np.array(sources, dtype=int),
        row=row_index,
        nx=nx,
        nu=nu,
        ng=ng,
    )


def _home_stages(nlp: Nlp, steps: int, rows_of: np.ndarray, cols_of: np.ndarray, m: int) -> np.ndarray:
    """The stage each variable lives in: knot k's q and v in stage max(k − 1, 0), column k of a
    block over the N intervals in stage k; any other variable (a free h, a kind's own block) in
    the earliest stage among the rows that read it, each row counted at its latest known stage."""
    n = nlp.x.shape[0]
    home = np.full(n, -1)
    for b in nlp.layout.blocks.values():
        index = np.arange(b.offset, b.offset + b.size).reshape(b.rows, b.cols, order="F")
        if b.cols == steps + 1 and b.name in ("q", "v"):
            home[index] = np.maximum(np.arange(steps + 1) - 1, 0)[None, :]
        elif b.cols == steps:
            home[index] = np.arange(steps)[None, :]
    for _ in range(n):
        unknown = np.flatnonzero(home < 0)
        if unknown.size == 0:
            break
        row_known = np.full(m, -1)
        np.maximum.at(row_known, rows_of, home[cols_of])
        best = np.full(n, np.iinfo(int).max)
        reads = row_known[rows_of] >= 0
        np.minimum.at(best, cols_of[reads], row_known[rows_of[reads]])
        found = unknown[best[unknown] < np.iinfo(int).max]
        if found.size == 0:
            home[unknown] = 0
            break
        home[found] = best[found]
    return home


def _check_objective(nlp: Nlp, home: np.ndarray) -> None:
    """Refuse an objective whose Hessian couples variables of two stages."""
    r, c = (np.array(a, dtype=int) for a in ca.hessian(nlp.f, nlp.x)[0].sparsity().get_triplet())
    bad = np.flatnonzero(home[r] != home[c])
    if bad.size:
        names = _names(nlp)
        i, j = r[bad[0]], c[bad[0]]
        raise NotStaged(
            f"the objective couples stage {home[i]} ({names[i]}) with stage {home[j]} ({names[j]}): "
            f"{bad.size // 2} Hessian entries between stages (fatrop needs an objective that is a sum over stages)"
        )


def _names(nlp: Nlp) -> list[str]:
    names = [""] * nlp.x.shape[0]
    for b in nlp.layout.blocks.values():
        for k in range(b.size):
            names[b.offset + k] = f"{b.name}[{k % b.rows}, {k // b.rows}]" if b.rows else b.name
    return names


class LiftedSolver:
    """An ``nlpsol`` over the lifted NLP that is called like cto's Ipopt instances (original x,
    bounds and multipliers in; original x, f, g and multipliers out) and reports Ipopt's
    ``stats`` keys. ``plugin``: fatrop (:func:`fatrop_options`), or ipopt to check a lift."""

    def __init__(self, staged: Staged, name: str, plugin: str, options: Mapping[str, Any]) -> None:
        self.staged = staged
        problem = {"x": staged.x, "p": staged.p, "f": staged.f, "g": staged.g}
        self.function = ca.nlpsol(name, plugin, problem, {"print_time": False, "error_on_fail": False, **options})
        # over every call (s): the whole call, fatrop's Riccati solves (its compute_sd_time; nan
        # for another plugin), the NLP function evaluations (CasADi's t_wall_nlp_*)
        self.seconds = {"total": 0.0, "linear": 0.0, "functions": 0.0}

    def __call__(self, *, x0, p, lbx, ubx, lbg, ubg, lam_x0, lam_g0) -> dict[str, Any]:
        s = self.staged
        t0 = time.perf_counter()
        sol = self.function(
            x0=s.lift_x(x0),
            p=p,
            lbx=s.lift_x(lbx, -np.inf),
            ubx=s.lift_x(ubx, np.inf),
            lbg=s.lift_g(lbg, 0.0),
            ubg=s.lift_g(ubg, 0.0),
            lam_x0=s.lift_x(lam_x0, 0.0),
            lam_g0=s.lift_g(lam_g0, 0.0),
        )
        stats = self.function.stats()
        self.seconds["total"] += time.perf_counter() - t0
        self.seconds["linear"] += stats.get("fatrop", {}).get("compute_sd_time", np.nan)
        self.seconds["functions"] += sum(v for k, v in stats.items() if k.startswith("t_wall_nlp_"))
        col = lambda k: np.array(sol[k]).ravel()
        return {
            "x": col("x")[s.home],
            "f": sol["f"],
            "g": col("g")[s.row],
            "lam_x": col("lam_x")[s.home],
            "lam_g": col("lam_g")[s.row],
        }

    def stats(self) -> dict[str, Any]:
        stats = dict(self.function.stats())
        if "fatrop" in stats:  # fatrop's return_status is a number; Ipopt's names are what cto reads
            stats["return_status"] = "Solve_Succeeded" if stats.get("success") else f"fatrop_{stats.get('return_status')}"
        return stats


def fatrop_options(staged: Staged, fatrop: Mapping[str, Any]) -> dict[str, Any]:
    """``nlpsol`` options that declare the stage structure of ``staged`` to fatrop."""
    return {
        "structure_detection": "manual",
        "N": staged.N,
        "nx": staged.nx,
        "nu": staged.nu,
        "ng": staged.ng,
        "fatrop": {"print_level": 0, **fatrop},
    }
