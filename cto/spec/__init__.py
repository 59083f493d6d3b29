"""The problem-file format: schema, strict parsing and loading."""

from cto.spec.load import ProblemFile, load_problem
from cto.spec.model import ProblemSpec
from cto.spec.parse import Raw, Where, check, parse, parse_dataclass

__all__ = ["ProblemFile", "ProblemSpec", "Raw", "Where", "check", "load_problem", "parse", "parse_dataclass"]
