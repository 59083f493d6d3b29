"""Links as contacts: ``geometry: link`` (a contact per sample of the link's URDF geometry) and
``environment.bodies.contacts: auto`` (a link a plan puts through a surface becomes a contact with
it, and the problem is solved again), on a rod whose answer is known by hand."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import PROBLEMS, ROBOTS
from test_bodies import trajectory

from cto import keep_out
from cto.bodies import OWN_CONTACT_REACH, penetration
from cto.errors import SpecError
from cto.geometry_samples import link_samples, samples_of
from cto.io import read_record, write_record
from cto.io.recorded import recorded_model
from cto.io.urdf_visuals import parse_urdf
from cto.model import Model, build_model
from cto.pipeline import plan
from cto.problem import load
from cto.report import numbered_runs
from cto.spec import load_problem
from cto.spec.load import read_data

MASS, LENGTH, RADIUS = 1.0, 0.4, 0.02  # kg, m, m: a rod along its link's x axis
ROD = f"""<?xml version="1.0"?>
<robot name="rod">
  <link name="world"/><link name="slider_x"/><link name="slider_z"/>
  <link name="rod">
    <inertial><mass value="{MASS}"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="{MASS * LENGTH**2 / 12}" iyz="0" izz="{MASS * LENGTH**2 / 12}"/></inertial>
    <collision><origin rpy="0 {np.pi / 2!r} 0"/><geometry><cylinder radius="{RADIUS}" length="{LENGTH}"/></geometry></collision>
  </link>
  <joint name="x" type="prismatic"><parent link="world"/><child link="slider_x"/><axis xyz="1 0 0"/><limit lower="-10" upper="10" effort="0" velocity="100"/></joint>
  <joint name="z" type="prismatic"><parent link="slider_x"/><child link="slider_z"/><axis xyz="0 0 1"/><limit lower="-10" upper="10" effort="0" velocity="100"/></joint>
  <joint name="pitch" type="revolute"><parent link="slider_z"/><child link="rod"/><axis xyz="0 1 0"/><limit lower="-10" upper="10" effort="0" velocity="100"/></joint>
</robot>
"""
GROUND = {"name": "ground", "kind": "plane", "point": [0, 0, 0], "normal": [0, 0, 1]}


def rod_problem(urdf: Path, *, contacts: list[dict] | None = None, bodies: dict | None = None) -> dict[str, Any]:
    """The rod dropped from rest, 0.1 m up and tilted by −0.2 rad, 30 steps of 20 ms, passive."""
    environment: dict[str, Any] = {"surfaces": [GROUND]}
    if bodies is not None:
        environment["bodies"] = bodies
    return {
        "name": "rod",
        "robot": {"urdf": str(urdf)},
        "environment": environment,
        "contacts": contacts or [],
        "joint_limits": {"source": "off"},
        "horizon": {"steps": 30, "time_step": {"kind": "fixed", "h": 0.02}},
        "initial": {"q": {"x": 0.0, "z": 0.1, "pitch": -0.2}, "v": {"x": 0.0, "z": 0.0, "pitch": 0.0}},
    }


@pytest.fixture
def rod_urdf(tmp_path: Path) -> Path:
    path = tmp_path / "rod.urdf"
    path.write_text(ROD)
    return path


@pytest.fixture
def model_of(write_problem: Callable[..., Path]) -> Callable[..., Model]:
    return lambda data: build_model(load_problem(write_problem(data)))


def test_the_rod_of_a_link_contact_is_the_capsule_inscribed_in_its_cylinder() -> None:
    """Spheres of the cylinder's radius, centres at most r apart along its axis, none beyond its
    end caps: the chain spans exactly the cylinder's length."""
    geometry = parse_urdf(ROD).links[3].collisions[0].geometry
    s = samples_of(geometry, None, None, contact=True)
    assert np.allclose(s.radii, RADIUS)
    z = np.sort(s.points[:, 2])
    assert z[0] - RADIUS == pytest.approx(-LENGTH / 2, abs=1e-12) and z[-1] + RADIUS == pytest.approx(LENGTH / 2, abs=1e-12)
    assert np.max(np.diff(z)) <= RADIUS + 1e-12


def test_a_link_geometry_contact_is_a_contact_per_sample(model_of: Callable[..., Model], rod_urdf: Path) -> None:
    contact = {"name": "rod", "link": "rod", "geometry": "link", "surface": "ground", "friction": 0.5}
    model = model_of(rod_problem(rod_urdf, contacts=[contact]))
    samples = link_samples(ROD, str(rod_urdf.parent), contact=True)[0]["rod"]
    assert [c.spec.name for c in model.contacts] == [f"rod.{i}" for i in range(len(samples.points))]
    assert np.allclose([c.spec.point for c in model.contacts], samples.points)
    assert np.allclose([c.spec.radius for c in model.contacts], samples.radii)
    assert {(c.spec.link, c.surface.name, c.spec.friction) for c in model.contacts} == {("rod", "ground", 0.5)}


def test_a_box_link_contact_is_its_eight_corners(model_of: Callable[..., Model]) -> None:
    data = rod_problem(ROBOTS / "box3d.urdf", contacts=[{"name": "box", "link": "box", "geometry": "link", "surface": "ground", "friction": 0.5}])
    del data["initial"]
    points = np.array([c.spec.point for c in model_of(data).contacts])
    assert sorted(map(tuple, np.abs(points))) == [(0.15, 0.1, 0.05)] * 8 and len({tuple(p) for p in points}) == 8


@pytest.mark.parametrize(
    ("entry", "key", "says"),
    [
        ({"point": [0.1, 0, 0]}, "contacts[0].point", "not with geometry: link"),
        ({"radius": 0.01}, "contacts[0].radius", "not with geometry: link"),
        ({"link": "slider_x"}, "contacts[0].geometry", "has no URDF geometry"),
    ],
)
def test_a_link_geometry_contact_refuses_what_it_cannot_be(
    write_problem: Callable[..., Path], rod_urdf: Path, entry: dict, key: str, says: str
) -> None:
    contact = {"name": "rod", "link": "rod", "geometry": "link", "surface": "ground", "friction": 0.5} | entry
    with pytest.raises(SpecError) as error:
        build_model(load_problem(write_problem(rod_problem(rod_urdf, contacts=[contact]))))
    assert f"{key}: " in str(error.value) and says in str(error.value)


def test_a_rod_with_a_contact_at_one_end_may_not_swing_through_the_floor(model_of: Callable[..., Model], rod_urdf: Path) -> None:
    """The contact at its left end is the authority near that end only: pivoted about it by
    0.3 rad (the right end down, the end point on the floor), the rod is checked by its skeleton
    (its axis: the centres of its capsule's spheres, the last at its end face's centre), that
    far end's centre L/2 sin θ − z deep."""
    end = {"name": "end", "link": "rod", "point": [-LENGTH / 2, 0, -RADIUS], "surface": "ground", "friction": 1.0}
    model = model_of(rod_problem(rod_urdf, contacts=[end]))
    theta = 0.3  # the end point stays on the floor: z = −(R p)_z
    z = -(LENGTH / 2 * np.sin(theta) - RADIUS * np.cos(theta))
    worst = penetration(model, trajectory(model, np.array([[0.0, 0.0], [RADIUS, z], [0.0, theta]])))
    assert worst.link == "rod" and worst.knot == 1.0
    assert worst.depth == pytest.approx(LENGTH / 2 * np.sin(theta) - z, abs=1e-12)
    flat = penetration(model, trajectory(model, np.array([[0.0, 0.0], [RADIUS, 0.0], [0.0, 0.0]])))
    assert flat.depth <= 1e-12  # its axis on the floor, the drawing r deep about it (a toe segment's about its points): not flagged


def test_contacts_auto_makes_the_rod_a_contact_and_it_lands(write_problem: Callable[..., Path], rod_urdf: Path, tmp_path: Path) -> None:
    """Without contacts the dropped rod falls through the floor; under ``contacts: auto`` the plan
    adds the rod as a contact and solves again: it lands and rests flat on the floor at z = r,
    frictionless (the problem has no contact to take μ from), so x stays 0, the normal forces
    carry m g at rest; the result file records the added contacts so its physics rebuilds."""
    result_plan = plan(write_problem(rod_problem(rod_urdf, bodies={"contacts": "auto"})))
    r = result_plan.result
    assert r.status == "solved"
    assert any(note.startswith("a link through a surface: made rod on ground") for note in r.adaptations)
    assert r.contact_names[0] == "rod_ground.0" and len(r.contact_names) == len(result_plan.problem.contacts)
    assert r.q[:, -1] == pytest.approx([0.0, RADIUS, 0.0], abs=1e-6)
    assert np.abs(r.q[0]).max() <= 1e-9 and np.abs(r.v[:, -1]).max() <= 1e-6
    assert r.normal_force[:, -1].sum() == pytest.approx(MASS * 9.81, rel=1e-6)
    path = tmp_path / "rod.mcap"
    write_record(path, result_plan.record())
    record = read_record(path)
    assert record.added_contacts == ({"name": "rod_ground", "link": "rod", "geometry": "link", "surface": "ground", "friction": 0.0},)
    assert [c.spec.name for c in recorded_model(record).contacts] == r.contact_names


def test_contacts_auto_is_refused_with_refinement(write_problem: Callable[..., Path], rod_urdf: Path) -> None:
    data = rod_problem(rod_urdf, bodies={"contacts": "auto"}) | {"solver": {"refine": {"steps": [10]}}}
    with pytest.raises(SpecError, match=r"environment\.bodies\.contacts: auto cannot be combined with solver\.refine"):
        load(write_problem(data))


@pytest.mark.slow  # ~50 s: two solves of the finger
def test_the_finger_spins_the_ellipse_physically_once_its_middle_link_is_a_contact(write_problem: Callable[..., Path]) -> None:
    """P2 with gravity puts the distal link 20 mm through the ellipse it spins (only the
    fingertip is a contact); under ``contacts: auto`` the distal link becomes one and the plan
    is solved and physical, the ellipse still spun at its 3 rad/s target (the spin cost stays
    below 1 % of its value at rest, Q w*² T = 9)."""
    _, data = read_data(PROBLEMS / "finger.toml")
    data["robot"]["urdf"] = str(ROBOTS / "finger.urdf")
    data["environment"]["bodies"] = {"contacts": "auto"}
    r = plan(write_problem(data)).result
    assert r.status == "solved" and "distal_ellipse.0" in r.contact_names
    assert r.costs["spin"] <= 0.01 * 9.0


def test_the_summaries_merge_a_link_contacts_equal_rows() -> None:
    """Consecutive ``p.i`` rows with equal values read as one ``p.i–j`` row; a different value, a
    gap in the numbers or another prefix starts a new row; names without a number stay."""
    rows = [("tip", "a"), ("rod.0", "x"), ("rod.1", "o"), ("rod.2", "o"), ("rod.3", "o"), ("rod.5", "o"),
            ("arm.6", "o"), ("rod", "free")]
    assert numbered_runs(rows) == [("tip", "a"), ("rod.0", "x"), ("rod.1–3", "o"), ("rod.5", "o"), ("arm.6", "o"),
                                   ("rod", "free")]


def test_keep_out_holds_a_contact_link_out_by_its_skeleton(write_problem: Callable[..., Path], rod_urdf: Path) -> None:
    """The rod pivoted through the floor about its end contact: a keep_out round keeps the rod's
    axis out (radius 0, as the body check judges it there), none of it within reach of the contact."""
    end = {"name": "end", "link": "rod", "point": [-LENGTH / 2, 0, -RADIUS], "surface": "ground", "friction": 1.0}
    problem = load(write_problem(rod_problem(rod_urdf, contacts=[end])))
    theta = 0.3
    z = -(LENGTH / 2 * np.sin(theta) - RADIUS * np.cos(theta))
    round_ = keep_out.next_round(problem, trajectory(problem, np.array([[0.0, 0.0], [RADIUS, z], [0.0, theta]])))
    assert round_ is not None
    (_, entry), = [(k, p) for k, p in round_.problem.constraints]
    assert (entry.link, entry.surface) == ("rod", "ground") and set(entry.radii) == {0.0}
    assert min(np.linalg.norm(np.array(entry.points) - end["point"], axis=1)) > OWN_CONTACT_REACH + RADIUS
