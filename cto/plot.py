"""Pictures of a result file: the mode timeline, joint trajectories, contact forces and CoM height.

Figures are drawn on matplotlib's non-interactive Agg canvas (no pyplot, no global state) and
written as PNGs, each to a temporary file that is renamed into place (:func:`cto.paths.atomic`). Knot quantities (q, v, φ,
CoM) are lines over ``t``; interval quantities (u, forces) are step plots over the intervals
(see :mod:`cto.result`).
"""

from __future__ import annotations

import textwrap
import xml.etree.ElementTree as ET
from collections.abc import Hashable, Sequence
from itertools import pairwise
from pathlib import Path
from typing import TypeVar

import numpy as np

from cto.errors import CtoError, MissingExtra
from cto.io import RunRecord
from cto.modes import CONTACT_MODES, LIMIT_MODES, MODES, PASSIVE_MODES, Timeline
from cto.paths import atomic
from cto.result import Result, along_tangent

try:
    from matplotlib.axes import Axes
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Patch
except ModuleNotFoundError as e:
    raise MissingExtra("cto plot", "plots", e.name) from None

DPI = 120
WIDTH = 10.0  # in
INACTIVE = ("open", "free")  # states left out of an aggregate mode's description
AGGREGATE_COLORS = (  # ColorBrewer Set3: light, so the mode numbers stay legible
    "#8dd3c7", "#ffffb3", "#bebada", "#fb8072", "#80b1d3", "#fdb462", "#b3de69", "#fccde5", "#bc80bd", "#ccebc5",
)
LINESTYLES = ("-", "--", "-.", ":")
BAR_HEIGHT = 0.6
MARKERS = {"marker": "o", "markersize": 2.5}  # knot values

S = TypeVar("S", bound=Hashable)


class PlotError(CtoError):
    """The pictures cannot be written (the directory cannot be created or written to)."""


def plot_record(record: RunRecord, directory: Path) -> list[Path]:
    """Write ``modes.png``, ``joints.png``, ``forces.png`` (when there are contacts) and ``com.png``
    (when the result holds its centre of mass ``com``; with the guess's, ``guess_com``) into ``directory``,
    created if needed. Returns the written paths in that order; PlotError if they cannot be written."""
    directory = Path(directory)
    r = record.result
    figures = {
        "modes.png": modes_figure(record.timeline, r.problem),
        "joints.png": joints_figure(r, _linear_joints(record.urdf_text), record.timeline),
    }
    if r.contact_names:
        figures["forces.png"] = forces_figure(r, record.timeline)
    if r.com.size:
        figures["com.png"] = com_figure(r)
    try:
        directory.mkdir(parents=True, exist_ok=True)
        return [_save(fig, directory / name) for name, fig in figures.items()]
    except OSError as e:
        raise PlotError(f"{directory}: cannot write plots ({e.strerror or e})") from None


def _save(fig: Figure, path: Path) -> Path:
    """Render to ``path`` by :func:`cto.paths.atomic`."""
    with atomic(path) as tmp:
        FigureCanvasAgg(fig).print_png(tmp, metadata={"Software": None})
    return path


def _figure(height: float) -> Figure:
    return Figure(figsize=(WIDTH, height), dpi=DPI, layout="constrained")


def _linear_joints(urdf_text: str) -> set[str]:
    """Names of the prismatic joints of the URDF (m, m/s, N); every other joint turns (rad, rad/s, N m)."""
    try:
        root = ET.fromstring(urdf_text)
    except ET.ParseError:
        return set()
    return {j.get("name", "") for j in root.iter("joint") if j.get("type") == "prismatic"}


# --- mode timeline ------------------------------------------------------------------------------


def modes_figure(tl: Timeline, title: str) -> Figure:
    """One row per contact, joint limit and clutch, coloured by state, with the time of every change, under
    a row numbering the distinct aggregate modes (seed Figs. 6 and 8), and a key to the numbers."""
    rows = tl.rows()
    numbers = _numbering(tl.aggregate())
    keys = [f"{n}: {_describe(mode, list(rows))}" for mode, n in numbers.items()]
    fig = _figure(1.6 + 0.55 * (len(rows) + 1) + _key_height(keys))
    ax = fig.add_subplot()
    for y, states in enumerate(rows.values(), start=1):
        _state_row(ax, y, states, tl.t)
    _aggregate_row(ax, tl, numbers)
    for x in _changes(tl.aggregate(), tl.t):
        ax.axvline(x, color="0.55", linewidth=0.7, linestyle=":", zorder=0)
    ax.set_yticks(range(len(rows) + 1), ["aggregate", *tl.contacts, *(f"{n} limit" for n in tl.limits), *tl.passive])
    ax.set_ylim(len(rows) + 0.6, -0.6)
    ax.set_xlim(tl.t[0], tl.t[-1])
    ax.set_xlabel("time (s)")
    ax.tick_params(axis="y", length=0)
    ax.spines[["top", "right", "left"]].set_visible(False)
    plural = "s" * (len(numbers) != 1)
    ax.set_title(f"{title}: mode timeline, {len(numbers)} distinct aggregate mode{plural}", loc="left")
    _mode_legends(ax, tl, keys)
    return fig


def _segments(states: Sequence[S], t: np.ndarray) -> list[tuple[S, float, float]]:
    """Runs of equal states as (state, start s, end s); step k covers [t[k-1], t[k]]."""
    cuts = [0, *(k for k in range(1, len(states)) if states[k] != states[k - 1]), len(states)]
    return [(states[a], float(t[a]), float(t[b])) for a, b in pairwise(cuts)]


def _changes(states: Sequence[Hashable], t: np.ndarray) -> list[float]:
    """The times at which ``states`` changes."""
    return [start for _, start, _ in _segments(states, t)[1:]]


def _numbering(modes: Sequence[S]) -> dict[S, int]:
    """Each distinct mode's number: 1, 2, ... in order of first appearance."""
    return {mode: n for n, mode in enumerate(dict.fromkeys(modes), start=1)}


def _state_row(ax: Axes, y: int, states: list[str], t: np.ndarray) -> None:
    """Coloured bars for one row and the time of each change above (or, when crowded, below) it."""
    for state, start, end in _segments(states, t):
        _bar(ax, y, start, end, facecolor=MODES[state].plot, edgecolor="white", linewidth=0.5)
    crowded = 0.06 * (t[-1] - t[0])
    previous, above = -np.inf, False
    for x in _changes(states, t):
        above = not above if x - previous < crowded else True
        dy = -(BAR_HEIGHT / 2 + 0.03) if above else BAR_HEIGHT / 2 + 0.03
        ax.text(x, y + dy, f"{x:.3g}", ha="center", va="bottom" if above else "top", fontsize=7, color="0.2",
                bbox={"facecolor": "white", "edgecolor": "none", "pad": 0.6})
        previous = x


def _aggregate_row(ax: Axes, tl: Timeline, numbers: dict[tuple[str, ...], int]) -> None:
    """Bars with the aggregate mode's number in row 0 (written upright in narrow bars)."""
    narrow = 0.03 * (tl.t[-1] - tl.t[0])
    for mode, start, end in _segments(tl.aggregate(), tl.t):
        n = numbers[mode]
        _bar(ax, 0, start, end, facecolor=_aggregate_color(n), edgecolor="0.35", linewidth=0.6)
        upright = 90 if end - start < narrow else 0
        ax.text((start + end) / 2, 0, str(n), ha="center", va="center", fontsize=8, fontweight="bold", rotation=upright)


def _bar(ax: Axes, y: int, start: float, end: float, **style: object) -> None:
    ax.broken_barh([(start, end - start)], (y - BAR_HEIGHT / 2, BAR_HEIGHT), **style)


def _aggregate_color(n: int) -> str:
    return AGGREGATE_COLORS[(n - 1) % len(AGGREGATE_COLORS)]


def _mode_legends(ax: Axes, tl: Timeline, keys: list[str]) -> None:
    """State colours beside the rows; under the time axis, the key to the aggregate mode numbers."""
    text = {"fontsize": 8, "title_fontsize": 8, "frameon": False}
    groups = [("contact", CONTACT_MODES)] * bool(tl.contacts) + [("joint limit", LIMIT_MODES)] * bool(tl.limits)
    groups += [("clutch", PASSIVE_MODES)] * bool(tl.passive)
    if groups:
        states = dict.fromkeys(s for _, group in groups for s in group)  # a stop's and a clutch's "free" once
        handles = [Patch(color=MODES[s].plot, label=s) for s in states]
        title = " / ".join(g for g, _ in groups)
        ax.legend(handles=handles, title=title, loc="upper left", bbox_to_anchor=(1.01, 1.0), **text)
    patches = [Patch(facecolor=_aggregate_color(n), edgecolor="0.35", label=k) for n, k in enumerate(keys, start=1)]
    ax.figure.legend(
        handles=patches, title="aggregate modes", loc="outside lower left", ncols=_key_columns(keys), alignment="left",
        **text,
    )


def _describe(mode: tuple[str, ...], row_names: list[str]) -> str:
    """An aggregate mode by its closed contacts and active stops, wrapped to fit a key column."""
    active = [f"{name} {state}" for name, state in zip(row_names, mode) if state not in INACTIVE]
    return textwrap.fill(", ".join(active) or "all open / free", 40, subsequent_indent="   ")


def _key_columns(keys: list[str]) -> int:
    return min(len(keys), 3)


def _key_height(keys: list[str]) -> float:
    """Inches the key takes (8 pt lines; matplotlib fills the columns first, longest column first)."""
    per_column = -(-len(keys) // _key_columns(keys))
    columns = [keys[i : i + per_column] for i in range(0, len(keys), per_column)]
    lines = max(sum(k.count("\n") + 1 for k in column) for column in columns)
    return 0.3 + 0.15 * lines + 0.06 * per_column


# --- trajectories -------------------------------------------------------------------------------


def joints_figure(r: Result, linear: set[str], tl: Timeline) -> Figure:
    """q and v of every joint over the knots, and the inputs u (actuators are joints) as steps over
    the intervals; a joint's colour is the same in every panel (a free flyer's coordinates and
    velocities, ``root_joint.x`` … ``root_joint.qw`` and ``root_joint.vx`` … ``root_joint.wz``, each
    their own)."""
    panels = 3 if r.actuator_names else 2
    fig = _figure(2.3 * panels)
    axes = fig.subplots(panels, 1, sharex=True)
    rows = [r.joint_names, r.velocity_names, r.actuator_names]
    units = [{name: _unit(name, linear, k) for name in names} for k, names in enumerate(rows)]
    names = list(dict.fromkeys([*r.joint_names, *r.velocity_names]))
    style = {
        name: {"color": f"C{j % 10}", "linestyle": LINESTYLES[j // 10 % len(LINESTYLES)], "linewidth": 1.5}
        for j, name in enumerate(names)
    }
    for j, name in enumerate(r.joint_names):
        axes[0].plot(r.t, r.q[j], label=f"{name} ({units[0][name]})", **MARKERS, **style[name])
    for j, name in enumerate(r.velocity_names):
        axes[1].plot(r.t, r.v[j], label=f"{name} ({units[1][name]})", **MARKERS, **style[name])
    for i, name in enumerate(r.actuator_names):
        axes[2].stairs(r.u[i], r.t, baseline=None, zorder=2, label=f"{name} ({units[2][name]})", **style[name])
    for k, (ax, label) in enumerate(zip(axes, ["position q", "velocity v", "input u"])):
        ax.set_ylabel(f"{label} ({', '.join(dict.fromkeys(units[k].values()))})")
        _decorate(ax, tl)
    axes[0].set_title(f"{r.problem}: joint trajectories (u per interval)", loc="left")
    axes[-1].set_xlabel("time (s)")
    return fig


# The unit of a free flyer's coordinate or velocity by its suffix (``root_joint.qw``): position,
# quaternion (no unit), linear and angular velocity.
_SUFFIX_UNITS = {**dict.fromkeys("xyz", "m"), **dict.fromkeys(("qx", "qy", "qz", "qw"), "1"),
                 **dict.fromkeys(("vx", "vy", "vz"), "m/s"), **dict.fromkeys(("wx", "wy", "wz"), "rad/s")}


def _unit(name: str, linear: set[str], block: int) -> str:
    """Unit of row ``name`` of q (block 0), v (1) or u (2): a prismatic joint's m, m/s, N, any
    other one-DOF joint's rad, rad/s, N m, a free flyer's by the suffix of its name."""
    if name not in linear and "." in name and name.rsplit(".", 1)[1] in _SUFFIX_UNITS:
        return _SUFFIX_UNITS[name.rsplit(".", 1)[1]]
    return ("m", "m/s", "N")[block] if name in linear else ("rad", "rad/s", "N m")[block]


def forces_figure(r: Result, tl: Timeline) -> Figure:
    """Normal and tangential force of every contact as steps over the intervals, and its gap φ."""
    fig = _figure(7.0)
    axes = fig.subplots(3, 1, sharex=True)
    tangential = along_tangent(r.tangent_force)
    for i, name in enumerate(r.contact_names):
        style = {"color": f"C{i % 10}", "linestyle": LINESTYLES[i % len(LINESTYLES)], "linewidth": 1.5, "label": name}
        steps = {"baseline": None, "zorder": 2, **style}
        axes[0].stairs(r.normal_force[i], r.t, **steps)
        axes[1].stairs(tangential[i], r.t, **steps)
        axes[2].plot(r.t, r.gap[i], **MARKERS, **style)
    for ax, label in zip(axes, ["normal force λₙ (N)", "tangential force λₜ (N)" if r.tangent_force.shape[1] == 1 else "tangential force |f_t| (N)", "gap φ (m)"]):
        ax.set_ylabel(label)
        _decorate(ax, tl)
    axes[2].axhline(0.0, color="0.3", linewidth=0.8)
    axes[0].set_title(f"{r.problem}: contact forces (per interval) and gaps (per knot)", loc="left")
    axes[-1].set_xlabel("time (s)")
    return fig


def com_figure(r: Result) -> Figure:
    """CoM height of the optimum, and of the initial guess when the result holds it (seed Fig. 5b)."""
    fig = _figure(3.2)
    ax = fig.add_subplot()
    if r.guess_com.size:
        t = r.guess_t if r.guess_t.size else r.t
        ax.plot(t, r.guess_com[2], color="0.5", linestyle="--", label="initial guess", **MARKERS)
    ax.plot(r.t, r.com[2], color="C0", label="optimized", **MARKERS)
    ax.set_ylabel("CoM height z (m)")
    ax.set_xlabel("time (s)")
    ax.set_xlim(r.t[0], r.t[-1])
    ax.set_title(f"{r.problem}: height of the centre of mass", loc="left")
    ax.grid(True, color="0.9")
    ax.legend(fontsize=8, frameon=False)
    return fig


def _decorate(ax: Axes, tl: Timeline) -> None:
    """Grid, legend outside on the right and dotted lines where the aggregate mode changes."""
    for x in _changes(tl.aggregate(), tl.t):
        ax.axvline(x, color="0.6", linewidth=0.7, linestyle=":", zorder=0)
    ax.set_xlim(tl.t[0], tl.t[-1])
    ax.grid(True, color="0.92")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
