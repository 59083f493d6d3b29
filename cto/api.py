"""The Python API: load a problem, solve it, save, read and export what came out.

    import cto

    run = cto.solve(cto.load("problems/brick.yaml"))
    print(run.status, run.q[:, -1])  # "solved", the final coordinates
    run.save("brick.mcap")  # the file `cto solve` writes
    run.to_npz("brick.npz")  # named arrays (cto.io.export)
    again = cto.read("brick.mcap")  # a Run too

Errors are :class:`cto.errors.CtoError`, one line naming the file and the key; nothing prints
(progress is the ``on_event`` stream). ``cto solve`` is this :func:`solve` behind a command line.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from cto.io.export import write_csv, write_npz
from cto.io.mcap_read import read_record
from cto.io.record import RunRecord
from cto.paths import safe_name

if TYPE_CHECKING:
    import numpy as np

    from cto.executors import Executor
    from cto.model import Model
    from cto.modes import Timeline
    from cto.problem import Problem
    from cto.result import EnergyAudit, Result, Verdict
    from cto.solver import OnEvent
    from cto.spec import ProblemFile


@dataclass(frozen=True)
class Run:
    """A solved (or read) problem: the judged :class:`cto.result.Result`, its mode timeline and
    everything its result file holds (:class:`cto.io.RunRecord`). N steps, nc contacts.

    ``model``: the physics it was solved with, which the 3D scene of :meth:`save` draws (None for
    a run read from a file: the scene is drawn from the record's own problem text and URDF);
    ``mesh_dir``: where the URDF's relative mesh paths start (None for a run read from a file: the
    links are drawn without their meshes)."""

    record: RunRecord
    model: Model | None = None
    mesh_dir: Path | None = None

    @property
    def result(self) -> Result:
        return self.record.result

    @property
    def timeline(self) -> Timeline:
        return self.record.timeline

    @property
    def status(self) -> str:
        """``solved``, ``solved_unphysical``, ``inaccurate``, ``not_converged`` or ``interrupted``."""
        return self.result.status

    @property
    def verdict(self) -> Verdict:
        """The physical checks (energy audit, replay, bodies), each with its value and limit."""
        return self.result.verdict

    @property
    def energy(self) -> EnergyAudit | None:
        """The energy audit in J (None in a file written without one)."""
        return self.result.energy

    @property
    def time(self) -> np.ndarray:
        """(N+1,) s, the knot times."""
        return self.result.t

    @property
    def q(self) -> np.ndarray:
        """(nq, N+1), rows ``result.joint_names``."""
        return self.result.q

    @property
    def v(self) -> np.ndarray:
        """(nv, N+1), rows ``result.velocity_names``."""
        return self.result.v

    @property
    def u(self) -> np.ndarray:
        """(nu, N), rows ``result.actuator_names``; column k-1 acts over interval k."""
        return self.result.u

    @property
    def forces(self) -> np.ndarray:
        """(nc, 3, N) N, the force on each contact's link in the world frame, per interval."""
        return self.result.force_world

    @property
    def gaps(self) -> np.ndarray:
        """(nc, N+1) m, the signed distance of each contact."""
        return self.result.gap

    @property
    def modes(self) -> dict[str, list[str]]:
        """The mode of each step (N each) by contact, joint stop and passive element."""
        return self.timeline.rows()

    def with_status(self, status: str) -> Run:
        """This run with another status (``cto solve`` marks an interrupted run's last iterate)."""
        return replace(self, record=replace(self.record, result=replace(self.result, status=status)))

    def save(self, path: str | Path) -> Path:
        """Write the result file (MCAP, as ``cto solve`` does) to ``path``, atomically; returns it."""
        from cto.io import write_record  # the writer (the 3D scene) loads pinocchio and CasADi

        write_record(Path(path), self.record, model=self.model, mesh_dir=self.mesh_dir)
        return Path(path)

    def to_npz(self, path: str | Path) -> Path:
        """Write the named arrays (:mod:`cto.io.export`) to ``path``, atomically; returns it."""
        write_npz(self.record, Path(path))
        return Path(path)

    def to_csv(self, path: str | Path) -> Path:
        """Write one row per knot (:mod:`cto.io.export`) to ``path``, or to ``<problem>.csv`` in
        it when ``path`` is a folder, atomically; returns the file written."""
        path = Path(path)
        if path.is_dir():
            path = path / f"{safe_name(self.result.problem)}.csv"
        write_csv(self.record, path)
        return path


def load(source: str | Path | Mapping[str, Any], *, base_dir: str | Path | None = None) -> Problem:
    """A problem checked against its robot (:func:`cto.problem.load`), from a problem file
    (``.yaml``, ``.yml`` or ``.toml``) or from its data: a mapping as the problem file's YAML
    would give it. For a mapping, relative paths in it (``robot.urdf``, a guess's result file)
    start at ``base_dir`` (default: the current folder), errors name it ``<name>.yaml`` there,
    and the result file keeps it as that YAML text. ``base_dir`` is for mappings only."""
    from cto.problem import compile_problem, load as load_file

    if not isinstance(source, Mapping):
        if base_dir is not None:
            raise TypeError("base_dir is for a problem given as a mapping; a file's paths start at its folder")
        return load_file(source)
    return compile_problem(_problem_file(source, Path.cwd() if base_dir is None else Path(base_dir)))


def _problem_file(data: Mapping[str, Any], base_dir: Path) -> ProblemFile:
    """The problem file of a problem given as data, named after its ``name``."""
    import yaml

    from cto.errors import SpecError
    from cto.spec.load import parse_problem

    name = data.get("name")
    path = base_dir / f"{safe_name(name) if isinstance(name, str) else 'problem'}.yaml"
    try:
        text = yaml.safe_dump(dict(data), sort_keys=False, allow_unicode=True)
    except yaml.YAMLError as e:
        raise SpecError(path.name, "", f"not plain YAML data (strings, numbers, lists, mappings): {e}") from None
    return parse_problem(dict(data), path, text)


def solve(problem: Problem | str | Path, *, on_event: OnEvent | None = None, executor: Executor | None = None) -> Run:
    """Transcribe, solve and judge ``problem`` (a :class:`cto.problem.Problem` from :func:`load`,
    or a problem file's path), as ``cto solve`` does. ``on_event``: called with each
    :class:`cto.solver.Event` (building, built, iterations, stage finished) as it happens.
    ``executor``: where the starts of ``solver.multistart`` run (:mod:`cto.executors`; default:
    local processes).
    The size limits and the lints of ``cto check`` are not applied here (:func:`cto.size.check_size`,
    :func:`cto.lint.check`)."""
    from cto.pipeline import plan

    planned = plan(problem, on_event, executor)
    return Run(planned.record(), model=planned.problem, mesh_dir=planned.problem.robot.urdf.parent)


def read(path: str | Path) -> Run:
    """The run stored in a result file; ResultFileError (a CtoError) if it cannot be read."""
    return Run(read_record(Path(path)))
