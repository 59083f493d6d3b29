"""The body check (cto.bodies): every link's URDF geometry against every surface, at the knots and
the chords between knots, on hand-built trajectories whose depths are known exactly."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import ROBOTS

from cto.bodies import PENETRATION_DEPTH, checked_pairs, penetration
from cto.contacts import GEOMETRIES
from cto.errors import SpecError
from cto.geometry_samples import MESH_POINTS, link_samples
from cto.model import Model, build_model
from cto.physical import BODIES_CHECK, bodies_check
from cto.result import Result
from cto.spec import load_problem

GROUND = {"name": "ground", "kind": "plane", "point": [0, 0, 0], "normal": [0, 0, 1]}
WALL = {"name": "wall", "kind": "plane", "point": [-5, 0, 0], "normal": [1, 0, 0]}


def problem(urdf: Path, *, surfaces: list[dict] | None = None, contacts: list[dict] | None = None,
            bodies: dict | None = None, floating_base: bool = False) -> dict[str, Any]:
    environment: dict[str, Any] = {"surfaces": surfaces or [GROUND, WALL]}
    if bodies is not None:
        environment["bodies"] = bodies
    return {
        "name": "bodies",
        "robot": {"urdf": str(urdf), "floating_base": floating_base},
        "environment": environment,
        "contacts": contacts or [],
        "joint_limits": {"source": "off"},
        "horizon": {"steps": 1, "time_step": {"kind": "fixed", "h": 0.1}},
    }


@pytest.fixture
def model_of(write_problem: Callable[..., Path]) -> Callable[..., Model]:
    return lambda data: build_model(load_problem(write_problem(data)))


def trajectory(model: Model, q: np.ndarray) -> Result:
    """A Result of configurations ``q`` (nq, N+1) and nothing else (the check reads only q)."""
    N, robot = q.shape[1] - 1, model.robot
    return Result(
        problem="hand", status="pending", joint_names=robot.coordinate_names, actuator_names=[], contact_names=[],
        limit_names=[], t=np.linspace(0.0, 0.1 * N, N + 1), q=q, v=np.zeros((robot.nv, N + 1)), u=np.zeros((0, N)),
        normal_force=np.zeros((0, N)), tangent_force=np.zeros((0, 1, N)), force_world=np.zeros((0, 3, N)),
        contact_point=np.zeros((0, 3, N + 1)), gap=np.zeros((0, N + 1)), slip=np.zeros((0, 1, N + 1)),
        limit_lower=np.zeros((0, N)), limit_upper=np.zeros((0, N)), limit_bounds=np.zeros((0, 2)), costs={},
        objective=0.0, stages=[],
    )


def box_at(model: Model, z: float, x: float = 0.0) -> np.ndarray:
    """box3d's q (nq, 2) resting level at height ``z`` of its centre (it is 0.1 m tall)."""
    q = np.zeros((model.robot.nq, 2))
    q[model.robot.coordinate_index["z"]] = z
    q[model.robot.coordinate_index["x"]] = x
    return q


def test_a_box_two_centimetres_inside_the_floor_is_flagged(model_of: Callable[..., Model]) -> None:
    model = model_of(problem(ROBOTS / "box3d.urdf"))
    worst = penetration(model, trajectory(model, box_at(model, 0.05 - 0.02)))
    assert worst.link == "box" and worst.surface == "ground" and worst.knot == 0.0
    assert worst.depth == pytest.approx(0.02, abs=1e-9)
    check = bodies_check(worst)
    assert check.name == BODIES_CHECK and not check.ok and check.limit == PENETRATION_DEPTH
    assert check.note == "link box through ground: 20 mm at knot 0"
    stored = check.as_dict()
    assert stored["detail"]["link"] == "box" and stored["detail"]["depth"] == pytest.approx(0.02, abs=1e-9)


def test_a_box_resting_exactly_on_the_floor_is_not_flagged(model_of: Callable[..., Model]) -> None:
    model = model_of(problem(ROBOTS / "box3d.urdf"))
    worst = penetration(model, trajectory(model, box_at(model, 0.05)))
    assert worst.depth <= 1e-12 and bodies_check(worst).ok


def test_a_contact_link_is_checked_against_its_own_surface_away_from_its_contacts(model_of: Callable[..., Model]) -> None:
    """Near its contacts the contact model is the authority, the rest of the link is checked: the
    box (0.3 x 0.2 x 0.1 m) with a contact at its bottom face's centre sunk 4 cm into the floor is
    flagged by its bottom corners, 4 cm deep; level on the floor it passes; with contacts at its
    four bottom corners and sunk 1 cm, the face's lattice points between them (more than
    OWN_CONTACT_REACH from every corner) are flagged at 1 cm, and with the whole box a contact
    (geometry: link) nothing is the check's."""
    def box(contacts: list[dict]) -> Model:
        return model_of(problem(ROBOTS / "box3d.urdf", contacts=contacts, surfaces=[GROUND]))

    centre = {"name": "centre", "link": "box", "point": [0.0, 0.0, -0.05], "surface": "ground", "friction": 0.5}
    model = box([centre])
    assert [(link, s.params.name) for link, s in checked_pairs(model, {"box"})] == [("box", "ground")]
    assert penetration(model, trajectory(model, box_at(model, 0.05))).depth <= 0.0
    sunk = penetration(model, trajectory(model, box_at(model, 0.01)))
    assert (sunk.link, sunk.surface, sunk.depth) == ("box", "ground", pytest.approx(0.04, abs=1e-9))
    corners = [{"name": f"c{i}", "link": "box", "point": [sx * 0.15, sy * 0.1, -0.05], "surface": "ground", "friction": 0.5}
               for i, (sx, sy) in enumerate([(1, 1), (1, -1), (-1, 1), (-1, -1)])]
    model = box(corners)
    assert penetration(model, trajectory(model, box_at(model, 0.04))).depth == pytest.approx(0.01, abs=1e-9)
    whole = box([{"name": "box", "link": "box", "geometry": "link", "surface": "ground", "friction": 0.5}])
    assert penetration(whole, trajectory(whole, box_at(whole, 0.04))).depth <= 0.0


def test_between_knots_the_chord_is_judged_not_the_midpoint_configuration(model_of: Callable[..., Model]) -> None:
    """Swinging from −0.6 rad to 0.6 rad, the straight double pendulum (1 m, a 3 cm tip sphere)
    clears a floor at −0.95 m at both knots. Its midpoint configuration hangs straight down, the
    tip 8 cm through the floor, but that is the rotation's sagitta: the tip's chord clears the
    floor, and nothing is flagged. A ball of radius 5 cm at the chord's middle (0, −0.825) is
    clear of the tip at both knots and in the midpoint configuration, but the chord goes
    through it: the tip 8 cm deep at knot 0.5."""
    floor = {"name": "ground", "kind": "plane", "point": [0, 0, -0.95], "normal": [0, 0, 1]}
    q = np.array([[-0.6, 0.6], [0.0, 0.0]])
    model = model_of(problem(ROBOTS / "double_pendulum.urdf", surfaces=[floor]))
    assert penetration(model, trajectory(model, q)).depth <= 0.0
    ball = {"name": "ball", "kind": "ellipse", "center": [0, 0, -float(np.cos(0.6))], "semi_axes": [0.05, 0.05]}
    model = model_of(problem(ROBOTS / "double_pendulum.urdf", surfaces=[ball]))
    worst = penetration(model, trajectory(model, q))
    assert worst.knot == 0.5 and worst.link == "tip" and worst.depth == pytest.approx(0.08, abs=1e-6)
    assert bodies_check(worst).note == "link tip through ball: 80 mm between knots 0 and 1"


def test_links_fixed_in_the_world_are_the_scene_not_the_plan(tmp_path: Path, model_of: Callable[..., Model]) -> None:
    """A table carried by the world stands in the floor whatever the plan does: not checked."""
    urdf = tmp_path / "table.urdf"
    urdf.write_text(
        '<robot name="table"><link name="world"><collision><origin xyz="0 0 -0.5"/><geometry><box size="1 1 1"/>'
        '</geometry></collision></link><link name="slider"><collision><geometry><sphere radius="0.1"/></geometry>'
        '</collision><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>'
        '</inertial></link><joint name="z" type="prismatic"><parent link="world"/><child link="slider"/>'
        '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>'
    )
    model = model_of(problem(urdf))
    assert {link for link, _ in checked_pairs(model, {"world", "slider"})} == {"slider"}
    worst = penetration(model, trajectory(model, np.array([[0.05, 0.05]])))
    assert (worst.link, worst.depth) == ("slider", pytest.approx(0.05, abs=1e-12))


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_a_mesh_link_is_checked_by_its_vertices(tmp_path: Path, model_of: Callable[..., Model]) -> None:
    """A sphere mesh of 642 vertices (radius 0.1 m, scaled by 0.5 in URDF) sunk 1 cm: at most
    MESH_POINTS of them stand for it, its lowest among them, so the depth is exact."""
    import trimesh

    mesh = trimesh.creation.icosphere(subdivisions=3, radius=0.2)
    assert len(mesh.vertices) > MESH_POINTS
    mesh.export(tmp_path / "ball.stl")
    urdf = tmp_path / "ball.urdf"
    urdf.write_text(
        '<robot name="ball"><link name="ball"><visual><geometry><mesh filename="ball.stl" scale="0.5 0.5 0.5"/>'
        '</geometry></visual><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>'
        "</inertial></link></robot>"
    )
    model = model_of(problem(urdf, floating_base=True))
    samples, unread = link_samples(model.robot.urdf_text, str(tmp_path))
    assert unread == () and 0 < len(samples["ball"].points) <= MESH_POINTS
    lowest = float(np.min(trimesh.load(tmp_path / "ball.stl").vertices[:, 2])) * 0.5  # as stored: float32
    q = np.tile(np.r_[0.0, 0.0, -lowest - 0.01, 0.0, 0.0, 0.0, 1.0][:, None], (1, 2))
    worst = penetration(model, trajectory(model, q))
    assert worst.link == "ball" and worst.depth == pytest.approx(0.01, abs=1e-9)


def test_collision_geometry_is_preferred_to_the_visual(tmp_path: Path) -> None:
    text = (
        '<robot name="r"><link name="a"><visual><geometry><box size="1 1 1"/></geometry></visual>'
        '<collision><geometry><sphere radius="0.1"/></geometry></collision></link>'
        '<link name="b"><visual><geometry><capsule radius="0.05" length="0.4"/></geometry></visual></link></robot>'
    )
    samples, _ = link_samples(text, str(tmp_path))
    assert samples["a"].points.tolist() == [[0.0, 0.0, 0.0]] and samples["a"].radii.tolist() == [0.1]
    assert np.all(samples["b"].radii == 0.05) and np.ptp(samples["b"].points[:, 2]) == pytest.approx(0.4)


def test_ignored_links_and_pairs_are_not_checked(model_of: Callable[..., Model]) -> None:
    urdf = ROBOTS / "box3d.urdf"
    assert checked_pairs(model_of(problem(urdf, bodies={"ignore": ["box"]})), {"box"}) == []
    pair = {"ignore": [{"link": "box", "surface": "ground"}]}
    assert [s.params.name for _, s in checked_pairs(model_of(problem(urdf, bodies=pair)), {"box"})] == ["wall"]


@pytest.mark.parametrize(
    ("bodies", "message"),
    [
        ({"ignore": ["bx"]}, "environment.bodies.ignore[0]: 'bx' is not a link of box3d"),
        ({"ignore": [{"link": "box", "surface": "groud"}]}, "environment.bodies.ignore[0].surface: unknown surface 'groud'"),
        ({"ingore": []}, "environment.bodies.ingore: unknown key (did you mean 'ignore'?"),
    ],
)
def test_a_wrong_ignore_entry_is_a_one_line_error(model_of: Callable[..., Model], bodies: dict, message: str) -> None:
    with pytest.raises(SpecError) as e:
        model_of(problem(ROBOTS / "box3d.urdf", bodies=bodies))
    assert message in str(e.value) and "\n" not in str(e.value)


def test_every_vectorised_distance_matches_its_geometry_point_by_point() -> None:
    rng = np.random.default_rng(3)
    theta = 0.4
    R = np.array([[np.cos(theta), 0, np.sin(theta)], [0, 1, 0], [-np.sin(theta), 0, np.cos(theta)]])
    pose = (R, np.array([0.1, -0.2, 0.3]))
    for kind in GEOMETRIES.names():
        geometry = GEOMETRIES.get(kind)
        if geometry.distances is None:
            continue
        params = geometry.params(name="s")
        points = rng.normal(size=(20, 3))
        expected = [geometry.distance(params, p, pose)[0] for p in points]
        np.testing.assert_allclose(geometry.distances(params, points, pose), expected, rtol=0, atol=1e-12)
