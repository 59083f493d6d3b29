"""The physics of a result file: its stored problem text through the one loader
(:func:`cto.spec.load_problem`, :func:`cto.model.build_model`), on its stored URDF."""

from __future__ import annotations

from pathlib import Path
from tempfile import TemporaryDirectory

from cto.io.record import RunRecord
from cto.model import Model, build_model
from cto.spec import load_problem
from cto.spec.load import read_data


def recorded_model(record: RunRecord) -> Model:
    """The physics a record was solved with, built from its stored problem and URDF texts (the
    URDF path of the problem text is pointed at the stored URDF, which already holds the robot's
    ``objects``); no CasADi, no kinds. The boundary states and the guess are left out: they are
    no physics, and a state or guess taken from a result file names it relative to the original
    problem's folder, which the record does not keep."""
    with TemporaryDirectory() as tmp:
        folder = Path(tmp)
        urdf = folder / Path(record.urdf_name).name
        urdf.write_text(record.urdf_text)
        path = folder / Path(record.problem_file).name
        path.write_text(record.problem_text)
        _, data = read_data(path)
        for key in ("initial", "final", "initial_guess") if isinstance(data, dict) else ():
            data.pop(key, None)
        if isinstance(data, dict) and record.added_contacts:
            data["contacts"] = [*data.get("contacts", []), *record.added_contacts]
        if isinstance(data, dict) and isinstance(data.get("robot"), dict):
            data["robot"]["urdf"] = str(urdf)
            data["robot"].pop("objects", None)
        return build_model(load_problem(path, data))
