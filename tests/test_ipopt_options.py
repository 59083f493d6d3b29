"""cto's table of Ipopt options, read from Ipopt itself, against what Ipopt does with a value."""

from __future__ import annotations

import casadi as ca
import pytest

from cto.errors import SpecError
from cto.ipopt_options import check_ipopt_options, ipopt_options
from cto.solve import IPOPT_DEFAULTS, IPOPT_WARM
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
