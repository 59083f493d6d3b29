"""A result's arrays for other tools: a ``.npz`` of named arrays, or a CSV with one row per knot.

Numpy only (no CasADi, no MCAP writer). Both write through :func:`cto.paths.atomic`.

The ``.npz`` holds every array of :class:`cto.result.Result` under its field name, in its shape
(``t`` (N+1,) s, ``q`` (nq, N+1), ``v`` (nv, N+1), ``u`` (nu, N), ``normal_force`` (nc, N) N,
``tangent_force`` (nc, m, N), ``force_world`` (nc, 3, N), ``contact_point`` (nc, 3, N+1) m,
``gap`` (nc, N+1) m, ``slip`` (nc, m, N+1) m/s, ``slip_velocity`` (nc, 3, N+1), ``limit_lower``
and ``limit_upper`` (nl, N), ``limit_bounds`` (nl, 2), ``com`` and ``guess_com`` (3, N+1) m,
``guess_t`` (N+1,) s; the last three are (3, 0) and (0,) where the file has none), the row
names (``joint_names``, ``velocity_names``, ``actuator_names``, ``contact_names``,
``limit_names``, strings), the modes per step (``contact_modes`` (nc, N), ``limit_modes``
(nl, N), ``passive_modes`` (np, N) with ``passive_names`` (np,)) and ``status`` (a 0-d string).
It loads with ``np.load(path)`` (no pickles).

The CSV has a header row and one row per knot k = 0..N: ``t``, then ``q[name]`` and
``v[name]`` of each coordinate, ``u[name]`` of each actuator, and per contact
``normal_force[c]``, ``force_world[c].x/y/z``, ``gap[c]`` and ``mode[c]``, per joint stop
``limit_lower[j]``, ``limit_upper[j]`` and ``mode[j]``. A value of interval k (inputs, forces,
modes) is on row k, the knot it ends at, as in :mod:`cto.result`; on row 0 it is empty.
"""

from __future__ import annotations

import csv
from dataclasses import fields
from pathlib import Path

import numpy as np

from cto.errors import ExportError
from cto.io.record import RunRecord
from cto.paths import atomic
from cto.result import Result


def arrays(record: RunRecord) -> dict[str, np.ndarray]:
    """The named arrays of the ``.npz`` (see the module docstring)."""
    r, modes = record.result, record.timeline
    out = {f.name: np.asarray(getattr(r, f.name)) for f in fields(Result) if f.type == "np.ndarray"}
    names = ("joint_names", "velocity_names", "actuator_names", "contact_names", "limit_names")
    out |= {name: np.array(getattr(r, name), dtype=str) for name in names}
    out |= {
        "contact_modes": _mode_rows([modes.contacts[c] for c in r.contact_names], r.N),
        "limit_modes": _mode_rows([modes.limits[j] for j in r.limit_names], r.N),
        "passive_modes": _mode_rows(list(modes.passive.values()), r.N),
        "passive_names": np.array(list(modes.passive), dtype=str),
        "status": np.array(r.status),
    }
    return out


def _mode_rows(rows: list[list[str]], steps: int) -> np.ndarray:
    """(rows, N) strings; (0, N) without rows."""
    return np.array(rows, dtype=str).reshape(len(rows), steps)


def csv_table(record: RunRecord) -> list[list[str]]:
    """The header and the N+1 rows of the CSV (see the module docstring)."""
    r, modes = record.result, record.timeline
    columns: list[tuple[str, list[str]]] = [("t", _knots(r.t))]
    columns += [(f"q[{n}]", _knots(row)) for n, row in zip(r.joint_names, r.q)]
    columns += [(f"v[{n}]", _knots(row)) for n, row in zip(r.velocity_names, r.v)]
    columns += [(f"u[{n}]", _intervals(row)) for n, row in zip(r.actuator_names, r.u)]
    for i, c in enumerate(r.contact_names):
        columns.append((f"normal_force[{c}]", _intervals(r.normal_force[i])))
        columns += [(f"force_world[{c}].{axis}", _intervals(r.force_world[i, j])) for j, axis in enumerate("xyz")]
        columns += [(f"gap[{c}]", _knots(r.gap[i])), (f"mode[{c}]", ["", *modes.contacts[c]])]
    for i, j in enumerate(r.limit_names):
        columns += [(f"limit_lower[{j}]", _intervals(r.limit_lower[i])), (f"limit_upper[{j}]", _intervals(r.limit_upper[i]))]
        columns.append((f"mode[{j}]", ["", *modes.limits[j]]))
    header = [name for name, _ in columns]
    return [header, *map(list, zip(*(values for _, values in columns), strict=True))]


def _knots(values: np.ndarray) -> list[str]:
    return [repr(float(x)) for x in values]


def _intervals(values: np.ndarray) -> list[str]:
    return ["", *_knots(values)]


def write_npz(record: RunRecord, path: Path) -> None:
    """Write :func:`arrays` to ``path`` (any name: nothing is appended), atomically."""
    with atomic(Path(path)) as tmp, tmp.open("wb") as f:
        np.savez(f, **arrays(record))


def write_csv(record: RunRecord, path: Path) -> None:
    """Write :func:`csv_table` to ``path``, atomically."""
    with atomic(Path(path)) as tmp, tmp.open("w", newline="") as f:
        csv.writer(f).writerows(csv_table(record))


WRITERS = {".npz": write_npz, ".csv": write_csv}  # the export formats by file suffix


def write_export(record: RunRecord, path: Path) -> None:
    """Write ``record`` in the format of ``path``'s suffix (``.npz`` or ``.csv``); ExportError
    for another suffix."""
    writer = WRITERS.get(Path(path).suffix.lower())
    if writer is None:
        raise ExportError(f"{path}: cannot export to {Path(path).suffix or 'a name without a suffix'} (give a .npz or .csv file)")
    writer(record, Path(path))
