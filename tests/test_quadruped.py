"""solo12 from the example-robot-data package (a URDF nobody here wrote) on a free-flying base:
problems/solo_trot.yaml finds a periodic gait from a standing guess. Checked by physics and by
gait measures computed here from the result's arrays, not by the solver's numbers."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cto.pipeline import plan
from cto.problem import load

PROBLEM = Path(__file__).resolve().parents[1] / "problems" / "solo_trot.yaml"
GAP = 1e-5  # m: a foot is down when within this of the floor and pressing


def test_solo12_loads_from_its_package() -> None:
    problem = load(PROBLEM)
    robot = problem.robot
    assert (robot.nq, robot.nv) == (19, 18)
    assert robot.total_mass == pytest.approx(2.5, abs=1e-3)
    assert problem.robot.urdf.name == "solo12.urdf" and "example-robot-data" in problem.robot.urdf.as_posix()


@pytest.mark.slow
def test_solo12_trots() -> None:
    """Solved and physical; no foot slides; diagonal feet move together (a trot), the two
    diagonals take turns; every foot both stands and swings clear of the floor."""
    p = plan(PROBLEM)
    r = p.result
    assert r.status == "solved" and r.verdict.ok
    modes = p.timeline.contacts
    assert not any(m.startswith("slide") for row in modes.values() for m in row)
    down = {c: (r.gap[i, 1:] <= GAP) & (r.normal_force[i] > 1e-3) for i, c in enumerate(r.contact_names)}
    for a, b in (("FL", "HR"), ("FR", "HL")):
        assert np.mean(down[a] == down[b]) >= 0.9, (a, b)
    one, other = down["FL"] & down["HR"], down["FR"] & down["HL"]
    assert one.any() and other.any() and not np.any(one & other & ~down["FR"])
    assert np.mean(one ^ other) >= 0.5  # mostly one diagonal at a time
    for i, c in enumerate(r.contact_names):
        assert down[c].any() and not down[c].all(), c
        assert np.max(r.gap[i]) > 2e-3, c  # swings clear
    assert r.q[r.joint("root_joint.x"), -1] - r.q[r.joint("root_joint.x"), 0] >= 0.12 - 1e-9


@pytest.mark.slow  # one Go1 solve, ~1 min
def test_go1_steps_with_its_feet_clear_and_its_base_carried() -> None:
    """problems/go1_gait.yaml, judged from the arrays: solved and physical (no link through the
    floor among them); the CoM stays at least 0.23 m up at every knot (pinocchio, standing
    0.255 m); each foot is loaded or 2 cm up, and is 2 cm up for a quarter of the half period."""
    import pinocchio as pin

    p = plan(Path(__file__).resolve().parent.parent / "problems" / "go1_gait.yaml")
    r = p.result
    assert r.status == "solved" and r.verdict.ok, r.verdict
    robot = p.problem.robot
    data = robot.model.createData()
    com = [pin.centerOfMass(robot.model, data, robot.to_pinocchio_q(r.q[:, k]))[2] for k in range(r.q.shape[1])]
    assert min(com) >= 0.23 - 1e-7
    load = 0.05 * robot.total_mass * 9.81 * (1 - 1e-6)
    h = np.diff(r.t)
    for i, c in enumerate(r.contact_names):
        up = r.gap[i, 1:] >= 0.02 - 1e-7
        assert np.all((r.normal_force[i] >= load) | up), c
        assert h[up].sum() >= 0.25 * r.t[-1] - 1e-7, c
