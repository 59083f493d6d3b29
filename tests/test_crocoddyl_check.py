"""The physics check bench/crocoddyl_trot.py applies to crocoddyl's plan and cto's, on hand
cases (no crocoddyl needed): one foot, one knot each, floor at z = 0.1 m, μ = 0.5."""

from __future__ import annotations

import sys

import numpy as np
import pytest
from conftest import ROOT

sys.path.insert(0, str(ROOT / "bench"))
from contact_check import contact_violations  # bench/contact_check.py

FLOOR = 0.1  # m
MU = 0.5


def _check(height: float, force: tuple[float, float, float]) -> dict[str, float]:
    """The counts for one foot at ``height`` m above the floor pushed by ``force`` N (world)."""
    points = np.array([0.2, -0.1, FLOOR + height]).reshape(1, 3, 1)
    return contact_violations(points, np.array(force, dtype=float).reshape(1, 3, 1), MU, FLOOR)


def test_a_force_inside_the_cone_on_the_floor_is_clean() -> None:
    c = _check(0.0, (3.0, 4.0, 12.0))  # |f_t| = 5 < μ f_n = 6
    assert (c["loaded"], c["outside_cone"], c["pulling"], c["loaded_off_floor"], c["through_floor"]) == (1, 0, 0, 0, 0)
    assert c["worst_cone_ratio"] == pytest.approx(5.0 / 6.0)


def test_a_force_outside_the_cone_is_counted() -> None:
    c = _check(0.0, (3.0, 4.0, 8.0))  # |f_t| = 5 > μ f_n = 4
    assert c["outside_cone"] == 1
    assert c["worst_cone_ratio"] == pytest.approx(1.25)


def test_a_pulling_foot_is_counted_and_outside_the_cone() -> None:
    c = _check(0.0, (0.0, 0.0, -1.0))
    assert (c["pulling"], c["outside_cone"], c["loaded"]) == (1, 1, 0)


def test_a_loaded_foot_8_mm_up_is_off_the_floor() -> None:
    c = _check(0.008, (0.0, 0.0, 10.0))
    assert c["loaded_off_floor"] == 1
    assert c["max_loaded_height_mm"] == pytest.approx(8.0)


def test_an_unloaded_foot_in_the_air_is_clean() -> None:
    c = _check(0.05, (0.0, 0.0, 0.0))
    assert (c["loaded"], c["loaded_off_floor"], c["max_loaded_height_mm"], c["outside_cone"]) == (0, 0, 0.0, 0)


def test_a_foot_through_the_floor_gives_its_depth() -> None:
    c = _check(-0.003, (0.0, 0.0, 0.0))
    assert c["through_floor"] == 1
    assert c["max_depth_mm"] == pytest.approx(3.0)
