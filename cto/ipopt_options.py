"""Ipopt's own option list, read once per process, and the check of ``solver.ipopt`` against it.

Ipopt documents every option it registers (name, type, range, allowed strings) when asked with
``print_options_documentation``; the Doxygen form of that text states each option's type in
words ("The valid range for this real option is 0 < tol ..."), so it is parsed here instead of
keeping a copy that would drift from the Ipopt that CasADi loads. ``cto check`` thereby rejects
what ``ca.nlpsol`` would reject at solve time (an unknown name, a value of the wrong type, a
value out of range or not among the allowed strings).

A ``linear_solver`` Ipopt lists may still be missing: the HSL solvers (ma27 … ma97) and
Pardiso are libraries loaded at run time, which the CasADi wheel does not ship, and Ipopt only
finds out when a solve starts. A named linear solver is therefore tried on a one-variable NLP,
in a child process (a failed HSL load can leave Ipopt unusable in the process that tried it:
ma97 then crashes the next solve), ~0.2 s, once per process; a problem that names none costs
nothing.
"""

from __future__ import annotations

import functools
import json
import math
import re
import subprocess
import sys
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from cto.errors import SpecError
from cto.registry import did_you_mean
from cto.spec.parse import Where

OptionType = Literal["real", "integer", "string"]


@dataclass(frozen=True)
class IpoptOption:
    """One registered option. ``lower``/``upper``: bounds (None: unbounded), ``*_strict``: ``<``
    rather than ``≤``. ``values``: the allowed strings of a string option (empty: any string)."""

    name: str
    type: OptionType
    lower: float | None = None
    upper: float | None = None
    lower_strict: bool = False
    upper_strict: bool = False
    values: tuple[str, ...] = ()


OPTIONS_URL = "https://coin-or.github.io/Ipopt/OPTIONS.html"
# Options Ipopt accepts but leaves out of its documentation.
UNDOCUMENTED = {"sb": IpoptOption("sb", "string", values=("yes", "no"))}

_ANCHOR = re.compile(r"^<strong>(\w+)</strong>", re.MULTILINE)
_TYPE = re.compile(r"this (real|integer|string) option")
_RANGE = re.compile(r"valid range for this \w+ option is (.+?) and its default")
_VALUE = re.compile(r"^ - (\S+?):", re.MULTILINE)


def parse_documentation(text: str) -> dict[str, IpoptOption]:
    """The options of Ipopt's Doxygen-form option documentation (``print_options_mode doxygen``)."""
    options: dict[str, IpoptOption] = {}
    starts = list(_ANCHOR.finditer(text))
    for m, after in zip(starts, starts[1:] + [None]):
        body = text[m.end() : after.start() if after else len(text)]
        kind = _TYPE.search(body)
        if kind is None:
            continue
        name, tp = m.group(1), kind.group(1)
        if tp == "string":
            values = tuple(v for v in _VALUE.findall(body) if v != "*")
            options[name] = IpoptOption(name, "string", values=() if "- *:" in body else values)
            continue
        lower = upper = None
        lower_strict = upper_strict = False
        rng = _RANGE.search(body)
        if rng and rng.group(1) != "unrestricted":
            parts = re.split(r"\s*(<|&le;)\s*", rng.group(1).replace("<sup>", "e").replace("</sup>", ""))
            # parts: [bound, op, name, op, bound] with either bound missing
            i = parts.index(name)
            if i == 2:
                lower, lower_strict = _number(parts[0]), parts[1] == "<"
            if len(parts) == i + 3:
                upper, upper_strict = _number(parts[i + 2]), parts[i + 1] == "<"
        options[name] = IpoptOption(name, tp, lower, upper, lower_strict, upper_strict)
    return options


def _number(text: str) -> float:
    return float(text.replace("10e", "1e"))


@functools.cache
def ipopt_options() -> dict[str, IpoptOption] | None:
    """Every option of the Ipopt that CasADi loads (about 290; ~10 ms, once per process), or
    ``None`` where Ipopt cannot be asked (the check is then skipped, and the solve decides)."""
    import casadi as ca

    with tempfile.TemporaryDirectory() as tmp:
        doc = Path(tmp) / "ipopt_options.txt"
        x = ca.SX.sym("x")
        settings = {
            "print_level": 0,
            "sb": "yes",
            "print_options_documentation": "yes",
            "print_options_mode": "doxygen",
            "print_advanced_options": "yes",
            "output_file": str(doc),
            "file_print_level": 5,
            "max_iter": 0,
        }
        try:
            solver = ca.nlpsol(
                "cto_ipopt_options", "ipopt", {"x": x, "f": x * x}, {"print_time": False, "ipopt": settings}
            )
            del solver  # the file is complete once Ipopt is destroyed
            text = doc.read_text(encoding="utf-8", errors="replace")
        except (RuntimeError, OSError):
            return None
    options = parse_documentation(text)
    return {**options, **UNDOCUMENTED} if options else None


def check_ipopt_options(given: Mapping[str, Any], where: Where) -> None:
    """Raise :class:`SpecError` at ``where.key(name)`` for the first option Ipopt would refuse."""
    known = ipopt_options()
    if known is None:
        return
    for name, value in given.items():
        at = where.key(str(name))
        option = known.get(name)
        if option is None:
            raise at.error(f"unknown Ipopt option ({did_you_mean(name, sorted(known))}see {OPTIONS_URL})")
        problem = _value_problem(option, value)
        if problem:
            raise at.error(problem)
    if isinstance(given.get("linear_solver"), str):
        _check_linear_solver(given["linear_solver"], given, known, where.key("linear_solver"))


def ipopt_overrides(given: list[str]) -> dict[str, Any]:
    """``NAME=VALUE`` strings (the CLI's ``--ipopt``) as checked options: a value that reads as
    an integer or a real is one, else it is a string."""
    options: dict[str, Any] = {}
    for item in given:
        name, sep, text = item.partition("=")
        if not sep or not name:
            raise SpecError("--ipopt", item, "expected NAME=VALUE, e.g. --ipopt max_iter=500")
        options[name.strip()] = _read_value(text.strip())
    check_ipopt_options(options, Where("--ipopt"))
    return options


def _read_value(text: str) -> int | float | str:
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def _value_problem(option: IpoptOption, value: Any) -> str:
    """What is wrong with ``value`` for ``option`` ("" when Ipopt would take it)."""
    if option.type == "string":
        if not isinstance(value, str):
            allowed = f"one of {_listing(option.values)}" if option.values else "a string"
            return f"expected {allowed} (a string), got {value!r}"
        if option.values and value.lower() not in option.values:
            hint = did_you_mean(value, option.values)
            return f"expected one of {_listing(option.values)}, got {value!r}" + (f" ({hint.strip()})" if hint else "")
        return ""
    is_number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if option.type == "integer" and not (isinstance(value, int) and is_number):
        return f"expected an integer, got {value!r}"
    if not is_number or not math.isfinite(value):
        return f"expected a finite number, got {value!r}"
    if option.lower is not None and (value <= option.lower if option.lower_strict else value < option.lower):
        return f"must be {'>' if option.lower_strict else '≥'} {option.lower:g}, got {value:g}"
    if option.upper is not None and (value >= option.upper if option.upper_strict else value > option.upper):
        return f"must be {'<' if option.upper_strict else '≤'} {option.upper:g}, got {value:g}"
    return ""


def _listing(values: tuple[str, ...]) -> str:
    return ", ".join(repr(v) for v in values)


# The options that tell Ipopt where a linear solver's library is.
LIBRARY_OPTIONS = ("hsllib", "pardisolib")
# A one-variable NLP solved with the given Ipopt options; exit 0 if it solved, and Ipopt's
# reason (print_level 1 prints its exception) on stdout.
_TRY = """
import json, sys
import casadi as ca
x = ca.SX.sym("x")
options = {"print_level": 1, "sb": "yes", **json.loads(sys.argv[1])}
solver = ca.nlpsol("cto_probe", "ipopt", {"x": x, "f": x * x}, {"print_time": False, "error_on_fail": False, "ipopt": options})
solver(x0=1.0)
sys.exit(0 if solver.stats()["return_status"] == "Solve_Succeeded" else 3)
"""
_REASON = re.compile(r"Exception message: (.+)")
_TRY_SECONDS = 60.0


def _check_linear_solver(name: str, given: Mapping[str, Any], known: dict[str, IpoptOption], at: Where) -> None:
    """Refuse a linear solver this Ipopt cannot load, naming the ones it can."""
    libraries = tuple((k, str(given[k])) for k in LIBRARY_OPTIONS if k in given)
    [reason] = linear_solver_problems((name.lower(),), libraries)
    if reason is None:
        return
    others = tuple(v for v in known["linear_solver"].values if v not in (name.lower(), "custom"))
    available = [v for v, r in zip(others, linear_solver_problems(others, libraries)) if r is None]
    if not available:
        return  # nothing loads, not even MUMPS: the probe, not the solver, is broken; the solve decides
    raise at.error(
        f"{name!r} cannot be loaded by this Ipopt ({reason}); available here: {_listing(tuple(available))} "
        f"(an HSL or Pardiso library elsewhere is named with {' or '.join(LIBRARY_OPTIONS)})"
    )


def linear_solver_problems(names: tuple[str, ...], libraries: tuple[tuple[str, str], ...] = ()) -> list[str | None]:
    """For each linear solver: why Ipopt cannot use it here, or None if it can (each tried in
    its own child process, all at once; the answers are kept for the process)."""
    missing = [n for n in names if (n, libraries) not in _tried]
    children = {n: _start_try({"linear_solver": n, **dict(libraries)}) for n in missing}
    for n, child in children.items():
        _tried[n, libraries] = _finish_try(child)
    return [_tried[n, libraries] for n in names]


_tried: dict[tuple[str, tuple[tuple[str, str], ...]], str | None] = {}


def _start_try(options: dict[str, str]) -> subprocess.Popen | None:
    try:
        return subprocess.Popen(
            [sys.executable, "-c", _TRY, json.dumps(options)],
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL,
            text=True,
        )
    except OSError:
        return None


def _finish_try(child: subprocess.Popen | None) -> str | None:
    if child is None:
        return None  # no child process here: the solve decides
    try:
        said, _ = child.communicate(timeout=_TRY_SECONDS)
    except subprocess.TimeoutExpired:
        child.kill()
        child.communicate()
        return None
    if child.returncode == 0:
        return None
    reason = _REASON.search(said)
    if reason is not None:
        return reason.group(1).strip()
    return "Ipopt refused it" if child.returncode == 3 else f"the trial solve ended with exit status {child.returncode}"
