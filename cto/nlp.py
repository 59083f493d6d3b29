"""Decision-variable layout and the assembled NLP.

``Layout`` is the only creator of decision variables. Each named block is a matrix (rows ×
knots) of scaled symbols; the physical value is ``scale * symbol``, so Ipopt sees variables
of order one (forces in units of m g, torques in units of their limits, ...). Solutions are
unpacked by name, never by stride arithmetic.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum
from typing import TYPE_CHECKING

import casadi as ca
import numpy as np

from cto.complementarity import Form
from cto.robot import Robot

if TYPE_CHECKING:
    from cto.friction import FrictionModel
    from cto.model import Contact, Surface


@dataclass(frozen=True)
class Block:
    name: str
    offset: int
    rows: int
    cols: int
    scale: np.ndarray  # (rows, 1)

    @property
    def size(self) -> int:
        return self.rows * self.cols

    @property
    def slice(self) -> slice:
        return slice(self.offset, self.offset + self.size)


class Layout:
    """Named blocks of decision variables with bounds, scales and initial guesses."""

    def __init__(self) -> None:
        self.blocks: dict[str, Block] = {}
        self._symbols: list[ca.SX] = []
        self._lower: list[np.ndarray] = []
        self._upper: list[np.ndarray] = []
        self._guess: list[np.ndarray] = []
        self.size = 0

    def add(
        self,
        name: str,
        rows: int,
        cols: int,
        lower: float | np.ndarray = -np.inf,
        upper: float | np.ndarray = np.inf,
        scale: float | np.ndarray = 1.0,
        guess: float | np.ndarray = 0.0,
    ) -> ca.SX:
        """Create block ``name`` and return its physical value, an SX matrix (rows, cols)."""
        if name in self.blocks:
            raise ValueError(f"variable block {name!r} defined twice")
        scale_col = np.broadcast_to(np.asarray(scale, dtype=float).reshape(-1, 1), (rows, 1)).copy()
        block = Block(name, self.size, rows, cols, scale_col)
        self.blocks[name] = block
        sym = ca.SX.sym(name, rows, cols)
        self._symbols.append(ca.vec(sym))
        full = lambda x: np.broadcast_to(np.asarray(x, dtype=float), (rows, cols)) / scale_col
        self._lower.append(full(lower).ravel(order="F"))
        self._upper.append(full(upper).ravel(order="F"))
        self._guess.append(full(guess).ravel(order="F"))
        self.size += block.size
        return ca.DM(scale_col) * sym if rows else sym

    def set_bounds(self, name: str, lower: np.ndarray, upper: np.ndarray) -> None:
        """Replace the physical bounds of a block (arrays of the block's shape)."""
        b = self.blocks[name]
        i = list(self.blocks).index(name)
        self._lower[i] = (np.asarray(lower, dtype=float) / b.scale).ravel(order="F")
        self._upper[i] = (np.asarray(upper, dtype=float) / b.scale).ravel(order="F")

    @property
    def symbols(self) -> ca.SX:
        return ca.vertcat(*self._symbols)

    def lower(self) -> np.ndarray:
        return np.concatenate(self._lower)

    def upper(self) -> np.ndarray:
        return np.concatenate(self._upper)

    def default_guess(self) -> np.ndarray:
        return np.concatenate(self._guess)

    def scales(self) -> np.ndarray:
        """Physical value per unit of each scaled variable, as one vector."""
        return np.concatenate([np.repeat(b.scale, b.cols, axis=1).ravel(order="F") for b in self.blocks.values()])

    def unpack(self, w: np.ndarray) -> dict[str, np.ndarray]:
        """Physical values of every block from a scaled vector."""
        w = np.asarray(w, dtype=float).ravel()
        return {b.name: w[b.slice].reshape((b.rows, b.cols), order="F") * b.scale for b in self.blocks.values()}

    def pack(self, values: dict[str, np.ndarray], base: np.ndarray | None = None) -> np.ndarray:
        """A scaled vector from physical block values (missing blocks keep ``base``)."""
        w = (self.default_guess() if base is None else np.asarray(base, dtype=float)).copy()
        for name, value in values.items():
            b = self.blocks[name]
            w[b.slice] = (np.broadcast_to(value, (b.rows, b.cols)) / b.scale).ravel(order="F")
        return w


@dataclass
class Vars:
    """The symbolic trajectory that costs and constraints are written against.

    q: (nq, N+1), rows named by ``joint_names`` (the robot's coordinate names: the joints of a
    robot of one-DOF joints); v: (nv, N+1), rows named by ``velocity_names``; u: (nu, N); h: (1, N) time steps (constants or variables);
    contact: per-contact variables by model name (nc rows; nc d for the edge forces ``friction``,
    edge j of contact i in row j nc + i; by N); knot k's forces act over interval k.
    robot and gravity (3,) (m/s²) are there for kinds that need masses or kinematics (CoM,
    cost of transport); contacts (the problem's, in contact_names order: link, point, friction,
    surface and geometry) for kinds that need contact geometry (force closure).
    """

    q: ca.SX
    v: ca.SX
    u: ca.SX
    h: ca.SX
    contact: dict[str, ca.SX]
    normal_velocity: ca.SX  # (nc, N) m/s, j̄·w of each contact over each interval: λ_n times it is the normal force's power
    contact_position: ca.SX  # (3 nc, N) m, world touching point of each contact at knots 1..N
    joint_names: list[str]
    actuator_names: list[str]
    contact_names: list[str]
    layout: Layout
    robot: Robot
    gravity: np.ndarray
    contacts: tuple[Contact, ...] = ()
    friction: FrictionModel | None = None  # the problem's friction model (variable rows, edges, basis)
    surfaces: tuple[Surface, ...] = ()  # the environment's surfaces (geometry and parameters)
    entry: str = ""  # the problem-file entry whose kind is being built (set by the transcription)

    @property
    def N(self) -> int:
        return self.q.shape[1] - 1

    def declare(
        self,
        name: str,
        rows: int,
        cols: int,
        lower: float | np.ndarray = -np.inf,
        upper: float | np.ndarray = np.inf,
        scale: float | np.ndarray = 1.0,
    ) -> ca.SX:
        """A kind's own decision variables (rows, cols), physical values as :meth:`Layout.add`
        returns them. The transcription creates them as block ``<entry>.<name>``, scoped to the
        entry being built, so two entries of one kind never clash; kinds create variables only
        here."""
        if not self.entry:
            raise ValueError(f"variables {name!r} declared outside a kind's entry")
        return self.layout.add(f"{self.entry}.{name}", rows, cols, lower=lower, upper=upper, scale=scale)

    def scale(self, block: str) -> np.ndarray:
        """(rows, 1) the physical value per unit of each row of an NLP block (``u``, ``normal``, …)."""
        return self.layout.blocks[block].scale

    def joint(self, name: str) -> int:
        """The row of q of coordinate ``name`` (a one-DOF joint's name, ``root_joint.z``, ...)."""
        return self.joint_names.index(name)

    def velocity(self, name: str) -> int:
        """The row of v (and of a generalized force) of velocity ``name`` (a one-DOF joint's name,
        ``root_joint.vx``, ...)."""
        return self.robot.velocity_index[name]

    @property
    def velocity_names(self) -> list[str]:
        return self.robot.velocity_names

    def duration(self) -> ca.SX:
        return ca.sum2(self.h)


class RowGroup(StrEnum):
    """The groups of rows of g that the transcription itself adds, in this order (the kinds'
    rows follow, one group per entry: ``constraints[i] <kind>``, ``costs.<name>``). Shapes are
    those of the rows before stacking; every group is found by its name (:class:`RowLayout`)."""

    INTEGRATION = "integration"  # q_k − q_{k−1} ⊕ h_k w_k = 0, (nq, N)
    DYNAMICS = "dynamics"  # the momentum balance / (m g h), (nv, N)
    SLACK = "slack"  # α − G = 0, (pairs, N)
    FORM = "complementarity form"  # the relaxation's rows of α ⊥ H (the solver releases them at the exact stage)
    INITIAL_GAP = "initial gap"  # φ(q_0) ≥ 0 (m), (nc,)
    TIME_STEPS = "time steps"  # the time-step kind's rows
    CLOSURE = "closure"  # the bilateral passive elements' g(q_k) = 0
    SWITCH = "switch products"  # |l Δ|/ℓ ≤ band(ε): the solver sets these bounds at each stage
    BOUNDARY = "boundary"  # the boundary quaternions' rows


# the groups whose physics cto.verify checks independently
VERIFIED_ROWS = frozenset(
    {RowGroup.INTEGRATION, RowGroup.DYNAMICS, RowGroup.SLACK, RowGroup.FORM, RowGroup.INITIAL_GAP, RowGroup.CLOSURE, RowGroup.SWITCH}
)


class RowLayout:
    """Named groups of rows lbg ≤ g ≤ ubg, stacked in the order they are added: the rows' own
    :class:`Layout`. A group's rows are its name's slice of g, never counted from the groups
    before it, so adding a group moves no other group's name off its rows."""

    def __init__(self) -> None:
        self.groups: dict[str, slice] = {}
        self._g: list[ca.SX] = []
        self._lower: list[np.ndarray] = []
        self._upper: list[np.ndarray] = []
        self.size = 0

    def add(self, name: str, g: ca.SX, lower: float | np.ndarray, upper: float | np.ndarray) -> None:
        """Append group ``name``: the rows of ``g`` (stacked column-wise, as ``ca.vec``) between
        ``lower`` and ``upper`` (scalars or one value per row)."""
        name = str(name)  # a RowGroup is stored by its text: result files and tables hold plain strings
        if name in self.groups:
            raise ValueError(f"row group {name!r} added twice")
        rows = ca.vec(g)
        n = rows.shape[0]
        self.groups[name] = slice(self.size, self.size + n)
        self._g.append(rows)
        self._lower.append(np.broadcast_to(np.asarray(lower, dtype=float), n))
        self._upper.append(np.broadcast_to(np.asarray(upper, dtype=float), n))
        self.size += n

    def stacked(self) -> tuple[ca.SX, np.ndarray, np.ndarray]:
        """g (size,) and its bounds lbg, ubg (size,): every group's rows in order."""
        return ca.vertcat(*self._g), np.concatenate(self._lower), np.concatenate(self._upper)


@dataclass
class Nlp:
    """The NLP handed to the solver (scaled variables) and what is needed to read its solution."""

    layout: Layout
    x: ca.SX
    p: ca.SX
    f: ca.SX
    g: ca.SX
    lbg: np.ndarray
    ubg: np.ndarray
    lbx: np.ndarray
    ubx: np.ndarray
    x0: np.ndarray
    cost_terms: ca.Function  # (x) -> named cost terms (physical objective pieces)
    complementarity: ca.Function  # (x) -> all α_i H_i, for progress and the final report
    outputs: ca.Function  # (q, v, contact variables) per knot -> gap, slip, tangential, world force, point
    time_steps: ca.Function  # (x) -> h (1, N)
    pair_index: np.ndarray  # (pairs, 2): indices in x of each pair's slack α and its H variable
    form: Form
    cost_names: list[str]
    # the rows of g by name (every RowGroup, then each constraint entry ``constraints[i] <kind>``
    # and each cost that adds rows ``costs.<name>``), in order
    row_groups: dict[str, slice]
    # (x) -> the change Δ of each switch product's row (a clutch's, cto.passive.clutch)
    switches: ca.Function | None = None
    build_time: float = 0.0
    sizes: dict[str, int] = field(default_factory=dict)
    _g: ca.Function | None = field(default=None, repr=False)

    @property
    def form_rows(self) -> slice:
        """The rows of g that the complementarity form added."""
        return self.row_groups[RowGroup.FORM]

    @property
    def switch_rows(self) -> slice:
        """The switch products |l Δ|/ℓ ≤ band: rows of g whose bounds the solver sets at each stage."""
        return self.row_groups[RowGroup.SWITCH]

    def constraint_values(self, x: np.ndarray) -> np.ndarray:
        """g(x) at the exact parameter (the form's ``exact_at``, else 0), numeric (rows of g)."""
        if self._g is None:
            self._g = ca.Function("g", [self.x, self.p], [self.g])
        p = self.form.exact_at if self.form.exact_at is not None else 0.0
        return np.array(self._g(x, p)).ravel()

    def task_violations(self, x: np.ndarray) -> dict[str, tuple[float, int]]:
        """Per group of task rows (time steps, boundary rows, constraint entries, costs' rows):
        the largest violation of its bounds in the rows' own units, and the row within the group.
        The physics rows are left out: :mod:`cto.verify` checks them independently."""
        tasks = {name: rows for name, rows in self.row_groups.items() if name not in VERIFIED_ROWS and rows.stop > rows.start}
        if not tasks:
            return {}
        g = self.constraint_values(x)
        excess = np.maximum(self.lbg - g, g - self.ubg)
        return {name: (float(np.max(excess[rows])), int(np.argmax(excess[rows]))) for name, rows in tasks.items()}


def set_time_steps(time_steps: ca.Function, x: np.ndarray, h: np.ndarray) -> np.ndarray:
    """``x`` with its time-step variables set so that the steps ``time_steps(x)`` are ``h``
    (N,), in least squares (a single free h gets the mean). The steps are linear in those
    variables (h, h_k or T / N), so one Gauss–Newton step is exact; fixed steps have none."""
    columns = time_step_columns(time_steps)
    if columns.size == 0:
        return x
    h0 = np.array(time_steps(x)).ravel()
    J = np.empty((h0.size, columns.size))
    for j, c in enumerate(columns):
        e = x.copy()
        e[c] += 1.0
        J[:, j] = np.array(time_steps(e)).ravel() - h0
    out = x.copy()
    out[columns] += np.linalg.lstsq(J, h - h0, rcond=None)[0]
    return out


def time_step_columns(time_steps: ca.Function) -> np.ndarray:
    """Indices in x of the variables the time steps ``time_steps(x)`` depend on."""
    return np.unique(np.array(time_steps.sparsity_jac(0, 0).get_col(), dtype=int))
