"""Mimic joints (cto.passive.mimic): a URDF ``<mimic>`` is the coupling q_f = m q_l + o, kept at
every knot by a constraint force λ that acts as τ = (e_f − m e_l) λ.

The oracle is a robot whose answer is written by hand: tests/data/mimic_sliders.urdf, two
vertical sliders side by side (no contact), follow_z (m_f = 0.5 kg) mimicking lead_z
(m_l = 1 kg) with m = 2, o = 0.1 m; only the leader is actuated. Along z each is a point mass
under gravity, so backward Euler's momentum rows are, over interval k with a_k = (v_k − v_{k−1})/h,

    m_f (a_f + g) = λ                    the follower is held up by the coupling alone
    m_l (a_l + g) = u − m λ              the leader's actuator carries it, times m

and at rest λ = m_f g = 4.905 N, u = (m_l + m m_f) g = 19.62 N.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from conftest import ROBOTS

from cto.errors import SpecError
from cto.passive.terms import closure_residual
from cto.pipeline import Plan
from cto.problem import load
from cto.sim.replay import replay
from cto.pinocchio_model import PinocchioModel

SLIDERS = Path(__file__).resolve().parent / "data" / "mimic_sliders.urdf"
M_LEAD, M_FOLLOW, MULT, OFFSET, G = 1.0, 0.5, 2.0, 0.1, 9.81
H, STEPS = 0.05, 10


def sliders(lead_from: float, lead_to: float) -> dict[str, Any]:
    """Move the leader from rest at ``lead_from`` to rest at ``lead_to`` (m) in 0.5 s, least
    effort; the follower is not named: the coupling places it."""
    return {
        "name": "sliders",
        "robot": {"urdf": str(SLIDERS), "actuators": [{"joint": "lead_z", "effort": 100.0}]},
        "environment": {"gravity": [0.0, 0.0, -G]},
        "joint_limits": {"source": "off"},
        "dynamics": {"integrator": "backward_euler"},
        "horizon": {"steps": STEPS, "time_step": {"kind": "fixed", "h": H}},
        "initial": {"q": {"lead_z": lead_from}, "v": {"lead_z": 0.0}},
        "final": {"q": {"lead_z": lead_to}, "v": {"lead_z": 0.0}},
        "costs": [{"kind": "effort", "weight": 1.0}],
    }


def _rows(plan: Plan) -> tuple[int, int]:
    index = plan.problem.robot.coordinate_index
    return index["follow_z"], index["lead_z"]


def _holds(plan: Plan) -> None:
    r = plan.result
    assert r.status == "solved", (r.status, r.residuals, r.physical)
    assert all(check["ok"] for check in r.physical), r.physical


def test_the_urdf_mimic_is_an_element_without_a_problem_entry(tmp_path: Path) -> None:
    path = tmp_path / "p.yaml"
    path.write_text(yaml.safe_dump(sliders(0.0, 0.3)))
    (e,) = load(path).passive
    assert (e.name, e.kind, e.stepper, e.follower, e.leader, e.multiplier, e.offset) == (
        "mimic.follow_z", "mimic", "bilateral", "follow_z", "lead_z", MULT, OFFSET,
    )


def test_the_follower_keeps_the_coupling_and_the_leader_carries_its_load(plans: Callable[..., Plan]) -> None:
    """Leader 0 → 0.3 m: q_f = 2 q_l + 0.1 at every knot (1e-9 m), also v_f = 2 v_l at knot 0
    (not given); λ is the follower's m_f (a_f + g) and u the leader's m_l (a_l + g) + m λ to 1e-9 N;
    the verdict holds."""
    p = plans("moving", sliders(0.0, 0.3))
    _holds(p)
    r = p.result
    f, lead = _rows(p)
    assert np.max(np.abs(r.q[f] - (MULT * r.q[lead] + OFFSET))) <= 1e-9
    assert np.max(np.abs(r.v[f] - MULT * r.v[lead])) <= 1e-9
    assert r.q[lead, -1] == pytest.approx(0.3) and r.q[f, -1] == pytest.approx(0.7)
    lam = r.extras["mimic.follow_z.force"][0]
    a_f, a_l = np.diff(r.v[f]) / H, np.diff(r.v[lead]) / H
    np.testing.assert_allclose(lam, M_FOLLOW * (a_f + G), atol=1e-9)
    np.testing.assert_allclose(r.u[0], M_LEAD * (a_l + G) + MULT * lam, atol=1e-9)
    assert np.ptp(lam) > 1.0  # it accelerates, then brakes: λ is not the static load


def test_at_rest_the_actuator_holds_both_sliders(plans: Callable[..., Plan]) -> None:
    """Held at q_l = 0.2 m: λ = m_f g = 4.905 N and u = (m_l + m m_f) g = 19.62 N at every interval."""
    p = plans("rest", sliders(0.2, 0.2))
    _holds(p)
    r = p.result
    np.testing.assert_allclose(r.extras["mimic.follow_z.force"][0], M_FOLLOW * G, atol=1e-8)
    np.testing.assert_allclose(r.u[0], (M_LEAD + MULT * M_FOLLOW) * G, atol=1e-8)
    f, lead = _rows(p)
    np.testing.assert_allclose(r.q[f], MULT * 0.2 + OFFSET, atol=1e-12)


def test_the_replay_keeps_the_coupling(plans: Callable[..., Plan]) -> None:
    """The LCP stepper holds G v⁺ = −g/h: one step from each knot and the open-loop rollout of
    the plan's inputs stay coupled (1e-9 m), and the rollout follows the plan."""
    p = plans("moving", sliders(0.0, 0.3))
    run = replay(p.problem, p.result)
    m = PinocchioModel(p.problem)
    assert closure_residual(m, p.problem, run.one_step_q) <= 1e-9
    assert run.rollout_steps == p.result.N and closure_residual(m, p.problem, run.rollout_q) <= 1e-9
    assert np.max(np.abs(run.rollout_q - p.result.q)) <= 1e-6


@pytest.mark.parametrize(
    ("which", "block", "values", "line"),
    [
        ("initial", "q", {"lead_z": 0.0, "follow_z": 0.3},
         "0.3 breaks the coupling of mimic.follow_z (follow_z = 2 · lead_z + 0.1 = 0.1 with lead_z 0); "
         "give 0.1 or leave it out"),
        ("final", "q", {"lead_z": 0.3, "follow_z": 0.6},
         "0.6 breaks the coupling of mimic.follow_z (follow_z = 2 · lead_z + 0.1 = 0.7 with lead_z 0.3); "
         "give 0.7 or leave it out"),
        ("initial", "v", {"lead_z": 0.0, "follow_z": 1.0},
         "1 breaks the coupling of mimic.follow_z (follow_z = 2 · lead_z = 0 with lead_z 0); give 0 or leave it out"),
    ],
)
def test_a_boundary_state_that_breaks_the_coupling_is_refused(
    which: str, block: str, values: dict[str, float], line: str, tmp_path: Path
) -> None:
    data = sliders(0.0, 0.3)
    data[which][block] = values
    path = tmp_path / "p.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(SpecError) as err:
        load(path)
    assert (err.value.key_path, err.value.message) == (f"{which}.{block}.follow_z", line)


def test_a_boundary_state_that_keeps_the_coupling_is_accepted(tmp_path: Path) -> None:
    data = sliders(0.0, 0.3)
    data["initial"]["q"] = {"lead_z": 0.0, "follow_z": 0.1}
    data["final"]["q"] = {"lead_z": 0.3, "follow_z": 2 * 0.3 + 0.1}
    path = tmp_path / "p.yaml"
    path.write_text(yaml.safe_dump(data))
    assert [e.name for e in load(path).passive] == ["mimic.follow_z"]


def test_the_interpolated_guess_puts_the_follower_on_its_coupling(tmp_path: Path) -> None:
    """The file names the leader only: the guess's follower row is 2 q_l + 0.1, not 0."""
    from cto.guess import GuessInput, InterpolateParams, interpolate

    path = tmp_path / "p.yaml"
    path.write_text(yaml.safe_dump(sliders(0.0, 0.3)))
    x = load(path)
    given = GuessInput(x.robot.coordinate_names, x.actuator_names, x.contact_names, x.steps, np.full(x.steps, H),
                       x.initial, x.final, x.robot, x.passive)
    q = interpolate(given, InterpolateParams())["q"]
    index = x.robot.coordinate_index
    np.testing.assert_allclose(q[index["lead_z"]], np.linspace(0.0, 0.3, STEPS + 1), atol=1e-12)
    np.testing.assert_allclose(q[index["follow_z"]], MULT * q[index["lead_z"]] + OFFSET, atol=1e-12)


# ---------------------------------------------------------------------------------------------
# the problem-file kind: coupling two joints that the URDF does not


def _pendulum(passive: list[dict[str, Any]], tmp_path: Path, urdf: Path = ROBOTS / "double_pendulum.urdf") -> Any:
    data = {
        "name": "coupled", "robot": {"urdf": str(urdf)}, "environment": {}, "joint_limits": {"source": "off"},
        "horizon": {"steps": 2, "time_step": {"kind": "fixed", "h": 0.01}}, "passive": passive,
    }
    path = tmp_path / "p.yaml"
    path.write_text(yaml.safe_dump(data))
    return load(path)


def test_a_problem_entry_couples_two_joints(tmp_path: Path) -> None:
    entry = {"kind": "mimic", "name": "tie", "joint": "elbow", "leader": "shoulder", "multiplier": -1}
    (e,) = _pendulum([entry], tmp_path).passive
    assert (e.name, e.follower, e.leader, e.multiplier, e.offset) == ("tie", "elbow", "shoulder", -1.0, 0.0)


@pytest.mark.parametrize(
    ("entry", "key_path", "message"),
    [
        ({"joint": "elbow", "leader": "elbow"}, "passive[0].leader",
         "'elbow' is the follower itself; a joint mimics another joint"),
        ({"joint": "elbo", "leader": "shoulder"}, "passive[0].joint",
         "'elbo' is not a joint of double_pendulum (did you mean 'elbow'?"),
        ({"joint": "elbow", "leader": "shoulder", "offset": float("nan")}, "passive[0].offset",
         "expected a finite number"),
    ],
)
def test_a_bad_problem_entry_is_refused(entry: dict[str, Any], key_path: str, message: str, tmp_path: Path) -> None:
    with pytest.raises(SpecError) as err:
        _pendulum([{"kind": "mimic", **entry}], tmp_path)
    assert err.value.key_path == key_path and message in err.value.message


def test_a_joint_follows_one_leader_and_leaders_do_not_loop(tmp_path: Path) -> None:
    with pytest.raises(SpecError) as err:
        _pendulum([{"kind": "mimic", "name": "again", "joint": "follow_z", "leader": "lead_z"}], tmp_path, SLIDERS)
    assert err.value.key_path == "passive[0]"
    assert err.value.message == "joint 'follow_z' already mimics 'lead_z' (mimic.follow_z); a joint follows one leader"
    loop = [{"kind": "mimic", "joint": "elbow", "leader": "shoulder"},
            {"kind": "mimic", "joint": "shoulder", "leader": "elbow"}]
    with pytest.raises(SpecError) as err:
        _pendulum(loop, tmp_path)
    assert err.value.key_path == "passive[0]"
    loop_line = "mimic joints lead each other in a loop (elbow → shoulder → elbow); one of them must lead"
    assert err.value.message == loop_line


# ---------------------------------------------------------------------------------------------
# example-robot-data's grippers


def _package_problem(path: str, floating_base: bool) -> dict[str, Any]:
    return {
        "name": "erd",
        "robot": {"urdf": {"package": "example-robot-data", "path": path}, "floating_base": floating_base},
        "environment": {}, "horizon": {"steps": 4, "time_step": {"kind": "fixed", "h": 0.02}},
        "passive": [{"kind": "urdf_dynamics", "friction": "ignore"}],
    }


def _write(data: dict[str, Any], tmp_path: Path) -> Path:
    path = tmp_path / "p.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_panda_loads_and_cto_check_builds_its_finger_coupling(tmp_path: Path) -> None:
    """panda_finger_joint2 mimics panda_finger_joint1 (m = 1, o = 0): one element; ``cto check``
    of a small problem (the driven finger opens from 0.01 to 0.03 m) builds the NLP."""
    from typer.testing import CliRunner

    from cto.cli import app

    data = _package_problem("robots/panda_description/urdf/panda.urdf", False)
    data["robot"]["actuators"] = [{"joint": "panda_finger_joint1", "effort": 20.0}]
    data["initial"] = {"q": {"panda_finger_joint1": 0.01}}
    data["final"] = {"q": {"panda_finger_joint1": 0.03}}
    data["costs"] = [{"kind": "effort", "weight": 1.0}]
    path = _write(data, tmp_path)
    mimics = [e for e in load(path).passive if e.kind == "mimic"]
    assert [(e.name, e.leader, e.multiplier, e.offset) for e in mimics] == [
        ("mimic.panda_finger_joint2", "panda_finger_joint1", 1.0, 0.0)
    ]
    result = CliRunner().invoke(app, ["check", str(path)])
    assert result.exit_code == 0, result.output


def test_talos_reduced_corrected_loads(tmp_path: Path) -> None:
    """Its grippers' mimics are on fixed joints (welded fingers): no coupling, and it loads."""
    problem = load(_write(_package_problem("robots/talos_data/robots/talos_reduced_corrected.urdf", True), tmp_path))
    assert not [e for e in problem.passive if e.kind == "mimic"]
