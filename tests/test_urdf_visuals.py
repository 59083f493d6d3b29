"""cto.io.urdf_visuals (the standard library's XML parser) against yourdfpy, which the scene read
the URDF with before: the same model to the bit and the same robot scene, on every URDF shipped
and on a generated one that tries the corners of the format."""

from __future__ import annotations

import io
import math
from importlib.metadata import PackageNotFoundError, distribution
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
import pytest
from foxglove.messages import SceneUpdate

from cto.io.scene import _robot_entities
from cto.io.urdf_visuals import _XML_DECLARATION, parse_urdf

ROOT = Path(__file__).resolve().parent.parent
SHIPPED_BRICK = (ROOT / "robots/brick.urdf").read_text()
SHIPPED = sorted([*ROOT.glob("robots/*.urdf"), *ROOT.glob("tests/data/*.urdf")])


def yourdfpy_robot(text: str) -> Any:
    """The model the scene used to read: yourdfpy's, the XML declaration dropped (lxml refuses
    it in a str)."""
    import yourdfpy  # the mesh stack (~1 s): imported by the tests that use it, not while collecting

    xml = _XML_DECLARATION.sub("", text, count=1)
    return yourdfpy.URDF.load(io.StringIO(xml), build_scene_graph=False, load_meshes=False).robot


def bits(a: Any) -> bytes | None:
    """A float or an array as its bytes: equal only if every bit is (signs of zeros included)."""
    return None if a is None else np.asarray(a, dtype=np.float64).tobytes()


def flat(robot: Any) -> tuple:
    """Everything the scene reads from a model (ours or yourdfpy's), comparable bit for bit."""

    def geometry(g: Any) -> tuple:
        return (
            g.box and bits(g.box.size),
            g.cylinder and (bits(g.cylinder.radius), bits(g.cylinder.length)),
            g.sphere and bits(g.sphere.radius),
            g.mesh and (g.mesh.filename, bits(g.mesh.scale)),
        )

    def material(m: Any) -> tuple | None:
        return None if m is None else (m.name, m.color and bits(m.color.rgba))

    links = tuple(
        (link.name, tuple((geometry(v.geometry), bits(v.origin), material(v.material)) for v in link.visuals))
        for link in robot.links
    )
    return links, tuple(material(m) for m in robot.materials)


def scene_bytes(robot: Any, mesh_dir: Path | None = None) -> bytes:
    return SceneUpdate(entities=list(_robot_entities(robot, mesh_dir))).encode()


@pytest.mark.parametrize("path", SHIPPED, ids=[p.name for p in SHIPPED])
def test_every_shipped_urdf_reads_as_yourdfpy_reads_it(path: Path) -> None:
    text = path.read_text()
    ours, theirs = parse_urdf(text), yourdfpy_robot(text)
    assert flat(ours) == flat(theirs)
    assert scene_bytes(ours) == scene_bytes(theirs)


def generated_urdf(seed: int = 0) -> str:
    """Links with every kind of visual, origins at random and awkward angles (0, −0, ±π/2, π),
    partial origins, commas, colours inline, by name, unknown or absent, a comment, a declaration."""
    rng = np.random.default_rng(seed)
    awkward = ["0", "-0", f"{math.pi}", f"{-math.pi / 2}", f"{math.pi / 2}", "1e-17", "-2.5"]

    def number() -> str:
        return awkward[rng.integers(len(awkward))] if rng.random() < 0.4 else repr(float(rng.normal(scale=2.0)))

    def origin() -> str:
        xyz, rpy = " ".join(number() for _ in range(3)), " ".join(number() for _ in range(3))
        return ["", f'<origin xyz="{xyz}" rpy="{rpy}"/>', f'<origin xyz="{xyz}"/>', f'<origin rpy="{rpy}"/>',
                "<origin/>"][rng.integers(5)]

    geometries = [
        '<box size="0.2 0.1 0.05"/>', '<box size="0.3,0.2, 0.1"/>', '<cylinder radius="0.02" length="0.3"/>',
        '<sphere radius="0.011"/>', '<mesh filename="meshes/bar.stl"/>', '<mesh filename="meshes/bar.stl" scale="2"/>',
        '<mesh filename="package://tool/meshes/bar.stl" scale="1 2 3"/>', '<mesh filename="meshes/bar.stl" scale="1,2,0.5"/>',
    ]
    materials = ['<material name="steel"/>', '<material name="unknown"/>', '<material name="inline"><color rgba="0.1 0.2 0.3 0.4"/></material>',
                 '<material name="plain"/>', '<material><color rgba="1 0 0 1"/></material>', ""]
    links = []
    for i in range(12):
        visuals = "".join(
            f"<visual>{origin()}<geometry><!-- the first element is the shape -->{geometries[rng.integers(len(geometries))]}"
            f"</geometry>{materials[rng.integers(len(materials))]}</visual>"
            for _ in range(rng.integers(0, 4))
        )
        links.append(f'<link name="l{i}">{visuals}</link>')
    return (
        '<?xml version="1.0" encoding="utf-8"?>\n<robot name="generated">\n'
        '<material name="steel"><color rgba="0.2 0.3 0.4 1"/></material><material name="plain"><color/></material>\n'
        + "\n".join(links) + '\n<material name="late"><texture filename="x.png"/></material></robot>\n'
    )


@pytest.mark.parametrize("seed", range(4))
def test_a_generated_urdf_reads_as_yourdfpy_reads_it_with_its_meshes(tmp_path: Path, seed: int) -> None:
    import trimesh

    (tmp_path / "meshes").mkdir()
    trimesh.creation.box(extents=[0.01, 0.02, 0.08]).export(tmp_path / "meshes/bar.stl")
    text = generated_urdf(seed)
    ours, theirs = parse_urdf(text), yourdfpy_robot(text)
    assert flat(ours) == flat(theirs)
    assert any(v.geometry.mesh for link in ours.links for v in link.visuals)
    assert scene_bytes(ours, tmp_path) == scene_bytes(theirs, tmp_path)


@pytest.mark.parametrize("body", ["a & b", "&nbsp;"], ids=["bare ampersand", "undefined entity"])
def test_xml_that_only_urdfdom_accepts_still_gives_the_robot_scene(body: str) -> None:
    # pinocchio (urdfdom, TinyXML2) loads these, the standard parser refuses them (and yourdfpy's
    # recovery fails on a str): lxml recovers the same model as from the clean file
    text = SHIPPED_BRICK.replace("<inertial>", f"{body}<inertial>", 1)
    pin.buildModelFromXML(text)
    assert flat(parse_urdf(text)) == flat(parse_urdf(SHIPPED_BRICK))


def test_a_shape_the_scene_does_not_draw_is_left_out() -> None:
    # yourdfpy refuses such a file; the scene draws the other visuals
    sphere = '<visual><geometry><sphere radius="0.1"/></geometry></visual>'
    other = '<visual><geometry><capsule radius="0.1" length="0.2"/></geometry></visual><visual><geometry/></visual>'
    text = f'<robot name="r"><link name="a">{other}{sphere}</link></robot>'
    [link] = parse_urdf(text).links
    assert [v.geometry.sphere is not None for v in link.visuals] == [False, False, True]
    assert scene_bytes(parse_urdf(text)) == scene_bytes(parse_urdf(f'<robot name="r"><link name="a">{sphere}</link></robot>'))


def third_party_urdfs() -> list[Path]:
    """Every URDF of the example-robot-data package (pip install example-robot-data), if installed."""
    try:
        share = distribution("example-robot-data").locate_file("cmeel.prefix/share/example-robot-data/robots")
    except PackageNotFoundError:
        return []
    return sorted(Path(str(share)).rglob("*.urdf"))


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
@pytest.mark.skipif(not third_party_urdfs(), reason="needs the example-robot-data package")
def test_every_third_party_urdf_that_pinocchio_loads_reads_as_yourdfpy_reads_it() -> None:
    checked = declared = meshes = 0
    for path in third_party_urdfs():
        text = path.read_text()
        try:
            model = pin.buildModelFromXML(text)
        except ValueError:  # not a URDF cto would load either (e.g. an unexpanded xacro)
            continue
        ours, theirs = parse_urdf(text), yourdfpy_robot(text)
        assert {f.name for f in model.frames if f.type == pin.FrameType.BODY} <= {link.name for link in ours.links}
        assert flat(ours) == flat(theirs), path.name  # mesh file names and scales included
        assert scene_bytes(ours) == scene_bytes(theirs), path.name  # meshes not found from here: left out by both
        checked += 1
        declared += text.lstrip().startswith("<?xml") and "encoding" in text.split("?>", 1)[0]
        meshes += sum(v.geometry.mesh is not None for link in ours.links for v in link.visuals)
    assert checked > 50 and declared > 10 and meshes > 1000, (checked, declared, meshes)
