"""What a result file holds, and the names of its parts (shared by the writer and the reader)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from cto.modes import Timeline
from cto.result import Result

METADATA = "cto"
TIMING_METADATA = "cto.timing"
RESULT_ATTACHMENT = "result.json"

STATE_TOPIC = "/state"
CONTACT_PREFIX = "/contacts/"
CONTACT_MODE_PREFIX = "/modes/contacts/"
LIMIT_MODE_PREFIX = "/modes/limits/"
PASSIVE_MODE_PREFIX = "/modes/passive/"
ITERATIONS_TOPIC = "/solver/iterations"

ITERATION_KEYS = ("stage", "iteration", "objective", "inf_pr", "inf_du", "complementarity", "parameter")


@dataclass
class RunRecord:
    """Everything a result file holds."""

    result: Result
    timeline: Timeline
    problem_file: str  # file name only, e.g. "brick.yaml"
    problem_text: str
    problem_sha256: str
    urdf_name: str
    urdf_text: str
    solver_options: dict[str, Any]
    iterations: list[dict[str, float]]  # one per Ipopt iteration, keys ITERATION_KEYS
    versions: dict[str, str]  # cto, casadi, pinocchio, ...
    # contact entries the planner added to the problem text's (cto.link_contacts), as in a file
    added_contacts: tuple[dict[str, Any], ...] = ()
