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
