"""cto's table of Ipopt options, read from Ipopt itself, against what Ipopt does with a value."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import casadi as ca
import pytest

from cto.errors import SpecError
from cto.ipopt_options import check_ipopt_options, ipopt_options
from cto.solver import IPOPT_DEFAULTS, IPOPT_WARM
from cto.spec import Where

AT = Where("p.yaml", "solver.ipopt")


def test_the_table_has_ipopts_options_with_types_and_ranges() -> None:
    options = ipopt_options()
    assert options is not None and len(options) > 200
    assert options["tol"].type == "real" and options["tol"].lower == 0 and options["tol"].lower_strict
    assert options["max_iter"].type == "integer" and options["max_iter"].lower == 0
    assert (options["print_level"].lower, options["print_level"].upper) == (0, 12)
    assert set(options["mu_strategy"].values) == {"monotone", "adaptive"}
    assert options["output_file"].values == ()  # any file name


def test_ctos_own_defaults_pass() -> None:
    check_ipopt_options({**IPOPT_DEFAULTS, **IPOPT_WARM}, AT)


def _ipopt_refuses(options: dict) -> bool:
    x = ca.SX.sym("x")
    try:
        solver = ca.nlpsol(
            "s",
            "ipopt",
            {"x": x, "f": x * x},
            {"print_time": False, "ipopt": {"print_level": 0, "sb": "yes", **options}},
        )
        solver(x0=1.0)
    except RuntimeError:
        return True
    return solver.stats()["return_status"] == "Invalid_Option"


@pytest.mark.parametrize(
    "options",
    [
        {"tolx": 1e-6},
        {"tol": "small"},
        {"max_iter": "10"},
        {"linear_solver": 5},
        {"mu_strategy": "fast"},
        {"tol": -1.0},
        {"print_level": 20},
        {"warm_start_init_point": True},
    ],
)
def test_what_ipopt_refuses_check_refuses(options: dict) -> None:
    assert _ipopt_refuses(options)
    with pytest.raises(SpecError) as e:
        check_ipopt_options(options, AT)
    assert e.value.key_path == f"solver.ipopt.{next(iter(options))}"


@pytest.mark.parametrize(
    "options", [{"tol": 1}, {"max_iter": 50}, {"mu_strategy": "monotone"}, {"acceptable_tol": 1e-4}]
)
def test_what_ipopt_takes_check_takes(options: dict) -> None:
    assert not _ipopt_refuses(options)
    check_ipopt_options(options, AT)


LINEAR_SOLVERS = [v for v in (ipopt_options() or {})["linear_solver"].values if v != "custom"]


def _refused_in_a_child(options: dict) -> bool:
    """``_ipopt_refuses`` in a fresh process, where a crash counts as a refusal: a failed HSL
    load can leave Ipopt broken in the process that tried it (after ma97 the next solver crashes)."""
    code = f"import sys; from test_ipopt_options import _ipopt_refuses; sys.exit(3 if _ipopt_refuses({options!r}) else 0)"
    run = subprocess.run([sys.executable, "-c", code], cwd=Path(__file__).parent, check=False, capture_output=True)
    assert run.returncode in (0, 3) or run.returncode < 0, run.stderr  # a signal, not a Python error
    return run.returncode != 0


# a child per solver (~1 s each): MUMPS (built in) and MA27 (HSL's, often absent) in the fast
# loop, every other one with `pytest -m slow`
FAST_LINEAR_SOLVERS = {"mumps", "ma27"}


@pytest.mark.parametrize(
    "name", [n if n in FAST_LINEAR_SOLVERS else pytest.param(n, marks=pytest.mark.slow) for n in LINEAR_SOLVERS]
)
def test_a_linear_solver_is_refused_exactly_when_ipopt_cannot_load_it(name: str) -> None:
    given = {"linear_solver": name}
    if not _refused_in_a_child(given):
        check_ipopt_options(given, AT)
        return
    with pytest.raises(SpecError) as e:
        check_ipopt_options(given, AT)
    assert e.value.key_path == "solver.ipopt.linear_solver" and e.value.message.startswith(f"{name!r} cannot be loaded")
    available = re.findall(r"'(\w+)'", e.value.message.split("available here: ")[1].split(" (")[0])
    assert "mumps" in available and name not in available
    for other in available:
        check_ipopt_options({"linear_solver": other}, AT)


def test_the_linear_solver_is_tried_once_and_only_when_named(monkeypatch: pytest.MonkeyPatch) -> None:
    check_ipopt_options({"linear_solver": "mumps"}, AT)

    def no_child(*args: object, **kwargs: object) -> None:
        raise AssertionError("a child process was started")

    monkeypatch.setattr(subprocess, "Popen", no_child)
    check_ipopt_options({"linear_solver": "MUMPS"}, AT)  # answered before
    check_ipopt_options({"tol": 1e-6, "mu_strategy": "monotone"}, AT)  # no linear solver named: nothing tried
